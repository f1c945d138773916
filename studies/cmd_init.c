/* cmd_init: `cutdrive init machine-a|machine-b DIR [--force]` — a commented starting point for a
 * new machine: every file a case of that machine needs, with the shipped machine's values.
 *
 * The files come from the shipped data compiled into the program (embedded_data.h), so an
 * installed program needs no source tree. Each INI file is the shipped one, line for line, with
 * a header saying whose values they are and, above every key, the parameter catalogue's unit,
 * meaning and MODELS.md place. The shipped comments stay: they give each number's source or
 * reason ("[A]", "Table 3", "calibrated", "not published: chosen from ..."), which is what a new
 * machine's data must give for its own numbers (STYLE.md), and no rule tells a source from a
 * remark reliably enough to drop the one and keep the other. Values are never rewritten, so the
 * written cases run exactly as the shipped ones. Tables (lacing.csv) are copied as they are;
 * the published targets are not written (a new machine has none). */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "atomic_file.h"
#include "cli.h"
#include "commands.h"
#include "cutdrive.h"
#include "embedded_data.h"
#include "param_catalogue.h"
#include "result_table.h"

/* The machines init writes: the embedded data set ("SET/NAME" files), whose values they are and
 * the cases among them. */
static const struct machine_kind {
    const char *kind, *set, *whose, *cases[2];
} kinds[] = {
    {"machine-a", "r130", "the R-130 (MODELS.md A)", {"startup.ini", "cutting.ini"}},
    {"machine-b", "hybrid", "the hybrid drive of [B] (MODELS.md B)", {"steady.ini", "shock.ini"}},
};

#define N_KINDS (sizeof kinds / sizeof kinds[0])

/* The file's name in DIR, or NULL when the embedded file is not of set. */
static const char *name_in_set(const cd_embedded_file *ef, const char *set)
{
    size_t n = strlen(set);
    return strncmp(ef->name, set, n) == 0 && ef->name[n] == '/' ? ef->name + n + 1 : NULL;
}

static int is_ini(const char *name)
{
    size_t n = strlen(name);
    return n > 4 && strcmp(name + n - 4, ".ini") == 0;
}

/* The key of a "key = value" line (trimmed, into key), 1; 0 for any other line. A section
 * header's name goes into section. */
static int key_of_line(const char *line, size_t len, char *section, size_t seclen, char *key, size_t keylen)
{
    size_t i = 0, end;
    while (i < len && (line[i] == ' ' || line[i] == '\t'))
        i++;
    if (i == len || line[i] == ';' || line[i] == '#')
        return 0;
    if (line[i] == '[') {
        size_t close = i + 1;
        while (close < len && line[close] != ']')
            close++;
        while (++i < close && line[i] == ' ')
            ;
        for (end = close; end > i && line[end - 1] == ' '; end--)
            ;
        snprintf(section, seclen, "%.*s", (int)(end - i), line + i);
        return 0;
    }
    for (end = i; end < len && line[end] != '='; end++)
        ;
    if (end == len)
        return 0;
    while (end > i && (line[end - 1] == ' ' || line[end - 1] == '\t'))
        end--;
    snprintf(key, keylen, "%.*s", (int)(end - i), line + i);
    return strcmp(key, "include") != 0;
}

