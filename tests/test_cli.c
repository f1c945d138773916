/* test_cli: the cutdrive program's bad-input paths — each gives a clear message naming the
 * file, line and key, and exit status 2 — the JSON summary of a run, and the help, man page and
 * completion generated from the command table. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "testkit.h"

static const char *bin;
static char dir[256];

/* A case in the temporary directory that includes the shipped machine and adds text. */
static void write_case(const char *name, const char *extra)
{
    char cwd[512], text[4096];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(text, sizeof text, "include = %s/data/r130/cutting.ini\n%s", cwd, extra);
    tk_write_file(dir, name, text);
}

static void expect_error(const char *args, const char *needle1, const char *needle2, const char *what)
{
    char cmd[2048], out[8192];
    int rc;
    snprintf(cmd, sizeof cmd, "cd %s && %s %s 2>&1", dir, bin, args);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 2, "%s: exit status 2, got %d (%s)", what, rc, out);
    TK_CHECK(strstr(out, needle1) != NULL, "%s: message names '%s': %s", what, needle1, out);
    if (needle2)
        TK_CHECK(strstr(out, needle2) != NULL, "%s: message names '%s': %s", what, needle2, out);
}

/* A shell command in the test folder, stdout and stderr captured. */
static int sh(const char *fmt, const char *arg, char *out, size_t len)
{
    char inner[2048], cmd[4096];
    snprintf(inner, sizeof inner, fmt, arg, arg, arg, arg);
    snprintf(cmd, sizeof cmd, "cd %s && (%s) 2>&1", dir, inner);
    return tk_run(cmd, out, len);
}

/* Issue 13, items 6 and 8: inputs that are not regular files are refused at once (a FIFO would
 * block for ever), "-" is standard input; outputs onto a device or FIFO are written straight
 * through, never replaced by a regular file. */
static void test_non_regular_files(void)
{
    char out[8192], cwd[512];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    sh("rm -f fifo && mkfifo fifo", "", out, sizeof out);
    {
        static const struct { const char *args, *what; } uses[] = {
            {"simulate fifo", "a FIFO as the case file"},
            {"simulate fifo_inc.ini", "a FIFO as an include"},
            {"simulate fifo_lacing.ini", "a FIFO as the lacing table"},
            {"sweep fifo_study.ini --out fs", "a FIFO as a study's case"},
            {"fit-motor --csv fifo --out fm.csv", "a FIFO as fit-motor's table"},
            {"simulate fifo_compare.ini --compare fifo", "a FIFO as the targets file"},
        };
        char text[1024];
        tk_write_file(dir, "fifo_inc.ini", "include = fifo\n");
        write_case("fifo_lacing.ini", "[cutting]\nlacing = fifo\n");
        write_case("fifo_compare.ini", "");
        snprintf(text, sizeof text, "[study]\ncase = fifo\n[parameter f]\nkey = inverter.f_ref_Hz\nvalues = 40\n");
        tk_write_file(dir, "fifo_study.ini", text);
        for (size_t i = 0; i < sizeof uses / sizeof uses[0]; i++) {
            char cmd[512];
            int rc;
            snprintf(cmd, sizeof cmd, "timeout 20 %s %s", bin, uses[i].args);
            rc = sh("%s", cmd, out, sizeof out);
            TK_CHECK(rc == 2 && strstr(out, "FIFO") && strstr(out, "not a regular file"), "%s: refused with the reason, exit 2 (got %d): %s",
                     uses[i].what, rc, out);
        }
    }
    /* "-": the case from standard input */
    {
        char cmd[1024];
        snprintf(cmd, sizeof cmd, "cd %s/data/r130 && %s simulate - --set run.duration_s=0.2 --quiet < startup.ini; echo rc=$?", cwd, bin);
        tk_run(cmd, out, sizeof out);
        TK_CHECK(strstr(out, "rc=0") != NULL, "'-' reads the case from standard input: %s", out);
    }
    /* outputs onto devices and FIFOs */
    {
        char cmd[1024];
        snprintf(cmd, sizeof cmd, "%s simulate %s/data/r130/startup.ini --set run.duration_s=0.2 --quiet --summary /dev/null --trace /dev/null; "
                 "echo rc=$?; test -c /dev/null && echo still-a-device; ls /dev/null.tmp 2>&1 | grep -c 'No such'", bin, cwd);
        tk_run(cmd, out, sizeof out);
        TK_CHECK(strstr(out, "rc=0") && strstr(out, "still-a-device") && strstr(out, "\n1\n"),
                 "--summary /dev/null and --trace /dev/null leave the device a device, no .tmp beside it: %s", out);
        snprintf(cmd, sizeof cmd, "cat fifo > from_fifo.json & timeout 20 %s simulate %s/data/r130/startup.ini --set run.duration_s=0.2 "
                 "--quiet --summary fifo; echo rc=$?; wait; test -p fifo && echo still-a-fifo; grep -c mean_motor_torque_Nm from_fifo.json",
                 bin, cwd);
        sh("%s", cmd, out, sizeof out);
        TK_CHECK(strstr(out, "rc=0") && strstr(out, "still-a-fifo") && strstr(out, "\n1\n"),
                 "--summary onto a FIFO is written through to its reader: %s", out);
    }
}

