"""What the Python module's tests share: the program they compare against (the one CTest
built: $CUTDRIVE_BIN, else build/cutdrive) and the shipped cases, shortened to keep the tests
quick. The tests run from the repository root (CTest's working directory)."""
import json
import os
import subprocess
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
CLI = os.environ.get("CUTDRIVE_BIN") or os.path.join(ROOT, "build", "cutdrive")

A_CUT = os.path.join(ROOT, "data/r130/cutting.ini")
A_START = os.path.join(ROOT, "data/r130/startup.ini")
B_STEADY = os.path.join(ROOT, "data/hybrid/steady.ini")
B_SHOCK = os.path.join(ROOT, "data/hybrid/shock.ini")
# 2.5 s of start-up and 1 s of cutting; machine B's first 2.5 s (its metrics start at 2 s) and
# its shock case up to just after the shock
A_SHORT = {"run.duration_s": 3.5}
B_STEADY_SHORT = {"run.duration_s": 2.5}
B_SHOCK_SHORT = {"run.duration_s": 2.1}


def sets(overrides):
    """Overrides as the program's --set arguments."""
    out = []
    for k, v in overrides.items():
        out += ["--set", f"{k}={v}"]
    return out


def cli(*args, check=True):
    """Runs the program; its CompletedProcess (text)."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True)
    if check and p.returncode not in (0, 3):
        raise AssertionError(f"cutdrive {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p


def cli_summary(case, overrides):
    """The JSON summary of `cutdrive simulate CASE --set ... --summary FILE`."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "summary.json")
        cli("simulate", case, *sets(overrides), "--summary", path, "--quiet", check=False)
        with open(path) as f:
            return json.load(f)


def read_csv_table(path):
    """A result table's rows (the '#' lines are its provenance notes) as lists of cells."""
    import csv
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    return rows[0], rows[1:]


def cell(v):
    """A number as the program's tables write it (result_table.c: %.6g, blank for NaN)."""
    return "" if v != v else "%.6g" % v
