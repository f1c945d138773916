/* test_params: INI parameter sets (core/params), numeric CSV tables (core/csv) and the lists
 * of numbers inside INI values (core/text: cd_text_number_list, cd_text_list_next).
 * Fixture files are generated into a fresh temporary directory, removed at the end. */
#define _POSIX_C_SOURCE 200809L

#include "csv.h"
#include "param_catalogue.h"
#include "params.h"
#include "testkit.h"
#include "text.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static char g_dir[256]; /* temporary fixture directory */
static char g_made[32][300]; /* fixture files and folders, removed at the end (last first) */
static int g_n_made;

static void remember(const char *path)
{
    if (g_n_made < 32)
        snprintf(g_made[g_n_made++], sizeof g_made[0], "%s", path);
}

static const char *fx(const char *name, char *buf, size_t buflen)
{
    snprintf(buf, buflen, "%s/%s", g_dir, name);
    return buf;
}

/* Writes len bytes (or strlen when len == 0) to g_dir/name; returns the full path in path. */
static void write_fixture(const char *name, const char *text, size_t len, char *path, size_t plen)
{
    FILE *f;
    fx(name, path, plen);
    f = fopen(path, "wb");
    remember(path);
    TK_CHECK(f != NULL, "cannot create fixture %s: %s", path, strerror(errno));
    if (!f)
        return;
    fwrite(text, 1, len ? len : strlen(text), f);
    fclose(f);
}

static int contains(const char *hay, const char *needle) { return strstr(hay, needle) != NULL; }

/* Checks that rc is -1 and err names where ("FILE:LINE") and contains phrase. */
#define CHECK_ERR(rc, err, where, phrase)                                                          \
    do {                                                                                           \
        TK_CHECK((rc) == -1, "expected an error containing '%s', got rc %d", (phrase), (rc));      \
        TK_CHECK(contains((err), (where)), "error '%s' should name '%s'", (err), (where));         \
        TK_CHECK(contains((err), (phrase)), "error '%s' should say '%s'", (err), (phrase));        \
    } while (0)

/* Loads text under the name "bad.ini" and returns the load's rc; the message goes to err. */
static int load_text_rc(const char *text, char *err)
{
    cd_params *p = cd_params_create();
    int rc;
    err[0] = '\0';
    rc = cd_params_load_string(p, "bad.ini", text, err, CD_ERR_LEN);
    cd_params_destroy(p);
    return rc;
}

/* Loads text as "bad.ini", then reads [s] k as a double with flags; returns get's rc. */
static int get_double_rc(const char *text, unsigned flags, double *v, char *err)
{
    cd_params *p = cd_params_create();
    int rc;
    err[0] = '\0';
    rc = cd_params_load_string(p, "bad.ini", text, err, CD_ERR_LEN);
    TK_CHECK(rc == 0, "loading %s: %s", text, err);
    rc = cd_params_get_double(p, "s", "k", flags, v, err, CD_ERR_LEN);
    cd_params_destroy(p);
    return rc;
}

/* ------------------------------------------------------------------------------------------ */

