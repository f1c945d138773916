/* drivetrain: torsional network of inertias and spring-damper elements (MODELS.md A1, B1/B2):
 * its motion, loads, energies and Jacobian. Building it from the parameter sections is
 * drivetrain_load.c's (which expands planetary stages through planetary.c, so that this file
 * and planetary.c depend on each other in one direction only). See drivetrain.h for the element
 * convention and the twist coordinates. */
#include "drivetrain.h"

#include "cd_math.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


void cd_drivetrain_free(cd_drivetrain *dt)
{
    if (!dt)
        return;
    free(dt->dof_name);
    free(dt->inertia);
    free(dt->ground_damping);
    free(dt->ratio);
    free(dt->to_physical);
    free(dt->elements);
    free(dt->k_over_j);
    free(dt->c_over_j);
    memset(dt, 0, sizeof *dt);
}

int cd_drivetrain_find_dof(const cd_drivetrain *dt, const char *name)
{
    for (int k = 0; k < dt->n_dof; k++)
        if (strcmp(dt->dof_name[k], name) == 0)
            return k;
    return -1;
}

int cd_drivetrain_find_element(const cd_drivetrain *dt, const char *name)
{
    for (int e = 0; e < dt->n_elements; e++)
        if (strcmp(dt->elements[e].name, name) == 0)
            return e;
    return -1;
}

double cd_drivetrain_angle(const cd_drivetrain *dt, const double *y, int k)
{
    if (k == dt->input_dof)
        return y[k];
    return y[k] + y[dt->input_dof] / dt->ratio[k];
}

void cd_tvms_prepare(cd_tvms *tv)
{
    double d = tv->k1 - tv->k2;
    tv->lin = 4.0 / tv->eps * d;
    tv->quad = 4.0 / (tv->eps * tv->eps) * d;
}

/* one tooth pair's stiffness, k2 + (4/eps)(k1 - k2) x - (4/eps^2)(k1 - k2) x^2 */
static double pair_stiffness(const cd_tvms *tv, double x)
{
    return tv->k2 + tv->lin * x - tv->quad * x * x;
}

/* The two regimes of the law: two tooth pairs (valid on [0, eps - 1]) and one (on (eps - 1, 1)),
 * each a smooth function that extends a little past its range for the blends. */
static double two_pairs(const cd_tvms *tv, double x) { return tv->kv * (pair_stiffness(tv, x) + pair_stiffness(tv, x + 1.0)); }

/* floor(x) without libm's call (the mesh phase is taken at every mesh of every right-hand side:
 * issue 20 measured the time-varying stiffness at 12 % of machine B's shock); exact, as floor,
 * for the phases a run reaches, floor itself beyond them */
static double phase_floor(double x)
{
    double f;
    if (!(fabs(x) < 4e15))
        return floor(x);
    f = (double)(long long)x; /* truncates towards zero */
    return f > x ? f - 1.0 : f;
}

double cd_tvms_stiffness(const cd_tvms *tv, double x)
{
    double w = tv->smoothing, x1 = tv->eps - 1.0;
    x -= phase_floor(x);
    if (fabs(x - x1) < 0.5 * w) { /* a pair leaves: two -> one */
        double s = cd_smoothstep((x - x1) / w + 0.5);
        return (1.0 - s) * two_pairs(tv, x) + s * pair_stiffness(tv, x);
    }
    if (x < 0.5 * w || x > 1.0 - 0.5 * w) { /* a pair enters at the cycle start: one -> two */
        double u = x < 0.5 ? x : x - 1.0, s = cd_smoothstep(u / w + 0.5);
        return (1.0 - s) * pair_stiffness(tv, u + 1.0) + s * two_pairs(tv, u);
    }
    return x <= x1 ? two_pairs(tv, x) : pair_stiffness(tv, x);
}

double cd_tvms_kv_for_mean(const cd_tvms *tv, double k_mean)
{
    /* K is linear in kv: mean = kv A + B, with A and B by the midpoint rule on the raw law */
    const int n = 20000;
    double a = 0.0, b = 0.0, kv;
    for (int i = 0; i < n; i++) {
        double x = (i + 0.5) / n;
        if (x <= tv->eps - 1.0)
            a += (pair_stiffness(tv, x) + pair_stiffness(tv, x + 1.0)) / n;
        else
            b += pair_stiffness(tv, x) / n;
    }
    kv = a > 0.0 ? (k_mean - b) / a : 0.0;
    return kv > 0.0 ? kv : 0.0;
}

/* the element's stiffness: inlined into this file's loops (a call per element and evaluation
 * cost as much as the mean-stiffness element's whole load) */
