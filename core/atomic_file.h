/* atomic_file: output files that are either the old version or the complete new one.
 * Written under "PATH.tmp" and renamed over PATH on commit, so an interrupted run never leaves a
 * half-written file in place. "-" means stdout, and a PATH that exists and is not a regular file
 * (/dev/null, a FIFO, a terminal) is written straight through: a rename would replace the
 * device with a regular file. */
#ifndef CUTDRIVE_ATOMIC_FILE_H
#define CUTDRIVE_ATOMIC_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct cd_atomic_file {
    FILE *f;
    int is_stdout;
    int is_direct; /* written straight to path (not a regular file) */
    char path[4096];
    char tmp_path[4104];
} cd_atomic_file;

/* The temporary name of path ("PATH.tmp"), for a signal handler that must remove it. */
void cd_atomic_tmp_name(const char *path, char *buf, size_t len);
/* 0, or -1 with a message naming the file. */
int cd_atomic_open(cd_atomic_file *af, const char *path, char *err, size_t errlen);
/* Closes and renames into place (flushes stdout). 0, or -1 with a message; the temporary file
 * is removed on failure. */
int cd_atomic_commit(cd_atomic_file *af, char *err, size_t errlen);
/* Closes and removes the temporary file; PATH keeps its old content. */
void cd_atomic_abort(cd_atomic_file *af);

#endif
