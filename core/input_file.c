/* input_file: whole-file reads of regular files and standard input (see input_file.h). */
#include "input_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

const char *cd_file_kind(unsigned mode)
{
    if (S_ISFIFO(mode))
        return "a FIFO";
    if (S_ISCHR(mode))
        return "a character device";
    if (S_ISBLK(mode))
        return "a block device";
    if (S_ISDIR(mode))
        return "a folder";
    if (S_ISSOCK(mode))
        return "a socket";
    return "not a regular file";
}

/* Reads fd to its end, at most max_bytes. */
static int read_fd(int fd, size_t max_bytes, char **buf, size_t *len, char *why, size_t whylen)
{
    char *b = NULL;
    size_t n = 0, cap = 0;
    for (;;) {
        ssize_t got;
        if (cap - n < 4096) {
            char *nb;
            cap = cap ? cap * 2 : 8192;
            nb = realloc(b, cap);
            if (!nb) {
                free(b);
                snprintf(why, whylen, "out of memory");
                return -1;
            }
            b = nb;
        }
        got = read(fd, b + n, cap - n - 1);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0) {
            snprintf(why, whylen, "%s", strerror(errno));
            free(b);
            return -1;
        }
        if (got == 0)
            break;
        n += (size_t)got;
        if (n > max_bytes) {
            snprintf(why, whylen, "larger than %zu MiB: too large for an input file", max_bytes >> 20);
            free(b);
            return -1;
        }
    }
    b[n] = '\0';
    *buf = b;
    *len = n;
    return 0;
}

int cd_read_input(const char *path, size_t max_bytes, char **buf, size_t *len, char *why, size_t whylen)
{
    struct stat st;
    int fd, rc;
    if (strcmp(path, "-") == 0)
        return read_fd(0, max_bytes, buf, len, why, whylen);
    /* O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it */
    fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        snprintf(why, whylen, "%s", strerror(errno));
        return -1;
    }
    if (fstat(fd, &st) != 0) {
        snprintf(why, whylen, "%s", strerror(errno));
        close(fd);
        return -1;
    }
    if (!S_ISREG(st.st_mode)) {
        snprintf(why, whylen, "%s, not a regular file: refused (give a regular file, or '-' for standard input)",
                 cd_file_kind((unsigned)st.st_mode));
        close(fd);
        return -1;
    }
    if (fcntl(fd, F_SETFL, 0) != 0) {
        snprintf(why, whylen, "%s", strerror(errno));
        close(fd);
        return -1;
    }
    rc = read_fd(fd, max_bytes, buf, len, why, whylen);
    close(fd);
    return rc;
}
