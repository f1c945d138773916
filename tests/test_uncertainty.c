/* test_uncertainty: `cutdrive uncertainty` (studies/cmd_uncertainty.c) through the command line.
 *   - The shipped example (studies/examples/uncertainty_rock.ini) exits 0 and writes the tables
 *     with the columns docs/studies.md documents, their provenance and one row per run / figure;
 *     on 1 and on 2 threads the four files are the same bytes. Its indices make physical sense:
 *     the cutting output depends on the slewing speed alone, the specific energy on the rock.
 *   - Runs that fail (a drive tripped): exit 3, their status and reason in the samples table,
 *     statistics over the runs left saying how many, Sobol' indices refused with the reason.
 *   - A figure with no spread: indices refused as 0 / 0; a Latin hypercube without sensitivity.
 *   - Bad studies (docs/bad_inputs.md): exit 2 before anything runs, naming file, line and key. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "testkit.h"

static const char *bin;
static char dir[256];

/* The table's header line (the first line not starting with '#') and its row count. */
static int table(const char *text, char *head, size_t headlen)
{
    int n = -1;
    for (const char *line = text; line && *line;) {
        const char *next = strchr(line, '\n');
        if (line[0] != '#') {
            if (n < 0)
                snprintf(head, headlen, "%.*s", next ? (int)(next - line) : (int)strlen(line), line);
            n++;
        }
        line = next ? next + 1 : NULL;
    }
    return n;
}

/* The cell of column col (0-based, no quoted commas before it) in the row whose first cell is
 * first, as a number (NAN when absent or blank). */
static double cell(const char *text, const char *first, int col)
{
    char key[128];
    const char *row;
    snprintf(key, sizeof key, "\n%s,", first);
    if (!(row = strstr(text, key)))
        return NAN;
    row += strlen(key);
    for (int c = 1; c < col && row; c++) {
        row = strchr(row, ',');
        row = row ? row + 1 : NULL;
    }
    return row && *row != ',' ? strtod(row, NULL) : NAN;
}

static char *read_out(const char *sub, const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s/%s", dir, sub, name);
    return tk_read_file(path);
}

static const char samples_head[] = "run,sample,matrix,rock.rc_MPa,cutting.strength_cv,cutting.slew_speed_m_s,status,"
                                   "specific_energy_kWh_m3,mean_motor_torque_Nm,peak_motor_torque_Nm,mean_rms_current_A,output_m3_h";
static const char uncertainty_head[] =
    "figure,runs,mean,std,p5,p50,p95,min,max,ci95,S1_rock,S1_rock_lo,S1_rock_hi,ST_rock,ST_rock_lo,ST_rock_hi,S1_scatter,"
    "S1_scatter_lo,S1_scatter_hi,ST_scatter,ST_scatter_lo,ST_scatter_hi,S1_slewing,S1_slewing_lo,S1_slewing_hi,ST_slewing,"
    "ST_slewing_lo,ST_slewing_hi,note";

