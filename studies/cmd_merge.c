/* cmd_merge: `cutdrive merge --out DIR SHARD_DIR...` — the shards of one sweep (`cutdrive sweep
 * STUDY --out SHARD_DIR --shard I/N`, shard.h) joined into the study's table.
 *
 * The shards' journals say which shard of which study each holds. The merge refuses shards that
 * do not make up one study exactly (of another study, base case, inputs or build; a shard
 * missing, given twice or unfinished), then loads the study again from the path they recorded
 * and writes DIR/sweep.csv and .md with the sweep's own table writer (sweep_plan.h) and every
 * case's journalled result: the bytes an unsharded sweep writes. The study must still be what
 * the shards were made from (the journal's hash: the same inputs give the same table header).
 * DIR also gets the whole journal, so it is the folder an unsharded sweep leaves: a sweep run
 * on it finds every case done. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "commands.h"
#include "journal.h"
#include "result_table.h"
#include "runner.h"
#include "shard.h"
#include "sweep_plan.h"
#include "text.h"

/* What the merge keeps of each shard's journal header (the paths are compared with the first's
 * as they are read, not kept: a job array may have many shards). */
typedef struct shard_dir {
    const char *dir;
    cd_shard shard;
    unsigned long long hash, inputs;
    int n_jobs, n_keys;
} shard_dir;

typedef struct merge_ctx {
    cd_job_result *res;
    int n;
    const cd_shard *shard;
    int foreign; /* the first record of a case that is not the shard's, or -1 */
} merge_ctx;

static void take(int index, const cd_job_result *r, void *ctx)
{
    merge_ctx *x = ctx;
    if (index >= x->n || !cd_shard_has(x->shard, index)) {
        if (x->foreign < 0)
            x->foreign = index;
        return;
    }
    x->res[index] = *r;
}

/* --out DIR and the shards' folders (into dirs[], as many as argc). 0, or -1 with *status. */
static int parse_args(int argc, char **argv, const char **out, const char **dirs, int *n_dirs, int *replicates, int *status)
{
    cd_cli_parser p;
    const char *v;
    int o;
    *status = 2;
    *out = NULL;
    *n_dirs = 0;
    cd_cli_begin(&p, "merge", argc, argv);
    while ((o = cd_cli_next(&p, &v)) != CD_CLI_END) {
        if (o == CD_CLI_STOP) {
            *status = p.status;
            return -1;
        }
        if (o == CD_CLI_WORD) {
            dirs[(*n_dirs)++] = v;
            continue;
        }
        switch ((cd_merge_option)o) {
        case CD_OPT_MERGE_OUT:
            *out = v;
            break;
        case CD_OPT_MERGE_REPLICATES:
            if (cd_text_int(v, 1, CD_MAX_REPLICATES, replicates) != 0) {
                fprintf(stderr, "cutdrive merge: --replicates needs 1..%d\n", CD_MAX_REPLICATES);
                return -1;
            }
            break;
        }
    }
    if (!*out || *n_dirs == 0) {
        cd_cli_print_usage(stderr, p.cmd);
        return -1;
    }
    return 0;
}

/* Each shard's header, checked against the first shard's: the same cut, study, base case,
 * build, inputs and cases. first: the first shard's tag. 0, or -1 with a message. */
static int read_heads(shard_dir *sd, int n_dirs, cd_shard_info *first, char *build, size_t buildlen, char *err, size_t errlen)
{
    for (int i = 0; i < n_dirs; i++) {
        cd_journal_head head;
        cd_shard_info info;
        const shard_dir *a = &sd[0];
        if (cd_journal_read(sd[i].dir, "sweep", &head, NULL, NULL, NULL, err, errlen) != 0)
            return -1;
        if (!head.tag[0] || cd_shard_tag_read(head.tag, &info) != 0) {
            snprintf(err, errlen, "%s holds no shard of a sweep (its journal was not written by cutdrive sweep --shard I/N)", sd[i].dir);
            return -1;
        }
        sd[i].shard = info.shard;
        sd[i].hash = head.hash;
        sd[i].inputs = info.inputs;
        sd[i].n_jobs = head.n_jobs;
        sd[i].n_keys = head.n_keys;
        if (i == 0) {
            *first = info;
            snprintf(build, buildlen, "%s", head.build);
            continue;
        }
        if (info.shard.count != first->shard.count)
            snprintf(err, errlen, "%s is shard %d/%d, %s is shard %d/%d: not shards of one cut", sd[i].dir, info.shard.index,
                     info.shard.count, a->dir, a->shard.index, a->shard.count);
        else if (strcmp(info.study, first->study) != 0 || strcmp(info.case_path, first->case_path) != 0)
            snprintf(err, errlen, "%s is a shard of study %.300s (base case %.300s), %s of %.300s (base case %.300s): not the same study",
                     sd[i].dir, info.study, info.case_path, a->dir, first->study, first->case_path);
        else if (strcmp(head.build, build) != 0)
            snprintf(err, errlen, "%s was made by build %s, %s by build %s: not the same program", sd[i].dir, head.build, a->dir, build);
        else if (info.inputs != first->inputs)
            snprintf(err, errlen, "%s was made from other inputs than %s (inputs %016llx and %016llx: the base case or its data files "
                     "changed between the shards' runs)", sd[i].dir, a->dir, info.inputs, first->inputs);
        else if (head.hash != a->hash || head.n_jobs != a->n_jobs || head.n_keys != a->n_keys)
            snprintf(err, errlen, "%s holds other cases or figures than %s (the study's parameters or metrics changed between the "
                     "shards' runs)", sd[i].dir, a->dir);
        else
            continue;
        return -1;
    }
    return 0;
}

