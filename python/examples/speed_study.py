"""Speed study, notebook style: at which head speed should machine A cut each of three rocks?

Sweeps the set frequency f_ref (head speed 9.24 f_ref / 50 rad/s) over three rock strengths on
the library's threads, then plots the specific energy of cutting and the peak motor torque
against f_ref, with the torque limit the speed optimiser uses (80 % of the motor's breakdown
torque), and saves the figure as a PNG (and the table as CSV with --csv).

    PYTHONPATH=build/python python3 python/examples/speed_study.py --out speed_study.png

Exit status as the program's: 0 when every case is ok, 3 when some are not (they are printed,
and drawn as such), 2 on bad input.

Each `# %%` block is a notebook cell (Jupyter, VS Code, Spyder run them one by one).
"""
# %% the question
import argparse
import os
import sys

import cutdrive

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("--case", default=os.path.join(here, "..", "..", "data", "r130", "cutting.ini"),
                    help="the base case (default: the shipped R-130 reference cut)")
parser.add_argument("--rocks", default="40,55,70", help="rock strengths Rc in MPa, comma-separated (default 40,55,70)")
parser.add_argument("--frequencies", default="20,25,30,35,40,45,50,55,60",
                    help="set frequencies f_ref in Hz, comma-separated (default 20 .. 60 in steps of 5)")
parser.add_argument("--duration", type=float, help="run.duration_s of every case (default: the case's own)")
parser.add_argument("--threads", type=int, default=0, help="threads (default: OpenMP's, every core)")
parser.add_argument("--out", default="speed_study.png", help="the PNG to write (default speed_study.png)")
parser.add_argument("--csv", help="also write the sweep's table to this CSV file")
args = parser.parse_args()
rocks = [float(v) for v in args.rocks.split(",")]
frequencies = [float(v) for v in args.frequencies.split(",")]
fixed = {"run.duration_s": args.duration} if args.duration else {}

# %% the sweep: every rock at every frequency, in parallel, the numbers of `cutdrive sweep`
figures = ["specific_energy_kWh_m3", "peak_motor_torque_Nm", "mean_head_speed_rad_s", "output_m3_h"]
try:
    result = cutdrive.sweep(args.case, {"rock.rc_MPa": rocks, "inverter.f_ref_Hz": frequencies}, figures, overrides=fixed,
                            threads=args.threads)
except cutdrive.InputError as e:
    print(f"speed_study: {e}", file=sys.stderr)
    sys.exit(2)
limit = 0.8 * cutdrive.Case(args.case, overrides=fixed).param_value("motor rating.breakdown_torque_Nm")
print(f"{len(result)} cases: {sum(r == 'ok' for r in result.rows)} ok; torque limit {limit:.1f} N m")
for row in result.rows:
    if row != "ok":
        print("  ", row)

# %% the table
if args.csv:
    try:
        result.to_pandas().to_csv(args.csv, index=False)
    except ImportError:  # without pandas: NumPy's own writer
        import numpy as np
        t = result.table
        np.savetxt(args.csv, np.column_stack([t[n] for n in t.dtype.names if n != "status"]), delimiter=",",
                   header=",".join(n for n in t.dtype.names if n != "status"), comments="")

# %% the plot: one line per rock; a point whose checks fired (warning) is drawn hollow
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

fig, (ax_e, ax_t) = plt.subplots(1, 2, figsize=(11, 4.2))
table = result.table
for rc in rocks:
    rows = table[table["rock.rc_MPa"] == rc]
    ok = rows["status"] == "ok"
    for ax, key in ((ax_e, "specific_energy_kWh_m3"), (ax_t, "peak_motor_torque_Nm")):
        line, = ax.plot(rows["inverter.f_ref_Hz"], rows[key], "-", label=f"Rc {rc:g} MPa")
        ax.plot(rows["inverter.f_ref_Hz"][ok], rows[key][ok], "o", color=line.get_color())
        ax.plot(rows["inverter.f_ref_Hz"][~ok], rows[key][~ok], "o", mfc="none", color=line.get_color())
        # a failed run (a stalled drive trips) has no figures: an x near the axis at its frequency
        failed = np.isnan(rows[key])
        ax.plot(rows["inverter.f_ref_Hz"][failed], np.full(failed.sum(), 0.04 + 0.04 * rocks.index(rc)), "x",
                color=line.get_color(), transform=ax.get_xaxis_transform())
ax_e.plot([], [], "x", color="grey", label="failed (tripped): no figures")
ax_t.axhline(limit, color="k", linestyle="--", linewidth=0.8, label="0.8 x breakdown torque")
ax_e.set_ylabel("specific energy of cutting (kWh/m3)")
ax_t.set_ylabel("peak motor torque (N m)")
for ax in (ax_e, ax_t):
    ax.set_xlabel("set frequency f_ref (Hz)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
fig.suptitle(f"{os.path.relpath(args.case)}: speed study (cutdrive {cutdrive.version()})")
fig.tight_layout()
fig.savefig(args.out, dpi=110)
print(f"wrote {args.out}")
sys.exit(0 if all(r == "ok" for r in result.rows) else 3)