static void test_example(void)
{
    static const char *const files[] = {"samples.csv", "samples.md", "uncertainty.csv", "uncertainty.md"};
    char cmd[1024], out[8192], head[2048];
    char *samples, *uq;
    int rc;
    snprintf(cmd, sizeof cmd, "%s uncertainty studies/examples/uncertainty_rock.ini --out %s/t2 --threads 2 2>&1", bin, dir);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 0 && strstr(out, "320 runs") && strstr(out, "320 ok, 0 warning, 0 failed"), "the example: exit 0, 320 runs ok: %s", out);
    snprintf(cmd, sizeof cmd, "%s uncertainty studies/examples/uncertainty_rock.ini --out %s/t1 --threads 1 2>&1", bin, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "the example on 1 thread: exit 0: %s", out);
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char *a = read_out("t1", files[i]), *b = read_out("t2", files[i]);
        TK_CHECK(a && b && strcmp(a, b) == 0, "%s: the same bytes on 1 and 2 threads", files[i]);
        free(a), free(b);
    }
    samples = read_out("t2", "samples.csv");
    uq = read_out("t2", "uncertainty.csv");
    if (!samples || !uq) {
        TK_CHECK(0, "the example's tables are written");
        free(samples), free(uq);
        return;
    }
    TK_CHECK(table(samples, head, sizeof head) == 320 && strcmp(head, samples_head) == 0,
             "samples.csv: 320 rows, the documented columns\n  got      %s\n  expected %s", head, samples_head);
    TK_CHECK(table(uq, head, sizeof head) == 5 && strcmp(head, uncertainty_head) == 0,
             "uncertainty.csv: 5 rows, the documented columns\n  got      %s\n  expected %s", head, uncertainty_head);
    TK_CHECK(strstr(samples, "# cutdrive ") == samples && strstr(samples, "# resolved parameters of the base case:") &&
                 strstr(samples, "# input rock: rock.rc_MPa ~ lognormal: mean 55, cv 0.2") && strstr(uq, "# design: Sobol' points 64..127") &&
                 strstr(uq, "Jansen 1999"),
             "both tables start with their provenance: program, design, inputs, estimators, the base case's parameters");
    TK_CHECK(strstr(samples, "\n0,0,A,36.383968,0.51953125,0.0540052106,ok,") && strstr(samples, "\n1,0,AB(rock),65.4566316,0.51953125,") &&
                 strstr(samples, "\n4,0,B,65.4566316,0.59453125,0.049437293,ok,") && strstr(samples, "\n6,1,AB(rock),"),
             "samples: each sample's runs A, AB(NAME).., B in order, AB(NAME) A with NAME's value from B");
    /* columns by position: the header was checked above, and no quoted cell comes before them */
    TK_CHECK(cell(uq, "specific_energy_kWh_m3", 1) == 128 && cell(uq, "specific_energy_kWh_m3", 4) <= cell(uq, "specific_energy_kWh_m3", 5) &&
                 cell(uq, "specific_energy_kWh_m3", 5) <= cell(uq, "specific_energy_kWh_m3", 6) &&
                 cell(uq, "specific_energy_kWh_m3", 7) <= cell(uq, "specific_energy_kWh_m3", 4),
             "uncertainty: statistics over the 128 runs of A and B, min <= p5 <= p50 <= p95");
    /* the cutting output is web x height x slewing speed: no index of the rock or its scatter */
    TK_CHECK(cell(uq, "output_m3_h", 10) == 0 && cell(uq, "output_m3_h", 13) == 0 && cell(uq, "output_m3_h", 16) == 0 &&
                 cell(uq, "output_m3_h", 25) > 0.8,
             "output_m3_h: S1 and ST of rock and scatter 0, ST of the slewing speed %g", cell(uq, "output_m3_h", 25));
    TK_CHECK(cell(uq, "specific_energy_kWh_m3", 13) > 0.8 && cell(uq, "specific_energy_kWh_m3", 19) < 0.1 &&
                 cell(uq, "specific_energy_kWh_m3", 14) <= cell(uq, "specific_energy_kWh_m3", 13) &&
                 cell(uq, "specific_energy_kWh_m3", 13) <= cell(uq, "specific_energy_kWh_m3", 15),
             "specific energy: the rock's ST %g (in its interval), the scatter's %g", cell(uq, "specific_energy_kWh_m3", 13),
             cell(uq, "specific_energy_kWh_m3", 19));
    free(samples), free(uq);
    {
        char *md = read_out("t2", "uncertainty.md");
        TK_CHECK(md && strstr(md, "## studies/examples/uncertainty_rock.ini") && strstr(md, "| figure | runs | mean |") && strstr(md, "|---|"),
                 "uncertainty.md: the Markdown table");
        free(md);
    }
}

static const char base[] = "[study]\ncase = %s/data/r130/cutting.ini\nset = run.duration_s=3.5%s\nmetrics = %s\n";

