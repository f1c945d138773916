/* test_studies: the examples of docs/studies.md (studies/examples/) run through the command
 * line as they are shipped. Each must finish with exit 0 and write its tables with the columns
 * that docs/studies.md documents. The sweep, run again, resumes from its journal. A targets file
 * gives the documented comparison columns and is limited to 64 targets. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "testkit.h"

static const char *bin;
static char dir[256];

/* The cells of one CSV line (quotes respected, "" inside quotes is a quote), at most max. */
static int csv_cells(const char *line, char cells[][1024], int max)
{
    int n = 0, quoted = 0;
    size_t len = 0;
    for (;; line++) {
        if (!*line || (!quoted && (*line == ',' || *line == '\n'))) {
            if (n < max) {
                cells[n][len] = '\0';
                n++;
            }
            len = 0;
            if (!*line || *line == '\n')
                return n;
            continue;
        }
        if (*line == '"') {
            if (quoted && line[1] == '"')
                line++;
            else {
                quoted = !quoted;
                continue;
            }
        }
        if (n < max && len + 1 < sizeof cells[0])
            cells[n][len++] = *line;
    }
}

/* The header and rows of a table written by cutdrive (the '# ' lines skipped): the header's
 * text into head, the rows' first lines into rows[] (pointers into text). The row count. */
static int table_rows(char *text, char *head, size_t headlen, const char **rows, int max)
{
    int n = -1;
    for (char *line = text; line && *line;) {
        char *next = strchr(line, '\n');
        if (line[0] != '#') {
            if (n < 0)
                snprintf(head, headlen, "%.*s", next ? (int)(next - line) : (int)strlen(line), line);
            else if (n < max)
                rows[n] = line;
            n++;
        }
        line = next ? next + 1 : NULL;
    }
    return n < 0 ? 0 : n;
}

typedef struct example {
    const char *command, *file, *table; /* the table's base name in --out */
    const char *header;                  /* docs/studies.md: the columns, in order */
    int rows;
    const char *first_cells[8];          /* the first cell of each row */
    const char *status_prefix;           /* every row's status starts with it */
    const char *may_be_blank;            /* ",col,col," of columns an ok row may leave blank */
} example;

static const example examples[] = {
    {"sweep", "sweep_rock", "sweep",
     "case,rock.rc_MPa,inverter.f_ref_Hz,status,mean_head_speed_rad_s,mean_motor_torque_Nm,peak_motor_torque_Nm,mean_rms_current_A,"
     "specific_energy_kWh_m3,output_m3_h",
     8, {"0", "1", "2", "3", "4", "5", "6", "7"}, "ok", ""},
    {"optimise speed", "optimise_speed", "speed_schedule",
     "rock.rc_MPa,inverter.f_ref_Hz,mean_head_speed_rad_s,specific_energy_kWh_m3,mean_motor_torque_Nm,peak_motor_torque_Nm,"
     "amplitude_motor_torque_Nm,mean_rms_current_A,efficiency,output_m3_h,status,nlopt_result,evaluations,variant_inverter.f_ref_Hz,"
     "variant_cutting.slew_speed_m_s,variant_output_m3_h,variant_specific_energy_kWh_m3,message",
     2, {"30", "60"}, "ok, active limits: ", ",message,"},
    {"optimise coupling", "optimise_coupling", "coupling",
     "point,coupler1.k_Nm_per_rad,coupler1.c_Nms_per_rad,peak_mesh_force_stage2_sp_N,peak_em_torque_Nm,min_em_speed_rad_s,amplitude_mesh_force_stage2_sp_N,"
     "status,note",
     3, {"compare 1", "compare 2", "optimum"}, "ok", ",note,"},
    {"optimise hybrid", "optimise_hybrid", "hybrid",
     "point,hydraulic motor.displacement_cm3,displacement control.time_constant_s,mean_em_torque_Nm,peak_hm_power_W,"
     "peak_hm_speed_rad_s,peak_em_torque_Nm,mean_hm_power_W,status,note",
     3, {"compare 1", "compare 2", "optimum"}, "ok", ",note,"},
};

