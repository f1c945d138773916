/* planetary: planetary stages expanded into drivetrain DOFs and meshes (see planetary.h). */
#include "planetary.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cd_math.h"

static const char *stage_name(const char *sec) { return sec + strlen("planetary "); }

int cd_planetary_count(cd_params *p, const char *sec, int *n_planets, char *err, size_t errlen)
{
    *n_planets = 0; /* outside 1..8: no default */
    if (cd_params_get_int(p, sec, "planets", 1, CD_PLANETARY_MAX_PLANETS, n_planets, err, errlen) != 0) {
        if (!err[0])
            cd_params_error(p, sec, "planets", err, errlen, "missing key 'planets' (1..%d)", CD_PLANETARY_MAX_PLANETS);
        return -1;
    }
    if (strlen(stage_name(sec)) + 4 >= CD_NAME_LEN) {
        cd_params_error(p, sec, NULL, err, errlen, "stage name too long (at most %d characters)", CD_NAME_LEN - 5);
        return -1;
    }
    return 0;
}

int cd_planetary_add_dofs(cd_drivetrain *dt, cd_params *p, const char *sec, int *n_dof, char *err, size_t errlen)
{
    int n;
    double j_p;
    if (cd_planetary_count(p, sec, &n, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "planet_J_kg_m2", CD_PARAM_POSITIVE, &j_p, err, errlen) != 0)
        return -1;
    for (int j = 0; j < n; j++) {
        int k = (*n_dof)++;
        snprintf(dt->dof_name[k], CD_NAME_LEN, "%s_p%d", stage_name(sec), j + 1);
        if (cd_drivetrain_find_dof(dt, dt->dof_name[k]) != k) {
            cd_params_error(p, sec, NULL, err, errlen, "planet DOF '%s' clashes with an [inertia] of that name", dt->dof_name[k]);
            return -1;
        }
        dt->inertia[k] = j_p;
        dt->to_physical[k] = 1.0;
    }
    return 0;
}

/* Mesh constants of one kind ("sp" or "rp") of a stage. */
typedef struct mesh_data {
    double k, eps, k1, k2, xi, c; /* c: explicit damping (N s/m), NAN for B2's formula */
    int tvms;                     /* this mesh follows the time-varying law */
} mesh_data;

static int load_mesh_data(cd_params *p, const char *sec, const char *kind, int tvms, mesh_data *md, char *err, size_t errlen)
{
    static const char *const models[] = {"mean", "tvms", NULL};
    char key[32];
    snprintf(key, sizeof key, "%s_stiffness", kind);
    if (cd_params_get_choice(p, sec, key, models, &tvms, err, errlen) < 0)
        return -1;
    md->tvms = tvms;
    md->xi = 0.1;
    md->c = NAN;
    snprintf(key, sizeof key, "%s_c_Ns_per_m", kind);
    if (cd_params_get_double(p, sec, key, CD_PARAM_NONNEGATIVE, &md->c, err, errlen) < 0)
        return -1;
    snprintf(key, sizeof key, "%s_k_N_per_m", kind);
    if (cd_params_get_double_req(p, sec, key, CD_PARAM_POSITIVE, &md->k, err, errlen) != 0)
        return -1;
    snprintf(key, sizeof key, "%s_damping_ratio", kind);
    if (cd_params_get_double(p, sec, key, CD_PARAM_NONNEGATIVE, &md->xi, err, errlen) < 0)
        return -1;
    md->eps = md->k1 = md->k2 = NAN;
    if (!tvms) { /* the law's constants are not needed, but mark them read */
        snprintf(key, sizeof key, "%s_eps", kind);
        cd_params_get_double(p, sec, key, CD_PARAM_ANY, &md->eps, err, errlen);
        snprintf(key, sizeof key, "%s_k1_N_per_m", kind);
        cd_params_get_double(p, sec, key, CD_PARAM_ANY, &md->k1, err, errlen);
        snprintf(key, sizeof key, "%s_k2_N_per_m", kind);
        cd_params_get_double(p, sec, key, CD_PARAM_ANY, &md->k2, err, errlen);
        return 0;
    }
    snprintf(key, sizeof key, "%s_eps", kind);
    if (cd_params_get_double_req(p, sec, key, CD_PARAM_POSITIVE, &md->eps, err, errlen) != 0)
        return -1;
    if (md->eps <= 1.0 || md->eps >= 2.0) {
        cd_params_error(p, sec, key, err, errlen, "contact ratio %g outside (1, 2): the B2 law covers one or two tooth pairs", md->eps);
        return -1;
    }
    snprintf(key, sizeof key, "%s_k1_N_per_m", kind);
    if (cd_params_get_double_req(p, sec, key, CD_PARAM_POSITIVE, &md->k1, err, errlen) != 0)
        return -1;
    snprintf(key, sizeof key, "%s_k2_N_per_m", kind);
    if (cd_params_get_double_req(p, sec, key, CD_PARAM_POSITIVE, &md->k2, err, errlen) != 0)
        return -1;
    return 0;
}

