/* journal: resumable, checked record of finished jobs (see journal.h). */
#define _DEFAULT_SOURCE /* flock */
#include "text.h"
#include "journal.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>


#define FNV_PRIME 1099511628211ULL

static unsigned long long fnv_n(unsigned long long h, const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * FNV_PRIME;
    return h;
}

static unsigned long long fnv(unsigned long long h, const char *s)
{
    h = fnv_n(h, s, strlen(s));
    return (h ^ 0xff) * FNV_PRIME; /* a separator, so "ab"+"c" differs from "a"+"bc" */
}

unsigned long long cd_jobs_hash(const cd_job *jobs, int n_jobs, const char *const *keys, int n_keys,
                                unsigned long long inputs)
{
    char in[32];
    unsigned long long h = 14695981039346656037ULL;
    snprintf(in, sizeof in, "%016llx", inputs);
    h = fnv(h, in);
    for (int i = 0; i < n_jobs; i++) {
        h = fnv(h, jobs[i].case_path);
        for (int k = 0; k < jobs[i].n_overrides; k++)
            h = fnv(h, jobs[i].overrides[k]);
        if (cd_replicate_rule_max(&jobs[i].rule) > 1) { /* 20 replicates of a point are not 10 */
            char rule[256];
            cd_replicate_rule_describe(&jobs[i].rule, rule, sizeof rule);
            h = fnv(h, rule);
        }
    }
    for (int k = 0; k < n_keys; k++)
        h = fnv(h, keys[k]);
    return h;
}

/* ---- records ---- */

/* index, status, wall_s, cpu_s, the values, warning, message (cpu_s: the bench's per-case
 * costs, tests/bench.sh) */
static int record_fields(int n_keys) { return 4 + n_keys + 2; }

/* A text field: tabs and newlines flattened, "-" for empty. */
static void text_field(char *dst, size_t len, const char *s)
{
    snprintf(dst, len, "%s", s[0] ? s : "-");
    for (char *c = dst; *c; c++)
        if (*c == '\t' || *c == '\n' || *c == '\r')
            *c = ' ';
}

static int write_record(cd_journal *j, int index, const cd_job_result *r)
{
    char body[8192], text[520];
    size_t n;
    int w = snprintf(body, sizeof body, "%d\t%d\t%d\t%.6g\t%.6g", record_fields(j->n_keys), index, r->status, r->wall_s,
                     r->cpu_s);
    for (int k = 0; k < j->n_keys && w > 0 && (size_t)w < sizeof body; k++)
        w += isnan(r->values[k]) ? snprintf(body + w, sizeof body - (size_t)w, "\tnan")
                                 : snprintf(body + w, sizeof body - (size_t)w, "\t%.17g", r->values[k]);
    text_field(text, sizeof text, r->warning);
    n = (size_t)w;
    if (n < sizeof body)
        n += (size_t)snprintf(body + n, sizeof body - n, "\t%s", text);
    text_field(text, sizeof text, r->message);
    if (n < sizeof body)
        n += (size_t)snprintf(body + n, sizeof body - n, "\t%s", text);
    if (n >= sizeof body)
        n = sizeof body - 1; /* cannot happen with the fixed field sizes; a cut record is refused on reading */
    if (fprintf(j->f, "%016llx\t%.*s\n", fnv_n(j->hash, body, n), (int)n, body) < 0 || fflush(j->f) != 0) {
        snprintf(j->write_error, sizeof j->write_error, "%.400s: cannot write the journal: %s", j->path,
                 strerror(errno ? errno : EIO));
        return -1;
    }
    return 0;
}

/* A whole-field number, or "nan" (a figure the run did not have). */
static int field_double(const char *s, double *v)
{
    if (strcmp(s, "nan") == 0) {
        *v = NAN;
        return 0;
    }
    return cd_text_double_any(s, v);
}

static int field_int(const char *s, long lo, long hi, int *v)
{
    return cd_text_int(s, (int)lo, (int)hi, v);
}

/* Checks and decodes one record (the line without its newline). 0 with *index and *r, or -1
 * for a damaged record. */
