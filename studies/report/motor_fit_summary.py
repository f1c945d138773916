#!/usr/bin/env python3
"""motor_fit_summary: the IEC batch fit's table (fit-motor --csv --out) summarised for the report
(issue 21): coverage by model, the certificates of the failures, the multi-start min-max against
the refinement before it and against the linear bound, the locked-rotor leakage of the saturable
fits with its plausibility flag, and the dependence of the coverage on the saturable-share cap.
Usage: motor_fit_summary.py FITS.csv VERSION [LINEAR_FITS.csv] > summary.md (the last from
fit-motor --csv --linear-only: the min-max against the linear certificate's bound)"""
import csv
import sys

CERT = {0: "none", 1: "linear-no-family", 2: "linear-tb-floor", 3: "minimax", 4: "losses"}
BOUND = ["ls_share", "ls_knee", "lw2_share", "lw2_knee", "rw_ratio", "xw_ratio"]


def quantile(v, q):
    """R-7 quantile, as cd_motor_fit_quality_of."""
    v = sorted(v)
    if not v:
        return float("nan")
    h = q * (len(v) - 1)
    lo = int(h)
    return v[-1] if lo + 1 >= len(v) else v[lo] + (h - lo) * (v[lo + 1] - v[lo])


def read_table(path):
    """The rows of a fit-motor table and the plausibility limit its head states."""
    limit = None
    lines = []
    for line in open(path):
        if line.startswith("#"):
            if "implausible: 1 when one is below" in line:
                limit = float(line.split("implausible: 1 when one is below")[1].split()[0].rstrip(")"))
            continue
        lines.append(line)
    return list(csv.DictReader(lines)), limit


def bound_lines(rows, what):
    """The reported worst residual and the one before the multi-start min-max, over the bound
    floor - 1 of the linear tb-floor certificates."""
    fl = [r for r in rows if r["certificate"] == "2" and float(r["lin_floor_pct"]) > 0.0]
    if not fl:
        return [f"- {what}: no failure with a linear tb-floor certificate to compare with."]
    now = [float(r["worst_pct"]) / float(r["lin_floor_pct"]) for r in fl]
    before = [float(r["refine_worst_pct"]) / float(r["lin_floor_pct"]) for r in fl if float(r["refine_worst_pct"]) > 0]
    out = [f"- {what}: on the {len(fl)} failures with a linear tb-floor certificate, the worst residual over the "
           f"bound floor - 1 (the floor circuit meets five targets exactly and misses tb by floor - 1, so a min-max "
           f"must reach it): median {quantile(now, 0.5):.3f}, largest {max(now):.3f}, "
           f"{sum(x <= 1.0 + 1e-9 for x in now)} at or below the bound"]
    if before:
        out[0] += (f"; before the multi-start min-max (the refinement alone): median {quantile(before, 0.5):.3f}, "
                   f"largest {max(before):.3f}, {sum(x > 1.0 + 1e-9 for x in before)} above the bound.")
    return out