static void check_example(const example *e)
{
    char cmd[2048], out[16384], path[512], head[2048], cells[32][1024], names[32][1024], *text, *md;
    const char *rows[16];
    int rc, n, n_cols;
    snprintf(cmd, sizeof cmd, "%s %s studies/examples/%s.ini --out %s/%s --threads 2 2>&1", bin, e->command, e->file, dir, e->file);
    rc = tk_run(cmd, out, sizeof out);
    TK_CHECK(rc == 0, "%s: exit 0, got %d: %s", e->file, rc, out);
    snprintf(path, sizeof path, "%s/%s/%s.csv", dir, e->file, e->table);
    text = tk_read_file(path);
    TK_CHECK(text != NULL, "%s: %s written", e->file, path);
    if (!text)
        return;
    n = table_rows(text, head, sizeof head, rows, 16);
    TK_CHECK(strcmp(head, e->header) == 0, "%s: the documented columns\n  got      %s\n  expected %s", e->file, head, e->header);
    TK_CHECK(n == e->rows, "%s: %d rows, expected %d", e->file, n, e->rows);
    TK_CHECK(strstr(text, "# cutdrive ") == text && strstr(text, "# resolved parameters of the base case:"),
             "%s: the CSV starts with its provenance", e->file);
    n_cols = csv_cells(head, names, 32);
    for (int r = 0; r < n && r < e->rows && r < 16; r++) {
        int got = csv_cells(rows[r], cells, 32), status = -1;
        TK_CHECK(got == n_cols, "%s: row %d has %d cells, the header %d", e->file, r, got, n_cols);
        TK_CHECK(strcmp(cells[0], e->first_cells[r]) == 0, "%s: row %d is '%s', expected '%s'", e->file, r, cells[0], e->first_cells[r]);
        for (int c = 0; c < got && c < n_cols; c++) {
            char quoted[1100];
            if (strcmp(names[c], "status") == 0)
                status = c;
            snprintf(quoted, sizeof quoted, ",%s,", names[c]);
            TK_CHECK(cells[c][0] || strstr(e->may_be_blank, quoted), "%s: row %d: column %s is blank", e->file, r, names[c]);
        }
        TK_CHECK(status >= 0 && strncmp(cells[status], e->status_prefix, strlen(e->status_prefix)) == 0, "%s: row %d status '%s'",
                 e->file, r, status >= 0 ? cells[status] : "(no status column)");
    }
    snprintf(path, sizeof path, "%s/%s/%s.md", dir, e->file, e->table);
    md = tk_read_file(path);
    TK_CHECK(md && strstr(md, "## studies/examples/") && strstr(md, "|---|"), "%s: the Markdown table is written", e->file);
    free(md);
    if (strcmp(e->command, "sweep") == 0) {
        /* docs/studies.md, journal: the same command again resumes, runs nothing, same table */
        char *again;
        rc = tk_run(cmd, out, sizeof out);
        snprintf(path, sizeof path, "%s/%s/%s.csv", dir, e->file, e->table);
        again = tk_read_file(path);
        TK_CHECK(rc == 0 && strstr(out, "resuming, 8 of 8 cases already done"), "%s: the rerun resumes from the journal: %s", e->file, out);
        TK_CHECK(again && strcmp(again, text) == 0, "%s: the resumed sweep writes the same table", e->file);
        free(again);
    }
    free(text);
}

/* docs/studies.md, targets files: the comparison's columns, and at most 64 targets. */
static void test_targets(void)
{
    char cmd[2048], out[8192], path[512], head[1024], *text, *big;
    const char *rows[4];
    size_t len = 0, cap = 65 * 96;
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/cutting.ini --set run.duration_s=3.5 --quiet --compare data/r130/targets_cutting.ini "
             "--report %s/cmp/cut 2>&1", bin, dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 0, "--compare with --report: exit 0 (a target outside does not change it): %s", out);
    snprintf(path, sizeof path, "%s/cmp/cut_compare.csv", dir);
    text = tk_read_file(path);
    TK_CHECK(text && table_rows(text, head, sizeof head, rows, 4) > 0 &&
                 strcmp(head, "target,measured as,published,simulated,difference (%),tolerance (%),verdict") == 0,
             "the comparison's documented columns: %s", text ? head : "(no table)");
    free(text);
    big = malloc(cap);
    TK_CHECK(big != NULL, "malloc");
    if (!big)
        return;
    big[0] = '\0';
    for (int i = 0; i < 65; i++)
        len += (size_t)snprintf(big + len, cap - len, "[target t%d]\nmetric = mean_motor_torque_Nm\npublished = 468\ntolerance = 0.1\n", i);
    tk_write_file(dir, "many_targets.ini", big);
    free(big);
    snprintf(cmd, sizeof cmd, "%s simulate data/r130/cutting.ini --set run.duration_s=3.5 --quiet --compare %s/many_targets.ini 2>&1", bin,
             dir);
    TK_CHECK(tk_run(cmd, out, sizeof out) == 2 && strstr(out, "more than 64 [target NAME] sections") && !strstr(out, "unknown key"),
             "65 targets: exit 2, saying so (not an 'unknown key' of the 65th): %s", out);
}

int main(void)
{
    char cmd[512], out[256];
    bin = getenv("CUTDRIVE_BIN");
    if (!bin) {
        fprintf(stderr, "CUTDRIVE_BIN is not set (run through ctest)\n");
        return 1;
    }
    snprintf(dir, sizeof dir, "/tmp/cutdrive_studies_XXXXXX");
    TK_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    for (size_t i = 0; i < sizeof examples / sizeof examples[0]; i++)
        check_example(&examples[i]);
    test_targets();
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    tk_run(cmd, out, sizeof out);
    return tk_finish();
}