static int parse_record(const cd_journal *j, char *line, int n_jobs, int *index, cd_job_result *r)
{
    char *body = line + 17, *field[CD_JOB_MAX_VALUES + 8];
    unsigned long long check;
    int n = 0, want = record_fields(j->n_keys), count;
    char *end;
    if (strlen(line) < 18 || line[16] != '\t')
        return -1;
    check = strtoull(line, &end, 16);
    if (end != line + 16 || check != fnv_n(j->hash, body, strlen(body)))
        return -1;
    for (char *p = body; n < CD_JOB_MAX_VALUES + 8;) {
        field[n++] = p;
        p = strchr(p, '\t');
        if (!p)
            break;
        *p++ = '\0';
    }
    if (field_int(field[0], 0, 1000, &count) != 0 || count != want || n != want + 1)
        return -1;
    memset(r, 0, sizeof *r);
    if (field_int(field[1], 0, n_jobs - 1, index) != 0 || field_int(field[2], -1000, 1000, &r->status) != 0 ||
        field_double(field[3], &r->wall_s) != 0 || field_double(field[4], &r->cpu_s) != 0)
        return -1;
    r->n_values = j->n_keys;
    for (int k = 0; k < j->n_keys; k++)
        if (field_double(field[5 + k], &r->values[k]) != 0)
            return -1;
    snprintf(r->warning, sizeof r->warning, "%s", strcmp(field[5 + j->n_keys], "-") ? field[5 + j->n_keys] : "");
    snprintf(r->message, sizeof r->message, "%s", strcmp(field[6 + j->n_keys], "-") ? field[6 + j->n_keys] : "");
    r->done = 1;
    return 0;
}

static void note_damage(cd_journal_report *rep, int line)
{
    if (rep->damaged < (int)(sizeof rep->first_damaged / sizeof rep->first_damaged[0]))
        rep->first_damaged[rep->damaged] = line;
    rep->damaged++;
}

void cd_journal_report_line(const cd_journal_report *rep, char *buf, size_t len)
{
    size_t used;
    int shown = rep->damaged < 8 ? rep->damaged : 8;
    buf[0] = '\0';
    if (!rep->damaged)
        return;
    used = (size_t)snprintf(buf, len, "%d damaged journal record%s (line%s", rep->damaged, rep->damaged > 1 ? "s" : "",
                            rep->damaged > 1 ? "s" : "");
    for (int i = 0; i < shown && used < len; i++)
        used += (size_t)snprintf(buf + used, len - used, "%s %d", i ? "," : "", rep->first_damaged[i]);
    if (used < len)
        snprintf(buf + used, len - used, "%s) ignored: those cases run again", rep->damaged > shown ? ", ..." : "");
}

/* ---- open, append, close ---- */

/* The whole (regular, locked) file, NUL-terminated. */
static int read_all(FILE *f, char **text, size_t *len)
{
    long n;
    errno = 0;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0)
        return -1;
    *text = malloc((size_t)n + 1);
    if (!*text)
        return -1;
    *len = fread(*text, 1, (size_t)n, f);
    (*text)[*len] = '\0';
    if (ferror(f)) {
        free(*text);
        *text = NULL;
        return -1;
    }
    return 0;
}

static int fail(cd_journal *j, char *err, size_t errlen, const char *what)
{
    snprintf(err, errlen, "%s: %s: %s", j->path, what, strerror(errno ? errno : EIO));
    if (j->f)
        fclose(j->f); /* releases the lock */
    j->f = NULL;
    return -1;
}

/* Copies text to PATH.old (the records of other inputs, kept for the user). */
static void set_aside(const cd_journal *j, const char *text, size_t n)
{
    char old[4200];
    FILE *f;
    snprintf(old, sizeof old, "%s.old", j->path);
    f = fopen(old, "w");
    if (f) {
        fwrite(text, 1, n, f);
        fclose(f);
    }
}

/* Hands each good record of text (after its header line, checked by the caller) to on_record. */
static void each_record(const cd_journal *j, char *text, int n_jobs, cd_journal_record_fn on_record, void *ctx,
                        cd_journal_report *rep)
{
    int lineno = 1;
    char *line = strchr(text, '\n');
    for (line = line ? line + 1 : NULL; line && *line; lineno++) {
        char *nl = strchr(line, '\n');
        cd_job_result r;
        int index;
        if (!nl) { /* cut short by an interruption */
            note_damage(rep, lineno + 1);
            break;
        }
        *nl = '\0';
        if (parse_record(j, line, n_jobs, &index, &r) != 0)
            note_damage(rep, lineno + 1);
        else
            on_record(index, &r, ctx);
        line = nl + 1;
    }
}

