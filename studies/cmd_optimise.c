/* cmd_optimise: `cutdrive optimise speed|coupling|hybrid STUDY.ini --out DIR [--threads N]` —
 * the design problems O1-O3 of MODELS.md over a study file (study.h), solved with NLopt
 * (design_opt.h), tables into DIR.
 *
 * Beyond study.h's sections:
 *   [objective]        key = SUMMARY_KEY; sense = min | max
 *   [constraint NAME]  key = SUMMARY_KEY; max = LIMIT (or min = LIMIT), or a limit of the machine's
 *                      own data: max_of = SECTION.KEY (or min_of), times fraction (default 1),
 *                      e.g. max_of = motor rating.breakdown_torque_Nm, fraction = 0.8
 *   [optimiser]        algorithm = cobyla | neldermead | sbplx | bobyqa; xtol; max_evals; starts
 *   speed:    [speed] rock_key = rock.rc_MPa; rocks = 20, 40, ... (one problem per rock strength, solved
 *             in parallel); [output variant] enabled = on; key = cutting.slew_speed_m_s; min; max
 *             (also choose the slewing speed to maximise output_m3_h under the same limits)
 *   coupling, hybrid: one problem; [compare] points = a b; c d; ... (parameter values, in
 *             [parameter] order) evaluated beside the optimum, e.g. Table 4's coupler groups.
 * Every key, default, check and table column: docs/studies.md.
 * The starts run in parallel (cd_run_tasks: threads, and MPI processes under mpirun, rank 0
 * writing the tables); a start's end point does not depend on where it ran.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"
#include "design_opt.h"
#include "result_table.h"
#include "runner.h"
#include "study.h"
#include "text.h"

#define MAX_ROCKS 64

/* optimise speed|coupling|hybrid STUDY.ini ...: the problem's word, then study.h's arguments.
 * 0 to go on, or -1 with *status the exit status. */
static int parse_args(int argc, char **argv, cd_study_args *a, int *status)
{
    static const char *const kinds[] = {"speed", "coupling", "hybrid"};
    cd_cli_suggest s;
    if (cd_study_args_parse(argc, argv, "optimise", 1, a, status) != 0)
        return -1;
    cd_cli_suggest_begin(&s, a->kind);
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        if (strcmp(a->kind, kinds[k]) == 0)
            return 0;
        cd_cli_suggest_try(&s, kinds[k]);
    }
    if (cd_cli_suggest_best(&s))
        fprintf(stderr, "cutdrive optimise: unknown problem '%s' (did you mean '%s'?)\n", a->kind, cd_cli_suggest_best(&s));
    else
        fprintf(stderr, "cutdrive optimise: unknown problem '%s' (speed, coupling or hybrid)\n", a->kind);
    *status = 2;
    return -1;
}

/* Where a constraint's limit comes from: the study's number, or fraction x a number of the
 * base case's data (resolved by check_case, so --case moves it with the machine). */
typedef struct limit_source {
    char of[CD_STUDY_MAX_KEY]; /* SECTION.KEY of the case, or "" for a number of the study */
    double fraction;
    char note[256];            /* "peak_motor_torque_Nm <= 2383 (0.8 x motor rating.breakdown_torque_Nm 2978.5)" */
} limit_source;

/* The limit of constraint section sec: max / min, or max_of / min_of with fraction. */
static int load_limit(const cd_study *s, const char *sec, cd_opt_constraint *c, limit_source *src, char *err, size_t errlen)
{
    const char *of_max = NULL, *of_min = NULL;
    int has_max, has_min, has_of_max, has_of_min, has_fraction;
    double lo = NAN, hi = NAN;
    src->fraction = 1.0;
    src->of[0] = '\0';
    if ((has_max = cd_params_get_double(s->p, sec, "max", CD_PARAM_ANY, &hi, err, errlen)) < 0 ||
        (has_min = cd_params_get_double(s->p, sec, "min", CD_PARAM_ANY, &lo, err, errlen)) < 0 ||
        (has_of_max = cd_params_get_string(s->p, sec, "max_of", &of_max, err, errlen)) < 0 ||
        (has_of_min = cd_params_get_string(s->p, sec, "min_of", &of_min, err, errlen)) < 0 ||
        (has_fraction = cd_params_get_double(s->p, sec, "fraction", CD_PARAM_POSITIVE, &src->fraction, err, errlen)) < 0)
        return -1;
    if ((has_max == 0) + (has_min == 0) + (has_of_max == 0) + (has_of_min == 0) != 1) {
        cd_params_error(s->p, sec, NULL, err, errlen, "give exactly one of 'max', 'min', 'max_of' or 'min_of'");
        return -1;
    }
    if ((has_max == 0 || has_min == 0) && has_fraction == 0) {
        cd_params_error(s->p, sec, "fraction", err, errlen, "a fraction scales a limit of the case's data (max_of, min_of), not a number");
        return -1;
    }
    c->upper = has_max == 0 || has_of_max == 0;
    c->limit = has_max == 0 ? hi : lo;
    if (has_of_max == 0 || has_of_min == 0) {
        const char *of = has_of_max == 0 ? of_max : of_min;
        if (strlen(of) >= sizeof src->of || !strchr(of, '.')) {
            cd_params_error(s->p, sec, has_of_max == 0 ? "max_of" : "min_of", err, errlen,
                            "needs a key of the case's data as --set takes it (SECTION.KEY), shorter than %d characters",
                            (int)sizeof src->of);
            return -1;
        }
        snprintf(src->of, sizeof src->of, "%s", of);
        c->limit = NAN; /* until check_case reads it from the base case */
    }
    return 0;
}

