/* journal: resumable record of finished jobs (see journal.h). */
#include "journal.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static unsigned long long fnv(unsigned long long h, const char *s)
{
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ULL;
    return (h ^ 0xff) * 1099511628211ULL; /* a separator, so "ab"+"c" differs from "a"+"bc" */
}

unsigned long long cd_jobs_hash(const cd_job *jobs, int n_jobs, const char *const *keys, int n_keys)
{
    unsigned long long h = 14695981039346656037ULL;
    for (int i = 0; i < n_jobs; i++) {
        h = fnv(h, jobs[i].case_path);
        for (int k = 0; k < jobs[i].n_overrides; k++)
            h = fnv(h, jobs[i].overrides[k]);
    }
    for (int k = 0; k < n_keys; k++)
        h = fnv(h, keys[k]);
    return h;
}

static void restore_line(char *line, int n_jobs, int n_keys, cd_job_result *results, int *n_restored)
{
    char *save = NULL, *tok = strtok_r(line, "\t\n", &save);
    cd_job_result r;
    long index;
    memset(&r, 0, sizeof r);
    if (!tok)
        return;
    index = strtol(tok, NULL, 10);
    if (index < 0 || index >= n_jobs || !(tok = strtok_r(NULL, "\t\n", &save)))
        return;
    r.status = (int)strtol(tok, NULL, 10);
    if (!(tok = strtok_r(NULL, "\t\n", &save)))
        return;
    r.wall_s = strtod(tok, NULL);
    r.n_values = n_keys;
    for (int k = 0; k < n_keys; k++) {
        if (!(tok = strtok_r(NULL, "\t\n", &save)))
            return; /* a line cut short by the interruption: run that job again */
        r.values[k] = strcmp(tok, "nan") == 0 ? NAN : strtod(tok, NULL);
    }
    tok = strtok_r(NULL, "\n", &save);
    if (!tok) /* every line ends with its message field (possibly "-"): without it, cut short */
        return;
    snprintf(r.message, sizeof r.message, "%s", strcmp(tok, "-") == 0 ? "" : tok);
    r.done = 1;
    if (!results[index].done)
        (*n_restored)++;
    results[index] = r;
}

int cd_journal_open(cd_journal *j, const char *dir, const char *name, unsigned long long hash, int n_jobs, int n_keys,
                    cd_job_result *results, int *n_restored, char *err, size_t errlen)
{
    char path[4096], line[8192];
    FILE *f;
    int same = 0;
    snprintf(path, sizeof path, "%s/%s.journal", dir, name);
    j->n_keys = n_keys;
    *n_restored = 0;
    f = fopen(path, "r");
    if (f) {
        unsigned long long h = 0;
        int nj = 0, nk = 0;
        long complete = 0; /* bytes up to the last complete line */
        if (fgets(line, sizeof line, f) && sscanf(line, "cutdrive journal %llx %d %d", &h, &nj, &nk) == 3 && h == hash &&
            nj == n_jobs && nk == n_keys) {
            same = 1;
            complete = ftell(f);
            while (fgets(line, sizeof line, f))
                if (strchr(line, '\n')) { /* a complete line */
                    restore_line(line, n_jobs, n_keys, results, n_restored);
                    complete = ftell(f);
                }
        }
        fclose(f);
        /* an interruption may have cut the last line short: drop it, or the next record would be
         * glued onto it */
        if (same && truncate(path, complete) != 0) {
            snprintf(err, errlen, "%s: cannot trim the journal's unfinished line: %s", path, strerror(errno));
            return -1;
        }
        if (!same) {
            char old[4200];
            snprintf(old, sizeof old, "%s.old", path);
            rename(path, old);
        }
    }
    j->f = fopen(path, same ? "a" : "w");
    if (!j->f) {
        snprintf(err, errlen, "%s: cannot write the journal: %s", path, strerror(errno));
        return -1;
    }
    if (!same) {
        fprintf(j->f, "cutdrive journal %llx %d %d\n", hash, n_jobs, n_keys);
        fflush(j->f);
    }
    return 0;
}

void cd_journal_append(cd_journal *j, int index, const cd_job_result *r)
{
    if (!j->f)
        return;
    fprintf(j->f, "%d\t%d\t%.6g", index, r->status, r->wall_s);
    for (int k = 0; k < j->n_keys; k++) {
        if (isnan(r->values[k]))
            fprintf(j->f, "\tnan");
        else
            fprintf(j->f, "\t%.17g", r->values[k]);
    }
    {
        char msg[512];
        snprintf(msg, sizeof msg, "%s", r->message[0] ? r->message : "-");
        for (char *c = msg; *c; c++)
            if (*c == '\t' || *c == '\n')
                *c = ' ';
        fprintf(j->f, "\t%s\n", msg);
    }
    fflush(j->f);
}

void cd_journal_close(cd_journal *j)
{
    if (j->f)
        fclose(j->f);
    j->f = NULL;
}
