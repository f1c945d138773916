/* result_table: the report tables of sweeps and optimisations, written as CSV (for programs)
 * and Markdown (for reports), both atomically into an output folder. Cells are text. */
#ifndef CUTDRIVE_RESULT_TABLE_H
#define CUTDRIVE_RESULT_TABLE_H

#include <stddef.h>
#include <stdio.h>

typedef struct cd_table {
    int n_cols, n_rows, cap;
    char (*head)[64];
    char **cells; /* n_rows * n_cols, owned */
    char *notes;      /* lines shown above the table: '#' lines in CSV, a list in Markdown */
    char *provenance; /* lines for the CSV header only (the resolved parameter set) */
} cd_table;

int cd_table_init(cd_table *t, int n_cols);
void cd_table_free(cd_table *t);
void cd_table_head(cd_table *t, int col, const char *name);
int cd_table_add_row(cd_table *t); /* the new row's index, or -1 */
/* A note line above the table (program version, case, settings). */
void cd_table_note(cd_table *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Multi-line text for the CSV header (each line prefixed '# '). */
void cd_table_provenance(cd_table *t, const char *text);
void cd_table_set(cd_table *t, int row, int col, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
/* A number as the tables print it (%.6g; "" for NaN). */
void cd_table_set_number(cd_table *t, int row, int col, double v);
/* The table onto a stream: CSV (notes and provenance as '# ' lines), Markdown (title as the
 * heading, notes as a list) or text (notes as '# ' lines, columns padded to line up; at most 64). */
void cd_table_print_csv(const cd_table *t, FILE *f);
void cd_table_print_md(const cd_table *t, FILE *f, const char *title);
void cd_table_print_text(const cd_table *t, FILE *f);
/* DIR/NAME.csv and DIR/NAME.md (title as the Markdown heading). 0 or -1 with a message. */
int cd_table_write(const cd_table *t, const char *dir, const char *name, const char *title, char *err, size_t errlen);
/* Adds the resolved parameter set of a loaded case, after a label line, to the CSV header. */
struct cd_case;
void cd_table_params(cd_table *t, const struct cd_case *c, const char *label);
/* The same for a case path with overrides (loaded for the purpose); a case that
 * does not load adds its error instead. */
void cd_table_case_provenance(cd_table *t, const char *case_path, int n_overrides, const char *const *overrides);
/* Creates DIR (and its parents) if missing. 0 or -1 with a message. */
int cd_make_dir(const char *dir, char *err, size_t errlen);

#endif