/* The problem the study describes (objective, constraints, optimiser; parameters from study.h). */
static int load_problem(const cd_study *s, cd_opt_problem *pb, limit_source *src, char *err, size_t errlen)
{
    static const char *const senses[] = {"min", "max", NULL};
    static const char *const algs[] = {"cobyla", "neldermead", "sbplx", "bobyqa", NULL};
    const char *key, *secs[CD_OPT_MAX_CON + 1];
    size_t n_con;
    int alg = 0;
    cd_opt_problem_init(pb, s->case_path);
    if (s->n_params < 1 || s->n_params > CD_OPT_MAX_PARAMS) {
        snprintf(err, errlen, "%.400s: an optimisation needs 1..%d [parameter] sections", s->path, CD_OPT_MAX_PARAMS);
        return -1;
    }
    for (int i = 0; i < s->n_fixed; i++)
        snprintf(pb->fixed[pb->n_fixed++], sizeof pb->fixed[0], "%s", s->fixed[i]);
    for (int i = 0; i < s->n_params; i++) {
        snprintf(pb->params[i].key, sizeof pb->params[i].key, "%s", s->params[i].key);
        pb->params[i].min = s->params[i].min;
        pb->params[i].max = s->params[i].max;
        pb->params[i].log = s->params[i].log;
    }
    pb->n_params = s->n_params;
    if (cd_params_get_string(s->p, "objective", "key", &key, err, errlen) != 0) {
        snprintf(err, errlen, "%.400s: section [objective] needs 'key' (a summary key)", s->path);
        return -1;
    }
    snprintf(pb->objective, sizeof pb->objective, "%s", key);
    if (cd_params_get_choice(s->p, "objective", "sense", senses, &pb->maximise, err, errlen) < 0 ||
        cd_params_get_choice(s->p, "optimiser", "algorithm", algs, &alg, err, errlen) < 0 ||
        cd_params_get_double(s->p, "optimiser", "xtol", CD_PARAM_POSITIVE, &pb->xtol, err, errlen) < 0 ||
        cd_params_get_int(s->p, "optimiser", "max_evals", 3, 100000, &pb->max_evals, err, errlen) < 0 ||
        cd_params_get_int(s->p, "optimiser", "starts", 1, 64, &pb->starts, err, errlen) < 0)
        return -1;
    pb->algorithm = (cd_opt_algorithm)alg;
    n_con = cd_params_sections_with_prefix(s->p, "constraint ", secs, CD_OPT_MAX_CON + 1);
    if (n_con > CD_OPT_MAX_CON) {
        snprintf(err, errlen, "%.400s: at most %d [constraint] sections", s->path, CD_OPT_MAX_CON);
        return -1;
    }
    for (size_t i = 0; i < n_con; i++) {
        cd_opt_constraint *c = &pb->con[pb->n_con];
        if (cd_params_get_string(s->p, secs[i], "key", &key, err, errlen) != 0) {
            cd_params_error(s->p, secs[i], "key", err, errlen, "a constraint needs 'key' (a summary key)");
            return -1;
        }
        snprintf(c->key, sizeof c->key, "%s", key);
        if (load_limit(s, secs[i], c, &src[pb->n_con], err, errlen) != 0)
            return -1;
        pb->n_con++;
    }
    for (int k = 0; k < s->n_metrics && pb->n_report < CD_OPT_MAX_KEYS; k++)
        snprintf(pb->report[pb->n_report++], sizeof pb->report[0], "%s", s->metrics[k]);
    return 0;
}

/* The limits taken from the case's data, and the note every limit gets in the tables. */
static int resolve_limits(cd_case *c, cd_opt_problem *pb, limit_source *src, const char *study, char *err, size_t errlen)
{
    for (int i = 0; i < pb->n_con; i++) {
        cd_opt_constraint *k = &pb->con[i];
        const char *rel = k->upper ? "<=" : ">=";
        if (src[i].of[0]) {
            double v = NAN;
            int rc = cd_case_param_value(c, src[i].of, &v);
            if (rc != 0 || !isfinite(v)) {
                snprintf(err, errlen, "%.300s: constraint on %s: the case %s '%s' (%s_of takes a number of the machine's data, "
                         "e.g. motor rating.rated_current_A)", study, k->key, rc > 0 ? "does not give" : "has no number for",
                         src[i].of, k->upper ? "max" : "min");
                return -1;
            }
            k->limit = src[i].fraction * v;
            snprintf(src[i].note, sizeof src[i].note, "%s %s %.6g (%g x %s %.6g of the case)", k->key, rel, k->limit,
                     src[i].fraction, src[i].of, v);
        } else
            snprintf(src[i].note, sizeof src[i].note, "%s %s %.6g (the study's number)", k->key, rel, k->limit);
    }
    return 0;
}

/* The objective's and constraints' keys must be summary keys of the case; the limits of the
 * case's data are read from it. */
