/* test_drivetrain: the R-130 network (MODELS.md A1) — natural frequencies of the assembled
 * physical network against an independent eigen-solve of the paper's referred 15x15 matrices,
 * the referred network, and the topology errors (loop ratios, disconnected graph, bad values). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "drivetrain.h"
#include "params.h"
#include "testkit.h"

#define N 15

/* Cyclic Jacobi eigenvalues of a symmetric matrix (destroys a). */
static void jacobi_eigenvalues(int n, double a[N][N], double *ev)
{
    for (int sweep = 0; sweep < 100; sweep++) {
        double off = 0.0;
        for (int p = 0; p < n; p++)
            for (int q = p + 1; q < n; q++)
                off += a[p][q] * a[p][q];
        if (off < 1e-22)
            break;
        for (int p = 0; p < n; p++)
            for (int q = p + 1; q < n; q++) {
                double theta, t, c, s;
                if (fabs(a[p][q]) < 1e-300)
                    continue;
                theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                c = 1.0 / sqrt(t * t + 1.0);
                s = t * c;
                for (int k = 0; k < n; k++) {
                    double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < n; k++) {
                    double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
            }
    }
    for (int i = 0; i < n; i++)
        ev[i] = a[i][i];
    for (int i = 0; i < n; i++) /* sort ascending */
        for (int j = i + 1; j < n; j++)
            if (ev[j] < ev[i]) {
                double t = ev[i];
                ev[i] = ev[j];
                ev[j] = t;
            }
}

/* Natural frequencies (Hz) of K x = w^2 J x, J diagonal. */
static void frequencies(double k[N][N], const double *j, double *f)
{
    double a[N][N], ev[N];
    for (int r = 0; r < N; r++)
        for (int c = 0; c < N; c++)
            a[r][c] = k[r][c] / sqrt(j[r] * j[c]);
    jacobi_eigenvalues(N, a, ev);
    for (int i = 0; i < N; i++)
        f[i] = sqrt(fmax(ev[i], 0.0)) / (2.0 * 3.14159265358979323846);
}

static double element_k(const cd_drivetrain *dt, const char *name)
{
    int e = cd_drivetrain_find_element(dt, name);
    return e >= 0 ? dt->elements[e].k : NAN;
}

static double mesh_ratio(const cd_drivetrain *dt, const char *name)
{
    int e = cd_drivetrain_find_element(dt, name);
    return e >= 0 ? 1.0 / dt->elements[e].coef[0] : NAN;
}

/* The paper's form: DOFs referred to the motor shaft, K with plain differences k (phi_i - phi_j).
 * Built here from the element list of MODELS.md A1 by hand, not by the engine. */
static void paper_referred(const cd_drivetrain *dt, double k[N][N], double *j)
{
    static const char *const dof[N] = {"M", "K11", "K12", "K21", "K22", "W1", "W2", "W3a", "W4a",
                                       "W3b", "W4b", "W5", "W6", "G1", "G2"};
    static const struct { const char *name; int a, b; } el[] = {
        {"MK", 0, 1}, {"K1c", 1, 2}, {"MI", 2, 3}, {"K2c", 3, 4}, {"K1", 4, 5}, {"12", 5, 6},
        {"23a", 6, 7}, {"23b", 6, 9}, {"34a", 7, 8}, {"34b", 9, 10}, {"45a", 8, 11}, {"45b", 10, 11},
        {"56", 11, 12}, {"6G1", 12, 13}, {"6G2", 12, 14},
    };
    double u12 = mesh_ratio(dt, "12"), u23 = mesh_ratio(dt, "23a"), u45 = mesh_ratio(dt, "45a");
    /* reduction from the motor to each DOF */
    double n[N] = {1, 1, 1, 1, 1, 1, u12, u12 * u23, u12 * u23, u12 * u23, u12 * u23,
                   u12 * u23 * u45, u12 * u23 * u45, u12 * u23 * u45, u12 * u23 * u45};
    memset(k, 0, sizeof(double) * N * N);
    for (int i = 0; i < N; i++)
        j[i] = dt->inertia[cd_drivetrain_find_dof(dt, dof[i])] / (n[i] * n[i]);
    for (size_t e = 0; e < sizeof el / sizeof el[0]; e++) {
        /* stiffness referred through the reduction at the element's driven side */
        double kr = element_k(dt, el[e].name) / (n[el[e].b] * n[el[e].b]);
        k[el[e].a][el[e].a] += kr;
        k[el[e].b][el[e].b] += kr;
        k[el[e].a][el[e].b] -= kr;
        k[el[e].b][el[e].a] -= kr;
    }
}

static int load_dt(cd_drivetrain *dt, const char *text, char *err, size_t errlen)
{
    cd_params *p = cd_params_create();
    int rc = cd_params_load_string(p, "bad.ini", text, err, errlen);
    if (rc == 0)
        rc = cd_drivetrain_load(dt, p, err, errlen);
    cd_params_destroy(p);
    return rc;
}

static void test_errors(void)
{
    char err[CD_ERR_LEN];
    cd_drivetrain dt;
    const char *base = "[drivetrain]\ninput = A\n[inertia A]\nJ = 1\n[inertia B]\nJ = 1\n[inertia C]\nJ = 1\n";
    char text[2048];
    snprintf(text, sizeof text, "%s[mesh ab]\nfrom = A\nto = B\nratio = 2\nk = 1e6\n[mesh bc]\nfrom = B\nto = C\nratio = 3\nk = 1e6\n"
             "[mesh ac]\nfrom = A\nto = C\nratio = 5\nk = 1e6\n", base);
    TK_CHECK(load_dt(&dt, text, err, sizeof err) != 0 && strstr(err, "loop") && strstr(err, "bad.ini:"),
             "a loop of ratios 2 x 3 != 5 is an error naming the file: %s", err);
    snprintf(text, sizeof text, "%s[mesh ab]\nfrom = A\nto = B\nratio = 2\nk = 1e6\n[mesh bc]\nfrom = B\nto = C\nratio = 3\nk = 1e6\n"
             "[mesh ac]\nfrom = A\nto = C\nratio = 6\nk = 1e6\n", base);
    TK_CHECK(load_dt(&dt, text, err, sizeof err) == 0, "a loop whose ratios multiply to one is legitimate: %s", err);
    cd_drivetrain_free(&dt);
    snprintf(text, sizeof text, "%s[shaft ab]\nbetween = A, B\nk = 1e6\n", base);
    TK_CHECK(load_dt(&dt, text, err, sizeof err) != 0 && strstr(err, "disconnected") && strstr(err, "'C'"),
             "a disconnected DOF is an error naming it: %s", err);
    snprintf(text, sizeof text, "%s[mesh ab]\nfrom = A\nto = B\nratio = 0\nk = 1e6\n[shaft bc]\nbetween = B, C\nk = 1\n", base);
    TK_CHECK(load_dt(&dt, text, err, sizeof err) != 0 && strstr(err, "ratio") && strstr(err, "bad.ini:"),
             "a gear ratio of zero is an error: %s", err);
    TK_CHECK(load_dt(&dt, "[drivetrain]\ninput = A\n[inertia A]\nJ = -2\n", err, sizeof err) != 0 &&
                 strstr(err, "bad.ini:4") && strstr(err, "'J_kg_m2'"),
             "a negative inertia names file, line and key: %s", err);
    snprintf(text, sizeof text, "%s[shaft ab]\nbetween = A, X\nk = 1e6\n", base);
    TK_CHECK(load_dt(&dt, text, err, sizeof err) != 0 && strstr(err, "'X'"), "an unknown DOF is named: %s", err);
}

/* Linear elements: "terms = DOF:coefficient, ..." read as a list (text.h), each coefficient by the
 * INI reader's number rule; a refusal names the term and why. */
static void test_linear_terms(void)
{
    static const struct { const char *terms, *expect; } bad[] = {
        {"A:1, B:5 MPa", "term 2 'B:5 MPa': bad coefficient: '5 MPa': units are not accepted ('MPa')"},
        {"A:1, B:0x2", "term 2 'B:0x2': bad coefficient: '0x2': hexadecimal"},
        {"A:1, B:-2,5", "term 3 '5': expected DOF:coefficient"}, /* a decimal comma splits the list */
        {"A:1, B -2", "term 2 'B -2': expected DOF:coefficient"},
        {"A:1, B:nan", "term 2 'B:nan': bad coefficient: 'nan': NaN and Inf"},
        {"A:1, B:", "term 2 'B:': bad coefficient: empty value"},
        {"A:1, B:0", "term 2 'B:0': bad coefficient (finite, non-zero)"},
        {"A:1,, B:-2", "term 2 is empty"},
        {"A:1, B:-2,", "term 3 is empty"},
        {"A:1, :-2", "term 2 ':-2': bad DOF name"},
        {"A:1, X:-2", "DOF 'X'"},
        {"A:1, B:-2, A:1, B:-2, A:1, B:-2, A:1", "term 7 'A:1': expected up to 6 terms"},
        {"A:1", "at least two terms"},
    };
    const char *base = "[drivetrain]\ninput = A\n[inertia A]\nJ = 1\n[inertia B]\nJ = 1\n[inertia C]\nJ = 1\n"
                       "[linear bc]\nterms = B:1, C:-3\nk = 1e6\n";
    char err[CD_ERR_LEN], text[2048];
    cd_drivetrain dt;
    snprintf(text, sizeof text, "%s[linear ab]\nterms = A : 1 ,B:-2e0\nk = 1e6\n", base);
    if (load_dt(&dt, text, err, sizeof err) == 0) {
        int e = cd_drivetrain_find_element(&dt, "ab");
        const cd_element *el = e >= 0 ? &dt.elements[e] : NULL;
        TK_CHECK(el && el->n_terms == 2 && el->coef[0] == 1 && el->coef[1] == -2 &&
                     el->dof[0] == cd_drivetrain_find_dof(&dt, "A") && el->dof[1] == cd_drivetrain_find_dof(&dt, "B"),
                 "terms 'A : 1 ,B:-2e0' read as A:1, B:-2");
        TK_CLOSE(dt.ratio[cd_drivetrain_find_dof(&dt, "C")], 6.0, 1e-12, 0, "ratio of C through two linear elements");
        cd_drivetrain_free(&dt);
    } else
        TK_CHECK(0, "a good terms list: %s", err);
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        snprintf(text, sizeof text, "%s[linear ab]\nterms = %s\nk = 1e6\n", base, bad[i].terms);
        TK_CHECK(load_dt(&dt, text, err, sizeof err) != 0 && strstr(err, "bad.ini:") && strstr(err, "key 'terms'") &&
                     strstr(err, bad[i].expect),
                 "terms = %s: refused, saying '%s': %s", bad[i].terms, bad[i].expect, err);
    }
}

