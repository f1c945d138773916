/* test_shard: a sweep cut into shards for a job array (`cutdrive sweep --shard I/N`) and joined
 * again (`cutdrive merge`), through the command line. The merged tables are byte for byte the
 * unsharded sweep's (failed rows with their status and reason); each shard's folder says which
 * shard of which study it holds; shards that do not make up one study exactly (missing, given
 * twice, unfinished, still running, of another study, of a study changed since) are refused with
 * exit 2, naming the shard; a bad --shard is refused before anything runs. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testkit.h"

static const char *bin;
static const char dir[] = "build_test_shard";

static int run_cmd(const char *args, char *out, size_t len)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "cd %s && %s %s 2>&1", dir, bin, args);
    return tk_run(cmd, out, len);
}

static char *read_out(const char *rel)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, rel);
    return tk_read_file(path);
}

static int same_file(const char *a, const char *b)
{
    char *x = read_out(a), *y = read_out(b);
    int same = x && y && strcmp(x, y) == 0;
    free(x), free(y);
    return same;
}

/* Machine B's shock case cut short (2.3 s, mean mesh stiffness: a tenth of a second a case):
 * 9 cases, 3 of them failing (a step budget of 20). */
static const char study_text[] = "[study]\ncase = ../data/hybrid/shock.ini\nset = mesh.model=mean; run.duration_s=2.3\n"
                                 "metrics = mean_em_torque_Nm, peak_mesh_force_stage2_sp_N\n"
                                 "[parameter k]\nkey = coupler1.k_Nm_per_rad\nvalues = 1e3, 1e4, 1e5\n"
                                 "[parameter steps]\nkey = solver.max_steps\nvalues = 2, 50000, 60000\n";

/* Split three ways and merged: the unsharded tables, byte for byte. */
static void test_three_shards(void)
{
    char out[8192], args[256];
    char *t, *j;
    tk_write_file(dir, "study.ini", study_text);
    TK_CHECK(run_cmd("sweep study.ini --out whole", out, sizeof out) == 3, "the unsharded sweep (3 failed cases) exits 3: %s", out);
    for (int i = 1; i <= 3; i++) {
        int rc;
        snprintf(args, sizeof args, "sweep study.ini --out s%d --shard %d/3 --threads 1", i, i);
        rc = run_cmd(args, out, sizeof out);
        /* shard 1 holds the cases 0, 3, 6: the three with a step budget of 20 */
        TK_CHECK(rc == (i == 1 ? 3 : 0) && strstr(out, "3 of 9 cases"), "shard %d/3 runs its 3 of the 9 cases: exit %d: %s", i, rc, out);
    }
    t = read_out("s2/sweep.csv");
    TK_CHECK(t && strstr(t, "# shard 2/3: the 3 cases k with k mod 3 = 1 of the study's 9, inputs ") && strstr(t, "\n1,1000,50000,ok,") &&
                 strstr(t, "\n4,10000,50000,ok,") && strstr(t, "\n7,100000,50000,ok,") && !strstr(t, "\n0,") && !strstr(t, "\n2,"),
             "shard 2's table holds its cases 1, 4, 7 and says which shard it is:\n%s", t ? t : "(none)");
    free(t);
    j = read_out("s2/sweep.journal");
    TK_CHECK(j && strstr(j, " build ") && strstr(j, "\tshard=2/3\tinputs=") && strstr(j, "\tstudy=study.ini\tcase=../data/hybrid/shock.ini\n"),
             "shard 2's journal header names the shard, the inputs, the study and the base case:\n%.400s", j ? j : "(none)");
    free(j);

    TK_CHECK(run_cmd("merge --out merged s3 s1 s2", out, sizeof out) == 3 && strstr(out, "3 shards, 9 cases: 6 ok, 0 warning, 3 failed"),
             "the merge (shards in any order) exits 3 like the sweep: %s", out);
    TK_CHECK(same_file("whole/sweep.csv", "merged/sweep.csv"), "the merged CSV is the unsharded sweep's, byte for byte");
    TK_CHECK(same_file("whole/sweep.md", "merged/sweep.md"), "the merged Markdown is the unsharded sweep's, byte for byte");
    t = read_out("merged/sweep.csv");
    TK_CHECK(t && strstr(t, "\n0,1000,2,\"failed: solver failed") && strstr(t, "CV_TOO_MUCH_WORK"), "failed rows keep their status and reason");
    free(t);
    /* the merged folder is the one an unsharded sweep leaves: a sweep on it has nothing to run */
    TK_CHECK(run_cmd("sweep study.ini --out merged", out, sizeof out) == 3 && strstr(out, "resuming, 9 of 9"),
             "a sweep on the merged folder finds every case in its journal: %s", out);
    TK_CHECK(same_file("whole/sweep.csv", "merged/sweep.csv"), "and writes the same table");
}

/* Every case ok, and more shards than cases (the last ones empty): exit 0, the same table. */
static void test_empty_shards(void)
{
    char out[8192], args[256];
    tk_write_file(dir, "small.ini", "[study]\ncase = ../data/hybrid/shock.ini\nset = mesh.model=mean; run.duration_s=2.3\n"
                                    "metrics = mean_em_torque_Nm\n[parameter k]\nkey = coupler1.k_Nm_per_rad\nvalues = 1e3, 1e4, 1e5\n");
    TK_CHECK(run_cmd("sweep small.ini --out small", out, sizeof out) == 0, "the small sweep: %s", out);
    for (int i = 1; i <= 4; i++) {
        snprintf(args, sizeof args, "sweep small.ini --out small%d --shard %d/4", i, i);
        TK_CHECK(run_cmd(args, out, sizeof out) == 0 && strstr(out, i == 4 ? "0 of 3 cases" : "1 of 3 cases"), "shard %d/4: %s", i, out);
    }
    TK_CHECK(run_cmd("merge --out small_m small1 small2 small3 small4", out, sizeof out) == 0, "every case ok: the merge exits 0: %s", out);
    TK_CHECK(same_file("small/sweep.csv", "small_m/sweep.csv") && same_file("small/sweep.md", "small_m/sweep.md"),
             "with an empty shard the merged tables are the unsharded ones");
}

