/* drivetrain_load: builds a drivetrain (drivetrain.h) from its parameter sections: inertias,
 * shafts, gear meshes, linear elements and planetary stages (planetary.c adds a stage's DOFs and
 * meshes), the gear ratios of every DOF with the loop-closure check, and the referred form of
 * the paper (MODELS.md A1). */
#include "drivetrain.h"

#include "cd_math.h"
#include "planetary.h"
#include "text.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Relative tolerance for the loop-closure check of gear ratios: data carry ratios to a few
 * significant digits, so a loop that closes to 1e-9 is taken as exact. */
#define RATIO_LOOP_TOL 1e-9

static int alloc_dofs(cd_drivetrain *dt, int n_dof, int n_el)
{
    dt->n_dof = n_dof;
    dt->n_elements = n_el;
    dt->dof_name = calloc((size_t)n_dof, sizeof *dt->dof_name);
    dt->inertia = calloc((size_t)n_dof, sizeof(double));
    dt->ground_damping = calloc((size_t)n_dof, sizeof(double));
    dt->ratio = calloc((size_t)n_dof, sizeof(double));
    dt->to_physical = calloc((size_t)n_dof, sizeof(double));
    dt->elements = calloc((size_t)(n_el > 0 ? n_el : 1), sizeof *dt->elements);
    dt->k_over_j = calloc((size_t)n_dof * (size_t)n_dof, sizeof(double));
    dt->c_over_j = calloc((size_t)n_dof * (size_t)n_dof, sizeof(double));
    return (dt->dof_name && dt->inertia && dt->ground_damping && dt->ratio && dt->to_physical &&
            dt->elements && dt->k_over_j && dt->c_over_j) ? 0 : -1;
}

/* Looks up a DOF named in an element's key, with an error naming the entry. */
static int dof_of(const cd_drivetrain *dt, cd_params *p, const char *sec, const char *key,
                  const char *name, int *out, char *err, size_t errlen)
{
    *out = cd_drivetrain_find_dof(dt, name);
    if (*out < 0) {
        cd_params_error(p, sec, key, err, errlen, "no [inertia %s] section defines DOF '%s'", name, name);
        return -1;
    }
    return 0;
}

/* Splits "A, B" into two trimmed names. */
static int split_pair(const char *s, char *a, char *b, size_t len)
{
    const char *comma = strchr(s, ',');
    size_t la;
    if (!comma || strchr(comma + 1, ','))
        return -1;
    la = (size_t)(comma - s);
    while (la > 0 && (s[la - 1] == ' ' || s[la - 1] == '\t'))
        la--;
    while (*s == ' ' || *s == '\t') {
        s++;
        la--;
    }
    if (la == 0 || la >= len)
        return -1;
    memcpy(a, s, la);
    a[la] = '\0';
    comma++;
    while (*comma == ' ' || *comma == '\t')
        comma++;
    if (!*comma || strlen(comma) >= len)
        return -1;
    snprintf(b, len, "%s", comma);
    for (size_t n = strlen(b); n > 0 && (b[n - 1] == ' ' || b[n - 1] == '\t'); n--)
        b[n - 1] = '\0';
    return 0;
}

/* k and c of an element: torsional (shaft, mesh) in N m/rad and N m s/rad, a linear element's
 * in the unit its terms give (so named plainly k and c). */
static int load_spring(cd_params *p, const char *sec, cd_element *el, char *err, size_t errlen)
{
    const char *from = NULL;
    int linear = el->kind == CD_ELEMENT_LINEAR;
    const char *k_key = linear ? "k" : "k_Nm_per_rad", *c_key = linear ? "c" : "c_Nms_per_rad";
    el->c = 0.0;
    /* "params = coupler1": k and c live in that section (a study's --set coupler1.k_Nm_per_rad=...) */
    if (cd_params_get_string(p, sec, "params", &from, err, errlen) == 0) {
        if (!cd_params_has_section(p, from)) {
            cd_params_error(p, sec, "params", err, errlen, "no section [%s] holds this element's k and c", from);
            return -1;
        }
        sec = from;
    }
    if (cd_params_get_double_req(p, sec, k_key, CD_PARAM_POSITIVE, &el->k, err, errlen) != 0)
        return -1;
    return cd_params_get_double(p, sec, c_key, CD_PARAM_NONNEGATIVE, &el->c, err, errlen) < 0 ? -1 : 0;
}

