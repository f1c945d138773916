/* test_batch_api: the functions the Python module binds, from C, so that the sanitizer build
 * checks them with leak detection (the Python suites run under AddressSanitizer without it):
 * cutdrive_batch.h's cd_batch against single runs and across thread counts, its error paths,
 * cd_optimisation against design_opt's own solve, and cutdrive.h's binding functions (the
 * summary's figures by position, cd_param_describe, cd_case_jacobian). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cutdrive.h"
#include "cutdrive_batch.h"
#include "design_opt.h"
#include "testkit.h"

#define CASE "data/r130/cutting.ini"

static const char *const fixed[] = {"run.duration_s=3.5"};
static const char *const keys[] = {"specific_energy_kWh_m3", "peak_motor_torque_Nm"};

/* The figures of one run of CASE with the fixed override and own. */
static void single_run(const char *own, double *out)
{
    const char *over[] = {fixed[0], own};
    cd_case *c = tk_load_case(CASE, 2, over);
    cd_summary *s = malloc(cd_summary_size());
    if (c && s && tk_run_case(c, NULL, s))
        for (int k = 0; k < 2; k++)
            TK_CHECK(cd_summary_get(s, keys[k], &out[k]) == 0, "%s", keys[k]);
    free(s);
    cd_case_destroy(c);
}

static void batch_against_single_runs(void)
{
    static const char *const rocks[] = {"rock.rc_MPa=30", "rock.rc_MPa=60", "rock.rc_MPa=1000"};
    char err[1024];
    double by_threads[2][2][2];
    for (int t = 0; t < 2; t++) {
        cd_batch *b = cd_batch_create(CASE, 1, fixed, 2, keys, 1, err, sizeof err);
        TK_CHECK(b != NULL, "batch created: %s", err);
        if (!b)
            return;
        for (int i = 0; i < 2; i++)
            TK_CHECK(cd_batch_add(b, 1, &rocks[i], 1, err, sizeof err) == i, "run %d added: %s", i, err);
        TK_CHECK(cd_batch_add(b, 1, &rocks[2], 1, err, sizeof err) == -1 && strstr(err, "plausible range"),
                 "an implausible value refused when added: %s", err);
        TK_CHECK(strcmp(cd_batch_row(b, 0), "not run") == 0, "a run not yet run says so");
        TK_CHECK(cd_batch_run(b, t + 1) == 0, "no run failed");
        TK_CHECK(cd_batch_n_runs(b) == 2, "2 runs");
        for (int i = 0; i < 2; i++) {
            TK_CHECK(cd_batch_status(b, i) == CD_OK && strcmp(cd_batch_row(b, i), "ok") == 0, "run %d ok: %s", i, cd_batch_row(b, i));
            for (int k = 0; k < 2; k++)
                by_threads[t][i][k] = cd_batch_value(b, i, k);
        }
        TK_CHECK(isnan(cd_batch_value(b, 0, 2)) && isnan(cd_batch_value(b, 5, 0)), "out of range: NaN");
        cd_batch_destroy(b);
    }
    for (int i = 0; i < 2; i++) {
        double one[2] = {NAN, NAN};
        single_run(rocks[i], one);
        for (int k = 0; k < 2; k++) {
            TK_CHECK(by_threads[0][i][k] == one[k], "run %d %s: batch %.17g, single run %.17g", i, keys[k], by_threads[0][i][k], one[k]);
            TK_CHECK(by_threads[1][i][k] == one[k], "run %d %s on 2 threads: %.17g", i, keys[k], by_threads[1][i][k]);
        }
    }
}

