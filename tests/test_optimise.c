/* test_optimise: the case runner, the sweep command and the design optimiser — the optimiser
 * against a dense grid search, thread-count independence, failed cases recorded, an interrupted
 * sweep resumed, bad study files refused. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "design_opt.h"
#include "runner.h"
#include "testkit.h"

static const char *bin;
static char dir[200];

static int run_cmd(const char *args, char *out, size_t len)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "cd %s && %s %s 2>&1", dir, bin, args);
    return tk_run(cmd, out, len);
}

/* A shell command in the test folder (stdout and stderr). */
static int sh_cmd(const char *command, char *out, size_t len)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "cd %s && (%s) 2>&1", dir, command);
    return tk_run(cmd, out, len);
}

/* A cheap machine-B problem: the HM displacement that minimises the EM's mean torque after the
 * shock. The optimiser's answer against a 57-point grid. */
static void test_against_grid(void)
{
    cd_opt_problem pb;
    cd_opt_result r;
    double best = INFINITY, best_x = NAN;
    cd_opt_problem_init(&pb, "data/hybrid/shock.ini");
    snprintf(pb.fixed[pb.n_fixed++], sizeof pb.fixed[0], "mesh.model=mean");
    snprintf(pb.fixed[pb.n_fixed++], sizeof pb.fixed[0], "run.duration_s=3.5");
    snprintf(pb.fixed[pb.n_fixed++], sizeof pb.fixed[0], "load profile.at_s=1.5");
    pb.n_params = 1;
    snprintf(pb.params[0].key, sizeof pb.params[0].key, "hydraulic motor.displacement_cm3");
    pb.params[0].min = 20, pb.params[0].max = 160;
    snprintf(pb.objective, sizeof pb.objective, "mean_em_torque_Nm");
    pb.n_con = 1;
    snprintf(pb.con[0].key, sizeof pb.con[0].key, "peak_hm_power_W");
    pb.con[0].limit = 60000, pb.con[0].upper = 1; /* below the pump's 70 kW: the limit binds */
    pb.starts = 2;
    TK_CHECK(cd_opt_solve(&pb, &r) == 0 && r.feasible, "the optimiser finds a feasible point: %s", r.message);
    for (int i = 0; i <= 56; i++) {
        double x = 20.0 + 140.0 * i / 56.0;
        cd_job_result g;
        cd_opt_evaluate(&pb, &x, &g);
        if (g.status == 0 && g.values[1] <= 60000 && g.values[0] < best)
            best = g.values[0], best_x = x;
    }
    printf("  optimiser: D = %.2f cm3, mean EM torque %.3f N m (%d evaluations, pump limit %s); grid: D = %.2f, %.3f N m\n",
           r.x[0], r.objective, r.evals, r.con_active[0] ? "active" : "inactive", best_x, best);
    TK_CHECK(r.objective <= best * 1.01, "optimiser within 1 %% of the grid's best (%.3f vs %.3f)", r.objective, best);
    TK_CHECK(r.con_active[0], "the pump-power limit is reported active at the optimum");
}

/* The speed schedule with 1 and 2 threads: byte-identical tables. */
static void test_threads(void)
{
    char out[8192], *a, *b, p1[512], p2[512];
    tk_write_file(dir, "speed.ini", "[study]\ncase = ../data/r130/cutting.ini\nset = run.duration_s=4; solver.step_budget=30000\n"
                            "metrics = mean_head_speed_rad_s, specific_energy_kWh_m3\n"
                            "[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n[speed]\nrocks = 30, 50, 70\n"
                            "[objective]\nkey = specific_energy_kWh_m3\n[constraint current]\nkey = mean_rms_current_A\nmax = 188\n"
                            "[optimiser]\nstarts = 2\nmax_evals = 15\n");
    TK_CHECK(run_cmd("optimise speed speed.ini --out o1 --threads 1", out, sizeof out) == 0, "optimise speed, 1 thread: %s", out);
    TK_CHECK(run_cmd("optimise speed speed.ini --out o2 --threads 2", out, sizeof out) == 0, "optimise speed, 2 threads: %s", out);
    snprintf(p1, sizeof p1, "%s/o1/speed_schedule.csv", dir);
    snprintf(p2, sizeof p2, "%s/o2/speed_schedule.csv", dir);
    a = tk_read_file(p1), b = tk_read_file(p2);
    TK_CHECK(a && b && strcmp(a, b) == 0 && strstr(a, "specific_energy_kWh_m3"), "the same schedule with 1 and 2 threads");
    free(a), free(b);
}

