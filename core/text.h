/* text: numbers and integers read from whole fields of text (command-line arguments, journal
 * records, table cells), one rule everywhere: strtod / strtol in the C locale, which the
 * program never changes, the whole field consumed, finite, in range. The INI and CSV readers
 * (params.c, csv.c) keep their own richer rules (units refused, decimal commas named, a
 * byte-order mark skipped), built on the same calls. */
#ifndef CUTDRIVE_TEXT_H
#define CUTDRIVE_TEXT_H

/* 0 and *out when s is exactly one finite number; -1 otherwise (*out untouched). */
int cd_text_double(const char *s, double *out);
/* 0 and *out when s is exactly one number as %.17g writes it, infinities and underflows
 * included (records the program wrote itself); -1 otherwise. */
int cd_text_double_any(const char *s, double *out);
/* 0 and *out when s is exactly one whole number in [lo, hi] (base 10); -1 otherwise. */
int cd_text_long(const char *s, long lo, long hi, long *out);
/* The same into an int; lo and hi must fit an int. */
int cd_text_int(const char *s, int lo, int hi, int *out);

#endif
