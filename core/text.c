/* text: whole-field number parsing (see text.h). */
#include "text.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

int cd_text_double(const char *s, double *out)
{
    char *end;
    double v;
    if (!s)
        return -1;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end || errno == ERANGE || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

int cd_text_double_any(const char *s, double *out)
{
    char *end;
    double v;
    if (!s)
        return -1;
    v = strtod(s, &end);
    if (end == s || *end)
        return -1;
    *out = v;
    return 0;
}

int cd_text_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    if (!s)
        return -1;
    errno = 0;
    v = strtol(s, &end, 10);
    if (end == s || *end || errno == ERANGE || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

int cd_text_int(const char *s, int lo, int hi, int *out)
{
    long v;
    if (cd_text_long(s, lo, hi, &v) != 0)
        return -1;
    *out = (int)v;
    return 0;
}
