/* test_svpwm: the space-vector modulator (core/svpwm.c) against its definition: sectors,
 * dwell times, volt-second balance, one leg per transition, phase voltages. */
#include <math.h>
#include <stdlib.h>

#include "cd_math.h"
#include "svpwm.h"
#include "testkit.h"

static void test_sectors(void)
{
    for (int s = 1; s <= 6; s++) {
        double mid = (s - 0.5) * CD_PI / 3.0;
        TK_CHECK(cd_svpwm_sector(mid) == s, "angle %.3f rad is in sector %d (got %d)", mid, s, cd_svpwm_sector(mid));
        TK_CHECK(cd_svpwm_sector(mid + 4.0 * CD_TWO_PI) == s, "sector of an unwrapped angle");
        TK_CHECK(cd_svpwm_sector(mid - 3.0 * CD_TWO_PI) == s, "sector of a negative angle");
    }
}

static void test_vectors(void)
{
    double udc = 700.0;
    for (int s = 0; s < 8; s++) {
        double va, vb, vc, a, b, len;
        cd_svpwm_phase_voltages(s, udc, &va, &vb, &vc);
        cd_svpwm_vector(s, udc, &a, &b);
        len = hypot(a, b);
        TK_CHECK(fabs(va + vb + vc) < 1e-9, "state %d: phase voltages of an isolated star sum to 0", s);
        if (s == 0 || s == 7)
            TK_CHECK(len < 1e-9, "state %d is a zero vector", s);
        else {
            /* V1..V6 at 0, 60, ..., 300 degrees, length 2/3 Udc */
            static const int order[8] = {0, 5, 3, 4, 1, 6, 2, 0}; /* leg pattern -> vector number */
            double expect = (order[s] - 1) * CD_PI / 3.0, ang = atan2(b, a);
            TK_CLOSE(len, 2.0 / 3.0 * udc, 1e-12, 0, "active vector length 2/3 Udc");
            TK_CHECK(fabs(remainder(ang - expect, CD_TWO_PI)) < 1e-9, "state %d points at V%d", s, order[s]);
        }
    }
}

/* Over one period the applied vectors average to the reference, each transition switches one
 * leg, and the sequence is symmetric and starts and ends on V0. */
static void test_periods(void)
{
    double udc = 710.0, tm = 1.0 / 2500.0;
    int bad_mean = 0, bad_leg = 0, bad_sum = 0, checked = 0;
    srand(7);
    for (int k = 0; k < 2000; k++) {
        double u = (udc / sqrt(3.0)) * (double)rand() / RAND_MAX, th = 20.0 * (double)rand() / RAND_MAX - 10.0;
        double ma = 0.0, mb = 0.0, total = 0.0;
        cd_svpwm_period p;
        if (cd_svpwm_plan(u, th, udc, tm, 0.0, &p) != 0) {
            bad_mean++;
            continue;
        }
        for (int i = 0; i < p.n_segments; i++) {
            double a, b;
            cd_svpwm_vector(p.state[i], udc, &a, &b);
            ma += a * p.duration[i] / tm;
            mb += b * p.duration[i] / tm;
            total += p.duration[i];
            if (i > 0) {
                int diff = p.state[i] ^ p.state[i - 1];
                if (diff != 1 && diff != 2 && diff != 4)
                    bad_leg++;
            }
        }
        if (fabs(total - tm) > 1e-15)
            bad_sum++;
        if (hypot(ma - u * cos(th), mb - u * sin(th)) > 1e-9 * udc)
            bad_mean++;
        checked++;
    }
    TK_CHECK(checked == 2000 && bad_mean == 0, "volt-second balance: the period's mean vector is the reference (%d of %d off)", bad_mean, checked);
    TK_CHECK(bad_leg == 0, "each transition switches exactly one leg (%d violations)", bad_leg);
    TK_CHECK(bad_sum == 0, "segments fill the period (%d periods off)", bad_sum);
    {
        cd_svpwm_period p;
        double th = 0.3; /* sector 1 */
        cd_svpwm_plan(300.0, th, udc, tm, 0.0, &p);
        TK_CHECK(p.sector == 1 && p.n_segments == 7 && p.state[0] == 0 && p.state[3] == 7 && p.state[6] == 0,
                 "symmetric sequence V0 V1 V2 V7 V2 V1 V0 in sector 1");
        TK_CLOSE(p.t1, sqrt(3.0) * tm * 300.0 / udc * sin(CD_PI / 3.0 - th), 1e-12, 0, "T1 = sqrt3 Tm U/Udc sin(60 deg - a)");
        TK_CLOSE(p.t2, sqrt(3.0) * tm * 300.0 / udc * sin(th), 1e-12, 0, "T2 = sqrt3 Tm U/Udc sin(a)");
        TK_CLOSE(p.duration[1], p.duration[5], 1e-12, 0, "the sequence is symmetric");
    }
}

static void test_limits(void)
{
    cd_svpwm_period p;
    double udc = 700.0, tm = 4e-4;
    TK_CHECK(cd_svpwm_plan(udc / sqrt(3.0) * 1.01, 0.2, udc, tm, 0.0, &p) == -1, "beyond the linear range is refused");
    TK_CHECK(cd_svpwm_plan(udc / sqrt(3.0), CD_PI / 6.0, udc, tm, 0.0, &p) == 0 && p.t0 < 1e-12 * tm,
             "on the hexagon's inscribed circle, mid-sector, the zero vectors vanish");
    /* at a sector boundary V2's dwell is zero: dropped, and the period still adds up */
    TK_CHECK(cd_svpwm_plan(200.0, 0.0, udc, tm, 1e-6, &p) == 0 && p.n_segments == 5, "a zero-length pulse is dropped (%d segments)", p.n_segments);
    {
        double total = 0.0;
        for (int i = 0; i < p.n_segments; i++)
            total += p.duration[i];
        TK_CLOSE(total, tm, 1e-12, 0, "period length kept when pulses are dropped");
    }
    {
        int rc = cd_svpwm_plan(0.0, 1.0, udc, tm, 1e-6, &p);
        TK_CHECK(rc == 0 && p.n_segments == 3 && p.state[0] == 0 && p.state[1] == 7 && p.state[2] == 0,
                 "zero reference: only the zero vectors, V0 V7 V0 (%d segments)", p.n_segments);
    }
}

int main(void)
{
    test_sectors();
    test_vectors();
    test_periods();
    test_limits();
    return tk_finish();
}
