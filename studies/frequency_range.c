/* frequency_range: "F0,F1,N" (frequency_range.h). */
#include "frequency_range.h"

#include <math.h>
#include <stdio.h>

#include "text.h"

int cd_frequency_range_parse(const char *s, cd_frequency_range *r, char *err, size_t errlen)
{
    double v[3];
    cd_text_list_error e;
    int n = cd_text_number_list(s, ",", v, 3, &e);
    if (n < 0) {
        snprintf(err, errlen, "%s", e.why);
        return -1;
    }
    if (n != 3) {
        snprintf(err, errlen, "three numbers F0,F1,N");
        return -1;
    }
    if (!(v[0] > 0.0 && v[1] > v[0])) {
        snprintf(err, errlen, "the range needs 0 < F0 < F1 (Hz)");
        return -1;
    }
    if (v[2] != floor(v[2]) || v[2] < 2 || v[2] > 10000) {
        snprintf(err, errlen, "N is a whole number of grid points, 2..10000");
        return -1;
    }
    r->f0_Hz = v[0], r->f1_Hz = v[1], r->n = (int)v[2];
    return 0;
}

double cd_frequency_range_point(const cd_frequency_range *r, int i, int logarithmic)
{
    double x = (double)i / (r->n - 1);
    if (i == r->n - 1) /* the end exactly, not its rounding */
        return r->f1_Hz;
    return logarithmic ? r->f0_Hz * pow(r->f1_Hz / r->f0_Hz, x) : r->f0_Hz + (r->f1_Hz - r->f0_Hz) * x;
}
