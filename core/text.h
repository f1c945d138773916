/* text: numbers and integers read from whole fields of text (command-line arguments, journal
 * records, table cells), one rule everywhere: strtod / strtol in the C locale, which the
 * program never changes, the whole field consumed, finite, in range. The INI and CSV readers
 * (params.c, csv.c) keep their own richer rules (units refused, decimal commas named, a
 * byte-order mark skipped), built on the same calls. */
#ifndef CUTDRIVE_TEXT_H
#define CUTDRIVE_TEXT_H

#include <stddef.h>

/* 0 and *out when s is exactly one finite number; -1 otherwise (*out untouched). */
int cd_text_double(const char *s, double *out);
/* 0 and *out when s is exactly one number as %.17g writes it, infinities and underflows
 * included (records the program wrote itself); -1 otherwise. */
int cd_text_double_any(const char *s, double *out);
/* 0 and *out when s is exactly one whole number in [lo, hi] (base 10); -1 otherwise. */
int cd_text_long(const char *s, long lo, long hi, long *out);
/* The same into an int; lo and hi must fit an int. */
int cd_text_int(const char *s, int lo, int hi, int *out);

/* A field read as a plain decimal number ([+-] digits [. digits] [e [+-] digits], no hex, no
 * NaN or Inf) and, when it is not one, why: the one rule of the INI and CSV readers, which
 * word the messages for their own files. */
typedef enum {
    CD_NUM_OK,
    CD_NUM_EMPTY,
    CD_NUM_NAN_INF,       /* "nan", "inf" (any case, signed) */
    CD_NUM_HEX,           /* 0x... */
    CD_NUM_NONE,          /* no number at the start */
    CD_NUM_DECIMAL_COMMA, /* 5,5 */
    CD_NUM_UNIT,          /* 55 MPa, 5 %, 3 N/m: a unit after the number */
    CD_NUM_TRAILING,      /* anything else after the number */
    CD_NUM_LOCALE,        /* strtod disagreed with the plain form (a non-C locale) */
    CD_NUM_RANGE          /* beyond a double */
} cd_num_verdict;

typedef struct cd_num_parse {
    cd_num_verdict verdict;
    double value;   /* CD_NUM_OK */
    size_t prefix;  /* length of the number at the start of the field */
    size_t rest;    /* CD_NUM_UNIT: offset of the unit; else of what follows the number */
} cd_num_parse;

/* Reads the trimmed field s (NUL-terminated) by that rule. */
cd_num_parse cd_text_plain_number(const char *s);

#endif
