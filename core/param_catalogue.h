/* param_catalogue: what every parameter key means — one table of (section, key, unit, meaning,
 * MODELS.md place) for every key a model reader of core/ reads and every key a shipped data
 * file holds (cutdrive fit-motor's [motor catalogue] and [fit] included).
 *
 * `cutdrive params` labels a case's resolved parameters with it, `cutdrive init` comments the
 * files it writes from it, and docs/parameters.md is generated from it. A test fails when a
 * shipped case resolves a key the table lacks, so that the table cannot fall behind the readers.
 *
 * Units: SI as in the data files' comments ("N m/rad", "kg m^2"); "-" a plain number (a ratio,
 * a count, a fraction); "word" one of the words the meaning lists; "name" a DOF, element or
 * section name (or a list of them); "file" a file name, relative to the file that sets it.
 */
#ifndef CUTDRIVE_PARAM_CATALOGUE_H
#define CUTDRIVE_PARAM_CATALOGUE_H

#include <stddef.h>

typedef struct cd_param_doc {
    const char *section; /* a section name, or "PREFIX *": every section named "PREFIX NAME" */
    const char *key;
    const char *unit;
    const char *meaning; /* one line */
    const char *models;  /* the MODELS.md places ("A3", "B2, B6"), or "" where none applies */
} cd_param_doc;

/* Keys renamed for the naming rule (SI units in the name where a unit exists): a data file or
 * --set may still give a key by its former name for one release; the reader asks for the new
 * one and params.c falls back to the former, with a note. */
typedef struct cd_param_rename {
    const char *section; /* a section name, or "PREFIX *" */
    const char *key;     /* the name now */
    const char *former;  /* the name before cutdrive 0.2 */
} cd_param_rename;

/* The former name of key (in any section: a reader asks for the new name), or NULL. */
const char *cd_param_former_key(const char *key);
/* The name now of a former key of section, or NULL when it is no former name there. */
const char *cd_param_renamed_key(const char *section, const char *former);
/* The whole rename table; *n receives its size. */
const cd_param_rename *cd_param_renames(size_t *n);

/* The entry that documents key in section (an exact section before a pattern), or NULL. */
const cd_param_doc *cd_param_doc_find(const char *section, const char *key);
/* The whole table, grouped by section in the order of the data files; *n receives its size. */
const cd_param_doc *cd_param_catalogue(size_t *n);

#endif
