/* result_table: CSV and Markdown report tables (see result_table.h). */
#include "result_table.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "atomic_file.h"
#include "csv.h"
#include "cutdrive.h"

int cd_table_init(cd_table *t, int n_cols)
{
    memset(t, 0, sizeof *t);
    t->n_cols = n_cols;
    t->head = calloc((size_t)n_cols, sizeof *t->head);
    return t->head ? 0 : -1;
}

static void append(char **dst, const char *text)
{
    size_t old = *dst ? strlen(*dst) : 0, add = strlen(text);
    char *n = realloc(*dst, old + add + 2);
    if (!n)
        return;
    memcpy(n + old, text, add);
    n[old + add] = '\n';
    n[old + add + 1] = '\0';
    *dst = n;
}

void cd_table_note(cd_table *t, const char *fmt, ...)
{
    char buf[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    append(&t->notes, buf);
}

void cd_table_provenance(cd_table *t, const char *text) { append(&t->provenance, text); }

/* Writes each line of text with a prefix. */
static void lines(FILE *f, const char *text, const char *prefix)
{
    while (text && *text) {
        size_t len = strcspn(text, "\n");
        if (len > 0)
            fprintf(f, "%s%.*s\n", prefix, (int)len, text);
        text += len + (text[len] == '\n');
    }
}

void cd_table_free(cd_table *t)
{
    free(t->notes);
    free(t->provenance);
    for (int i = 0; i < t->n_rows * t->n_cols; i++)
        free(t->cells[i]);
    free(t->cells);
    free(t->head);
    memset(t, 0, sizeof *t);
}

void cd_table_head(cd_table *t, int col, const char *name) { snprintf(t->head[col], sizeof t->head[0], "%s", name); }

int cd_table_add_row(cd_table *t)
{
    if (t->n_rows == t->cap) {
        int cap = t->cap ? 2 * t->cap : 64;
        char **c = realloc(t->cells, (size_t)cap * (size_t)t->n_cols * sizeof *c);
        if (!c)
            return -1;
        t->cells = c;
        t->cap = cap;
    }
    for (int j = 0; j < t->n_cols; j++)
        t->cells[t->n_rows * t->n_cols + j] = NULL;
    return t->n_rows++;
}

void cd_table_set(cd_table *t, int row, int col, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    free(t->cells[row * t->n_cols + col]);
    t->cells[row * t->n_cols + col] = strdup(buf);
}

void cd_table_set_number(cd_table *t, int row, int col, double v)
{
    if (isnan(v))
        cd_table_set(t, row, col, "%s", "");
    else
        cd_table_set(t, row, col, "%.6g", v);
}

static const char *cell(const cd_table *t, int r, int c)
{
    const char *s = t->cells[r * t->n_cols + c];
    return s ? s : "";
}

/* Markdown cell: pipes escaped, newlines flattened */
static void md_field(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '|')
            fputc('\\', f);
        fputc(*s == '\n' ? ' ' : *s, f);
    }
}

int cd_make_dir(const char *dir, char *err, size_t errlen)
{
    struct stat st;
    char parent[4096], *slash;
    /* the parents first, as mkdir -p */
    snprintf(parent, sizeof parent, "%s", dir);
    slash = strrchr(parent, '/');
    if (slash && slash != parent) {
        *slash = '\0';
        if (stat(parent, &st) != 0 && cd_make_dir(parent, err, errlen) != 0)
            return -1;
    }
    if (stat(dir, &st) == 0) {
        if (S_ISDIR(st.st_mode))
            return 0;
        snprintf(err, errlen, "%s: exists and is not a folder", dir);
        return -1;
    }
    if (mkdir(dir, 0777) != 0 && !(errno == EEXIST && stat(dir, &st) == 0 && S_ISDIR(st.st_mode))) {
        /* (another process of an MPI run may have made it a moment ago: that is fine) */
        snprintf(err, errlen, "%s: cannot create the output folder: %s", dir, strerror(errno));
        return -1;
    }
    return 0;
}