static int check_case(cd_opt_problem *pb, limit_source *src, const char *study, char *err, size_t errlen)
{
    char why[512];
    const char *over[CD_JOB_MAX_OVERRIDES];
    cd_case *c;
    int n = 0, bad = -1;
    for (int i = 0; i < pb->n_fixed; i++)
        over[n++] = pb->fixed[i];
    c = cd_case_load(pb->case_path, n, over, why, sizeof why);
    if (!c) {
        snprintf(err, errlen, "%.300s: the base case refuses the study's settings: %s", study, why);
        return -1;
    }
    cd_print_case_notes("optimise", c);
    /* over replicates a key may name a statistic (robust design: peak_motor_torque_Nm_p95) */
    int (*known)(const cd_case *, const char *) = cd_replicate_rule_max(&pb->rule) > 1 ? cd_case_has_replicate_key
                                                                                        : cd_case_has_summary_key;
    if (!known(c, pb->objective))
        bad = 0;
    for (int i = 0; bad < 0 && i < pb->n_con; i++)
        if (!known(c, pb->con[i].key))
            bad = 1 + i;
    if (bad < 0 && resolve_limits(c, pb, src, study, err, errlen) != 0) {
        cd_case_destroy(c);
        return -1;
    }
    if (bad >= 0) {
        const char *key = bad == 0 ? pb->objective : pb->con[bad - 1].key;
        snprintf(err, errlen, "%.300s: '%s' is not a summary key of this case%s", study, key,
                 cd_case_has_replicate_key(c, key) ? " (a statistic of replicates: give [uncertainty] or --replicates)" : "");
    }
    cd_case_destroy(c);
    if (bad >= 0)
        return -1;
    return 0;
}

/* The head of an optimiser table: what made it, its limits (columns.py --limits reads the
 * "constraint:" lines), what it fixed, and the base case's resolved parameters. */
static void table_preamble(cd_table *t, const char *kind, const cd_study *s, const cd_opt_problem *pb, const limit_source *src)
{
    const char *fixed[CD_JOB_MAX_OVERRIDES];
    cd_table_note(t, "cutdrive %s optimise %s, study %s, base case %s; objective %s (%s), NLopt %s, %d starts", cd_version(), kind,
                  s->path, pb->case_path, pb->objective, pb->maximise ? "max" : "min", cd_opt_algorithm_name(pb->algorithm),
                  pb->starts);
    if (cd_replicate_rule_max(&pb->rule) > 1) {
        char words[256];
        cd_replicate_rule_describe(&pb->rule, words, sizeof words);
        cd_table_note(t, "every evaluation over %s (the same seeds at every point); a plain figure is its mean over them", words);
    }
    for (int i = 0; i < pb->n_con; i++)
        cd_table_note(t, "constraint: %s", src[i].note);
    for (int i = 0; i < pb->n_fixed; i++) {
        cd_table_note(t, "fixed: %s", pb->fixed[i]);
        fixed[i] = pb->fixed[i];
    }
    cd_table_case_provenance(t, pb->case_path, pb->n_fixed, fixed);
}

static void active_list(const cd_opt_problem *pb, const cd_opt_result *r, char *buf, size_t len)
{
    buf[0] = '\0';
    for (int i = 0; i < pb->n_con; i++)
        if (r->con_active[i]) {
            size_t l = strlen(buf);
            snprintf(buf + l, len - l, "%s%s %s %g", l ? "; " : "", pb->con[i].key, pb->con[i].upper ? "<=" : ">=", pb->con[i].limit);
        }
    if (!buf[0])
        snprintf(buf, len, "none");
}

/* The output folder exists and takes a file: found before the first evaluation, not after.
 * Rank 0 writes the tables, so rank 0 looks; under MPI every rank gets its verdict (the message
 * is rank 0's). */
static int writable(const char *dir, char *err, size_t errlen)
{
    char probe[4200];
    FILE *f = NULL;
    int rc = 0;
    if (cd_runner_rank() == 0) {
        snprintf(probe, sizeof probe, "%s/.cutdrive_write_test", dir);
        if (cd_make_dir(dir, err, errlen) != 0)
            rc = -1;
        else if (!(f = fopen(probe, "w")) || fputs("x\n", f) < 0 || fclose(f) != 0) {
            snprintf(err, errlen, "%s: cannot write into the output folder: %s", dir, strerror(errno ? errno : EIO));
            rc = -1;
        }
        if (f)
            remove(probe);
    }
    return cd_runner_share_int(rc);
}

/* A job of the base problem at its parameters' lower bounds: the study's settings, for the
 * checks that add one key more (a rock, the variant's bound) and load the case. */
static void base_job(const cd_opt_problem *base, cd_job *job)
{
    memset(job, 0, sizeof *job);
    job->case_path = base->case_path;
    for (int i = 0; i < base->n_fixed; i++)
        snprintf(job->overrides[job->n_overrides++], sizeof job->overrides[0], "%s", base->fixed[i]);
    for (int i = 0; i < base->n_params; i++)
        cd_job_add(job, base->params[i].key, base->params[i].min);
}

/* Every rock strength with the study's settings: a case the base case accepts (bad input, exit
 * 2, before anything runs). */
