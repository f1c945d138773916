/* case_stepping: a case's run loop (breakpoints, output grid, metrics, trace, the run's end and
 * its checks) as the stepping API of cutdrive.h: cd_case_begin, cd_case_advance,
 * cd_case_finish, between which a co-simulation reads the signals and sets the machine's inputs
 * (cd_case_set_input, case.c). cd_case_run is the three in a row. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "case_internal.h"
#include "cd_math.h"
#include "wall_clock.h"

static double now_s(void) { return cd_wall_clock_s(); }

static run_plan plan_run(const cd_case *c)
{
    run_plan pl;
    pl.t_end = c->duration_s;
    pl.t_cut = c->machine.t_cut;
    pl.n_samples = lround(floor(pl.t_end / c->sample_dt + 1e-9)) + 1;
    pl.final_sample = c->end.kind == CD_END_VOLUME && pl.t_end - (double)(pl.n_samples - 1) * c->sample_dt > 1e-9 * c->sample_dt;
    pl.on_root = c->end.kind == CD_END_REVOLUTIONS;
    return pl;
}

/* The root that ends a revolutions run (cd_ode.root). */
static int revolutions_root(double t, const double *y, double *g, void *user)
{
    const cd_case *c = user;
    (void)t;
    *g = cd_run_end_root(&c->end, &c->machine, y);
    return isfinite(*g) ? 0 : -1;
}

/* Once cutting runs, no step may be longer than a fraction of the shortest pick ramp. */
static void limit_step_for_cutting(cd_case *c, cd_solver *s, double t, const double *y)
{
    cd_machine *m = &c->machine;
    double w_head, ramp_time;
    cd_machine_signals(m, t, y, c->sig);
    w_head = c->sig[m->map.head_speed];
    if (w_head > 0.0 && isfinite(m->min_ramp_rad)) {
        ramp_time = m->min_ramp_rad / w_head;
        if (c->solver.hmax <= 0.0 || ramp_time / c->ramp_steps < c->solver.hmax)
            cd_solver_set_hmax(s, ramp_time / c->ramp_steps);
    }
}

#define SNAP_S 1e-12 /* an event this close to an output time is taken at it */

/* Advances the solver from *t to t_next. It stops exactly at every input event on the way
 * (ramp end, cut start, load step, switching edges), never stepping across one, and restarts
 * the integrator where the machine says the inputs jump or kink. 0 at t_next; 1 stopped
 * earlier at the run's end (the revolutions root: *t its time); -1 failed. */
static int advance_to(cd_case *c, cd_solver *s, const run_plan *pl, double *t, double t_next,
                      double *y, char *err, size_t errlen)
{
    cd_machine *m = &c->machine;
    while (*t < t_next) {
        double ev = cd_machine_next_event(m, *t), stop = ev <= t_next + SNAP_S ? ev : t_next;
        double tstop = fmin(ev, pl->t_end);
        int flags, rc;
        if (stop - *t > SNAP_S && (rc = cd_solver_advance(s, stop, tstop, y, err, errlen)) != 0) {
            if (rc < 0)
                return -1;
            *t = cd_solver_time(s);
            return 1;
        }
        *t = stop;
        if (stop != ev)
            continue;
        flags = cd_machine_event(m, stop, y);
        if ((flags & CD_EVENT_RESTART) && cd_solver_reinit(s, stop, y, err, errlen) != 0)
            return -1;
        if (flags & CD_EVENT_CUT_STARTED)
            limit_step_for_cutting(c, s, stop, y);
    }
    return 0;
}

/* The drivetrain's energy balance over the run: the work put in at the motor shaft (and by the
 * hydraulic motor of machine B) against the work taken out at the heads, the damping losses and
 * the changes of kinetic and spring energy. The flows are integrated exactly or on the output
 * grid, so a grid too coarse for the dynamics (an absurd load, a tiny gear ratio) shows here. */
