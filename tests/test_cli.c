/* test_cli: the cutdrive program's bad-input paths — each gives a clear message naming the
 * file, line and key, and exit status 2 — and the JSON summary of a run. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "testkit.h"

static const char *bin;
static char dir[256];

/* A case in the temporary directory that includes the shipped machine and adds text. */
static void write_case(const char *name, const char *extra)
{
    char cwd[512], text[4096];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(text, sizeof text, "include = %s/data/r130/cutting.ini\n%s", cwd, extra);
    tk_write_file(dir, name, text);
}

static void expect_error(const char *args, const char *needle1, const char *needle2, const char *what)
{
    char cmd[2048], out[8192];
    int rc;
    snprintf(cmd, sizeof cmd, "cd %s && %s %s 2>&1", dir, bin, args);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 2, "%s: exit status 2, got %d (%s)", what, rc, out);
    TK_CHECK(strstr(out, needle1) != NULL, "%s: message names '%s': %s", what, needle1, out);
    if (needle2)
        TK_CHECK(strstr(out, needle2) != NULL, "%s: message names '%s': %s", what, needle2, out);
}

int main(void)
{
    char cmd[2048], out[65536];
    int rc;
    bin = getenv("CUTDRIVE_BIN");
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    snprintf(dir, sizeof dir, "/tmp/cutdrive_cli_XXXXXX");
    TK_CHECK(mkdtemp(dir) != NULL, "mkdtemp");

    write_case("unknown_key.ini", "[rock]\nrcc = 55\n");
    expect_error("simulate unknown_key.ini", "unknown_key.ini:3", "rcc", "unknown key");
    write_case("non_numeric.ini", "[rock]\nrc = hard\n");
    expect_error("simulate non_numeric.ini", "non_numeric.ini:3", "rc", "non-numeric value");
    write_case("units.ini", "[rock]\nrc = 55 MPa\n");
    expect_error("simulate units.ini", "units.ini:3", "rc", "value with a unit");
    write_case("neg_inertia.ini", "[inertia G1]\nJ = -100\n");
    expect_error("simulate neg_inertia.ini", "neg_inertia.ini:3", "'J'", "negative inertia");
    write_case("no_lacing.ini", "[cutting]\nlacing = missing.csv\n");
    expect_error("simulate no_lacing.ini", "missing.csv", NULL, "missing lacing file");
    expect_error("simulate does_not_exist.ini", "does_not_exist.ini", NULL, "missing case file");
    write_case("bad_rtol.ini", "[solver]\nrtol = 5\n");
    expect_error("simulate bad_rtol.ini", "bad_rtol.ini:3", "rtol", "tolerance out of range");
    {
        char args[1024];
        snprintf(args, sizeof args, "simulate %s/data/r130/cutting.ini --set rock.rc=abc", getcwd(out, 4096));
        expect_error(args, "--set", "rc", "bad override");
    }
    expect_error("frobnicate", "unknown command", NULL, "unknown sub-command");

    /* the bad-input table of the README: each gives file, line and key, and exit status 2 */
    tk_write_file(dir, "empty.ini", "");
    expect_error("simulate empty.ini", "empty.ini", NULL, "empty file");
    tk_write_file(dir, "garbage.ini", "\x7f" "ELF\x01\x02\x03\xff\xfe binary garbage\n");
    expect_error("simulate garbage.ini", "garbage.ini:1", NULL, "binary garbage");
    {
        static char text[8192];
        memset(text, 'x', sizeof text - 2);
        memcpy(text, "[run]\nduration_s = 1", strlen("[run]\nduration_s = 1"));
        text[sizeof text - 2] = '\n';
        text[sizeof text - 1] = '\0';
        tk_write_file(dir, "long.ini", text);
        expect_error("simulate long.ini", "long.ini:2", "long", "line longer than the parser's limit");
    }
    write_case("dup.ini", "[rock]\nrc = 50\nrc = 60\n");
    expect_error("simulate dup.ini", "dup.ini:4", "dup.ini:3", "duplicate key names both lines");
    write_case("unknown_section.ini", "[rocks]\nrc = 50\n");
    expect_error("simulate unknown_section.ini", "unknown_section.ini:3", "rocks", "unknown section");
    write_case("nan.ini", "[rock]\nrc = nan\n");
    expect_error("simulate nan.ini", "nan.ini:3", "rc", "NaN");
    write_case("inf.ini", "[rock]\nrc = inf\n");
    expect_error("simulate inf.ini", "inf.ini:3", "rc", "Inf");
    write_case("zero.ini", "[shaft MK]\nk = 0\n");
    expect_error("simulate zero.ini", "zero.ini:3", "'k'", "zero stiffness");
    write_case("comma.ini", "[rock]\nrc = 5,5\n");
    expect_error("simulate comma.ini", "comma.ini:3", "rc", "comma decimal");
    write_case("disconnected.ini", "[inertia X]\nJ = 1\n");
    expect_error("simulate disconnected.ini", "disconnected", "'X'", "disconnected drivetrain");
    write_case("loop.ini", "[mesh 45a]\nratio = 3.1\n");
    expect_error("simulate loop.ini", "loop", "45", "gear loop whose ratios do not multiply to one");
    write_case("ratio0.ini", "[mesh 12]\nratio = 0\n");
    expect_error("simulate ratio0.ini", "ratio0.ini:3", "ratio", "gear ratio of zero");
    write_case("hmin.ini", "[solver]\nhmin_s = 1\nhmax_s = 0.1\n");
    expect_error("simulate hmin.ini", "hmin.ini:3", "hmin_s", "hmin above hmax");
    write_case("devzero.ini", "[cutting]\nlacing = /dev/zero\n");
    expect_error("simulate devzero.ini", "/dev/zero", "not a CSV table", "a device file as lacing is refused, not read forever");
    tk_write_file(dir, "devzero_inc.ini", "include = /dev/zero\n");
    expect_error("simulate devzero_inc.ini", "devzero_inc.ini:1", "too large", "a device file as include is refused");
    write_case("method.ini", "[solver]\nmethod = rk4\n");
    expect_error("simulate method.ini", "method.ini:3", "bdf", "unknown solver method lists the choices");

    /* a short run: JSON summary on stdout with the A5 keys */
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/cutting.ini --set run.duration_s=3 --summary - 2>/dev/null", bin);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 0, "short run exits 0 (%d)", rc);
    {
        const char *keys[] = {"mean_motor_torque_Nm", "peak_motor_torque_Nm", "amplitude_motor_torque_Nm",
                              "mean_rotor_speed_rad_s", "amplitude_rotor_speed_rad_s", "mean_head_speed_rad_s",
                              "mean_rms_current_A", "peak_rms_current_A", "peak_phase_current_A",
                              "mean_electrical_power_W", "mean_mechanical_power_W", "efficiency",
                              "specific_energy_kWh_m3", "startup_time_s", "steps", "rhs_evals", "wall_s"};
        for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
            char quoted[96];
            snprintf(quoted, sizeof quoted, "\"%s\":", keys[i]);
            TK_CHECK(strstr(out, quoted) != NULL, "summary has key %s", keys[i]);
        }
        TK_CHECK(strstr(out, "nan") == NULL, "no nan in JSON (null instead)");
    }
    /* trace: selected columns, decimated */
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/startup.ini --set run.duration_s=0.1 --quiet --trace %s/t.csv "
             "--trace-columns motor_torque,ia --trace-every 10 && head -1 %s/t.csv && wc -l < %s/t.csv", bin, dir, dir, dir);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 0 && strstr(out, "t_s,motor_torque_Nm,ia_A") != NULL, "trace header: %s", out);
    TK_CHECK(strstr(out, "\n102") != NULL, "1001 samples, every 10th (101) plus the header = 102 lines: %s", out);
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/startup.ini --trace %s/t.csv --trace-columns nosuch 2>&1", bin, dir);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc != 0 && strstr(out, "nosuch"), "unknown trace column named: %s", out);

    /* a run that exhausts its step budget: exit 1, the reason in the summary, the trace kept
     * up to the failure and closed with the reason */
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/cutting.ini --set solver.step_budget=300 --quiet "
             "--summary %s/f.json --trace %s/f.csv; echo rc=$?; grep status %s/f.json; tail -1 %s/f.csv",
             bin, dir, dir, dir, dir);
    tk_run(cmd, out, sizeof out);
    TK_CHECK(strstr(out, "rc=1") != NULL, "budget exhausted: exit status 1: %s", out);
    TK_CHECK(strstr(out, "\"status\": \"budget exceeded\"") != NULL, "summary records the status: %s", out);
    TK_CHECK(strstr(out, "# run failed: step budget exceeded") != NULL, "trace ends with the reason: %s", out);

    /* solver failures: a clear status, exit 1, never a hang */
    {
        static const struct { const char *set, *needle; } fails[] = {
            {"solver.max_steps=10", "CV_TOO_MUCH_WORK"},
            {"solver.hmin_s=2e-3", "CV_ERR_FAILURE"},
            {"'inertia W1.J=1e-300'", "not finite"},
            {"solver.wall_budget_s=0.002", "wall-time budget"},
        };
        for (size_t i = 0; i < sizeof fails / sizeof fails[0]; i++) {
            snprintf(cmd, sizeof cmd, "timeout 60 %s simulate data/r130/cutting.ini --set %s --quiet 2>&1; echo rc=$?", bin,
                     fails[i].set);
            tk_run(cmd, out, sizeof out);
            TK_CHECK(strstr(out, "rc=1") != NULL && strstr(out, fails[i].needle) != NULL,
                     "--set %s fails with exit 1 and says '%s': %s", fails[i].set, fails[i].needle, out);
        }
    }

    /* an interrupted run leaves the old output files, never half-written ones */
    tk_write_file(dir, "old_trace.csv", "old trace\n");
    tk_write_file(dir, "old_summary.json", "{\"old\": true}\n");
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/cutting.ini --set run.duration_s=600 --quiet --trace %s/old_trace.csv "
             "--summary %s/old_summary.json & pid=$!; sleep 0.3; kill -9 $pid; wait $pid 2>/dev/null; "
             "cat %s/old_trace.csv %s/old_summary.json", bin, dir, dir, dir, dir);
    tk_run(cmd, out, sizeof out);
    TK_CHECK(strcmp(out, "old trace\n{\"old\": true}\n") == 0, "killed mid-run: the old files are intact: '%.200s'", out);

    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    tk_run(cmd, out, sizeof out);
    return tk_finish();
}
