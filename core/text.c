/* text: numbers in text, lists of them, and JSON strings (see text.h). */
#include "text.h"

#include "cutdrive.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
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

void cd_text_number_why(const char *s, const cd_num_parse *r, char *why, size_t whylen)
{
    const char *t = s + r->rest;
    switch (r->verdict) {
    case CD_NUM_OK:
        if (whylen > 0)
            why[0] = '\0';
        return;
    case CD_NUM_EMPTY: snprintf(why, whylen, "empty value"); return;
    case CD_NUM_NAN_INF: snprintf(why, whylen, "'%.40s': NaN and Inf are not allowed, give a finite number", s); return;
    case CD_NUM_HEX: snprintf(why, whylen, "'%.40s': hexadecimal numbers are not accepted", s); return;
    case CD_NUM_NONE: snprintf(why, whylen, "'%.40s' is not a number", s); return;
    case CD_NUM_DECIMAL_COMMA: snprintf(why, whylen, "'%.40s': decimal comma; use '.' as the decimal separator", s); return;
    case CD_NUM_UNIT: snprintf(why, whylen, "'%.40s': units are not accepted ('%.20s'); write the bare number", s, t); return;
    case CD_NUM_TRAILING: snprintf(why, whylen, "'%.40s' is not a number (unexpected '%.20s')", s, s + r->prefix); return;
    case CD_NUM_LOCALE: snprintf(why, whylen, "'%.40s' could not be converted (non-C locale?)", s); return;
    case CD_NUM_RANGE: snprintf(why, whylen, "'%.40s' is out of the range of a double", s); return;
    }
}

static int is_separator(char c, const char *separators) { return c != '\0' && strchr(separators, c) != NULL; }
static int blanks_separate(const char *separators)
{
    return is_separator(' ', separators) || is_separator('\t', separators);
}

int cd_text_list_next(const char **s, const char *separators, char *item, size_t itemlen)
{
    const char *p = *s, *b, *e;
    int blanks = blanks_separate(separators);
    size_t len;
    if (!p)
        return 0;
    while (is_blank(*p))
        p++;
    b = p;
    while (*p && !is_separator(*p, separators) && !(blanks && is_blank(*p)))
        p++;
    for (e = p; e > b && is_blank(e[-1]);)
        e--;
    while (is_blank(*p))
        p++;
    if (!*p)
        *s = NULL; /* trailing blanks end the list; they are no separator */
    else if (is_separator(*p, separators))
        *s = p + 1;
    else
        *s = p; /* the blanks before p were the separator */
    len = (size_t)(e - b);
    if (itemlen == 0)
        return -1;
    snprintf(item, itemlen, "%.*s", (int)(len < itemlen ? len : itemlen - 1), b);
    return len < itemlen ? 1 : -1;
}

int cd_text_number_list(const char *s, const char *separators, double *v, int max, cd_text_list_error *e)
{
    cd_text_list_error ignored;
    char item[CD_TEXT_ITEM_LEN], prev[CD_TEXT_ITEM_LEN] = "", joined[2 * CD_TEXT_ITEM_LEN];
    char why[200]; /* the verdict, with room in e->why for "item N: " before it */
    int n = 0, got;
    if (!e)
        e = &ignored;
    if (!s)
        s = ""; /* no text: one empty item */
    e->item = 0;
    e->why[0] = '\0';
    while ((got = cd_text_list_next(&s, separators, item, sizeof item)) != 0) {
        const char *field = item;
        cd_num_parse r;
        e->item = n + 1;
        if (got < 0) {
            snprintf(e->why, sizeof e->why, "item %d: '%.40s...' is longer than any number (%d characters at most)", n + 1,
                     item, CD_TEXT_ITEM_LEN - 1);
            return -1;
        }
        if (!*item) {
            snprintf(e->why, sizeof e->why, "item %d is empty", n + 1);
            return -1;
        }
        r = cd_text_plain_number(item);
        if (r.verdict == CD_NUM_NONE && n > 0 && blanks_separate(separators)) {
            /* "40 MPa" split at its blank: named as the unit of the number before it */
            cd_num_parse u;
            snprintf(joined, sizeof joined, "%s %s", prev, item);
            u = cd_text_plain_number(joined);
            if (u.verdict == CD_NUM_UNIT) {
                r = u;
                field = joined;
                e->item = n;
            }
        }
        if (r.verdict != CD_NUM_OK) {
            cd_text_number_why(field, &r, why, sizeof why);
            snprintf(e->why, sizeof e->why, "item %d: %s", e->item, why);
            return -1;
        }
        /* counted after the item is read, so a bad item past max is named for what it is */
        if (n >= max) {
            e->item = max + 1;
            snprintf(e->why, sizeof e->why, "more than %d item%s", max, max == 1 ? "" : "s");
            return -1;
        }
        v[n++] = r.value;
        snprintf(prev, sizeof prev, "%s", item);
    }
    return n;
}

/* JSON strings: the quote and the backslash escaped, control characters as JSON's u00XX
 * escapes; other bytes (UTF-8 included) as they are. */
void cd_json_write_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fprintf(f, "\\%c", *s);
        else if ((unsigned char)*s < 0x20)
            fprintf(f, "\\u%04x", (unsigned)(unsigned char)*s);
        else
            fputc(*s, f);
    }
    fputc('"', f);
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
