/* csv: numeric tables with a header row (see csv.h). No global mutable state, no printing. */
#include "csv.h"

#include "text.h"

#include "input_file.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    if (!err || errlen == 0)
        return;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

static char *dup_n(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (!d)
        return NULL;
    memcpy(d, s, n);
    d[n] = '\0';
    return d;
}

static int is_blank(char c) { return c == ' ' || c == '\t'; }


/* Parses a trimmed field as a finite double (text.h's one rule, in a table's words). 0 ok, -1
 * with reason in why. */
static int parse_field(const char *s, double *out, char *why, size_t whylen)
{
    cd_num_parse r = cd_text_plain_number(s);
    switch (r.verdict) {
    case CD_NUM_OK:
        *out = r.value;
        return 0;
    case CD_NUM_EMPTY: set_err(why, whylen, "empty field"); break;
    case CD_NUM_NAN_INF: set_err(why, whylen, "'%.40s': NaN and Inf are not allowed", s); break;
    case CD_NUM_UNIT:
        set_err(why, whylen, "'%.40s': units are not accepted; put the unit in the column name or a '#' comment", s);
        break;
    case CD_NUM_LOCALE: set_err(why, whylen, "'%.40s' could not be converted (non-C locale?)", s); break;
    case CD_NUM_RANGE: set_err(why, whylen, "'%.40s' is out of the range of a double", s); break;
    case CD_NUM_HEX:
    case CD_NUM_NONE:
    case CD_NUM_DECIMAL_COMMA:
    case CD_NUM_TRAILING: set_err(why, whylen, "'%.40s' is not a number", s); break;
    }
    return -1;
}

/* Splits line (modified in place) at commas into trimmed fields; returns the count, or stores at
 * most max pointers and returns the full count. */
static size_t split_fields(char *line, char **fields, size_t max)
{
    size_t n = 0;
    char *s = line;
    for (;;) {
        char *comma = strchr(s, ',');
        char *b = s, *e;
        if (comma)
            *comma = '\0';
        while (is_blank(*b))
            b++;
        e = b + strlen(b);
        while (e > b && is_blank(e[-1]))
            e--;
        *e = '\0';
        if (n < max)
            fields[n] = b;
        n++;
        if (!comma)
            return n;
        s = comma + 1;
    }
}

static size_t count_commas(const char *s, size_t n)
{
    size_t c = 0, i;
    for (i = 0; i < n; i++)
        if (s[i] == ',')
            c++;
    return c;
}

void cd_csv_free(cd_csv *t)
{
    size_t i;
    if (!t)
        return;
    if (t->names)
        for (i = 0; i < t->n_cols; i++)
            free(t->names[i]);
    free(t->names);
    free(t->data);
    free(t->line_of_row);
    free(t->path);
    memset(t, 0, sizeof *t);
}