/* Stage geometry and the DOFs it joins. */
typedef struct stage {
    int n, sun, carrier, ring; /* ring -1: fixed */
    double zs, zp, zr, rbs, rbp, rbr, rc, m_p, j_p; /* rc: carrier arm (pitch radii) */
    int tvms;
    double smoothing, rp_phase;
    mesh_data sp, rp;
} stage;

static int load_dof_key(cd_drivetrain *dt, cd_params *p, const char *sec, const char *key, int required, int *out,
                        char *err, size_t errlen)
{
    const char *name = NULL;
    *out = -1;
    if (cd_params_get_string(p, sec, key, &name, err, errlen) != 0) {
        if (!required)
            return 0;
        cd_params_error(p, sec, key, err, errlen, "missing key '%s' (a DOF defined by an [inertia] section)", key);
        return -1;
    }
    if ((*out = cd_drivetrain_find_dof(dt, name)) < 0) {
        cd_params_error(p, sec, key, err, errlen, "no [inertia %s] section defines DOF '%s'", name, name);
        return -1;
    }
    return 0;
}

static int load_stage(cd_drivetrain *dt, cd_params *p, const char *sec, stage *st, char *err, size_t errlen)
{
    static const char *const models[] = {"mean", "tvms", NULL};
    int zs = 0, zp = 0, zr = 0, model = 1; /* teeth: required (0 is no default) */
    double module_mm, alpha = 20.0;
    st->smoothing = 0.02;
    st->rp_phase = 0.0;
    if (cd_planetary_count(p, sec, &st->n, err, errlen) != 0 ||
        load_dof_key(dt, p, sec, "sun", 1, &st->sun, err, errlen) != 0 ||
        load_dof_key(dt, p, sec, "carrier", 1, &st->carrier, err, errlen) != 0 ||
        load_dof_key(dt, p, sec, "ring", 0, &st->ring, err, errlen) != 0 ||
        cd_params_get_int(p, sec, "z_sun", 6, 500, &zs, err, errlen) != 0 ||
        cd_params_get_int(p, sec, "z_planet", 6, 500, &zp, err, errlen) != 0 ||
        cd_params_get_int(p, sec, "z_ring", 12, 1000, &zr, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "module_mm", CD_PARAM_POSITIVE, &module_mm, err, errlen) != 0 ||
        cd_params_get_double(p, sec, "pressure_angle_deg", CD_PARAM_POSITIVE, &alpha, err, errlen) < 0 ||
        cd_params_get_double_req(p, sec, "planet_J_kg_m2", CD_PARAM_POSITIVE, &st->j_p, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "planet_mass_kg", CD_PARAM_POSITIVE, &st->m_p, err, errlen) != 0 ||
        cd_params_get_double(p, sec, "tvms_smoothing", CD_PARAM_POSITIVE, &st->smoothing, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "rp_phase", CD_PARAM_ANY, &st->rp_phase, err, errlen) < 0)
        return -1;
    if (zr != zs + 2 * zp) {
        cd_params_error(p, sec, "z_ring", err, errlen, "z_ring = %d does not close the stage: z_sun + 2 z_planet = %d", zr, zs + 2 * zp);
        return -1;
    }
    if (alpha >= 45.0 || st->smoothing > 0.2) {
        cd_params_error(p, sec, alpha >= 45.0 ? "pressure_angle_deg" : "tvms_smoothing", err, errlen,
                        "out of range (pressure angle below 45 deg; smoothing at most 0.2 of a mesh cycle)");
        return -1;
    }
    /* stage stiffness model: the stage's own key, else the case-wide [mesh] model */
    if (cd_params_get_choice(p, "mesh", "model", models, &model, err, errlen) < 0 ||
        cd_params_get_choice(p, sec, "stiffness", models, &model, err, errlen) < 0)
        return -1;
    st->tvms = model == 1;
    if (load_mesh_data(p, sec, "sp", st->tvms, &st->sp, err, errlen) != 0 ||
        load_mesh_data(p, sec, "rp", st->tvms, &st->rp, err, errlen) != 0)
        return -1;
    if ((st->sp.tvms || st->rp.tvms) && st->ring >= 0) {
        cd_params_error(p, sec, "ring", err, errlen, "the time-varying mesh law needs a fixed ring (leave 'ring' out, or stiffness = mean)");
        return -1;
    }
    st->zs = zs, st->zp = zp, st->zr = zr;
    {
        double c = cos(alpha * CD_PI / 180.0), m = 1e-3 * module_mm;
        st->rbs = 0.5 * m * zs * c;
        st->rbp = 0.5 * m * zp * c;
        st->rbr = 0.5 * m * zr * c;
        st->rc = 0.5 * m * (zs + zp);
    }
    return 0;
}

