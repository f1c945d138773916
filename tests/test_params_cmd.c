/* test_params_cmd: `cutdrive params` (issue 15 item 2) through the program — a shipped case's
 * resolved parameters in text, CSV and Markdown (value, unit, default, FILE:LINE; --set; a
 * default), a bad case refused as simulate refuses it; the parameter catalogue covers every key
 * every shipped case resolves; docs/parameters.md is the catalogue's Markdown. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "testkit.h"

static const char *bin;
static char dir[256];
static char out[1 << 18], out2[1 << 18];

/* The line of path that starts with prefix ("f_start_Hz ="), 1-based, or 0: the tests name a key's
 * FILE:LINE without writing down a line number that the data's next edit moves. */
static int line_of(const char *path, const char *prefix)
{
    char *text = tk_read_file(path), *s;
    int line = 1, found = 0;
    if (!text)
        return 0;
    for (s = text; *s; line++) {
        if (strncmp(s, prefix, strlen(prefix)) == 0) {
            found = line;
            break;
        }
        s += strcspn(s, "\n");
        s += *s == '\n';
    }
    free(text);
    return found;
}

/* The first output line that starts with prefix and holds inner (NULL: anything), copied into
 * row ("" when none). */
static const char *line_with(const char *text, const char *prefix, const char *inner, char *row, size_t len)
{
    const char *s = text;
    row[0] = '\0';
    while (s && *s) {
        int n = (int)strcspn(s, "\n");
        snprintf(row, len, "%.*s", n, s);
        if (strncmp(row, prefix, strlen(prefix)) == 0 && (!inner || strstr(row, inner)))
            return row;
        s = s[n] ? s + n + 1 : NULL;
    }
    row[0] = '\0';
    return row;
}

static int starts(const char *s, const char *prefix) { return strncmp(s, prefix, strlen(prefix)) == 0; }

static const char *row_of(const char *text, const char *prefix, char *row, size_t len)
{
    return line_with(text, prefix, NULL, row, len);
}

static void test_formats(void)
{
    char cmd[1024], want[512], row[2048];
    int line = line_of("data/r130/machine.ini", "f_start_Hz =");
    TK_CHECK(line > 0, "data/r130/machine.ini sets f_start_Hz");
    /* CSV: a file's key, a --set key, a default, a derived default, a required key */
    snprintf(cmd, sizeof cmd, "%s params data/r130/cutting.ini --set inverter.f_ref_Hz=40 --format csv 2>&1", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "params exits 0: %.300s", out);
    TK_CHECK(strncmp(out, "# cutdrive ", 11) == 0 && strstr(out, "\n# --set inverter.f_ref_Hz=40\n"), "the header names the program and the --set: %.300s",
             out);
    TK_CHECK(strstr(out, "\nsection,key,value,unit,default,from,meaning,MODELS.md\nmachine,kind,inverter,word,inverter,default,") != NULL,
             "columns, and the first key the model reads ([machine] kind) first: %.400s", out);
    snprintf(want, sizeof want, "inverter,f_start_Hz,10,Hz,10,data/r130/machine.ini:%d,switch-on frequency", line);
    TK_CHECK(strncmp(row_of(out, "inverter,f_start_Hz,", row, sizeof row), want, strlen(want)) == 0, "a file's key: '%s', want '%s'", row,
             want);
    TK_CHECK(starts(row_of(out, "inverter,f_ref_Hz,", row, sizeof row), "inverter,f_ref_Hz,40,Hz,(required),--set,"), "--set: %s", row);
    TK_CHECK(starts(row_of(out, "inverter,u_boost_V,", row, sizeof row), "inverter,u_boost_V,0,V,0,default,"), "a default: %s", row);
    TK_CHECK(starts(row_of(out, "trip,enabled,", row, sizeof row), "trip,enabled,on,word,on,default,"),
             "a default of a section the files do not have: %s", row);
    TK_CHECK(starts(row_of(out, "solver,step_budget,", row, sizeof row), "solver,step_budget,1.5e+07,-,1.5e+07,default,"),
             "a default the model derives (2e6 per simulated second): %s", row);
    TK_CHECK(starts(row_of(out, "run,metrics_from_s,", row, sizeof row), "run,metrics_from_s,2.5,s,2.5,default,"),
             "the metrics window from the start of cutting: %s", row);
    TK_CHECK(starts(row_of(out, "rock,f,", row, sizeof row), "rock,f,(unset),-,(none),default,"), "a key with no default: %s", row);
    TK_CHECK(starts(row_of(out, "inertia G1,J_kg_m2,", row, sizeof row), "inertia G1,J_kg_m2,90.9,kg m^2,(required),data/r130/drivetrain.ini:"),
             "a section pattern of the catalogue (inertia *): %.300s", strstr(out, "inertia G1"));
    /* every (section, key) once (no section name of the shipped data holds a comma) */
    snprintf(cmd, sizeof cmd, "%s params data/r130/cutting.ini --format csv | grep -v '^#' | tail -n +2 | cut -d, -f1,2 > %s/keys; "
             "wc -l < %s/keys; sort %s/keys | uniq -d | wc -l", bin, dir, dir, dir);
    tk_run(cmd, out, sizeof out);
    {
        int rows = 0, dup = -1;
        TK_CHECK(sscanf(out, "%d %d", &rows, &dup) == 2 && rows > 150 && dup == 0, "every key once: %d rows, %d repeated", rows, dup);
    }
    /* text: the same row, lined up */
    snprintf(cmd, sizeof cmd, "%s params data/r130/cutting.ini", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "text: exit 0");
    snprintf(want, sizeof want, "data/r130/machine.ini:%d ", line);
    line_with(out, "inverter ", " f_start_Hz ", row, sizeof row);
    TK_CHECK(strstr(row, " 10 ") && strstr(row, " Hz ") && strstr(row, want) && strstr(row, "switch-on frequency"), "text row of f_start_Hz: %s",
             row);
    /* Markdown, machine B: a planetary key from its pattern */
    line = line_of("data/hybrid/drivetrain.ini", "sp_k_N_per_m =");
    snprintf(cmd, sizeof cmd, "%s params data/hybrid/shock.ini --format md", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "md: exit 0");
    snprintf(want, sizeof want, "| planetary stage1 | sp_k_N_per_m | 0.867e9 | N/m | (required) | data/hybrid/drivetrain.ini:%d | mean sun-planet", line);
    TK_CHECK(strncmp(out, "## Parameters of data/hybrid/shock.ini\n", 39) == 0 && strstr(out, want), "md row '%s' in: %.300s", want, out);
    TK_CHECK(strstr(out, "| load profile | end_s | inf | s | inf | default |") && strstr(out, "| drive | hm | on | word | on |") &&
                 strstr(out, "mean \\| tvms"),
             "md: defaults, pipes escaped");
}