/* Issue 13, item 7: limits on includes (files, depth, bytes), keys and sections, each a clear
 * exit 2, and a loader that stays fast on large files. */
static void test_loader_limits(void)
{
    char out[8192], name[64], text[256], cmd[2048], cwd[512];
    double t0, t1;
    /* the include bomb: 31 files, each including the next one twice (2^30 loads) */
    for (int i = 0; i < 31; i++) {
        snprintf(name, sizeof name, "bomb%d.ini", i);
        if (i < 30)
            snprintf(text, sizeof text, "include = bomb%d.ini, bomb%d.ini\n[s%d]\nk = 1\n", i + 1, i + 1, i);
        else
            snprintf(text, sizeof text, "[leaf]\nk = 1\n");
        tk_write_file(dir, name, text);
    }
    snprintf(cmd, sizeof cmd, "timeout 20 %s simulate bomb0.ini", bin);
    TK_CHECK(sh("%s", cmd, out, sizeof out) == 2 && strstr(out, "more than 256 files"), "the include bomb is stopped at 256 files: %s", out);
    /* 160k keys in one section, then 1M + 1 keys, 100k + 1 sections, 64 MiB of includes */
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(cmd, sizeof cmd, "awk 'BEGIN { print \"include = %s/data/r130/startup.ini\"; print \"[run]\"; for (i = 0; i < 160000; i++) "
             "print \"k\" i \" = 1\" }' > keys.ini; "
             "awk 'BEGIN { print \"[run]\"; for (i = 0; i <= 1000000; i++) print \"k\" i \" = 1\" }' > toomany.ini; "
             "awk 'BEGIN { for (i = 0; i <= 100000; i++) print \"[s\" i \"]\" }' > sections.ini; "
             "awk 'BEGIN { s = \";\"; for (i = 0; i < 4000; i++) s = s \"x\"; for (i = 0; i < 3900; i++) print s }' > big.ini; "
             "echo 'include = big.ini, big.ini, big.ini, big.ini, big.ini' > huge.ini; "
             "awk 'BEGIN { print \"include = %s/data/r130/startup.ini\"; c = \" ; \"; for (i = 0; i < 18; i++) c = c \"comment \"; "
             "for (s = 0; s < 100; s++) { print \"[sec\" s \"]\"; for (i = 0; i < 1000; i++) print \"key\" i \" = \" i c } }' "
             "> sixteen.ini; ls -l sixteen.ini", cwd, cwd);
    sh("%s", cmd, out, sizeof out);
    {
        static const struct { const char *file, *expect; } lim[] = {
            {"keys.ini", "unknown key"}, {"toomany.ini", "more than 1000000 keys"}, {"sections.ini", "more than 100000 sections"},
            {"huge.ini", "over 64 MiB"}, {"sixteen.ini", "unknown key 'key0' in section [sec0]"},
        };
        for (size_t i = 0; i < sizeof lim / sizeof lim[0]; i++) {
            struct timespec a, b;
            int rc;
            snprintf(cmd, sizeof cmd, "timeout 60 %s simulate %s", bin, lim[i].file);
            clock_gettime(CLOCK_MONOTONIC, &a);
            rc = sh("%s", cmd, out, sizeof out);
            clock_gettime(CLOCK_MONOTONIC, &b);
            t0 = (double)a.tv_sec + 1e-9 * (double)a.tv_nsec;
            t1 = (double)b.tv_sec + 1e-9 * (double)b.tv_nsec;
            TK_CHECK(rc == 2 && strstr(out, lim[i].expect) && strstr(out, lim[i].file), "%s: exit 2 saying '%s' (got %d): %.300s", lim[i].file,
                     lim[i].expect, rc, out);
            /* the load time is a figure, not a pass mark (shared, sanitized machines): the
             * timeout above bounds a hang; a 16 MiB case loads in well under a second */
            printf("  %s read and refused in %.2f s\n", lim[i].file, t1 - t0);
        }
    }
}

/* Counts the fields of one CSV line (quotes respected). */
static int csv_fields(const char *line)
{
    int n = 1, quoted = 0;
    for (; *line && (*line != '\n' || quoted); line++)
        if (*line == '"')
            quoted = !quoted;
        else if (*line == ',' && !quoted)
            n++;
    return n;
}

/* Issue 13, item 5: element names with a quote or a backslash give a summary JSON that parses
 * and a trace header with as many fields as its rows. */
