/* planetary: planetary gear stages in the drivetrain description (MODELS.md B2), lumped
 * torsional, one DOF per planet.
 *
 * A section [planetary NAME] names the sun, carrier and (optionally) ring DOFs, which the data
 * file defines as [inertia ...] sections; the ring is fixed when absent. The stage adds one
 * DOF per planet (NAME_p1 ... NAME_pN, absolute planet angles) and two meshes per planet,
 * measured along the line of action (base radii r_b = r cos alpha, r = module z / 2):
 *   sun-planet   NAME_sp<j>:  delta = r_bs th_s + r_bp th_p - (r_bs + r_bp) th_c
 *   ring-planet  NAME_rp<j>:  delta = r_br th_r - r_bp th_p - (r_br - r_bp) th_c
 * (zero under rigid motion; with the ring fixed the stage ratio is 1 + z_r / z_s), forces
 * F = k delta + c delta' with k the mesh's mean stiffness or its time-varying law (drivetrain.h,
 * phase x = z_r (th_c - th_r) / 2 pi plus the planet's offset), and damping from B2:
 *   c = 2 xi sqrt(k m_e),  m_e = I1 I2 / (r1^2 I2 + r2^2 I1)   (I1 -> infinity for a fixed ring;
 *   MODELS.md's printed form is not a mass, see planetary.c).
 * The planets' orbital inertia n m_p r_c^2 is added to the carrier.
 *
 * Keys: sun, carrier, ring; planets; z_sun, z_planet, z_ring; module_mm; pressure_angle_deg (20);
 * planet_J, planet_mass_kg; sp_k, rp_k (mean, N/m); sp_eps, sp_k1, sp_k2, rp_eps, rp_k1, rp_k2
 * (the time-varying law); sp_damping_ratio, rp_damping_ratio (0.1) or sp_c, rp_c (N s/m, used
 * as given); stiffness = mean | tvms, per mesh kind sp_stiffness, rp_stiffness
 * (default: [mesh] model, itself tvms by default); tvms_smoothing (0.02 of a mesh cycle);
 * rp_phase (offset of the ring meshes against the sun meshes, cycles, 0).
 */
#ifndef CUTDRIVE_PLANETARY_H
#define CUTDRIVE_PLANETARY_H

#include <stddef.h>

#include "drivetrain.h"
#include "params.h"

#define CD_PLANETARY_MAX_PLANETS 8

/* Number of planets of a [planetary NAME] section (1..8), for sizing the network. */
int cd_planetary_count(cd_params *p, const char *sec, int *n_planets, char *err, size_t errlen);
/* Adds the stage's planet DOFs starting at index *n_dof (incremented). */
int cd_planetary_add_dofs(cd_drivetrain *dt, cd_params *p, const char *sec, int *n_dof, char *err, size_t errlen);
/* Adds the stage's meshes starting at element index *n_el (incremented); the sun, carrier and
 * ring DOFs must exist. sec_of_el[] receives the section of each new element. */
int cd_planetary_add_meshes(cd_drivetrain *dt, cd_params *p, const char *sec, int *n_el,
                            const char **sec_of_el, char *err, size_t errlen);

#endif
