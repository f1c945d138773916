/* trace: CSV time series (see trace.h). */
#include "trace.h"

#include "atomic_file.h"
#include "csv.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct cd_trace {
    cd_atomic_file out;
    FILE *f; /* out.f */
    int *cols, n_cols, every;
    long count;
};

static void trace_free(cd_trace *tr)
{
    if (tr->f)
        cd_atomic_abort(&tr->out);
    free(tr->cols);
    free(tr);
}

int cd_trace_find_signal(const char *column, int n_sig, char (*names)[48], const char **units)
{
    size_t len = strlen(column);
    for (int i = 0; i < n_sig; i++)
        if (strcmp(names[i], column) == 0)
            return i;
    for (int i = 0; i < n_sig; i++) {
        size_t ln = strlen(names[i]);
        if (len > ln + 1 && strncmp(column, names[i], ln) == 0 && column[ln] == '_' && strcmp(column + ln + 1, units[i]) == 0)
            return i;
    }
    return -1;
}

static int select_columns(cd_trace *tr, const char *columns, int n_sig, char (*names)[48], const char **units, char *err,
                          size_t errlen)
{
    char *buf, *save = NULL;
    tr->cols = malloc((size_t)n_sig * sizeof(int));
    if (!tr->cols)
        return -1;
    if (!columns || strcmp(columns, "all") == 0) {
        for (int i = 0; i < n_sig; i++)
            tr->cols[i] = i;
        tr->n_cols = n_sig;
        return 0;
    }
    buf = strdup(columns);
    if (!buf)
        return -1;
    for (char *tok = strtok_r(buf, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save)) {
        int found = cd_trace_find_signal(tok, n_sig, names, units);
        if (found < 0 || tr->n_cols >= n_sig) {
            snprintf(err, errlen, "trace column '%s' is not a signal of this case (see `cutdrive simulate CASE --list-signals`)", tok);
            free(buf);
            return -1;
        }
        tr->cols[tr->n_cols++] = found;
    }
    free(buf);
    return 0;
}

cd_trace *cd_trace_open(const char *path, const char *columns, int every, int n_sig,
                        char (*names)[48], const char **units, char *err, size_t errlen)
{
    cd_trace *tr = calloc(1, sizeof *tr);
    if (!tr)
        return NULL;
    tr->every = every > 0 ? every : 1;
    if (select_columns(tr, columns, n_sig, names, units, err, errlen) != 0) {
        if (!err[0])
            snprintf(err, errlen, "out of memory");
        trace_free(tr);
        return NULL;
    }
    if (cd_atomic_open(&tr->out, path, err, errlen) != 0) {
        trace_free(tr);
        return NULL;
    }
    tr->f = tr->out.f;
    fprintf(tr->f, "t_s");
    for (int i = 0; i < tr->n_cols; i++) {
        char head[128];
        snprintf(head, sizeof head, "%s_%s", names[tr->cols[i]], units[tr->cols[i]]);
        fputc(',', tr->f);
        cd_csv_write_field(tr->f, head); /* element names may hold quotes and commas */
    }
    fputc('\n', tr->f);
    return tr;
}

int cd_trace_write(cd_trace *tr, double t, const double *sig, char *err, size_t errlen)
{
    if (tr->count++ % tr->every != 0)
        return 0;
    fprintf(tr->f, "%.7g", t);
    for (int i = 0; i < tr->n_cols; i++)
        fprintf(tr->f, ",%.9g", sig[tr->cols[i]]);
    if (fputc('\n', tr->f) == EOF) {
        snprintf(err, errlen, "%s: write failed: %s", tr->out.path, strerror(errno));
        return -1;
    }
    return 0;
}

int cd_trace_close(cd_trace *tr, const char *failure, char *err, size_t errlen)
{
    int rc;
    if (failure)
        fprintf(tr->f, "# run failed: %s\n", failure);
    rc = cd_atomic_commit(&tr->out, err, errlen);
    tr->f = NULL;
    trace_free(tr);
    return rc;
}