/* A sweep with a failing point, run, interrupted (journal cut short) and resumed. */
static void test_sweep(void)
{
    char out[8192], path[512], *first, *again, *journal;
    tk_write_file(dir, "sweep.ini", "[study]\ncase = ../data/hybrid/shock.ini\nset = mesh.model=mean; run.duration_s=2.5\n"
                            "metrics = mean_em_torque_Nm, peak_mesh_force_stage2_sp_N\n"
                            "[parameter k]\nkey = coupler1.k_Nm_per_rad\nvalues = 1e3, 1e4\n"
                            "[parameter steps]\nkey = solver.max_steps\nvalues = 2, 50000\n");
    TK_CHECK(run_cmd("sweep sweep.ini --out sw --threads 2", out, sizeof out) == 3, "a sweep with failed cases exits 3: %s", out);
    snprintf(path, sizeof path, "%s/sw/sweep.csv", dir);
    first = tk_read_file(path);
    TK_CHECK(first && strstr(first, "failed: solver failed") && strstr(first, "CV_TOO_MUCH_WORK") && strstr(first, ",ok,"),
             "failed cases are recorded with their reason beside the good ones:\n%s", first ? first : "(no file)");
    /* interrupt: keep the journal's header and first finished case, and a record cut short in
     * the middle (no newline) that the resume must drop, not glue the next record onto */
    snprintf(path, sizeof path, "%s/sw/sweep.journal", dir);
    journal = tk_read_file(path);
    if (journal) {
        char *nl = strchr(journal, '\n'), buf[8192];
        nl = nl ? strchr(nl + 1, '\n') : NULL;
        if (nl)
            nl[1] = '\0';
        snprintf(buf, sizeof buf, "%s3\t0\t0.0", journal);
        tk_write_file(dir, "sw/sweep.journal", buf);
    }
    TK_CHECK(run_cmd("sweep sweep.ini --out sw --threads 1", out, sizeof out) == 3 && strstr(out, "resuming, 1 of 4") &&
                 strstr(out, "1 damaged journal record (line 3)"),
             "the sweep resumes where the journal stops, reporting the cut record: %s", out);
    snprintf(path, sizeof path, "%s/sw/sweep.csv", dir);
    again = tk_read_file(path);
    TK_CHECK(first && again && strcmp(first, again) == 0, "the resumed sweep gives the same table");
    TK_CHECK(run_cmd("sweep sweep.ini --out sw", out, sizeof out) == 3 && strstr(out, "resuming, 4 of 4") && !strstr(out, "damaged"),
             "a finished sweep is not run again, and the cut record was dropped for good: %s", out);
    free(first), free(again), free(journal);
    snprintf(path, sizeof path, "%s/sw/sweep.md", dir);
    first = tk_read_file(path);
    TK_CHECK(first && strstr(first, "| case |") && strstr(first, "|---|"), "the Markdown table is written");
    free(first);
}

/* A fast sweep of machine A on a case of the test's own (rock and lacing copied, to be edited). */
static void write_fast_study(void)
{
    char cwd[512], text[2048], cmd[1024], out[256];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(cmd, sizeof cmd, "cp %s/data/r130/lacing.csv %s/lacing.csv", cwd, dir);
    tk_run(cmd, out, sizeof out);
    snprintf(text, sizeof text, "include = %s/data/r130/cutting.ini\n[rock]\nrc_MPa = 55\n[cutting]\nstrength_cv = 0.45\nlacing = lacing.csv\n", cwd);
    tk_write_file(dir, "fast_case.ini", text);
    tk_write_file(dir, "fast.ini", "[study]\ncase = fast_case.ini\nset = run.duration_s=3\nmetrics = mean_motor_torque_Nm, mean_head_speed_rad_s\n"
                                   "[parameter f]\nkey = inverter.f_ref_Hz\nvalues = 40, 45, 50, 55\n");
}

static char *read_out(const char *rel)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, rel);
    return tk_read_file(path);
}

