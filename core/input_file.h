/* input_file: reads a whole input file (parameter file, include, table) into memory.
 *
 * Only regular files are read: a FIFO, a device, a socket or a folder is refused with the reason
 * (a FIFO would block for ever, /dev/zero would never end). "-" is standard input, read up to
 * the same size cap. Internal to core/ (params.c, csv.c). */
#ifndef CUTDRIVE_INPUT_FILE_H
#define CUTDRIVE_INPUT_FILE_H

#include <stddef.h>

/* Reads path into *buf (NUL-terminated, *len bytes without the NUL; the caller frees it).
 * 0, or -1 with the reason in why ("not a regular file (a FIFO)", "larger than 16 MiB",
 * the system's message), without the path. */
int cd_read_input(const char *path, size_t max_bytes, char **buf, size_t *len, char *why, size_t whylen);

/* What kind of file st_mode is, for messages ("a FIFO", "a character device", ...). */
const char *cd_file_kind(unsigned mode);

#endif
