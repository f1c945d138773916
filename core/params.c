/* params: parameter files (INI) with provenance, typed look-ups and unknown-key detection.
 * See params.h for the contract. No global mutable state, no printing. */
#define _POSIX_C_SOURCE 200809L

#include "params.h"

#include "param_catalogue.h"

#include "text.h"

#include "input_file.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#define NO_INDEX SIZE_MAX
#define MAX_INCLUDE_DEPTH 32

typedef struct {
    char *path; /* as given (top level) or resolved against the including file */
    char *dir;  /* directory prefix with trailing '/', or "" (current directory) */
    int top_level;
} pfile;

typedef struct {
    char *name;
    char *where; /* first appearance: "FILE:LINE" or "--set" */
} psection;

typedef struct {
    size_t section; /* index into sections */
    char *key;
    char *value;
    char *where;     /* "FILE:LINE" or "--set" of the definition in force */
    size_t file;     /* index into files of the definition in force; NO_INDEX for --set */
    int line;        /* its line (0 for --set) */
    int is_override; /* value comes from --set (later file loads do not replace it) */
    int used;
    int is_path;     /* a model read it as a file name (cd_params_get_path) */
    /* last definition from a file, for duplicate detection within one file */
    unsigned load_id;
    size_t def_file;
    int def_line;
} pentry;

/* one (section, key) of the look-up log (params.h) */
typedef struct {
    char *section, *key, *value, *default_value, *where;
    int found, required;
} plog;

/* an open-addressing index (FNV-1a, linear probing) of sections by name and of entries by
 * (section, key): look-ups stay O(1) however many keys a file holds */
typedef struct {
    size_t item;   /* index + 1; 0 is empty */
    uint64_t hash; /* of the item, so that probing and growing never touch the items */
} pslot;

typedef struct {
    pslot *slot;
    size_t cap; /* a power of two, or 0 */
} pindex;

struct cd_params {
    pfile *files;
    size_t n_files, cap_files;
    psection *sections;
    size_t n_sections, cap_sections;
    pentry *entries;
    size_t n_entries, cap_entries;
    pindex section_index, entry_index;
    char **tables; /* files named by a key and read by a model (cd_params_get_path), resolved */
    size_t n_tables, cap_tables;
    size_t loaded_bytes; /* of every parameter file loaded so far */
    unsigned next_load_id;
    plog *log; /* the look-up log, in first-look-up order, when logging */
    size_t n_log, cap_log;
    pindex log_index;
    int logging, log_failed;
    char *notes;     /* one line per key read under its former name (cd_params_notes) */
    size_t notes_len;
};

/* one file being loaded, for include-cycle detection */
typedef struct {
    dev_t dev;
    ino_t ino;
    int has_id;
    const char *path;
} load_frame;

typedef struct {
    load_frame stack[MAX_INCLUDE_DEPTH];
    int depth;
} load_ctx;

/* ------------------------------------------------------------------------------------------ */
/* small helpers */

static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    if (!err || errlen == 0)
        return;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

static char *dup_n(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (!d)
        return NULL;
    memcpy(d, s, n);
    d[n] = '\0';
    return d;
}

static char *dup_s(const char *s) { return dup_n(s, strlen(s)); }

static char *dup_printf(const char *fmt, ...)
{
    va_list ap;
    int n;
    char *d;
    va_start(ap, fmt);
    n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0)
        return NULL;
    d = malloc((size_t)n + 1);
    if (!d)
        return NULL;
    va_start(ap, fmt);
    vsnprintf(d, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return d;
}

/* Returns ptr grown to hold need (>= 1) elements, or NULL when out of memory (ptr stays valid). */
static void *grow(void *ptr, size_t *cap, size_t need, size_t elsize)
{
    size_t ncap;
    void *np;
    if (need <= *cap)
        return ptr;
    ncap = *cap ? *cap * 2 : 16;
    while (ncap < need)
        ncap *= 2;
    np = realloc(ptr, ncap * elsize);
    if (!np)
        return NULL;
    *cap = ncap;
    return np;
}

static int is_blank(char c) { return c == ' ' || c == '\t'; }

static char *trim(char *s)
{
    char *e;
    while (is_blank(*s))
        s++;
    e = s + strlen(s);
    while (e > s && is_blank(e[-1]))
        e--;
    *e = '\0';
    return s;
}

static int is_digit(char c) { return c >= '0' && c <= '9'; }
static int is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }


static int valid_key(const char *k)
{
    if (!*k)
        return 0;
    for (; *k; k++)
        if (!(is_alpha(*k) || is_digit(*k) || *k == '_' || *k == '.' || *k == '-'))
            return 0;
    return 1;
}

/* Why s (trimmed) is not a plain number, in text.h's shared words; a unit gets the INI's own
 * advice, where the unit goes. */
static void explain_verdict(const char *s, const cd_num_parse *r, char *why, size_t whylen)
{
    size_t n = r->prefix, used;
    cd_text_number_why(s, r, why, whylen);
    used = strlen(why);
    if (r->verdict == CD_NUM_UNIT && used < whylen)
        set_err(why + used, whylen - used, " and put the unit in the comment, e.g. 'key = %.*s ; %.20s'",
                (int)(n > 30 ? 30 : n), s, s + r->rest);
}

static void explain_not_number(const char *s, char *why, size_t whylen)
{
    cd_num_parse r = cd_text_plain_number(s);
    explain_verdict(s, &r, why, whylen);
}

/* Parses a finite double with a full-string check. 0 ok, -1 with reason in why. */
static int parse_double(const char *s, double *out, char *why, size_t whylen)
{
    cd_num_parse r = cd_text_plain_number(s);
    if (r.verdict != CD_NUM_OK) {
        explain_verdict(s, &r, why, whylen);
        return -1;
    }
    *out = r.value;
    return 0;
}

/* Parses a decimal integer that fits in int. 0 ok, -1 with reason. */
static int parse_int(const char *s, int *out, char *why, size_t whylen)
{
    size_t i = 0, len = strlen(s);
    if (len == 0) {
        set_err(why, whylen, "empty value");
        return -1;
    }
    if (s[i] == '+' || s[i] == '-')
        i++;
    if (!is_digit(s[i])) {
        explain_not_number(s, why, whylen);
        return -1;
    }
    while (is_digit(s[i]))
        i++;
    if (i != len) {
        if (cd_text_plain_number(s).verdict == CD_NUM_OK)
            set_err(why, whylen, "'%.40s' is not an integer (write whole numbers without '.' or exponent)", s);
        else
            explain_not_number(s, why, whylen);
        return -1;
    }
    if (cd_text_int(s, INT_MIN, INT_MAX, out) != 0) { /* the digits are checked: only the range is left */
        set_err(why, whylen, "integer '%.40s' is out of range (must fit in an int: %d to %d)", s,
                INT_MIN, INT_MAX);
        return -1;
    }
    return 0;
}

