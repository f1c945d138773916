/* params: parameter files (INI) with provenance, typed look-ups and unknown-key detection.
 *
 * A parameter set is the union of one or more INI files plus command-line overrides.
 * Every entry remembers the file and line it came from, so any error names them.
 * Every look-up marks the entry as used; after a model is built, cd_params_check_unused()
 * reports the first entry nobody asked for (a typo, or a key of a section that does not exist).
 *
 * File syntax:
 *   ; comment  or  # comment          (whole line; also inline after whitespace: "x = 1  ; m")
 *   [section name]                    section names may contain spaces ("element MK")
 *   key = value                       keys: [A-Za-z0-9_.-]+ ; value: the rest, trimmed
 *   include = other.ini, more.ini     only before the first section: those files are loaded
 *                                     first (paths relative to the including file), then this
 *                                     file's entries override theirs
 * Parameter files are regular files ('-' is standard input): a FIFO or a device is refused.
 * Within one file a key may appear once per section (a duplicate is an error naming both lines);
 * a later file overrides an earlier file's entry. Lines longer than CD_PARAMS_MAX_LINE are errors.
 * Numbers are plain decimals (text.h's rule, strtod in the C locale over the whole value):
 * "5 kW", "1,5", "0x10", "nan", "inf" and empty values are errors.
 *
 * All functions returning int: 0 on success, -1 on error with a message in err
 * (format "FILE:LINE: section [S] key 'K': what is wrong"), never printing anything.
 */
#ifndef CUTDRIVE_PARAMS_H
#define CUTDRIVE_PARAMS_H

#include <stddef.h>
#include <stdint.h>

#define CD_PARAMS_MAX_LINE 4096
#define CD_ERR_LEN 512
/* Limits of one parameter set, each an input error naming the file and line that crosses it:
 * a parameter file's size, the files loaded (top level and includes, counted each time one is
 * included), their bytes in all, and the keys and sections. Include depth: 32. */
#define CD_PARAMS_MAX_FILE (16u << 20)
#define CD_PARAMS_MAX_FILES 256
#define CD_PARAMS_MAX_TOTAL (64 << 20)
#define CD_PARAMS_MAX_KEYS 1000000
#define CD_PARAMS_MAX_SECTIONS 100000

typedef struct cd_params cd_params;

/* Value constraints for cd_params_get_double (bit flags). */
enum {
    CD_PARAM_ANY = 0,
    CD_PARAM_POSITIVE = 1 << 0,    /* > 0 */
    CD_PARAM_NONNEGATIVE = 1 << 1, /* >= 0 */
    CD_PARAM_UNIT_INTERVAL = 1 << 2 /* in [0, 1] */
};

cd_params *cd_params_create(void);
void cd_params_destroy(cd_params *p); /* NULL is a no-op */

/* Loads an INI file (and its includes) into p; path is copied. */
int cd_params_load_file(cd_params *p, const char *path, char *err, size_t errlen);
/* Loads INI text from memory; name is used in messages as the file name. */
int cd_params_load_string(cd_params *p, const char *name, const char *text, char *err, size_t errlen);
/* Applies "section.key=value" (the section is everything before the LAST '.' of the part before
 * '='; e.g. "element MK.k=1e6"). Provenance is "--set". Overrides any earlier entry. */
int cd_params_set_override(cd_params *p, const char *assignment, char *err, size_t errlen);
/* "section . key" as --set reads it: split at the last '.', both sides trimmed, written to out
 * as "section.key" (so that two spellings of one key compare equal). 0, or -1 when there is no
 * '.', a side is empty, or out is too small. */
int cd_params_normalise_key(const char *dotted, char *out, size_t outlen);

/* Typed look-ups. A missing key returns 1 (not an error) and leaves *out untouched, so callers
 * can apply a default; use the _req forms when the key is mandatory. On a set that keeps its
 * look-up log (cd_params_log_lookups), *out must hold the caller's default before the call (or
 * "none": see the log below), since the log records it. */
int cd_params_get_double(cd_params *p, const char *section, const char *key, unsigned flags,
                         double *out, char *err, size_t errlen);
int cd_params_get_double_req(cd_params *p, const char *section, const char *key, unsigned flags,
                             double *out, char *err, size_t errlen);
/* Integer: decimal, must fit in int, checked against [min, max]. */
int cd_params_get_int(cd_params *p, const char *section, const char *key, int min, int max,
                      int *out, char *err, size_t errlen);
/* String: *out points into p (borrowed; valid until p is destroyed). */
int cd_params_get_string(cd_params *p, const char *section, const char *key, const char **out,
                         char *err, size_t errlen);