def main():
    path, version = sys.argv[1], sys.argv[2]
    rows, limit = read_table(path)
    n = len(rows)
    ok = [r for r in rows if r["status"] == "1"]
    fail = [r for r in rows if r["status"] != "1"]
    sat_ok = [r for r in ok if r["model"] == "1"]
    out = [f"# The IEC batch fit: coverage, certificates, min-max, physical sense",
           "",
           f"{version}; `cutdrive fit-motor --csv ../shared/data/motors/iec_test_set.csv --no-timings` "
           f"(iec_fits.csv); {n} motors, tolerance 1 % on every target.",
           "",
           "| | motors | share % |", "|---|---|---|",
           f"| fit, linear circuit | {sum(r['model'] == '0' for r in ok)} | {100 * sum(r['model'] == '0' for r in ok) / n:.2f} |",
           f"| fit, saturable leakages | {len(sat_ok)} | {100 * len(sat_ok) / n:.2f} |",
           f"| fit, all | {len(ok)} | {100 * len(ok) / n:.2f} |",
           f"| not fit (each with a certificate below) | {len(fail)} | {100 * len(fail) / n:.2f} |",
           "", "## Why the rest do not fit: one certificate each (`certificate` column)", "",
           "| certificate | motors | what it says |", "|---|---|---|"]
    what = {1: "linear best fit; no linear circuit with positive parameters and distinct cages meets pn, eff, pf, tlr, ilr",
            2: "linear best fit; every such circuit's maximum torque exceeds tb by more than 1 %",
            3: "the epigraph min-max over the family of the model fitted (saturable where it was needed), from "
               "several starts, stays above 1 %: `cert_bound_pct` is the level, `conflict` the targets at it, "
               "`active_bounds` the bounds it presses",
            4: "the efficiency cannot be met with the rated slip"}
    for c in sorted({int(r["certificate"]) for r in fail}):
        out.append(f"| {CERT[c]} | {sum(int(r['certificate']) == c for r in fail)} | {what.get(c, '')} |")
    out.append(f"| none | {sum(int(r['certificate']) == 0 for r in fail)} | (a failure without a certificate) |")
    mm = [r for r in fail if r["certificate"] == "3"]
    if mm:
        cnt = [0] * len(BOUND)
        for r in mm:
            b = int(r["active_bounds"])
            for k in range(len(BOUND)):
                cnt[k] += (b >> k) & 1
        out += ["", "Bounds active at the min-max optimum of the " + str(len(mm)) + " minimax certificates: " +
                ", ".join(f"{BOUND[k]} {cnt[k]}" for k in range(len(BOUND))) +
                f"; none: {sum(int(r['active_bounds']) == 0 for r in mm)}."]
    ran = [r for r in rows if float(r["refine_worst_pct"]) != 0.0 and float(r["minimax_worst_pct"]) > 0.0]
    # over the motors still missing after it (a motor it fits has a ratio of no meaning)
    gain = [float(r["refine_worst_pct"]) / float(r["worst_pct"]) for r in ran if r["status"] != "1"]
    out += ["", "## The min-max (item 4)", "",
            "Every motor that misses after the fit gets the epigraph min-max min t s.t. |r_i| <= t "
            "(NLopt SLSQP, the cages distinct as bounds) from up to five starts: the best fit, the linear "
            "best fit and the linear floor circuit lifted into the saturable family, the best fit with "
            "more and with less saturation.", ""]
    if gain:
        out.append(f"- It ran on {len(ran)} motors and fits {sum(1 for r in ran if r['status'] == '1')} of them. On the "
                   f"{len(gain)} still missing, the worst residual before it over the one after it: median "
                   f"{quantile(gain, 0.5):.3f}, 90th percentile {quantile(gain, 0.9):.3f}, largest {max(gain):.3g}; "
                   f"{sum(g > 1.01 for g in gain)} lowered by more than 1 %.")
    out += bound_lines(rows, "The batch")
    if len(sys.argv) > 3:
        lin, _ = read_table(sys.argv[3])
        out += bound_lines(lin, "The linear circuit alone (`--linear-only`, iec_fits_linear.csv)")
    lsr = [float(r["ls_lr_ratio"]) for r in sat_ok]
    lwr = [float(r["lw2_lr_ratio"]) for r in sat_ok]
    flag = [r for r in ok if r["implausible"] == "1"]
    out += ["", "## Physical sense (item 2): the leakage at the locked-rotor current", "",
            "L(I_lr)/L_u, the chord leakage of the saturated locked-rotor point over the unsaturated one "
            f"(`ls_lr_ratio`, `lw2_lr_ratio`), over the {len(sat_ok)} saturable fits:", "",
            "| leakage | min | 10th pct | median | 90th pct | max |", "|---|---|---|---|---|---|"]
    for name, v in (("stator Ls", lsr), ("outer cage Lw2", lwr)):
        if v:
            out.append(f"| {name} | {min(v):.3f} | {quantile(v, 0.1):.3f} | {quantile(v, 0.5):.3f} | "
                       f"{quantile(v, 0.9):.3f} | {max(v):.3f} |")
    n_ok_plaus = len(ok) - len(flag)
    out += ["", f"Plausibility limit: {limit} (`CD_MOTOR_FIT_LR_LEAKAGE_MIN`, optim/motor_fit.h: more than "
            "half of a leakage gone at locked rotor counts as implausible; a judgement from the share of the "
            "leakage in tooth tips and slot bridges, Agarwal and Alger 1961, Boldea and Nasar 2002, not a "
            "measured law). Flagged fits (`implausible` = 1): "
            f"{len(flag)}.", "",
            f"- Coverage with the flagged fits: {100 * len(ok) / n:.2f} %; without them (counted as not fit): "
            f"{100 * n_ok_plaus / n:.2f} %."]
    shares = [max(float(r["ls_sat_share"]), float(r["lw2_sat_share"])) for r in sat_ok]
    for cap in (0.9, 0.95):
        above = sum(s > cap for s in shares)
        out.append(f"- The cap on the saturable share is 0.99. {above} saturable fits use a share above {cap}; "
                   f"counting them as not fit leaves {100 * (len(ok) - above) / n:.2f} %. (Not a refit at that cap: "
                   "a refit could find another circuit within it; the last session measured about 81 % on the "
                   "test subset at a cap of 0.9.)")
    print("\n".join(out))


if __name__ == "__main__":
    main()
