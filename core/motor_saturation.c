/* motor_saturation: the leakage and main-flux saturation laws (MODELS.md A2; see
 * motor_saturation.h for the laws and their sources). */
#include "motor_saturation.h"

#include <math.h>

#define TWO_OVER_PI 0.63661977236758134307553505349006

/* The clipped flux's fundamental over the unclipped one, N(x), and x N(x). */
static double clip_ratio(double x)
{
    double r;
    if (x <= 1.0)
        return 1.0;
    r = 1.0 / x;
    return TWO_OVER_PI * (asin(r) + r * sqrt(1.0 - r * r));
}

double cd_sat_leak_ratio(double k, double x)
{
    return (1.0 - k) + k * clip_ratio(x);
}

double cd_sat_leak_slope(double k, double x)
{
    double r;
    if (x <= 1.0)
        return 1.0;
    /* d(x N(x))/dx = (2/pi) (asin(1/x) - (1/x) sqrt(1 - 1/x^2)): falls from 1 at the knee to 0 */
    r = 1.0 / x;
    return (1.0 - k) + k * TWO_OVER_PI * (asin(r) - r * sqrt(1.0 - r * r));
}

double cd_sat_leak_coenergy(double k, double x)
{
    double sat;
    if (x <= 1.0)
        return 0.5 * x * x;
    /* int_1^x x' N(x') dx' + 1/2 = (2/pi) [x^2/2 asin(1/x) + 3/2 sqrt(x^2 - 1) - acos(1/x)] */
    sat = TWO_OVER_PI * (0.5 * x * x * asin(1.0 / x) + 1.5 * sqrt(x * x - 1.0) - acos(1.0 / x));
    return (1.0 - k) * 0.5 * x * x + k * sat;
}

double cd_sat_leak_current(double k, double y)
{
    double x;
    int it;
    if (y <= 1.0 || !(k > 0.0))
        return y; /* below the knee (flux y <= 1 <=> current x <= 1), or linear */
    /* x N(x) is concave and rising above the knee: Newton from the left of the root (the knee)
     * climbs to it monotonically. Start from the flux-limit asymptote when it lies further right. */
    x = 1.0;
    for (it = 0; it < 60; it++) {
        double f = x * cd_sat_leak_ratio(k, x) - y, d = cd_sat_leak_slope(k, x), step = f / d;
        x -= step;
        if (fabs(step) <= 1e-15 * x)
            break;
    }
    return x;
}

double cd_sat_main_ratio(double c, double y)
{
    if (y <= 1.0 || !(c > 0.0))
        return 1.0;
    return 1.0 / (1.0 + c * (y - 1.0) * (y - 1.0));
}

double cd_sat_main_slope(double c, double y)
{
    /* d/dy [y (1 + c (y - 1)^2)] */
    if (y <= 1.0 || !(c > 0.0))
        return 1.0;
    return 1.0 + c * (y - 1.0) * (3.0 * y - 1.0);
}

double cd_sat_main_energy(double c, double y)
{
    double e;
    if (y <= 1.0 || !(c > 0.0))
        return 0.5 * y * y;
    /* int_0^y y' (1 + c (y' - 1)^2_+) dy' = y^2/2 + c int_1^y y' (y' - 1)^2 dy',
     * int_1^y (u + 1) u^2 du with u = y' - 1: u^4/4 + u^3/3 */
    e = y - 1.0;
    return 0.5 * y * y + c * (0.25 * e * e * e * e + e * e * e / 3.0);
}
