/* em_static: static torque-speed characteristic of machine B's motor (see em_static.h). */
#include "em_static.h"

#include <math.h>
#include <stdio.h>

#include "cd_math.h"

int cd_em_static_load(cd_em_static *em, cd_params *p, char *err, size_t errlen)
{
    static const char *const sec = "electric motor";
    em->phases = 3;
    em->pole_pairs = 0; /* required: outside 1..24, no default */
    if (cd_params_get_int(p, sec, "phases", 1, 12, &em->phases, err, errlen) < 0 ||
        cd_params_get_int(p, sec, "pole_pairs", 1, 24, &em->pole_pairs, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "f_Hz", CD_PARAM_POSITIVE, &em->f_hz, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "u_phase_V", CD_PARAM_POSITIVE, &em->u_phase, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "r1_ohm", CD_PARAM_NONNEGATIVE, &em->r1, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "r2_ohm", CD_PARAM_POSITIVE, &em->r2, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "x1_ohm", CD_PARAM_NONNEGATIVE, &em->x1, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "x2_ohm", CD_PARAM_NONNEGATIVE, &em->x2, err, errlen) != 0 ||
        cd_params_get_double_req(p, sec, "rated_torque_Nm", CD_PARAM_POSITIVE, &em->rated_torque_Nm, err, errlen) != 0) {
        if (!err[0])
            snprintf(err, errlen, "section [electric motor]: missing pole_pairs");
        return -1;
    }
    if (em->x1 + em->x2 <= 0.0) {
        cd_params_error(p, sec, "x1_ohm", err, errlen, "x1_ohm + x2_ohm must be positive (the breakdown torque would be infinite)");
        return -1;
    }
    em->w_sync = CD_TWO_PI * em->f_hz / em->pole_pairs;
    if (em->rated_torque_Nm >= cd_em_static_breakdown(em)) {
        cd_params_error(p, sec, "rated_torque_Nm", err, errlen, "rated torque %g N m is not below the breakdown torque %.0f N m",
                        em->rated_torque_Nm, cd_em_static_breakdown(em));
        return -1;
    }
    return 0;
}

/* Me = A (R2/s) / ((R1 + R2/s)^2 + X^2) written with s in the numerator, so s = 0 is regular:
 * Me = A R2 s / ((R1 s + R2)^2 + X^2 s^2). */
double cd_em_static_torque(const cd_em_static *em, double w, double *dtorque_dw)
{
    double a = em->phases * em->pole_pairs * em->u_phase * em->u_phase / (CD_TWO_PI * em->f_hz);
    double s = 1.0 - w / em->w_sync, x = em->x1 + em->x2;
    double d = (em->r1 * s + em->r2) * (em->r1 * s + em->r2) + x * x * s * s;
    double me = a * em->r2 * s / d;
    if (dtorque_dw) {
        double dd_ds = 2.0 * (em->r1 * s + em->r2) * em->r1 + 2.0 * x * x * s;
        double dme_ds = a * em->r2 * (d - s * dd_ds) / (d * d);
        *dtorque_dw = -dme_ds / em->w_sync;
    }
    return me;
}

double cd_em_static_current(const cd_em_static *em, double w)
{
    double s = 1.0 - w / em->w_sync, x = em->x1 + em->x2;
    /* I1 = U1 / |R1 + R2/s + j X| = U1 |s| / |R1 s + R2 + j X s| */
    return em->u_phase * fabs(s) / hypot(em->r1 * s + em->r2, x * s);
}

double cd_em_static_input_power(const cd_em_static *em, double w)
{
    double i = cd_em_static_current(em, w);
    /* air-gap power Me w_sync plus the stator copper losses */
    return cd_em_static_torque(em, w, NULL) * em->w_sync + em->phases * i * i * em->r1;
}

double cd_em_static_breakdown(const cd_em_static *em)
{
    return em->phases * em->pole_pairs * em->u_phase * em->u_phase / (2.0 * CD_TWO_PI * em->f_hz * (em->x1 + em->x2));
}