/* Directory prefix of path including the trailing '/', or "" when it has none. */
static char *dir_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        return dup_s("");
    return dup_n(path, (size_t)(slash - path) + 1);
}

static char *join_path(const char *dir, const char *rel)
{
    if (rel[0] == '/' || dir[0] == '\0')
        return dup_s(rel);
    return dup_printf("%s%s", dir, rel);
}

/* ------------------------------------------------------------------------------------------ */
/* the store */

cd_params *cd_params_create(void)
{
    cd_params *p = calloc(1, sizeof *p);
    return p;
}

void cd_params_destroy(cd_params *p)
{
    size_t i;
    if (!p)
        return;
    for (i = 0; i < p->n_files; i++) {
        free(p->files[i].path);
        free(p->files[i].dir);
    }
    for (i = 0; i < p->n_sections; i++) {
        free(p->sections[i].name);
        free(p->sections[i].where);
    }
    for (i = 0; i < p->n_entries; i++) {
        free(p->entries[i].key);
        free(p->entries[i].value);
        free(p->entries[i].where);
    }
    for (i = 0; i < p->n_tables; i++)
        free(p->tables[i]);
    free(p->notes);
    for (i = 0; i < p->n_log; i++) {
        free(p->log[i].section);
        free(p->log[i].key);
        free(p->log[i].value);
        free(p->log[i].default_value);
        free(p->log[i].where);
    }
    free(p->log);
    free(p->log_index.slot);
    free(p->tables);
    free(p->files);
    free(p->sections);
    free(p->entries);
    free(p->section_index.slot);
    free(p->entry_index.slot);
    free(p);
}

static uint64_t fnv_bytes(uint64_t h, const void *data, size_t n)
{
    const unsigned char *b = data;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 1099511628211ULL;
    return h;
}

#define FNV_OFFSET 14695981039346656037ULL

/* FNV's low bits cluster on keys that differ only in their last characters ("k1", "k2", ...):
 * a final mix spreads them over the table (the finaliser of MurmurHash3). */
static uint64_t mix(uint64_t h)
{
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    return h ^ (h >> 33);
}

static uint64_t section_hash(const char *name) { return mix(fnv_bytes(FNV_OFFSET, name, strlen(name))); }

static uint64_t entry_hash(size_t section, const char *key)
{
    return mix(fnv_bytes(fnv_bytes(FNV_OFFSET, &section, sizeof section), key, strlen(key)));
}

/* Puts item (an index into sections or entries) with its hash into ix, growing it to stay
 * under half full. 0, or -1 when out of memory. */
static int index_add(pindex *ix, size_t item, uint64_t hash, size_t n_items)
{
    if (2 * (n_items + 1) > ix->cap) {
        size_t cap = ix->cap ? 2 * ix->cap : 64;
        pslot *slot = calloc(cap, sizeof *slot);
        if (!slot)
            return -1;
        for (size_t i = 0; i < ix->cap; i++)
            if (ix->slot[i].item) {
                size_t h = (size_t)ix->slot[i].hash & (cap - 1);
                while (slot[h].item)
                    h = (h + 1) & (cap - 1);
                slot[h] = ix->slot[i];
            }
        free(ix->slot);
        ix->slot = slot;
        ix->cap = cap;
    }
    {
        size_t h = (size_t)hash & (ix->cap - 1);
        while (ix->slot[h].item)
            h = (h + 1) & (ix->cap - 1);
        ix->slot[h].item = item + 1;
        ix->slot[h].hash = hash;
    }
    return 0;
}

static size_t find_section(const cd_params *p, const char *name)
{
    const pindex *ix = &p->section_index;
    uint64_t hash = section_hash(name);
    if (!ix->cap)
        return NO_INDEX;
    for (size_t h = (size_t)hash & (ix->cap - 1); ix->slot[h].item; h = (h + 1) & (ix->cap - 1))
        if (ix->slot[h].hash == hash && strcmp(p->sections[ix->slot[h].item - 1].name, name) == 0)
            return ix->slot[h].item - 1;
    return NO_INDEX;
}

static pentry *find_entry_in(const cd_params *p, size_t s, const char *key)
{
    const pindex *ix = &p->entry_index;
    uint64_t hash = entry_hash(s, key);
    if (!ix->cap)
        return NULL;
    for (size_t h = (size_t)hash & (ix->cap - 1); ix->slot[h].item; h = (h + 1) & (ix->cap - 1)) {
        pentry *e = &p->entries[ix->slot[h].item - 1];
        if (ix->slot[h].hash == hash && e->section == s && strcmp(e->key, key) == 0)
            return e;
    }
    return NULL;
}

/* The entry of key. Former names are renamed as the files load (current_key). */
static pentry *find_entry(const cd_params *p, const char *section, const char *key)
{
    size_t s;
    pentry *e;
    const char *former;
    if (!section || !key)
        return NULL;
    s = find_section(p, section);
    if (s == NO_INDEX)
        return NULL;
    e = find_entry_in(p, s, key);
    /* a former name the loader could not rename: a section named by a shaft's params = (any
     * name holds its k and c); a --set of it stays in force over a file's new name */
    if ((former = cd_param_former_key(key))) {
        pentry *old = find_entry_in(p, s, former);
        if (old && (!e || (old->is_override && !e->is_override)))
            e = old;
    }
    return e;
}

