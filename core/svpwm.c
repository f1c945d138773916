/* svpwm: two-level space-vector modulation (see svpwm.h). */
#include "svpwm.h"

#include <math.h>

#include "cd_math.h"

/* leg patterns of the active vectors V1..V6 */
static const int active_state[7] = {0, 4, 6, 2, 3, 1, 5};

int cd_svpwm_sector(double theta)
{
    double a = fmod(theta, CD_TWO_PI);
    int s;
    if (a < 0.0)
        a += CD_TWO_PI;
    s = (int)floor(a / (CD_PI / 3.0));
    return (s > 5 ? 5 : s) + 1;
}

void cd_svpwm_phase_voltages(int s, double udc, double *va, double *vb, double *vc)
{
    double sa = (s >> 2) & 1, sb = (s >> 1) & 1, sc = s & 1, mean = (sa + sb + sc) / 3.0;
    *va = udc * (sa - mean);
    *vb = udc * (sb - mean);
    *vc = udc * (sc - mean);
}

void cd_svpwm_vector(int s, double udc, double *v_alpha, double *v_beta)
{
    double va, vb, vc;
    cd_svpwm_phase_voltages(s, udc, &va, &vb, &vc);
    *v_alpha = 2.0 / 3.0 * (va - 0.5 * vb - 0.5 * vc);
    *v_beta = (vb - vc) / sqrt(3.0);
}

int cd_svpwm_plan(double u, double theta, double udc, double tm, double min_segment_s,
                  cd_svpwm_period *out)
{
    int s = cd_svpwm_sector(theta), va, vb, n = 0;
    double a = fmod(theta, CD_TWO_PI), m = sqrt(3.0) * u / udc, carry = 0.0;
    double dur[CD_SVPWM_MAX_SEGMENTS];
    int st[CD_SVPWM_MAX_SEGMENTS];
    if (!(u >= 0.0) || m > 1.0 + 1e-12)
        return -1;
    if (a < 0.0)
        a += CD_TWO_PI;
    a -= (s - 1) * CD_PI / 3.0;
    if (a < 0.0)
        a = 0.0;
    out->sector = s;
    out->t1 = tm * m * sin(CD_PI / 3.0 - a);
    out->t2 = tm * m * sin(a);
    out->t0 = fmax(0.0, tm - out->t1 - out->t2);
    /* one leg switches per transition: V_s first in odd sectors, V_(s+1) first in even */
    va = active_state[s];
    vb = active_state[s % 6 + 1];
    {
        double ta = out->t1, tb = out->t2;
        if (s % 2 == 0) {
            int tmp = va;
            double tt = ta;
            va = vb, vb = tmp;
            ta = tb, tb = tt;
        }
        st[0] = 0, dur[0] = out->t0 / 4.0;
        st[1] = va, dur[1] = ta / 2.0;
        st[2] = vb, dur[2] = tb / 2.0;
        st[3] = 7, dur[3] = out->t0 / 2.0;
        st[4] = vb, dur[4] = tb / 2.0;
        st[5] = va, dur[5] = ta / 2.0;
        st[6] = 0, dur[6] = tm - (dur[0] + dur[1] + dur[2] + dur[3] + dur[4] + dur[5]);
    }
    /* drop segments below min_segment_s; their time goes to the next kept segment (or the
     * last kept one), so the period keeps its length */
    for (int k = 0; k < CD_SVPWM_MAX_SEGMENTS; k++) {
        double d = dur[k] + carry;
        if (dur[k] < min_segment_s || d <= 0.0) {
            carry = d > 0.0 ? d : 0.0;
            continue;
        }
        carry = 0.0;
        if (n > 0 && out->state[n - 1] == st[k]) {
            out->duration[n - 1] += d; /* same state after a dropped one: one segment */
            continue;
        }
        out->state[n] = st[k];
        out->duration[n] = d;
        n++;
    }
    if (n == 0) {
        out->state[0] = 0;
        out->duration[0] = tm;
        n = 1;
    } else if (carry > 0.0)
        out->duration[n - 1] += carry;
    out->n_segments = n;
    return 0;
}