typedef struct restore_ctx {
    cd_job_result *results;
    cd_journal_report *rep;
} restore_ctx;

static void restore(int index, const cd_job_result *r, void *ctx)
{
    restore_ctx *x = ctx;
    if (!x->results[index].done)
        x->rep->restored++;
    x->results[index] = *r;
}

/* The header line: the study's hash, its size, the build and the caller's tag. */
static int format_header(char *buf, size_t len, unsigned long long hash, int n_jobs, int n_keys, const char *tag)
{
    int n = snprintf(buf, len, "cutdrive journal 2 %016llx %d %d build %s%s%s\n", hash, n_jobs, n_keys, cd_build_id(),
                     tag ? "\t" : "", tag ? tag : "");
    return n > 0 && (size_t)n < len && (!tag || !strpbrk(tag, "\r\n")) ? 0 : -1;
}

int cd_journal_open(cd_journal *j, const char *dir, const char *name, unsigned long long hash, const char *tag, int n_jobs,
                    int n_keys, int fresh, cd_job_result *results, cd_journal_report *rep, char *err, size_t errlen)
{
    char header[CD_JOURNAL_MAX_TAG + 128], *text = NULL;
    size_t len = 0;
    struct stat st;
    int fd;
    memset(j, 0, sizeof *j);
    memset(rep, 0, sizeof *rep);
    j->n_keys = n_keys;
    j->hash = hash;
    snprintf(j->path, sizeof j->path, "%s/%s.journal", dir, name);
    /* the build id is in the hash already; written out too, so that a journal says which
     * build made it (and a test can see that another build's journal is not resumed) */
    if (format_header(header, sizeof header, hash, n_jobs, n_keys, tag) != 0) {
        snprintf(err, errlen, "%s: the journal's header does not fit a line (its tag is too long)", j->path);
        return -1;
    }
    errno = 0;
    fd = open(j->path, O_RDWR | O_CREAT | O_NONBLOCK | O_CLOEXEC, 0666);
    if (fd < 0)
        return fail(j, err, errlen, "cannot open the journal");
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: not a regular file: refused as a journal", j->path);
        close(fd);
        return -1;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        int e = errno;
        close(fd);
        if (e == EWOULDBLOCK)
            snprintf(err, errlen, "%s: locked by another cutdrive run on the same --out folder (wait for it, or use another folder)",
                     j->path);
        else
            snprintf(err, errlen, "%s: cannot lock the journal: %s", j->path, strerror(e));
        return -1;
    }
    fcntl(fd, F_SETFL, 0);
    j->f = fdopen(fd, "r+");
    if (!j->f) {
        close(fd);
        return fail(j, err, errlen, "cannot open the journal");
    }
    if (!fresh) {
        restore_ctx into = {results, rep};
        if (read_all(j->f, &text, &len) != 0)
            return fail(j, err, errlen, "cannot read the journal");
        if (strncmp(text, header, strlen(header)) == 0) /* the whole line: the tag too, up to its newline */
            each_record(j, text, n_jobs, restore, &into, rep);
        else if (len > 0) {
            rep->stale = 1;
            set_aside(j, text, len);
        }
        free(text);
    }
    /* the journal again, with its good records only: damage is reported once, and an
     * unfinished last line can never have the next record glued onto it */
    errno = 0;
    if (ftruncate(fd, 0) != 0 || fseek(j->f, 0, SEEK_SET) != 0 || fputs(header, j->f) < 0 || fflush(j->f) != 0)
        return fail(j, err, errlen, "cannot write the journal");
    for (int i = 0; i < n_jobs; i++)
        if (results[i].done && write_record(j, i, &results[i]) != 0) {
            snprintf(err, errlen, "%s", j->write_error);
            fclose(j->f);
            j->f = NULL;
            return -1;
        }
    return 0;
}

int cd_journal_append(cd_journal *j, int index, const cd_job_result *r)
{
    if (!j->f || j->write_error[0])
        return -1;
    errno = 0;
    return write_record(j, index, r);
}

