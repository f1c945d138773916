/* test_init: `cutdrive init` (issue 15 item 1) through the program — for both machines the files a
 * case needs, commented from the parameter catalogue, the tables as shipped, no targets; the
 * written cases run unchanged and give the shipped cases' summaries to the bit; existing files are
 * kept without --force; a bad machine or folder is refused with exit 2. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "testkit.h"

static const char *bin;
static char dir[256], cwd[512];
static char out[1 << 16];

static int sh(const char *cmd)
{
    char full[4096];
    snprintf(full, sizeof full, "cd %s && (%s) 2>&1", dir, cmd);
    return tk_run(full, out, sizeof out);
}

/* The written case and the shipped one, with the same overrides: equal summaries but for the
 * wall times. */
static void same_summary(const char *written, const char *shipped, const char *sets)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "%s simulate %s %s --quiet --summary a.json && %s simulate %s/%s %s --quiet --summary b.json && "
             "grep -v wall_s a.json > a2.json && grep -v wall_s b.json > b2.json && cmp a2.json b2.json && grep -c _Nm a2.json",
             bin, written, sets, bin, cwd, shipped, sets);
    TK_CHECK(sh(cmd) == 0 && atoi(out) > 5, "%s gives the summary of %s (%s): %.500s", written, shipped, sets, out);
}

static void test_machine(const char *kind, const char *set, const char *const *files, int n_files, const char *whose)
{
    char cmd[2048];
    int rc = sh((snprintf(cmd, sizeof cmd, "%s init %s %s", bin, kind, set), cmd));
    TK_CHECK(rc == 0 && strstr(out, set), "init %s %s: exit 0: %s", kind, set, out);
    snprintf(cmd, sizeof cmd, "ls %s | wc -l", set);
    sh(cmd);
    TK_CHECK(atoi(out) == n_files, "%s: %d files written, got %s", kind, n_files, out);
    for (int i = 0; i < n_files; i++) {
        const char *f = files[i];
        size_t n = strlen(f);
        char path[1024], *text;
        snprintf(path, sizeof path, "%s/%s/%s", dir, set, f);
        text = tk_read_file(path);
        TK_CHECK(text != NULL, "%s written", path);
        if (!text)
            continue;
        if (n > 4 && strcmp(f + n - 4, ".csv") == 0) { /* tables as shipped */
            snprintf(cmd, sizeof cmd, "cmp %s/%s %s/data/%s/%s", set, f, cwd, strcmp(set, "a") == 0 ? "r130" : "hybrid", f);
            TK_CHECK(sh(cmd) == 0, "%s is the shipped table: %s", path, out);
        } else {
            char want[256];
            snprintf(want, sizeof want, "The values are those of %s; replace them with your machine's.", whose);
            TK_CHECK(strstr(text, want) != NULL, "%s: its header says whose values: %.300s", path, text);
            TK_CHECK(strstr(text, "(not in the parameter catalogue)") == NULL, "%s: every key in the catalogue:\n%s", path, text);
        }
        free(text);
    }
    snprintf(cmd, sizeof cmd, "ls %s | grep -c targets", set);
    sh(cmd);
    TK_CHECK(atoi(out) == 0, "%s: no targets file written", kind);
}

static void test_machine_a(void)
{
    /* every case the report's machine-A studies run (make -f Makefile.studies DATA_A=DIR) */
    static const char *const files[] = {"machine.ini", "drivetrain.ini", "motor.ini", "motor_catalogue.ini", "lacing.csv",
                                        "startup.ini", "cutting.ini", "startup_25Hz.ini", "cutting_25Hz.ini",
                                        "startup_svpwm.ini", "cutting_svpwm.ini", "speed_loop_step.ini"};
    char path[1024], *text;
    test_machine("machine-a", "a", files, 12, "the R-130 (MODELS.md A)");
    snprintf(path, sizeof path, "%s/a/machine.ini", dir);
    text = tk_read_file(path);
    TK_CHECK(text && strstr(text, "\n; f_ref_Hz [Hz]: set output frequency, f_ref = fn w_Gref / w_Gn (MODELS.md A3)\nf_ref_Hz = 50 ") &&
                 strstr(text, "\ninclude = drivetrain.ini, motor.ini\n") && strstr(text, "\n[inverter]\n"),
             "a key with its unit, meaning and MODELS.md place above it; include and section lines kept: %.600s", text);
    free(text);
    snprintf(path, sizeof path, "%s/a/drivetrain.ini", dir);
    text = tk_read_file(path);
    TK_CHECK(text && strstr(text, "\n; J_kg_m2 [kg m^2]: moment of inertia of the DOF NAME (MODELS.md A1, B1)\nJ_kg_m2 = 90.9 "),
             "a key of a section pattern ([inertia G1]) commented: %.300s", text);
    free(text);
    same_summary("a/startup.ini", "data/r130/startup.ini", "");
    same_summary("a/cutting.ini", "data/r130/cutting.ini", "--set run.duration_s=4");
    /* the motor catalogue fits the same circuit */
    {
        char cmd[2048];
        snprintf(cmd, sizeof cmd, "%s fit-motor a/motor_catalogue.ini --quiet --no-timings --out fa.ini && %s fit-motor "
                 "%s/data/r130/motor_catalogue.ini --quiet --no-timings --out fb.ini && grep -v fit-motor fa.ini > fa2 && "
                 "grep -v fit-motor fb.ini > fb2 && cmp fa2 fb2 && grep '^rs_ohm = ' fa2", bin, bin, cwd);
        TK_CHECK(sh(cmd) == 0 && strstr(out, "rs_ohm = "), "fit-motor on the written catalogue: the shipped circuit: %.400s", out);
    }
}