/* Writes DIR/NAME.ini: the base study (extra set overrides, metrics) and body. */
static void study(const char *name, const char *set, const char *metrics, const char *body)
{
    char cwd[1024], text[4096], file[128];
    TK_CHECK(getcwd(cwd, sizeof cwd) != NULL, "getcwd");
    snprintf(text, sizeof text, base, cwd, set, metrics);
    snprintf(text + strlen(text), sizeof text - strlen(text), "%s", body);
    snprintf(file, sizeof file, "%s.ini", name);
    tk_write_file(dir, file, text);
}

static int run_study(const char *name, char *out, size_t len)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "cd %s && %s uncertainty %s.ini --out %s_out --threads 2 2>&1", dir, bin, name, name);
    return tk_run(cmd, out, len);
}

/* A drive that trips in some runs: exit 3, the reasons in the samples, the indices refused. */
static void test_failed_runs(void)
{
    char out[8192], head[2048];
    char *samples, *uq;
    int rc;
    study("trips", "; trip.time_s=0.05", "specific_energy_kWh_m3, output_m3_h",
          "[uncertain trip]\nkey = trip.speed_fraction\ndistribution = uniform\nmin = 0.5\nmax = 0.9\n"
          "[uncertain rock]\nkey = rock.rc_MPa\ndistribution = lognormal\nmean = 55\ncv = 0.2\n[sampling]\nsamples = 8\nsensitivity = on\n");
    rc = run_study("trips", out, sizeof out);
    TK_CHECK(rc == 3 && strstr(out, "32 runs") && strstr(out, "20 failed"), "tripped runs: exit 3, counted: %s", out);
    samples = read_out("trips_out", "samples.csv");
    uq = read_out("trips_out", "uncertainty.csv");
    TK_CHECK(samples && strstr(samples, "\n1,0,AB(trip),0.875,48.9561242,\"failed: tripped, tripped at t = 0.05 s: the head turned below 0.875") &&
                 strstr(samples, " time_s)\",,\n") && strstr(samples, "\n0,0,A,0.575,48.9561242,ok,19.62"),
             "samples: a failed run's status and reason, its figures blank; the others' figures");
    TK_CHECK(uq && table(uq, head, sizeof head) == 2 &&
                 strstr(uq, "\nspecific_energy_kWh_m3,6,") && strstr(uq, "statistics over 6 of the 16 runs: 10 did not run ok (runs 3, 4, 7, 8, 11, 12, ...), left out") &&
                 strstr(uq, ",,,,,,,,,,,,,\"statistics over") &&
                 strstr(uq, "Sobol' indices refused: 20 of the design's 32 runs did not run ok (runs 1, 3, 4, 5, 6, 7, ...): indices over the "
                            "runs left would be wrong"),
             "uncertainty: statistics say how many runs they are over, the indices are blank and refused: %s", uq ? uq : "(none)");
    free(samples), free(uq);
}

/* A figure with no spread over the design: its indices are 0 / 0; a Latin hypercube without
 * sensitivity: N runs, no index columns. */
static void test_no_spread_and_lhs(void)
{
    static const char rock[] = "[uncertain rock]\nkey = rock.rc_MPa\ndistribution = normal\nmean = 55\nsd = 5\n";
    char out[8192], head[2048], body[1024];
    char *uq, *samples;
    snprintf(body, sizeof body, "%s[sampling]\nsamples = 4\nsensitivity = on\n", rock);
    study("flat", "", "output_m3_h", body);
    TK_CHECK(run_study("flat", out, sizeof out) == 0, "a constant figure: exit 0: %s", out);
    uq = read_out("flat_out", "uncertainty.csv");
    TK_CHECK(uq && strstr(uq, "\noutput_m3_h,8,3.78,0,3.78,3.78,3.78,3.78,3.78,0,,,,,,,Sobol' indices: none: the output has no variance"),
             "a constant figure: statistics, no indices, the reason: %s", uq ? uq : "(none)");
    free(uq);
    snprintf(body, sizeof body, "%s[sampling]\nsamples = 6\ndesign = lhs\nseed = 3\n", rock);
    study("lhs", "", "specific_energy_kWh_m3", body);
    TK_CHECK(run_study("lhs", out, sizeof out) == 0 && strstr(out, "6 runs (Latin hypercube design, 6 samples, 1 inputs)"),
             "a Latin hypercube: 6 runs: %s", out);
    uq = read_out("lhs_out", "uncertainty.csv");
    samples = read_out("lhs_out", "samples.csv");
    TK_CHECK(uq && table(uq, head, sizeof head) == 1 && strcmp(head, "figure,runs,mean,std,p5,p50,p95,min,max,ci95,note") == 0 &&
                 strstr(uq, "# design: Latin hypercube of 6 points in 1 dimensions, seed 3"),
             "without sensitivity: no index columns: %s", head);
    TK_CHECK(samples && table(samples, head, sizeof head) == 6 && strstr(samples, "\n5,5,A,"), "without sensitivity: 6 runs, all of A");
    free(uq), free(samples);
}

