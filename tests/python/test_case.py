"""cutdrive.Case against the program: summaries, traces, parameters, states and signals,
overrides and their errors, failed runs, the right-hand side and Jacobian (integrated by SciPy
when present), and runs from two Python threads."""
import csv
import io
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import numpy as np

import cutdrive
from cutdrive_testing import (A_CUT, A_SHORT, A_START, B_SHOCK, B_SHOCK_SHORT, B_STEADY, B_STEADY_SHORT, CLI, cli,
                              cli_summary, sets)

try:
    import scipy.integrate
except ImportError:
    scipy = None


class Version(unittest.TestCase):
    def test_version_is_the_programs(self):
        out = cli("version").stdout.split()
        self.assertEqual(out[0], "cutdrive")
        self.assertEqual(cutdrive.version(), out[1])
        self.assertIn(cutdrive.build_id(), cli("version").stdout)


class Summaries(unittest.TestCase):
    """Every figure of a run, bit for bit as `cutdrive simulate --summary` writes it (JSON's
    %.17g round-trips a double), for both machines."""

    def check_case(self, path, overrides):
        got = cutdrive.Case(path, overrides=overrides).run()
        want = cli_summary(path, overrides)
        self.assertEqual(got.status, "warning" if want["warning"] else "ok")
        numeric = {k: v for k, v in want.items() if k not in ("signals",) and not isinstance(v, str)}
        solver = set(cutdrive.case.SOLVER_KEYS)
        self.assertEqual(set(got.summary), set(numeric) - solver, "the figures are the JSON's, solver counters apart")
        for key, value in got.summary.items():
            self.assertEqual(value, numeric[key], key)  # None == null: a figure that does not apply
        self.assertEqual(got.solver["steps"], want["steps"])
        return got

    def test_machine_a_cutting(self):
        r = self.check_case(A_CUT, A_SHORT)
        self.assertIsNotNone(r.summary["specific_energy_kWh_m3"])

    def test_machine_a_startup_has_no_cutting_figures(self):
        r = self.check_case(A_START, {"run.duration_s": 1.0})
        self.assertIsNone(r.summary["specific_energy_kWh_m3"])  # JSON null: no cutting in a start-up

    def test_machine_a_at_25_hz(self):
        self.check_case(A_CUT, dict(A_SHORT, **{"inverter.f_ref_Hz": 25}))

    def test_machine_b_steady(self):
        r = self.check_case(B_STEADY, B_STEADY_SHORT)
        self.assertIn("mean_em_torque_Nm", r.summary)  # the machine's own figures too

    def test_machine_b_shock_traditional(self):
        self.check_case(B_SHOCK, dict(B_SHOCK_SHORT, **{"drive.hm": "off"}))

    def test_a_rerun_is_the_same(self):
        c = cutdrive.Case(A_CUT, overrides=A_SHORT)
        self.assertEqual(c.run().summary, c.run().summary)


