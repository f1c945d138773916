/* csv: numeric tables with a header row, for lacing, load profiles and motor catalogues.
 *
 * Format: lines starting with '#' and blank lines are ignored; the first other line is the header
 * (column names, comma separated, trimmed); every further line has exactly as many fields, each
 * a finite number parsed in the C locale with an end-pointer check (strtod). CRLF accepted.
 * Errors name the file, line and column: "FILE:LINE: column 'NAME': what is wrong".
 */
#ifndef CUTDRIVE_CSV_H
#define CUTDRIVE_CSV_H

#include <stddef.h>
#include <stdio.h>

typedef struct cd_csv {
    size_t n_rows, n_cols;
    char **names;  /* n_cols column names (owned) */
    double *data;  /* row-major n_rows * n_cols (owned) */
    int *line_of_row; /* source line number of each row, for messages (owned) */
    char *path;    /* copy of the file name (owned) */
} cd_csv;

/* Reads path into *out (zeroed first). 0 ok, -1 error with message. */
int cd_csv_read(const char *path, cd_csv *out, char *err, size_t errlen);
/* Same from memory; name is used in messages. */
int cd_csv_parse(const char *name, const char *text, cd_csv *out, char *err, size_t errlen);
/* Writes s as one CSV field: quoted (quotes doubled, line breaks flattened to spaces) when it
 * holds a comma, a quote or a line break; as it is otherwise. */
void cd_csv_write_field(FILE *f, const char *s);
void cd_csv_free(cd_csv *t); /* frees members, leaves *t zeroed; NULL is a no-op */
/* Index of the named column (exact match, case-sensitive), or -1. */
int cd_csv_column(const cd_csv *t, const char *name);
/* Like cd_csv_column but an absent column is an error naming the file. */
int cd_csv_require_column(const cd_csv *t, const char *name, char *err, size_t errlen);
static inline double cd_csv_at(const cd_csv *t, size_t row, size_t col)
{
    return t->data[row * t->n_cols + col];
}

#endif
