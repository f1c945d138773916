/* cd_math: constants and small functions shared by the core (C11 has no M_PI). */
#ifndef CUTDRIVE_CD_MATH_H
#define CUTDRIVE_CD_MATH_H

#define CD_PI 3.14159265358979323846
#define CD_TWO_PI 6.28318530717958647692
#define CD_DEG (CD_PI / 180.0)

/* The C1 ramp 0 -> 1 over x in [0, 1]: 3x^2 - 2x^3 (pick entries and exits, mesh-stiffness
 * hand-overs, valve openings). */
static inline double cd_smoothstep(double x) { return x <= 0.0 ? 0.0 : x >= 1.0 ? 1.0 : x * x * (3.0 - 2.0 * x); }

#endif