/* Issue 13, items 1 and 2: a resume never returns rows of other inputs, damaged records run
 * again and are reported, a second run on the folder is refused, write errors are failures. */
static void test_trusted_resume(void)
{
    char out[8192], *fresh, *again, *j, buf[16384];
    write_fast_study();
    TK_CHECK(run_cmd("sweep fast.ini --out fs", out, sizeof out) == 0, "fast sweep runs: %s", out);
    fresh = read_out("fs/sweep.csv");
    /* the base case edited (rock 55 -> 20 MPa): the journal is stale, every case runs again */
    write_fast_study();
    {
        char *c = read_out("fast_case.ini"), *rc = c ? strstr(c, "rc_MPa = 55") : NULL;
        if (rc)
            memcpy(rc, "rc_MPa = 20", 11);
        tk_write_file(dir, "fast_case.ini", c ? c : "");
        free(c);
    }
    TK_CHECK(run_cmd("sweep fast.ini --out fs", out, sizeof out) == 0 && !strstr(out, "resuming") && strstr(out, "other inputs"),
             "an edited rock strength is not resumed from the old journal: %s", out);
    again = read_out("fs/sweep.csv");
    TK_CHECK(fresh && again && strcmp(fresh, again) != 0 && strstr(again, "rc_MPa = 20"), "the new table has the new rows and header");
    free(again);
    /* strength_cv edited the same way */
    {
        char *c = read_out("fast_case.ini"), *cv = c ? strstr(c, "strength_cv = 0.45") : NULL;
        if (cv)
            memcpy(cv, "strength_cv = 0.10", 18);
        tk_write_file(dir, "fast_case.ini", c ? c : "");
        free(c);
    }
    TK_CHECK(run_cmd("sweep fast.ini --out fs", out, sizeof out) == 0 && !strstr(out, "resuming"), "an edited strength_cv is not resumed: %s", out);
    /* a data file's content edited (the lacing table: one pick's radius), its name unchanged */
    write_fast_study();
    TK_CHECK(run_cmd("sweep fast.ini --out fs", out, sizeof out) == 0, "back to the first case: %s", out);
    TK_CHECK(run_cmd("sweep fast.ini --out fs", out, sizeof out) == 0 && strstr(out, "resuming, 4 of 4"), "same inputs: resumed: %s", out);
    {
        char *l = read_out("lacing.csv"), *nl = l ? strchr(l, '\n') : NULL;
        if (nl) { /* the first data row's first digit changed */
            char *d = nl + 1;
            while (*d && (*d < '1' || *d > '8'))
                d++;
            if (*d)
                (*d)++;
        }
        tk_write_file(dir, "lacing.csv", l ? l : "");
        free(l);
    }
    TK_CHECK(run_cmd("sweep fast.ini --out fs", out, sizeof out) == 0 && !strstr(out, "resuming"), "an edited lacing table is not resumed: %s",
             out);
    write_fast_study();
    TK_CHECK(run_cmd("sweep fast.ini --out fs", out, sizeof out) == 0, "back to the first case: %s", out);
    again = read_out("fs/sweep.csv");
    TK_CHECK(fresh && again && strcmp(fresh, again) == 0, "the same inputs give the same table");
    free(again);
    /* a journal of another build (the program's version stays 0.1.0 across commits) */
    {
        char *jt = read_out("fs/sweep.journal"), *b = jt ? strstr(jt, " build ") : NULL;
        TK_CHECK(b != NULL, "the journal names the build that wrote it");
        if (b)
            for (char *d = b + 7; *d && *d != '\n'; d++)
                *d = '0';
        tk_write_file(dir, "fs/sweep.journal", jt ? jt : "");
        free(jt);
    }
    TK_CHECK(run_cmd("sweep fast.ini --out fs", out, sizeof out) == 0 && !strstr(out, "resuming") && strstr(out, "other inputs"),
             "another build's journal is not resumed: %s", out);

    /* damaged records: junk, a record of another study, two records glued together */
    j = read_out("fs/sweep.journal");
    {
        char *l1 = j ? strchr(j, '\n') : NULL, *l2 = l1 ? strchr(l1 + 1, '\n') : NULL, *l3 = l2 ? strchr(l2 + 1, '\n') : NULL;
        char *l4 = l3 ? strchr(l3 + 1, '\n') : NULL;
        TK_CHECK(l4 != NULL, "the journal holds a header and four records");
        if (l4) {
            char *foreign = read_out("sw/sweep.journal"), *fl = foreign ? strchr(foreign, '\n') : NULL, *fe;
            size_t used;
            fe = fl ? strchr(fl + 1, '\n') : NULL;
            *l2 = '\0';
            *l4 = '\0';
            used = (size_t)snprintf(buf, sizeof buf, "%s\njunk junk 1 2 3\n%.*s\n", j, fl && fe ? (int)(fe - fl - 1) : 0, fl ? fl + 1 : "");
            /* records 2 and 3 glued: record 2's newline gone */
            *l3 = '\0';
            snprintf(buf + used, sizeof buf - used, "%s%s\n", l2 + 1, l3 + 1);
            free(foreign);
            tk_write_file(dir, "fs/sweep.journal", buf);
        }
    }
    free(j);
    TK_CHECK(run_cmd("sweep fast.ini --out fs", out, sizeof out) == 0 && strstr(out, "3 damaged journal records (lines 3, 4, 5)") &&
                 strstr(out, "resuming, 1 of 4"),
             "junk, a foreign record and a glued pair are refused, reported and run again: %s", out);
    again = read_out("fs/sweep.csv");
    TK_CHECK(fresh && again && strcmp(fresh, again) == 0, "the table after damaged records is the fresh one");
    free(again);

    /* a second run on the same folder: refused while the journal is locked */
    TK_CHECK(sh_cmd("flock fs/sweep.journal sleep 1 & sleep 0.3; $CUTDRIVE_BIN sweep fast.ini --out fs; echo rc=$?; wait", out,
                    sizeof out) >= 0 &&
                 strstr(out, "rc=1") && strstr(out, "locked by another cutdrive run"),
             "a sweep on a folder another run holds is refused, exit 1: %s", out);

    /* a disk that fills during the sweep (a file-size limit): exit 1 naming the journal; the
     * resume once there is room again gives the fresh table */
    free(fresh);
    tk_write_file(dir, "many.ini", "[study]\ncase = fast_case.ini\nset = run.duration_s=2.6\nmetrics = mean_motor_torque_Nm, mean_head_speed_rad_s\n"
                                   "[parameter f]\nkey = inverter.f_ref_Hz\nrange = 40, 55, 24\n");
    TK_CHECK(run_cmd("sweep many.ini --out many", out, sizeof out) == 0, "sweep into many/: %s", out);
    fresh = read_out("many/sweep.csv");
    TK_CHECK(sh_cmd("trap '' XFSZ; ulimit -f 1; $CUTDRIVE_BIN sweep many.ini --out full --fresh", out, sizeof out) == 1 &&
                 strstr(out, "cannot write the journal"),
             "a full disk during the sweep is a failure naming the journal: %s", out);
    TK_CHECK(run_cmd("sweep many.ini --out full", out, sizeof out) == 0 && strstr(out, "resuming"), "the resume with room again: %s", out);
    again = read_out("full/sweep.csv");
    TK_CHECK(fresh && again && strcmp(fresh, again) == 0, "the resumed table after a full disk is the fresh one");
    free(again);
    free(fresh);
}