static void test_round_trip(void)
{
    char base[512], mid[512], top[512], err[CD_ERR_LEN], where[600], buf[600];
    cd_params *p = cd_params_create();
    double d = -1;
    int i = -1, rc;
    const char *s = NULL;
    const char *names[8];
    size_t n;
    static const char *const models[] = {"lumped", "distributed", NULL};

    TK_CHECK(mkdir(fx("inc", buf, sizeof buf), 0755) == 0, "mkdir %s", buf);
    remember(buf);
    write_fixture("inc/base.ini",
                  "; base parameters\n"
                  "[motor]\n"
                  "power = 3      ; kW -> replaced by top.ini\n"
                  "poles = 4\n"
                  "voltage = 1000 # V\n"
                  "\n"
                  "[element A]\n"
                  "k = 1\n"
                  "[gear]\n"
                  "ratio = 30.5\n"
                  "lacing = lacing.csv\n"
                  "absolute = /opt/cut/table.csv\n"
                  "model = distributed\n",
                  0, base, sizeof base);
    write_fixture("mid.ini", "[element B]\r\nk = 2\r\n", 0, mid, sizeof mid);
    write_fixture("top.ini",
                  "include = inc/base.ini, mid.ini\n"
                  "\n"
                  "[element MK]\n"
                  "k = 1e6\n"
                  "[motor]\n"
                  "power = 5 ; kW\n"
                  "name = R130 main drive\n"
                  "  [ element A ]  ; reopened, spaces trimmed\n"
                  "  c = -2.5e-3\n"
                  "[drive]\n"
                  "steps = 12\n"
                  "[unread section]\n"
                  "x = 1\n",
                  0, top, sizeof top);

    rc = cd_params_load_file(p, top, err, sizeof err);
    TK_CHECK(rc == 0, "load top.ini: %s", err);

    /* values and provenance */
    TK_CHECK(cd_params_get_double(p, "motor", "power", CD_PARAM_POSITIVE, &d, err, sizeof err) == 0,
             "motor.power: %s", err);
    TK_CLOSE(d, 5.0, 0, 0, "file overrides include (motor.power)");
    snprintf(where, sizeof where, "%s:6", top);
    TK_CHECK(strcmp(cd_params_where(p, "motor", "power"), where) == 0, "where motor.power = %s",
             cd_params_where(p, "motor", "power"));
    TK_CHECK(cd_params_get_int(p, "motor", "poles", 2, 64, &i, err, sizeof err) == 0, "poles: %s", err);
    TK_CHECK(i == 4, "motor.poles = %d", i);
    snprintf(where, sizeof where, "%s:4", base);
    TK_CHECK(strcmp(cd_params_where(p, "motor", "poles"), where) == 0, "where motor.poles = %s (want %s)",
             cd_params_where(p, "motor", "poles"), where);
    TK_CHECK(cd_params_get_double(p, "motor", "voltage", 0, &d, err, sizeof err) == 0, "%s", err);
    TK_CLOSE(d, 1000.0, 0, 0, "'#' inline comment cut (motor.voltage)");
    TK_CHECK(cd_params_get_string(p, "motor", "name", &s, err, sizeof err) == 0 && s &&
                 strcmp(s, "R130 main drive") == 0,
             "motor.name = '%s'", s ? s : "(null)");
    TK_CHECK(cd_params_get_double(p, "element A", "c", 0, &d, err, sizeof err) == 0, "%s", err);
    TK_CLOSE(d, -2.5e-3, 1e-15, 0, "element A.c (reopened section, trimmed header)");
    TK_CHECK(cd_params_get_double(p, "element B", "k", 0, &d, err, sizeof err) == 0, "%s", err);
    TK_CLOSE(d, 2.0, 0, 0, "element B.k (CRLF include)");
    TK_CHECK(cd_params_get_double(p, "gear", "ratio", CD_PARAM_POSITIVE, &d, err, sizeof err) == 0,
             "%s", err);
    TK_CLOSE(d, 30.5, 0, 0, "gear.ratio");
    TK_CHECK(cd_params_get_choice(p, "gear", "model", models, &i, err, sizeof err) == 0 && i == 1,
             "gear.model index %d: %s", i, err);
    TK_CHECK(cd_params_has_section(p, "element MK") && !cd_params_has_section(p, "element"),
             "has_section");
    snprintf(where, sizeof where, "%s:3", top);
    TK_CHECK(strcmp(cd_params_where(p, "element MK", NULL), where) == 0, "where [element MK] = %s",
             cd_params_where(p, "element MK", NULL));
    TK_CHECK(strcmp(cd_params_where(p, "motor", "nope"), "?") == 0 &&
                 strcmp(cd_params_where(p, "nope", NULL), "?") == 0,
             "where of absent things is '?'");

    /* missing keys: 1 and *out untouched; _req is an error naming the section */
    d = 42;
    TK_CHECK(cd_params_get_double(p, "motor", "inertia", 0, &d, err, sizeof err) == 1 && d == 42,
             "missing key returns 1 and leaves the value");
    i = 17;
    TK_CHECK(cd_params_get_int(p, "nosuch", "n", 0, 9, &i, err, sizeof err) == 1 && i == 17,
             "missing section returns 1");
    rc = cd_params_get_double_req(p, "motor", "inertia", 0, &d, err, sizeof err);
    snprintf(where, sizeof where, "%s:2", base); /* [motor] first appears in base.ini line 2 */
    CHECK_ERR(rc, err, where, "key 'inertia'");
    TK_CHECK(contains(err, "missing"), "req message: %s", err);
    rc = cd_params_get_double_req(p, "brake", "torque", 0, &d, err, sizeof err);
    CHECK_ERR(rc, err, top, "no section [brake]");

    /* sections in first-appearance order: include files first, in include order */
    n = cd_params_sections_with_prefix(p, "element ", names, 8);
    TK_CHECK(n == 3, "3 element sections, got %zu", n);
    if (n == 3)
        TK_CHECK(strcmp(names[0], "element A") == 0 && strcmp(names[1], "element B") == 0 &&
                     strcmp(names[2], "element MK") == 0,
                 "order %s | %s | %s", names[0], names[1], names[2]);
    n = cd_params_sections_with_prefix(p, "element ", names, 2);
    TK_CHECK(n == 2 && strcmp(names[1], "element B") == 0, "truncated to max_names: %zu", n);
    TK_CHECK(cd_params_sections_with_prefix(p, "element ", NULL, 0) == 3, "count only with names NULL");
    TK_CHECK(cd_params_sections_with_prefix(p, "zzz", names, 8) == 0, "no match");

    /* paths: relative to the defining file's directory; absolute unchanged */
    TK_CHECK(cd_params_get_path(p, "gear", "lacing", buf, sizeof buf, err, sizeof err) == 0, "%s", err);
    snprintf(where, sizeof where, "%s/inc/lacing.csv", g_dir);
    TK_CHECK(strcmp(buf, where) == 0, "gear.lacing resolved to %s, want %s", buf, where);
    TK_CHECK(cd_params_get_path(p, "gear", "absolute", buf, sizeof buf, err, sizeof err) == 0 &&
                 strcmp(buf, "/opt/cut/table.csv") == 0,
             "absolute path %s", buf);
    {
        char tiny[8];
        rc = cd_params_get_path(p, "gear", "lacing", tiny, sizeof tiny, err, sizeof err);
        snprintf(where, sizeof where, "%s:11", base);
        CHECK_ERR(rc, err, where, "too long");
    }

    /* overrides: --set beats file beats include; may create entries and sections */
    TK_CHECK(cd_params_set_override(p, "motor.power=7.5", err, sizeof err) == 0, "%s", err);
    TK_CHECK(cd_params_set_override(p, "element Z.k = 3", err, sizeof err) == 0, "%s", err);
    TK_CHECK(cd_params_set_override(p, "gear.lacing=data/other.csv", err, sizeof err) == 0, "%s", err);
    TK_CHECK(cd_params_set_override(p, "sec.with.dots.key=1", err, sizeof err) == 0, "%s", err);
    TK_CHECK(cd_params_get_double(p, "motor", "power", 0, &d, err, sizeof err) == 0, "%s", err);
    TK_CLOSE(d, 7.5, 0, 0, "--set overrides file (motor.power)");
    TK_CHECK(strcmp(cd_params_where(p, "motor", "power"), "--set") == 0, "where = %s",
             cd_params_where(p, "motor", "power"));
    TK_CHECK(cd_params_get_double(p, "element Z", "k", 0, &d, err, sizeof err) == 0, "%s", err);
    TK_CLOSE(d, 3.0, 0, 0, "--set creates [element Z] k");
    TK_CHECK(cd_params_get_double(p, "sec.with.dots", "key", 0, &d, err, sizeof err) == 0 && d == 1,
             "section is everything before the last '.': %s", err);
    TK_CHECK(cd_params_get_path(p, "gear", "lacing", buf, sizeof buf, err, sizeof err) == 0 &&
                 strcmp(buf, "data/other.csv") == 0,
             "--set path relative to cwd: %s", buf);
    n = cd_params_sections_with_prefix(p, "element ", names, 8);
    TK_CHECK(n == 4 && strcmp(names[3], "element Z") == 0, "override section last (%zu)", n);

    /* dump: grouped by section, with provenance */
    {
        char dump[4096], small[16];
        size_t len = cd_params_dump(p, dump, sizeof dump);
        size_t len2 = cd_params_dump(p, small, sizeof small);
        char want[1200];
        TK_CHECK(len < sizeof dump && len == strlen(dump), "dump length %zu", len);
        TK_CHECK(contains(dump, "[motor]\npower = 7.5 ; from --set\n"), "dump motor:\n%s", dump);
        snprintf(want, sizeof want, "poles = 4 ; from %s:4\n", base);
        TK_CHECK(contains(dump, want), "dump has '%s':\n%s", want, dump);
        snprintf(want, sizeof want, "[element A]\nk = 1 ; from %s:8\nc = -2.5e-3 ; from %s:9\n", base,
                 top);
        TK_CHECK(contains(dump, want), "dump groups reopened section:\n%s", dump);
        TK_CHECK(len2 == len && strlen(small) == sizeof small - 1 && strncmp(small, dump, 15) == 0,
                 "dump snprintf semantics (%zu vs %zu)", len2, len);
        TK_CHECK(cd_params_dump(p, NULL, 0) == len, "dump size query");
    }

    /* unknown keys, in load order */
    rc = cd_params_check_unused(p, err, sizeof err);
    snprintf(where, sizeof where, "%s:8: unknown key 'k' in section [element A]", base);
    TK_CHECK(rc == -1 && strcmp(err, where) == 0, "first unused: '%s' (want '%s')", err, where);
    cd_params_mark_section_used(p, "element A");
    rc = cd_params_check_unused(p, err, sizeof err);
    snprintf(where, sizeof where, "%s:4: unknown key 'k' in section [element MK]", top);
    TK_CHECK(rc == -1 && strcmp(err, where) == 0, "next unused: '%s' (want '%s')", err, where);
    TK_CHECK(cd_params_get_double(p, "element MK", "k", 0, &d, err, sizeof err) == 0, "%s", err);
    TK_CLOSE(d, 1e6, 0, 0, "element MK.k");
    rc = cd_params_check_unused(p, err, sizeof err);
    snprintf(where, sizeof where, "%s:11: unknown key 'steps' in section [drive]", top);
    TK_CHECK(rc == -1 && strcmp(err, where) == 0, "next unused: '%s'", err);
    cd_params_mark_section_used(p, "drive");
    rc = cd_params_check_unused(p, err, sizeof err);
    snprintf(where, sizeof where, "%s:13: unknown key 'x' in section [unread section]", top);
    TK_CHECK(rc == -1 && strcmp(err, where) == 0, "untouched section: '%s'", err);
    cd_params_mark_section_used(p, "unread section");
    rc = cd_params_check_unused(p, err, sizeof err);
    TK_CHECK(rc == 0, "all used now, got: %s", rc ? err : "");

    /* cd_params_error format */
    cd_params_error(p, "motor", "poles", err, sizeof err, "must be even, got %d", 3);
    snprintf(where, sizeof where, "%s:4: section [motor] key 'poles': must be even, got 3", base);
    TK_CHECK(strcmp(err, where) == 0, "cd_params_error: '%s'", err);
    cd_params_destroy(p);
}