static void add_note(cd_params *p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* A model's look-up: the entry, with a note when it is a former k or c (find_entry). */
static pentry *lookup(cd_params *p, const char *section, const char *key)
{
    pentry *e = find_entry(p, section, key);
    if (e && strcmp(e->key, key) != 0) {
        pentry *now = find_entry_in(p, e->section, key);
        if (now)
            now->used = 1; /* the --set of the former name replaced it */
        add_note(p, "%s: section [%s] key '%s' is now '%s': read under its former name for this release%s", e->where, section,
                 e->key, key, e->is_override ? "" : "; rename it");
    }
    return e;
}

/* Appends one line to the notes (cd_params_notes); a note that does not fit is dropped. */
static void add_note(cd_params *p, const char *fmt, ...)
{
    char line[512];
    va_list ap;
    int n;
    char *grown;
    va_start(ap, fmt);
    n = vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    if (n <= 0 || (size_t)n >= sizeof line || (p->notes && strstr(p->notes, line)))
        return;
    grown = realloc(p->notes, p->notes_len + (size_t)n + 2);
    if (!grown)
        return;
    memcpy(grown + p->notes_len, line, (size_t)n);
    grown[p->notes_len + (size_t)n] = '\n';
    grown[p->notes_len + (size_t)n + 1] = '\0';
    p->notes = grown;
    p->notes_len += (size_t)n + 1;
}

const char *cd_params_notes(const cd_params *p) { return p && p->notes ? p->notes : ""; }

/* The key a file or --set means: a former name of its section (param_catalogue.h) is the new
 * one, with a note. A section a shaft names by params = keeps its k and c (find_entry). */
static const char *current_key(cd_params *p, const char *secname, const char *key, size_t file, int line)
{
    const char *now = cd_param_renamed_key(secname, key);
    if (!now)
        return key;
    if (file == NO_INDEX)
        add_note(p, "--set: section [%s] key '%s' is now '%s': read under its former name for this release", secname, key, now);
    else
        add_note(p, "%s:%d: section [%s] key '%s' is now '%s': read under its former name for this release; rename it",
                 p->files[file].path, line, secname, key, now);
    return now;
}

static char *make_where(const cd_params *p, size_t file, int line)
{
    if (file == NO_INDEX)
        return dup_s("--set");
    return dup_printf("%s:%d", p->files[file].path, line);
}

static size_t add_file(cd_params *p, const char *path, int top_level)
{
    pfile *f, *nf = grow(p->files, &p->cap_files, p->n_files + 1, sizeof *p->files);
    if (!nf)
        return NO_INDEX;
    p->files = nf;
    f = &p->files[p->n_files];
    f->path = dup_s(path);
    f->dir = dir_of(path);
    f->top_level = top_level;
    if (!f->path || !f->dir) {
        free(f->path);
        free(f->dir);
        return NO_INDEX;
    }
    return p->n_files++;
}

static size_t get_or_add_section(cd_params *p, const char *name, size_t file, int line)
{
    size_t s = find_section(p, name);
    psection *sec, *ns;
    if (s != NO_INDEX)
        return s;
    if (p->n_sections >= CD_PARAMS_MAX_SECTIONS)
        return NO_INDEX;
    ns = grow(p->sections, &p->cap_sections, p->n_sections + 1, sizeof *p->sections);
    if (!ns)
        return NO_INDEX;
    p->sections = ns;
    sec = &p->sections[p->n_sections];
    sec->name = dup_s(name);
    sec->where = make_where(p, file, line);
    if (!sec->name || !sec->where || index_add(&p->section_index, p->n_sections, section_hash(name), p->n_sections) != 0) {
        free(sec->name);
        free(sec->where);
        return NO_INDEX;
    }
    return p->n_sections++;
}

/* Why get_or_add_section failed: the section limit, or memory. */
static void section_error(const cd_params *p, char *err, size_t errlen, const char *fname, int line, const char *name)
{
    if (p->n_sections >= CD_PARAMS_MAX_SECTIONS)
        set_err(err, errlen, "%s:%d: section [%.60s]: more than %d sections in the parameter set (limit)", fname, line, name,
                CD_PARAMS_MAX_SECTIONS);
    else
        set_err(err, errlen, "out of memory");
}

/* Defines section.key = value from file:line (file NO_INDEX: --set). */
static int set_entry(cd_params *p, size_t section, const char *key, const char *value, size_t file,
                     int line, unsigned load_id, char *err, size_t errlen)
{
    int is_override = file == NO_INDEX;
    const char *secname = p->sections[section].name;
    pentry *e;
    key = current_key(p, secname, key, file, line);
    e = find_entry_in(p, section, key);
    char *nv, *nw;

    if (e && !is_override && e->def_file != NO_INDEX && e->load_id == load_id) {
        set_err(err, errlen, "%s:%d: section [%s] key '%s': duplicate key (already defined at %s:%d)",
                p->files[file].path, line, secname, key, p->files[e->def_file].path, e->def_line);
        return -1;
    }
    if (e && !is_override && e->is_override) {
        /* a --set value stays in force over files loaded after it */
        e->load_id = load_id;
        e->def_file = file;
        e->def_line = line;
        return 0;
    }
    nv = dup_s(value);
    nw = make_where(p, file, line);
    if (!nv || !nw) {
        free(nv);
        free(nw);
        set_err(err, errlen, "out of memory");
        return -1;
    }
    if (!e && p->n_entries >= CD_PARAMS_MAX_KEYS) {
        set_err(err, errlen, "%s: section [%s] key '%s': more than %d keys in the parameter set (limit)", nw, secname, key,
                CD_PARAMS_MAX_KEYS);
        free(nv);
        free(nw);
        return -1;
    }
    if (!e) {
        pentry *ne = grow(p->entries, &p->cap_entries, p->n_entries + 1, sizeof *p->entries);
        if (!ne) {
            free(nv);
            free(nw);
            set_err(err, errlen, "out of memory");
            return -1;
        }
        p->entries = ne;
        e = &p->entries[p->n_entries];
        memset(e, 0, sizeof *e);
        e->key = dup_s(key);
        if (!e->key) {
            free(nv);
            free(nw);
            set_err(err, errlen, "out of memory");
            return -1;
        }
        e->section = section;
        e->def_file = NO_INDEX;
        e->value = NULL;
        e->where = NULL;
        if (index_add(&p->entry_index, p->n_entries, entry_hash(section, key), p->n_entries) != 0) {
            free(e->key);
            free(nv);
            free(nw);
            set_err(err, errlen, "out of memory");
            return -1;
        }
        p->n_entries++;
    } else {
        free(e->value);
        free(e->where);
    }
    e->value = nv;
    e->where = nw;
    e->file = file;
    e->line = line;
    e->is_override = is_override;
    if (!is_override) {
        e->load_id = load_id;
        e->def_file = file;
        e->def_line = line;
    }
    return 0;
}

/* ------------------------------------------------------------------------------------------ */
/* loading */

static int load_path(cd_params *p, load_ctx *ctx, const char *path, int top_level,
                     const char *from_where, char *err, size_t errlen);

/* Checks one raw line (without '\n' and a final '\r') for bytes that never belong in a text file. */
static int check_bytes(const char *s, size_t n, const char *fname, int lineno, char *err,
                       size_t errlen)
{
    size_t i = 0;
    while (i < n) {
        unsigned char c = (unsigned char)s[i];
        if (c == 0) {
            set_err(err, errlen, "%s:%d: NUL byte in column %zu (binary file?)", fname, lineno, i + 1);
            return -1;
        }
        if ((c < 0x20 && c != '\t') || c == 0x7f) {
            set_err(err, errlen, "%s:%d: control character 0x%02X in column %zu (binary file?)",
                    fname, lineno, c, i + 1);
            return -1;
        }
        if (c >= 0x80) {
            size_t k, more;
            if (c >= 0xC2 && c <= 0xDF)
                more = 1;
            else if (c >= 0xE0 && c <= 0xEF)
                more = 2;
            else if (c >= 0xF0 && c <= 0xF4)
                more = 3;
            else
                more = 0;
            for (k = 1; more && k <= more; k++)
                if (i + k >= n || ((unsigned char)s[i + k] & 0xC0) != 0x80)
                    more = 0;
            if (!more) {
                set_err(err, errlen, "%s:%d: invalid UTF-8 byte 0x%02X in column %zu (binary file?)",
                        fname, lineno, c, i + 1);
                return -1;
            }
            i += more + 1;
            continue;
        }
        i++;
    }
    return 0;
}

/* Cuts an inline comment (';' or '#' at the start or after whitespace) off a value. */
static void cut_comment(char *v)
{
    char *c;
    for (c = v; *c; c++)
        if ((*c == ';' || *c == '#') && (c == v || is_blank(c[-1]))) {
            *c = '\0';
            return;
        }
}

static int do_includes(cd_params *p, load_ctx *ctx, size_t file, int lineno, char *list,
                       char *err, size_t errlen)
{
    const char *fname = p->files[file].path;
    char where[CD_ERR_LEN];
    char *item = list;
    snprintf(where, sizeof where, "%s:%d", fname, lineno);
    for (;;) {
        char *comma = strchr(item, ',');
        char *name, *full;
        int rc;
        if (comma)
            *comma = '\0';
        name = trim(item);
        if (!*name) {
            set_err(err, errlen, "%s: key 'include': empty file name in the include list", where);
            return -1;
        }
        full = join_path(p->files[file].dir, name);
        if (!full) {
            set_err(err, errlen, "out of memory");
            return -1;
        }
        rc = load_path(p, ctx, full, 0, where, err, errlen);
        free(full);
        if (rc)
            return -1;
        fname = p->files[file].path; /* files may have been reallocated; the string has not */
        if (!comma)
            return 0;
        item = comma + 1;
    }
}

static int load_text(cd_params *p, load_ctx *ctx, size_t file, const char *text, size_t len,
                     char *err, size_t errlen)
{
    const char *s = text, *end = text + len;
    const char *fname = p->files[file].path;
    unsigned load_id = ++p->next_load_id;
    size_t section = NO_INDEX;
    int lineno = 0;
    char line[CD_PARAMS_MAX_LINE + 1];

    if (len >= 3 && (unsigned char)s[0] == 0xEF && (unsigned char)s[1] == 0xBB &&
        (unsigned char)s[2] == 0xBF)
        s += 3; /* UTF-8 byte order mark */

    while (s < end) {
        const char *nl = memchr(s, '\n', (size_t)(end - s));
        const char *le = nl ? nl : end;
        size_t n = (size_t)(le - s);
        char *t;
        lineno++;
        if (n > 0 && s[n - 1] == '\r')
            n--;
        if (n > CD_PARAMS_MAX_LINE) {
            set_err(err, errlen, "%s:%d: line is too long: %zu characters, longer than the limit of %d",
                    fname, lineno, n, CD_PARAMS_MAX_LINE);
            return -1;
        }
        if (check_bytes(s, n, fname, lineno, err, errlen))
            return -1;
        memcpy(line, s, n);
        line[n] = '\0';
        s = nl ? nl + 1 : end;

        t = trim(line);
        if (*t == '\0' || *t == ';' || *t == '#')
            continue;
        if (*t == '[') {
            char *close = strchr(t, ']');
            char *name, *rest;
            if (!close) {
                set_err(err, errlen, "%s:%d: section header '%.60s' has no closing ']'", fname,
                        lineno, t);
                return -1;
            }
            *close = '\0';
            name = trim(t + 1);
            rest = close + 1;
            while (is_blank(*rest))
                rest++;
            if (*rest && *rest != ';' && *rest != '#') {
                set_err(err, errlen, "%s:%d: unexpected text '%.40s' after section header [%s]",
                        fname, lineno, rest, name);
                return -1;
            }
            if (!*name) {
                set_err(err, errlen, "%s:%d: empty section name '[]'", fname, lineno);
                return -1;
            }
            if (strchr(name, '[')) {
                set_err(err, errlen, "%s:%d: section name '%.60s' contains '['", fname, lineno, name);
                return -1;
            }
            section = get_or_add_section(p, name, file, lineno);
            if (section == NO_INDEX) {
                section_error(p, err, errlen, fname, lineno, name);
                return -1;
            }
            continue;
        }
        {
            char *eq = strchr(t, '=');
            char *key, *value;
            const char *secname = section == NO_INDEX ? NULL : p->sections[section].name;
            if (!eq) {
                set_err(err, errlen,
                        "%s:%d: line is neither a [section] header, 'key = value', a comment nor "
                        "blank: '%.60s'",
                        fname, lineno, t);
                return -1;
            }
            *eq = '\0';
            key = trim(t);
            value = eq + 1;
            cut_comment(value);
            value = trim(value);
            if (!*key) {
                set_err(err, errlen, "%s:%d: missing key before '='", fname, lineno);
                return -1;
            }
            if (!valid_key(key)) {
                set_err(err, errlen,
                        "%s:%d: invalid key '%.60s': keys may contain only letters, digits, '_', "
                        "'.' and '-'",
                        fname, lineno, key);
                return -1;
            }
            if (!*value) {
                if (secname)
                    set_err(err, errlen, "%s:%d: section [%s] key '%s': empty value", fname, lineno,
                            secname, key);
                else
                    set_err(err, errlen, "%s:%d: key '%s': empty value", fname, lineno, key);
                return -1;
            }
            if (strcmp(key, "include") == 0) {
                if (secname) {
                    set_err(err, errlen,
                            "%s:%d: section [%s] key 'include': include is only allowed before the "
                            "first section",
                            fname, lineno, secname);
                    return -1;
                }
                if (do_includes(p, ctx, file, lineno, value, err, errlen))
                    return -1;
                fname = p->files[file].path;
                continue;
            }
            if (!secname) {
                set_err(err, errlen,
                        "%s:%d: key '%s' is outside of any section (only 'include = ...' may come "
                        "before the first [section])",
                        fname, lineno, key);
                return -1;
            }
            if (set_entry(p, section, key, value, file, lineno, load_id, err, errlen))
                return -1;
        }
    }
    return 0;
}

static int load_path(cd_params *p, load_ctx *ctx, const char *path, int top_level,
                     const char *from_where, char *err, size_t errlen)
{
    char *buf = NULL, why[CD_ERR_LEN / 2];
    size_t len = 0, file;
    struct stat st;
    int has_id, i, rc;

    if (p->n_files >= CD_PARAMS_MAX_FILES) {
        set_err(err, errlen, "%s: key 'include': more than %d files loaded into one parameter set (limit; an include loop "
                             "or bomb?)", from_where ? from_where : path, CD_PARAMS_MAX_FILES);
        return -1;
    }
    if (cd_read_input(path, CD_PARAMS_MAX_FILE, &buf, &len, why, sizeof why)) {
        if (from_where)
            set_err(err, errlen, "%s: key 'include': cannot read '%s': %s", from_where, path, why);
        else
            set_err(err, errlen, "%s: cannot read parameter file: %s", path, why);
        return -1;
    }
    if (len > CD_PARAMS_MAX_TOTAL - p->loaded_bytes) {
        set_err(err, errlen, "%s: key 'include': '%s' takes the parameter set over %d MiB in all (limit)",
                from_where ? from_where : path, path, CD_PARAMS_MAX_TOTAL >> 20);
        free(buf);
        return -1;
    }
    p->loaded_bytes += len;
    has_id = strcmp(path, "-") != 0 && stat(path, &st) == 0;
    for (i = 0; i < ctx->depth; i++) {
        const load_frame *fr = &ctx->stack[i];
        int same = (has_id && fr->has_id) ? (fr->dev == st.st_dev && fr->ino == st.st_ino)
                                          : strcmp(fr->path, path) == 0;
        if (same) {
            char chain[CD_ERR_LEN];
            size_t used = 0;
            int k;
            chain[0] = '\0';
            for (k = i; k < ctx->depth; k++) {
                int w = snprintf(chain + used, sizeof chain - used, "%s -> ", ctx->stack[k].path);
                if (w < 0 || (size_t)w >= sizeof chain - used)
                    break;
                used += (size_t)w;
            }
            set_err(err, errlen, "%s: key 'include': include cycle: %s%s",
                    from_where ? from_where : path, chain, path);
            free(buf);
            return -1;
        }
    }
    if (ctx->depth >= MAX_INCLUDE_DEPTH) {
        set_err(err, errlen, "%s: key 'include': includes nested more than %d deep",
                from_where ? from_where : path, MAX_INCLUDE_DEPTH);
        free(buf);
        return -1;
    }
    file = add_file(p, path, top_level);
    if (file == NO_INDEX) {
        set_err(err, errlen, "out of memory");
        free(buf);
        return -1;
    }
    ctx->stack[ctx->depth].has_id = has_id;
    ctx->stack[ctx->depth].dev = has_id ? st.st_dev : 0;
    ctx->stack[ctx->depth].ino = has_id ? st.st_ino : 0;
    ctx->stack[ctx->depth].path = p->files[file].path;
    ctx->depth++;
    rc = load_text(p, ctx, file, buf, len, err, errlen);
    ctx->depth--;
    free(buf);
    return rc;
}

int cd_params_load_file(cd_params *p, const char *path, char *err, size_t errlen)
{
    load_ctx ctx;
    if (!p || !path) {
        set_err(err, errlen, "cd_params_load_file: no parameter set or path");
        return -1;
    }
    ctx.depth = 0;
    return load_path(p, &ctx, path, 1, NULL, err, errlen);
}

int cd_params_load_string(cd_params *p, const char *name, const char *text, char *err,
                          size_t errlen)
{
    load_ctx ctx;
    size_t file;
    if (!p || !text) {
        set_err(err, errlen, "cd_params_load_string: no parameter set or text");
        return -1;
    }
    if (!name)
        name = "<string>";
    file = add_file(p, name, 1);
    if (file == NO_INDEX) {
        set_err(err, errlen, "out of memory");
        return -1;
    }
    ctx.depth = 1;
    ctx.stack[0].has_id = 0;
    ctx.stack[0].dev = 0;
    ctx.stack[0].ino = 0;
    ctx.stack[0].path = p->files[file].path;
    return load_text(p, &ctx, file, text, strlen(text), err, errlen);
}

int cd_params_normalise_key(const char *dotted, char *out, size_t outlen)
{
    const char *dot = strrchr(dotted, '.');
    char sec[CD_PARAMS_MAX_LINE], key[CD_PARAMS_MAX_LINE];
    char *s, *k;
    size_t ls;
    if (!dot || (ls = (size_t)(dot - dotted)) >= sizeof sec || strlen(dot + 1) >= sizeof key)
        return -1;
    memcpy(sec, dotted, ls);
    sec[ls] = '\0';
    snprintf(key, sizeof key, "%s", dot + 1);
    s = trim(sec);
    k = trim(key);
    if (cd_param_renamed_key(s, k)) /* a former name is the same key: rc of [rock] is rc_MPa */
        k = (char *)cd_param_renamed_key(s, k);
    if (!*s || !*k || (size_t)snprintf(out, outlen, "%s.%s", s, k) >= outlen)
        return -1;
    return 0;
}

int cd_params_set_override(cd_params *p, const char *assignment, char *err, size_t errlen)
{
    const char *eq, *dot, *c;
    char *sec = NULL, *key = NULL, *val = NULL;
    char *s, *k, *v;
    size_t section;
    int rc = -1;

    if (!p || !assignment) {
        set_err(err, errlen, "--set: no assignment given");
        return -1;
    }
    eq = strchr(assignment, '=');
    if (!eq) {
        set_err(err, errlen, "--set '%.200s': missing '=' (expected 'section.key=value')", assignment);
        return -1;
    }
    dot = NULL;
    for (c = assignment; c < eq; c++)
        if (*c == '.')
            dot = c;
    if (!dot) {
        set_err(err, errlen, "--set '%.200s': missing '.' between section and key (expected "
                             "'section.key=value')", assignment);
        return -1;
    }
    sec = dup_n(assignment, (size_t)(dot - assignment));
    key = dup_n(dot + 1, (size_t)(eq - dot - 1));
    val = dup_s(eq + 1);
    if (!sec || !key || !val) {
        set_err(err, errlen, "out of memory");
        goto done;
    }
    s = trim(sec);
    k = trim(key);
    v = trim(val);
    if (!*s) {
        set_err(err, errlen, "--set '%.200s': empty section name", assignment);
        goto done;
    }
    if (!*k || !valid_key(k)) {
        set_err(err, errlen, "--set '%.200s': invalid key '%.60s' (letters, digits, '_' and '-')",
                assignment, k);
        goto done;
    }
    if (!*v) {
        set_err(err, errlen, "--set '%.200s': section [%s] key '%s': empty value", assignment, s, k);
        goto done;
    }
    if (strchr(s, '[') || strchr(s, ']')) {
        set_err(err, errlen, "--set '%.200s': section name '%.60s' contains a bracket", assignment, s);
        goto done;
    }
    section = get_or_add_section(p, s, NO_INDEX, 0);
    if (section == NO_INDEX) {
        section_error(p, err, errlen, "--set", 0, s);
        goto done;
    }
    rc = set_entry(p, section, k, v, NO_INDEX, 0, 0, err, errlen);
done:
    free(sec);
    free(key);
    free(val);
    return rc;
}

/* ------------------------------------------------------------------------------------------ */
/* the look-up log (params.h) */

/* How a look-up enters the log. */
typedef enum { LOG_OPTIONAL, LOG_REQUIRED, LOG_NONE } log_mode;

static uint64_t log_hash(const char *section, const char *key)
{
    return mix(fnv_bytes(fnv_bytes(FNV_OFFSET, section, strlen(section) + 1), key, strlen(key)));
}

static size_t find_log(const cd_params *p, const char *section, const char *key)
{
    const pindex *ix = &p->log_index;
    uint64_t hash = log_hash(section, key);
    if (!ix->cap)
        return NO_INDEX;
    for (size_t h = (size_t)hash & (ix->cap - 1); ix->slot[h].item; h = (h + 1) & (ix->cap - 1)) {
        const plog *l = &p->log[ix->slot[h].item - 1];
        if (ix->slot[h].hash == hash && strcmp(l->section, section) == 0 && strcmp(l->key, key) == 0)
            return ix->slot[h].item - 1;
    }
    return NO_INDEX;
}

/* A number as its shortest text that reads back to it; whole numbers below 1e7 in full. */
static char *number_text(double v)
{
    char buf[40];
    if (v == floor(v) && fabs(v) < 1e7)
        return dup_printf("%.0f", v);
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, sizeof buf, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    return dup_s(buf);
}

/* The caller's default of a double look-up, or NULL when *out is none (params.h). */
static char *double_default(double v, unsigned flags)
{
    if (isnan(v) || ((flags & CD_PARAM_POSITIVE) && !(v > 0)) || ((flags & CD_PARAM_NONNEGATIVE) && !(v >= 0)) ||
        ((flags & CD_PARAM_UNIT_INTERVAL) && !(v >= 0 && v <= 1)))
        return NULL;
    return number_text(v);
}

/* Records a look-up of (section, key), e its entry (NULL: missing), def the caller's default
 * (handed over; NULL: none). Out of memory leaves the log incomplete, never the look-up failed. */
static void log_lookup(cd_params *p, const char *section, const char *key, const pentry *e, char *def, log_mode mode)
{
    size_t i;
    plog *l, *nl;
    if (!p->logging || mode == LOG_NONE || !section || !key) {
        free(def);
        return;
    }
    if ((i = find_log(p, section, key)) != NO_INDEX) {
        l = &p->log[i];
        l->required |= mode == LOG_REQUIRED;
        if (l->default_value || !def) {
            free(def);
            return;
        }
        l->default_value = def;
        if (!l->found && !l->value && !(l->value = dup_s(def)))
            p->log_failed = 1;
        return;
    }
    nl = grow(p->log, &p->cap_log, p->n_log + 1, sizeof *p->log);
    if (!nl) {
        free(def);
        p->log_failed = 1;
        return;
    }
    p->log = nl;
    l = &p->log[p->n_log];
    memset(l, 0, sizeof *l);
    l->section = dup_s(section);
    l->key = dup_s(key);
    l->found = e != NULL;
    l->required = mode == LOG_REQUIRED;
    l->default_value = def;
    l->value = e ? dup_s(e->value) : def ? dup_s(def) : NULL;
    l->where = dup_s(e ? e->where : "default");
    if (!l->section || !l->key || !l->where || (!l->value && (e || def)) ||
        index_add(&p->log_index, p->n_log, log_hash(section, key), p->n_log) != 0) {
        free(l->section);
        free(l->key);
        free(l->value);
        free(l->default_value);
        free(l->where);
        p->log_failed = 1;
        return;
    }
    p->n_log++;
}

void cd_params_log_lookups(cd_params *p)
{
    if (p)
        p->logging = 1;
}

size_t cd_params_n_lookups(const cd_params *p) { return p ? p->n_log : 0; }

int cd_params_lookup_at(const cd_params *p, size_t i, cd_params_lookup *out)
{
    const plog *l;
    if (!p || i >= p->n_log)
        return -1;
    l = &p->log[i];
    out->section = l->section;
    out->key = l->key;
    out->value = l->value;
    out->default_value = l->default_value;
    out->where = l->where;
    out->found = l->found;
    out->required = l->required;
    return 0;
}

int cd_params_log_complete(const cd_params *p) { return !p || !p->log_failed; }

void cd_params_log_default(cd_params *p, const char *section, const char *key, double value)
{
    size_t i;
    char *def, *val;
    if (!p || !section || !key || (i = find_log(p, section, key)) == NO_INDEX || p->log[i].found)
        return;
    def = number_text(value);
    val = def ? dup_s(def) : NULL;
    if (!def || !val) {
        free(def);
        free(val);
        p->log_failed = 1;
        return;
    }
    free(p->log[i].default_value);
    free(p->log[i].value);
    p->log[i].default_value = def;
    p->log[i].value = val;
}

/* ------------------------------------------------------------------------------------------ */
/* look-ups */

static void entry_error(const cd_params *p, const pentry *e, char *err, size_t errlen,
                        const char *msg)
{
    set_err(err, errlen, "%s: section [%s] key '%s': %s", e->where, p->sections[e->section].name,
            e->key, msg);
}

/* Message for a required entry that is absent. */
static void missing_error(const cd_params *p, const char *section, const char *key, char *err,
                          size_t errlen)
{
    size_t s = find_section(p, section);
    char files[CD_ERR_LEN / 2];
    size_t used = 0, i;
    if (s != NO_INDEX) {
        set_err(err, errlen, "%s: section [%s] key '%s': required key is missing",
                p->sections[s].where, section, key);
        return;
    }
    files[0] = '\0';
    for (i = 0; i < p->n_files; i++) {
        int w;
        if (!p->files[i].top_level)
            continue;
        w = snprintf(files + used, sizeof files - used, "%s%s", used ? ", " : "", p->files[i].path);
        if (w < 0 || (size_t)w >= sizeof files - used)
            break;
        used += (size_t)w;
    }
    set_err(err, errlen, "%s: section [%s] key '%s': required key is missing (no section [%s] in "
                         "the parameter set)",
            used ? files : "(no parameter file loaded)", section, key, section);
}

static int get_double(cd_params *p, const char *section, const char *key, unsigned flags, double *out,
                      char *err, size_t errlen, log_mode mode)
{
    pentry *e = p ? lookup(p, section, key) : NULL;
    char why[CD_ERR_LEN];
    double v;
    if (p && p->logging)
        log_lookup(p, section, key, e, mode == LOG_OPTIONAL ? double_default(*out, flags) : NULL, mode);
    if (!e)
        return 1;
    e->used = 1;
    if (parse_double(e->value, &v, why, sizeof why)) {
        entry_error(p, e, err, errlen, why);
        return -1;
    }
    if ((flags & CD_PARAM_POSITIVE) && !(v > 0)) {
        snprintf(why, sizeof why, "must be > 0 (got %s)", e->value);
        entry_error(p, e, err, errlen, why);
        return -1;
    }
    if ((flags & CD_PARAM_NONNEGATIVE) && !(v >= 0)) {
        snprintf(why, sizeof why, "must be >= 0 (got %s)", e->value);
        entry_error(p, e, err, errlen, why);
        return -1;
    }
    if ((flags & CD_PARAM_UNIT_INTERVAL) && !(v >= 0 && v <= 1)) {
        snprintf(why, sizeof why, "must be in [0, 1] (got %s)", e->value);
        entry_error(p, e, err, errlen, why);
        return -1;
    }
    *out = v;
    return 0;
}

int cd_params_get_double(cd_params *p, const char *section, const char *key, unsigned flags,
                         double *out, char *err, size_t errlen)
{
    return get_double(p, section, key, flags, out, err, errlen, LOG_OPTIONAL);
}

int cd_params_peek_double(cd_params *p, const char *section, const char *key, unsigned flags,
                          double *out, char *err, size_t errlen)
{
    return get_double(p, section, key, flags, out, err, errlen, LOG_NONE);
}

int cd_params_get_double_req(cd_params *p, const char *section, const char *key, unsigned flags,
                             double *out, char *err, size_t errlen)
{
    int rc = get_double(p, section, key, flags, out, err, errlen, LOG_REQUIRED);
    if (rc == 1) {
        if (p)
            missing_error(p, section ? section : "", key ? key : "", err, errlen);
        return -1;
    }
    return rc;
}

int cd_params_get_int(cd_params *p, const char *section, const char *key, int min, int max,
                      int *out, char *err, size_t errlen)
{
    pentry *e = p ? lookup(p, section, key) : NULL;
    char why[CD_ERR_LEN];
    int v;
    if (p && p->logging)
        log_lookup(p, section, key, e, *out >= min && *out <= max ? dup_printf("%d", *out) : NULL, LOG_OPTIONAL);
    if (!e)
        return 1;
    e->used = 1;
    if (parse_int(e->value, &v, why, sizeof why)) {
        entry_error(p, e, err, errlen, why);
        return -1;
    }
    if (v < min || v > max) {
        snprintf(why, sizeof why, "%d is out of range, must be in [%d, %d]", v, min, max);
        entry_error(p, e, err, errlen, why);
        return -1;
    }
    *out = v;
    return 0;
}

int cd_params_get_string(cd_params *p, const char *section, const char *key, const char **out,
                         char *err, size_t errlen)
{
    pentry *e = p ? lookup(p, section, key) : NULL;
    (void)err;
    (void)errlen;
    if (p && p->logging)
        log_lookup(p, section, key, e, *out ? dup_s(*out) : NULL, LOG_OPTIONAL);
    if (!e)
        return 1;
    e->used = 1;
    *out = e->value;
    return 0;
}

int cd_params_get_choice(cd_params *p, const char *section, const char *key,
                         const char *const *choices, int *index, char *err, size_t errlen)
{
    pentry *e = p ? lookup(p, section, key) : NULL;
    char why[CD_ERR_LEN];
    size_t used;
    int i;
    if (p && p->logging) {
        int n = 0;
        while (choices && choices[n])
            n++;
        log_lookup(p, section, key, e, *index >= 0 && *index < n ? dup_s(choices[*index]) : NULL, LOG_OPTIONAL);
    }
    if (!e)
        return 1;
    e->used = 1;
    for (i = 0; choices && choices[i]; i++)
        if (strcmp(choices[i], e->value) == 0) {
            *index = i;
            return 0;
        }
    used = (size_t)snprintf(why, sizeof why, "'%.60s' is not one of:", e->value);
    for (i = 0; choices && choices[i] && used < sizeof why; i++) {
        int w = snprintf(why + used, sizeof why - used, "%s %s", i ? "," : "", choices[i]);
        if (w < 0)
            break;
        used += (size_t)w;
    }
    entry_error(p, e, err, errlen, why);
    return -1;
}

/* Remembers a file a model reads through a key, for cd_params_inputs_hash. */
static int note_table(cd_params *p, const char *path, char *err, size_t errlen)
{
    char **nt;
    for (size_t i = 0; i < p->n_tables; i++)
        if (strcmp(p->tables[i], path) == 0)
            return 0;
    nt = grow(p->tables, &p->cap_tables, p->n_tables + 1, sizeof *p->tables);
    if (!nt || !(nt[p->n_tables] = dup_s(path))) {
        if (nt)
            p->tables = nt;
        set_err(err, errlen, "out of memory");
        return -1;
    }
    p->tables = nt;
    p->n_tables++;
    return 0;
}

int cd_params_get_path(cd_params *p, const char *section, const char *key, char *out,
                       size_t outlen, char *err, size_t errlen)
{
    pentry *e = p ? lookup(p, section, key) : NULL;
    const char *dir;
    int w;
    if (p && p->logging)
        log_lookup(p, section, key, e, NULL, LOG_OPTIONAL); /* a file name has no default */
    if (!e)
        return 1;
    e->used = 1;
    e->is_path = 1;
    dir = (e->is_override || e->file == NO_INDEX || e->value[0] == '/') ? "" : p->files[e->file].dir;
    w = snprintf(out, outlen, "%s%s", dir, e->value);
    if (w < 0 || (size_t)w >= outlen) {
        char why[CD_ERR_LEN];
        snprintf(why, sizeof why, "resolved path '%s%.100s' is too long (%d characters, room for %zu)",
                 dir, e->value, w, outlen ? outlen - 1 : 0);
        entry_error(p, e, err, errlen, why);
        if (outlen)
            out[0] = '\0';
        return -1;
    }
    return note_table(p, out, err, errlen);
}

int cd_params_has_section(const cd_params *p, const char *section)
{
    return p && section && find_section(p, section) != NO_INDEX;
}

size_t cd_params_sections_with_prefix(const cd_params *p, const char *prefix, const char **names,
                                      size_t max_names)
{
    size_t i, count = 0, plen;
    if (!p)
        return 0;
    if (!prefix)
        prefix = "";
    plen = strlen(prefix);
    for (i = 0; i < p->n_sections; i++) {
        if (strncmp(p->sections[i].name, prefix, plen) != 0)
            continue;
        if (names) {
            if (count >= max_names)
                break;
            names[count] = p->sections[i].name;
        }
        count++;
    }
    return count;
}

const char *cd_params_where(const cd_params *p, const char *section, const char *key)
{
    size_t s;
    const pentry *e;
    if (!p || !section)
        return "?";
    if (!key) {
        s = find_section(p, section);
        return s == NO_INDEX ? "?" : p->sections[s].where;
    }
    e = find_entry(p, section, key);
    return e ? e->where : "?";
}

void cd_params_error(const cd_params *p, const char *section, const char *key, char *err,
                     size_t errlen, const char *fmt, ...)
{
    char msg[CD_ERR_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (key) {
        /* a key that is missing is named at its section's header */
        const char *where = cd_params_where(p, section, key);
        if (strcmp(where, "?") == 0)
            where = cd_params_where(p, section, NULL);
        set_err(err, errlen, "%s: section [%s] key '%s': %s", where, section ? section : "?", key, msg);
    }
    else
        set_err(err, errlen, "%s: section [%s]: %s", cd_params_where(p, section, NULL),
                section ? section : "?", msg);
}

int cd_params_check_unused(const cd_params *p, char *err, size_t errlen)
{
    size_t i;
    if (!p)
        return 0;
    for (i = 0; i < p->n_entries; i++) {
        const pentry *e = &p->entries[i];
        if (!e->used) {
            set_err(err, errlen, "%s: unknown key '%s' in section [%s]", e->where, e->key,
                    p->sections[e->section].name);
            return -1;
        }
    }
    return 0;
}

void cd_params_mark_section_used(cd_params *p, const char *section)
{
    size_t s, i;
    if (!p || !section)
        return;
    s = find_section(p, section);
    if (s == NO_INDEX)
        return;
    for (i = 0; i < p->n_entries; i++)
        if (p->entries[i].section == s)
            p->entries[i].used = 1;
}

/* appends to buf with snprintf semantics; *total counts what would have been written */
static void dump_put(char *buf, size_t buflen, size_t *total, const char *fmt, ...)
{
    va_list ap;
    int w;
    size_t room = *total < buflen ? buflen - *total : 0;
    va_start(ap, fmt);
    w = vsnprintf(room ? buf + *total : NULL, room, fmt, ap);
    va_end(ap);
    if (w > 0)
        *total += (size_t)w;
}

/* flat: a file name a model read written as its base name (cd_params_dump_flat) */
static size_t dump_set(const cd_params *p, char *buf, size_t buflen, int flat);

size_t cd_params_dump(const cd_params *p, char *buf, size_t buflen) { return dump_set(p, buf, buflen, 0); }
size_t cd_params_dump_flat(const cd_params *p, char *buf, size_t buflen) { return dump_set(p, buf, buflen, 1); }
size_t cd_params_n_tables(const cd_params *p) { return p->n_tables; }
const char *cd_params_table(const cd_params *p, size_t i) { return i < p->n_tables ? p->tables[i] : NULL; }

static size_t dump_set(const cd_params *p, char *buf, size_t buflen, int flat)
{
    size_t total = 0, s, i, *first, *order;
    if (buf && buflen)
        buf[0] = '\0';
    if (!buf)
        buflen = 0;
    if (!p)
        return 0;
    /* the entries of each section in load order, by a counting sort (linear in the keys) */
    first = calloc(p->n_sections + 1, sizeof *first);
    order = malloc((p->n_entries ? p->n_entries : 1) * sizeof *order);
    if (!first || !order) {
        free(first);
        free(order);
        return 0;
    }
    for (i = 0; i < p->n_entries; i++)
        first[p->entries[i].section + 1]++;
    for (s = 0; s < p->n_sections; s++)
        first[s + 1] += first[s];
    for (i = 0; i < p->n_entries; i++)
        order[first[p->entries[i].section]++] = i;
    for (s = p->n_sections; s > 0; s--) /* back to each section's start */
        first[s] = first[s - 1];
    first[0] = 0;
    for (s = 0; s < p->n_sections; s++) {
        dump_put(buf, buflen, &total, "%s[%s]\n", s ? "\n" : "", p->sections[s].name);
        for (i = first[s]; i < first[s + 1]; i++) {
            const pentry *e = &p->entries[order[i]];
            const char *base = flat && e->is_path && strrchr(e->value, '/') ? strrchr(e->value, '/') + 1 : e->value;
            dump_put(buf, buflen, &total, "%s = %s ; from %s\n", e->key, base, e->where);
        }
    }
    free(first);
    free(order);
    if (buflen && total >= buflen)
        buf[buflen - 1] = '\0';
    return total;
}

uint64_t cd_params_inputs_hash(const cd_params *p)
{
    uint64_t h = FNV_OFFSET;
    size_t n = cd_params_dump(p, NULL, 0);
    char *dump = malloc(n + 1);
    if (dump) {
        cd_params_dump(p, dump, n + 1);
        h = fnv_bytes(h, dump, n);
        free(dump);
    } else {
        h = fnv_bytes(h, "?", 1); /* out of memory: a hash that matches nothing journalled */
    }
    for (size_t k = 0; k < p->n_files + p->n_tables; k++) {
        const char *path = k < p->n_files ? p->files[k].path : p->tables[k - p->n_files];
        char *buf = NULL, why[256];
        size_t len = 0;
        h = fnv_bytes(h, path, strlen(path) + 1);
        if (strcmp(path, "-") != 0 && cd_read_input(path, 256u << 20, &buf, &len, why, sizeof why) == 0) {
            h = fnv_bytes(h, buf, len);
            free(buf);
        } else {
            h = fnv_bytes(h, why, strlen(why)); /* unreadable now: its reason stands in for it */
        }
        h = fnv_bytes(h, "", 1);
    }
    return h;
}
