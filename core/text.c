/* text: whole-field number parsing (see text.h). */
#include "text.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int is_blank(char c) { return c == ' ' || c == '\t'; }
static int is_digit(char c) { return c >= '0' && c <= '9'; }
static int is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
static int lower(char c) { return (c >= 'A' && c <= 'Z') ? c - 'A' + 'a' : c; }

static int starts_with_ci(const char *s, const char *prefix)
{
    for (; *prefix; s++, prefix++)
        if (lower(*s) != *prefix)
            return 0;
    return 1;
}

/* Length of the longest prefix of s matching [+-]?(D+(.D*)?|.D+)([eE][+-]?D+)? */
static size_t number_prefix(const char *s)
{
    size_t i = 0, mant = 0, j;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (is_digit(s[i])) {
        i++;
        mant++;
    }
    if (s[i] == '.') {
        size_t frac = 0;
        j = i + 1;
        while (is_digit(s[j])) {
            j++;
            frac++;
        }
        if (mant + frac == 0)
            return 0;
        i = j;
    } else if (mant == 0) {
        return 0;
    }
    if (s[i] == 'e' || s[i] == 'E') {
        j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (is_digit(s[j])) {
            while (is_digit(s[j]))
                j++;
            i = j;
        }
    }
    return i;
}

cd_num_parse cd_text_plain_number(const char *s)
{
    cd_num_parse r = {CD_NUM_OK, 0.0, 0, 0};
    size_t len = strlen(s);
    const char *t = s, *rest;
    char *end;
    if (len == 0) {
        r.verdict = CD_NUM_EMPTY;
        return r;
    }
    if (*t == '+' || *t == '-')
        t++;
    if (starts_with_ci(t, "nan") || starts_with_ci(t, "inf")) {
        r.verdict = CD_NUM_NAN_INF;
        return r;
    }
    if (t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) {
        r.verdict = CD_NUM_HEX;
        return r;
    }
    r.prefix = number_prefix(s);
    if (r.prefix == 0) {
        r.verdict = CD_NUM_NONE;
        return r;
    }
    if (r.prefix != len) {
        rest = s + r.prefix;
        r.rest = r.prefix;
        if (rest[0] == ',' && is_digit(rest[1])) {
            r.verdict = CD_NUM_DECIMAL_COMMA;
            return r;
        }
        while (is_blank(*rest))
            rest++;
        if (is_alpha(*rest) || (unsigned char)*rest >= 0x80 || *rest == '%' || *rest == '/' || *rest == '*') {
            r.verdict = CD_NUM_UNIT;
            r.rest = (size_t)(rest - s);
        } else
            r.verdict = CD_NUM_TRAILING;
        return r;
    }
    errno = 0;
    r.value = strtod(s, &end);
    if (end != s + len)
        r.verdict = CD_NUM_LOCALE;
    else if (!isfinite(r.value))
        r.verdict = CD_NUM_RANGE;
    return r;
}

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