static inline double stiffness(const cd_drivetrain *dt, const double *y, const cd_element *el)
{
    int k = el->tvms.phase_dof;
    double angle;
    if (!el->tvms.on)
        return el->k;
    angle = k == dt->input_dof ? y[k] : y[k] + y[dt->input_dof] / dt->ratio[k]; /* cd_drivetrain_angle */
    return cd_tvms_stiffness(&el->tvms, el->tvms.teeth * angle / CD_TWO_PI + el->tvms.offset);
}

double cd_drivetrain_element_stiffness(const cd_drivetrain *dt, const double *y, int e)
{
    return stiffness(dt, y, &dt->elements[e]);
}

/* The element's load and deflection: inlined into the right-hand side's loop (a call per
 * element and evaluation was a tenth of the loop's instructions). */
static inline double element_load(const cd_drivetrain *dt, const double *y, const cd_element *el, double *delta)
{
    const double *w = y + dt->n_dof;
    double d = 0.0, dd = 0.0;
    for (int t = 0; t < el->n_terms; t++) {
        int k = el->dof[t];
        /* The input angle's contribution cancels exactly (rigid motion does not deflect). */
        if (k != dt->input_dof)
            d += el->coef[t] * y[k];
        dd += el->coef[t] * w[k];
    }
    *delta = d;
    return stiffness(dt, y, el) * d + el->c * dd;
}

void cd_drivetrain_element_load(const cd_drivetrain *dt, const double *y, int e, double *delta,
                                double *load)
{
    double d;
    *load = element_load(dt, y, &dt->elements[e], &d);
    if (delta)
        *delta = d;
}

void cd_drivetrain_rhs(const cd_drivetrain *dt, const double *y, const double *q_ext, double *ydot)
{
    int n = dt->n_dof;
    const double *w = y + n;
    double *acc = ydot + n;
    for (int k = 0; k < n; k++) {
        ydot[k] = k == dt->input_dof ? w[k] : w[k] - w[dt->input_dof] / dt->ratio[k];
        acc[k] = q_ext[k] - dt->ground_damping[k] * w[k];
    }
    for (int e = 0; e < dt->n_elements; e++) {
        const cd_element *el = &dt->elements[e];
        double d, load = element_load(dt, y, el, &d);
        for (int t = 0; t < el->n_terms; t++)
            acc[el->dof[t]] -= el->coef[t] * load;
    }
    for (int k = 0; k < n; k++)
        acc[k] /= dt->inertia[k];
}

void cd_drivetrain_jacobian(const cd_drivetrain *dt, const double *y, double *jac, int ld)
{
    int n = dt->n_dof;
#define JAC(r, c) jac[(size_t)(c) * (size_t)ld + (size_t)(r)]
    /* time-varying meshes: their stiffness beyond the assembled mean (the phase's own
     * dependence on the carrier angle is left out: Newton needs no more) */
    for (int e = 0; e < dt->n_elements; e++) {
        const cd_element *el = &dt->elements[e];
        double dk;
        if (!el->tvms.on)
            continue;
        dk = stiffness(dt, y, el) - el->k;
        for (int a = 0; a < el->n_terms; a++)
            for (int b = 0; b < el->n_terms; b++)
                if (el->dof[b] != dt->input_dof)
                    JAC(n + el->dof[a], el->dof[b]) -= dk * el->coef[a] * el->coef[b] / dt->inertia[el->dof[a]];
    }
    for (int k = 0; k < n; k++) {
        JAC(k, n + k) += 1.0;
        if (k != dt->input_dof)
            JAC(k, n + dt->input_dof) -= 1.0 / dt->ratio[k];
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            if (j != dt->input_dof)
                JAC(n + i, j) -= dt->k_over_j[i * n + j];
            JAC(n + i, n + j) -= dt->c_over_j[i * n + j];
        }
#undef JAC
}

void cd_drivetrain_rest_state(const cd_drivetrain *dt, double *y)
{
    memset(y, 0, (size_t)(2 * dt->n_dof) * sizeof(double));
}

double cd_drivetrain_kinetic_energy(const cd_drivetrain *dt, const double *y)
{
    double e = 0.0;
    for (int k = 0; k < dt->n_dof; k++)
        e += 0.5 * dt->inertia[k] * y[dt->n_dof + k] * y[dt->n_dof + k];
    return e;
}