/* A bad case: the message and exit status of simulate. */
static void test_bad_input(void)
{
    static const char *const cases[] = {"nosuch.ini", "unknown.ini", "badvalue.ini"};
    char cmd[1024], text[1024], cwd[512];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(text, sizeof text, "include = %s/data/r130/cutting.ini\n[rock]\nrcc = 55\n", cwd);
    tk_write_file(dir, "unknown.ini", text);
    snprintf(text, sizeof text, "include = %s/data/r130/cutting.ini\n[inverter]\nf_start_Hz = 10 Hz\n", cwd);
    tk_write_file(dir, "badvalue.ini", text);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        int rc1, rc2;
        snprintf(cmd, sizeof cmd, "cd %s && %s params %s 2>&1 >/dev/null", dir, bin, cases[i]);
        rc1 = tk_run(cmd, out, sizeof out);
        snprintf(cmd, sizeof cmd, "cd %s && %s simulate %s 2>&1 >/dev/null", dir, bin, cases[i]);
        rc2 = tk_run(cmd, out2, sizeof out2);
        TK_CHECK(rc1 == 2 && rc2 == 2 && strcmp(out, out2) == 0 && strstr(out, cases[i]), "%s: params says what simulate says, exit 2: '%s' / '%s'",
                 cases[i], out, out2);
    }
    snprintf(cmd, sizeof cmd, "%s params data/r130/cutting.ini --format json 2>&1", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 && strstr(out, "--format 'json'"), "unknown format: exit 2: %s", out);
    snprintf(cmd, sizeof cmd, "%s params 2>&1", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 && strstr(out, "no case file"), "no case: exit 2: %s", out);
    snprintf(cmd, sizeof cmd, "%s params data/r130/cutting.ini --catalogue 2>&1", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 && strstr(out, "--catalogue takes no case"), "a case with --catalogue: exit 2: %s", out);
}

/* Every key every shipped case resolves is in the catalogue (so that it cannot drift): each
 * data file that loads as a case is listed; the parts they include are read through them. */
static void test_catalogue_coverage(void)
{
    char cmd[1024], list[8192], *save = NULL;
    int n_cases = 0;
    snprintf(cmd, sizeof cmd, "ls data/*/*.ini | grep -v /targets_");
    tk_run(cmd, list, sizeof list);
    for (char *f = strtok_r(list, "\n", &save); f; f = strtok_r(NULL, "\n", &save)) {
        int rc;
        snprintf(cmd, sizeof cmd, "%s params %s --format csv 2>&1", bin, f);
        rc = tk_run(cmd, out, sizeof out);
        if (rc != 0) { /* a part (machine.ini, drivetrain.ini, motor.ini) or fit-motor's catalogue */
            printf("  %s: not a case by itself\n", f);
            continue;
        }
        n_cases++;
        TK_CHECK(strstr(out, "(not in the parameter catalogue)") == NULL, "%s resolves keys the catalogue lacks:\n%s", f, out);
    }
    printf("  %d shipped cases, every resolved key in the catalogue\n", n_cases);
    TK_CHECK(n_cases >= 9, "the shipped cases were found and loaded (%d)", n_cases);
    /* and the machine-B traditional drive, whose keys differ */
    snprintf(cmd, sizeof cmd, "%s params data/hybrid/shock.ini --set drive.hm=off --format csv 2>&1", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0 && !strstr(out, "(not in the parameter catalogue)"), "hm = off: %.300s", out);
}

/* docs/parameters.md is the catalogue's Markdown, byte for byte. */
static void test_docs(void)
{
    char cmd[512], *doc = tk_read_file("docs/parameters.md");
    snprintf(cmd, sizeof cmd, "%s params --catalogue --format md", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "catalogue: exit 0");
    TK_CHECK(doc && strcmp(doc, out) == 0,
             "docs/parameters.md differs from `cutdrive params --catalogue --format md` (regenerate it: ./build/cutdrive params "
             "--catalogue --format md > docs/parameters.md)");
    free(doc);
    snprintf(cmd, sizeof cmd, "%s params --catalogue --format csv", bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0 && strstr(out, "\nsection,key,unit,meaning,MODELS.md\n") &&
                 strstr(out, "\ninertia *,J_kg_m2,kg m^2,"),
             "catalogue as CSV: %.300s", out);
}

int main(void)
{
    char cmd[512];
    bin = getenv("CUTDRIVE_BIN");
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    snprintf(dir, sizeof dir, "/tmp/cutdrive_params_XXXXXX");
    TK_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    test_formats();
    test_bad_input();
    test_catalogue_coverage();
    test_docs();
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    tk_run(cmd, out, sizeof out);
    return tk_finish();
}