static void test_escaping(void)
{
    char out[65536], cwd[512], text[1024];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(text, sizeof text, "include = %s/data/r130/startup.ini\n[inertia X\"\\y]\nJ = 0.01\n[shaft S\"\\z]\nbetween = G2, X\"\\y\n"
             "k = 1e5\nc = 1\n", cwd);
    tk_write_file(dir, "escape.ini", text);
    sh("%s simulate escape.ini --set run.duration_s=0.01 --quiet --summary esc.json --trace esc.csv && cat esc.json", bin, out, sizeof out);
    TK_CHECK(strstr(out, "\"torque_S\\\"\\\\z_Nm\": {") != NULL, "the element's name is escaped in the JSON: %.2000s", out);
    sh("head -2 esc.csv", "", out, sizeof out);
    {
        char *second = strchr(out, '\n');
        TK_CHECK(second && csv_fields(out) == csv_fields(second + 1) && strstr(out, "\"torque_S\"\"\\z_Nm\""),
                 "trace header quoted, as many fields as a row: %.3000s", out);
    }
    /* fit-motor --csv: a refused motor has blank cells, not the zeros of a perfect fit */
    tk_write_file(dir, "motors.csv", "FL_Slip,FL_Eff,FL_PF,T_b / T_n,T_LR / T_n,I_LR / I_n,kW\n0.066666667,0.615,0.54,2.12,1.92,3,0.37\n"
                                     "0.05,1.5,0.58,2.1,1.9,3.5,1.5\n");
    sh("%s fit-motor --csv motors.csv --out fits.csv >/dev/null; echo rc=$?; tail -1 fits.csv", bin, out, sizeof out);
    TK_CHECK(strncmp(out, "rc=3\n", 5) == 0, "a batch with a refused motor exits 3: %s", out);
    memmove(out, out + 5, strlen(out + 5) + 1);
    TK_CHECK(strncmp(out, "2,,,,,,,,,,,,,,,,", 17) == 0 && strstr(out, ",-1,"), "the refused motor's row is blank: %s", out);
}

/* Issue 13, item 11: SIGINT and SIGTERM during a traced run leave no F.tmp and the old F. */
static void test_signals(void)
{
    static const char *const sigs[] = {"INT", "TERM"};
    char out[4096], cmd[1024], cwd[512];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    for (int i = 0; i < 2; i++) {
        tk_write_file(dir, "sig_trace.csv", "old\n");
        snprintf(cmd, sizeof cmd, "timeout -s %s 0.5 %s simulate %s/data/r130/cutting.ini --set run.duration_s=600 --quiet --trace sig_trace.csv "
                 "--summary sig.json; echo rc=$?; ls sig_trace.csv.tmp sig.json.tmp 2>&1 | grep -c 'No such'; cat sig_trace.csv",
                 sigs[i], bin, cwd);
        sh("%s", cmd, out, sizeof out);
        TK_CHECK(strstr(out, "\n2\nold\n") != NULL && !strstr(out, "rc=0"), "SIG%s: no temporary files left, the old trace kept: %s", sigs[i], out);
    }
}

/* Issue 13, item 4: a run whose energy balance fails, or whose head stalls, is a warning (exit 3)
 * the JSON shows;
 * absurd values are refused with the bound named. */
static void test_checks(void)
{
    char out[65536], cwd[512], cmd[1024];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(cmd, sizeof cmd, "%s simulate %s/data/r130/cutting.ini --set run.duration_s=3 --set checks.energy_balance_tol=1e-9 --quiet "
             "--summary -; echo rc=$?", bin, cwd);
    sh("%s", cmd, out, sizeof out);
    TK_CHECK(strstr(out, "rc=3") && strstr(out, "\"warning\": \"energy balance off by") && strstr(out, "\"status\": \"ok\""),
             "a failed balance check: exit 3, the warning in the JSON: %.600s", out);
    /* a stalled head: tripped by its inverter (a failed run, 1), or with the trip off a warning */
    snprintf(cmd, sizeof cmd, "%s simulate %s/data/r130/cutting.ini --set run.duration_s=4 --set rock.rc_MPa=120 --set inverter.f_ref_Hz=5 "
             "--set 'current limit.enabled=off' --quiet --summary -; echo rc=$?", bin, cwd);
    sh("%s", cmd, out, sizeof out);
    TK_CHECK(strstr(out, "rc=1") && strstr(out, "tripped"), "a stalled drive trips: a failed run, never ok: %.600s", out);
    snprintf(cmd, sizeof cmd, "%s simulate %s/data/r130/cutting.ini --set run.duration_s=4 --set rock.rc_MPa=120 --set inverter.f_ref_Hz=5 "
             "--set 'current limit.enabled=off' --set trip.enabled=off --quiet --summary -; echo rc=$?", bin, cwd);
    sh("%s", cmd, out, sizeof out);
    TK_CHECK(strstr(out, "rc=3") && strstr(out, "\"warning\": \"stalled: the mean head speed while cutting"),
             "a stalled head without the trip is a warning, never ok: %.600s", out);
    snprintf(cmd, sizeof cmd, "%s simulate %s/data/r130/cutting.ini --set run.duration_s=3 --quiet --summary -; echo rc=$?", bin, cwd);
    sh("%s", cmd, out, sizeof out);
    TK_CHECK(strstr(out, "rc=0") && strstr(out, "\"warning\": \"\""), "the shipped case balances: %.300s", out);
    {
        static const struct { const char *set, *expect; } absurd[] = {
            {"rock.rc_MPa=1e9", "section [rock] key 'rc_MPa': 1e+09 is outside the plausible range 0.5 .. 400"},
            {"'mesh 12.ratio=1e-12'", "section [mesh 12] key 'ratio': 1e-12 is outside the plausible range 0.001 .. 1000"},
        };
        for (size_t i = 0; i < sizeof absurd / sizeof absurd[0]; i++) {
            snprintf(cmd, sizeof cmd, "timeout 60 %s simulate %s/data/r130/cutting.ini --set %s --quiet; echo rc=$?", bin, cwd, absurd[i].set);
            sh("%s", cmd, out, sizeof out);
            TK_CHECK(strstr(out, "rc=2") && strstr(out, absurd[i].expect), "--set %s: refused, the bound named: %s", absurd[i].set, out);
        }
    }
}