void cd_drivetrain_element_state(const cd_drivetrain *dt, const double *y, double *delta, double *rate)
{
    const double *w = y + dt->n_dof;
    for (int i = 0; i < dt->n_elements; i++) {
        const cd_element *el = &dt->elements[i];
        double d = 0.0, dd = 0.0;
        for (int t = 0; t < el->n_terms; t++) {
            if (el->dof[t] != dt->input_dof)
                d += el->coef[t] * y[el->dof[t]];
            dd += el->coef[t] * w[el->dof[t]];
        }
        delta[i] = d;
        rate[i] = dd;
    }
}

void cd_drivetrain_energy_flows(const cd_drivetrain *dt, const double *y, const double *delta,
                                const double *rate, double *spring_energy, double *damping_power)
{
    const double *w = y + dt->n_dof;
    double e = 0.0, pw = 0.0;
    for (int i = 0; i < dt->n_elements; i++) {
        const cd_element *el = &dt->elements[i];
        if (spring_energy)
            e += 0.5 * stiffness(dt, y, el) * delta[i] * delta[i];
        pw += el->c * rate[i] * rate[i];
    }
    for (int k = 0; k < dt->n_dof; k++)
        pw += dt->ground_damping[k] * w[k] * w[k];
    if (spring_energy)
        *spring_energy = e;
    *damping_power = pw;
}

double cd_drivetrain_damping_power(const cd_drivetrain *dt, const double *y)
{
    /* energy_flows' sum without the deflections (the same terms in the same order) */
    const double *w = y + dt->n_dof;
    double pw = 0.0;
    for (int i = 0; i < dt->n_elements; i++) {
        const cd_element *el = &dt->elements[i];
        double dd = 0.0;
        for (int t = 0; t < el->n_terms; t++)
            dd += el->coef[t] * w[el->dof[t]];
        pw += el->c * dd * dd;
    }
    for (int k = 0; k < dt->n_dof; k++)
        pw += dt->ground_damping[k] * w[k] * w[k];
    return pw;
}

/* Solves the n x n system a x = b in place (partial pivoting); -1 when singular. */
static int solve_dense(double *a, double *b, int n)
{
    for (int c = 0; c < n; c++) {
        int piv = c;
        for (int r = c + 1; r < n; r++)
            if (fabs(a[r * n + c]) > fabs(a[piv * n + c]))
                piv = r;
        if (a[piv * n + c] == 0.0)
            return -1;
        if (piv != c) {
            for (int j = 0; j < n; j++) {
                double t = a[c * n + j];
                a[c * n + j] = a[piv * n + j];
                a[piv * n + j] = t;
            }
            double t = b[c];
            b[c] = b[piv];
            b[piv] = t;
        }
        for (int r = c + 1; r < n; r++) {
            double f = a[r * n + c] / a[c * n + c];
            for (int j = c; j < n; j++)
                a[r * n + j] -= f * a[c * n + j];
            b[r] -= f * b[c];
        }
    }
    for (int r = n - 1; r >= 0; r--) {
        for (int j = r + 1; j < n; j++)
            b[r] -= a[r * n + j] * b[j];
        b[r] /= a[r * n + r];
    }
    return 0;
}

int cd_drivetrain_static_twists(const cd_drivetrain *dt, const double *q_ext, double *y)
{
    /* K q = Q with the input's column dropped: least squares over all n rows (the rows are
     * consistent when the torques balance, and K's rigid mode is what the column removes) */
    int n = dt->n_dof, m = n - 1, rc;
    double *k = calloc((size_t)n * (size_t)n, sizeof(double)), *ata = calloc((size_t)m * (size_t)m, sizeof(double));
    double *atb = calloc((size_t)m, sizeof(double));
    int *col = malloc((size_t)n * sizeof(int));
    if (!k || !ata || !atb || !col) {
        free(k), free(ata), free(atb), free(col);
        return -1;
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            k[i * n + j] = dt->k_over_j[i * n + j] * dt->inertia[i];
    for (int j = 0, c = 0; j < n; j++)
        col[j] = j == dt->input_dof ? -1 : c++;
    for (int r = 0; r < n; r++)
        for (int a = 0; a < n; a++) {
            if (col[a] < 0)
                continue;
            atb[col[a]] += k[r * n + a] * q_ext[r];
            for (int b = 0; b < n; b++)
                if (col[b] >= 0)
                    ata[col[a] * m + col[b]] += k[r * n + a] * k[r * n + b];
        }
    rc = solve_dense(ata, atb, m);
    if (rc == 0)
        for (int j = 0; j < n; j++)
            if (col[j] >= 0)
                y[j] = atb[col[j]];
    free(k), free(ata), free(atb), free(col);
    return rc;
}
