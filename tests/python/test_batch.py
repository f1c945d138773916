"""cutdrive.sweep and cutdrive.optimise against `cutdrive sweep` and `cutdrive optimise`: the
same cases through the same runner give the same table."""
import os
import tempfile
import threading
import unittest

import numpy as np

import cutdrive
from cutdrive_testing import A_CUT, A_SHORT, B_SHOCK, B_SHOCK_SHORT, cell, cli, read_csv_table

FIGURES = ["mean_head_speed_rad_s", "mean_motor_torque_Nm", "peak_motor_torque_Nm", "mean_rms_current_A",
           "specific_energy_kWh_m3", "output_m3_h"]


def study_file(folder, case, fixed, params, metrics, mode="grid"):
    """A sweep study file for the program with the same cases."""
    text = [f"[study]\ncase = {case}\nset = {'; '.join(f'{k}={v}' for k, v in fixed.items())}\n",
            f"metrics = {', '.join(metrics)}\n[sweep]\nmode = {mode}\n"]
    for i, (key, values) in enumerate(params.items()):
        text.append(f"[parameter p{i}]\nkey = {key}\nvalues = {', '.join(repr(v) for v in values)}\n")
    path = os.path.join(folder, "study.ini")
    with open(path, "w") as f:
        f.write("".join(text))
    return path


