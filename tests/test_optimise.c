/* test_optimise: the case runner, the sweep command and the design optimiser — the optimiser
 * against a dense grid search, thread-count independence, failed cases recorded, an interrupted
 * sweep resumed, bad study files refused. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
                            "[parameter f]\nkey = inverter.f_ref\nmin = 20\nmax = 60\n[speed]\nrocks = 30, 50, 70\n"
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
                            "[parameter k]\nkey = coupler1.k\nvalues = 1e3, 1e4\n"
                            "[parameter steps]\nkey = solver.max_steps\nvalues = 20, 50000\n");
    TK_CHECK(run_cmd("sweep sweep.ini --out sw --threads 2", out, sizeof out) == 1, "a sweep with failed cases exits 1: %s", out);
    snprintf(path, sizeof path, "%s/sw/sweep.csv", dir);
    first = tk_read_file(path);
    TK_CHECK(first && strstr(first, "solver failed") && strstr(first, "CV_TOO_MUCH_WORK") && strstr(first, ",ok,"),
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
    TK_CHECK(run_cmd("sweep sweep.ini --out sw --threads 1", out, sizeof out) == 1 && strstr(out, "resuming, 1 of 4"),
             "the sweep resumes where the journal stops: %s", out);
    snprintf(path, sizeof path, "%s/sw/sweep.csv", dir);
    again = tk_read_file(path);
    TK_CHECK(first && again && strcmp(first, again) == 0, "the resumed sweep gives the same table");
    TK_CHECK(run_cmd("sweep sweep.ini --out sw", out, sizeof out) == 1 && strstr(out, "resuming, 4 of 4"), "a finished sweep is not run again: %s", out);
    free(first), free(again), free(journal);
    snprintf(path, sizeof path, "%s/sw/sweep.md", dir);
    first = tk_read_file(path);
    TK_CHECK(first && strstr(first, "| case |") && strstr(first, "|---|"), "the Markdown table is written");
    free(first);
}

static void test_bad_studies(void)
{
    static const struct { const char *text, *expect; int rc; } bad[] = {
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref\nmin = 60\nmax = 20\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n", "bounds reversed", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_rf\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n", "f_rf", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kwh\n", "not a summary key", 2},
        {"[study]\ncase = ../data/r130/cutting.ini\nset = run.duration_s=3.5\n[parameter f]\nkey = inverter.f_ref\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n[constraint current]\nkey = mean_rms_current_A\nmax = 10\n"
         "[optimiser]\nstarts = 1\nmax_evals = 6\n", "infeasible: mean_rms_current_A", 1},
        {"[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref\nmin = 20\nmax = 60\n"
         "[speed]\nrocks = 50\n[objective]\nkey = specific_energy_kWh_m3\n[optimiser]\nalgorithm = genetic\n", "algorithm", 2},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char out[8192], *table, path[512];
        int rc;
        tk_write_file(dir, "bad.ini", bad[i].text);
        rc = run_cmd("optimise speed bad.ini --out bad", out, sizeof out);
        snprintf(path, sizeof path, "%s/bad/speed_schedule.csv", dir);
        table = rc == 1 ? tk_read_file(path) : NULL;
        TK_CHECK(rc == bad[i].rc && (strstr(out, bad[i].expect) || (table && strstr(table, bad[i].expect))),
                 "bad study %zu: exit %d, says '%s': %s", i, rc, bad[i].expect, out);
        free(table);
    }
    {
        char out[4096];
        tk_write_file(dir, "bad.ini", "[study]\ncase = ../data/r130/cutting.ini\n[parameter f]\nkey = inverter.f_ref\nvalues = 20, x\n");
        TK_CHECK(run_cmd("sweep bad.ini --out bad", out, sizeof out) == 2 && strstr(out, "values"), "a bad value list is refused: %s", out);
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
    test_bad_studies();
    test_against_grid();
    test_threads();
    test_sweep();
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    tk_run(cmd, out, sizeof out);
    return tk_finish();
}