/* The shipped INI text with the header and a catalogue line above every key. */
static void write_commented(FILE *f, const char *text, const struct machine_kind *m)
{
    char section[256] = "", key[256];
    fprintf(f,
            "; Written by `cutdrive init %s` (cutdrive %s): a starting point for a new machine.\n"
            "; The values are those of %s; replace them with your machine's.\n"
            "; The comments after a value are that machine's sources and reasons for it: give your own\n"
            "; beside yours. Above each key: its unit, meaning and MODELS.md place (docs/parameters.md);\n"
            "; `cutdrive params CASE.ini` lists every key a case resolves, the defaults of the keys left\n"
            "; out included.\n"
            ";\n",
            m->kind, cd_version(), m->whose);
    while (*text) {
        size_t len = strcspn(text, "\n");
        if (key_of_line(text, len, section, sizeof section, key, sizeof key)) {
            const cd_param_doc *doc = cd_param_doc_find(section, key);
            if (doc)
                fprintf(f, "; %s [%s]: %s%s%s%s\n", key, doc->unit, doc->meaning, doc->models[0] ? " (MODELS.md " : "",
                        doc->models, doc->models[0] ? ")" : "");
            else
                fprintf(f, "; %s: (not in the parameter catalogue)\n", key);
        }
        fwrite(text, 1, len, f);
        fputc('\n', f);
        text += len + (text[len] == '\n');
    }
}

static int write_file(const char *dir, const char *name, const cd_embedded_file *ef, const struct machine_kind *m)
{
    char path[4096], err[1024];
    cd_atomic_file af;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (cd_atomic_open(&af, path, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive init: %s\n", err);
        return -1;
    }
    if (is_ini(name))
        write_commented(af.f, ef->text, m);
    else
        fwrite(ef->text, 1, ef->size, af.f);
    if (cd_atomic_commit(&af, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive init: %s\n", err);
        return -1;
    }
    return 0;
}

int cd_cmd_init(int argc, char **argv)
{
    const char *kind = NULL, *dir = NULL;
    const struct machine_kind *m = NULL;
    int force = 0, n_written = 0;
    char err[1024];

    cd_cli_parser p;
    const char *word;
    int o;
    cd_cli_begin(&p, "init", argc, argv);
    while ((o = cd_cli_next(&p, &word)) != CD_CLI_END) {
        if (o == CD_CLI_STOP)
            return p.status;
        if (o == CD_CLI_WORD) {
            if (kind && dir) {
                fprintf(stderr, "cutdrive init: unexpected argument '%s' (see cutdrive init --help)\n", word);
                return 2;
            }
            *(kind ? &dir : &kind) = word;
            continue;
        }
        switch ((cd_init_option)o) {
        case CD_OPT_INIT_FORCE:
            force = 1;
            break;
        }
    }
    if (!kind || !dir) {
        fprintf(stderr, "cutdrive init: %s (see cutdrive init --help)\n", kind ? "no folder given" : "no machine given (machine-a or machine-b)");
        return 2;
    }
    for (size_t k = 0; k < N_KINDS; k++)
        if (strcmp(kinds[k].kind, kind) == 0)
            m = &kinds[k];
    if (!m) {
        fprintf(stderr, "cutdrive init: unknown machine '%s' (machine-a: the inverter drive of MODELS.md A, machine-b: the "
                        "hybrid drive of MODELS.md B)\n", kind);
        return 2;
    }
    if (cd_make_dir(dir, err, sizeof err) != 0) {
        fprintf(stderr, "cutdrive init: %s\n", err);
        return 2;
    }
    /* every file is checked before any is written: a refused init leaves DIR as it was */
    for (size_t i = 0; i < cd_n_embedded_files && !force; i++) {
        const char *name = name_in_set(&cd_embedded_files[i], m->set);
        char path[4096];
        struct stat st;
        snprintf(path, sizeof path, "%s/%s", dir, name ? name : "");
        if (name && lstat(path, &st) == 0) {
            fprintf(stderr, "cutdrive init: %s exists: nothing written (--force overwrites it)\n", path);
            return 2;
        }
    }
    for (size_t i = 0; i < cd_n_embedded_files; i++) {
        const char *name = name_in_set(&cd_embedded_files[i], m->set);
        if (!name)
            continue;
        if (write_file(dir, name, &cd_embedded_files[i], m) != 0)
            return 2;
        n_written++;
    }
    printf("cutdrive init: %d files with the values of %s written into %s; its cases: cutdrive simulate %s/%s, %s/%s\n",
           n_written, m->whose, dir, dir, m->cases[0], dir, m->cases[1]);
    return 0;
}