/* One of a fixed list of words (NULL-terminated); *index receives the position. */
int cd_params_get_choice(cd_params *p, const char *section, const char *key,
                         const char *const *choices, int *index, char *err, size_t errlen);
/* A file name given in the parameter set, resolved relative to the directory of the file that
 * set it (an override's relative path is taken relative to the current directory). */
int cd_params_get_path(cd_params *p, const char *section, const char *key, char *out,
                       size_t outlen, char *err, size_t errlen);

int cd_params_has_section(const cd_params *p, const char *section);
/* Sections in first-appearance order; those whose name starts with prefix (e.g. "element ").
 * Returns the count; names[i] borrowed from p. */
size_t cd_params_sections_with_prefix(const cd_params *p, const char *prefix,
                                      const char **names, size_t max_names);
/* "FILE:LINE" (or "--set") of an entry, or of a section header when key is NULL; borrowed.
 * Returns "?" when absent. */
const char *cd_params_where(const cd_params *p, const char *section, const char *key);
/* The notes of loading: one line (ending in a newline) per key given by its former name
 * (param_catalogue.h, the naming rule's renames), "" when none; borrowed. */
const char *cd_params_notes(const cd_params *p);
/* Formats an error about an entry: "WHERE: section [S] key 'K': message". */
void cd_params_error(const cd_params *p, const char *section, const char *key, char *err,
                     size_t errlen, const char *fmt, ...);
/* Error for the first entry (in load order) that no look-up touched. 0 when all were used. */
int cd_params_check_unused(const cd_params *p, char *err, size_t errlen);
/* Marks a whole section used (for sections read by another component later). */
void cd_params_mark_section_used(cd_params *p, const char *section);
/* The look-up log: what the models read while they were built. Once cd_params_log_lookups is
 * called, every cd_params_get_* call records its (section, key) once, in first-look-up order:
 * found (the value as written and FILE:LINE or "--set") or missing, and the caller's default,
 * which is *out before the call. A default the look-up itself would refuse is "none" (the
 * reader derives the value or needs the key): NaN, a value its flags refuse (the sentinel -1
 * of a positive key), an int outside [min, max], a choice index off the list, a NULL string;
 * a path has none, a _req look-up is "required". A later look-up of the
 * same key adds nothing (a first one without a default takes the later one's). The log is off
 * by default: a case keeps it (cd_case_load), study and target files need not. It never
 * changes what a look-up returns. */
typedef struct cd_params_lookup {
    const char *section, *key;
    const char *value;         /* as written; a missing key: its default, NULL when it has none */
    const char *default_value; /* NULL: none */
    const char *where;         /* "FILE:LINE", "--set", or "default" for a missing key */
    int found, required;
} cd_params_lookup;

void cd_params_log_lookups(cd_params *p);
size_t cd_params_n_lookups(const cd_params *p);
/* Entry i of the log (strings borrowed from p): 0, or -1 when i is out of range. */
int cd_params_lookup_at(const cd_params *p, size_t i, cd_params_lookup *out);
/* 0 when memory ran out while logging (the log then misses entries), else 1. */
int cd_params_log_complete(const cd_params *p);
/* A reader that works out a missing key's value only after its look-up (a step budget from
 * the run's duration) tells the log the value it used; a no-op for a key the files give. */
void cd_params_log_default(cd_params *p, const char *section, const char *key, double value);
/* cd_params_get_double for a check that is not a model's read (plausibility bounds): marks the
 * entry used like a look-up but leaves the log alone, so that the log's order is the models'. */
int cd_params_peek_double(cd_params *p, const char *section, const char *key, unsigned flags,
                          double *out, char *err, size_t errlen);

/* Writes every entry as resolved INI ("[section]\nkey = value ; from FILE:LINE"), for provenance
 * blocks in reports. Returns bytes that would be written (snprintf semantics). */
size_t cd_params_dump(const cd_params *p, char *buf, size_t buflen);
/* The same with every file name a model read (cd_params_get_path: a lacing, a load table)
 * written as its base name: the set as one file, which loads as the same case with those files
 * (cd_params_table) beside it. */
size_t cd_params_dump_flat(const cd_params *p, char *buf, size_t buflen);
/* The files models read through keys, resolved paths (borrowed): their count, and file i (NULL
 * out of range). */
size_t cd_params_n_tables(const cd_params *p);
const char *cd_params_table(const cd_params *p, size_t i);
/* FNV-1a over the resolved parameter set and the bytes of every file it was read from (the
 * parameter files and includes) or names for a model (tables read through cd_params_get_path,
 * so far): two sets with the same hash ran on the same inputs. Reads the files again. */
uint64_t cd_params_inputs_hash(const cd_params *p);

#endif