static int check_rocks(const cd_study *s, const cd_opt_problem *base, const char *raw_key, const double *rocks, int n_rocks,
                       char *err, size_t errlen)
{
    char rock_key[CD_STUDY_MAX_KEY];
    if (strlen(raw_key) >= CD_STUDY_MAX_KEY || cd_params_normalise_key(raw_key, rock_key, sizeof rock_key) != 0) {
        cd_params_error(s->p, "speed", "rock_key", err, errlen, "needs a key --set takes (section.key), shorter than %d characters",
                        CD_STUDY_MAX_KEY);
        return -1;
    }
    for (int i = 0; i < base->n_params; i++)
        if (strcmp(base->params[i].key, rock_key) == 0) {
            cd_params_error(s->p, "speed", "rock_key", err, errlen, "'%s' is also a [parameter]: a key may be varied once", rock_key);
            return -1;
        }
    if (cd_study_fixed_index(s, rock_key) >= 0) { /* the rock's value is applied after set's: set's would be ignored */
        cd_params_error(s->p, "speed", "rock_key", err, errlen, "'%s' is also set by [study] set (%s): a key is set or varied, not both",
                        rock_key, cd_params_where(s->p, "study", "set"));
        return -1;
    }
    for (int r = 0; r < n_rocks; r++) {
        cd_job job;
        char why[512];
        base_job(base, &job);
        if (cd_job_add(&job, rock_key, rocks[r]) != 0 || cd_job_load_check(&job, NULL, why, sizeof why) != 0) {
            /* a key the case does not have is the rock_key's fault, a value it refuses the rock's */
            int bad_key = strstr(why, "unknown key") || strstr(why, "unknown section") || strstr(why, "no section");
            cd_params_error(s->p, "speed", bad_key ? "rock_key" : "rocks", err, errlen, "the base case refuses %s = %g: %s",
                            rock_key, rocks[r], why);
            return -1;
        }
    }
    return 0;
}

/* The output variant's slewing-speed key: a key --set takes, varied once, and the base case
 * accepts both its bounds (bad input, exit 2, before anything runs: not a variant that fails
 * at every evaluation). The normalised key into key. */
static int check_variant(const cd_study *s, const cd_opt_problem *base, const char *raw_rock_key, double rock, const char *raw_key,
                         double v_min, double v_max, char *key, size_t keylen, char *err, size_t errlen)
{
    char rock_key[CD_STUDY_MAX_KEY];
    const double v[2] = {v_min, v_max};
    if (strlen(raw_key) >= CD_STUDY_MAX_KEY || keylen < CD_STUDY_MAX_KEY || cd_params_normalise_key(raw_key, key, keylen) != 0) {
        cd_params_error(s->p, "output variant", "key", err, errlen, "needs a key --set takes (section.key), shorter than %d characters",
                        CD_STUDY_MAX_KEY);
        return -1;
    }
    if (cd_params_normalise_key(raw_rock_key, rock_key, sizeof rock_key) != 0)
        rock_key[0] = '\0'; /* (refused by check_rocks before) */
    int twice = strcmp(rock_key, key) == 0;
    for (int i = 0; i < base->n_params; i++)
        twice = twice || strcmp(base->params[i].key, key) == 0;
    if (twice) {
        cd_params_error(s->p, "output variant", "key", err, errlen, "'%s' is also a [parameter] or the rock_key: a key may be varied once",
                        key);
        return -1;
    }
    if (cd_study_fixed_index(s, key) >= 0) {
        cd_params_error(s->p, "output variant", "key", err, errlen, "'%s' is also set by [study] set (%s): a key is set or varied, not both",
                        key, cd_params_where(s->p, "study", "set"));
        return -1;
    }
    for (int b = 0; b < 2; b++) {
        cd_job job;
        char why[512];
        base_job(base, &job);
        if (cd_job_add(&job, rock_key, rock) != 0 || cd_job_add(&job, key, v[b]) != 0 ||
            cd_job_load_check(&job, NULL, why, sizeof why) != 0) {
            int bad_key = strstr(why, "unknown key") || strstr(why, "unknown section") || strstr(why, "no section");
            cd_params_error(s->p, "output variant", bad_key ? "key" : b ? "max" : "min", err, errlen, "the base case refuses %s = %g: %s", key,
                            v[b], why);
            return -1;
        }
    }
    return 0;
}

/* ---- O1: the head-speed schedule ---- */

typedef struct speed_tasks {
    const cd_opt_problem *pb; /* the problems, each solved from `starts` starts */
    int starts;
} speed_tasks;

static void speed_task(int i, void *result, void *ctx)
{
    const speed_tasks *t = ctx;
    cd_opt_solve_start(&t->pb[i / t->starts], i % t->starts, result);
}