static void batch_errors_and_failures(void)
{
    static const char *const bad_key[] = {"output_m3"};
    static const char *const bad_fixed[] = {"inverter.f_reff_Hz=3"};
    static const char *const budget[] = {"solver.step_budget=10"};
    char err[1024];
    cd_batch *b = cd_batch_create(CASE, 1, fixed, 1, bad_key, 1, err, sizeof err);
    TK_CHECK(!b && strstr(err, "'output_m3' is not a summary figure"), "an unknown figure refused: %s", err);
    b = cd_batch_create(CASE, 1, bad_fixed, 1, keys, 1, err, sizeof err);
    TK_CHECK(!b && strstr(err, "unknown key 'f_reff_Hz'"), "a bad fixed override refused: %s", err);
    b = cd_batch_create("data/r130/no_such.ini", 0, NULL, 1, keys, 1, err, sizeof err);
    TK_CHECK(!b && strstr(err, "no_such.ini"), "a missing case refused: %s", err);
    b = cd_batch_create(CASE, 1, fixed, 1, keys, -1, err, sizeof err);
    TK_CHECK(!b && strstr(err, "replicates"), "replicates < 0 refused: %s", err);
    cd_batch_destroy(NULL);
    b = cd_batch_create(CASE, 1, fixed, 1, keys, 1, err, sizeof err);
    if (!b)
        return;
    TK_CHECK(cd_batch_add(b, 1, budget, 1, err, sizeof err) == 0, "added: %s", err);
    TK_CHECK(cd_batch_run(b, 1) == 1, "the run over its budget fails");
    TK_CHECK(cd_batch_status(b, 0) == CD_ERR_BUDGET, "budget exceeded");
    TK_CHECK(strncmp(cd_batch_row(b, 0), "failed: budget exceeded, step budget exceeded", 45) == 0, "its row: %s", cd_batch_row(b, 0));
    TK_CHECK(strstr(cd_batch_message(b, 0), "step_budget = 10") != NULL, "its message: %s", cd_batch_message(b, 0));
    /* a run added after a run: only it runs next, the first keeps its row; past the arrays'
     * first growth (16 runs) too */
    for (int i = 1; i <= 16; i++)
        TK_CHECK(cd_batch_add(b, 1, budget, 0, err, sizeof err) == i, "run %d added: %s", i, err);
    TK_CHECK(strcmp(cd_batch_row(b, 16), "not run") == 0, "not run yet");
    TK_CHECK(cd_batch_run(b, 2) == 17, "17 runs over their budget");
    TK_CHECK(strncmp(cd_batch_row(b, 0), "failed: budget exceeded", 23) == 0 && strcmp(cd_batch_row(b, 0), cd_batch_row(b, 16)) == 0,
             "the first run's row kept: %s", cd_batch_row(b, 0));
    cd_batch_destroy(b);
}

static void optimisation_against_design_opt(void)
{
    static const char *const over[] = {"run.duration_s=3.5", "rock.rc_MPa=30"};
    char err[1024];
    cd_opt_problem pb;
    cd_opt_result want;
    int active = -1;
    cd_optimisation *o = cd_optimisation_create(CASE, 2, over, "specific_energy_kWh_m3", 0, 1, err, sizeof err);
    TK_CHECK(o != NULL, "problem created: %s", err);
    if (!o)
        return;
    TK_CHECK(cd_optimisation_solve(o, 1, err, sizeof err) == -1 && strstr(err, "no decision parameter"), "no parameter: %s", err);
    TK_CHECK(cd_optimisation_add_parameter(o, "inverter.f_ref_Hz", 20, 1000, 0, err, sizeof err) == -1 &&
             strstr(err, "the case refuses inverter.f_ref_Hz = 1000"), "a bound the case refuses: %s", err);
    TK_CHECK(cd_optimisation_add_parameter(o, "inverter.f_ref_Hz", 20, 60, 0, err, sizeof err) == 0, "parameter: %s", err);
    TK_CHECK(cd_optimisation_add_constraint(o, "mean_rms_current_A", 188, 1, err, sizeof err) == 0, "constraint: %s", err);
    TK_CHECK(cd_optimisation_add_constraint(o, "no_such_figure", 1, 1, err, sizeof err) == -1, "an unknown figure refused");
    TK_CHECK(cd_optimisation_add_report(o, "output_m3_h", err, sizeof err) == 0, "report: %s", err);
    TK_CHECK(cd_optimisation_configure(o, "simplex", 0, 0, 0, err, sizeof err) == -1 && strstr(err, "'simplex'"), "%s", err);
    TK_CHECK(cd_optimisation_configure(o, NULL, 0, 6, 2, err, sizeof err) == 0, "configured: %s", err);
    TK_CHECK(cd_optimisation_solve(o, 2, err, sizeof err) == 0, "solved: %s", err);

    cd_opt_problem_init(&pb, CASE);
    pb.n_fixed = 2;
    for (int i = 0; i < 2; i++)
        snprintf(pb.fixed[i], sizeof pb.fixed[i], "%s", over[i]);
    cd_replicate_rule_fixed(&pb.rule, 1);
    pb.n_params = 1;
    snprintf(pb.params[0].key, sizeof pb.params[0].key, "inverter.f_ref_Hz");
    pb.params[0].min = 20, pb.params[0].max = 60;
    snprintf(pb.objective, sizeof pb.objective, "specific_energy_kWh_m3");
    pb.n_con = 1;
    snprintf(pb.con[0].key, sizeof pb.con[0].key, "mean_rms_current_A");
    pb.con[0].limit = 188, pb.con[0].upper = 1;
    pb.n_report = 1;
    snprintf(pb.report[0], sizeof pb.report[0], "output_m3_h");
    pb.max_evals = 6, pb.starts = 2;
    TK_CHECK(cd_opt_solve(&pb, &want) == 0, "design_opt solves it");
    TK_CHECK(cd_optimisation_feasible(o) == want.feasible && want.feasible, "feasible");
    TK_CHECK(cd_optimisation_x(o, 0) == want.x[0], "x %.17g, design_opt %.17g", cd_optimisation_x(o, 0), want.x[0]);
    TK_CHECK(cd_optimisation_objective(o) == want.objective, "objective %.17g", cd_optimisation_objective(o));
    TK_CHECK(cd_optimisation_constraint(o, 0, &active) == want.con_value[0] && active == want.con_active[0], "constraint");
    TK_CHECK(cd_optimisation_report(o, 0) == want.report[0], "report");
    TK_CHECK(cd_optimisation_evals(o) == want.evals, "evaluations %d, design_opt %d", cd_optimisation_evals(o), want.evals);
    TK_CHECK(strcmp(cd_optimisation_result(o), cd_opt_result_name(want.nlopt_code)) == 0, "NLopt's result");
    TK_CHECK(strcmp(cd_optimisation_row(o), "ok") == 0, "row %s", cd_optimisation_row(o));
    cd_optimisation_destroy(o);
    cd_optimisation_destroy(NULL);
}