/* Issue 15, item 3: every command's --help (usage, options, exit statuses, an example), the
 * nearest option named for a misspelt one, the options --help documents are the ones the parser
 * takes, and the man page and the bash completion generated from the same table. */
/* The naming rule's renames through the command line: a case and --set in former names run as in
 * the names now, to the bit, with a note naming each former name. */
static void test_former_names(void)
{
    char cmd[8192], out[16384], cwd[1024];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(cmd, sizeof cmd, "cd %s && printf 'include = %s/data/r130/cutting.ini\\n[rock]\\nrc = 60\\n' > old.ini && "
             "%s simulate old.ini --set run.duration_s=3 --set inverter.f_ref=45 --quiet --summary old.json 2> old.err && "
             "%s simulate %s/data/r130/cutting.ini --set run.duration_s=3 --set inverter.f_ref_Hz=45 --set rock.rc_MPa=60 --quiet "
             "--summary new.json && grep -v wall_s old.json > a && grep -v wall_s new.json > b && cmp a b && cat old.err",
             dir, cwd, bin, bin, cwd);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0 && strstr(out, "note: old.ini:3: section [rock] key 'rc' is now 'rc_MPa'") &&
                 strstr(out, "note: --set: section [inverter] key 'f_ref' is now 'f_ref_Hz'"),
             "former names run as the names now, each noted: %s", out);
}