/* Parses len bytes of text (may contain NULs, which are errors). */
static int parse_buffer(const char *name, const char *text, size_t len, cd_csv *out, char *err,
                        size_t errlen)
{
    const char *s = text, *end = text + len;
    int lineno = 0, header_line = 0;
    size_t cap_rows = 0;
    char *line = NULL;
    size_t line_cap = 0;
    char **fields = NULL;
    char why[256];

    memset(out, 0, sizeof *out);
    out->path = dup_n(name, strlen(name));
    if (!out->path)
        goto oom;
    if (len >= 3 && (unsigned char)s[0] == 0xEF && (unsigned char)s[1] == 0xBB &&
        (unsigned char)s[2] == 0xBF)
        s += 3; /* UTF-8 byte order mark (spreadsheet "CSV UTF-8" exports), as params.c does */

    while (s < end) {
        const char *nl = memchr(s, '\n', (size_t)(end - s));
        const char *le = nl ? nl : end;
        size_t n = (size_t)(le - s), i, nf;
        const char *b;
        lineno++;
        if (n > 0 && s[n - 1] == '\r')
            n--;
        for (i = 0; i < n; i++) {
            unsigned char c = (unsigned char)s[i];
            if (c == 0 || (c < 0x20 && c != '\t') || c == 0x7f) {
                set_err(err, errlen, "%s:%d: control character 0x%02X in column %zu (binary file?)",
                        name, lineno, c, i + 1);
                goto fail;
            }
        }
        b = s;
        while (b < s + n && is_blank(*b))
            b++;
        if (b == s + n || *b == '#') {
            s = nl ? nl + 1 : end;
            continue;
        }
        if (n + 1 > line_cap) {
            char *nlb = realloc(line, n + 1);
            if (!nlb)
                goto oom;
            line = nlb;
            line_cap = n + 1;
        }
        memcpy(line, s, n);
        line[n] = '\0';
        s = nl ? nl + 1 : end;

        if (!header_line) {
            size_t c, k, numeric = 0;
            double dummy;
            nf = count_commas(line, n) + 1;
            header_line = lineno;
            out->names = calloc(nf, sizeof *out->names);
            fields = calloc(nf, sizeof *fields);
            if (!out->names || !fields)
                goto oom;
            split_fields(line, fields, nf);
            for (c = 0; c < nf; c++)
                if (parse_field(fields[c], &dummy, why, sizeof why) == 0)
                    numeric++;
            if (numeric == nf) {
                set_err(err, errlen,
                        "%s:%d: no header: the first line that is not a comment must name the "
                        "columns, found numbers",
                        name, lineno);
                goto fail;
            }
            for (c = 0; c < nf; c++) {
                if (!*fields[c]) {
                    set_err(err, errlen, "%s:%d: column %zu: empty column name in the header", name,
                            lineno, c + 1);
                    goto fail;
                }
                for (k = 0; k < c; k++)
                    if (strcmp(fields[k], fields[c]) == 0) {
                        set_err(err, errlen,
                                "%s:%d: column '%s': duplicate column name (columns %zu and %zu)",
                                name, lineno, fields[c], k + 1, c + 1);
                        goto fail;
                    }
                out->names[c] = dup_n(fields[c], strlen(fields[c]));
                if (!out->names[c])
                    goto oom;
                out->n_cols = c + 1;
            }
            continue;
        }

        nf = split_fields(line, fields, out->n_cols);
        if (nf != out->n_cols) {
            set_err(err, errlen, "%s:%d: row has %zu fields, the header (line %d) has %zu columns%s",
                    name, lineno, nf, header_line, out->n_cols,
                    nf > out->n_cols ? " (decimal commas? use '.')" : "");
            goto fail;
        }
        if (out->n_rows == cap_rows) {
            size_t ncap = cap_rows ? cap_rows * 2 : 64;
            double *nd = realloc(out->data, ncap * out->n_cols * sizeof *nd);
            int *nlr;
            if (!nd)
                goto oom;
            out->data = nd;
            nlr = realloc(out->line_of_row, ncap * sizeof *nlr);
            if (!nlr)
                goto oom;
            out->line_of_row = nlr;
            cap_rows = ncap;
        }
        for (i = 0; i < nf; i++) {
            double v;
            if (parse_field(fields[i], &v, why, sizeof why)) {
                set_err(err, errlen, "%s:%d: column '%s': %s", name, lineno, out->names[i], why);
                goto fail;
            }
            out->data[out->n_rows * out->n_cols + i] = v;
        }
        out->line_of_row[out->n_rows] = lineno;
        out->n_rows++;
    }
    if (!header_line) {
        set_err(err, errlen, "%s:%d: no header line (the file is empty or has only comments and "
                             "blank lines)",
                name, lineno > 0 ? lineno : 1);
        goto fail;
    }
    free(line);
    free(fields);
    return 0;

oom:
    set_err(err, errlen, "%s:%d: out of memory", name, lineno);
fail:
    free(line);
    free(fields);
    cd_csv_free(out);
    return -1;
}

int cd_csv_parse(const char *name, const char *text, cd_csv *out, char *err, size_t errlen)
{
    if (!out)
        return -1;
    if (!name)
        name = "<string>";
    if (!text) {
        memset(out, 0, sizeof *out);
        set_err(err, errlen, "%s: no text", name);
        return -1;
    }
    return parse_buffer(name, text, strlen(text), out, err, errlen);
}

/* Tables larger than this are refused, so a device file cannot exhaust memory. */
#define CD_CSV_MAX_FILE (256u << 20)

int cd_csv_read(const char *path, cd_csv *out, char *err, size_t errlen)
{
    char *buf = NULL, why[256];
    size_t n = 0;
    int rc;
    if (!out)
        return -1;
    memset(out, 0, sizeof *out);
    if (!path) {
        set_err(err, errlen, "cd_csv_read: no path");
        return -1;
    }
    if (cd_read_input(path, CD_CSV_MAX_FILE, &buf, &n, why, sizeof why) != 0) {
        set_err(err, errlen, "%s: cannot read CSV file: %s", path, why);
        return -1;
    }
    rc = parse_buffer(path, buf, n, out, err, errlen);
    free(buf);
    return rc;
}

void cd_csv_write_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\r\n")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
    }
    fputc('"', f);
}

int cd_csv_column(const cd_csv *t, const char *name)
{
    size_t i;
    if (!t || !name)
        return -1;
    for (i = 0; i < t->n_cols; i++)
        if (strcmp(t->names[i], name) == 0)
            return (int)i;
    return -1;
}

int cd_csv_require_column(const cd_csv *t, const char *name, char *err, size_t errlen)
{
    int c = cd_csv_column(t, name);
    char cols[256];
    size_t used = 0, i;
    if (c >= 0)
        return c;
    cols[0] = '\0';
    for (i = 0; t && i < t->n_cols; i++) {
        int w = snprintf(cols + used, sizeof cols - used, "%s%s", i ? ", " : "", t->names[i]);
        if (w < 0 || (size_t)w >= sizeof cols - used)
            break;
        used += (size_t)w;
    }
    set_err(err, errlen, "%s: column '%s' not found (columns: %s)",
            t && t->path ? t->path : "?", name ? name : "?", cols);
    return -1;
}
