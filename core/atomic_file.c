/* atomic_file: write to PATH.tmp, rename over PATH (see atomic_file.h). */
#include "atomic_file.h"

#include <errno.h>
#include <string.h>
#include <sys/stat.h>

void cd_atomic_tmp_name(const char *path, char *buf, size_t len) { snprintf(buf, len, "%s.tmp", path); }

int cd_atomic_open(cd_atomic_file *af, const char *path, char *err, size_t errlen)
{
    memset(af, 0, sizeof *af);
    if (strcmp(path, "-") == 0) {
        af->f = stdout;
        af->is_stdout = 1;
        return 0;
    }
    if (strlen(path) >= sizeof af->path) {
        snprintf(err, errlen, "%.64s...: output path too long", path);
        return -1;
    }
    snprintf(af->path, sizeof af->path, "%s", path);
    {
        struct stat st;
        if (stat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
            af->is_direct = 1;
            af->f = fopen(path, "w");
            if (!af->f) {
                snprintf(err, errlen, "%s: cannot write: %s", path, strerror(errno));
                return -1;
            }
            return 0;
        }
    }
    cd_atomic_tmp_name(path, af->tmp_path, sizeof af->tmp_path);
    af->f = fopen(af->tmp_path, "w");
    if (!af->f) {
        snprintf(err, errlen, "%s: cannot write: %s", af->tmp_path, strerror(errno));
        return -1;
    }
    return 0;
}

int cd_atomic_commit(cd_atomic_file *af, char *err, size_t errlen)
{
    int failed;
    if (af->is_stdout)
        return fflush(stdout) == 0 ? 0 : -1;
    errno = 0;
    failed = ferror(af->f) != 0;
    if (af->is_direct) {
        if (fclose(af->f) != 0)
            failed = 1;
        af->f = NULL;
        if (failed)
            snprintf(err, errlen, "%s: cannot write: %s", af->path, strerror(errno ? errno : EIO));
        return failed ? -1 : 0;
    }
    if (fclose(af->f) != 0)
        failed = 1;
    af->f = NULL;
    if (failed || rename(af->tmp_path, af->path) != 0) {
        snprintf(err, errlen, "%s: cannot write: %s", af->path, strerror(errno ? errno : EIO));
        remove(af->tmp_path);
        return -1;
    }
    return 0;
}

void cd_atomic_abort(cd_atomic_file *af)
{
    if (af->is_stdout || !af->f)
        return;
    fclose(af->f);
    af->f = NULL;
    if (!af->is_direct)
        remove(af->tmp_path);
}