static void test_precedence_and_includes(void)
{
    char a[512], b[512], c[512], err[CD_ERR_LEN];
    cd_params *p;
    double d = 0;

    /* diamond: top includes l and r, both include common: not a cycle */
    write_fixture("common.ini", "[x]\nv = 1\nw = 1\n", 0, a, sizeof a);
    write_fixture("l.ini", "include = common.ini\n[x]\nv = 2\n", 0, b, sizeof b);
    write_fixture("r.ini", "include = common.ini\n[y]\nu = 1\n", 0, c, sizeof c);
    write_fixture("diamond.ini", "include = l.ini\ninclude = r.ini\n[x]\nw = 5\n", 0, c, sizeof c);
    p = cd_params_create();
    TK_CHECK(cd_params_load_file(p, c, err, sizeof err) == 0, "diamond include: %s", err);
    TK_CHECK(cd_params_get_double(p, "x", "v", 0, &d, err, sizeof err) == 0, "%s", err);
    /* r.ini re-includes common.ini after l.ini: the later load wins */
    TK_CLOSE(d, 1.0, 0, 0, "later include wins (x.v)");
    TK_CHECK(cd_params_get_double(p, "x", "w", 0, &d, err, sizeof err) == 0, "%s", err);
    TK_CLOSE(d, 5.0, 0, 0, "including file wins (x.w)");

    /* a later top-level file overrides an earlier one, but not a --set */
    TK_CHECK(cd_params_set_override(p, "x.w=9", err, sizeof err) == 0, "%s", err);
    TK_CHECK(cd_params_load_string(p, "later.ini", "[x]\nv = 3\nw = 4\n", err, sizeof err) == 0, "%s",
             err);
    TK_CHECK(cd_params_get_double(p, "x", "v", 0, &d, err, sizeof err) == 0, "%s", err);
    TK_CLOSE(d, 3.0, 0, 0, "later file overrides earlier (x.v)");
    TK_CHECK(strcmp(cd_params_where(p, "x", "v"), "later.ini:2") == 0, "where %s",
             cd_params_where(p, "x", "v"));
    TK_CHECK(cd_params_get_double(p, "x", "w", 0, &d, err, sizeof err) == 0, "%s", err);
    TK_CLOSE(d, 9.0, 0, 0, "--set survives a later file (x.w)");
    /* ... and a duplicate inside that later file is still found */
    TK_CHECK(cd_params_load_string(p, "later2.ini", "[x]\nw = 4\nw = 5\n", err, sizeof err) == -1 &&
                 contains(err, "later2.ini:3") && contains(err, "later2.ini:2"),
             "duplicate after --set: %s", err);
    cd_params_destroy(p);
}

