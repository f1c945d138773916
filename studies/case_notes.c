/* case_notes: what loading a case noted without refusing it (cd_case_notes: keys given by their
 * former names), printed once per command on standard error. */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "cutdrive.h"
#include "runner.h"

void cd_print_case_notes(const char *command, const cd_case *c)
{
    const char *s = c ? cd_case_notes(c) : "";
    while (*s) {
        const char *nl = strchr(s, '\n');
        int len = nl ? (int)(nl - s) : (int)strlen(s);
        fprintf(stderr, "cutdrive %s: note: %.*s\n", command, len, s);
        s += len + (nl ? 1 : 0);
    }
}

void cd_print_job_notes(const char *command, const cd_job *job)
{
    const char *over[CD_JOB_MAX_OVERRIDES];
    char err[256];
    cd_case *c;
    for (int i = 0; i < job->n_overrides; i++)
        over[i] = job->overrides[i];
    c = cd_case_load(job->case_path, job->n_overrides, over, err, sizeof err);
    cd_print_case_notes(command, c); /* (a case that does not load is reported by its run) */
    cd_case_destroy(c);
}