static int load_shaft(cd_drivetrain *dt, cd_params *p, const char *sec, cd_element *el, char *err,
                      size_t errlen)
{
    const char *between = NULL;
    char a[CD_NAME_LEN], b[CD_NAME_LEN];
    if (cd_params_get_string(p, sec, "between", &between, err, errlen) != 0) {
        cd_params_error(p, sec, "between", err, errlen, "missing key 'between' (two DOF names, 'A, B')");
        return -1;
    }
    if (split_pair(between, a, b, sizeof a) != 0) {
        cd_params_error(p, sec, "between", err, errlen, "expected two DOF names 'A, B', got '%s'", between);
        return -1;
    }
    el->kind = CD_ELEMENT_SHAFT;
    el->n_terms = 2;
    el->coef[0] = 1.0;
    el->coef[1] = -1.0;
    if (dof_of(dt, p, sec, "between", a, &el->dof[0], err, errlen) != 0 ||
        dof_of(dt, p, sec, "between", b, &el->dof[1], err, errlen) != 0)
        return -1;
    return load_spring(p, sec, el, err, errlen);
}

static int load_mesh(cd_drivetrain *dt, cd_params *p, const char *sec, cd_element *el, char *err,
                     size_t errlen)
{
    const char *from = NULL, *to = NULL;
    double ratio;
    if (cd_params_get_string(p, sec, "from", &from, err, errlen) != 0 ||
        cd_params_get_string(p, sec, "to", &to, err, errlen) != 0) {
        cd_params_error(p, sec, NULL, err, errlen, "a mesh needs keys 'from' (driving wheel) and 'to' (driven wheel)");
        return -1;
    }
    if (cd_params_get_double_req(p, sec, "ratio", CD_PARAM_POSITIVE, &ratio, err, errlen) != 0)
        return -1;
    el->kind = CD_ELEMENT_MESH;
    el->n_terms = 2;
    el->coef[0] = 1.0 / ratio;
    el->coef[1] = -1.0;
    if (dof_of(dt, p, sec, "from", from, &el->dof[0], err, errlen) != 0 ||
        dof_of(dt, p, sec, "to", to, &el->dof[1], err, errlen) != 0)
        return -1;
    return load_spring(p, sec, el, err, errlen);
}

/* "terms = A:0.05, B:-0.03": a list (text.h) of DOF:coefficient terms, each coefficient a plain
 * number as any other value of the file */
static int load_linear(cd_drivetrain *dt, cd_params *p, const char *sec, cd_element *el, char *err,
                       size_t errlen)
{
    const char *terms = NULL, *next;
    char term[256]; /* a DOF name and a number, with room to spare */
    int got;
    if (cd_params_get_string(p, sec, "terms", &terms, err, errlen) != 0) {
        cd_params_error(p, sec, "terms", err, errlen, "missing key 'terms' (DOF:coefficient, ...)");
        return -1;
    }
    el->kind = CD_ELEMENT_LINEAR;
    el->n_terms = 0;
    for (next = terms; (got = cd_text_list_next(&next, ",", term, sizeof term)) != 0; el->n_terms++) {
        int k = el->n_terms;
        const char *colon = strchr(term, ':'), *coef;
        char name[CD_NAME_LEN], why[200];
        size_t len = colon ? (size_t)(colon - term) : 0;
        cd_num_parse r;
        if (got > 0 && !*term) {
            cd_params_error(p, sec, "terms", err, errlen, "term %d is empty", k + 1);
            return -1;
        }
        if (k >= CD_ELEMENT_MAX_TERMS) {
            cd_params_error(p, sec, "terms", err, errlen, "term %d '%.60s': expected up to %d terms DOF:coefficient", k + 1,
                            term, CD_ELEMENT_MAX_TERMS);
            return -1;
        }
        if (got < 0 || !colon) {
            cd_params_error(p, sec, "terms", err, errlen, "term %d '%.60s': expected DOF:coefficient", k + 1, term);
            return -1;
        }
        while (len > 0 && (term[len - 1] == ' ' || term[len - 1] == '\t'))
            len--;
        if (len == 0 || len >= sizeof name) {
            cd_params_error(p, sec, "terms", err, errlen, "term %d '%.60s': bad DOF name", k + 1, term);
            return -1;
        }
        memcpy(name, term, len);
        name[len] = '\0';
        for (coef = colon + 1; *coef == ' ' || *coef == '\t'; coef++)
            ;
        r = cd_text_plain_number(coef);
        if (r.verdict != CD_NUM_OK) {
            cd_text_number_why(coef, &r, why, sizeof why);
            cd_params_error(p, sec, "terms", err, errlen, "term %d '%.60s': bad coefficient: %s", k + 1, term, why);
            return -1;
        }
        if (r.value == 0.0) {
            cd_params_error(p, sec, "terms", err, errlen, "term %d '%.60s': bad coefficient (finite, non-zero)", k + 1, term);
            return -1;
        }
        el->coef[k] = r.value;
        if (dof_of(dt, p, sec, "terms", name, &el->dof[k], err, errlen) != 0)
            return -1;
    }
    if (el->n_terms < 2) {
        cd_params_error(p, sec, "terms", err, errlen, "an element needs at least two terms");
        return -1;
    }
    return load_spring(p, sec, el, err, errlen);
}