/* Every shard 1..N given once. 0, or -1 naming a shard given twice or the missing ones. */
static int check_cover(const shard_dir *sd, int n_dirs, int count, char *err, size_t errlen)
{
    int *owner = malloc((size_t)count * sizeof *owner), missing = 0, rc = 0;
    size_t used;
    if (!owner) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int k = 0; k < count; k++)
        owner[k] = -1;
    for (int i = 0; i < n_dirs && rc == 0; i++) {
        int k = sd[i].shard.index - 1;
        if (owner[k] >= 0) {
            snprintf(err, errlen, "%s and %s are both shard %d/%d: each shard once", sd[owner[k]].dir, sd[i].dir, k + 1, count);
            rc = -1;
        }
        owner[k] = i;
    }
    for (int k = 0; k < count && rc == 0; k++)
        missing += owner[k] < 0;
    if (rc == 0 && missing) {
        int shown = 0;
        used = (size_t)snprintf(err, errlen, missing == 1 ? "shard" : "%d of the %d shards are missing:", missing, count);
        for (int k = 0; k < count && used < errlen; k++)
            if (owner[k] < 0 && shown++ < 8)
                used += (size_t)snprintf(err + used, errlen - used, "%s %d/%d", shown > 1 ? "," : "", k + 1, count);
        if (used < errlen)
            snprintf(err + used, errlen - used, "%s%s (give every shard's folder)", missing > 8 ? ", ..." : "", missing == 1 ? " is missing" : "");
        rc = -1;
    }
    free(owner);
    return rc;
}

/* Every case's result from its shard's journal into res[]. 0, or -1 naming a shard with a case
 * of another or without all of its own (unfinished: its sweep resumes). */
static int read_results(const shard_dir *sd, int n_dirs, cd_job_result *res, int n, char *err, size_t errlen)
{
    for (int i = 0; i < n_dirs; i++) {
        cd_journal_head head;
        cd_journal_report rep;
        merge_ctx x = {res, n, &sd[i].shard, -1};
        int lack = 0, m = cd_shard_size(&sd[i].shard, n);
        char cases[128] = "", damage[512] = "";
        size_t used = 0;
        if (cd_journal_read(sd[i].dir, "sweep", &head, take, &x, &rep, err, errlen) != 0)
            return -1;
        if (head.hash != sd[i].hash) { /* rewritten since its header was read */
            snprintf(err, errlen, "%s/sweep.journal changed while the merge read it", sd[i].dir);
            return -1;
        }
        if (x.foreign >= 0) {
            snprintf(err, errlen, "%s/sweep.journal holds case %d, which is not shard %d/%d's: not the journal its sweep wrote", sd[i].dir,
                     x.foreign, sd[i].shard.index, sd[i].shard.count);
            return -1;
        }
        for (int j = 0; j < m; j++) {
            int k = cd_shard_case(&sd[i].shard, j);
            if (!res[k].done && lack++ < 4 && used < sizeof cases)
                used += (size_t)snprintf(cases + used, sizeof cases - used, "%s%d", lack > 1 ? ", " : "", k);
        }
        if (lack) {
            cd_journal_report_line(&rep, damage, sizeof damage);
            snprintf(err, errlen, "%s (shard %d/%d) has not finished: %d of its %d cases are not in its journal (case%s %s%s): run its "
                     "sweep again, it resumes%s%s", sd[i].dir, sd[i].shard.index, sd[i].shard.count, lack, m, lack > 1 ? "s" : "", cases,
                     lack > 4 ? ", ..." : "", damage[0] ? "; " : "", damage);
            return -1;
        }
    }
    return 0;
}

