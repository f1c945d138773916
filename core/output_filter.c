/* output_filter: none | first-order | LC output filter of the inverter (see output_filter.h). */
#include "output_filter.h"

#include <math.h>
#include <stdio.h>

#include "cd_math.h"

const char *cd_filter_kind_name(cd_filter_kind k)
{
    return k == CD_FILTER_FIRST_ORDER ? "first_order" : k == CD_FILTER_LC ? "lc" : "none";
}

int cd_output_filter_load(cd_output_filter *f, cd_params *p, double pwm_hz, char *err, size_t errlen)
{
    static const char *const kinds[] = {"none", "first_order", "lc", NULL};
    static const char *const sec = "output filter";
    int kind = CD_FILTER_FIRST_ORDER;
    f->tau_s = 3e-4; /* corner 530 Hz: well below any usual carrier, 5 degrees of lag at 50 Hz */
    /* a sine filter of a 200-A drive: 1 kHz resonance, damped by r_c */
    f->l_H = 5e-4;
    f->r_l = 0.01;
    f->c_F = 50e-6;
    f->r_c = 1.0;
    if (cd_params_get_choice(p, sec, "kind", kinds, &kind, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "tau_s", CD_PARAM_POSITIVE, &f->tau_s, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "inductance_H", CD_PARAM_POSITIVE, &f->l_H, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "inductor_resistance_ohm", CD_PARAM_NONNEGATIVE, &f->r_l, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "capacitance_F", CD_PARAM_POSITIVE, &f->c_F, err, errlen) < 0 ||
        cd_params_get_double(p, sec, "damping_resistance_ohm", CD_PARAM_NONNEGATIVE, &f->r_c, err, errlen) < 0)
        return -1;
    f->kind = (cd_filter_kind)kind;
    if (f->kind == CD_FILTER_FIRST_ORDER && (f->tau_s > 0.01 || (pwm_hz > 0.0 && f->tau_s * pwm_hz < 0.05))) {
        cd_params_error(p, sec, "tau_s", err, errlen,
                        "tau_s = %g s is outside 0.05 / f_pwm .. 10 ms: it would not smooth the pulses, or it "
                        "would delay the fundamental itself", f->tau_s);
        return -1;
    }
    if (f->kind == CD_FILTER_LC) {
        double f_res = 1.0 / (CD_TWO_PI * sqrt(f->l_H * f->c_F));
        if (f_res < 200.0 || (pwm_hz > 0.0 && f_res > 0.7 * pwm_hz)) {
            cd_params_error(p, sec, "capacitance_F", err, errlen,
                            "the LC resonance is at %.4g Hz: it must lie between 200 Hz (above the fundamental) and "
                            "0.7 f_pwm (below the carrier)", f_res);
            return -1;
        }
    }
    return 0;
}

int cd_output_filter_n_states(const cd_output_filter *f, int switching)
{
    switch (f->kind) {
    case CD_FILTER_FIRST_ORDER: return switching ? 0 : 2;
    case CD_FILTER_LC: return 4;
    case CD_FILTER_NONE: break;
    }
    return 0;
}

void cd_output_filter_voltage(const cd_output_filter *f, const double *x, const double *i_s, double *u_m)
{
    if (f->kind == CD_FILTER_LC) {
        u_m[0] = x[2] + f->r_c * (x[0] - i_s[0]);
        u_m[1] = x[3] + f->r_c * (x[1] - i_s[1]);
    } else {
        u_m[0] = x[0];
        u_m[1] = x[1];
    }
}

void cd_output_filter_rhs(const cd_output_filter *f, const double *x, const double *u_inv,
                          const double *i_s, double w, double *dx, double *u_m)
{
    /* d/dt of a vector seen from a frame turning at w: x' = (stationary derivative) - w J x,
     * J x = (-x_q, x_d) */
    switch (f->kind) {
    case CD_FILTER_FIRST_ORDER:
        u_m[0] = x[0], u_m[1] = x[1];
        dx[0] = (u_inv[0] - x[0]) / f->tau_s + w * x[1];
        dx[1] = (u_inv[1] - x[1]) / f->tau_s - w * x[0];
        break;
    case CD_FILTER_LC:
        cd_output_filter_voltage(f, x, i_s, u_m);
        dx[0] = (u_inv[0] - u_m[0] - f->r_l * x[0]) / f->l_H + w * x[1];
        dx[1] = (u_inv[1] - u_m[1] - f->r_l * x[1]) / f->l_H - w * x[0];
        dx[2] = (x[0] - i_s[0]) / f->c_F + w * x[3];
        dx[3] = (x[1] - i_s[1]) / f->c_F - w * x[2];
        break;
    case CD_FILTER_NONE:
        u_m[0] = u_inv[0], u_m[1] = u_inv[1];
        break;
    }
}

void cd_output_filter_step(const cd_output_filter *f, const double *u0, const double *v, double dt, double *u)
{
    double e = exp(-dt / f->tau_s);
    u[0] = v[0] + (u0[0] - v[0]) * e;
    u[1] = v[1] + (u0[1] - v[1]) * e;
}