static void test_load_errors(void)
{
    char err[CD_ERR_LEN], path[512], path2[512], want[600];
    cd_params *p;
    int rc;

    /* missing file: named, with strerror */
    p = cd_params_create();
    fx("does-not-exist.ini", path, sizeof path);
    rc = cd_params_load_file(p, path, err, sizeof err);
    CHECK_ERR(rc, err, path, strerror(ENOENT));
    cd_params_destroy(p);

    /* missing include: names the including file and line, and the missing file */
    write_fixture("inc-missing.ini", "; x\ninclude = nothere.ini\n[s]\nk=1\n", 0, path, sizeof path);
    p = cd_params_create();
    rc = cd_params_load_file(p, path, err, sizeof err);
    snprintf(want, sizeof want, "%s:2", path);
    CHECK_ERR(rc, err, want, "nothere.ini");
    TK_CHECK(contains(err, strerror(ENOENT)), "strerror in '%s'", err);
    cd_params_destroy(p);

    rc = load_text_rc("[s]\nk =\n", err);
    CHECK_ERR(rc, err, "bad.ini:2", "empty value");
    TK_CHECK(contains(err, "section [s] key 'k'"), "section and key named: %s", err);
    rc = load_text_rc("[s]\nk = ; only a comment\n", err);
    CHECK_ERR(rc, err, "bad.ini:2", "empty value");
    rc = load_text_rc("[s]\n\nfoo bar\n", err);
    CHECK_ERR(rc, err, "bad.ini:3", "neither");
    rc = load_text_rc("[s]\nk=1\n[element MK\nk=2\n", err);
    CHECK_ERR(rc, err, "bad.ini:3", "closing ']'");
    rc = load_text_rc("[s] x\n", err);
    CHECK_ERR(rc, err, "bad.ini:1", "after section header");
    rc = load_text_rc("[]\n", err);
    CHECK_ERR(rc, err, "bad.ini:1", "empty section name");
    rc = load_text_rc("[s]\nmy key = 1\n", err);
    CHECK_ERR(rc, err, "bad.ini:2", "invalid key");
    rc = load_text_rc("[s]\n = 1\n", err);
    CHECK_ERR(rc, err, "bad.ini:2", "missing key");
    rc = load_text_rc("k = 1\n[s]\n", err);
    CHECK_ERR(rc, err, "bad.ini:1", "outside of any section");
    rc = load_text_rc("[s]\nk = 1\nj = 2\n\n  k = 3\n", err);
    CHECK_ERR(rc, err, "bad.ini:5", "duplicate");
    TK_CHECK(contains(err, "bad.ini:2"), "duplicate names the first line: %s", err);
    rc = load_text_rc("[s]\nk = 1\n[t]\nk = 2\n[s]\nj = 1\n", err);
    TK_CHECK(rc == 0, "same key in different sections, reopened section: %s", err);
    rc = load_text_rc("[s]\nk = 1\ninclude = other.ini\n", err);
    CHECK_ERR(rc, err, "bad.ini:3", "only allowed before the first section");
    rc = load_text_rc("[s]\nk = caf\xc3\xa9 ; UTF-8 is text\n", err);
    TK_CHECK(rc == 0, "UTF-8 accepted: %s", err);
    rc = load_text_rc("[s]\nk = 1\x01\x02\n", err);
    CHECK_ERR(rc, err, "bad.ini:2", "binary");
    rc = load_text_rc("[s]\n\nk = \xff\xfe\n", err);
    CHECK_ERR(rc, err, "bad.ini:3", "binary");

    /* long lines: exactly CD_PARAMS_MAX_LINE is fine, one more is an error */
    {
        size_t len = CD_PARAMS_MAX_LINE + 64;
        char *text = malloc(len);
        size_t pre = strlen("[s]\nk = ");
        if (text) {
            memset(text, '7', len);
            memcpy(text, "[s]\nk = ", pre);
            text[4 + CD_PARAMS_MAX_LINE] = '\n';
            text[4 + CD_PARAMS_MAX_LINE + 1] = '\0';
            rc = load_text_rc(text, err);
            TK_CHECK(rc == 0, "line of exactly %d characters: %s", CD_PARAMS_MAX_LINE, err);
            text[4 + CD_PARAMS_MAX_LINE] = '7';
            text[4 + CD_PARAMS_MAX_LINE + 1] = '\n';
            text[4 + CD_PARAMS_MAX_LINE + 2] = '\0';
            rc = load_text_rc(text, err);
            CHECK_ERR(rc, err, "bad.ini:2", "longer than");
            TK_CHECK(contains(err, "4097"), "length reported: %s", err);
            free(text);
        }
    }

    /* binary garbage and NUL bytes in a file */
    {
        static const char bin[] = "[s]\nk = 1\n\x7f" "ELF\0\0\x01\x02\x03\n";
        write_fixture("binary.ini", bin, sizeof bin - 1, path, sizeof path);
        p = cd_params_create();
        rc = cd_params_load_file(p, path, err, sizeof err);
        snprintf(want, sizeof want, "%s:3", path);
        CHECK_ERR(rc, err, want, "binary");
        cd_params_destroy(p);
        static const char nul[] = "[s]\nk = 1\0\n";
        write_fixture("nul.ini", nul, sizeof nul - 1, path, sizeof path);
        p = cd_params_create();
        rc = cd_params_load_file(p, path, err, sizeof err);
        snprintf(want, sizeof want, "%s:2", path);
        CHECK_ERR(rc, err, want, "NUL");
        cd_params_destroy(p);
    }

    /* include cycles: direct and indirect */
    write_fixture("self.ini", "include = self.ini\n[s]\nk=1\n", 0, path, sizeof path);
    p = cd_params_create();
    rc = cd_params_load_file(p, path, err, sizeof err);
    snprintf(want, sizeof want, "%s:1", path);
    CHECK_ERR(rc, err, want, "cycle");
    cd_params_destroy(p);
    write_fixture("cyc-a.ini", "; a\ninclude = cyc-b.ini\n", 0, path, sizeof path);
    write_fixture("cyc-b.ini", "include = ./cyc-a.ini\n", 0, path2, sizeof path2);
    p = cd_params_create();
    rc = cd_params_load_file(p, path, err, sizeof err);
    snprintf(want, sizeof want, "%s:1", path2);
    CHECK_ERR(rc, err, want, "cycle");
    TK_CHECK(contains(err, "cyc-a.ini -> ") && contains(err, "cyc-b.ini -> "), "chain in '%s'", err);
    cd_params_destroy(p);
}

