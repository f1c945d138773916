/* fuzz_journal: libFuzzer target for the sweep journal (studies/journal.c): open a journal of
 * any content, append, reopen.
 *
 * Input: byte 0 chooses the jobs (1..16), byte 1 the figures per job (0..4), byte 2 bit 0 puts
 * the valid header of this study (hash 0x13) in front of the rest, which is the journal's
 * content. Invariants from journal.h: opening never fails on content (only on the file system),
 * restores at most n_jobs jobs, each done with n_keys values; the damage count and the restored
 * count cover the records; after the missing jobs are appended and the journal closed, a
 * reopen restores every job, finds no damage, and gives back exactly what was appended (values
 * bit for bit, NaN as NaN, warning and message texts with tabs and newlines flattened), and so
 * does cd_journal_read (the merge's reader).
 */
#include "fuzz_common.h"
#include "journal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HASH 0x13ULL

static void fill(cd_job_result *r, int index, int n_keys, unsigned salt)
{
    memset(r, 0, sizeof *r);
    r->done = 1;
    r->status = (int)(salt % 7) - 5; /* ok and failed statuses alike */
    r->wall_s = 0.25 * index;
    r->n_values = n_keys;
    for (int k = 0; k < n_keys; k++)
        r->values[k] = (salt + (unsigned)k) % 5 == 0 ? NAN : (double)index * 1.0e-3 + k / 3.0 - 1e300 * (k == 3);
    snprintf(r->message, sizeof r->message, "%s", salt % 3 ? "line\tone\nline two" : "");
    snprintf(r->warning, sizeof r->warning, "%s", salt % 2 ? "energy balance off" : "");
}

static int same_text(const char *journalled, const char *given)
{
    char flat[520];
    snprintf(flat, sizeof flat, "%s", given);
    for (char *c = flat; *c; c++)
        if (*c == '\t' || *c == '\n' || *c == '\r')
            *c = ' ';
    return strcmp(journalled, flat) == 0;
}

/* cd_journal_read's records against what was appended */
typedef struct read_back {
    const cd_job_result *want;
    int n_jobs, n_keys, records, wrong;
} read_back;

static void check_record(int index, const cd_job_result *r, void *ctx)
{
    read_back *b = ctx;
    b->records++;
    if (index < 0 || index >= b->n_jobs || r->status != b->want[index].status || r->n_values != b->n_keys) {
        b->wrong++;
        return;
    }
    for (int k = 0; k < b->n_keys; k++)
        if (!((isnan(r->values[k]) && isnan(b->want[index].values[k])) || r->values[k] == b->want[index].values[k]))
            b->wrong++;
}

int cd_fuzz_journal(const uint8_t *data, size_t size)
{
    const char *dir = cd_fuzz_dir("journal");
    cd_job_result res[16], want[16];
    cd_journal j;
    cd_journal_report rep;
    char err[1024], header[128];
    int n_jobs, n_keys, hn;
    if (!dir || size < 3 || size > 65536)
        return 0;
    n_jobs = 1 + data[0] % 16;
    n_keys = data[1] % 5;
    hn = snprintf(header, sizeof header, "cutdrive journal 2 %016llx %d %d\n", HASH, n_jobs, n_keys);
    {
        char *text = malloc(size + (size_t)hn);
        size_t n = 0;
        if (!text)
            return 0;
        if (data[2] & 1) {
            memcpy(text, header, (size_t)hn);
            n = (size_t)hn;
        }
        memcpy(text + n, data + 3, size - 3);
        n += size - 3;
        if (cd_fuzz_write(dir, "f.journal", text, n) != 0) {
            free(text);
            return 0;
        }
        free(text);
    }
    memset(res, 0, sizeof res);
    CD_FUZZ_CHECK(cd_journal_open(&j, dir, "f", HASH, NULL, n_jobs, n_keys, 0, res, &rep, err, sizeof err) == 0);
    if (!j.f)
        return 0;
    CD_FUZZ_CHECK(rep.restored >= 0 && rep.restored <= n_jobs && rep.damaged >= 0);
    for (int i = 0; i < n_jobs; i++) {
        if (res[i].done) {
            CD_FUZZ_CHECK(res[i].n_values == n_keys);
            want[i] = res[i];
            continue;
        }
        fill(&want[i], i, n_keys, (unsigned)(data[2] >> 1) + (unsigned)i);
        CD_FUZZ_CHECK(cd_journal_append(&j, i, &want[i]) == 0);
    }
    CD_FUZZ_CHECK(cd_journal_close(&j, err, sizeof err) == 0);
    /* reopen: everything back, nothing damaged */
    memset(res, 0, sizeof res);
    CD_FUZZ_CHECK(cd_journal_open(&j, dir, "f", HASH, NULL, n_jobs, n_keys, 0, res, &rep, err, sizeof err) == 0);
    CD_FUZZ_CHECK(rep.restored == n_jobs && rep.damaged == 0 && !rep.stale);
    for (int i = 0; i < n_jobs; i++) {
        CD_FUZZ_CHECK(res[i].done && res[i].status == want[i].status && res[i].n_values == n_keys);
        for (int k = 0; k < n_keys; k++)
            CD_FUZZ_CHECK((isnan(res[i].values[k]) && isnan(want[i].values[k])) || res[i].values[k] == want[i].values[k]);
        CD_FUZZ_CHECK(same_text(res[i].message, want[i].message) && same_text(res[i].warning, want[i].warning));
    }
    cd_journal_close(&j, err, sizeof err);
    /* read back as the merge of a sharded sweep reads it: the same header and records */
    {
        cd_journal_head head;
        read_back back = {want, n_jobs, n_keys, 0, 0};
        CD_FUZZ_CHECK(cd_journal_read(dir, "f", &head, check_record, &back, &rep, err, sizeof err) == 0);
        CD_FUZZ_CHECK(head.hash == HASH && head.n_jobs == n_jobs && head.n_keys == n_keys && !head.tag[0]);
        CD_FUZZ_CHECK(back.records == n_jobs && back.wrong == 0 && rep.damaged == 0);
    }
    /* a journal of another study: set aside, nothing restored */
    memset(res, 0, sizeof res);
    CD_FUZZ_CHECK(cd_journal_open(&j, dir, "f", HASH + 1, NULL, n_jobs, n_keys, 0, res, &rep, err, sizeof err) == 0);
    CD_FUZZ_CHECK(rep.restored == 0 && rep.stale);
    cd_journal_close(&j, err, sizeof err);
    {
        char old[4200];
        snprintf(old, sizeof old, "%s/f.journal.old", dir); /* not registered with the scratch directory */
        remove(old);
    }
    return 0;
}

#ifndef CD_FUZZ_REGRESS
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { return cd_fuzz_journal(data, size); }
#endif