/* Shards that do not make up the study: exit 2, naming the shard, nothing written. */
static void test_refusals(void)
{
    static const struct {
        const char *args, *expect;
    } bad[] = {
        {"merge --out m1 s1 s2", "shard 3/3 is missing"},
        {"merge --out m1 s1 s2 s3 s2", "s2 and s2 are both shard 2/3"},
        {"merge --out m1 s1 s2 small3", "small3 is shard 3/4, s1 is shard 1/3: not shards of one cut"},
        {"merge --out m1 s1 s2 other3", "other3 is a shard of study other.ini"},
        {"merge --out m1 s1 s2 s3 whole", "whole holds no shard of a sweep"},
        {"merge --out m1 s1 s2 nowhere", "nowhere/sweep.journal: cannot open the journal"},
        {"merge --out s1 s1 s2 s3", "--out s1 is the folder of shard 1/3"},
        {"merge --out m1 s1 cut2 s3", "cut2 (shard 2/3) has not finished: 2 of its 3 cases are not in its journal"},
        {"merge --out m1", "usage: cutdrive merge --out DIR SHARD_DIR..."},
        {"merge s1 s2 s3", "usage: cutdrive merge --out DIR SHARD_DIR..."},
        {"sweep study.ini --out bad --shard 0/3", "--shard '0/3': shard I of N needs 1 <= I <= N"},
        {"sweep study.ini --out bad --shard 4/3", "--shard '4/3': shard I of N needs 1 <= I <= N"},
        {"sweep study.ini --out bad --shard x", "--shard 'x' is not I/N"},
        {"sweep study.ini --out bad --shard 1/3x", "--shard '1/3x' is not I/N"},
        {"sweep study.ini --out bad --shard", "option '--shard' needs a value"},
    };
    char out[8192];
    /* a shard of another study (the same cases, another figure), one cut short by an interruption */
    tk_write_file(dir, "other.ini", "[study]\ncase = ../data/hybrid/shock.ini\nset = mesh.model=mean; run.duration_s=2.3\n"
                                    "metrics = peak_em_torque_Nm\n[parameter k]\nkey = coupler1.k_Nm_per_rad\nvalues = 1e3, 1e4, 1e5\n"
                                    "[parameter steps]\nkey = solver.max_steps\nvalues = 2, 50000, 60000\n");
    TK_CHECK(run_cmd("sweep other.ini --out other3 --shard 3/3", out, sizeof out) == 0, "a shard of another study: %s", out);
    {
        char *j = read_out("s2/sweep.journal"), *nl = j ? strchr(j, '\n') : NULL;
        nl = nl ? strchr(nl + 1, '\n') : NULL; /* the header and the first record */
        if (nl)
            nl[1] = '\0';
        tk_run("mkdir -p build_test_shard/cut2", out, sizeof out);
        tk_write_file(dir, "cut2/sweep.journal", j ? j : "");
        free(j);
    }
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc = run_cmd(bad[i].args, out, sizeof out);
        TK_CHECK(rc == 2 && strstr(out, bad[i].expect), "%s: exit 2 (got %d), says '%s': %s", bad[i].args, rc, bad[i].expect, out);
    }
    {
        char *m = read_out("m1/sweep.csv"), *b = read_out("bad/sweep.journal");
        TK_CHECK(!m && !b, "a refused merge or sweep writes nothing");
        free(m), free(b);
    }
    /* a shard still running (its journal locked): refused, not merged half-done */
    TK_CHECK(tk_run("cd build_test_shard && (flock s3/sweep.journal sleep 1 & sleep 0.3; $CUTDRIVE_BIN merge --out m1 s1 s2 s3; echo rc=$?; "
                    "wait) 2>&1",
                    out, sizeof out) >= 0 &&
                 strstr(out, "rc=2") && strstr(out, "s3/sweep.journal: locked by a cutdrive run that is still going"),
             "a shard whose sweep is still going is refused: %s", out);
    /* the study edited since the shards ran: their rows are not of the study merge would load */
    {
        char text[sizeof study_text + 16], *v;
        snprintf(text, sizeof text, "%s", study_text);
        v = strstr(text, "1e5");
        if (v)
            memcpy(v, "2e5", 3);
        tk_write_file(dir, "study.ini", text);
        TK_CHECK(run_cmd("merge --out m1 s1 s2 s3", out, sizeof out) == 2 && strstr(out, "study.ini: the study's cases or figures changed since the shards ran"),
                 "a study edited since its shards ran is refused: %s", out);
        tk_write_file(dir, "study.ini", study_text);
        TK_CHECK(run_cmd("merge --out m1 s1 s2 s3", out, sizeof out) == 3, "back as it was, it merges: %s", out);
    }
}

int main(void)
{
    char out[256];
    bin = getenv("CUTDRIVE_BIN");
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    tk_run("rm -rf build_test_shard && mkdir -p build_test_shard", out, sizeof out);
    test_three_shards();
    test_empty_shards();
    test_refusals();
    tk_run("rm -rf build_test_shard", out, sizeof out);
    return tk_finish();
}
