/* shard: which cases a shard of a sweep runs, and the tag its journal carries (see shard.h). */
#include "shard.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"

/* A whole field of decimal digits (no sign, blank or exponent: "+1/3" is not a shard) */
static int digits(const char *s, size_t len, int *v)
{
    char buf[16];
    if (len == 0 || len >= sizeof buf || strspn(s, "0123456789") < len)
        return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    return cd_text_int(buf, 0, CD_SHARD_MAX, v);
}

int cd_shard_parse(const char *text, cd_shard *sh, char *why, size_t whylen)
{
    const char *slash = strchr(text, '/');
    int i, n;
    if (!slash || digits(text, (size_t)(slash - text), &i) != 0 || digits(slash + 1, strlen(slash + 1), &n) != 0) {
        snprintf(why, whylen, "'%.64s' is not I/N (shard I of N, whole numbers, 1 <= I <= N <= %d)", text, CD_SHARD_MAX);
        return -1;
    }
    if (n < 1 || i < 1 || i > n) {
        snprintf(why, whylen, "'%.64s': shard I of N needs 1 <= I <= N", text);
        return -1;
    }
    sh->index = i;
    sh->count = n;
    return 0;
}

int cd_shard_has(const cd_shard *sh, int k) { return sh->count == 0 || k % sh->count == sh->index - 1; }

int cd_shard_size(const cd_shard *sh, int n)
{
    if (sh->count == 0)
        return n;
    return n >= sh->index ? (n - sh->index) / sh->count + 1 : 0;
}

int cd_shard_case(const cd_shard *sh, int j) { return sh->count == 0 ? j : sh->index - 1 + j * sh->count; }

int cd_shard_tag_write(const cd_shard_info *info, char *buf, size_t len)
{
    int n;
    if (strpbrk(info->study, "\t\r\n") || strpbrk(info->case_path, "\t\r\n"))
        return -1;
    n = snprintf(buf, len, "shard=%d/%d\tinputs=%016llx\tstudy=%s\tcase=%s", info->shard.index, info->shard.count, info->inputs,
                 info->study, info->case_path);
    return n > 0 && (size_t)n < len ? 0 : -1;
}

/* The value of field "name=" of a tab-separated tag into out; 0, or -1 when missing or too long. */
static int field(const char *tag, const char *name, char *out, size_t len)
{
    size_t nl = strlen(name);
    for (const char *f = tag; f; f = strchr(f, '\t') ? strchr(f, '\t') + 1 : NULL)
        if (strncmp(f, name, nl) == 0 && f[nl] == '=') {
            size_t vl = strcspn(f + nl + 1, "\t");
            if (vl >= len)
                return -1;
            memcpy(out, f + nl + 1, vl);
            out[vl] = '\0';
            return 0;
        }
    return -1;
}

int cd_shard_tag_read(const char *tag, cd_shard_info *info)
{
    char spec[32], inputs[32], why[128], *end;
    memset(info, 0, sizeof *info);
    if (field(tag, "shard", spec, sizeof spec) != 0 || cd_shard_parse(spec, &info->shard, why, sizeof why) != 0 ||
        field(tag, "inputs", inputs, sizeof inputs) != 0 || field(tag, "study", info->study, sizeof info->study) != 0 ||
        field(tag, "case", info->case_path, sizeof info->case_path) != 0)
        return -1;
    info->inputs = strtoull(inputs, &end, 16);
    return strlen(inputs) == 16 && *end == '\0' ? 0 : -1;
}