static void test_value_errors(void)
{
    char err[CD_ERR_LEN];
    double d = 0;
    int rc, i = 0;
    cd_params *p;
    static const char *const words[] = {"lumped", "distributed", "rigid", NULL};

    rc = get_double_rc("[s]\nk = abc\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2: section [s] key 'k'", "not a number");
    rc = get_double_rc("[s]\n\nk = 5 kW\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:3: section [s] key 'k'", "units are not accepted");
    TK_CHECK(contains(err, "comment"), "unit belongs in the comment: %s", err);
    rc = get_double_rc("[s]\nk = 5kW\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "units are not accepted");
    rc = get_double_rc("[s]\nk = 1,5\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "decimal comma");
    rc = get_double_rc("[s]\nk = nan\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "NaN and Inf");
    rc = get_double_rc("[s]\nk = -Inf\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "NaN and Inf");
    rc = get_double_rc("[s]\nk = infinity\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "NaN and Inf");
    rc = get_double_rc("[s]\nk = 1e999\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "range");
    rc = get_double_rc("[s]\nk = 0x10\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "hexadecimal");
    rc = get_double_rc("[s]\nk = 1 2\n", 0, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "not a number");

    /* flags */
    rc = get_double_rc("[s]\nk = -1\n", CD_PARAM_POSITIVE, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2: section [s] key 'k'", "> 0");
    rc = get_double_rc("[s]\nk = 0\n", CD_PARAM_POSITIVE, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "> 0");
    rc = get_double_rc("[s]\nk = 0\n", CD_PARAM_NONNEGATIVE, &d, err);
    TK_CHECK(rc == 0 && d == 0, "0 is nonnegative: %s", err);
    rc = get_double_rc("[s]\nk = -1e-9\n", CD_PARAM_NONNEGATIVE, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", ">= 0");
    rc = get_double_rc("[s]\nk = 1\n", CD_PARAM_UNIT_INTERVAL, &d, err);
    TK_CHECK(rc == 0 && d == 1, "1 is in [0,1]: %s", err);
    rc = get_double_rc("[s]\nk = 1.5\n", CD_PARAM_UNIT_INTERVAL, &d, err);
    CHECK_ERR(rc, err, "bad.ini:2", "[0, 1]");
    rc = get_double_rc("[s]\nk = -.5e+1\n", 0, &d, err);
    TK_CHECK(rc == 0, "-.5e+1 parses: %s", err);
    TK_CLOSE(d, -5.0, 0, 0, "-.5e+1");

    /* integers and choices */
    p = cd_params_create();
    rc = cd_params_load_string(p, "bad.ini",
                               "[s]\nbig = 99999999999\nfrac = 2.5\nn = 7\nneg = -3\nm = Lumped\n"
                               "w = rigid\nu = 3 rpm\n",
                               err, sizeof err);
    TK_CHECK(rc == 0, "%s", err);
    rc = cd_params_get_int(p, "s", "big", -100, 100, &i, err, sizeof err);
    CHECK_ERR(rc, err, "bad.ini:2: section [s] key 'big'", "out of range");
    rc = cd_params_get_int(p, "s", "frac", 0, 100, &i, err, sizeof err);
    CHECK_ERR(rc, err, "bad.ini:3", "not an integer");
    rc = cd_params_get_int(p, "s", "n", 0, 5, &i, err, sizeof err);
    CHECK_ERR(rc, err, "bad.ini:4", "[0, 5]");
    i = 0;
    rc = cd_params_get_int(p, "s", "neg", -5, 5, &i, err, sizeof err);
    TK_CHECK(rc == 0 && i == -3, "neg = %d: %s", i, err);
    rc = cd_params_get_int(p, "s", "u", 0, 5, &i, err, sizeof err);
    CHECK_ERR(rc, err, "bad.ini:8", "units are not accepted");
    rc = cd_params_get_choice(p, "s", "m", words, &i, err, sizeof err);
    CHECK_ERR(rc, err, "bad.ini:6: section [s] key 'm'", "lumped, distributed, rigid");
    rc = cd_params_get_choice(p, "s", "w", words, &i, err, sizeof err);
    TK_CHECK(rc == 0 && i == 2, "choice index %d", i);
    TK_CHECK(cd_params_check_unused(p, err, sizeof err) == 0, "erroring look-ups count as used: %s",
             err);
    cd_params_destroy(p);

    /* override syntax errors name the argument */
    p = cd_params_create();
    rc = cd_params_set_override(p, "motor.power", err, sizeof err);
    CHECK_ERR(rc, err, "--set 'motor.power'", "missing '='");
    rc = cd_params_set_override(p, "power=5", err, sizeof err);
    CHECK_ERR(rc, err, "--set 'power=5'", "missing '.'");
    rc = cd_params_set_override(p, "motor.power=", err, sizeof err);
    CHECK_ERR(rc, err, "--set 'motor.power='", "empty value");
    rc = cd_params_set_override(p, ".power=1", err, sizeof err);
    CHECK_ERR(rc, err, "--set '.power=1'", "empty section");
    rc = cd_params_set_override(p, "motor.=1", err, sizeof err);
    CHECK_ERR(rc, err, "--set 'motor.=1'", "invalid key");
    rc = cd_params_set_override(p, "motor.power=5 kW", err, sizeof err);
    TK_CHECK(rc == 0, "override text is stored as given: %s", err);
    rc = cd_params_get_double(p, "motor", "power", 0, &d, err, sizeof err);
    CHECK_ERR(rc, err, "--set: section [motor] key 'power'", "units are not accepted");
    cd_params_destroy(p);
}

/* ------------------------------------------------------------------------------------------ */

/* Reads s as a list; checks the refusal names item `item` and says `phrase`. */
static void check_list_refused(const char *s, const char *separators, int max, int item, const char *phrase)
{
    double v[8];
    cd_text_list_error e;
    int n = cd_text_number_list(s, separators, v, max, &e);
    TK_CHECK(n == -1 && e.item == item && contains(e.why, phrase), "list '%s' (separators '%s', max %d): expected item %d "
             "refused saying '%s', got %d, item %d: %s", s, separators, max, item, phrase, n, e.item, e.why);
}

static void test_lists(void)
{
    double v[8];
    cd_text_list_error e;
    const char *next;
    char item[8];
    int n;

    /* good lists: blanks trimmed; a blank among the separators makes blank runs separators, and
     * blanks beside another separator part of it */
    n = cd_text_number_list("40, 50 ,60", ",", v, 8, &e);
    TK_CHECK(n == 3 && v[0] == 40 && v[1] == 50 && v[2] == 60, "'40, 50 ,60': %d: %s", n, e.why);
    n = cd_text_number_list("  -.5e+1\t", ",", v, 8, &e);
    TK_CHECK(n == 1 && v[0] == -5, "one item, blanks around: %d: %s", n, e.why);
    n = cd_text_number_list("80 0.1\t  1", " ", v, 8, &e);
    TK_CHECK(n == 3 && v[0] == 80 && v[1] == 0.1 && v[2] == 1, "blank-separated: %d: %s", n, e.why);
    n = cd_text_number_list("1e4, 100", " ,", v, 8, &e);
    TK_CHECK(n == 2 && v[0] == 1e4 && v[1] == 100, "', ' is one separator with ' ,': %d: %s", n, e.why);
    n = cd_text_number_list("1 2 3", " ", v, 3, &e);
    TK_CHECK(n == 3, "exactly max items: %d: %s", n, e.why);
    n = cd_text_number_list("1e4 1e3  ", " ", v, 8, NULL);
    TK_CHECK(n == 2, "trailing blanks are no separator, and e may be NULL: %d", n);
    TK_CHECK(cd_text_number_list("0.1", ",", v, 8, &e) == 1 && v[0] == 0.1, "the value is strtod's: %.17g", v[0]);

    /* empty items and trailing separators: a number left out */
    check_list_refused("40,,50", ",", 8, 2, "item 2 is empty");
    check_list_refused(",40", ",", 8, 1, "item 1 is empty");
    check_list_refused("40, 50,", ",", 8, 3, "item 3 is empty");
    check_list_refused("40, 50, ", ",", 8, 3, "item 3 is empty");
    check_list_refused("1e4 ,, 100", " ,", 8, 2, "item 2 is empty");
    check_list_refused("", ",", 8, 1, "item 1 is empty");
    check_list_refused("   ", " ", 8, 1, "item 1 is empty");

    /* each item by the INI reader's rule, the item quoted */
    check_list_refused("40, 0x10", ",", 8, 2, "item 2: '0x10': hexadecimal numbers are not accepted");
    check_list_refused("40, 5 MPa", ",", 8, 2, "item 2: '5 MPa': units are not accepted ('MPa')");
    check_list_refused("40, 5%", ",", 8, 2, "item 2: '5%': units are not accepted ('%')");
    check_list_refused("1e4 2 kN", " ", 8, 2, "item 2: '2 kN': units are not accepted ('kN')"); /* split at its blank */
    check_list_refused("1,5 2", " ", 8, 1, "item 1: '1,5': decimal comma");
    check_list_refused("40, nan", ",", 8, 2, "item 2: 'nan': NaN and Inf are not allowed");
    check_list_refused("-inf", ",", 8, 1, "NaN and Inf");
    check_list_refused("40, 1e999", ",", 8, 2, "item 2: '1e999' is out of the range of a double");
    check_list_refused("40, abc", ",", 8, 2, "item 2: 'abc' is not a number");
    check_list_refused("40 50", ",", 8, 1, "item 1: '40 50' is not a number"); /* blanks do not separate here */
    check_list_refused("1 - 2", " ", 8, 2, "item 2: '-' is not a number");

    /* too many: counted after the item is read, so a bad item past max is named as bad */
    check_list_refused("1, 2, 3, 4", ",", 3, 4, "more than 3 items");
    check_list_refused("1, 2, 3, x", ",", 3, 4, "item 4: 'x' is not a number");
    {
        char longer[300];
        memset(longer, '1', sizeof longer - 1);
        longer[sizeof longer - 1] = '\0';
        check_list_refused(longer, ",", 8, 1, "longer than any number");
    }

    /* the splitter alone: items and the end, and an item that does not fit */
    next = "A:1, B:-2,";
    TK_CHECK(cd_text_list_next(&next, ",", item, sizeof item) == 1 && strcmp(item, "A:1") == 0, "first item '%s'", item);
    TK_CHECK(cd_text_list_next(&next, ",", item, sizeof item) == 1 && strcmp(item, "B:-2") == 0, "second item '%s'", item);
    TK_CHECK(cd_text_list_next(&next, ",", item, sizeof item) == 1 && item[0] == '\0' && next == NULL,
             "the empty item after the trailing separator, then the end");
    TK_CHECK(cd_text_list_next(&next, ",", item, sizeof item) == 0, "done");
    next = "12345678, 9";
    TK_CHECK(cd_text_list_next(&next, ",", item, sizeof item) == -1 && strcmp(item, "1234567") == 0,
             "an item longer than the buffer is -1, cut: '%s'", item);
    TK_CHECK(cd_text_list_next(&next, ",", item, sizeof item) == 1 && strcmp(item, "9") == 0, "and the list goes on: '%s'", item);
}

/* ------------------------------------------------------------------------------------------ */

static void test_csv(void)
{
    char err[CD_ERR_LEN], path[512], want[600];
    cd_csv t;
    int rc, c;

    rc = cd_csv_parse("lace.csv",
                      "# lacing table\r\n"
                      "\r\n"
                      " angle_deg , radius_m,tilt\r\n"
                      "0, 0.5 , -1e-3\r\n"
                      "# a comment inside\r\n"
                      "  90.5,0.55,2\r\n"
                      "\r\n",
                      &t, err, sizeof err);
    TK_CHECK(rc == 0, "parse lace.csv: %s", err);
    TK_CHECK(t.n_rows == 2 && t.n_cols == 3, "shape %zu x %zu", t.n_rows, t.n_cols);
    if (rc == 0 && t.n_rows == 2 && t.n_cols == 3) {
        TK_CHECK(strcmp(t.names[0], "angle_deg") == 0 && strcmp(t.names[1], "radius_m") == 0 &&
                     strcmp(t.names[2], "tilt") == 0,
                 "names '%s' '%s' '%s'", t.names[0], t.names[1], t.names[2]);
        TK_CLOSE(cd_csv_at(&t, 0, 2), -1e-3, 0, 0, "csv (0, tilt)");
        TK_CLOSE(cd_csv_at(&t, 1, 0), 90.5, 0, 0, "csv (1, angle_deg)");
        TK_CLOSE(cd_csv_at(&t, 1, 1), 0.55, 0, 0, "csv (1, radius_m)");
        TK_CHECK(t.line_of_row[0] == 4 && t.line_of_row[1] == 6, "line_of_row %d %d", t.line_of_row[0],
                 t.line_of_row[1]);
        TK_CHECK(strcmp(t.path, "lace.csv") == 0, "path %s", t.path);
        TK_CHECK(cd_csv_column(&t, "tilt") == 2 && cd_csv_column(&t, "Tilt") == -1, "cd_csv_column");
        TK_CHECK(cd_csv_require_column(&t, "radius_m", err, sizeof err) == 1, "require present");
        c = cd_csv_require_column(&t, "torque", err, sizeof err);
        CHECK_ERR(c, err, "lace.csv", "'torque'");
        TK_CHECK(contains(err, "angle_deg, radius_m, tilt"), "lists the columns: %s", err);
    }
    cd_csv_free(&t);
    TK_CHECK(t.data == NULL && t.names == NULL && t.n_rows == 0 && t.path == NULL, "free zeroes");
    cd_csv_free(NULL);

    rc = cd_csv_parse("head.csv", "# only a header\nt,v\n", &t, err, sizeof err);
    TK_CHECK(rc == 0 && t.n_rows == 0 && t.n_cols == 2, "header-only file: %s", err);
    cd_csv_free(&t);

    /* from a file, no trailing newline */
    write_fixture("load.csv", "t_s,torque_Nm\n0,1\n1,2.5\n2,4", 0, path, sizeof path);
    rc = cd_csv_read(path, &t, err, sizeof err);
    TK_CHECK(rc == 0 && t.n_rows == 3, "read %s: %s", path, err);
    if (rc == 0 && t.n_rows == 3)
        TK_CLOSE(cd_csv_at(&t, 2, 1), 4.0, 0, 0, "last value without newline");
    cd_csv_free(&t);

    fx("missing.csv", path, sizeof path);
    rc = cd_csv_read(path, &t, err, sizeof err);
    CHECK_ERR(rc, err, path, strerror(ENOENT));
    TK_CHECK(t.names == NULL && t.data == NULL && t.path == NULL, "zeroed after error");

    rc = cd_csv_parse("e.csv", "a,b\n1,2\n3\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:3", "1 fields");
    TK_CHECK(t.data == NULL && t.names == NULL, "zeroed after error");
    rc = cd_csv_parse("e.csv", "a,b\n1,2,3\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:2", "3 fields");
    rc = cd_csv_parse("e.csv", "a,b\n1,2\n4, \n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:3: column 'b'", "empty field");
    rc = cd_csv_parse("e.csv", "a,b\n,2\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:2: column 'a'", "empty field");
    rc = cd_csv_parse("e.csv", "a,b\n\n1,x2\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:3: column 'b'", "not a number");
    rc = cd_csv_parse("e.csv", "a,b\n1,5 kW\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:2: column 'b'", "units");
    rc = cd_csv_parse("e.csv", "a,b\n1,nan\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:2: column 'b'", "NaN");
    rc = cd_csv_parse("e.csv", "a, b ,b\n1,2,3\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:1: column 'b'", "duplicate");
    rc = cd_csv_parse("e.csv", "a,,c\n1,2,3\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:1", "empty column name");
    rc = cd_csv_parse("e.csv", "", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:1", "no header");
    rc = cd_csv_parse("e.csv", "# nothing\n\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:2", "no header");
    rc = cd_csv_parse("e.csv", "# data without header\n1,2\n3,4\n", &t, err, sizeof err);
    CHECK_ERR(rc, err, "e.csv:2", "no header");
    {
        static const char bin[] = "a,b\n1,2\n\0\x01\n";
        write_fixture("bin.csv", bin, sizeof bin - 1, path, sizeof path);
        rc = cd_csv_read(path, &t, err, sizeof err);
        snprintf(want, sizeof want, "%s:3", path);
        CHECK_ERR(rc, err, want, "binary");
    }
    cd_csv_free(&t);
}

/* The look-up log (issue 15): every look-up once, in first-look-up order, found or missing with
 * the caller's default; a default the look-up would refuse is none; the log never changes what a
 * look-up returns. */
static void test_lookup_log(void)
{
    static const char *const words[] = {"low", "high", NULL};
    cd_params *p = cd_params_create();
    cd_params_lookup l;
    char err[CD_ERR_LEN];
    const char *s = "fallback";
    double d = 2.5, none = NAN, sentinel = -1.0, req;
    int i = 7, w = 1, z = 0;
    TK_CHECK(cd_params_load_string(p, "log.ini", "[a]\nx = 1.50\nname = G1\n[b]\ny = 3\n", err, sizeof err) == 0, "%s", err);
    cd_params_get_double(p, "a", "x", CD_PARAM_ANY, &d, err, sizeof err); /* not logged yet */
    TK_CHECK(cd_params_n_lookups(p) == 0, "the log is off until asked for");
    cd_params_log_lookups(p);
    d = 2.5;
    TK_CHECK(cd_params_peek_double(p, "b", "y", CD_PARAM_ANY, &req, err, sizeof err) == 0 && req == 3 && cd_params_n_lookups(p) == 0,
             "a peek reads the value and leaves the log alone");
    TK_CHECK(cd_params_get_double(p, "b", "missing", CD_PARAM_POSITIVE, &d, err, sizeof err) == 1 && d == 2.5, "missing: default kept");
    TK_CHECK(cd_params_get_double(p, "a", "x", CD_PARAM_ANY, &d, err, sizeof err) == 0 && d == 1.5, "found");
    TK_CHECK(cd_params_get_double(p, "a", "x", CD_PARAM_ANY, &d, err, sizeof err) == 0, "again");
    cd_params_get_int(p, "a", "count", 1, 9, &i, err, sizeof err);
    cd_params_get_int(p, "a", "teeth", 6, 99, &z, err, sizeof err);          /* 0 is outside: none */
    cd_params_get_choice(p, "a", "level", words, &w, err, sizeof err);
    cd_params_get_string(p, "a", "name", &s, err, sizeof err);
    cd_params_get_double(p, "a", "derived", CD_PARAM_POSITIVE, &sentinel, err, sizeof err); /* -1 > 0 fails: none */
    cd_params_log_default(p, "a", "derived", 0.125);
    cd_params_log_default(p, "a", "x", 99.0); /* found: a no-op */
    cd_params_get_double(p, "a", "nan", CD_PARAM_ANY, &none, err, sizeof err);
    TK_CHECK(cd_params_get_double_req(p, "b", "y", CD_PARAM_ANY, &req, err, sizeof err) == 0 && req == 3, "required, found");
    TK_CHECK(cd_params_n_lookups(p) == 9 && cd_params_log_complete(p), "9 keys logged once each, got %zu", cd_params_n_lookups(p));
    {
        static const struct { const char *section, *key, *value, *def, *where; int required; } want[] = {
            {"b", "missing", "2.5", "2.5", "default", 0}, {"a", "x", "1.50", "2.5", "log.ini:2", 0},
            {"a", "count", "7", "7", "default", 0},      {"a", "teeth", NULL, NULL, "default", 0},
            {"a", "level", "high", "high", "default", 0}, {"a", "name", "G1", "fallback", "log.ini:3", 0},
            {"a", "derived", "0.125", "0.125", "default", 0}, {"a", "nan", NULL, NULL, "default", 0},
            {"b", "y", "3", NULL, "log.ini:5", 1},
        };
        for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
            int ok = cd_params_lookup_at(p, k, &l) == 0 && strcmp(l.section, want[k].section) == 0 && strcmp(l.key, want[k].key) == 0 &&
                     (want[k].value ? l.value && strcmp(l.value, want[k].value) == 0 : !l.value) &&
                     (want[k].def ? l.default_value && strcmp(l.default_value, want[k].def) == 0 : !l.default_value) &&
                     strcmp(l.where, want[k].where) == 0 && l.required == want[k].required;
            TK_CHECK(ok, "log entry %zu: [%s] %s = %s (default %s) from %s%s", k, want[k].section, want[k].key,
                     want[k].value ? want[k].value : "none", want[k].def ? want[k].def : "none", want[k].where,
                     want[k].required ? ", required" : "");
        }
        TK_CHECK(cd_params_lookup_at(p, 9, &l) == -1, "past the end: -1");
    }
    cd_params_destroy(p);
}

/* Keys renamed for the naming rule: the former names still read, into the new keys, with a
 * note naming file and line; a --set of a former name overrides a file's new one; a section
 * named by a shaft's params = gives its former k; other sections' k, c, m, J are left alone;
 * README lists every rename. */
static void test_renamed_keys(void)
{
    char err[512];
    double v = 0.0;
    cd_params *p = cd_params_create();
    TK_CHECK(cd_params_load_string(p, "old.ini", "[inverter]\nf_ref = 40\n[rock]\nrc = 70\n[inertia G1]\nJ = 90\n"
                                                 "[coupler1]\nk = 1e4\n[s]\nk = 3\nm = 2\n", err, sizeof err) == 0, "loads: %s", err);
    TK_CHECK(cd_params_get_double(p, "inverter", "f_ref_Hz", CD_PARAM_ANY, &v, err, sizeof err) == 0 && v == 40.0,
             "f_ref is read as f_ref_Hz (%g)", v);
    TK_CHECK(cd_params_get_double(p, "rock", "rc_MPa", CD_PARAM_ANY, &v, err, sizeof err) == 0 && v == 70.0, "rc as rc_MPa");
    TK_CHECK(cd_params_get_double(p, "inertia G1", "J_kg_m2", CD_PARAM_ANY, &v, err, sizeof err) == 0 && v == 90.0, "J as J_kg_m2");
    TK_CHECK(cd_params_get_double(p, "coupler1", "k_Nm_per_rad", CD_PARAM_ANY, &v, err, sizeof err) == 0 && v == 1e4,
             "a params section's former k, found as the torsional reader asks for it");
    TK_CHECK(cd_params_get_double(p, "s", "k", CD_PARAM_ANY, &v, err, sizeof err) == 0 && v == 3.0 &&
                 cd_params_get_double(p, "s", "m", CD_PARAM_ANY, &v, err, sizeof err) == 0 && v == 2.0,
             "another section's k and m keep their names");
    TK_CHECK(strstr(cd_params_notes(p), "old.ini:2: section [inverter] key 'f_ref' is now 'f_ref_Hz'") &&
                 strstr(cd_params_notes(p), "old.ini:4: section [rock] key 'rc' is now 'rc_MPa'") &&
                 strstr(cd_params_notes(p), "section [coupler1] key 'k' is now 'k_Nm_per_rad'") &&
                 !strstr(cd_params_notes(p), "[s]"),
             "a note per former name, with file and line: %s", cd_params_notes(p));
    TK_CHECK(cd_params_check_unused(p, err, sizeof err) == 0, "nothing left unread: %s", err);
    cd_params_destroy(p);
    p = cd_params_create();
    TK_CHECK(cd_params_load_string(p, "new.ini", "[inverter]\nf_ref_Hz = 50\n[coupler1]\nk_Nm_per_rad = 1e5\n", err, sizeof err) == 0 &&
                 cd_params_set_override(p, "inverter.f_ref=25", err, sizeof err) == 0 &&
                 cd_params_set_override(p, "coupler1.k=1e3", err, sizeof err) == 0, "--set former names: %s", err);
    TK_CHECK(cd_params_get_double(p, "inverter", "f_ref_Hz", CD_PARAM_ANY, &v, err, sizeof err) == 0 && v == 25.0 &&
                 cd_params_get_double(p, "coupler1", "k_Nm_per_rad", CD_PARAM_ANY, &v, err, sizeof err) == 0 && v == 1e3,
             "a --set of a former name overrides the file's new name (%g)", v);
    TK_CHECK(cd_params_check_unused(p, err, sizeof err) == 0, "the replaced new name counts as read: %s", err);
    cd_params_destroy(p);
    p = cd_params_create();
    TK_CHECK(cd_params_load_string(p, "both.ini", "[inverter]\nf_ref = 40\nf_ref_Hz = 50\n", err, sizeof err) != 0 &&
                 strstr(err, "both.ini:3") && strstr(err, "duplicate key"), "a key and its former name in one file: %s", err);
    cd_params_destroy(p);
    {
        size_t n;
        const cd_param_rename *r = cd_param_renames(&n);
        FILE *f = fopen("README.md", "r");
        static char readme[1 << 18];
        size_t got = f ? fread(readme, 1, sizeof readme - 1, f) : 0;
        readme[got] = '\0';
        if (f)
            fclose(f);
        for (size_t i = 0; i < n; i++) {
            char row[256];
            snprintf(row, sizeof row, "| `[%s]` | `%s` | `%s` |", r[i].section, r[i].former, r[i].key);
            TK_CHECK(strstr(readme, row) != NULL, "README's renamed keys list %s", row);
            /* a pattern's section ("inertia *") as a concrete one ("inertia X") */
            char section[128];
            size_t len = strlen(r[i].section);
            snprintf(section, sizeof section, "%s", r[i].section);
            if (len >= 2 && strcmp(r[i].section + len - 2, " *") == 0)
                section[len - 1] = 'X';
            TK_CHECK(cd_param_doc_find(section, r[i].key) != NULL, "the catalogue documents [%s] %s", section, r[i].key);
        }
    }
}

int main(void)
{
    int k;
    snprintf(g_dir, sizeof g_dir, "/tmp/cd_test_params_XXXXXX");
    if (!mkdtemp(g_dir)) {
        TK_CHECK(0, "mkdtemp: %s", strerror(errno));
        return tk_finish();
    }
    test_round_trip();
    test_precedence_and_includes();
    test_load_errors();
    test_value_errors();
    test_lists();
    test_csv();
    test_lookup_log();
    test_renamed_keys();
    for (k = g_n_made - 1; k >= 0; k--)
        remove(g_made[k]);
    TK_CHECK(remove(g_dir) == 0, "removing %s: %s", g_dir, strerror(errno));
    return tk_finish();
}
