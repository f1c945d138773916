/* drivetrain: a torsional network of lumped inertias joined by spring-damper elements
 * (MODELS.md A1; the same network carries machine B's stages, B1/B2).
 *
 * Every element is linear in the DOF angles: its deflection is delta = sum_k a_k phi_k and its
 * load F = k delta + c delta'. A shaft or coupling between i and j has a = (1, -1); a gear mesh
 * from a driving wheel i to a driven wheel j with speed ratio u = w_i / w_j has a = (1/u, -1)
 * (deflection measured at the driven wheel, k in N m/rad there); a "linear" element lists its
 * coefficients explicitly (e.g. planetary meshes along the line of action, k in N/m). The
 * generalised forces are Q_k -= a_k F, so J q'' + C q' + K q = Q with K = sum k a a^T.
 *
 * The network must be one rigid-body mechanism: every DOF's speed is a fixed multiple of the
 * input DOF's speed when all elements are rigid. Loading checks that (a disconnected graph, or a
 * closed loop whose ratios do not multiply to one, is an error) and records the reduction ratio
 * n_k = w_input / w_k of each DOF. The integrator then uses the input angle theta_0 and the
 * twists q_k = phi_k - theta_0 / n_k as states: spring loads depend on twists only, so their
 * accuracy does not degrade as the unwrapped angles grow.
 */
#ifndef CUTDRIVE_DRIVETRAIN_H
#define CUTDRIVE_DRIVETRAIN_H

#include <stddef.h>

#include "params.h"

#define CD_NAME_LEN 32
#define CD_DRIVETRAIN_MAX_DOF 256 /* the machines' per-DOF work arrays are sized by it */
#define CD_ELEMENT_MAX_TERMS 6

typedef enum { CD_ELEMENT_SHAFT, CD_ELEMENT_MESH, CD_ELEMENT_LINEAR } cd_element_kind;

/* Time-varying mesh stiffness of MODELS.md B2, driven by the mesh phase
 * x = frac(teeth * theta_phase_dof / 2 pi + offset):
 *   k(x) = k2 + (4/eps)(k1 - k2) x - (4/eps^2)(k1 - k2) x^2,
 *   K(x) = kv [k(x) + k(x+1)] for 0 <= x <= eps - 1 (two tooth pairs), k(x) otherwise.
 * The jumps where a pair enters or leaves are smoothed over `smoothing` of a mesh cycle (C1),
 * so the integrator can follow them; kv is set so that K's cycle mean is the element's mean k. */
typedef struct cd_tvms {
    int on;
    int phase_dof;
    double teeth, offset;
    double eps, k1, k2, kv, smoothing;
    double lin, quad; /* (4/eps)(k1 - k2) and (4/eps^2)(k1 - k2): cd_tvms_prepare */
} cd_tvms;

typedef struct cd_element {
    char name[CD_NAME_LEN];
    cd_element_kind kind;
    int n_terms;
    int dof[CD_ELEMENT_MAX_TERMS];
    double coef[CD_ELEMENT_MAX_TERMS];
    double k; /* stiffness, N m/rad (or N/m for line-of-action elements); the mean under TVMS */
    double c; /* damping, N m s/rad (or N s/m) */
    cd_tvms tvms;
    char group[CD_NAME_LEN]; /* planetary meshes: "<stage>_sp" or "<stage>_rp", else "" */
} cd_element;

typedef struct cd_drivetrain {
    int n_dof;
    char (*dof_name)[CD_NAME_LEN];
    double *inertia;        /* kg m^2 */
    double *ground_damping; /* N m s/rad: bearing and churning losses to the housing */
    double *ratio;          /* n_k = w_input / w_k (1 for the input DOF) */
    double *to_physical;    /* phi_phys = to_physical * phi_state; Q_state = to_physical * Q_phys */
    int n_elements;
    cd_element *elements;
    int input_dof;
    /* Assembled once: J^-1 K and J^-1 (C + C_ground), dense n_dof x n_dof, row-major. */
    double *k_over_j;
    double *c_over_j;
} cd_drivetrain;

/* Builds the network from sections "[inertia NAME]" (J, c_ground), "[shaft NAME]"
 * (between = A, B; k; c, or params = SECTION holding k and c), "[mesh NAME]" (from, to,
 * ratio, k, c), "[linear NAME]"
 * (terms = DOF:coef, DOF:coef...; k; c), "[planetary NAME]" (planetary.h: adds the planets'
 * DOFs and the meshes) and "[drivetrain] input = NAME".
 * DOFs are numbered in order of their [inertia] sections. 0 or -1 with a message. */