/* B2's mesh damping c = 2 xi sqrt(k m_e) for wheels (r1, I1), (r2, I2) on their base radii,
 * with the mesh's equivalent mass m_e = I1 I2 / (r1^2 I2 + r2^2 I1) (kg; I1 = INFINITY for a
 * fixed wheel: m_e = I2 / r2^2). MODELS.md prints r1^2 r2^2 I1 I2 / (r1^2 I1 + r2^2 I2), which
 * is not a mass (kg m^4): the data take the dimensionally consistent form. */
static double mesh_damping(double xi, double k, double r1, double i1, double r2, double i2)
{
    double m_eq = isfinite(i1) ? i1 * i2 / (r1 * r1 * i2 + r2 * r2 * i1) : i2 / (r2 * r2);
    return 2.0 * xi * sqrt(k * m_eq);
}

static int set_mesh(cd_element *el, const char *stage_nm, const char *kind, int j, const mesh_data *md, const stage *st,
                    double offset, cd_params *p, const char *sec, char *err, size_t errlen)
{
    snprintf(el->name, CD_NAME_LEN, "%s_%s%d", stage_nm, kind, j + 1);
    snprintf(el->group, CD_NAME_LEN, "%s_%s", stage_nm, kind);
    el->kind = CD_ELEMENT_LINEAR;
    el->k = md->k;
    memset(&el->tvms, 0, sizeof el->tvms);
    if (!md->tvms)
        return 0;
    el->tvms.on = 1;
    el->tvms.phase_dof = st->carrier;
    el->tvms.teeth = st->zr;
    el->tvms.offset = offset - floor(offset);
    el->tvms.eps = md->eps;
    el->tvms.k1 = md->k1;
    el->tvms.k2 = md->k2;
    el->tvms.smoothing = st->smoothing;
    cd_tvms_prepare(&el->tvms);
    el->tvms.kv = cd_tvms_kv_for_mean(&el->tvms, md->k);
    if (!(el->tvms.kv > 0.0)) {
        char key[16];
        snprintf(key, sizeof key, "%s_k_N_per_m", kind);
        cd_params_error(p, sec, key, err, errlen,
                        "no positive correction factor kv gives the mean stiffness %g N/m from k1 = %g, k2 = %g, eps = %g",
                        md->k, md->k1, md->k2, md->eps);
        return -1;
    }
    return 0;
}

int cd_planetary_add_meshes(cd_drivetrain *dt, cd_params *p, const char *sec, int *n_el,
                            const char **sec_of_el, char *err, size_t errlen)
{
    stage st;
    const char *nm = stage_name(sec);
    int first_planet;
    char p1[CD_NAME_LEN];
    if (load_stage(dt, p, sec, &st, err, errlen) != 0)
        return -1;
    snprintf(p1, sizeof p1, "%s_p1", nm);
    first_planet = cd_drivetrain_find_dof(dt, p1);
    /* planets orbit with the carrier: their mass adds n m_p r_c^2 to its inertia */
    dt->inertia[st.carrier] += st.n * st.m_p * st.rc * st.rc;
    for (int j = 0; j < st.n; j++) {
        int pj = first_planet + j;
        cd_element *sp = &dt->elements[(*n_el)++], *rp = &dt->elements[(*n_el)++];
        double i_sun = dt->inertia[st.sun], i_ring = st.ring >= 0 ? dt->inertia[st.ring] : INFINITY;
        /* sun-planet */
        sp->n_terms = 3;
        sp->dof[0] = st.sun, sp->coef[0] = st.rbs;
        sp->dof[1] = pj, sp->coef[1] = st.rbp;
        sp->dof[2] = st.carrier, sp->coef[2] = -(st.rbs + st.rbp);
        if (set_mesh(sp, nm, "sp", j, &st.sp, &st, st.zs * j / (double)st.n, p, sec, err, errlen) != 0)
            return -1;
        sp->c = isnan(st.sp.c) ? mesh_damping(st.sp.xi, st.sp.k, st.rbs, i_sun, st.rbp, st.j_p) : st.sp.c;
        /* ring-planet */
        rp->n_terms = 2;
        rp->dof[0] = pj, rp->coef[0] = -st.rbp;
        rp->dof[1] = st.carrier, rp->coef[1] = -(st.rbr - st.rbp);
        if (st.ring >= 0) {
            rp->n_terms = 3;
            rp->dof[2] = st.ring, rp->coef[2] = st.rbr;
        }
        if (set_mesh(rp, nm, "rp", j, &st.rp, &st, st.zr * j / (double)st.n + st.rp_phase, p, sec, err, errlen) != 0)
            return -1;
        rp->c = isnan(st.rp.c) ? mesh_damping(st.rp.xi, st.rp.k, st.rbr, i_ring, st.rbp, st.j_p) : st.rp.c;
        sec_of_el[*n_el - 2] = sec;
        sec_of_el[*n_el - 1] = sec;
    }
    return 0;
}