/* DIR may not be a shard's folder: its journal would replace the shard's. */
static int out_is_shard(const char *out, const shard_dir *sd, int n_dirs, char *err, size_t errlen)
{
    struct stat o, d;
    if (stat(out, &o) != 0)
        return 0; /* not there yet: made by the merge */
    for (int i = 0; i < n_dirs; i++)
        if (stat(sd[i].dir, &d) == 0 && d.st_dev == o.st_dev && d.st_ino == o.st_ino) {
            snprintf(err, errlen, "--out %s is the folder of shard %d/%d (%s): give another, the merge would replace its journal", out,
                     sd[i].shard.index, sd[i].shard.count, sd[i].dir);
            return 1;
        }
    return 0;
}

int cd_cmd_merge(int argc, char **argv)
{
    const char *out, **dirs = calloc((size_t)(argc > 0 ? argc : 1), sizeof *dirs);
    shard_dir *sd = NULL;
    cd_shard_info first;
    cd_sweep_plan plan;
    cd_journal journal;
    cd_journal_report jrep;
    const cd_shard whole = {0, 0};
    cd_job_result *res = NULL;
    char err[2048] = "", build[64] = "";
    int n_dirs = 0, status = 2, counts[4] = {0}, replicates = 0;
    memset(&plan, 0, sizeof plan);
    memset(&journal, 0, sizeof journal);
    memset(&first, 0, sizeof first);
    if (!dirs || parse_args(argc, argv, &out, dirs, &n_dirs, &replicates, &status) != 0) {
        free(dirs);
        return status;
    }
    /* nothing here to spread over MPI processes: the first does the merge, the others leave */
    if (cd_runner_rank() != 0) {
        free(dirs);
        return 0;
    }
    sd = calloc((size_t)n_dirs, sizeof *sd);
    if (!sd) {
        snprintf(err, sizeof err, "out of memory");
        goto done;
    }
    for (int i = 0; i < n_dirs; i++)
        sd[i].dir = dirs[i];
    if (read_heads(sd, n_dirs, &first, build, sizeof build, err, sizeof err) != 0)
        goto done;
    if (strcmp(build, cd_build_id()) != 0) {
        snprintf(err, sizeof err, "the shards were made by build %s, this program is build %s: merge them with the program that ran them",
                 build, cd_build_id());
        goto done;
    }
    if (check_cover(sd, n_dirs, first.shard.count, err, sizeof err) != 0)
        goto done;
    if (cd_sweep_plan_load(&plan, first.study, first.case_path, replicates, 1, err, sizeof err) != 0) {
        char why[sizeof err];
        snprintf(why, sizeof why, "%s", err);
        snprintf(err, sizeof err, "cannot load the study the shards ran, %.300s (named in %s/sweep.journal; its paths are relative to the "
                 "folder the sweep ran in: run merge there): %.1200s", first.study, sd[0].dir, why);
        goto done;
    }
    if (plan.inputs != first.inputs) {
        snprintf(err, sizeof err, "%s: the base case or its data files changed since the shards ran (inputs %016llx now, %016llx then): "
                 "run the shards again", first.study, plan.inputs, first.inputs);
        goto done;
    }
    if (plan.hash != sd[0].hash || plan.n != sd[0].n_jobs || plan.s.n_columns != sd[0].n_keys) {
        snprintf(err, sizeof err, "%s: the study's cases or figures changed since the shards ran: run the shards again", first.study);
        goto done;
    }
    res = calloc((size_t)(plan.n > 0 ? plan.n : 1), sizeof *res);
    if (!res) {
        snprintf(err, sizeof err, "out of memory");
        goto done;
    }
    if (read_results(sd, n_dirs, res, plan.n, err, sizeof err) != 0 || out_is_shard(out, sd, n_dirs, err, sizeof err) != 0)
        goto done;
    /* the output: the folder an unsharded sweep leaves (its journal whole, then its tables) */
    status = 1;
    if (cd_make_dir(out, err, sizeof err) != 0 ||
        cd_journal_open(&journal, out, "sweep", plan.hash, NULL, plan.n, plan.s.n_columns, 1, res, &jrep, err, sizeof err) != 0 ||
        cd_journal_close(&journal, err, sizeof err) != 0 || cd_sweep_write_tables(&plan, &whole, res, out, err, sizeof err) != 0)
        goto done;
    for (int c = 0; c < plan.n; c++)
        counts[cd_job_row_status(&res[c])]++;
    status = counts[CD_ROW_OK] == plan.n ? 0 : 3;
    printf("cutdrive merge: %d shards, %d cases: %d ok, %d warning, %d failed; %s/sweep.csv, %s/sweep.md\n", n_dirs, plan.n,
           counts[CD_ROW_OK], counts[CD_ROW_WARNING], counts[CD_ROW_FAILED], out, out);
    err[0] = '\0';
done:
    if (err[0])
        fprintf(stderr, "cutdrive merge: %s\n", err);
    cd_journal_close(&journal, err, sizeof err);
    free(res);
    free(sd);
    free(dirs);
    cd_sweep_plan_free(&plan);
    return status;
}