static void test_machine_b(void)
{
    static const char *const files[] = {"machine.ini", "drivetrain.ini", "lacing.csv", "steady.ini", "shock.ini"};
    test_machine("machine-b", "b", files, 5, "the hybrid drive of [B] (MODELS.md B)");
    same_summary("b/steady.ini", "data/hybrid/steady.ini", "--set run.duration_s=2.4");
    same_summary("b/shock.ini", "data/hybrid/shock.ini", "--set run.duration_s=2.4");
}

static void test_refusals(void)
{
    char cmd[1024];
    /* an existing file is kept: nothing written, the file named */
    snprintf(cmd, sizeof cmd, "echo '; mine' >> a/startup.ini && %s init machine-a a; echo rc=$?; tail -1 a/startup.ini", bin);
    sh(cmd);
    TK_CHECK(strstr(out, "a/machine.ini exists") && strstr(out, "--force") && strstr(out, "rc=2") && strstr(out, "; mine"),
             "init into a filled folder: exit 2, the file named, nothing overwritten: %s", out);
    snprintf(cmd, sizeof cmd, "mkdir -p part && cp a/lacing.csv part/ && %s init machine-a part; echo rc=$?; ls part", bin);
    sh(cmd);
    TK_CHECK(strstr(out, "part/lacing.csv exists") && strstr(out, "rc=2") && !strstr(out, "machine.ini\n"),
             "one file there: refused before anything is written: %s", out);
    snprintf(cmd, sizeof cmd, "%s init machine-a a --force; echo rc=$?; tail -1 a/startup.ini", bin);
    sh(cmd);
    TK_CHECK(strstr(out, "rc=0") && !strstr(out, "; mine"), "--force overwrites: %s", out);
    /* bad machine, missing folder, a folder that cannot be made */
    snprintf(cmd, sizeof cmd, "%s init machine-c c", bin);
    TK_CHECK(sh(cmd) == 2 && strstr(out, "unknown machine 'machine-c'") && strstr(out, "machine-a"), "a bad kind: exit 2: %s", out);
    snprintf(cmd, sizeof cmd, "%s init machine-b", bin);
    TK_CHECK(sh(cmd) == 2 && strstr(out, "no folder"), "no folder: exit 2: %s", out);
    snprintf(cmd, sizeof cmd, "touch plain && %s init machine-b plain/sub", bin);
    TK_CHECK(sh(cmd) == 2 && strstr(out, "plain/sub") && strstr(out, "cannot create"), "a folder under a file: exit 2: %s", out);
    snprintf(cmd, sizeof cmd, "%s init machine-b plain", bin);
    TK_CHECK(sh(cmd) == 2 && strstr(out, "plain: exists and is not a folder"), "a file as the folder: exit 2: %s", out);
    snprintf(cmd, sizeof cmd, "%s init machine-a a b", bin);
    TK_CHECK(sh(cmd) == 2 && strstr(out, "unexpected argument 'b'"), "an extra argument: exit 2: %s", out);
}

int main(void)
{
    char cmd[512];
    bin = getenv("CUTDRIVE_BIN");
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(dir, sizeof dir, "/tmp/cutdrive_init_XXXXXX");
    TK_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    test_machine_a();
    test_machine_b();
    test_refusals();
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    tk_run(cmd, out, sizeof out);
    return tk_finish();
}