static void check_energy_balance(const cd_case *c, cd_summary *out)
{
    double hm = 0.0, in, taken, scale, off;
    if (cd_summary_get(out, "energy_hm_J", &hm) != 0 || !isfinite(hm))
        hm = 0.0;
    in = out->energy_airgap_J + hm;
    /* machine A's motor friction and windage act on the rotor, inside the air gap's work */
    double friction = isfinite(out->energy_friction_J) ? out->energy_friction_J : 0.0;
    taken = friction + out->energy_heads_J + out->energy_damping_J + out->delta_kinetic_J + out->delta_spring_J;
    scale = fmax(fabs(in), fabs(friction) + fabs(out->energy_heads_J) + fabs(out->energy_damping_J) +
                               fabs(out->delta_kinetic_J) + fabs(out->delta_spring_J));
    if (!(scale > 0.0))
        return;
    off = (in - taken) / scale;
    if (!isfinite(off) || fabs(off) > c->balance_tol)
        snprintf(out->warning, sizeof out->warning,
                 "energy balance off by %.3g %% (shaft work %.6g J, taken out %.6g J; [checks] energy_balance_tol = %g): "
                 "a finer [run] sample_interval_s or a plausible case",
                 100.0 * off, in, taken, c->balance_tol);
}

/* A head that stalls while cutting is held by the load model, not reversed: the run finishes, but
 * its figures are those of a stalled drive, never an ok result. */
static void check_stall(const cd_case *c, const run_plan *pl, cd_summary *out)
{
    double v = out->mean_head_speed_rad_s; /* the mean: torsional ringing dips below zero in a healthy cut */
    if (out->warning[0] || !(pl->t_cut < pl->t_end))
        return;
    if (isfinite(v) && v < c->stall_speed)
        snprintf(out->warning, sizeof out->warning,
                 "stalled: the mean head speed while cutting is %.3g rad/s (below [checks] stall_head_speed_rad_s = %g)", v,
                 c->stall_speed);
}

static void fill_solver_stats(const cd_solver *s, cd_summary *out)
{
    cd_solver_stats st;
    cd_solver_get_stats(s, &st);
    out->steps = st.steps;
    out->rhs_evals = st.rhs_evals;
    out->lin_setups = st.lin_setups;
    out->jac_evals = st.jac_evals;
    out->nonlin_iters = st.nonlin_iters;
    out->nonlin_fails = st.nonlin_fails;
    out->err_test_fails = st.err_fails;
    out->solver_wall_s = st.wall_s;
}

/* ---- the run, in pieces: cd_case_run and the stepping API are the same code ---- */

#define RUN_NOT_BEGUN "no run under way (cd_case_begin starts one)"

/* Drops what a run holds (its solver, its trace: closed with `failure` as its last comment). */
void cd_case_run_release(cd_case *c, const char *failure, char *err, size_t errlen)
{
    run_state *r = &c->run;
    int rc = 0;
    if (r->tr)
        rc = cd_trace_close(r->tr, failure, err, errlen);
    r->tr = NULL;
    cd_solver_destroy(r->s);
    r->s = NULL;
    r->begun = 0;
    if (rc != 0 && r->status == CD_OK)
        r->status = CD_ERR_IO;
}

/* The machine's inputs back at the case's values: every run starts from the case as loaded. */
static void restore_inputs(cd_case *c)
{
    for (int i = 0; i < cd_machine_n_inputs(&c->machine); i++)
        if (cd_machine_get_input(&c->machine, i) != c->input_start[i])
            cd_machine_set_input(&c->machine, i, c->input_start[i], 0.0);
}