/* The speed ratios that element-by-element propagation cannot fix (a planetary stage: the
 * planet and the carrier follow from two meshes together) by least squares over every element
 * that touches an unknown: sum_known a inv + sum_unknown a x = 0. A DOF the equations leave
 * undetermined (a zero pivot) stays unknown, and is reported as disconnected. */
static int solve_remaining_ratios(cd_drivetrain *dt, double *inv)
{
    int n = dt->n_dof, m = 0, *col = malloc((size_t)n * sizeof(int));
    double *ata = NULL, *atb = NULL;
    if (!col)
        return -1;
    for (int k = 0; k < n; k++)
        col[k] = inv[k] == 0.0 ? m++ : -1;
    if (m == 0) {
        free(col);
        return 0;
    }
    ata = calloc((size_t)m * (size_t)m, sizeof(double));
    atb = calloc((size_t)m, sizeof(double));
    if (!ata || !atb) {
        free(col), free(ata), free(atb);
        return -1;
    }
    for (int e = 0; e < dt->n_elements; e++) {
        const cd_element *el = &dt->elements[e];
        double row[CD_ELEMENT_MAX_TERMS], rhs = 0.0;
        int any = 0;
        for (int t = 0; t < el->n_terms; t++) {
            row[t] = col[el->dof[t]] >= 0 ? el->coef[t] : 0.0;
            any |= col[el->dof[t]] >= 0;
            if (col[el->dof[t]] < 0)
                rhs -= el->coef[t] * inv[el->dof[t]];
        }
        if (!any)
            continue;
        for (int a = 0; a < el->n_terms; a++) {
            int i = col[el->dof[a]];
            if (i < 0)
                continue;
            atb[i] += row[a] * rhs;
            for (int b = 0; b < el->n_terms; b++)
                if (col[el->dof[b]] >= 0)
                    ata[i * m + col[el->dof[b]]] += row[a] * row[b];
        }
    }
    /* Gauss-Jordan with partial pivoting; a vanishing pivot leaves that DOF unknown */
    {
        int *solved = calloc((size_t)m, sizeof(int));
        double scale = 0.0;
        if (!solved) {
            free(col), free(ata), free(atb);
            return -1;
        }
        for (int i = 0; i < m * m; i++)
            scale = fmax(scale, fabs(ata[i]));
        for (int c = 0; c < m; c++) {
            int piv = -1;
            for (int r = 0; r < m; r++)
                if (!solved[r] && (piv < 0 || fabs(ata[r * m + c]) > fabs(ata[piv * m + c])))
                    piv = r;
            if (piv < 0 || fabs(ata[piv * m + c]) <= 1e-12 * scale)
                continue;
            solved[piv] = c + 1;
            for (int r = 0; r < m; r++) {
                double f;
                if (r == piv || ata[r * m + c] == 0.0)
                    continue;
                f = ata[r * m + c] / ata[piv * m + c];
                for (int j = 0; j < m; j++)
                    ata[r * m + j] -= f * ata[piv * m + j];
                atb[r] -= f * atb[piv];
            }
        }
        for (int k = 0; k < n; k++) {
            if (col[k] < 0)
                continue;
            for (int r = 0; r < m; r++)
                if (solved[r] == col[k] + 1) {
                    int free_cols = 0;
                    for (int j = 0; j < m; j++)
                        if (j != col[k] && fabs(ata[r * m + j]) > 1e-12 * scale)
                            free_cols++;
                    if (!free_cols) /* determined, not tied to an undetermined DOF */
                        inv[k] = atb[r] / ata[r * m + col[k]];
                }
        }
        free(solved);
    }
    free(col), free(ata), free(atb);
    return 0;
}