class Traces(unittest.TestCase):
    def test_columns_units_and_values_are_the_programs(self):
        cols = ["motor_torque", "head_speed_rad_s", "torque_K1c"]
        c = cutdrive.Case(A_CUT, **A_SHORT)
        r = c.run(trace=cols, every=7)
        self.assertEqual(r.trace.dtype.names, ("t", "motor_torque", "head_speed", "torque_K1c"))
        self.assertEqual(r.units, {"t": "s", "motor_torque": "Nm", "head_speed": "rad_s", "torque_K1c": "Nm"})
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "trace.csv")
            cli("simulate", A_CUT, *sets(A_SHORT), "--trace", path, "--trace-columns", ",".join(cols), "--trace-every", "7",
                "--quiet")
            with open(path) as f:
                header = next(csv.reader(f))
                data = np.loadtxt(f, delimiter=",", ndmin=2)
        self.assertEqual(header, ["t_s", "motor_torque_Nm", "head_speed_rad_s", "torque_K1c_Nm"])
        self.assertEqual(len(r.trace), data.shape[0])
        for k, name in enumerate(r.trace.dtype.names):
            np.testing.assert_array_equal(r.trace[name], data[:, k], err_msg=name)
        self.assertAlmostEqual(r.trace["t"][-1], 3.5, places=6)

    def test_every_signal_and_pandas(self):
        c = cutdrive.Case(A_START, overrides={"run.duration_s": 0.2})
        r = c.run(trace=True, every=10)
        self.assertEqual(r.trace.dtype.names[1:], tuple(s.name for s in c.signals))
        self.assertEqual(r.units["rotor_speed"], "rad_s")
        try:
            import pandas  # noqa: F401
        except ImportError:
            self.skipTest("pandas is not installed")
        df = r.to_pandas()
        self.assertEqual(list(df.columns), list(r.trace.dtype.names))
        self.assertEqual(df.attrs["units"]["ia"], "A")

    def test_plot_trace(self):
        try:
            import matplotlib
        except ImportError:
            self.skipTest("matplotlib is not installed")
        matplotlib.use("Agg")
        r = cutdrive.Case(A_START, overrides={"run.duration_s": 0.5}).run(trace=["motor_torque", "rotor_speed", "head_speed"])
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "trace.png")
            fig = cutdrive.plot_trace(r, path=path)
            self.assertEqual(len(fig.axes), 2)  # N m, and rad/s for both speeds
            self.assertEqual([a.get_ylabel() for a in fig.axes], ["Nm", "rad_s"])
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with self.assertRaises(KeyError):
            cutdrive.plot_trace(r, signals=["ia"])

    def test_no_trace(self):
        r = cutdrive.Case(A_START, overrides={"run.duration_s": 0.1}).run()
        self.assertIsNone(r.trace)
        with self.assertRaises(ValueError):
            r.to_pandas()


class ParamsStatesSignals(unittest.TestCase):
    def test_params_are_cutdrive_params(self):
        over = {"inverter.f_ref_Hz": 40}
        c = cutdrive.Case(A_CUT, overrides=over)
        out = cli("params", A_CUT, *sets(over), "--format", "csv").stdout
        rows = list(csv.reader(line for line in io.StringIO(out) if not line.startswith("#")))
        head, rows = rows[0], rows[1:]
        self.assertEqual(head[:6], ["section", "key", "value", "unit", "default", "from"])
        self.assertEqual(len(c.params), len(rows))
        for row, p in zip(rows, c.params.values()):
            self.assertEqual([p.section, p.key, "(unset)" if p.value is None else p.value, p.unit, p.where, p.meaning, p.models],
                             [row[0], row[1], row[2], row[3], row[5], row[6], row[7]])
        f = c.params["inverter.f_ref_Hz"]
        self.assertEqual((f.value, f.unit, f.where, f.required), ("40", "Hz", "--set", True))
        self.assertTrue(c.params["inverter.mode"].where.endswith("data/r130/machine.ini:7"))
        self.assertEqual(c.param_value("motor rating.breakdown_torque_Nm"), 2978.5)
        self.assertIsNone(c.param_value("motor rating.no_such_key"))

    def test_states_and_signals(self):
        c = cutdrive.Case(B_SHOCK)
        listed = cli("simulate", B_SHOCK, "--list-signals").stdout.split("\n")
        self.assertEqual([f"{s.name} [{s.unit}]" for s in c.signals], [line for line in listed if line])
        self.assertEqual(len(c.states), len(c.initial_state()))
        self.assertEqual(c.states[c.state_index(c.states[3].name)], c.states[3])
        self.assertTrue(all(s.unit for s in c.states))


