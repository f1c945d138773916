/* test_stepping: the core's stepping API (cutdrive.h: cd_case_begin, cd_case_advance,
 * cd_case_finish; the co-simulation inputs; cd_case_write_bundle), the code the FMU runs on.
 *  - a run advanced in pieces on the output grid is cd_case_run's to the bit, every summary figure
 *    and the trace alike, for a run of fixed duration, one that ends on revolutions (a root between
 *    grid samples) and one that ends on a volume, and for machine B;
 *  - pieces that end between output samples read the state there and take no sample;
 *  - the step statistics are those of the piece's samples; the summary so far stops at the last;
 *  - inputs: refused before a run, outside their range, by an unknown index; an input set to its
 *    value changes nothing; every run starts from the case's values again;
 *  - a case written as one folder loads there as the same case (the same run to the bit). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cutdrive.h"
#include "testkit.h"

static char dir[512];

/* Every figure of two summaries equal, bit for bit (the wall times aside). */
static void check_same(const cd_summary *a, const cd_summary *b, const char *what)
{
#define SAME_FIGURE_(key, label, unit, scale, fmt, shown)                                                                 \
    TK_CHECK(memcmp(&a->key, &b->key, sizeof(double)) == 0, "%s: %s %.17g == %.17g", what, #key, a->key, b->key);
    CD_SUMMARY_FIGURES(SAME_FIGURE_)
#undef SAME_FIGURE_
    TK_CHECK(a->n_extra == b->n_extra, "%s: as many machine figures", what);
    for (int i = 0; i < a->n_extra && i < b->n_extra; i++)
        TK_CHECK(strcmp(a->extra[i].key, b->extra[i].key) == 0 &&
                     memcmp(&a->extra[i].value, &b->extra[i].value, sizeof(double)) == 0,
                 "%s: %s %.17g == %.17g", what, a->extra[i].key, a->extra[i].value, b->extra[i].value);
    TK_CHECK(a->steps == b->steps && a->samples == b->samples && a->status == b->status, "%s: steps %ld/%ld, samples %ld/%ld",
             what, a->steps, b->steps, a->samples, b->samples);
    TK_CHECK(strcmp(a->warning, b->warning) == 0, "%s: the same checks fired", what);
}

/* The case run whole and in pieces of `piece` s (with a trace each): the same figures and trace. */
static void check_pieces(const char *path, int n_over, const char *const *over, double piece, const char *what)
{
    char err[512], ta[600], tb[600], *a, *b;
    cd_summary whole, parts;
    cd_case *c = tk_load_case(path, n_over, over);
    cd_run_options oa = {ta, NULL, 7, NULL, 0}, ob = {tb, NULL, 7, NULL, 0};
    long calls = 0;
    if (!c)
        return;
    snprintf(ta, sizeof ta, "%s/whole.csv", dir);
    snprintf(tb, sizeof tb, "%s/pieces.csv", dir);
    tk_run_case(c, &oa, &whole);
    TK_CHECK(cd_case_begin(c, &ob, err, sizeof err) == CD_OK, "%s: begin (%s)", what, err);
    while (!cd_case_ended(c) && calls < 100000) {
        double t = (double)(++calls) * piece;
        TK_CHECK(cd_case_advance(c, t, err, sizeof err) == CD_OK, "%s: advance to %g s (%s)", what, t, err);
        if (!cd_case_ended(c))
            TK_CLOSE(cd_case_time(c), t, 0.0, 1e-12, "the run reaches the piece's end");
    }
    TK_CHECK(cd_case_finish(c, &parts, err, sizeof err) == CD_OK, "%s: finish (%s)", what, err);
    check_same(&whole, &parts, what);
    a = tk_read_file(ta);
    b = tk_read_file(tb);
    TK_CHECK(a && b && strcmp(a, b) == 0, "%s: the same trace", what);
    free(a);
    free(b);
    cd_case_destroy(c);
}

static void test_pieces(void)
{
    static const char *const revs[] = {"cutting.revolutions=3"}, *const vol[] = {"cutting.volume_m3=0.001"};
    static const char *const short_b[] = {"run.duration_s=2.5"};
    check_pieces("data/r130/cutting.ini", 0, NULL, 1e-2, "10-ms pieces");
    check_pieces("data/r130/cutting.ini", 0, NULL, 5e-4, "pieces of one sample");
    check_pieces("data/r130/cutting.ini", 1, revs, 2e-2, "a run that ends on revolutions");
    check_pieces("data/r130/cutting.ini", 1, vol, 1e-2, "a run that ends on a volume");
    check_pieces("data/hybrid/shock.ini", 1, short_b, 1e-2, "machine B");
}

/* Pieces between output samples: the state at the piece's end, no sample taken there. */
static void test_between_samples(void)
{
    char err[512];
    cd_case *c = tk_load_case("data/r130/cutting.ini", 0, NULL);
    int n = c ? cd_case_n_signals(c) : 0, torque = c ? cd_case_find_signal(c, "motor_torque") : -1;
    double *mean = calloc((size_t)n + 1, sizeof *mean), *min = calloc((size_t)n + 1, sizeof *min);
    double *max = calloc((size_t)n + 1, sizeof *max), *sig = calloc((size_t)n + 1, sizeof *sig);
    cd_summary so_far, end;
    if (!c || !mean || !min || !max || !sig)
        goto done;
    TK_CHECK(cd_case_advance(c, 1.0, err, sizeof err) == CD_ERR_INPUT && strstr(err, "cd_case_begin"),
             "no advance before cd_case_begin (%s)", err);
    TK_CHECK(cd_case_begin(c, NULL, err, sizeof err) == CD_OK, "begin");
    TK_CHECK(cd_case_advance(c, 3.00013, err, sizeof err) == CD_OK && cd_case_time(c) == 3.00013, "to 3.00013 s");
    cd_case_summary_so_far(c, &so_far);
    TK_CLOSE(so_far.t_end_s, 3.0, 0.0, 1e-12, "the last sample so far is the grid's at 3 s");
    TK_CHECK(so_far.samples == 6001, "6001 samples so far (%ld)", so_far.samples);
    TK_CHECK(cd_case_advance(c, 3.0103, err, sizeof err) == CD_OK, "to 3.0103 s");
    TK_CHECK(cd_case_step_statistics(c, mean, min, max) == 20, "the piece took the 20 samples of 3.0005 .. 3.01 s");
    TK_CHECK(min[torque] <= mean[torque] && mean[torque] <= max[torque] && max[torque] > min[torque],
             "the piece's motor torque: min %g <= mean %g <= max %g", min[torque], mean[torque], max[torque]);
    TK_CHECK(cd_case_rms_current(c) > 50.0 && isfinite(mean[n]), "the RMS current while cutting (%g A)", cd_case_rms_current(c));
    cd_case_current_signals(c, sig);
    TK_CHECK(isfinite(sig[torque]), "the signals at the piece's end");
    TK_CHECK(cd_case_advance(c, INFINITY, err, sizeof err) == CD_OK && cd_case_ended(c) && cd_case_time(c) == 7.5,
             "to the end (%s)", err);
    TK_CHECK(cd_case_advance(c, 10.0, err, sizeof err) == CD_OK && cd_case_time(c) == 7.5 &&
                 cd_case_step_statistics(c, mean, min, max) == 0, "past the end: nothing more");
    TK_CHECK(cd_case_finish(c, &end, err, sizeof err) == CD_OK && end.samples == 15001, "finish: every sample (%ld)",
             end.samples);
    TK_CHECK(cd_case_finish(c, &end, err, sizeof err) == CD_ERR_INPUT, "finish twice is refused");
done:
    free(mean), free(min), free(max), free(sig);
    cd_case_destroy(c);
}

static void test_inputs(void)
{
    char err[512];
    cd_summary base, same, torque, again;
    cd_case *c = tk_load_case("data/r130/cutting.ini", 0, NULL);
    int f_ref, head, rc, slew;
    double lo, hi;
    if (!c)
        return;
    f_ref = cd_case_find_input(c, "inverter.f_ref_Hz");
    head = cd_case_find_input(c, "head.torque_Nm");
    rc = cd_case_find_input(c, "rock.rc_MPa");
    slew = cd_case_find_input(c, "cutting.slew_speed_m_s");
    TK_CHECK(cd_case_n_inputs(c) == 4 && f_ref >= 0 && head >= 0 && rc >= 0 && slew >= 0, "machine A's four inputs");
    TK_CHECK(cd_case_input_start(c, rc) == 55.0 && cd_case_input_start(c, f_ref) == 50.0 &&
                 cd_case_input_start(c, head) == 0.0 && cd_case_input_start(c, slew) == 0.05,
             "inputs start at the case's parameters");
    TK_CHECK(cd_case_input_range(c, f_ref, &lo, &hi) == 0 && lo > 0.0 && hi >= 50.0, "the set frequency's range is the "
             "inverter's (%g .. %g Hz)", lo, hi);
    TK_CHECK(cd_case_set_input(c, rc, 60.0, err, sizeof err) == CD_ERR_INPUT && strstr(err, "during a run"),
             "no input before a run (%s)", err);
    tk_run_case(c, NULL, &base);
    cd_case_begin(c, NULL, err, sizeof err);
    TK_CHECK(cd_case_set_input(c, rc, 1e4, err, sizeof err) == CD_ERR_INPUT && strstr(err, "rock.rc_MPa") &&
                 strstr(err, "400"), "a rock outside the plausible range (%s)", err);
    TK_CHECK(cd_case_set_input(c, 99, 1.0, err, sizeof err) == CD_ERR_INPUT && strstr(err, "no input"), "no input 99");
    TK_CHECK(cd_case_set_input(c, head, NAN, err, sizeof err) == CD_ERR_INPUT, "no NaN input");
    cd_case_advance(c, 4.0, err, sizeof err);
    TK_CHECK(cd_case_set_input(c, rc, 55.0, err, sizeof err) == CD_OK, "the same rock again");
    cd_case_advance(c, INFINITY, err, sizeof err);
    cd_case_finish(c, &same, err, sizeof err);
    check_same(&base, &same, "an input set to its value");
    cd_case_begin(c, NULL, err, sizeof err);
    cd_case_advance(c, 4.0, err, sizeof err);
    TK_CHECK(cd_case_set_input(c, head, 3000.0, err, sizeof err) == CD_OK && cd_case_input_value(c, head) == 3000.0,
             "3 kN m more on the heads from 4 s");
    cd_case_advance(c, INFINITY, err, sizeof err);
    cd_case_finish(c, &torque, err, sizeof err);
    TK_CHECK(torque.mean_head_load_torque_Nm > base.mean_head_load_torque_Nm + 0.5 * 3000.0 * 3.5 / 5.0,
             "the head load rises (%g to %g N m)", base.mean_head_load_torque_Nm, torque.mean_head_load_torque_Nm);
    tk_run_case(c, NULL, &again);
    TK_CHECK(cd_case_input_value(c, head) == 0.0, "the next run starts from the case's inputs");
    check_same(&base, &again, "a run after a run with inputs");
    cd_case_destroy(c);
}

/* The run of path with input `name` set to value at t_at (value NaN: never), into *s. */
static void run_with_input(const char *path, int n_over, const char *const *over, const char *name, double t_at,
                           double value, cd_summary *s)
{
    char err[512];
    cd_case *c = tk_load_case(path, n_over, over);
    memset(s, 0, sizeof *s);
    if (!c)
        return;
    cd_case_begin(c, NULL, err, sizeof err);
    cd_case_advance(c, t_at, err, sizeof err);
    if (!isnan(value))
        TK_CHECK(cd_case_set_input(c, cd_case_find_input(c, name), value, err, sizeof err) == CD_OK, "%s = %g (%s)", name,
                 value, err);
    TK_CHECK(cd_case_advance(c, INFINITY, err, sizeof err) == CD_OK, "the run with %s goes on (%s)", name, err);
    cd_case_finish(c, s, err, sizeof err);
    cd_case_destroy(c);
}

/* The other inputs act as their models say: a faster slew cuts thicker chips; machine B's HM
 * command moves the EM/HM split. */
static void test_input_effects(void)
{
    static const char *const b[] = {"run.duration_s=3.5", "run.metrics_from_s=2.6"};
    cd_summary base, faster, hm_base, hm_more;
    double em_base = NAN, em_more = NAN;
    run_with_input("data/r130/cutting.ini", 0, NULL, "cutting.slew_speed_m_s", 2.5, NAN, &base);
    run_with_input("data/r130/cutting.ini", 0, NULL, "cutting.slew_speed_m_s", 2.5, 0.1, &faster);
    TK_CHECK(faster.mean_head_load_torque_Nm > 1.5 * base.mean_head_load_torque_Nm,
             "twice the slewing speed: a heavier cut (%g, %g N m)", base.mean_head_load_torque_Nm,
             faster.mean_head_load_torque_Nm);
    run_with_input("data/hybrid/shock.ini", 2, b, "displacement control.torque_threshold", 2.5, NAN, &hm_base);
    run_with_input("data/hybrid/shock.ini", 2, b, "displacement control.torque_threshold", 2.5, 1.3, &hm_more);
    cd_summary_get(&hm_base, "mean_em_torque_Nm", &em_base);
    cd_summary_get(&hm_more, "mean_em_torque_Nm", &em_more);
    TK_CHECK(em_more > 1.05 * em_base, "the HM's command holds the EM at 1.3 of its rating: more EM torque (%g, %g N m)",
             em_base, em_more);
}

/* The case as one folder (the FMU's resources): the same run. */
static void test_bundle(void)
{
    static const char *const set[] = {"rock.rc_MPa=61", "run.duration_s=4"};
    char err[512], folder[600], path[700];
    cd_summary a, b;
    cd_case *c = tk_load_case("data/r130/cutting.ini", 2, set), *back;
    snprintf(folder, sizeof folder, "%s/bundle", dir);
    {
        char cmd[700], out[64];
        snprintf(cmd, sizeof cmd, "mkdir -p %s", folder);
        tk_run(cmd, out, sizeof out);
    }
    if (!c)
        return;
    TK_CHECK(cd_case_write_bundle(c, folder, err, sizeof err) == 0, "the bundle is written (%s)", err);
    snprintf(path, sizeof path, "%s/%s", folder, CD_BUNDLE_CASE);
    if ((back = tk_load_case(path, 0, NULL))) {
        tk_run_case(c, NULL, &a);
        tk_run_case(back, NULL, &b);
        check_same(&a, &b, "the bundle's case");
        TK_CHECK(a.t_end_s == 4.0, "the overrides are in it");
    }
    snprintf(path, sizeof path, "%s/lacing.csv", folder);
    {
        char *lacing = tk_read_file(path);
        TK_CHECK(lacing != NULL, "the lacing is beside it");
        free(lacing);
    }
    TK_CHECK(cd_case_write_bundle(c, "/nonexistent/folder", err, sizeof err) != 0 && strstr(err, "/nonexistent/folder"),
             "an unwritable folder is named (%s)", err);
    cd_case_destroy(back);
    cd_case_destroy(c);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/cutdrive_test_stepping_XXXXXX");
    if (!mkdtemp(dir))
        return 1;
    test_pieces();
    test_between_samples();
    test_inputs();
    test_input_effects();
    test_bundle();
    {
        char cmd[600], out[64];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        tk_run(cmd, out, sizeof out);
    }
    return tk_finish();
}