/* docs/bad_inputs.md: every refusal names the study's file, line and key; exit 2, nothing written. */
static void test_bad_studies(void)
{
    static const struct { const char *body, *expect; } bad[] = {
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = gauss\nmean = 55\nsd = 5\n[sampling]\nsamples = 8\n",
         "bad.ini:7: section [uncertain r] key 'distribution': 'gauss' is not one of: normal, lognormal, uniform, triangular"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = lognormal\nmean = 55\ncv = -0.2\n[sampling]\nsamples = 8\n",
         "bad.ini:9: section [uncertain r] key 'cv': must be > 0 (got -0.2)"},
        {"[uncertain r]\nkey = cutting.strength_cv\ndistribution = uniform\nmin = 0.7\nmax = 0.4\n[sampling]\nsamples = 8\n",
         "bad.ini:9: section [uncertain r] key 'max': a uniform distribution needs max > min (min = 0.7, max = 0.4)"},
        {"[uncertain r]\nkey = cutting.strength_cv\ndistribution = uniform\nmin = 0.5\nmax = 0.5\n[sampling]\nsamples = 8\n",
         "key 'max': a uniform distribution needs max > min"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = triangular\nmin = 40\nmode = 70\nmax = 60\n[sampling]\nsamples = 8\n",
         "bad.ini:9: section [uncertain r] key 'mode': a triangular distribution needs min <= mode <= max"},
        {"[uncertain r]\nkey = rock.nosuch_MPa\ndistribution = lognormal\nmean = 55\ncv = 0.2\n[sampling]\nsamples = 8\n",
         "bad.ini:6: section [uncertain r] key 'key': the base case refuses rock.nosuch_MPa = 55 (the distribution's mean): --set: "
         "unknown key 'nosuch_MPa' in section [rock]"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = normal\nmean = 55\nsd = 40\n[sampling]\nsamples = 64\n",
         "bad.ini:7: section [uncertain r] key 'distribution': the base case refuses rock.rc_MPa = -41.7023606 (the smallest of the "
         "design's 64 values)"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = lognormal\nmean = 55\ncv = 0.2\n[sampling]\nsamples = 0\n",
         "bad.ini:11: section [sampling] key 'samples': 0 is out of range, must be in [2, 65536]"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = lognormal\nmean = 55\ncv = 0.2\n",
         "bad.ini: section [sampling] needs 'samples'"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = normal\nmean = 55\nsd = 4\ncv = 0.1\n[sampling]\nsamples = 8\n",
         "bad.ini:10: section [uncertain r] key 'cv': give 'sd' or 'cv', not both"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = normal\nmean = 55\n[sampling]\nsamples = 8\n",
         "bad.ini:5: section [uncertain r]: a normal distribution needs 'sd' or 'cv'"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = uniform\nmin = 40\nmax = 60\nmode = 50\n[sampling]\nsamples = 8\n",
         "bad.ini:10: section [uncertain r] key 'mode': is not a parameter of a uniform distribution (it takes min, max)"},
        {"[uncertain r]\nkey = rock.rc_MPa\nmean = 55\nsd = 5\n[sampling]\nsamples = 8\n",
         "bad.ini:5: section [uncertain r]: needs 'distribution' (normal, lognormal, uniform, triangular)"},
        {"[uncertain r]\nkey = run.duration_s\ndistribution = uniform\nmin = 3\nmax = 4\n[sampling]\nsamples = 8\n",
         "bad.ini:3: section [study] key 'set': 'run.duration_s=3.5' sets run.duration_s, which [uncertain r] varies (bad.ini:6)"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = uniform\nmin = 40\nmax = 60\n[uncertain s]\nkey = rock . rc_MPa\n"
         "distribution = uniform\nmin = 40\nmax = 60\n[sampling]\nsamples = 8\n",
         "bad.ini:11: section [uncertain s] key 'key': 'rock.rc_MPa' is already varied by [uncertain r] (bad.ini:6)"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = lognormal\nmean = -5\ncv = 0.2\n[sampling]\nsamples = 8\n",
         "bad.ini:8: section [uncertain r] key 'mean': a lognormal distribution needs mean > 0"},
        {"[uncertain r]\nkey = cutting.slew_speed_m_s\ndistribution = normal\nmean = 0\ncv = 0.2\n[sampling]\nsamples = 8\n",
         "bad.ini:9: section [uncertain r] key 'cv': a cv needs a mean other than 0: give 'sd'"},
        {"[parameter r]\nkey = rock.rc_MPa\nvalues = 40\n[sampling]\nsamples = 8\n",
         "bad.ini:5: section [parameter r]: an uncertainty study takes [uncertain NAME] sections, not [parameter]"},
        {"[sampling]\nsamples = 8\n", "needs 1..8 [uncertain NAME] sections (it has 0)"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = uniform\nmin = 40\nmax = 60\n[sampling]\nsamples = 8\ndesing = lhs\n",
         "bad.ini:12: unknown key 'desing' in section [sampling]"},
        {"[uncertain r]\nkey = rock.rc_MPa\ndistribution = uniform\nmin = 40\nmax = 60\n[sampling]\nsamples = 40000\nsensitivity = on\n",
         "bad.ini:11: section [sampling] key 'samples': N (k + 2) = 40000 x 3 runs: more than 100000"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char out[4096], path[512];
        struct stat st;
        int rc;
        study("bad", "", "specific_energy_kWh_m3", bad[i].body);
        rc = run_study("bad", out, sizeof out);
        snprintf(path, sizeof path, "%s/bad_out", dir);
        TK_CHECK(rc == 2 && strstr(out, bad[i].expect) && stat(path, &st) != 0, "bad study %zu: exit 2 (got %d), nothing written, says '%s': %s",
                 i, rc, bad[i].expect, out);
    }
    tk_write_file(dir, "nometrics.ini", "[study]\ncase = ../../data/r130/cutting.ini\n[uncertain r]\nkey = rock.rc_MPa\n"
                                        "distribution = uniform\nmin = 40\nmax = 60\n[sampling]\nsamples = 8\n");
    {
        char out[4096];
        int rc = run_study("nometrics", out, sizeof out);
        TK_CHECK(rc == 2 && strstr(out, "[study] metrics: an uncertainty study needs at least one summary key"), "no metrics: %s", out);
    }
}

/* The command's help comes from the command table, like every command's. */
static void test_help(void)
{
    char cmd[512], out[8192];
    snprintf(cmd, sizeof cmd, "%s uncertainty --help && %s help --man | grep -c 'uncertainty' && %s uncertainty s.ini --out o --treads 2 2>&1",
             bin, bin, bin);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 &&
                 strstr(out, "usage: cutdrive uncertainty STUDY.ini --out DIR [--threads N] [--case CASE.ini]") &&
                 strstr(out, "\nexit status:\n  0  ") && strstr(out, "(did you mean '--threads'?)"),
             "uncertainty --help, the man page, a misspelt option: %s", out);
}

int main(void)
{
    if (tk_program_begin("uncertainty", &bin, dir, sizeof dir) != 0)
        return 1;
    test_help();
    test_bad_studies();
    test_no_spread_and_lhs();
    test_failed_runs();
    test_example();
    return tk_program_end(dir);
}