/* Propagates the rigid-body speed ratios from the input DOF: every element whose terms are all
 * known but one fixes that one (sum_k a_k / n_k = 0). Repeats until nothing changes, then
 * checks every element closes (this is the loop check). */
static int solve_ratios(cd_drivetrain *dt, cd_params *p, const char *const *sec_of_el, char *err,
                        size_t errlen)
{
    /* inv[k] = 1 / n_k = w_k / w_input; 0 means unknown. */
    double *inv = calloc((size_t)dt->n_dof, sizeof(double));
    int changed = 1, rc = 0;
    if (!inv) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    inv[dt->input_dof] = 1.0;
    while (changed) {
        changed = 0;
        for (int e = 0; e < dt->n_elements; e++) {
            const cd_element *el = &dt->elements[e];
            int unknown = -1, n_unknown = 0;
            double sum = 0.0;
            for (int t = 0; t < el->n_terms; t++) {
                if (inv[el->dof[t]] == 0.0) {
                    unknown = t;
                    n_unknown++;
                } else {
                    sum += el->coef[t] * inv[el->dof[t]];
                }
            }
            if (n_unknown == 1) {
                inv[el->dof[unknown]] = -sum / el->coef[unknown];
                if (inv[el->dof[unknown]] == 0.0) {
                    cd_params_error(p, sec_of_el[e], NULL, err, errlen,
                                    "element '%s' holds DOF '%s' at rest while the input turns", el->name,
                                    dt->dof_name[el->dof[unknown]]);
                    rc = -1;
                    goto done;
                }
                changed = 1;
            }
        }
    }
    if (solve_remaining_ratios(dt, inv) != 0) {
        snprintf(err, errlen, "out of memory");
        rc = -1;
        goto done;
    }
    for (int k = 0; k < dt->n_dof; k++) {
        if (inv[k] == 0.0) {
            {
                char sec[64];
                snprintf(sec, sizeof sec, "inertia %s", dt->dof_name[k]);
                cd_params_error(p, sec, NULL, err, errlen,
                                "DOF '%s' is not connected to the input DOF '%s' (the drivetrain graph is disconnected)",
                                dt->dof_name[k], dt->dof_name[dt->input_dof]);
            }
            rc = -1;
            goto done;
        }
        dt->ratio[k] = 1.0 / inv[k];
    }
    for (int e = 0; e < dt->n_elements; e++) {
        const cd_element *el = &dt->elements[e];
        double sum = 0.0, scale = 0.0;
        for (int t = 0; t < el->n_terms; t++) {
            sum += el->coef[t] * inv[el->dof[t]];
            scale += fabs(el->coef[t] * inv[el->dof[t]]);
        }
        if (fabs(sum) > RATIO_LOOP_TOL * scale) {
            cd_params_error(p, sec_of_el[e], NULL, err, errlen,
                            "element '%s' closes a loop whose gear ratios do not multiply to one "
                            "(the speeds it joins are inconsistent by %.3g %%)",
                            el->name, 100.0 * fabs(sum) / scale);
            rc = -1;
            goto done;
        }
    }
done:
    free(inv);
    return rc;
}

/* J^-1 K and J^-1 (C + C_ground) from the element list. */
static void assemble(cd_drivetrain *dt)
{
    int n = dt->n_dof;
    memset(dt->k_over_j, 0, (size_t)n * (size_t)n * sizeof(double));
    memset(dt->c_over_j, 0, (size_t)n * (size_t)n * sizeof(double));
    for (int e = 0; e < dt->n_elements; e++) {
        const cd_element *el = &dt->elements[e];
        for (int a = 0; a < el->n_terms; a++)
            for (int b = 0; b < el->n_terms; b++) {
                int i = el->dof[a], j = el->dof[b];
                double aa = el->coef[a] * el->coef[b];
                dt->k_over_j[i * n + j] += el->k * aa / dt->inertia[i];
                dt->c_over_j[i * n + j] += el->c * aa / dt->inertia[i];
            }
    }
    for (int i = 0; i < n; i++)
        dt->c_over_j[i * n + i] += dt->ground_damping[i] / dt->inertia[i];
}

#define MAX_SECTIONS 256

