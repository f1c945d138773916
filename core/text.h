/* text: numbers in text, one rule everywhere, and strings written as JSON.
 * - Whole fields (command-line arguments, journal records): cd_text_double / _long / _int,
 *   strtod / strtol in the C locale, which the program never changes, the whole field consumed,
 *   finite, in range.
 * - Data the user writes (INI values, CSV cells, the lists inside INI values): the plain decimal
 *   number of cd_text_plain_number, with a verdict saying why a field is not one (hex, NaN, a
 *   unit, a decimal comma). Each reader words its own messages; the INI reader and the lists
 *   share cd_text_number_why's words, the CSV reader speaks of columns.
 * - Lists ("40, 50, 60"; "1e4 0; 1e4 10"): cd_text_list_next splits, cd_text_number_list reads
 *   numbers with the plain rule and names the item it refuses.
 * - cd_json_write_string (declared public in cutdrive.h) is defined in text.c: every string a
 *   JSON writer emits goes through it. */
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
/* Why the field s is not a plain number (r = cd_text_plain_number(s), not CD_NUM_OK), the field
 * quoted: "'5 MPa': units are not accepted ('MPa'); write the bare number". snprintf into why. */
void cd_text_number_why(const char *s, const cd_num_parse *r, char *why, size_t whylen);

/* Lists: items separated by any one character of separators, blanks (space, tab) trimmed around
 * each. A blank among the separators makes a run of blanks a separator, and blanks beside another
 * separator part of it: with " ," both "80 0.1 1" and "1e4, 100" are lists of numbers. Every
 * separator ends an item, so two in a row, one at the start or at the end, and a blank list
 * give an empty item: the readers refuse it, since a number was left out. Separators must not be
 * characters of a number (digits, '.', '+', '-', 'e'). */

/* The next item of the list at *s, trimmed, copied into item (itemlen bytes); *s moves past the
 * item and its separator, and is NULL after the last item. Start with *s at the list's text.
 * 1 when an item was read, 0 when the list is done (*s NULL), -1 when the item is longer than
 * itemlen - 1 (item holds its start, cut; *s moves past it all the same). */
int cd_text_list_next(const char **s, const char *separators, char *item, size_t itemlen);

/* Longest number item cd_text_number_list reads (a double needs 25 characters at most). */
#define CD_TEXT_ITEM_LEN 128

/* Which item of a list was refused, and why, for the caller's message. */
typedef struct cd_text_list_error {
    int item;      /* 1-based number of the item refused; max + 1 when there are more than max */
    char why[256]; /* "item 3: '5 MPa': units are not accepted ('MPa'); write the bare number",
                      "item 2 is empty", "more than 3 items" */
} cd_text_list_error;

/* Reads the list s of plain numbers (cd_text_plain_number, each item) into v[0 .. max-1]. The
 * count (>= 1: a list has at least one item), or -1 with *e (may be NULL) naming the item. */
int cd_text_number_list(const char *s, const char *separators, double *v, int max, cd_text_list_error *e);

#endif