/* Issue 13, items 3 and 9: study parameters that would vary nothing or run another value than
 * the table shows, and values the case refuses, are bad input before anything runs. */
static void test_study_checks(void)
{
    static const struct { const char *text, *expect; } bad[] = {
        {"[parameter a]\nkey = inverter.f_ref_Hz\nvalues = 40, 50\n[parameter b]\nkey = inverter.f_ref_Hz\nvalues = 45\n", "already varied by [parameter a]"},
        /* the same key spelt as --set also reads it: one key */
        {"[parameter a]\nkey = inverter.f_ref_Hz\nvalues = 40, 50\n[parameter b]\nkey = inverter. f_ref\nvalues = 45\n", "already varied by [parameter a]"},
        {"[parameter a]\nkey = inverter .\nvalues = 40\n", "needs a section and a key"},
        {"[parameter a]\nkey = inverter.f_ref_Hz\nvalues = 40, 50, 500\n", "refuses inverter.f_ref_Hz = 500"},
        /* value lists: every item a plain number, the refused one named */
        {"[parameter a]\nkey = inverter.f_ref_Hz\nvalues = 40, 50 Hz\n", "key 'values': item 2: '50 Hz': units are not accepted ('Hz')"},
        {"[parameter a]\nkey = inverter.f_ref_Hz\nvalues = 40, 0x32\n", "key 'values': item 2: '0x32': hexadecimal"},
        {"[parameter a]\nkey = inverter.f_ref_Hz\nvalues = 40,, 50\n", "key 'values': item 2 is empty"},
        {"[parameter a]\nkey = inverter.f_ref_Hz\nrange = 40, 5e1, 3x\n", "key 'range': item 3: '3x': units are not accepted"},
        {"[parameter a]\nkey = inverter.f_ref_Hz\nvalues = 40\n[parameter b]\nkey = rock.rc_MPa\nrange = 20, -20, 3\n", "refuses rock.rc_MPa = 0"},
        {"[parameter a]\nkey = inverter.aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n"
         "values = 45.678\n", "longer than 127 characters"},
        /* a key both set and varied: the varied value would win, the set one be ignored */
        {"[parameter d]\nkey = run . duration_s\nvalues = 3, 4\n", "sets run.duration_s, which [parameter d] varies"},
        /* both lists: one would be left unread and called an unknown key */
        {"[parameter a]\nkey = inverter.f_ref_Hz\nvalues = 40\nrange = 40, 50, 2\n", "give 'values' or 'range', not both"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char text[2048], out[8192];
        snprintf(text, sizeof text, "[study]\ncase = fast_case.ini\nset = run.duration_s=3\nmetrics = mean_motor_torque_Nm\n%s", bad[i].text);
        tk_write_file(dir, "bad_sweep.ini", text);
        TK_CHECK(run_cmd("sweep bad_sweep.ini --out bs --fresh", out, sizeof out) == 2 && strstr(out, bad[i].expect) &&
                     strstr(out, "bad_sweep.ini:") && !strstr(out, "cases:"),
                 "bad sweep %zu: exit 2 before running, names the line and says '%s': %s", i, bad[i].expect, out);
    }
    {
        /* the values are loaded on the sweep's threads (issue 20 item 5): with several refused,
         * the one named is the first in the study's order, whatever the threads finish first */
        char out[8192];
        tk_write_file(dir, "bad_many.ini", "[study]\ncase = fast_case.ini\nset = run.duration_s=3\nmetrics = mean_motor_torque_Nm\n"
                                           "[parameter a]\nkey = inverter.f_ref_Hz\nvalues = 40, 50, 45, 700, 48, 900\n"
                                           "[parameter b]\nkey = rock.rc_MPa\nvalues = 30, -4\n");
        for (int threads = 1; threads <= 2; threads++) {
            char args[128];
            snprintf(args, sizeof args, "sweep bad_many.ini --out bm --fresh --threads %d", threads);
            TK_CHECK(run_cmd(args, out, sizeof out) == 2 && strstr(out, "refuses inverter.f_ref_Hz = 700") && !strstr(out, "cases:"),
                     "%d thread(s): exit 2 naming the first refused value (700 Hz): %s", threads, out);
        }
    }
    {
        /* a comparison point that runs but breaks a limit is infeasible, never ok */
        char out[8192], *table;
        tk_write_file(dir, "cmp.ini", "[study]\ncase = ../data/hybrid/shock.ini\nset = mesh.model=mean; run.duration_s=2.3\n"
                                      "[parameter k]\nkey = coupler1.k_Nm_per_rad\nmin = 1e3\nmax = 1e7\nscale = log\n"
                                      "[parameter c]\nkey = coupler1.c_Nms_per_rad\nmin = 1\nmax = 1e4\nscale = log\n"
                                      "[objective]\nkey = peak_mesh_force_stage2_sp_N\n[constraint t]\nkey = peak_em_torque_Nm\nmax = 1\n"
                                      "[optimiser]\nstarts = 1\nmax_evals = 4\n[compare]\npoints = 1e4 100\n");
        TK_CHECK(run_cmd("optimise coupling cmp.ini --out cmp", out, sizeof out) == 3, "an infeasible coupling problem exits 3: %s", out);
        table = read_out("cmp/coupling.csv");
        TK_CHECK(table && strstr(table, "\ncompare 1,") && strstr(table, ",infeasible: peak_em_torque_Nm = ") && !strstr(table, ",ok,"),
                 "the comparison row breaking the limit says infeasible:\n%s", table ? table : "(no table)");
        free(table);
    }
    {
        /* a tripped (stalled) drive is a failed row with its reason, never ok; the sweep exits 3 */
        char out[8192], *table;
        tk_write_file(dir, "trip.ini", "[study]\ncase = fast_case.ini\nset = run.duration_s=4; rock.rc_MPa=120; current limit.enabled=off\n"
                                       "metrics = mean_head_speed_rad_s\n[parameter f]\nkey = inverter.f_ref_Hz\nvalues = 5\n");
        TK_CHECK(run_cmd("sweep trip.ini --out trip --fresh", out, sizeof out) == 3, "a sweep with a tripped case exits 3: %s", out);
        table = read_out("trip/sweep.csv");
        TK_CHECK(table && strstr(table, "\n0,5,\"failed: tripped, tripped at t =") && !strstr(table, ",ok,"), "the tripped row says failed: tripped:\n%s",
                 table ? table : "(none)");
        {
            const char *row = table ? strstr(table, "\n0,5,\"failed") : NULL, *eol = row ? strchr(row + 1, '\n') : NULL;
            TK_CHECK(eol && eol[-1] == ',' && eol[-2] == '"', "the tripped row's figures are blank, not the cut-short run's:\n%s",
                     table ? table : "(none)");
        }
        free(table);
    }
    {
        char out[8192];
        tk_write_file(dir, "afile", "x\n");
        TK_CHECK(run_cmd("sweep fast.ini --out afile/sub", out, sizeof out) == 1 && strstr(out, "afile"),
                 "an output folder that cannot be made: exit 1 (a failed output, not bad input): %s", out);
    }
}

/* A limit of the machine's own data: fraction x the case's value, named in the table, and moved
 * with the machine by --case (another motor, another limit). */
static void test_limits_of_the_machine(void)
{
    static const char *const study = "[study]\ncase = ../data/r130/cutting.ini\nset = run.duration_s=3.5\n[parameter f]\n"
                                     "key = inverter.f_ref_Hz\nmin = 20\nmax = 60\n[speed]\nrocks = 50\n[objective]\n"
                                     "key = specific_energy_kWh_m3\n[constraint torque]\nkey = peak_motor_torque_Nm\n"
                                     "max_of = motor rating.breakdown_torque_Nm\nfraction = 0.8\n[constraint current]\n"
                                     "key = mean_rms_current_A\nmax_of = motor rating.rated_current_A\n[optimiser]\nstarts = 1\n"
                                     "max_evals = 4\n";
    char out[4096], *table;
    tk_write_file(dir, "limits.ini", study);
    TK_CHECK(run_cmd("optimise speed limits.ini --out lim", out, sizeof out) == 0, "a study with the machine's limits runs: %s", out);
    table = read_out("lim/speed_schedule.csv");
    TK_CHECK(table && strstr(table, "# constraint: peak_motor_torque_Nm <= 2382.8 (0.8 x motor rating.breakdown_torque_Nm 2978.5 of the case)") &&
                 strstr(table, "# constraint: mean_rms_current_A <= 188 (1 x motor rating.rated_current_A 188 of the case)"),
             "the table names each limit and where it came from:\n%.600s", table ? table : "(none)");
    free(table);
    /* another case of the machine: its limits are read from it */
    TK_CHECK(run_cmd("optimise speed limits.ini --out lim2 --case ../data/r130/cutting_25Hz.ini", out, sizeof out) == 0,
             "--case moves the study to another case: %s", out);
    table = read_out("lim2/speed_schedule.csv");
    TK_CHECK(table && strstr(table, "<= 2382.8 (0.8 x motor rating.breakdown_torque_Nm 2978.5 of the case)") &&
                 strstr(table, "base case ../data/r130/cutting_25Hz.ini"), "the limits are read from the --case:\n%.400s",
             table ? table : "(none)");
    free(table);
}

static void test_bad_studies(void)
{
    static const struct { const char *text, *expect; int rc; } bad[] = {
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 60\nmax = 20\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n", "bounds reversed", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_rf\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n", "f_rf", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kwh\n", "not a summary key", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\nset = run.duration_s=3.5\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n[constraint current]\nkey = mean_rms_current_A\nmax = 10\n"
         "[optimiser]\nstarts = 1\nmax_evals = 6\n", "infeasible: mean_rms_current_A", 3},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n[optimiser]\nalgorithm = genetic\n", "algorithm", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrock_key = rock.nosuch\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n", "key 'rock_key': the base case refuses rock.nosuch", 2},
        /* the rock key spelt with spaces is still the varied f_ref's twin: caught */
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrock_key = inverter . f_ref\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n", "is also a [parameter]", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50, -5\n[objective]\nkey = specific_energy_kWh_m3\n", "refuses rock.rc_MPa = -5", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 600\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n", "refuses inverter.f_ref_Hz = 600", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50, 7O\n[objective]\nkey = specific_energy_kWh_m3\n", "key 'rocks': item 2: '7O': units are not accepted", 2},
        /* limits of the machine's own data */
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n[speed]\nrocks = 50\n"
         "[objective]\nkey = specific_energy_kWh_m3\n[constraint t]\nkey = peak_motor_torque_Nm\nmax_of = motor rating.no_such_Nm\n",
         "the case does not give 'motor rating.no_such_Nm'", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n[speed]\nrocks = 50\n"
         "[objective]\nkey = specific_energy_kWh_m3\n[constraint t]\nkey = peak_motor_torque_Nm\nmax = 2000\n"
         "max_of = motor rating.breakdown_torque_Nm\n", "give exactly one of 'max', 'min', 'max_of' or 'min_of'", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n[speed]\nrocks = 50\n"
         "[objective]\nkey = specific_energy_kWh_m3\n[constraint t]\nkey = peak_motor_torque_Nm\nmax = 2000\nfraction = 0.8\n",
         "a fraction scales a limit of the case's data", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n[speed]\nrocks = 50\n"
         "[objective]\nkey = specific_energy_kWh_m3\n[constraint t]\nkey = peak_motor_torque_Nm\nmax_of = breakdown_torque_Nm\n",
         "needs a key of the case's data as --set takes it", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n[speed]\nrocks = 50\n"
         "[objective]\nkey = specific_energy_kWh_m3\n[constraint t]\nkey = peak_motor_torque_Nm\nmax_of = motor rating.breakdown_torque_Nm\n"
         "fraction = -1\n", "fraction", 2},
        /* the rock strength also in set: the rock's value would win, the set one be ignored */
        {"[study]\ncase = ../data/r130/cutting.ini\nset = rock.rc_MPa=30\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n", "'rock.rc_MPa' is also set by [study] set", 2},
        /* a second parameter: its optimum would be in no column of the table */
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[parameter v]\nkey = cutting.slew_speed_m_s\nmin = 0.02\nmax = 0.1\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n", "optimise speed takes one [parameter]", 2},
        /* the output variant's key and bounds are checked before anything runs, as the rocks are
         * (they made a variant that failed at every evaluation: exit 3, its row still 'ok') */
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n"
         "[output variant]\nenabled = on\nkey = cutting.slew_speed_m_sx\nmin = 0.01\nmax = 0.2\n",
         "key 'key': the base case refuses cutting.slew_speed_m_sx", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n[output variant]\nenabled = on\nmin = 0.01\nmax = 50\n",
         "key 'max': the base case refuses cutting.slew_speed_m_s = 50", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n"
         "[output variant]\nenabled = on\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 30\n", "is also a [parameter] or the rock_key", 2},
        /* a variant without a feasible point says so in the row's message */
        {"[study]\ncase = ../data/r130/cutting.ini\nset = run.duration_s=3.5\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n[constraint out]\nkey = output_m3_h\nmax = 6\n"
         "[optimiser]\nstarts = 1\nmax_evals = 4\n[output variant]\nenabled = on\nmin = 0.15\nmax = 0.2\n",
         ",,,,,variant: infeasible: output_m3_h = ", 3},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char out[8192], *table, path[512];
        int rc;
        tk_write_file(dir, "bad.ini", bad[i].text);
        rc = run_cmd("optimise speed bad.ini --out bad", out, sizeof out);
        snprintf(path, sizeof path, "%s/bad/speed_schedule.csv", dir);
        table = rc == 3 ? tk_read_file(path) : NULL;
        TK_CHECK(rc == bad[i].rc && (strstr(out, bad[i].expect) || (table && strstr(table, bad[i].expect))),
                 "bad study %zu: exit %d, says '%s': %s", i, rc, bad[i].expect, out);
        free(table);
    }
    {
        /* the optimiser's table of an infeasible rock: no zeros for a point that does not exist */
        char *table;
        tk_write_file(dir, "bad.ini", bad[3].text);
        TK_CHECK(run_cmd("optimise speed bad.ini --out bad", NULL, 0) == 3, "infeasible again");
        table = read_out("bad/speed_schedule.csv");
        TK_CHECK(table && strstr(table, "\n50,,,,,,,,,,infeasible: mean_rms_current_A"), "an infeasible rock's cells are blank:\n%s",
                 table ? table : "(none)");
        free(table);
    }
    {
        /* outside the bounds is allowed (Table 4); a malformed point or one the case refuses is named */
        static const struct { const char *points, *expect; } points[] = {
            {"40 x", "point 1 needs 1 finite numbers, separated by spaces, points by ';': item 1: '40 x': units are not accepted"},
            {"nan", "point 1 needs 1 finite numbers, separated by spaces, points by ';': item 1: 'nan': NaN and Inf"},
            {"40; 45 50", "point 2 needs 1 finite numbers, separated by spaces, points by ';': more than 1 item"},
            {"40; 0x2d", "point 2 needs 1 finite numbers, separated by spaces, points by ';': item 1: '0x2d': hexadecimal"},
            {"40;; 45", "point 2 needs 1 finite numbers, separated by spaces, points by ';': it is empty"},
            {"40; 45;", "point 3 needs 1 finite numbers, separated by spaces, points by ';': it is empty"},
            {"40; -40", "point 2: the base case refuses it"},
        };
        for (size_t i = 0; i < sizeof points / sizeof points[0]; i++) {
            char text[1024], out[4096];
            snprintf(text, sizeof text, "[study]\ncase = ../data/r130/cutting.ini\nset = run.duration_s=3\n[parameter f]\nkey = inverter.f_ref_Hz\n"
                     "min = 20\nmax = 60\n[objective]\nkey = specific_energy_kWh_m3\n[compare]\npoints = %s\n", points[i].points);
            tk_write_file(dir, "bad.ini", text);
            TK_CHECK(run_cmd("optimise hybrid bad.ini --out bad", out, sizeof out) == 2 && strstr(out, "bad.ini:11") &&
                         strstr(out, "key 'points'") && strstr(out, points[i].expect) && !strstr(out, "optimum"),
                     "[compare] points = %s: exit 2 before evaluating, saying '%s': %s", points[i].points, points[i].expect, out);
        }
    }
    {
        char out[4096];
        tk_write_file(dir, "afile", "x\n");
        tk_write_file(dir, "bad.ini", bad[0].text);
        tk_write_file(dir, "ok.ini", "[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nmin = 20\nmax = 60\n"
                                     "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n");
        TK_CHECK(run_cmd("optimise speed ok.ini --out afile/sub", out, sizeof out) == 1 && strstr(out, "afile") && !strstr(out, "f_ref*"),
                 "an output folder that cannot be made: exit 1 before any evaluation: %s", out);
    }
    {
        char out[4096];
        tk_write_file(dir, "bad.ini", "[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref_Hz\nvalues = 20, x\n");
        TK_CHECK(run_cmd("sweep bad.ini --out bad", out, sizeof out) == 2 && strstr(out, "key 'values': item 2: 'x' is not a number"),
                 "a bad value list is refused, naming the item: %s", out);
    }
}

int main(void)
{
    char cmd[512], out[256];
    bin = getenv("CUTDRIVE_BIN");
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    snprintf(dir, sizeof dir, "build_test_optimise");
    snprintf(cmd, sizeof cmd, "rm -rf %s && mkdir -p %s/sw", dir, dir);
    tk_run(cmd, out, sizeof out);
    test_limits_of_the_machine();
    test_bad_studies();
    test_against_grid();
    test_threads();
    test_sweep();
    test_trusted_resume();
    test_study_checks();
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    tk_run(cmd, out, sizeof out);
    return tk_finish();
}
