/* sobol: points of the Sobol' sequence (sampling.h).
 *
 * Sobol' (1967); the direction numbers of dimensions 2..32 are the first rows of Joe and Kuo's
 * new-joe-kuo-6.21201 (S. Joe, F. Y. Kuo, "Constructing Sobol sequences with better
 * two-dimensional projections", SIAM J. Sci. Comput. 30, 2008, 2635-2654): the degree s of the
 * primitive polynomial, its inner coefficients a, and the initial m_1..m_s. Dimension 1 has
 * m_k = 1 for every k (the van der Corput sequence). The points come in Gray-code order
 * (Antonov and Saleev 1979), as Joe and Kuo's own sobol.cc gives them: point i is the XOR of the
 * direction numbers V_k over the bits k of gray(i) = i ^ (i >> 1). 32 bits: indices below 2^32.
 */
#include "sampling.h"

static const struct {
    unsigned s, a, m[7];
} joe_kuo[CD_SOBOL_MAX_DIM - 1] = {
    {1, 0, {1}},                           /* d = 2 */
    {2, 1, {1, 3}},                        /* 3 */
    {3, 1, {1, 3, 1}},                     /* 4 */
    {3, 2, {1, 1, 1}},                     /* 5 */
    {4, 1, {1, 1, 3, 3}},                  /* 6 */
    {4, 4, {1, 3, 5, 13}},                 /* 7 */
    {5, 2, {1, 1, 5, 5, 17}},              /* 8 */
    {5, 4, {1, 1, 5, 5, 5}},               /* 9 */
    {5, 7, {1, 1, 7, 11, 19}},             /* 10 */
    {5, 11, {1, 1, 5, 1, 1}},              /* 11 */
    {5, 13, {1, 1, 1, 3, 11}},             /* 12 */
    {5, 14, {1, 3, 5, 5, 31}},             /* 13 */
    {6, 1, {1, 3, 3, 9, 7, 49}},           /* 14 */
    {6, 13, {1, 1, 1, 15, 21, 21}},        /* 15 */
    {6, 16, {1, 3, 1, 13, 27, 49}},        /* 16 */
    {6, 19, {1, 1, 1, 15, 7, 5}},          /* 17 */
    {6, 22, {1, 3, 1, 15, 13, 25}},        /* 18 */
    {6, 25, {1, 1, 5, 5, 19, 61}},         /* 19 */
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},    /* 20 */
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},     /* 21 */
    {7, 7, {1, 1, 3, 13, 7, 35, 63}},      /* 22 */
    {7, 8, {1, 3, 5, 9, 1, 25, 53}},       /* 23 */
    {7, 14, {1, 3, 1, 13, 9, 35, 107}},    /* 24 */
    {7, 19, {1, 3, 1, 5, 27, 61, 31}},     /* 25 */
    {7, 21, {1, 1, 5, 11, 19, 41, 61}},    /* 26 */
    {7, 28, {1, 3, 5, 3, 3, 13, 69}},      /* 27 */
    {7, 31, {1, 1, 7, 13, 1, 19, 1}},      /* 28 */
    {7, 32, {1, 3, 7, 5, 13, 19, 59}},     /* 29 */
    {7, 37, {1, 1, 3, 9, 25, 29, 41}},     /* 30 */
    {7, 41, {1, 3, 5, 13, 23, 1, 55}},     /* 31 */
    {7, 42, {1, 3, 7, 3, 13, 59, 17}},     /* 32 */
};

#define BITS 32

/* V_1..V_32 of dimension d (0-based), as 32-bit fractions: V_k = m_k 2^(32 - k), and beyond the
 * polynomial's degree the recurrence of Bratley and Fox (1988), Algorithm 659:
 * V_k = V_(k-s) ^ (V_(k-s) >> s) ^ sum_l a_l V_(k-l), a_l the polynomial's inner coefficients. */
static void directions(int d, uint32_t v[BITS + 1])
{
    unsigned s, a;
    if (d == 0) {
        for (int k = 1; k <= BITS; k++)
            v[k] = (uint32_t)1 << (BITS - k);
        return;
    }
    s = joe_kuo[d - 1].s;
    a = joe_kuo[d - 1].a;
    for (unsigned k = 1; k <= BITS; k++) {
        if (k <= s) {
            v[k] = (uint32_t)joe_kuo[d - 1].m[k - 1] << (BITS - k);
            continue;
        }
        v[k] = v[k - s] ^ (v[k - s] >> s);
        for (unsigned l = 1; l < s; l++)
            if ((a >> (s - 1 - l)) & 1u)
                v[k] ^= v[k - l];
    }
}

int cd_sobol_points(int dim, uint32_t first, uint32_t n, double *u)
{
    uint32_t v[CD_SOBOL_MAX_DIM][BITS + 1], x[CD_SOBOL_MAX_DIM], gray;
    if (dim < 1 || dim > CD_SOBOL_MAX_DIM || (n > 0 && first > UINT32_MAX - (n - 1)))
        return -1;
    gray = first ^ (first >> 1);
    for (int d = 0; d < dim; d++) {
        directions(d, v[d]);
        x[d] = 0;
        for (int k = 1; k <= BITS; k++)
            if ((gray >> (k - 1)) & 1u)
                x[d] ^= v[d][k];
    }
    for (uint32_t i = 0; i < n; i++) {
        uint32_t index = first + i;
        if (i > 0) { /* gray(index) differs from gray(index - 1) in the lowest zero bit of index - 1 */
            int c = 1;
            for (uint32_t rest = index - 1; rest & 1u; rest >>= 1)
                c++;
            for (int d = 0; d < dim; d++)
                x[d] ^= v[d][c];
        }
        for (int d = 0; d < dim; d++)
            u[(size_t)i * (size_t)dim + (size_t)d] = (double)x[d] / 4294967296.0;
    }
    return 0;
}