cd_status cd_case_begin(cd_case *c, const cd_run_options *opt, char *err, size_t errlen)
{
    static const cd_run_options no_options = {NULL, NULL, 1, NULL, 0};
    cd_machine *m = &c->machine;
    run_state *r = &c->run;
    double w_set;
    char ignored[64];
    if (r->begun) /* a run left unfinished: dropped */
        cd_case_run_release(c, "abandoned: another run of the case began", ignored, sizeof ignored);
    if (!opt)
        opt = &no_options;
    if (errlen)
        err[0] = '\0';
    r->begun = 1;
    r->wall_t0 = now_s();
    r->pl = plan_run(c);
    r->ode = (cd_ode){m->n_states, cd_machine_rhs, cd_machine_jac, m->n_quad, cd_machine_quad, m, m->quad_jumps,
                      r->pl.on_root ? revolutions_root : NULL, c};
    r->t_now = r->t_sample = 0.0;
    memset(r->energy, 0, sizeof r->energy);
    r->k = 0;
    r->ended = r->ended_on_root = 0;
    r->status = CD_OK;
    r->err[0] = '\0';
    r->step_n = 0;
    r->window_from = cd_case_metrics_start(c);
    w_set = m->w_startup * (1.0 - c->startup_tol);
    cd_metrics_free(&c->metrics);
    if (cd_metrics_init(&c->metrics, &m->map, m->n_signals, m->n_quad, c->sample_dt, r->window_from, r->pl.t_cut, w_set,
                        m->f_min_Hz, opt->probes, opt->n_probes) != 0) {
        snprintf(r->err, sizeof r->err, "out of memory");
        r->status = CD_ERR_MEMORY;
    } else if (opt->trace_path && !(r->tr = cd_trace_open(opt->trace_path, opt->trace_columns, opt->trace_every,
                                                          m->n_signals, m->signal_name, m->signal_unit, r->err,
                                                          sizeof r->err))) {
        r->status = CD_ERR_IO;
    } else {
        cd_machine_initial_state(m, c->y);
        cd_machine_begin_run(m, c->y);
        restore_inputs(c);
        if (!(r->s = cd_solver_create(&r->ode, &c->solver, c->atol, 0.0, c->y, r->err, sizeof r->err)))
            r->status = CD_ERR_SOLVER;
    }
    if (r->status != CD_OK)
        snprintf(err, errlen, "%s", r->err);
    return r->status;
}

/* The latest cd_case_advance's statistics (cd_case_step_statistics) take sample v[0..n-1] and
 * the RMS current. The first sample sets them, so the loop over the rest has no branch on the
 * count. A NaN propagates into min and max. */
static void add_step_sample(run_state *r, const double *v, int n, double rms)
{
    double *restrict sum = r->step_sum, *restrict mn = r->step_min, *restrict mx = r->step_max;
    if (r->step_n == 0) {
        memcpy(sum, v, (size_t)n * sizeof(double));
        memcpy(mn, v, (size_t)n * sizeof(double));
        memcpy(mx, v, (size_t)n * sizeof(double));
        sum[n] = mn[n] = mx[n] = rms;
    } else {
        for (int i = 0; i < n; i++) {
            double x = v[i];
            sum[i] += x;
            mn[i] = mn[i] <= x ? mn[i] : x;
            mx[i] = mx[i] >= x ? mx[i] : x;
        }
        sum[n] += rms;
        mn[n] = mn[n] <= rms ? mn[n] : rms;
        mx[n] = mx[n] >= rms ? mx[n] : rms;
    }
    r->step_n++;
}

/* Output sample k at t (the grid's, or the run's end between two grid times when last: it then
 * stands for its share of a grid interval): the metrics, the trace, the trip check. */
static void record_sample(cd_case *c, long k, double t, int last)
{
    cd_machine *m = &c->machine;
    run_state *r = &c->run;
    double w = last ? (t - (double)(k - 1) * c->sample_dt) / c->sample_dt : 1.0;
    int need_energy;
    cd_machine_signals(m, t, c->y, c->sig);
    /* the integrals where the metrics use them: the window's start (and the run's end,
     * fill_figures) */
    need_energy = cd_metrics_window_starts(&c->metrics, t);
    if (need_energy)
        cd_solver_get_quad(r->s, r->energy);
    cd_metrics_add_part(&c->metrics, t, w, c->sig, need_energy ? r->energy : NULL);
    if (r->step_stats)
        add_step_sample(r, c->sig, m->n_signals, c->metrics.rms_last);
    r->k = k + 1;
    if (r->tr && cd_trace_write(r->tr, t, c->sig, r->err, sizeof r->err) != 0) {
        r->status = CD_ERR_IO;
        return;
    }
    r->t_sample = t;
    if (cd_machine_check_trip(m, t, c->sig, r->err, sizeof r->err)) {
        r->status = CD_ERR_TRIPPED; /* the sample at the trip is the trace's last */
        return;
    }
    if (last)
        r->ended = 1;
}