/* Takes DOF k out of the network with every element that touches it (el_sec kept in step). */
static void remove_dof(cd_drivetrain *dt, int k, const char **el_sec)
{
    int kept = 0;
    for (int e = 0; e < dt->n_elements; e++) {
        cd_element *el = &dt->elements[e];
        int touches = 0;
        for (int t = 0; t < el->n_terms; t++)
            touches |= el->dof[t] == k;
        if (touches)
            continue;
        for (int t = 0; t < el->n_terms; t++)
            el->dof[t] -= el->dof[t] > k;
        if (el->tvms.on)
            el->tvms.phase_dof -= el->tvms.phase_dof > k;
        el_sec[kept] = el_sec[e];
        dt->elements[kept++] = *el;
    }
    dt->n_elements = kept;
    for (int j = k; j + 1 < dt->n_dof; j++) {
        memcpy(dt->dof_name[j], dt->dof_name[j + 1], CD_NAME_LEN);
        dt->inertia[j] = dt->inertia[j + 1];
        dt->ground_damping[j] = dt->ground_damping[j + 1];
        dt->to_physical[j] = dt->to_physical[j + 1];
    }
    dt->n_dof--;
}

int cd_drivetrain_load(cd_drivetrain *dt, cd_params *p, char *err, size_t errlen)
{
    return cd_drivetrain_load_without(dt, p, NULL, err, errlen);
}

int cd_drivetrain_load_without(cd_drivetrain *dt, cd_params *p, const char *without, char *err, size_t errlen)
{
    const char *inertia_sec[MAX_SECTIONS], *shaft_sec[MAX_SECTIONS], *mesh_sec[MAX_SECTIONS],
        *linear_sec[MAX_SECTIONS], *planetary_sec[MAX_SECTIONS / 16], *el_sec[3 * MAX_SECTIONS];
    size_t n_in, n_sh, n_me, n_li, n_pl;
    const char *input = NULL;
    int e = 0, n_planets = 0, n_dof;

    memset(dt, 0, sizeof *dt);
    n_in = cd_params_sections_with_prefix(p, "inertia ", inertia_sec, MAX_SECTIONS);
    n_sh = cd_params_sections_with_prefix(p, "shaft ", shaft_sec, MAX_SECTIONS);
    n_me = cd_params_sections_with_prefix(p, "mesh ", mesh_sec, MAX_SECTIONS);
    n_li = cd_params_sections_with_prefix(p, "linear ", linear_sec, MAX_SECTIONS);
    n_pl = cd_params_sections_with_prefix(p, "planetary ", planetary_sec, MAX_SECTIONS / 16);
    if (n_pl >= MAX_SECTIONS / 16) {
        snprintf(err, errlen, "too many planetary stages (at most %d)", MAX_SECTIONS / 16 - 1);
        return -1;
    }
    for (size_t s = 0; s < n_pl; s++) {
        int np;
        if (cd_planetary_count(p, planetary_sec[s], &np, err, errlen) != 0)
            return -1;
        n_planets += np;
    }
    if (n_in == 0) {
        snprintf(err, errlen, "the parameter set has no [inertia NAME] sections: no drivetrain is defined");
        return -1;
    }
    if (n_in >= MAX_SECTIONS || n_sh + n_me + n_li >= MAX_SECTIONS) {
        snprintf(err, errlen, "drivetrain too large (at most %d inertias and elements)", MAX_SECTIONS - 1);
        return -1;
    }
    if ((int)n_in + n_planets > CD_DRIVETRAIN_MAX_DOF) {
        snprintf(err, errlen, "drivetrain too large: %d DOFs (at most %d)", (int)n_in + n_planets, CD_DRIVETRAIN_MAX_DOF);
        return -1;
    }
    if (alloc_dofs(dt, (int)n_in + n_planets, (int)(n_sh + n_me + n_li) + 2 * n_planets) != 0) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    for (size_t k = 0; k < n_in; k++) {
        const char *name = inertia_sec[k] + strlen("inertia ");
        if (strlen(name) == 0 || strlen(name) >= CD_NAME_LEN) {
            cd_params_error(p, inertia_sec[k], NULL, err, errlen, "DOF name must have 1..%d characters", CD_NAME_LEN - 1);
            goto fail;
        }
        if (cd_drivetrain_find_dof(dt, name) >= 0) {
            cd_params_error(p, inertia_sec[k], NULL, err, errlen, "DOF '%s' defined twice", name);
            goto fail;
        }
        snprintf(dt->dof_name[k], CD_NAME_LEN, "%s", name);
        if (cd_params_get_double_req(p, inertia_sec[k], "J_kg_m2", CD_PARAM_POSITIVE, &dt->inertia[k], err, errlen) != 0)
            goto fail;
        if (cd_params_get_double(p, inertia_sec[k], "c_ground_Nms_per_rad", CD_PARAM_NONNEGATIVE, &dt->ground_damping[k], err, errlen) < 0)
            goto fail;
        dt->to_physical[k] = 1.0;
    }
    n_dof = (int)n_in;
    for (size_t s = 0; s < n_pl; s++)
        if (cd_planetary_add_dofs(dt, p, planetary_sec[s], &n_dof, err, errlen) != 0)
            goto fail;
    for (size_t s = 0; s < n_sh + n_me + n_li; s++, e++) {
        const char *sec = s < n_sh ? shaft_sec[s] : s < n_sh + n_me ? mesh_sec[s - n_sh] : linear_sec[s - n_sh - n_me];
        cd_element *el = &dt->elements[e];
        int rc;
        el_sec[e] = sec;
        snprintf(el->name, CD_NAME_LEN, "%s", strchr(sec, ' ') + 1);
        if (cd_drivetrain_find_element(dt, el->name) != e) {
            cd_params_error(p, sec, NULL, err, errlen, "element name '%s' used twice", el->name);
            goto fail;
        }
        rc = s < n_sh ? load_shaft(dt, p, sec, el, err, errlen)
           : s < n_sh + n_me ? load_mesh(dt, p, sec, el, err, errlen)
                             : load_linear(dt, p, sec, el, err, errlen);
        if (rc != 0)
            goto fail;
        for (int a = 0; a < el->n_terms; a++)
            for (int b = a + 1; b < el->n_terms; b++)
                if (el->dof[a] == el->dof[b]) {
                    cd_params_error(p, sec, NULL, err, errlen, "element '%s' joins DOF '%s' to itself", el->name, dt->dof_name[el->dof[a]]);
                    goto fail;
                }
    }
    for (size_t s = 0; s < n_pl; s++)
        if (cd_planetary_add_meshes(dt, p, planetary_sec[s], &e, el_sec, err, errlen) != 0)
            goto fail;
    if (cd_params_get_string(p, "drivetrain", "input", &input, err, errlen) != 0) {
        snprintf(err, errlen, "missing key 'input' in section [drivetrain] (the DOF driven by the motor)");
        goto fail;
    }
    if (without) {
        int k = cd_drivetrain_find_dof(dt, without);
        if (k < 0) {
            snprintf(err, errlen, "the drivetrain has no DOF '%s' to leave out", without);
            goto fail;
        }
        remove_dof(dt, k, el_sec);
    }
    if (dof_of(dt, p, "drivetrain", "input", input, &dt->input_dof, err, errlen) != 0)
        goto fail;
    if (solve_ratios(dt, p, el_sec, err, errlen) != 0)
        goto fail;
    assemble(dt);
    return 0;
fail:
    cd_drivetrain_free(dt);
    return -1;
}

