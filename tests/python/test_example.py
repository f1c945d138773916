"""python/examples/speed_study.py runs as shipped (on a short case, to be quick): its table is
cutdrive.sweep's, and it writes a PNG."""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

import cutdrive
from cutdrive_testing import A_CUT, ROOT

try:
    import matplotlib  # noqa: F401
except ImportError:
    matplotlib = None

SCRIPT = os.path.join(ROOT, "python", "examples", "speed_study.py")


@unittest.skipIf(matplotlib is None, "matplotlib is not installed")
class SpeedStudy(unittest.TestCase):
    def test_runs_and_writes_the_plot_and_the_table(self):
        with tempfile.TemporaryDirectory() as tmp:
            png, table = os.path.join(tmp, "speed.png"), os.path.join(tmp, "speed.csv")
            p = subprocess.run([sys.executable, SCRIPT, "--duration", "3.5", "--frequencies", "30,40,50", "--threads", "2",
                                "--out", png, "--csv", table], capture_output=True, text=True, env=os.environ)
            self.assertEqual(p.returncode, 0, p.stderr + p.stdout)
            self.assertIn("9 cases: 9 ok", p.stdout)
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            self.assertGreater(os.path.getsize(png), 20000)
            with open(table, newline="") as f:
                rows = list(csv.DictReader(f))
        want = cutdrive.sweep(A_CUT, {"rock.rc_MPa": [40, 55, 70], "inverter.f_ref_Hz": [30, 40, 50]},
                              ["specific_energy_kWh_m3", "peak_motor_torque_Nm"], overrides={"run.duration_s": 3.5})
        self.assertEqual(len(rows), 9)
        for row, point, values in zip(rows, want.points, want.values):
            self.assertEqual([float(row["rock.rc_MPa"]), float(row["inverter.f_ref_Hz"])], list(point))
            self.assertEqual(float(row["specific_energy_kWh_m3"]), values[0])
            self.assertEqual(float(row["peak_motor_torque_Nm"]), values[1])

    def test_bad_input_exits_2(self):
        p = subprocess.run([sys.executable, SCRIPT, "--rocks", "1000", "--out", os.devnull], capture_output=True, text=True,
                           env=os.environ)
        self.assertEqual(p.returncode, 2)
        self.assertIn("outside the plausible range", p.stderr)


if __name__ == "__main__":
    unittest.main()
