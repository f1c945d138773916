/* testkit: the few assertion helpers every test program shares.
 * A test program calls the TK_* macros, then returns tk_finish() from main:
 * it prints "N passed, N failed" and returns non-zero when anything failed. */
#ifndef CUTDRIVE_TESTKIT_H
#define CUTDRIVE_TESTKIT_H

#include <stdio.h>

void tk_check(int ok, const char *file, int line, const char *fmt, ...);
/* |actual - expected| <= abs_tol + rel_tol * |expected| */
void tk_close(double actual, double expected, double rel_tol, double abs_tol,
              const char *what, const char *file, int line);
int tk_finish(void);
/* Runs a shell command, captures stdout+stderr into buf (truncated), returns exit status.
 * A sanitizer report in the command is a failed check whatever the exit status the test
 * expects: the sanitizer builds set ASAN_OPTIONS/UBSAN_OPTIONS exitcode=TK_SANITIZER_EXIT
 * (tests/tests.cmake), and the captured text is searched for a report too. */
#define TK_SANITIZER_EXIT 86
int tk_run(const char *cmd, char *buf, size_t buflen);

/* DIR/NAME written with text (a failed check when it cannot be); a file's whole text, owned by
 * the caller (NULL when it cannot be read). */
void tk_write_file(const char *dir, const char *name, const char *text);
char *tk_read_file(const char *path);

/* A test of the program: *bin = $CUTDRIVE_BIN (ctest sets it) and dir (dirlen bytes) a fresh
 * folder /tmp/cutdrive_NAME_XXXXXX for its files. 0, or -1 (said on stderr). */
int tk_program_begin(const char *name, const char **bin, char *dir, size_t dirlen);
/* Removes that folder and what it holds, then returns tk_finish(). */
int tk_program_end(const char *dir);

/* A case loaded through the public API (a failed load is a failed check; NULL returned). */
struct cd_case;
struct cd_case *tk_load_case(const char *path, int n_overrides, const char *const *overrides);
/* Runs c with options opt (may be NULL) into *s; 1 when it ran ok (else a failed check). */
struct cd_summary;
struct cd_run_options;
int tk_run_case(struct cd_case *c, const struct cd_run_options *opt, struct cd_summary *s);

#define TK_CHECK(cond, ...) tk_check((cond) ? 1 : 0, __FILE__, __LINE__, __VA_ARGS__)
#define TK_CLOSE(act, exp, rel, abs_, what) tk_close((act), (exp), (rel), (abs_), (what), __FILE__, __LINE__)

#endif