int cd_drivetrain_referred(const cd_drivetrain *phys, cd_drivetrain *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (alloc_dofs(out, phys->n_dof, phys->n_elements) != 0) {
        cd_drivetrain_free(out);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    out->input_dof = phys->input_dof;
    for (int k = 0; k < phys->n_dof; k++) {
        double n = phys->ratio[k];
        memcpy(out->dof_name[k], phys->dof_name[k], CD_NAME_LEN);
        /* psi_k = n_k phi_k: same kinetic energy with J / n^2, torques scale by 1 / n. */
        out->inertia[k] = phys->inertia[k] / (n * n);
        out->ground_damping[k] = phys->ground_damping[k] / (n * n);
        out->ratio[k] = 1.0;
        out->to_physical[k] = phys->to_physical[k] / n;
    }
    for (int e = 0; e < phys->n_elements; e++) {
        const cd_element *src = &phys->elements[e];
        cd_element *el = &out->elements[e];
        double s;
        *el = *src;
        for (int t = 0; t < el->n_terms; t++)
            el->coef[t] = src->coef[t] / phys->ratio[src->dof[t]];
        /* Normalise so the first coefficient is 1: a referred two-term element is a plain
         * spring k (psi_i - psi_j); the energy k delta^2 / 2 is unchanged. */
        s = el->coef[0];
        for (int t = 0; t < el->n_terms; t++)
            el->coef[t] /= s;
        el->k = src->k * s * s;
        el->c = src->c * s * s;
    }
    assemble(out);
    return 0;
}