class Errors(unittest.TestCase):
    def assert_program_says(self, args, message):
        p = subprocess.run([CLI, "simulate", *args, "--quiet"], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn(message, p.stderr)

    def test_unknown_key(self):
        with self.assertRaises(cutdrive.InputError) as e:
            cutdrive.Case(A_CUT, overrides={"inverter.f_ref_Hz": 25, "inverter.f_reff_Hz": 25})
        self.assertIn("unknown key 'f_reff_Hz' in section [inverter]", str(e.exception))
        self.assert_program_says([A_CUT, "--set", "inverter.f_reff_Hz=25"], str(e.exception))

    def test_bad_and_implausible_values(self):
        for over, words in (({"inverter.f_ref_Hz": "fast"}, "'fast' is not a number"),
                            ({"rock.rc_MPa": 1000.0}, "outside the plausible range"),
                            ({"inverter.f_ref_Hz": float("nan")}, "inverter")):
            with self.subTest(over=over), self.assertRaises(cutdrive.InputError) as e:
                cutdrive.Case(A_CUT, overrides=over)
            self.assertIn(words, str(e.exception))
            self.assertIsInstance(e.exception, ValueError)
        k, v = next(iter({"rock.rc_MPa": 1000.0}.items()))
        with self.assertRaises(cutdrive.InputError) as e:
            cutdrive.Case(A_CUT, **{k: v})
        self.assert_program_says([A_CUT, "--set", f"{k}={v}"], str(e.exception))

    def test_missing_file(self):
        with self.assertRaises(cutdrive.InputError) as e:
            cutdrive.Case("data/r130/no_such_case.ini")
        self.assertIn("no_such_case.ini", str(e.exception))

    def test_former_key_names_are_read_with_a_warning(self):
        with self.assertWarns(FutureWarning) as w:
            c = cutdrive.Case(A_START, overrides={"inverter.f_ref": 25})
        self.assertIn("key 'f_ref' is now 'f_ref_Hz'", str(w.warning))
        self.assertEqual((c.params["inverter.f_ref_Hz"].value, c.params["inverter.f_ref_Hz"].where), ("25", "--set"))

    def test_override_forms_agree(self):
        a = cutdrive.Case(A_START, overrides={"run.duration_s": 0.3, "inverter.f_ref_Hz": 30.0}).run().summary
        b = cutdrive.Case(A_START, **{"run.duration_s": 0.3, "inverter.f_ref_Hz": 30}).run().summary
        c = cutdrive.Case(A_START, overrides=["run.duration_s=0.3", "inverter.f_ref_Hz=30"]).run().summary
        self.assertEqual(a, b)
        self.assertEqual(a, c)

    def test_bad_trace_requests(self):
        c = cutdrive.Case(A_START, overrides={"run.duration_s": 0.1})
        with self.assertRaises(cutdrive.InputError) as e:
            c.run(trace=["motor_torque", "no_such_signal"])
        self.assertIn("no_such_signal", str(e.exception))
        with self.assertRaises(cutdrive.InputError):
            c.run(trace=True, every=0)

    def test_failed_run_raises_solver_error_with_what_it_measured(self):
        over = dict(A_SHORT, **{"solver.step_budget": 10})
        c = cutdrive.Case(A_CUT, overrides=over)
        with self.assertRaises(cutdrive.SolverError) as e:
            c.run(trace=["motor_torque"])
        want = cli_summary(A_CUT, over)
        self.assertEqual(e.exception.status, "budget exceeded")
        self.assertEqual(str(e.exception), want["message"])
        r = e.exception.result
        self.assertEqual((r.status, r.reason), (want["status"], want["message"]))
        self.assertEqual(r.summary["t_end_s"], want["t_end_s"])
        self.assertGreater(len(r.trace), 0)  # the trace up to the failure
        r2 = c.run(check=False)
        self.assertEqual((r2.status, r2.ok), ("budget exceeded", False))


class RightHandSide(unittest.TestCase):
    def test_jacobian_against_finite_differences(self):
        c = cutdrive.Case(A_START)
        y = c.initial_state()
        t = 0.05
        # a state off rest: a few explicit steps of the model itself
        for _ in range(200):
            y = y + 1e-5 * c.rhs(t, y)
        f0, jac = c.rhs(t, y), c.jacobian(t, y)
        n = len(y)
        self.assertEqual(jac.shape, (n, n))
        fd = np.empty((n, n))
        for j in range(n):
            h = 1e-7 * max(1.0, abs(y[j]))
            yp = y.copy()
            yp[j] += h
            fd[:, j] = (c.rhs(t, yp) - f0) / h
        scale = np.maximum(np.abs(fd).max(axis=0), 1e-300)
        worst = (np.abs(jac - fd).max(axis=0) / scale).max()
        self.assertLess(worst, 1e-3, "J[:, j] against (f(y + h e_j) - f(y)) / h, relative to the column")

    def test_rhs_shape_is_checked(self):
        c = cutdrive.Case(A_START)
        with self.assertRaises(ValueError):
            c.rhs(0.0, np.zeros(3))

    @unittest.skipIf(scipy is None, "SciPy is not installed")
    def test_scipy_integration_of_the_rhs_agrees_with_the_librarys_run(self):
        """A smooth case: the first 0.3 s of the start-up ramp (no cutting, no ramp end, the
        current limit below its threshold); both integrators at tight tolerances."""
        T = 0.3
        tight = {"run.duration_s": T, "solver.rtol": 1e-9, "solver.max_order": 5, "solver.atol_angle_rad": 1e-9,
                 "solver.atol_twist_rad": 1e-12, "solver.atol_speed_rad_s": 1e-9, "solver.atol_flux_Wb": 1e-9,
                 "solver.atol_voltage_V": 1e-7, "solver.atol_current_A": 1e-7}
        lib = cutdrive.Case(A_START, overrides=tight).run(trace=["rotor_speed", "head_speed", "motor_torque"])
        c = cutdrive.Case(A_START, overrides=tight)
        y0 = c.initial_state()
        sol = scipy.integrate.solve_ivp(c.rhs, (0.0, T), y0, method="BDF", jac=c.jacobian, rtol=1e-7,
                                        atol=1e-9 * np.maximum(1.0, np.abs(y0)), dense_output=True)
        self.assertTrue(sol.success, sol.message)
        for t in (0.1, 0.2, 0.3):
            k = int(np.argmin(np.abs(lib.trace["t"] - t)))
            self.assertAlmostEqual(lib.trace["t"][k], t, places=9)
            sig = c.signals_at(t, sol.sol(t))
            for name, tol in (("rotor_speed", 1e-5), ("head_speed", 1e-5), ("motor_torque", 1e-4)):
                got, want = sig[c.signal_index(name)], lib.trace[name][k]
                self.assertLess(abs(got / want - 1), tol, f"{name} at {t} s: SciPy {got}, library {want}")


class Threads(unittest.TestCase):
    CASES = [(A_CUT, dict(A_SHORT, **{"inverter.f_ref_Hz": 40})), (A_CUT, dict(A_SHORT, **{"rock.rc_MPa": 70})),
             (B_STEADY, B_STEADY_SHORT), (B_SHOCK, B_SHOCK_SHORT)]

    def test_two_threads_give_the_serial_results(self):
        serial = [cutdrive.Case(p, overrides=o).run(trace=["motor_torque"]) for p, o in self.CASES]
        parallel = [None] * len(self.CASES)

        def worker(first):
            for i in range(first, len(self.CASES), 2):
                p, o = self.CASES[i]
                parallel[i] = cutdrive.Case(p, overrides=o).run(trace=["motor_torque"])

        threads = [threading.Thread(target=worker, args=(k,)) for k in (0, 1)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for s, p in zip(serial, parallel):
            self.assertEqual(s.summary, p.summary)
            np.testing.assert_array_equal(s.trace, p.trace)

    def test_a_run_does_not_hold_the_gil(self):
        """While one thread is inside the library, Python code runs on another: the main thread
        keeps counting through the run (the times it counted at span most of the run). Were
        the GIL held, it could count only in the run's Python parts and one switch interval
        (1 ms here) of a run that takes a few hundred."""
        c = cutdrive.Case(os.path.join(os.path.dirname(A_CUT), "startup_svpwm.ini"), overrides={"run.duration_s": 0.3})
        started, done, stamps = threading.Event(), threading.Event(), []
        span = {}

        def run():
            started.set()
            span["t0"] = time.perf_counter()
            c.run()
            span["t1"] = time.perf_counter()
            done.set()

        old = sys.getswitchinterval()
        sys.setswitchinterval(0.001)
        try:
            t = threading.Thread(target=run)
            t.start()
            started.wait()
            while not done.is_set():
                stamps.append(time.perf_counter())
            t.join()
        finally:
            sys.setswitchinterval(old)
        inside = [s for s in stamps if span["t0"] <= s <= span["t1"]]
        run_s = span["t1"] - span["t0"]
        self.assertGreater(run_s, 0.05)
        self.assertGreater(inside[-1] - inside[0], 0.5 * run_s, f"the main thread counted over {inside[-1] - inside[0]:.3f} s of a {run_s:.3f}-s run")


if __name__ == "__main__":
    unittest.main()