/* The run's end on its grid's last sample: a revolutions run that gets there has not turned
 * its revolutions. */
static void end_on_grid(cd_case *c)
{
    run_state *r = &c->run;
    r->ended = 1;
    if (r->pl.on_root && !r->ended_on_root) {
        snprintf(r->err, sizeof r->err, "the heads turned %.6g of [cutting] revolutions = %g by [run] max_duration_s = %g s",
                 cd_machine_heads_turned(&c->machine, c->y) / CD_TWO_PI, c->end.revolutions, r->pl.t_end);
        r->status = CD_ERR_BUDGET;
    }
}

/* Integrates to t (an output time, or a communication point between two) and, when the run's
 * revolutions end on the way, takes its last sample there. */
static void integrate_to(cd_case *c, double t)
{
    run_state *r = &c->run;
    int rc;
    if (r->k > 0 && (rc = advance_to(c, r->s, &r->pl, &r->t_now, t, c->y, r->err, sizeof r->err)) != 0) {
        if (rc < 0)
            r->status = strstr(r->err, "budget") ? CD_ERR_BUDGET : CD_ERR_SOLVER;
        else {
            r->ended_on_root = 1; /* the heads have turned the run's revolutions */
            record_sample(c, r->k, r->t_now, 1);
        }
    }
}

/* cd_case_advance, with or without the step statistics */
static cd_status advance(cd_case *c, double t_target, int step_stats, char *err, size_t errlen)
{
    run_state *r = &c->run;
    if (errlen)
        err[0] = '\0';
    if (!r->begun) {
        snprintf(err, errlen, RUN_NOT_BEGUN);
        return CD_ERR_INPUT;
    }
    r->step_n = 0;
    r->step_stats = step_stats;
    if (isnan(t_target)) {
        snprintf(err, errlen, "cannot advance the run to t = NaN");
        return CD_ERR_INPUT;
    }
    while (r->status == CD_OK && !r->ended) {
        long k = r->k;
        double t = (double)k * c->sample_dt;
        if (k >= r->pl.n_samples) {
            if (!r->pl.final_sample) {
                end_on_grid(c);
                break;
            }
            t = r->pl.t_end; /* the volume is cut between two grid times */
        }
        if (t > t_target + SNAP_S)
            break;
        if (k == 0 && r->pl.t_cut <= 0.0)
            limit_step_for_cutting(c, r->s, t, c->y);
        integrate_to(c, t);
        if (r->status == CD_OK && !r->ended)
            record_sample(c, k, t, k >= r->pl.n_samples);
    }
    /* a communication point between two output samples: the state there, no sample */
    if (r->status == CD_OK && !r->ended && t_target > r->t_now + SNAP_S)
        integrate_to(c, fmin(t_target, r->pl.t_end));
    if (r->status != CD_OK)
        snprintf(err, errlen, "%s", r->err);
    return r->status;
}

/* The summary's figures from the metrics so far (cd_case_run's, at the end). */
static void fill_figures(cd_case *c, cd_summary *out)
{
    cd_machine *m = &c->machine;
    run_state *r = &c->run;
    out->t_end_s = r->t_sample;
    if (r->s) { /* the integrals where the run stands: its last sample, a trip or a failure */
        cd_solver_get_quad(r->s, r->energy);
        cd_metrics_set_energy(&c->metrics, cd_solver_time(r->s), r->energy);
    }
    if (c->metrics.sum) {
        cd_metrics_finish(&c->metrics, out);
        for (int i = 0; i < m->n_signals; i++)
            c->signal_mean[i] = c->metrics.n_window ? c->metrics.sum[i] / c->metrics.w_window : NAN;
        out->signal_mean = c->signal_mean;
        cd_machine_finish_summary(m, &c->metrics, out);
        cd_run_end_figures(&c->end, m, c->y, out);
        if (r->pl.t_cut < r->pl.t_end && m->cut_rate_m3_s > 0.0) {
            double rate = m->cut_rate_m3_s;
            out->specific_energy_kWh_m3 = out->mean_electrical_power_W / rate / 3.6e6;
            out->output_m3_h = rate * 3600.0;
        } else {
            out->specific_energy_kWh_m3 = NAN;
            out->output_m3_h = NAN;
        }
    }
    out->metrics_from_s = r->window_from;
}

