/* frequency_range: a range of frequencies on the command line, "F0,F1,N" (cutdrive modes
 * --campbell over f_ref, --frf over the response frequency). */
#ifndef CUTDRIVE_FREQUENCY_RANGE_H
#define CUTDRIVE_FREQUENCY_RANGE_H

#include <stddef.h>

typedef struct cd_frequency_range {
    double f0_Hz, f1_Hz;
    int n; /* grid points, both ends included */
} cd_frequency_range;

/* "F0,F1,N" with 0 < F0 < F1 and 2 <= N <= 10000. 0, or -1 with the reason in err. */
int cd_frequency_range_parse(const char *s, cd_frequency_range *r, char *err, size_t errlen);
/* Grid point i of n: evenly spaced, or (logarithmic) evenly spaced in log f. */
double cd_frequency_range_point(const cd_frequency_range *r, int i, int logarithmic);

#endif
