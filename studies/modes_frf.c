/* modes_frf: the frequency response from the head torque, written as a table (modes_frf.h). */
#include "modes_frf.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case_view.h"
#include "cd_math.h"
#include "cutdrive.h"
#include "frf.h"
#include "head_load.h"
#include "result_table.h"

/* An output: a torque or force signal but the head load, the input's own signal. */
static int is_output(const cd_case *c, int s)
{
    const char *unit = cd_case_signal_unit(c, s);
    return (strcmp(unit, "Nm") == 0 || strcmp(unit, "N") == 0) && strcmp(cd_case_signal_name(c, s), "head_load_torque") != 0;
}

/* b: d(ydot)/du for u the heads' total added load torque, shared equally; a load opposes the
 * rotation, so it enters as -to_physical / (n_heads J) (machine_a.c, machine_b.c add it so). */
static int input_column(const cd_case *c, double *b, int n, char *err, size_t errlen)
{
    const cd_drivetrain *dt = cd_case_drivetrain(c);
    int heads[CD_MAX_HEADS], passes[CD_MAX_HEADS], n_heads = cd_case_heads(c, heads, passes);
    memset(b, 0, (size_t)n * sizeof *b);
    if (n_heads < 1) {
        snprintf(err, errlen, "the case has no loaded head to apply the input torque to");
        return -1;
    }
    for (int h = 0; h < n_heads; h++)
        b[dt->n_dof + heads[h]] -= dt->to_physical[heads[h]] / (n_heads * dt->inertia[heads[h]]);
    return 0;
}

/* c[j * n_out + o] = d(signal out[o]) / dy_j, from the case's linearised signals */
static int output_matrix(cd_case *c, double t, const double *y, int n, const int *out, int n_out, double *cm)
{
    int ns = cd_case_n_signals(c);
    double *all = malloc((size_t)ns * (size_t)n * sizeof *all);
    if (!all || cd_case_signal_linearisation(c, t, y, all) != 0) {
        free(all);
        return -1;
    }
    for (int j = 0; j < n; j++)
        for (int o = 0; o < n_out; o++)
            cm[(size_t)j * (size_t)n_out + (size_t)o] = all[(size_t)j * (size_t)ns + (size_t)out[o]];
    free(all);
    return 0;
}

static void head(cd_table *t, int col, const char *signal, const char *suffix)
{
    char name[96];
    snprintf(name, sizeof name, "%s%s", signal, suffix);
    cd_table_head(t, col, name);
}

int cd_frf_write(cd_case *c, double t, const double *y, const double *jac, const cd_frequency_range *r,
                 const char *const *notes, int n_notes, const char *dir)
{
    int n = cd_case_n_states(c), ns = cd_case_n_signals(c), n_out = 0, rc = 1, peak_o = -1, peak_i = 0;
    int *out = malloc((size_t)(ns > 0 ? ns : 1) * sizeof *out);
    double *b = malloc((size_t)n * sizeof *b), *rows = NULL, *freq = malloc((size_t)r->n * sizeof *freq);
    double complex *h = NULL;
    char err[1024], title[256];
    cd_table tab;

    memset(&tab, 0, sizeof tab);
    if (!out || !b || !freq)
        goto oom;
    for (int s = 0; s < ns; s++)
        if (is_output(c, s))
            out[n_out++] = s;
    if (input_column(c, b, n, err, sizeof err) != 0)
        goto failed;
    if (!(rows = malloc((size_t)n_out * (size_t)n * sizeof *rows)) ||
        !(h = malloc((size_t)r->n * (size_t)n_out * sizeof *h)) || output_matrix(c, t, y, n, out, n_out, rows) != 0)
        goto oom;
    for (int i = 0; i < r->n; i++)
        freq[i] = cd_frequency_range_point(r, i, 1);
    if (cd_frf(jac, n, n, b, rows, n_out, freq, r->n, h, err, sizeof err) != 0)
        goto failed;
    if (cd_table_init(&tab, 1 + 2 * n_out) != 0)
        goto oom;
    cd_table_head(&tab, 0, "frequency_Hz");
    for (int o = 0; o < n_out; o++) {
        const char *name = cd_case_signal_name(c, out[o]);
        head(&tab, 1 + 2 * o, name, strcmp(cd_case_signal_unit(c, out[o]), "N") == 0 ? "_gain_N_per_Nm" : "_gain_Nm_per_Nm");
        head(&tab, 2 + 2 * o, name, "_phase_deg");
    }
    for (int i = 0; i < r->n; i++) {
        int row = cd_table_add_row(&tab);
        if (row < 0)
            goto oom;
        cd_table_set_number(&tab, row, 0, freq[i]);
        for (int o = 0; o < n_out; o++) {
            double complex v = h[(size_t)i * (size_t)n_out + (size_t)o];
            cd_table_set_number(&tab, row, 1 + 2 * o, cabs(v));
            cd_table_set_number(&tab, row, 2 + 2 * o, carg(v) / CD_DEG);
            if (strcmp(cd_case_signal_name(c, out[o]), "motor_torque") == 0 &&
                (peak_o < 0 || cabs(v) > cabs(h[(size_t)peak_i * (size_t)n_out + (size_t)peak_o])))
                peak_o = o, peak_i = i;
        }
    }
    for (int k = 0; k < n_notes; k++)
        cd_table_note(&tab, "%s", notes[k]);
    cd_table_note(&tab, "input: an added load torque on the heads (their total, shared equally), linearised at t = %g s; "
                        "outputs: the case's torque and force signals, gain per N m of head torque, phase lead in degrees "
                        "(LAPACK zgesv on jw I - A, A and the outputs by central differences; logarithmic grid)", t);
    cd_table_params(&tab, c, "resolved parameters:");
    snprintf(title, sizeof title, "Frequency response from the head torque, linearised at t = %g s", t);
    if (cd_table_write(&tab, dir, "frf", title, err, sizeof err) != 0)
        goto failed;
    printf("frf: %d outputs at %d frequencies in %g..%g Hz (%s/frf.csv)", n_out, r->n, r->f0_Hz, r->f1_Hz, dir);
    if (peak_o >= 0)
        printf("; motor shaft torque's largest gain %.4g at %.4g Hz", cabs(h[(size_t)peak_i * (size_t)n_out + (size_t)peak_o]),
               freq[peak_i]);
    printf("\n");
    rc = 0;
    goto done;
oom:
    snprintf(err, sizeof err, "out of memory");
failed:
    fprintf(stderr, "cutdrive modes: --frf: %s\n", err);
done:
    cd_table_free(&tab);
    free(out), free(b), free(rows), free(freq), free(h);
    return rc;
}