void cd_case_summary_so_far(cd_case *c, cd_summary *out)
{
    memset(out, 0, sizeof *out);
    if (!c->run.begun) {
        out->status = CD_ERR_INPUT;
        snprintf(out->message, sizeof out->message, RUN_NOT_BEGUN);
        return;
    }
    if (c->run.s)
        fill_solver_stats(c->run.s, out);
    fill_figures(c, out);
    out->status = c->run.status;
    out->wall_s = now_s() - c->run.wall_t0;
}

cd_status cd_case_finish(cd_case *c, cd_summary *out, char *err, size_t errlen)
{
    run_state *r = &c->run;
    char close_err[256] = "";
    memset(out, 0, sizeof *out);
    if (errlen)
        err[0] = '\0';
    if (!r->begun) {
        snprintf(err, errlen, RUN_NOT_BEGUN);
        out->status = CD_ERR_INPUT;
        snprintf(out->message, sizeof out->message, "%s", err);
        return CD_ERR_INPUT;
    }
    if (r->s)
        fill_solver_stats(r->s, out);
    fill_figures(c, out);
    {
        cd_status before = r->status;
        /* a trace of a run stopped early says so (a co-simulation that ends before the case) */
        cd_case_run_release(c, before != CD_OK ? r->err : r->ended ? NULL : "stopped before the run's end", close_err,
                    sizeof close_err);
        if (before == CD_OK && r->status != CD_OK)
            snprintf(r->err, sizeof r->err, "%s", close_err);
    }
    if (r->status == CD_OK && r->ended) { /* a run stopped early is no whole run to check */
        check_energy_balance(c, out);
        check_stall(c, &r->pl, out);
    }
    out->wall_s = now_s() - r->wall_t0;
    out->status = r->status;
    if (r->status != CD_OK) {
        snprintf(out->message, sizeof out->message, "%s", r->err);
        snprintf(err, errlen, "%s", r->err);
    }
    return r->status;
}

cd_status cd_case_run(cd_case *c, const cd_run_options *opt, cd_summary *out, char *err, size_t errlen)
{
    if (cd_case_begin(c, opt, err, errlen) == CD_OK)
        advance(c, INFINITY, 0, err, errlen);
    return cd_case_finish(c, out, err, errlen);
}

cd_status cd_case_advance(cd_case *c, double t_target, char *err, size_t errlen)
{
    return advance(c, t_target, 1, err, errlen);
}

double cd_case_time(const cd_case *c) { return c->run.t_now; }
double cd_case_end_time(const cd_case *c) { return c->duration_s; }
int cd_case_ended(const cd_case *c) { return c->run.ended || c->run.status != CD_OK; }

void cd_case_current_signals(cd_case *c, double *sig)
{
    cd_machine_signals(&c->machine, c->run.t_now, c->y, sig);
}

double cd_case_rms_current(const cd_case *c) { return c->run.k > 0 ? c->metrics.rms_last : NAN; }

long cd_case_step_statistics(const cd_case *c, double *mean, double *min, double *max)
{
    const run_state *r = &c->run;
    for (int i = 0; r->step_n > 0 && i <= c->machine.n_signals; i++) {
        mean[i] = r->step_sum[i] / (double)r->step_n;
        min[i] = r->step_min[i];
        max[i] = r->step_max[i];
    }
    return r->step_n;
}
