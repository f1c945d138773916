/* embedded_data: the shipped machines' data files, compiled into the program
 * (studies/tools/embed_data.cmake; the list is CUTDRIVE_EMBEDDED_DATA in CMakeLists.txt), for
 * `cutdrive init`: an installed program writes a new machine's files without the source tree. */
#ifndef CUTDRIVE_EMBEDDED_DATA_H
#define CUTDRIVE_EMBEDDED_DATA_H

#include <stddef.h>

typedef struct cd_embedded_file {
    const char *name; /* relative to data/: "r130/machine.ini" */
    const char *text; /* its bytes, NUL-terminated */
    size_t size;      /* without the NUL */
} cd_embedded_file;

extern const cd_embedded_file cd_embedded_files[];
extern const size_t cd_n_embedded_files;

#endif