class Sweep(unittest.TestCase):
    def program_table(self, case, fixed, params, metrics, mode="grid"):
        with tempfile.TemporaryDirectory() as tmp:
            study = study_file(tmp, case, fixed, params, metrics, mode)
            cli("sweep", study, "--out", os.path.join(tmp, "out"), "--threads", "2")
            return read_csv_table(os.path.join(tmp, "out", "sweep.csv"))

    def assert_same_table(self, got, head, rows):
        self.assertEqual(head, ["case"] + got.parameters + ["status"] + got.figures)
        self.assertEqual(len(rows), len(got))
        for i, row in enumerate(rows):
            mine = [str(i)] + [cell(v) for v in got.points[i]] + [got.rows[i]] + [cell(v) for v in got.values[i]]
            self.assertEqual(mine, row, f"case {i}")

    def test_grid_equals_the_program_table(self):
        params = {"rock.rc_MPa": [20, 50, 80], "inverter.f_ref_Hz": [40, 50.5]}
        got = cutdrive.sweep(A_CUT, params, FIGURES, overrides=A_SHORT, threads=2)
        self.assertEqual(len(got), 6)
        self.assertEqual(list(got.points[1]), [20, 50.5])  # the first parameter slowest
        self.assert_same_table(got, *self.program_table(A_CUT, A_SHORT, params, FIGURES))

    def test_list_mode_and_machine_b_with_a_failed_row(self):
        """Machine B, mode list, and a row that fails its step budget: the program's cell and its
        blank figures."""
        params = {"rock.f": [6, 8], "solver.step_budget": [1000000, 20]}
        figures = ["mean_em_torque_Nm", "peak_total_power_W"]
        got = cutdrive.sweep(B_SHOCK, params, figures, overrides=B_SHOCK_SHORT, mode="list")
        self.assertEqual(got.status, ["ok", "budget exceeded"])
        self.assertTrue(got.rows[1].startswith("failed: budget exceeded, step budget exceeded at t = "), got.rows[1])
        self.assertTrue(np.isnan(got.values[1]).all())
        self.assert_same_table(got, *self.program_table(B_SHOCK, B_SHOCK_SHORT, params, figures, mode="list"))

    def test_threads_do_not_change_a_number(self):
        params = {"rock.rc_MPa": [30, 60], "cutting.seed": [1, 2, 3]}
        one = cutdrive.sweep(A_CUT, params, FIGURES, overrides=A_SHORT, threads=1)
        two = cutdrive.sweep(A_CUT, params, FIGURES, overrides=A_SHORT, threads=2)
        np.testing.assert_array_equal(one.values, two.values)
        self.assertEqual(one.rows, two.rows)

    def test_two_python_threads_sweeping_at_once(self):
        params = {"rock.rc_MPa": [30, 60]}
        serial = [cutdrive.sweep(A_CUT, params, FIGURES, overrides=dict(A_SHORT, **{"inverter.f_ref_Hz": f})) for f in (40, 50)]
        got = [None, None]

        def work(i, f):
            got[i] = cutdrive.sweep(A_CUT, params, FIGURES, overrides=dict(A_SHORT, **{"inverter.f_ref_Hz": f}), threads=1)

        threads = [threading.Thread(target=work, args=(i, f)) for i, f in enumerate((40, 50))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for s, g in zip(serial, got):
            np.testing.assert_array_equal(s.values, g.values)

    def test_table_and_pandas(self):
        got = cutdrive.sweep(A_CUT, {"rock.rc_MPa": [30, 60]}, ["output_m3_h"], overrides=A_SHORT)
        t = got.table
        self.assertEqual(t.dtype.names, ("case", "rock.rc_MPa", "status", "output_m3_h"))
        self.assertEqual(list(t["status"]), ["ok", "ok"])
        try:
            import pandas  # noqa: F401
        except ImportError:
            self.skipTest("pandas is not installed")
        self.assertEqual(list(got.to_pandas()["rock.rc_MPa"]), [30.0, 60.0])

    def test_a_case_object_as_the_base(self):
        base = cutdrive.Case(A_CUT, overrides={"inverter.f_ref_Hz": 40})
        a = cutdrive.sweep(base, {"rock.rc_MPa": [30]}, ["output_m3_h", "mean_head_speed_rad_s"], overrides=A_SHORT)
        b = cutdrive.sweep(A_CUT, {"rock.rc_MPa": [30]}, ["output_m3_h", "mean_head_speed_rad_s"],
                           overrides=dict({"inverter.f_ref_Hz": 40}, **A_SHORT))
        np.testing.assert_array_equal(a.values, b.values)
        self.assertEqual(a.case_path, A_CUT)

    def test_bad_input_is_refused_before_anything_runs(self):
        for params, figures, words in (({"rock.rc_MPa": [20, 1000]}, FIGURES, "case 1 (rock.rc_MPa=1000)"),
                                       ({"rock.rc_MPa": [20]}, ["output_m3"], "'output_m3' is not a summary figure"),
                                       ({"rock.no_such_key": [1]}, FIGURES, "unknown key 'no_such_key'"),
                                       ({"rock.rc_MPa": []}, FIGURES, "has no values")):
            with self.subTest(params=params), self.assertRaises(cutdrive.InputError) as e:
                cutdrive.sweep(A_CUT, params, figures, overrides=A_SHORT)
            self.assertIn(words, str(e.exception))
        with self.assertRaises(cutdrive.InputError):
            cutdrive.sweep(A_CUT, {"rock.rc_MPa": [20, 30], "inverter.f_ref_Hz": [40]}, FIGURES, mode="list")

    def test_replicates(self):
        got = cutdrive.sweep(A_CUT, {"rock.rc_MPa": [40]}, ["specific_energy_kWh_m3_mean", "specific_energy_kWh_m3_std"],
                             overrides=A_SHORT, replicates=3)
        runs = [cutdrive.Case(A_CUT, overrides=dict(A_SHORT, **{"rock.rc_MPa": 40, "cutting.seed": s})).run()
                for s in self.seeds(3)]
        e = [r.summary["specific_energy_kWh_m3"] for r in runs]
        self.assertAlmostEqual(got.values[0, 0], float(np.mean(e)), places=12)
        self.assertAlmostEqual(got.values[0, 1], float(np.std(e, ddof=1)), places=12)

    @staticmethod
    def seeds(n):
        seed = cutdrive.Case(A_CUT).param_value("cutting.seed")
        return [int(seed) + i for i in range(n)]


class Optimise(unittest.TestCase):
    def test_speed_problem_equals_the_program_table(self):
        """studies/examples/optimise_speed.ini's problem for its 30-MPa rock: the same optimum,
        objective and evaluations as `cutdrive optimise speed`."""
        fixed = {"run.duration_s": 3.5, "solver.step_budget": 30000}
        limit = 0.8 * cutdrive.Case(A_CUT).param_value("motor rating.breakdown_torque_Nm")
        got = cutdrive.optimise(A_CUT, {"inverter.f_ref_Hz": (10, 100)}, "specific_energy_kWh_m3",
                                constraints={"peak_motor_torque_Nm": ("<=", limit), "mean_rms_current_A": ("<=", 188)},
                                report=["mean_head_speed_rad_s", "output_m3_h"], overrides=dict(fixed, **{"rock.rc_MPa": 30}),
                                xtol=2e-3, max_evals=10, starts=2, threads=2)
        with tempfile.TemporaryDirectory() as tmp:
            study = os.path.join(tmp, "speed.ini")
            with open(os.path.join(os.path.dirname(A_CUT), "..", "..", "studies", "examples", "optimise_speed.ini")) as f:
                text = f.read().replace("../../data/r130/cutting.ini", A_CUT).replace("rocks = 30, 60", "rocks = 30")
            text = text.replace("enabled = on", "enabled = off")
            with open(study, "w") as f:
                f.write(text)
            cli("optimise", "speed", study, "--out", os.path.join(tmp, "out"), "--threads", "2")
            head, rows = read_csv_table(os.path.join(tmp, "out", "speed_schedule.csv"))
        row = dict(zip(head, rows[0]))
        self.assertTrue(got.feasible)
        self.assertEqual(got.row, "ok")
        self.assertEqual(cell(got.x["inverter.f_ref_Hz"]), row["inverter.f_ref_Hz"])
        self.assertEqual(cell(got.objective), row["specific_energy_kWh_m3"])
        self.assertEqual(cell(got.constraints["peak_motor_torque_Nm"][0]), row["peak_motor_torque_Nm"])
        self.assertEqual(cell(got.report["output_m3_h"]), row["output_m3_h"])
        self.assertEqual(str(got.evals), row["evaluations"])
        self.assertEqual(got.result, row["nlopt_result"])
        # the optimum is a run of the case: the same figure from a run at x
        at = cutdrive.Case(A_CUT, overrides=dict(fixed, **{"rock.rc_MPa": 30, "inverter.f_ref_Hz": got.x["inverter.f_ref_Hz"]}))
        self.assertEqual(at.run().summary["specific_energy_kWh_m3"], got.objective)

    def test_infeasible_problem(self):
        got = cutdrive.optimise(A_CUT, {"inverter.f_ref_Hz": (20, 60)}, "specific_energy_kWh_m3",
                                constraints=[("mean_rms_current_A", "<=", 1.0)], overrides=A_SHORT, max_evals=4, starts=1)
        self.assertFalse(got.feasible)
        self.assertIsNone(got.x)
        self.assertTrue(got.row.startswith("infeasible: mean_rms_current_A = "), got.row)

    def test_bad_problems(self):
        for kw, words in ((dict(objective="no_such_figure"), "'no_such_figure' is not a summary figure"),
                          (dict(parameters={"inverter.f_ref_Hz": (20, 1000)}), "the case refuses inverter.f_ref_Hz = 1000"),
                          (dict(parameters={"inverter.f_ref_Hz": (60, 20)}), "expected finite min < max"),
                          (dict(algorithm="newton"), "algorithm 'newton'"),
                          (dict(constraints={"mean_rms_current_A": ("<", 1)}), "expected ('<=', limit)")):
            args = dict(case=A_CUT, parameters={"inverter.f_ref_Hz": (20, 60)}, objective="specific_energy_kWh_m3",
                        overrides=A_SHORT)
            args.update(kw)
            with self.subTest(kw=kw), self.assertRaises(cutdrive.InputError) as e:
                cutdrive.optimise(**args)
            self.assertIn(words, str(e.exception))


if __name__ == "__main__":
    unittest.main()