static void test_help(void)
{
    static const char *const built[] = {"simulate", "bench", "fit-motor", "sweep", "optimise", "params", "init", "version", "help"};
    static const char *const all[] = {"simulate", "bench", "fit-motor", "sweep", "optimise", "init", "params", "version", "help"};
    static char out[65536], again[65536];
    char cmd[4096];
    int rc;
    rc = sh("%s --help", bin, out, sizeof out);
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
        char line[64];
        snprintf(line, sizeof line, "\n  %s ", all[i]);
        TK_CHECK(rc == 0 && strstr(out, line), "cutdrive --help (exit 0, got %d) lists %s: %.2000s", rc, all[i], out);
    }
    for (size_t i = 0; i < sizeof built / sizeof built[0]; i++) {
        char usage[64];
        snprintf(cmd, sizeof cmd, "%s %s --help 2>/dev/null", bin, built[i]);
        rc = tk_run(cmd, out, sizeof out);
        snprintf(usage, sizeof usage, "usage: cutdrive %s", built[i]);
        TK_CHECK(rc == 0 && strncmp(out, usage, strlen(usage)) == 0 && strstr(out, "\noptions:\n") && strstr(out, "  -h, --help\n") &&
                 strstr(out, "\nexit status:\n  0  ") && strstr(out, "\nexample") && strstr(out, "\n  cutdrive "),
                 "%s --help: exit 0 (got %d), usage, options, exit status, an example, on stdout: %.1500s", built[i], rc, out);
        snprintf(cmd, sizeof cmd, "%s help %s", bin, built[i]);
        tk_run(cmd, again, sizeof again);
        TK_CHECK(strcmp(out, again) == 0, "cutdrive help %s says what %s --help says", built[i], built[i]);
        /* every option the help documents is one the parser takes: "  --name [VALUE]" lines; with
         * a value of 1 it is either accepted (then --help stops it, 0) or its value refused by name */
        for (const char *l = strstr(out, "\n  --"); l; l = strstr(l + 1, "\n  --")) {
            int len = (int)strcspn(l + 3, " \n"), takes_value = l[3 + len] == ' ';
            snprintf(cmd, sizeof cmd, "%s %s %.*s %s --help 2>&1 >/dev/null", bin, built[i], len, l + 3, takes_value ? "1" : "");
            rc = tk_run(cmd, again, sizeof again);
            TK_CHECK(!strstr(again, "unknown option") && (rc == 0 || strstr(again, "needs")), "%s: the documented %.*s is parsed (%s: %s)",
                     built[i], len, l + 3, cmd, again);
        }
    }
    rc = sh("%s help init && %s help params", bin, out, sizeof out);
    TK_CHECK(rc == 0 && strstr(out, "usage: cutdrive init machine-a|machine-b DIR") && strstr(out, "usage: cutdrive params CASE.ini"),
             "help init, help params: %s", out);

    /* misspelt options: the nearest one named, exit 2 */
    {
        static const struct { const char *args, *expect; } typos[] = {
            {"simulate --sumary", "cutdrive simulate: unknown option '--sumary' (did you mean '--summary'?)"},
            {"simulate x.ini --trace-colums a", "(did you mean '--trace-columns'?)"},
            {"simulate x.ini --tarce t.csv", "(did you mean '--trace'?)"},
            {"bench x.ini --repaet 3", "cutdrive bench: unknown option '--repaet' (did you mean '--repeat'?)"},
            {"fit-motor m.ini --curvs c.csv", "(did you mean '--curves'?)"},
            {"sweep s.ini --out o --fersh", "cutdrive sweep: unknown option '--fersh' (did you mean '--fresh'?)"},
            {"optimise speed s.ini --out o --treads 2", "(did you mean '--threads'?)"},
            {"optimise sped s.ini --out o", "cutdrive optimise: unknown problem 'sped' (did you mean 'speed'?)"},
            {"help --mna", "(did you mean '--man'?)"},
            {"version --hlep", "(did you mean '--help'?)"},
            {"init machine-a d --forse", "(did you mean '--force'?)"},
            {"params c.ini --formt md", "(did you mean '--format'?)"},
            {"simualte x.ini", "cutdrive: unknown command 'simualte' (did you mean 'simulate'?)"},
            {"fit-moter x.ini", "(did you mean 'fit-motor'?)"},
            {"simulate x.ini --summary=s.json", "(the value is the next argument: '--summary s.json')"},
            {"simulate x.ini --summary", "option '--summary' needs a value: --summary FILE|-"},
        };
        for (size_t i = 0; i < sizeof typos / sizeof typos[0]; i++)
            expect_error(typos[i].args, typos[i].expect, NULL, typos[i].args);
        /* nothing near: no guess */
        snprintf(cmd, sizeof cmd, "%s simulate x.ini --xyz 2>&1", bin);
        rc = tk_run(cmd, out, sizeof out);
        TK_CHECK(rc == 2 && !strstr(out, "did you mean") && strstr(out, "cutdrive simulate --help"), "--xyz: no guess, the help named: %s", out);
        expect_error("frobnicate", "unknown command 'frobnicate' (the commands: cutdrive help)", NULL, "an unknown command, nothing near");
    }
    /* bench beside a baseline (issue 20): its options need --baseline; a baseline that does not
     * run is a line of the figures, not a failure of the bench */
    expect_error("bench x.ini --out o/cmp", "--out, --baseline-dir and --baseline-only need --baseline", NULL, "bench --out alone");
    expect_error("bench x.ini --baseline-only", "need --baseline", NULL, "bench --baseline-only alone");
    snprintf(cmd, sizeof cmd, "%s bench data/r130/startup.ini --baseline /nonexistent/cutdrive --baseline-only --repeat 1 2>&1", bin);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 0 && strstr(out, "baseline /nonexistent/cutdrive: its run of data/r130/startup.ini in . failed") &&
                 strstr(out, "default settings"),
             "bench with a baseline that does not run: exit 0 and the reason: %s", out);

    /* the man page: generated at build time, the same as the program writes, well-formed troff */
    {
        char path[1024], *built_page;
        const char *slash = strrchr(bin, '/');
        snprintf(path, sizeof path, "%.*s/cutdrive.1", slash ? (int)(slash - bin) : 1, slash ? bin : ".");
        built_page = tk_read_file(path);
        snprintf(cmd, sizeof cmd, "%s help --man", bin);
        rc = tk_run(cmd, out, sizeof out);
        TK_CHECK(rc == 0 && built_page && strcmp(out, built_page) == 0, "the build's %s is what help --man writes", path);
        TK_CHECK(strstr(out, "\n.TH CUTDRIVE 1 ") && strstr(out, "\n.SH SYNOPSIS\n") && strstr(out, "\n.SS simulate\n") &&
                 strstr(out, "\\-\\-trace\\-columns") && strstr(out, "\n.SH EXIT STATUS\n"), "the man page's sections: %.600s", out);
        for (const char *c = out; *c; c++)
            if ((unsigned char)*c > 126) {
                TK_CHECK(0, "the man page is ASCII (troff input): byte %d", (int)(c - out));
                break;
            }
        free(built_page);
        snprintf(cmd, sizeof cmd, "if command -v groff >/dev/null; then groff -man -Tutf8 -ww -z %s 2>&1 && echo groff-ok; "
                 "else echo no-groff; fi", path);
        tk_run(cmd, out, sizeof out);
        TK_CHECK(strcmp(out, "groff-ok\n") == 0 || strcmp(out, "no-groff\n") == 0, "groff reads the man page without a warning: %s", out);
        printf("  man page: %s", out);
    }

    /* the bash completion: a command, an option, a case file, the words of optimise and the
     * signal names of the case on the line (after --set K=V, which bash splits at '=') */
    {
        char cwd[512], *script_built, path[1024];
        const char *slash = strrchr(bin, '/');
        TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
        snprintf(cmd, sizeof cmd, "%s help --bash-completion > %s/completion.bash", bin, dir);
        TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "help --bash-completion exits 0");
        snprintf(path, sizeof path, "%.*s/cutdrive.bash-completion", slash ? (int)(slash - bin) : 1, slash ? bin : ".");
        script_built = tk_read_file(path);
        snprintf(path, sizeof path, "%s/completion.bash", dir);
        {
            char *script = tk_read_file(path);
            TK_CHECK(script && script_built && strcmp(script, script_built) == 0, "the build's completion is what the program writes");
            free(script);
        }
        free(script_built);
        snprintf(cmd, sizeof cmd,
                 "cd %s && bash -c 'source %s/completion.bash; complete -p cutdrive >/dev/null || echo not-registered\n"
                 "t() { COMP_WORDS=(\"$@\"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); COMPREPLY=(); _cutdrive; echo \"${COMPREPLY[*]}\"; }\n"
                 "t %s sim\n"
                 "t %s simulate data/r130/startup.ini --sum\n"
                 "t %s simulate data/r130/startup.i\n"
                 "t %s simulate data/r130/startup.ini --set run.duration_s = 1 --trace t.csv --trace-columns ia,head_sp\n"
                 "t %s optimise hy\n"
                 "t %s simulate --trace-every\n"
                 "t %s help fit\n' 2>&1",
                 cwd, dir, bin, bin, bin, bin, bin, bin, bin);
        tk_run(cmd, out, sizeof out);
        TK_CHECK(strcmp(out, "simulate\n--summary\ndata/r130/startup.ini\nia,head_speed ia,head_speed_set\nhybrid\n--trace-every\nfit-motor\n") == 0,
                 "completions: a command, an option, a case, signal names after a comma, a problem, an option, a topic: '%s'", out);
    }
}