int cd_journal_close(cd_journal *j, char *err, size_t errlen)
{
    int rc = 0;
    if (j->f) {
        errno = 0;
        if (fclose(j->f) != 0 && !j->write_error[0])
            snprintf(j->write_error, sizeof j->write_error, "%.400s: cannot write the journal: %s", j->path,
                     strerror(errno ? errno : EIO));
        j->f = NULL;
    }
    if (j->write_error[0]) {
        snprintf(err, errlen, "%s (the sweep cannot be resumed from it: the next run repeats the missing cases)", j->write_error);
        rc = -1;
        j->write_error[0] = '\0';
    }
    return rc;
}

/* ---- reading another run's journal */

/* The header line (text up to its newline) into head. 0, or -1 when it is not a journal's. */
static int parse_header(const char *text, cd_journal_head *head)
{
    static const char lead[] = "cutdrive journal 2 ";
    const char *p = text + sizeof lead - 1, *nl = strchr(text, '\n');
    char field[32];
    size_t len;
    memset(head, 0, sizeof *head);
    if (!nl || strncmp(text, lead, sizeof lead - 1) != 0)
        return -1;
    /* hash, jobs and keys: three fields, each whole */
    for (int f = 0; f < 3; f++) {
        len = strcspn(p, " \t\n");
        if (len == 0 || len >= sizeof field)
            return -1;
        memcpy(field, p, len);
        field[len] = '\0';
        if (f == 0) {
            char *end;
            head->hash = strtoull(field, &end, 16);
            if (len != 16 || *end)
                return -1;
        } else if (cd_text_int(field, 0, f == 1 ? 1 << 30 : CD_JOB_MAX_VALUES, f == 1 ? &head->n_jobs : &head->n_keys) != 0)
            return -1;
        p += len;
        if (f < 2 && *p++ != ' ')
            return -1;
    }
    if (strncmp(p, " build ", 7) == 0) {
        p += 7;
        len = strcspn(p, "\t\n");
        if (len >= sizeof head->build)
            return -1;
        memcpy(head->build, p, len);
        p += len;
    }
    if (*p == '\t') {
        len = (size_t)(nl - ++p);
        if (len >= sizeof head->tag)
            return -1;
        memcpy(head->tag, p, len);
        p += len;
    }
    return p == nl ? 0 : -1;
}

int cd_journal_read(const char *dir, const char *name, cd_journal_head *head, cd_journal_record_fn on_record, void *ctx,
                    cd_journal_report *rep, char *err, size_t errlen)
{
    cd_journal j;
    cd_journal_report none;
    char *text = NULL;
    size_t len = 0;
    struct stat st;
    int fd, rc = -1;
    memset(&j, 0, sizeof j);
    memset(head, 0, sizeof *head);
    if (!rep)
        rep = &none;
    memset(rep, 0, sizeof *rep);
    snprintf(j.path, sizeof j.path, "%s/%s.journal", dir, name);
    errno = 0;
    fd = open(j.path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot open the journal: %s", j.path, strerror(errno));
        return -1;
    }
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: not a regular file: refused as a journal", j.path);
        close(fd);
        return -1;
    }
    /* shared: other readers are welcome, a run that still appends to it (exclusive) is not */
    if (flock(fd, LOCK_SH | LOCK_NB) != 0) {
        int e = errno;
        close(fd);
        if (e == EWOULDBLOCK)
            snprintf(err, errlen, "%s: locked by a cutdrive run that is still going (wait for it to finish)", j.path);
        else
            snprintf(err, errlen, "%s: cannot lock the journal: %s", j.path, strerror(e));
        return -1;
    }
    fcntl(fd, F_SETFL, 0);
    j.f = fdopen(fd, "r");
    if (!j.f) {
        close(fd);
        return fail(&j, err, errlen, "cannot open the journal");
    }
    if (read_all(j.f, &text, &len) != 0)
        return fail(&j, err, errlen, "cannot read the journal");
    if (parse_header(text, head) != 0)
        snprintf(err, errlen, "%s: not a cutdrive journal (its first line is not a journal's header)", j.path);
    else {
        if (on_record) {
            j.hash = head->hash;
            j.n_keys = head->n_keys;
            each_record(&j, text, head->n_jobs, on_record, ctx, rep);
        }
        rc = 0;
    }
    free(text);
    fclose(j.f); /* releases the lock */
    return rc;
}
