/* lhs: Latin hypercubes (McKay, Beckman and Conover 1979) and the counter-based uniform numbers
 * they, and the bootstrap of sensitivity.c, draw from (sampling.h). A counter-based generator
 * has no state to share or to advance: draw (seed, stream, counter) is a hash of the three, so a
 * design is the same on any thread count and in any order of evaluation. */
#include "sampling.h"

#include <stdlib.h>

/* Stafford's "Mix13" 64-bit finaliser (the output function of SplitMix64, Steele, Lea and Flood
 * 2014): each input bit flips each output bit with probability close to 1/2. */
static uint64_t finalise(uint64_t z)
{
    static const struct { int shift; uint64_t mul; } round[] = {{30, 0xbf58476d1ce4e5b9ULL}, {27, 0x94d049bb133111ebULL}};
    for (size_t r = 0; r < sizeof round / sizeof round[0]; r++)
        z = (z ^ (z >> round[r].shift)) * round[r].mul;
    return z ^ (z >> 31);
}

double cd_counter_uniform(uint64_t seed, uint64_t stream, uint64_t counter)
{
    const uint64_t golden = 0x9e3779b97f4a7c15ULL; /* 2^64 / phi: keeps nearby keys apart */
    uint64_t h = finalise(finalise(finalise(seed + golden) ^ (stream + golden)) ^ (counter * golden));
    return ((double)(h >> 11) + 0.5) / 9007199254740992.0; /* 53 bits, never 0 or 1 */
}

int cd_lhs_points(int dim, int n, uint64_t seed, double *u)
{
    int *cell;
    if (dim < 1 || n < 1 || !(cell = malloc((size_t)n * sizeof *cell)))
        return -1;
    for (int d = 0; d < dim; d++) {
        /* stream 2d: the permutation's draws; stream 2d + 1: the places inside the cells */
        for (int i = 0; i < n; i++)
            cell[i] = i;
        for (int i = n - 1; i > 0; i--) { /* Fisher-Yates: cell i swaps with a uniform j <= i */
            int j = (int)(cd_counter_uniform(seed, 2u * (uint64_t)d, (uint64_t)i) * (i + 1)), t;
            if (j > i)
                j = i; /* (a uniform below 1 cannot round up to i + 1, but cheap to be sure) */
            t = cell[i], cell[i] = cell[j], cell[j] = t;
        }
        for (int i = 0; i < n; i++) {
            double v = (cell[i] + cd_counter_uniform(seed, 2u * (uint64_t)d + 1u, (uint64_t)i)) / n;
            /* the top cell's sum can round to n: keep inside (0, 1), where every inverse CDF is finite */
            u[(size_t)i * (size_t)dim + (size_t)d] = v < 1.0 ? v : 1.0 - 0x1p-53;
        }
    }
    free(cell);
    return 0;
}