int main(void)
{
    char cmd[2048], out[65536];
    int rc;
    bin = getenv("CUTDRIVE_BIN");
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    snprintf(dir, sizeof dir, "/tmp/cutdrive_cli_XXXXXX");
    TK_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    test_former_names();

    write_case("unknown_key.ini", "[rock]\nrcc = 55\n");
    expect_error("simulate unknown_key.ini", "unknown_key.ini:3", "rcc", "unknown key");
    write_case("non_numeric.ini", "[rock]\nrc = hard\n");
    expect_error("simulate non_numeric.ini", "non_numeric.ini:3", "rc", "non-numeric value");
    write_case("units.ini", "[rock]\nrc = 55 MPa\n");
    expect_error("simulate units.ini", "units.ini:3", "rc", "value with a unit");
    write_case("neg_inertia.ini", "[inertia G1]\nJ = -100\n");
    expect_error("simulate neg_inertia.ini", "neg_inertia.ini:3", "'J_kg_m2'", "negative inertia");
    write_case("no_lacing.ini", "[cutting]\nlacing = missing.csv\n");
    expect_error("simulate no_lacing.ini", "missing.csv", NULL, "missing lacing file");
    expect_error("simulate does_not_exist.ini", "does_not_exist.ini", NULL, "missing case file");
    write_case("bad_rtol.ini", "[solver]\nrtol = 5\n");
    expect_error("simulate bad_rtol.ini", "bad_rtol.ini:3", "rtol", "tolerance out of range");
    {
        char args[1024];
        snprintf(args, sizeof args, "simulate %s/data/r130/cutting.ini --set rock.rc_MPa=abc", getcwd(out, 4096));
        expect_error(args, "--set", "rc", "bad override");
    }
    expect_error("frobnicate", "unknown command", NULL, "unknown sub-command");

    /* the bad-input table of the README: each gives file, line and key, and exit status 2 */
    tk_write_file(dir, "empty.ini", "");
    expect_error("simulate empty.ini", "empty.ini", NULL, "empty file");
    tk_write_file(dir, "garbage.ini", "\x7f" "ELF\x01\x02\x03\xff\xfe binary garbage\n");
    expect_error("simulate garbage.ini", "garbage.ini:1", NULL, "binary garbage");
    {
        static char text[8192];
        memset(text, 'x', sizeof text - 2);
        memcpy(text, "[run]\nduration_s = 1", strlen("[run]\nduration_s = 1"));
        text[sizeof text - 2] = '\n';
        text[sizeof text - 1] = '\0';
        tk_write_file(dir, "long.ini", text);
        expect_error("simulate long.ini", "long.ini:2", "long", "line longer than the parser's limit");
    }
    write_case("dup.ini", "[rock]\nrc = 50\nrc = 60\n");
    expect_error("simulate dup.ini", "dup.ini:4", "dup.ini:3", "duplicate key names both lines");
    write_case("unknown_section.ini", "[rocks]\nrc = 50\n");
    expect_error("simulate unknown_section.ini", "unknown_section.ini:3", "rocks", "unknown section");
    write_case("nan.ini", "[rock]\nrc = nan\n");
    expect_error("simulate nan.ini", "nan.ini:3", "rc", "NaN");
    write_case("inf.ini", "[rock]\nrc = inf\n");
    expect_error("simulate inf.ini", "inf.ini:3", "rc", "Inf");
    write_case("zero.ini", "[shaft MK]\nk = 0\n");
    expect_error("simulate zero.ini", "zero.ini:3", "'k_Nm_per_rad'", "zero stiffness");
    write_case("comma.ini", "[rock]\nrc = 5,5\n");
    expect_error("simulate comma.ini", "comma.ini:3", "rc", "comma decimal");
    write_case("disconnected.ini", "[inertia X]\nJ = 1\n");
    expect_error("simulate disconnected.ini", "disconnected", "'X'", "disconnected drivetrain");
    write_case("loop.ini", "[mesh 45a]\nratio = 3.1\n");
    expect_error("simulate loop.ini", "loop", "45", "gear loop whose ratios do not multiply to one");
    write_case("ratio0.ini", "[mesh 12]\nratio = 0\n");
    expect_error("simulate ratio0.ini", "ratio0.ini:3", "ratio", "gear ratio of zero");
    write_case("hmin.ini", "[solver]\nhmin_s = 1\nhmax_s = 0.1\n");
    expect_error("simulate hmin.ini", "hmin.ini:3", "hmin_s", "hmin above hmax");
    write_case("devzero.ini", "[cutting]\nlacing = /dev/zero\n");
    expect_error("simulate devzero.ini", "/dev/zero", "character device, not a regular file", "a device file as lacing is refused, not read forever");
    tk_write_file(dir, "devzero_inc.ini", "include = /dev/zero\n");
    expect_error("simulate devzero_inc.ini", "devzero_inc.ini:1", "not a regular file", "a device file as include is refused");
    write_case("method.ini", "[solver]\nmethod = rk4\n");
    expect_error("simulate method.ini", "method.ini:3", "bdf", "unknown solver method lists the choices");
    write_case("table.ini", "[solver]\nmethod = esdirk\nesdirk_table = RK4\n");
    expect_error("simulate table.ini", "table.ini:4", "ESDIRK547L2SA2_7_4_5", "unknown ESDIRK table lists the choices");
    write_case("esdirk_band.ini", "[solver]\nmethod = esdirk\nlinear_solver = band\nband_width = 4\n");
    expect_error("simulate esdirk_band.ini", "esdirk_band.ini:4", "sparse or dense", "esdirk with the band solver");

    /* a short run: JSON summary on stdout with the A5 keys */
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/cutting.ini --set run.duration_s=3 --summary - 2>/dev/null", bin);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 0, "short run exits 0 (%d)", rc);
    {
        const char *keys[] = {"mean_motor_torque_Nm", "peak_motor_torque_Nm", "amplitude_motor_torque_Nm",
                              "mean_rotor_speed_rad_s", "amplitude_rotor_speed_rad_s", "mean_head_speed_rad_s",
                              "mean_rms_current_A", "peak_rms_current_A", "peak_phase_current_A",
                              "mean_electrical_power_W", "mean_mechanical_power_W", "efficiency",
                              "specific_energy_kWh_m3", "startup_time_s", "steps", "rhs_evals", "wall_s"};
        for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
            char quoted[96];
            snprintf(quoted, sizeof quoted, "\"%s\":", keys[i]);
            TK_CHECK(strstr(out, quoted) != NULL, "summary has key %s", keys[i]);
        }
        TK_CHECK(strstr(out, "nan") == NULL, "no nan in JSON (null instead)");
    }
    /* trace: selected columns, decimated */
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/startup.ini --set run.duration_s=0.1 --quiet --trace %s/t.csv "
             "--trace-columns motor_torque,ia --trace-every 10 && head -1 %s/t.csv && wc -l < %s/t.csv", bin, dir, dir, dir);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 0 && strstr(out, "t_s,motor_torque_Nm,ia_A") != NULL, "trace header: %s", out);
    TK_CHECK(strstr(out, "\n102") != NULL, "1001 samples, every 10th (101) plus the header = 102 lines: %s", out);
    /* the trace's own header names select the same columns (issue 15) */
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/startup.ini --set run.duration_s=0.01 --quiet --trace %s/t.csv "
             "--trace-columns head_speed_rad_s,motor_torque,ia_A && head -1 %s/t.csv", bin, dir, dir);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 0 && strcmp(out, "t_s,head_speed_rad_s,motor_torque_Nm,ia_A\n") == 0, "header names as trace columns: %s", out);
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/startup.ini --trace %s/t.csv --trace-columns head_sped_rad_s 2>&1", bin, dir);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 2 && strstr(out, "did you mean 'head_speed_rad_s'?"), "a misspelt column: the nearest named: %s", out);
    /* --trace-columns and --trace-every without a trace: a usage error, not ignored */
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/startup.ini --trace-columns ia 2>&1", bin);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 2 && strstr(out, "--trace-columns needs --trace FILE"), "--trace-columns without --trace: exit 2, saying so: %s", out);
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/startup.ini --trace-every 5 2>&1", bin);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 2 && strstr(out, "--trace-every needs --trace FILE"), "--trace-every without --trace: exit 2, saying so: %s", out);
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/startup.ini --trace %s/t.csv --trace-columns nosuch 2>&1", bin, dir);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 2 && strstr(out, "nosuch") && strstr(out, "--list-signals") && !strstr(out, "cutdrive signals"),
             "unknown trace column: bad input (2) before the run, naming the column and a command that exists: %s", out);

    /* a run that exhausts its step budget: exit 1, the reason in the summary, the trace kept
     * up to the failure and closed with the reason */
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/cutting.ini --set solver.step_budget=300 --quiet "
             "--summary %s/f.json --trace %s/f.csv; echo rc=$?; grep status %s/f.json; tail -1 %s/f.csv",
             bin, dir, dir, dir, dir);
    tk_run(cmd, out, sizeof out);
    TK_CHECK(strstr(out, "rc=1") != NULL, "budget exhausted: exit status 1: %s", out);
    TK_CHECK(strstr(out, "\"status\": \"budget exceeded\"") != NULL, "summary records the status: %s", out);
    TK_CHECK(strstr(out, "# run failed: step budget exceeded") != NULL, "trace ends with the reason: %s", out);

    /* solver failures: a clear status, exit 1, never a hang */
    {
        static const struct { const char *set, *needle; } fails[] = {
            {"solver.max_steps=2", "ARK_TOO_MUCH_WORK"}, /* the shipped esdirk: under one step per sample */
            {"solver.hmin_s=2e-3", "ARK_ERR_FAILURE"},
            {"solver.method=bdf --set solver.max_steps=10", "CV_TOO_MUCH_WORK"},
            {"solver.method=bdf --set solver.hmin_s=2e-3", "CV_ERR_FAILURE"},
            /* (an absurd inertia, J = 1e-300, is now refused by the plausibility bounds) */
            {"'load step.head_torque_Nm=1e308' --set 'load step.start_s=0.1'", "not finite"},
            {"solver.wall_budget_s=0.002", "wall-time budget"},
        };
        for (size_t i = 0; i < sizeof fails / sizeof fails[0]; i++) {
            snprintf(cmd, sizeof cmd, "timeout 60 %s simulate data/r130/cutting.ini --set %s --quiet 2>&1; echo rc=$?", bin,
                     fails[i].set);
            tk_run(cmd, out, sizeof out);
            TK_CHECK(strstr(out, "rc=1") != NULL && strstr(out, fails[i].needle) != NULL,
                     "--set %s fails with exit 1 and says '%s': %s", fails[i].set, fails[i].needle, out);
        }
    }

    /* an interrupted run leaves the old output files, never half-written ones */
    tk_write_file(dir, "old_trace.csv", "old trace\n");
    tk_write_file(dir, "old_summary.json", "{\"old\": true}\n");
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/cutting.ini --set run.duration_s=600 --quiet --trace %s/old_trace.csv "
             "--summary %s/old_summary.json & pid=$!; sleep 0.3; kill -9 $pid; wait $pid 2>/dev/null; "
             "cat %s/old_trace.csv %s/old_summary.json", bin, dir, dir, dir, dir);
    tk_run(cmd, out, sizeof out);
    TK_CHECK(strcmp(out, "old trace\n{\"old\": true}\n") == 0, "killed mid-run: the old files are intact: '%.200s'", out);

    test_non_regular_files();
    test_loader_limits();
    test_escaping();
    test_signals();
    test_checks();
    test_help();

    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    tk_run(cmd, out, sizeof out);
    return tk_finish();
}