static void binding_functions(void)
{
    const char *unit = NULL, *meaning = NULL, *models = NULL;
    const char *over[] = {"run.duration_s=0.2"};
    cd_case *c = tk_load_case("data/r130/startup.ini", 1, over);
    cd_summary *s = malloc(cd_summary_size());
    double v = 0, *y, *jac;
    int n, found = 0;
    TK_CHECK(cd_summary_size() == sizeof(cd_summary), "the summary's size");
    TK_CHECK(cd_param_describe("inverter", "f_ref_Hz", &unit, &meaning, &models) == 0 && strcmp(unit, "Hz") == 0 &&
             strcmp(models, "A3") == 0, "the catalogue on inverter.f_ref_Hz: %s, %s", unit ? unit : "-", models ? models : "-");
    TK_CHECK(cd_param_describe("shaft K1c", "k_Nm_per_rad", &unit, NULL, NULL) == 0, "a pattern section");
    TK_CHECK(cd_param_describe("inverter", "no_such_key", &unit, NULL, NULL) == -1, "an unknown key");
    if (!c || !s || !tk_run_case(c, NULL, s)) {
        free(s);
        cd_case_destroy(c);
        return;
    }
    TK_CHECK(cd_summary_n_figures(s) == CD_SUMMARY_N_FIGURES + s->n_extra, "the figures' count");
    for (int i = 0; i < cd_summary_n_figures(s); i++) {
        double got;
        const char *key = cd_summary_figure(s, i, &v);
        TK_CHECK(key && cd_summary_get(s, key, &got) == 0 && (got == v || (isnan(got) && isnan(v))), "figure %d", i);
        found += key && strcmp(key, "mean_rotor_speed_rad_s") == 0 && v == s->mean_rotor_speed_rad_s;
    }
    TK_CHECK(found == 1, "mean_rotor_speed_rad_s among them");
    TK_CHECK(cd_summary_figure(s, -1, &v) == NULL && cd_summary_figure(s, cd_summary_n_figures(s), &v) == NULL, "out of range");
    TK_CHECK(strcmp(cd_summary_warning(s), s->warning) == 0, "the warning");
    n = cd_case_n_states(c);
    y = calloc((size_t)n, sizeof *y);
    jac = calloc((size_t)n * (size_t)n, sizeof *jac);
    if (y && jac) {
        cd_case_initial_state(c, y);
        TK_CHECK(cd_case_jacobian(c, 0.01, y, jac) == 0, "the Jacobian at rest");
        int psi = cd_case_find_state(c, "psi_sd");
        /* d(dpsi_sd/dt)/d psi_sd = -Rs / sigma Ls-ish: negative (the stator flux decays) */
        TK_CHECK(psi >= 0 && jac[psi + (size_t)n * (size_t)psi] < 0, "d psi_sd' / d psi_sd < 0");
    }
    free(y);
    free(jac);
    free(s);
    cd_case_destroy(c);
}

int main(void)
{
    batch_against_single_runs();
    batch_errors_and_failures();
    optimisation_against_design_opt();
    binding_functions();
    return tk_finish();
}