int main(void)
{
    char err[CD_ERR_LEN];
    cd_params *p = cd_params_create();
    cd_drivetrain dt, ref;
    double k_engine[N][N], j_engine[N], k_paper[N][N], j_paper[N], f_engine[N], f_paper[N], f_ref[N];
    double k_ref[N][N], j_ref[N];
    TK_CHECK(cd_params_load_file(p, "data/r130/drivetrain.ini", err, sizeof err) == 0, "load: %s", err);
    TK_CHECK(cd_drivetrain_load(&dt, p, err, sizeof err) == 0, "build: %s", err);
    TK_CHECK(dt.n_dof == N, "15 DOFs, got %d", dt.n_dof);
    if (dt.n_dof != N)
        return tk_finish();
    TK_CLOSE(dt.ratio[cd_drivetrain_find_dof(&dt, "G1")], 155.1 / 9.24, 0.002, 0, "total ratio motor/head");
    /* the engine's physical K (J^-1 K times J) */
    for (int r = 0; r < N; r++) {
        j_engine[r] = dt.inertia[r];
        for (int c = 0; c < N; c++)
            k_engine[r][c] = dt.k_over_j[r * N + c] * dt.inertia[r];
    }
    for (int r = 0; r < N; r++)
        for (int c = r + 1; c < N; c++)
            TK_CHECK(fabs(k_engine[r][c] - k_engine[c][r]) <= 1e-9 * fabs(k_engine[r][r]), "K symmetric at %d,%d", r, c);
    frequencies(k_engine, j_engine, f_engine);
    paper_referred(&dt, k_paper, j_paper);
    frequencies(k_paper, j_paper, f_paper);
    TK_CHECK(f_engine[0] < 1e-3, "one rigid-body mode (%.3g Hz)", f_engine[0]);
    for (int i = 1; i < N; i++) {
        char what[64];
        snprintf(what, sizeof what, "natural frequency %d (Hz)", i);
        TK_CLOSE(f_engine[i], f_paper[i], 1e-7, 1e-9, what);
    }
    /* the engine's own referred network has the same spectrum */
    TK_CHECK(cd_drivetrain_referred(&dt, &ref, err, sizeof err) == 0, "referred: %s", err);
    for (int r = 0; r < N; r++) {
        j_ref[r] = ref.inertia[r];
        for (int c = 0; c < N; c++)
            k_ref[r][c] = ref.k_over_j[r * N + c] * ref.inertia[r];
    }
    frequencies(k_ref, j_ref, f_ref);
    for (int i = 1; i < N; i++)
        TK_CHECK(fabs(f_ref[i] - f_paper[i]) <= 1e-7 * f_paper[i], "referred frequency %d: %g vs %g", i, f_ref[i], f_paper[i]);
    printf("  lowest natural frequencies: %.2f, %.2f, %.2f Hz\n", f_engine[1], f_engine[2], f_engine[3]);
    cd_drivetrain_free(&ref);
    cd_drivetrain_free(&dt);
    cd_params_destroy(p);
    test_errors();
    test_linear_terms();
    return tk_finish();
}
