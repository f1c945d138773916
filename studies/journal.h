/* journal: the append-only record of a study's finished jobs, so that an interrupted sweep or
 * optimisation resumes where it stopped. DIR/NAME.journal holds a header line naming the study's
 * hash (its jobs and figures), then one tab-separated line per finished job, flushed as it
 * finishes: "index status wall_s value... message". A journal of another study (hash differs) is
 * set aside as NAME.journal.old and the study starts over. */
#ifndef CUTDRIVE_JOURNAL_H
#define CUTDRIVE_JOURNAL_H

#include <stdio.h>

#include "runner.h"

typedef struct cd_journal {
    FILE *f;
    int n_keys;
} cd_journal;

/* FNV-1a over the jobs' case paths and overrides and the figure keys. */
unsigned long long cd_jobs_hash(const cd_job *jobs, int n_jobs, const char *const *keys, int n_keys);
/* Opens (or creates) the journal and marks the jobs it records as done in results[].
 * *n_restored: how many. 0 or -1 with a message. */
int cd_journal_open(cd_journal *j, const char *dir, const char *name, unsigned long long hash, int n_jobs, int n_keys,
                    cd_job_result *results, int *n_restored, char *err, size_t errlen);
void cd_journal_append(cd_journal *j, int index, const cd_job_result *r);
void cd_journal_close(cd_journal *j);

#endif
