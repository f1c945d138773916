"""cutdrive: the roadheader cutting-head drive simulator from Python.

A pure-Python module over the C library (libcutdrive.so and libcutdrive_batch.so, through
ctypes; NumPy; pandas and matplotlib where present):

    import cutdrive
    case = cutdrive.Case("data/r130/cutting.ini", overrides={"inverter.f_ref_Hz": 40})
    result = case.run(trace=["motor_torque", "head_speed"], every=10)
    print(result.summary["specific_energy_kWh_m3"], result.trace["motor_torque"].max())
    table = cutdrive.sweep("data/r130/cutting.ini", {"rock.rc_MPa": [40, 55, 70]}, ["peak_motor_torque_Nm"])

Case: a case file with overrides, its resolved parameters (.params), states, signals, the
right-hand side and Jacobian (for other integrators) and runs (Result: .summary, .trace,
.status, .reason). sweep and optimise run many cases on the library's threads, without the
GIL. Errors: InputError (bad input, with the library's message: file, line, key) and
SolverError (a failed run). README.md, "Python", says how to use it from the build tree.
"""
from ._lib import core as _core
from .batch import OptimisationResult, SweepResult, optimise, sweep
from .case import Case, Param, Quantity, Result
from .errors import CutdriveError, InputError, SolverError
from .plotting import plot_trace

__all__ = ["Case", "Param", "Quantity", "Result", "sweep", "SweepResult", "optimise", "OptimisationResult", "plot_trace",
           "CutdriveError", "InputError", "SolverError", "version", "build_id"]


def version():
    """The library's version: what `cutdrive version` prints."""
    return _core.cd_version().decode()


def build_id():
    """The hash of the sources the library was built from (16 hex digits)."""
    return _core.cd_build_id().decode()
