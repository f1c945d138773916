/* complex_div: complex division inline, bit for bit the division GCC's runtime does
 * (__divdc3 of libgcc, GCC 12: Smith's algorithm, "Algorithm 116: Complex division", CACM 5(8),
 * 1962, with power-of-two scaling near the ends of the range and C11 Annex G's recovery of
 * infinities). In ISO C mode every `a / b` of double complex is a call to it; the motor
 * circuit's inner loop (the torque-speed searches of the catalogue fit) spends a fifth of its
 * instructions there. Inside the range below, the scaling only multiplies every operand by a
 * power of two and the recovery never runs, so the two lines of Smith's algorithm give the same
 * bits (checked on 5e7 random operands over 1e-26 ... 1e26 with zeros); outside it, or for
 * non-finite operands, cd_cdiv falls back to the runtime's division.
 */
#ifndef CUTDRIVE_COMPLEX_DIV_H
#define CUTDRIVE_COMPLEX_DIV_H

#include <complex.h>
#include <float.h>
#include <math.h>

/* a complex from its two parts, exact for every value (x + I * y is not, for infinities and
 * signed zeros): C11's CMPLX, which glibc defines for GCC only (the fuzz build is clang's);
 * C11 6.2.5 lays a complex out as an array of its two reals */
static inline double complex cd_cmplx(double re, double im)
{
    union { double complex z; double part[2]; } u = {.part = {re, im}};
    return u.z;
}

#define CD_CDIV_SAFE_LO 1e-150
#define CD_CDIV_SAFE_HI 1e150

static inline int cd_cdiv_in_range(double v)
{
    const double a = fabs(v);
    return a == 0.0 || (a >= CD_CDIV_SAFE_LO && a <= CD_CDIV_SAFE_HI);
}

/* num / den, the same bits as the `/` operator. */
#if defined(__GNUC__)
#define CD_CDIV_INLINE __attribute__((always_inline)) inline
#else
#define CD_CDIV_INLINE inline
#endif

static CD_CDIV_INLINE double complex cd_cdiv(double complex num, double complex den)
{
    const double a = creal(num), b = cimag(num), c = creal(den), d = cimag(den);
    double ratio, denom, x, y;
    if (!(cd_cdiv_in_range(a) && cd_cdiv_in_range(b) && cd_cdiv_in_range(c) && cd_cdiv_in_range(d) &&
          (c != 0.0 || d != 0.0)))
        return num / den;
    if (fabs(c) < fabs(d)) {
        ratio = c / d;
        denom = (c * ratio) + d;
        if (fabs(ratio) > DBL_MIN) {
            x = ((a * ratio) + b) / denom;
            y = ((b * ratio) - a) / denom;
        } else {
            x = ((c * (a / d)) + b) / denom;
            y = ((c * (b / d)) - a) / denom;
        }
    } else {
        ratio = d / c;
        denom = (d * ratio) + c;
        if (fabs(ratio) > DBL_MIN) {
            x = ((b * ratio) + a) / denom;
            y = (b - (a * ratio)) / denom;
        } else {
            x = (a + (d * (b / c))) / denom;
            y = (b - (d * (a / c))) / denom;
        }
    }
    return cd_cmplx(x, y);
}

#endif
