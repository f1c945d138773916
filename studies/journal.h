/* journal: the append-only record of a study's finished jobs, so that an interrupted sweep
 * resumes where it stopped, and only on exactly the inputs that made the records.
 *
 * DIR/NAME.journal starts with a header naming the study's hash (over the program version and
 * build id, the base case's resolved parameter set, the bytes of every data file it read, every job's
 * overrides and the figure keys), the build id and the caller's tag (a shard's: shard.h), then holds
 * one line per finished job, flushed as it finishes:
 *   CHECK  N  index  status  wall_s  value...  warning  message
 * tab-separated, N the number of fields from index on, CHECK sixteen hex digits of FNV-1a over
 * the rest of the line seeded with the study's hash. A record whose check, field count or any
 * field is wrong (junk, a line of another study, two records glued together, a line cut short
 * by a full disk or a kill) is damaged: its job runs again and the damage is reported. On open
 * the journal is rewritten with its good records only. A journal of another study (hash
 * differs) is copied to NAME.journal.old and the study starts over.
 *
 * The journal is locked (flock, exclusive) from open to close: a second run on the same folder
 * is refused instead of interleaving its records. Every write is checked; after a failed write
 * the journal stops (the next resume reruns what it lacks) and cd_journal_close reports it. */
#ifndef CUTDRIVE_JOURNAL_H
#define CUTDRIVE_JOURNAL_H

#include <stdio.h>

#include "runner.h"

typedef struct cd_journal {
    FILE *f; /* open and locked between cd_journal_open and cd_journal_close */
    int n_keys;
    unsigned long long hash;
    char path[4096];
    char write_error[512]; /* the first failed write, "" while all went well */
} cd_journal;

/* The study's hash: FNV-1a over inputs (cd_case_inputs_hash of the base case), the jobs' case
 * paths, overrides and replicate rules (of more than one run) and the figure keys. */
unsigned long long cd_jobs_hash(const cd_job *jobs, int n_jobs, const char *const *keys, int n_keys,
                                unsigned long long inputs);

/* What cd_journal_open found in an existing journal. */
typedef struct cd_journal_report {
    int restored;         /* jobs marked done from good records */
    int damaged;          /* records refused (their jobs run again) */
    int first_damaged[8]; /* the line numbers of the first few */
    int stale;            /* 1: the journal was of other inputs, set aside as .old */
} cd_journal_report;

/* Opens (or creates) DIR/NAME.journal, locks it, and marks the jobs of its good records as done
 * in results[] (fresh: starts over, restoring nothing). Either way the journal is then rewritten
 * with the records of results[] marked done, so a caller that holds every result (the merge of
 * a sharded sweep) writes a whole journal with fresh. tag: one more part of the header, a line
 * of text without line breaks that says what else the records belong to (a shard of the study:
 * shard.h), or NULL; a journal whose tag differs is of other inputs. 0, or -1 with a message
 * (the journal is locked by another run, is not a regular file, or cannot be written). */
int cd_journal_open(cd_journal *j, const char *dir, const char *name, unsigned long long hash, const char *tag, int n_jobs,
                    int n_keys, int fresh, cd_job_result *results, cd_journal_report *rep, char *err, size_t errlen);
/* Appends a record; 0, or -1 (the error is kept in write_error; later appends do nothing). */
int cd_journal_append(cd_journal *j, int index, const cd_job_result *r);
/* Unlocks and closes (a no-op when not open). 0, or -1 with a message when any write failed. */
int cd_journal_close(cd_journal *j, char *err, size_t errlen);
/* ---- reading a journal another run wrote (the merge of a sharded sweep) */

#define CD_JOURNAL_MAX_TAG 4096

/* What a journal's header says. */
typedef struct cd_journal_head {
    unsigned long long hash;
    int n_jobs, n_keys;
    char build[64]; /* the build id, "" when the header has none */
    char tag[CD_JOURNAL_MAX_TAG]; /* "" when none */
} cd_journal_head;

/* Called for each good record, in file order (a job recorded twice comes twice). */
typedef void (*cd_journal_record_fn)(int index, const cd_job_result *r, void *ctx);

/* Reads DIR/NAME.journal without changing it, under a shared lock (so never while a run holds
 * it): its header into *head and, when on_record is not NULL, each good record to on_record
 * (damaged ones counted in rep, which may then be NULL otherwise). 0; or -1 with a message: no
 * journal, not a regular file, not a journal's header, locked by a run that is still going. */
int cd_journal_read(const char *dir, const char *name, cd_journal_head *head, cd_journal_record_fn on_record, void *ctx,
                    cd_journal_report *rep, char *err, size_t errlen);

/* The report as one line ("3 damaged records (lines 4, 7, 9) ignored: those cases run again"). */
void cd_journal_report_line(const cd_journal_report *rep, char *buf, size_t len);

#endif