static int optimise_speed(const cd_study *s, const cd_opt_problem *base, const limit_source *src, const cd_study_args *a, char *err,
                          size_t errlen)
{
    static const char *const onoff[] = {"off", "on", NULL};
    const char *rock_key = "rock.rc_MPa", *text, *raw_v_key = "cutting.slew_speed_m_s";
    char v_key[CD_STUDY_MAX_KEY] = "";
    double rocks[MAX_ROCKS], v_min = NAN, v_max = NAN;
    int n_rocks, variant = 0, n_prob, fails = 0;
    cd_opt_problem *pb;
    cd_opt_result *res;
    cd_table t;
    cd_text_list_error list_err;
    if (cd_params_get_string(s->p, "speed", "rock_key", &rock_key, err, errlen) < 0)
        return -1;
    if (cd_params_get_string(s->p, "speed", "rocks", &text, err, errlen) != 0) {
        snprintf(err, errlen, "%.400s: [speed] needs 'rocks' (rock strengths, comma-separated, at most %d)", s->path, MAX_ROCKS);
        return -1;
    }
    if ((n_rocks = cd_text_number_list(text, ",", rocks, MAX_ROCKS, &list_err)) < 0) {
        cd_params_error(s->p, "speed", "rocks", err, errlen, "%s; expected rock strengths, comma-separated, at most %d", list_err.why,
                        MAX_ROCKS);
        return -1;
    }
    if (cd_params_get_choice(s->p, "output variant", "enabled", onoff, &variant, err, errlen) < 0 ||
        cd_params_get_string(s->p, "output variant", "key", &raw_v_key, err, errlen) < 0)
        return -1;
    if (cd_params_get_double(s->p, "output variant", "min", CD_PARAM_POSITIVE, &v_min, err, errlen) < 0 ||
        cd_params_get_double(s->p, "output variant", "max", CD_PARAM_POSITIVE, &v_max, err, errlen) < 0)
        return -1;
    if (variant && (isnan(v_min) || isnan(v_max))) {
        cd_params_error(s->p, "output variant", "min", err, errlen, "enabled = on needs the slewing speed's 'min' and 'max'");
        return -1;
    }
    if (variant && !(v_max > v_min)) {
        cd_params_error(s->p, "output variant", "max", err, errlen, "bounds reversed or empty: min = %g, max = %g", v_min, v_max);
        return -1;
    }
    if (variant && base->n_params >= CD_OPT_MAX_PARAMS) {
        cd_params_error(s->p, "output variant", "enabled", err, errlen,
                        "the variant adds the slewing speed to the %d parameters: at most %d in all", base->n_params, CD_OPT_MAX_PARAMS);
        return -1;
    }
    if (base->n_params != 1) {
        /* the table has one column for the optimum (f_ref_Hz): a second parameter's would be lost */
        char sec[80];
        snprintf(sec, sizeof sec, "parameter %s", s->params[1].name);
        cd_params_error(s->p, sec, NULL, err, errlen, "optimise speed takes one [parameter] (the set frequency: the table's f_ref_Hz), "
                        "not %d (optimise hybrid or coupling take up to %d)", base->n_params, CD_OPT_MAX_PARAMS);
        return -1;
    }
    if (cd_params_check_unused(s->p, err, errlen) != 0 || check_rocks(s, base, rock_key, rocks, n_rocks, err, errlen) != 0)
        return -1;
    if (variant && check_variant(s, base, rock_key, rocks[0], raw_v_key, v_min, v_max, v_key, sizeof v_key, err, errlen) != 0)
        return -1;
    if (writable(a->out, err, errlen) != 0)
        return -2;
    n_prob = n_rocks * (variant ? 2 : 1);
    pb = calloc((size_t)n_prob, sizeof *pb);
    res = calloc((size_t)n_prob, sizeof *res);
    if (!pb || !res) {
        free(pb), free(res);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int r = 0; r < n_rocks; r++) {
        for (int v = 0; v < (variant ? 2 : 1); v++) {
            cd_opt_problem *p = &pb[r * (variant ? 2 : 1) + v];
            *p = *base;
            snprintf(p->fixed[p->n_fixed++], sizeof p->fixed[0], "%s=%.17g", rock_key, rocks[r]);
            if (v == 1) { /* the variant: also the slewing speed, for the most output */
                cd_opt_param *q = &p->params[p->n_params++];
                snprintf(q->key, sizeof q->key, "%s", v_key);
                q->min = v_min, q->max = v_max, q->log = 0;
                snprintf(p->objective, sizeof p->objective, "output_m3_h");
                p->maximise = 1;
            }
        }
    }
    /* every (problem, start) pair is a task: 6 rocks x 3 starts balance far better on a few
     * threads (and MPI processes) than 6 whole problems; the merge per problem is the same
     * whatever the order or the place a start ran */
    {
        speed_tasks tasks = {pb, base->starts < 64 ? base->starts : 64};
        int n_tasks = n_prob * tasks.starts;
        cd_opt_result *parts = calloc((size_t)n_tasks, sizeof *parts);
        if (!parts) {
            free(pb), free(res);
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        cd_run_tasks(n_tasks, a->threads, speed_task, &tasks, parts, sizeof *parts, isatty(2) ? "optimiser starts" : NULL);
        for (int i = 0; i < n_prob; i++)
            cd_opt_merge(&pb[i], parts + (size_t)i * (size_t)tasks.starts, tasks.starts, &res[i]);
        free(parts);
    }
    if (cd_runner_rank() != 0) { /* every rank holds the results; rank 0 writes them */
        free(pb), free(res);
        return 0;
    }
    /* the schedule table */
    {
        /* columns named as everywhere else: the rock and parameter keys as --set takes them, the
         * figures by their summary keys */
        static const char *const keys[] = {"mean_head_speed_rad_s", "specific_energy_kWh_m3", "mean_motor_torque_Nm",
                                           "peak_motor_torque_Nm", "amplitude_motor_torque_Nm", "mean_rms_current_A",
                                           "efficiency", "output_m3_h"};
        static const char *const tail[] = {"status", "nlopt_result", "evaluations"};
        char name[sizeof base->params[0].key + 16];
        int n_cols = variant ? 18 : 14;
        if (cd_table_init(&t, n_cols) != 0) {
            free(pb), free(res);
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        cd_table_head(&t, 0, rock_key);
        cd_table_head(&t, 1, base->params[0].key);
        for (int k = 0; k < 8; k++)
            cd_table_head(&t, 2 + k, keys[k]);
        for (int k = 0; k < 3; k++)
            cd_table_head(&t, 10 + k, tail[k]);
        if (variant) {
            snprintf(name, sizeof name, "variant_%s", base->params[0].key);
            cd_table_head(&t, 13, name);
            snprintf(name, sizeof name, "variant_%s", v_key);
            cd_table_head(&t, 14, name);
            cd_table_head(&t, 15, "variant_output_m3_h");
            cd_table_head(&t, 16, "variant_specific_energy_kWh_m3");
        }
        cd_table_head(&t, n_cols - 1, "message");
        table_preamble(&t, "speed", s, base, src);
        for (int r = 0; r < n_rocks; r++) {
            int stride = variant ? 2 : 1, row = cd_table_add_row(&t);
            const cd_opt_result *o = &res[r * stride];
            const cd_opt_problem *p = &pb[r * stride];
            double fig[8];
            char act[512], vnote[1024] = "";
            /* the figures at the optimum: re-read from the report keys the base problem carries */
            for (int k = 0; k < 8; k++) {
                fig[k] = NAN;
                for (int j = 0; j < p->n_report; j++)
                    if (strcmp(p->report[j], keys[k]) == 0)
                        fig[k] = o->report[j];
                if (strcmp(p->objective, keys[k]) == 0)
                    fig[k] = o->objective;
            }
            if (o->feasible) {
                char lim[400];
                active_list(p, o, lim, sizeof lim);
                snprintf(act, sizeof act, "ok, active limits: %s", lim);
            } else
                cd_opt_row_cell(p, o, act, sizeof act);
            cd_table_set_number(&t, row, 0, rocks[r]);
            cd_table_set_number(&t, row, 1, o->feasible ? o->x[0] : NAN);
            for (int k = 0; k < 8; k++)
                cd_table_set_number(&t, row, 2 + k, o->feasible ? fig[k] : NAN);
            cd_table_set(&t, row, 10, "%s", act);
            cd_table_set(&t, row, 11, "%s", cd_opt_result_name(o->nlopt_code));
            cd_table_set(&t, row, 12, "%d", o->evals);
            if (variant) {
                const cd_opt_result *w = &res[r * stride + 1];
                double e = NAN;
                for (int j = 0; j < pb[r * stride + 1].n_report; j++)
                    if (strcmp(pb[r * stride + 1].report[j], "specific_energy_kWh_m3") == 0)
                        e = w->report[j];
                cd_table_set_number(&t, row, 13, w->feasible ? w->x[0] : NAN);
                cd_table_set_number(&t, row, 14, w->feasible ? w->x[pb[r * stride + 1].n_params - 1] : NAN); /* the slewing speed: last */
                cd_table_set_number(&t, row, 15, w->feasible ? w->objective : NAN);
                cd_table_set_number(&t, row, 16, w->feasible ? e : NAN);
            }
            if (variant && !res[r * stride + 1].feasible) {
                /* the status is the base problem's: the variant's own verdict goes into the message */
                char vcell[1024];
                cd_opt_row_cell(&pb[r * stride + 1], &res[r * stride + 1], vcell, sizeof vcell);
                cd_table_set(&t, row, n_cols - 1, "%s%svariant: %s", o->message, o->message[0] ? "; " : "", vcell);
                snprintf(vnote, sizeof vnote, "%s", vcell);
            } else
                cd_table_set(&t, row, n_cols - 1, "%s", o->message);
            fails += !o->feasible || (variant && !res[r * stride + 1].feasible);
            if (o->feasible)
                printf("  %s = %-6g optimum %s = %-8.4g  %s = %-8.5g  %s  (%d evaluations)\n", rock_key, rocks[r], p->params[0].key,
                       o->x[0], p->objective, o->objective, act, o->evals);
            else
                printf("  %s = %-6g no optimum: %s  (%d evaluations)\n", rock_key, rocks[r], act, o->evals);
            if (vnote[0])
                printf("  %s = %-6g output variant: no optimum: %s\n", rock_key, rocks[r], vnote);
        }
    }
    if (cd_table_write(&t, a->out, "speed_schedule", s->path, err, errlen) != 0)
        fails = -2; /* the output could not be written */
    cd_table_free(&t);
    free(pb), free(res);
    return fails;
}

/* ---- O2, O3: one problem, compared with given points ---- */

/* [compare] points = "a b; c d; ...": points split at ';', each a list (text.h) of n_params plain
 * numbers split by blanks or ','. Published points may lie outside the search bounds (Table 4's
 * c = 0). The count, or -1 naming the point. */
static int parse_points(const cd_study *s, const cd_opt_problem *pb, const char *text, double *pts, char *err, size_t errlen)
{
    cd_text_list_error e;
    char point[CD_PARAMS_MAX_LINE + 1], why[sizeof e.why];
    const char *next = text;
    int n = 0, got;
    while ((got = cd_text_list_next(&next, ";", point, sizeof point)) != 0) {
        int k = -1;
        if (n >= 64) {
            cd_params_error(s->p, "compare", "points", err, errlen, "at most 64 points");
            return -1;
        }
        if (got < 0)
            snprintf(why, sizeof why, "longer than %d characters", (int)sizeof point - 1);
        else if (!*point)
            snprintf(why, sizeof why, "it is empty");
        else if ((k = cd_text_number_list(point, " ,", &pts[n * CD_OPT_MAX_PARAMS], pb->n_params, &e)) < 0)
            snprintf(why, sizeof why, "%s", e.why);
        else
            snprintf(why, sizeof why, "it has %d", k);
        if (k != pb->n_params) {
            cd_params_error(s->p, "compare", "points", err, errlen,
                            "point %d needs %d finite numbers, separated by spaces, points by ';': %s", n + 1, pb->n_params, why);
            return -1;
        }
        n++;
    }
    return n;
}

typedef struct single_tasks {
    const cd_opt_problem *pb;
    const double *pts;  /* the comparison points, CD_OPT_MAX_PARAMS apart */
    int starts;
    const double *seed; /* the best comparison point: one more start from it (NULL: none) */
} single_tasks;

typedef struct start_result {
    int rc; /* cd_opt_solve_start's */
    cd_opt_result r;
} start_result;

static void compare_task(int i, void *result, void *ctx)
{
    const single_tasks *t = ctx;
    cd_opt_evaluate(t->pb, &t->pts[i * CD_OPT_MAX_PARAMS], result);
}

static void start_task(int i, void *result, void *ctx)
{
    const single_tasks *t = ctx;
    start_result *out = result;
    out->rc = i < t->starts ? cd_opt_solve_start(t->pb, i, &out->r) : cd_opt_solve_at(t->pb, t->seed, &out->r);
}

static int optimise_single(const cd_study *s, const cd_opt_problem *pb, const limit_source *src, const cd_study_args *a, char *err,
                           size_t errlen)
{
    const char *text;
    double pts[64 * CD_OPT_MAX_PARAMS];
    int n_pts = 0, cols, row, fails = 0;
    cd_opt_result o;
    cd_job_result *cmp = NULL;
    cd_table t;
    if (cd_params_get_string(s->p, "compare", "points", &text, err, errlen) == 0 &&
        (n_pts = parse_points(s, pb, text, pts, err, errlen)) < 0)
        return -1;
    /* every point a case the base case accepts: bad input found now, not a failed row after the
     * optimisation (outside the search bounds is allowed: Table 4's c = 0) */
    for (int i = 0; i < n_pts; i++) {
        cd_job job;
        char why[512];
        if (cd_study_job(s, &pts[i * CD_OPT_MAX_PARAMS], &job) != 0 || cd_job_load_check(&job, NULL, why, sizeof why) != 0) {
            cd_params_error(s->p, "compare", "points", err, errlen, "point %d: the base case refuses it: %s", i + 1, why);
            return -1;
        }
    }
    if (cd_params_check_unused(s->p, err, errlen) != 0)
        return -1;
    if (writable(a->out, err, errlen) != 0)
        return -2;
    cmp = calloc((size_t)(n_pts > 0 ? n_pts : 1), sizeof *cmp);
    if (!cmp) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    /* the comparison points first (single runs), then the optimiser's starts and one more from
     * the best comparison point, all in parallel (threads and MPI processes): the optimum is
     * never worse than the points it is shown beside */
    {
        single_tasks tasks = {pb, pts, pb->starts < 63 ? pb->starts : 63, NULL};
        start_result parts[64];
        cd_opt_result ends[64];
        int best = -1, n_starts;
        cd_run_tasks(n_pts, a->threads, compare_task, &tasks, cmp, sizeof *cmp, NULL);
        for (int i = 0; i < n_pts; i++)
            if (cmp[i].status == CD_OK && isfinite(cmp[i].values[0]) &&
                (best < 0 || (pb->maximise ? cmp[i].values[0] > cmp[best].values[0] : cmp[i].values[0] < cmp[best].values[0])))
                best = i;
        tasks.seed = best >= 0 ? &pts[best * CD_OPT_MAX_PARAMS] : NULL;
        n_starts = tasks.starts + (best >= 0);
        cd_run_tasks(n_starts, a->threads, start_task, &tasks, parts, sizeof *parts, isatty(2) ? "optimiser starts" : NULL);
        for (int i = 0; i < n_starts; i++) {
            if (parts[i].rc != 0) {
                snprintf(err, errlen, "%.300s: %s", s->path, parts[i].r.message);
                free(cmp);
                return -1;
            }
            ends[i] = parts[i].r;
        }
        cd_opt_merge(pb, ends, n_starts, &o);
    }
    if (cd_runner_rank() != 0) { /* every rank holds the results; rank 0 writes them */
        free(cmp);
        return 0;
    }
    cols = 1 + pb->n_params + 1 + pb->n_con + pb->n_report + 2;
    if (cd_table_init(&t, cols) != 0) {
        free(cmp);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    cd_table_head(&t, 0, "point");
    table_preamble(&t, a->kind, s, pb, src);
    for (int k = 0; k < pb->n_params; k++)
        cd_table_head(&t, 1 + k, pb->params[k].key);
    cd_table_head(&t, 1 + pb->n_params, pb->objective);
    for (int i = 0; i < pb->n_con; i++)
        cd_table_head(&t, 2 + pb->n_params + i, pb->con[i].key);
    for (int i = 0; i < pb->n_report; i++)
        cd_table_head(&t, 2 + pb->n_params + pb->n_con + i, pb->report[i]);
    cd_table_head(&t, cols - 2, "status");
    cd_table_head(&t, cols - 1, "note");
    for (int i = 0; i < n_pts; i++) {
        row = cd_table_add_row(&t);
        cd_table_set(&t, row, 0, "compare %d", i + 1);
        for (int k = 0; k < pb->n_params; k++)
            cd_table_set_number(&t, row, 1 + k, pts[i * CD_OPT_MAX_PARAMS + k]);
        for (int j = 0; j < 1 + pb->n_con + pb->n_report; j++)
            cd_table_set_number(&t, row, 1 + pb->n_params + j, cmp[i].values[j]);
        {
            char cell[1024], act[512];
            /* a comparison point that ran ok but breaks a limit is infeasible, as an optimum would be */
            if (cd_job_row_status(&cmp[i]) == CD_ROW_OK && cd_opt_broken_limits(pb, cmp[i].values + 1, act, sizeof act) > 0)
                cd_row_status_cell(CD_ROW_INFEASIBLE, act, cell, sizeof cell);
            else
                cd_job_status_cell(&cmp[i], cell, sizeof cell);
            cd_table_set(&t, row, cols - 2, "%s", cell);
        }
        cd_table_set(&t, row, cols - 1, "%s", "");
    }
    row = cd_table_add_row(&t);
    cd_table_set(&t, row, 0, "optimum");
    {
        char act[512];
        active_list(pb, &o, act, sizeof act);
        char cell[1024];
        /* an infeasible optimum has no point and no figures: blank cells, never zeros */
        for (int k = 0; k < pb->n_params; k++)
            cd_table_set_number(&t, row, 1 + k, o.feasible ? o.x[k] : NAN);
        cd_table_set_number(&t, row, 1 + pb->n_params, o.feasible ? o.objective : NAN);
        for (int i = 0; i < pb->n_con; i++)
            cd_table_set_number(&t, row, 2 + pb->n_params + i, o.con_value[i]);
        for (int i = 0; i < pb->n_report; i++)
            cd_table_set_number(&t, row, 2 + pb->n_params + pb->n_con + i, o.feasible ? o.report[i] : NAN);
        cd_opt_row_cell(pb, &o, cell, sizeof cell);
        cd_table_set(&t, row, cols - 2, "%s", cell);
        cd_table_set(&t, row, cols - 1, "%s, NLopt %s %s, %d evaluations, active limits: %s", o.message[0] ? o.message : "optimum",
                     cd_opt_algorithm_name(pb->algorithm), cd_opt_result_name(o.nlopt_code), o.evals, act);
        if (o.feasible) {
            printf("  optimum:");
            for (int k = 0; k < pb->n_params; k++)
                printf(" %s = %.5g", pb->params[k].key, o.x[k]);
            printf("  %s = %.6g  (%d evaluations, active limits: %s)\n", pb->objective, o.objective, o.evals, act);
        } else
            printf("  no optimum: %s  (%d evaluations)\n", cell, o.evals);
    }
    fails = !o.feasible;
    if (cd_table_write(&t, a->out, a->kind, s->path, err, errlen) != 0)
        fails = -2; /* the output could not be written */
    cd_table_free(&t);
    free(cmp);
    return fails;
}

int cd_cmd_optimise(int argc, char **argv)
{
    cd_study_args a = {0};
    cd_study s;
    cd_opt_problem pb;
    limit_source src[CD_OPT_MAX_CON];
    char err[1024] = "";
    unsigned long long inputs;
    int rc, rank0 = cd_runner_rank() == 0;
    /* under mpirun every rank reads and checks the study (all reach the same verdict, so none
     * waits for another), the starts are spread over the ranks, and rank 0 alone speaks and
     * writes the tables */
    if (parse_args(argc, argv, &a, &rc) != 0)
        return rc;
    if (cd_study_load(&s, a.study, 1, err, sizeof err) != 0) {
        if (rank0)
            fprintf(stderr, "cutdrive optimise: %s\n", err);
        return 2;
    }
    if (a.case_path)
        snprintf(s.case_path, sizeof s.case_path, "%s", a.case_path);
    if (load_problem(&s, &pb, src, err, sizeof err) != 0 || cd_study_resolve_rule(&s, a.replicates, err, sizeof err) != 0 ||
        (pb.rule = s.rule, check_case(&pb, src, s.path, err, sizeof err)) != 0 || cd_study_check(&s, 1, &inputs, err, sizeof err) != 0) {
        if (rank0)
            fprintf(stderr, "cutdrive optimise: %s\n", err);
        cd_study_free(&s);
        return 2;
    }
    rc = strcmp(a.kind, "speed") == 0 ? optimise_speed(&s, &pb, src, &a, err, sizeof err)
                                      : optimise_single(&s, &pb, src, &a, err, sizeof err);
    cd_study_free(&s);
    if (rc < 0) {
        if (rank0)
            fprintf(stderr, "cutdrive optimise: %s\n", err);
        return rc == -2 ? 1 : 2; /* -2: the output could not be written */
    }
    if (!rank0)
        return 0;
    printf("cutdrive optimise %s: tables in %s/%s.csv and .md%s\n", a.kind, a.out, strcmp(a.kind, "speed") == 0 ? "speed_schedule" : a.kind,
           rc > 0 ? " (some problems have no feasible point: see their status)" : "");
    return rc > 0 ? 3 : 0;
}