int cd_drivetrain_load(cd_drivetrain *dt, cd_params *p, char *err, size_t errlen);
/* The same network without DOF `without` and the elements that touch it (NULL: all). */
int cd_drivetrain_load_without(cd_drivetrain *dt, cd_params *p, const char *without, char *err, size_t errlen);
void cd_drivetrain_free(cd_drivetrain *dt);

/* An equivalent network with every DOF referred to the input shaft (J/n^2, plain springs),
 * as the paper writes it. Physical quantities read through to_physical stay comparable. */
int cd_drivetrain_referred(const cd_drivetrain *phys, cd_drivetrain *out, char *err, size_t errlen);

int cd_drivetrain_find_dof(const cd_drivetrain *dt, const char *name);
int cd_drivetrain_find_element(const cd_drivetrain *dt, const char *name);

/* State layout of the drivetrain block: y[k] for k < n_dof is the twist q_k of DOF k, except
 * y[input_dof] = theta_0, the absolute input angle; y[n_dof + k] is the speed of DOF k.
 * Total 2 n_dof. */
static inline int cd_drivetrain_n_states(const cd_drivetrain *dt) { return 2 * dt->n_dof; }

/* Absolute state angle and speed of DOF k from the state vector y (drivetrain block). */
double cd_drivetrain_angle(const cd_drivetrain *dt, const double *y, int k);
static inline double cd_drivetrain_speed(const cd_drivetrain *dt, const double *y, int k)
{
    return y[dt->n_dof + k];
}
/* Element deflection and load F = k delta + c delta' for state y. */
void cd_drivetrain_element_load(const cd_drivetrain *dt, const double *y, int e, double *delta,
                                double *load);
/* Time derivatives of the drivetrain block given generalised external torques q_ext[n_dof]
 * (state coordinates). */
void cd_drivetrain_rhs(const cd_drivetrain *dt, const double *y, const double *q_ext, double *ydot);
/* Adds the drivetrain block's Jacobian at state y into J (column-major, leading dimension ld),
 * with the block starting at row/column offset 0 (constant but for time-varying meshes). */
void cd_drivetrain_jacobian(const cd_drivetrain *dt, const double *y, double *jac, int ld);
/* Stiffness of element e at state y (its mesh law when time-varying). */
double cd_drivetrain_element_stiffness(const cd_drivetrain *dt, const double *y, int e);
/* Sets the law's coefficients from eps, k1 and k2 (before kv_for_mean and stiffness: the
 * right-hand side evaluates the law at every mesh, and the divisions cost more than the rest). */
void cd_tvms_prepare(cd_tvms *tv);
/* The time-varying mesh stiffness K(x) of B2 at mesh phase x (any real; periodic in 1). */
double cd_tvms_stiffness(const cd_tvms *tv, double x);
/* kv making K's mean over a mesh cycle equal k_mean (0 when no positive kv does). */
double cd_tvms_kv_for_mean(const cd_tvms *tv, double k_mean);
/* The power dissipated in element dampers and ground damping (W), as energy_flows gives it,
 * without the element states (machine B's energy integrals, at every step). */
double cd_drivetrain_damping_power(const cd_drivetrain *dt, const double *y);
/* Static twists y[k] (k != input) under the generalised torques q_ext, which must balance
 * (sum q_ext[k] / n_k = 0), with the mean mesh stiffnesses. 0, or -1 (singular, memory). */
int cd_drivetrain_static_twists(const cd_drivetrain *dt, const double *q_ext, double *y);
/* Initial state at rest: all angles and speeds zero. */
void cd_drivetrain_rest_state(const cd_drivetrain *dt, double *y);
/* Kinetic energy (J) at state y. */
double cd_drivetrain_kinetic_energy(const cd_drivetrain *dt, const double *y);
/* Deflection and deflection rate of every element at state y (arrays of n_elements). */
void cd_drivetrain_element_state(const cd_drivetrain *dt, const double *y, double *delta, double *rate);
/* From those: spring energy (J; not computed when spring_energy is NULL: under time-varying
 * mesh stiffness it costs a stiffness evaluation per mesh) and the power dissipated in element
 * dampers and ground damping (W). */
void cd_drivetrain_energy_flows(const cd_drivetrain *dt, const double *y, const double *delta,
                                const double *rate, double *spring_energy, double *damping_power);

#endif