void cd_table_print_csv(const cd_table *t, FILE *f)
{
    lines(f, t->notes, "# ");
    lines(f, t->provenance, "# ");
    for (int c = 0; c < t->n_cols; c++) {
        cd_csv_write_field(f, t->head[c]);
        fputc(c + 1 < t->n_cols ? ',' : '\n', f);
    }
    for (int r = 0; r < t->n_rows; r++)
        for (int c = 0; c < t->n_cols; c++) {
            cd_csv_write_field(f, cell(t, r, c));
            fputc(c + 1 < t->n_cols ? ',' : '\n', f);
        }
}

void cd_table_print_md(const cd_table *t, FILE *f, const char *title)
{
    fprintf(f, "## %s\n\n", title);
    lines(f, t->notes, "- ");
    fputs(t->notes ? "\n|" : "|", f);
    for (int c = 0; c < t->n_cols; c++) {
        fputc(' ', f);
        md_field(f, t->head[c]);
        fputs(" |", f);
    }
    fputs("\n|", f);
    for (int c = 0; c < t->n_cols; c++)
        fputs("---|", f);
    fputc('\n', f);
    for (int r = 0; r < t->n_rows; r++) {
        fputc('|', f);
        for (int c = 0; c < t->n_cols; c++) {
            fputc(' ', f);
            md_field(f, cell(t, r, c));
            fputs(" |", f);
        }
        fputc('\n', f);
    }
}

void cd_table_print_text(const cd_table *t, FILE *f)
{
    int width[64];
    lines(f, t->notes, "# ");
    /* columns padded to their widest cell; the last one runs on */
    for (int c = 0; c < t->n_cols && c < 64; c++) {
        width[c] = (int)strlen(t->head[c]);
        for (int r = 0; r < t->n_rows; r++)
            if ((int)strlen(cell(t, r, c)) > width[c])
                width[c] = (int)strlen(cell(t, r, c));
    }
    for (int r = -1; r < t->n_rows; r++)
        for (int c = 0; c < t->n_cols && c < 64; c++) {
            const char *s = r < 0 ? t->head[c] : cell(t, r, c);
            if (c + 1 < t->n_cols)
                fprintf(f, "%-*s  ", width[c], s);
            else
                fprintf(f, "%s\n", s);
        }
}

int cd_table_write(const cd_table *t, const char *dir, const char *name, const char *title, char *err, size_t errlen)
{
    char path[4096];
    cd_atomic_file af;
    snprintf(path, sizeof path, "%s/%s.csv", dir, name);
    if (cd_atomic_open(&af, path, err, errlen) != 0)
        return -1;
    cd_table_print_csv(t, af.f);
    if (cd_atomic_commit(&af, err, errlen) != 0)
        return -1;
    snprintf(path, sizeof path, "%s/%s.md", dir, name);
    if (cd_atomic_open(&af, path, err, errlen) != 0)
        return -1;
    cd_table_print_md(t, af.f, title);
    return cd_atomic_commit(&af, err, errlen);
}

void cd_table_params(cd_table *t, const cd_case *c, const char *label)
{
    size_t n = cd_case_dump_params(c, NULL, 0);
    char *dump = malloc(n + 1);
    if (!dump)
        return;
    cd_case_dump_params(c, dump, n + 1);
    if (*cd_case_notes(c))
        cd_table_provenance(t, cd_case_notes(c)); /* keys given by their former names */
    cd_table_provenance(t, label);
    cd_table_provenance(t, dump);
    free(dump);
}

void cd_table_case_provenance(cd_table *t, const char *case_path, int n_overrides, const char *const *overrides)
{
    char err[512];
    cd_case *c = cd_case_load(case_path, n_overrides, overrides, err, sizeof err);
    if (!c) {
        cd_table_provenance(t, err);
        return;
    }
    cd_table_params(t, c, "resolved parameters of the base case:");
    cd_case_destroy(c);
}
