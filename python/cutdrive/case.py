"""A case (a parameter set built into a model) and the result of one run of it."""
import contextlib
import csv
import ctypes
import math
import os
import tempfile
import threading
import warnings
import weakref
from typing import NamedTuple, Optional

import numpy as np

from . import _lib
from ._lib import core
from .errors import InputError, SolverError, optional


class Quantity(NamedTuple):
    """A state or a signal of a case: its name and unit, as the library gives them."""
    name: str
    unit: str


class Param(NamedTuple):
    """One resolved parameter (what `cutdrive params` lists): the value as written (a missing
    key: its default), the unit, meaning and MODELS.md place from the parameter catalogue, the
    model's default (None where it has none), where the value came from ("FILE:LINE", "--set"
    for an override, "default") and whether the case needs it."""
    section: str
    key: str
    value: Optional[str]
    unit: str
    default: Optional[str]
    where: str
    required: bool
    meaning: str
    models: str

    @property
    def name(self):
        """The key as an override names it: "section.key"."""
        return f"{self.section}.{self.key}"


def format_value(v):
    """An override's value as the library reads it: a float by its round-tripping repr, True and
    False as on and off, anything else as str()."""
    if isinstance(v, bool):
        return "on" if v else "off"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def override_strings(overrides):
    """{"inverter.f_ref_Hz": 25, ...} (or an iterable of "section.key=value") as the library's
    "section.key=value" strings, in order."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{k}={format_value(v)}" for k, v in overrides.items()]
    if isinstance(overrides, str):
        return [overrides]
    return [str(s) for s in overrides]


def _figure(v):
    return None if not math.isfinite(v) else v


def _status_of(rc, warning):
    if rc == _lib.OK:
        return "warning" if warning else "ok"
    return _lib.status_words(rc)


class Result:
    """One run: .status ("ok", "warning" when a check fired, or the failure: "solver failed",
    "budget exceeded", "tripped", ...), .reason (why it failed, or the check that fired; "" when
    ok), .summary (figure -> value, None where a figure does not apply: the keys of
    `cutdrive simulate --summary`), .solver (the solver's counters and wall times), .trace (a
    NumPy structured array, one field per column: "t" in s and the signals by name; None
    without a trace) and .units (field -> unit)."""

    def __init__(self, status, reason, summary, solver, trace, units, case_path):
        self.status = status
        self.reason = reason
        self.summary = summary
        self.solver = solver
        self.trace = trace
        self.units = units
        self.case_path = case_path

    @property
    def ok(self):
        """True when the run finished and passed its checks."""
        return self.status == "ok"

    def to_pandas(self):
        """The trace as a pandas DataFrame (columns as the trace's fields; units in .attrs)."""
        if self.trace is None:
            raise ValueError("this run has no trace: run(trace=[...]) or run(trace=True)")
        pd = optional("pandas", "Result.to_pandas", "python3-pandas")
        df = pd.DataFrame({name: self.trace[name] for name in self.trace.dtype.names})
        df.attrs["units"] = dict(self.units)
        return df

    def __repr__(self):
        n = 0 if self.trace is None else len(self.trace)
        return f"<cutdrive.Result {self.status!r} of {self.case_path}, {len(self.summary)} figures, {n} trace rows>"


# the solver's counters in a summary (cd_summary_get's keys that are not figures)
SOLVER_KEYS = ("steps", "rhs_evals", "lin_setups", "jac_evals", "nonlin_iters", "nonlin_fails", "err_test_fails",
               "samples", "wall_s", "solver_wall_s")


class Case:
    """A case file with overrides, loaded and built: Case("data/r130/cutting.ini",
    overrides={"inverter.f_ref_Hz": 25}) or Case(path, **{"rock.rc_MPa": 70}).

    A bad file, key or value raises InputError with the library's message; a key given by its
    former name (renamed for the naming rule) is read, with a FutureWarning. The case owns its
    model; its calls are serialised by a lock of its own, so use one Case per thread to run in
    parallel (the library releases the GIL during runs)."""

    def __init__(self, path, overrides=None, **more):
        given = dict(overrides) if isinstance(overrides, dict) else None
        if given is not None:
            given.update(more)
            strings = override_strings(given)
        else:
            strings = override_strings(overrides) + override_strings(more)
        self.path = os.fspath(path)
        self.overrides = tuple(strings)
        self._lock = threading.Lock()
        err = _lib.err_buffer()
        arr = _lib.strings(strings)
        handle = core.cd_case_load(self.path.encode(), len(strings), arr, err, len(err))
        if not handle:
            raise InputError(_lib.text(err.value), "bad input")
        self._handle = handle
        self._finalizer = weakref.finalize(self, core.cd_case_destroy, handle)
        self.states = tuple(Quantity(_lib.text(core.cd_case_state_name(handle, i)), _lib.text(core.cd_case_state_unit(handle, i)))
                            for i in range(core.cd_case_n_states(handle)))
        self.signals = tuple(Quantity(_lib.text(core.cd_case_signal_name(handle, i)), _lib.text(core.cd_case_signal_unit(handle, i)))
                             for i in range(core.cd_case_n_signals(handle)))
        self.params = self._resolved_params()
        self.notes = _lib.text(core.cd_case_notes(handle))
        for line in self.notes.splitlines():  # keys given by their former names: what the program notes on stderr
            warnings.warn(f"cutdrive: {line}", FutureWarning, stacklevel=2)
        buf = ctypes.create_string_buffer(512)
        core.cd_case_drive_description(handle, buf, len(buf))
        self.drive = _lib.text(buf.value)
        core.cd_case_solver_description(handle, buf, len(buf))
        self.solver = _lib.text(buf.value)

    # ---- lifetime
    def close(self):
        """Frees the model now (else when the Case is garbage-collected)."""
        with self._lock:
            self._finalizer()
            self._handle = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _h(self):
        if self._handle is None:
            raise ValueError("this Case is closed")
        return self._handle

    def __repr__(self):
        return f"<cutdrive.Case {self.path} {list(self.overrides)}: {len(self.states)} states, {len(self.signals)} signals>"

    # ---- what the case resolved
    def _resolved_params(self):
        out = {}
        use = _lib.ParamUse()
        for i in range(core.cd_case_n_params(self._handle)):
            if core.cd_case_param(self._handle, i, ctypes.byref(use)) != 0:
                continue
            unit, meaning, models = ctypes.c_char_p(), ctypes.c_char_p(), ctypes.c_char_p()
            if core.cd_param_describe(use.section, use.key, ctypes.byref(unit), ctypes.byref(meaning), ctypes.byref(models)) != 0:
                unit.value = meaning.value = models.value = None
            p = Param(_lib.text(use.section), _lib.text(use.key), _lib.text(use.value), _lib.text(unit.value) or "",
                      _lib.text(use.default_value), _lib.text(use.where), bool(use.required), _lib.text(meaning.value) or "",
                      _lib.text(models.value) or "")
            out[p.name] = p
        return out

    def param_value(self, key):
        """A number of the case's own data by its override key ("motor rating.rated_current_A"),
        as its files or overrides give it; None when the case does not give the key. Raises
        InputError when its value is not a number."""
        v = ctypes.c_double()
        with self._lock:
            rc = core.cd_case_param_value(self._h(), key.encode(), ctypes.byref(v))
        if rc < 0:
            raise InputError(f"{self.path}: '{key}' is not a number", "bad input")
        return None if rc > 0 else v.value

    def state_index(self, name):
        """The index of the state called name; KeyError when no state is."""
        for i, s in enumerate(self.states):
            if s.name == name:
                return i
        raise KeyError(f"'{name}' is not a state of {self.path}")

    def signal_index(self, name):
        """The index of the signal called name or named by its trace header ("head_speed_rad_s")."""
        i = core.cd_case_find_signal(self._h(), name.encode())
        if i < 0:
            raise KeyError(f"'{name}' is not a signal of {self.path} (see Case.signals)")
        return i

    # ---- the model, for other integrators
    def _vector(self, y):
        y = np.ascontiguousarray(y, dtype=np.float64)
        if y.shape != (len(self.states),):
            raise ValueError(f"y has shape {y.shape}; this case has {len(self.states)} states")
        return y

    def initial_state(self):
        """The state a run starts from (rest, or the operating point of the initial load)."""
        y = np.empty(len(self.states))
        with self._lock:
            core.cd_case_initial_state(self._h(), y.ctypes.data_as(_lib.P_double))
        return y

    def rhs(self, t, y):
        """dy/dt at (t, y) for the model exactly as a run integrates it. Cutting is active only
        after start_cutting (a run starts it at [cutting] start_s). Raises SolverError where the
        model gives a non-finite derivative."""
        y = self._vector(y)
        ydot = np.empty_like(y)
        with self._lock:
            rc = core.cd_case_rhs(self._h(), float(t), y.ctypes.data_as(_lib.P_double), ydot.ctypes.data_as(_lib.P_double))
        if rc != 0:
            raise SolverError(f"{self.path}: the right-hand side is not finite at t = {t} s (return {rc})", "solver failed")
        return ydot

    def jacobian(self, t, y):
        """The analytic Jacobian J[i, j] = d ydot_i / d y_j at (t, y), the one the library's solver
        uses (the head load's dependence on the heads' angles and the feed left out)."""
        y = self._vector(y)
        n = len(y)
        jac = np.empty(n * n)
        with self._lock:
            rc = core.cd_case_jacobian(self._h(), float(t), y.ctypes.data_as(_lib.P_double), jac.ctypes.data_as(_lib.P_double))
        if rc != 0:
            raise SolverError(f"{self.path}: the Jacobian cannot be evaluated at t = {t} s (return {rc})", "solver failed")
        return jac.reshape((n, n), order="F")

    def start_cutting(self, y):
        """Starts the cut at state y (the picks engage; what a run does at [cutting] start_s)."""
        y = self._vector(y)
        with self._lock:
            core.cd_case_start_cutting(self._h(), y.ctypes.data_as(_lib.P_double))

    def signals_at(self, t, y):
        """Every signal at (t, y), in the order of Case.signals."""
        y = self._vector(y)
        sig = np.empty(len(self.signals))
        with self._lock:
            core.cd_case_signals(self._h(), float(t), y.ctypes.data_as(_lib.P_double), sig.ctypes.data_as(_lib.P_double))
        return sig

    # ---- a run
    def _trace_columns(self, trace):
        if trace is None or trace is False or (not isinstance(trace, (bool, str)) and len(trace) == 0):
            return None
        if trace is True or trace == "all":
            return list(range(len(self.signals)))
        if isinstance(trace, str):
            trace = [trace]
        try:
            return [self.signal_index(name) for name in trace]
        except KeyError as e:
            raise InputError(f"trace: {e.args[0]}", "bad input") from None

    def run(self, trace=None, every=1, check=True):
        """Runs the case from rest to its end and returns a Result.

        trace: None (no trace), True (every signal) or a list of signal names ("motor_torque",
        or trace headers: "head_speed_rad_s"); every: keep every n-th output sample. With check
        (the default) a failed run raises SolverError (its .result holds the summary and the
        trace up to the failure) and bad input raises InputError; with check=False a failed run
        is returned with its .status and .reason."""
        if not isinstance(every, int) or every < 1:
            raise InputError(f"every = {every!r}: expected a whole number of samples >= 1", "bad input")
        cols = self._trace_columns(trace)
        summary = ctypes.create_string_buffer(core.cd_summary_size())
        err = _lib.err_buffer()
        # the trace goes through a file the run writes (cd_run_options), read back once it ends
        with tempfile.TemporaryDirectory(prefix="cutdrive-") if cols is not None else contextlib.nullcontext() as tmp:
            opt = _lib.RunOptions()
            path = os.path.join(tmp, "trace.csv") if tmp else None
            if cols is not None:
                opt.trace_path = path.encode()
                opt.trace_columns = ",".join(self.signals[i].name for i in cols).encode() if cols else None
            opt.trace_every = every
            with self._lock:
                rc = core.cd_case_run(self._h(), ctypes.byref(opt), summary, err, len(err))
                figures = self._figures(summary)
                warning = _lib.text(core.cd_summary_warning(summary))
                solver = {}
                v = ctypes.c_double()
                for key in SOLVER_KEYS:
                    if core.cd_summary_get(summary, key.encode(), ctypes.byref(v)) == 0:
                        solver[key] = v.value
            table, units = (None, {}) if cols is None else self._read_trace(path, cols)
        status = _status_of(rc, warning)
        reason = _lib.text(err.value) if rc != _lib.OK else warning
        result = Result(status, reason, figures, solver, table, units, self.path)
        if check and rc == _lib.ERR_INPUT:
            raise InputError(reason, status)
        if check and rc == _lib.ERR_MEMORY:
            raise MemoryError(reason)
        if check and rc != _lib.OK:
            raise SolverError(reason, status, result)
        return result

    @staticmethod
    def _figures(summary):
        v = ctypes.c_double()
        out = {}
        for i in range(core.cd_summary_n_figures(summary)):
            key = core.cd_summary_figure(summary, i, ctypes.byref(v))
            out[_lib.text(key)] = _figure(v.value)
        return out

    def _read_trace(self, path, cols):
        """The trace file the run wrote as a structured array: "t" and the signals by name."""
        names = ["t"] + [self.signals[i].name for i in cols]
        units = {"t": "s"}
        units.update({self.signals[i].name: self.signals[i].unit for i in cols})
        dtype = np.dtype([(n, np.float64) for n in names])
        if not os.path.exists(path):
            return np.zeros(0, dtype=dtype), units
        with open(path, newline="") as f:
            header = next(csv.reader(f), [])
            expected = ["t_s"] + [f"{self.signals[i].name}_{self.signals[i].unit}" for i in cols]
            if header != expected:
                raise RuntimeError(f"cutdrive: the trace's header {header[:4]}... is not the one asked for {expected[:4]}...")
            data = np.loadtxt(f, delimiter=",", comments="#", ndmin=2)
        table = np.zeros(data.shape[0] if data.size else 0, dtype=dtype)
        for k, n in enumerate(names):
            if data.size:
                table[n] = data[:, k]
        return table, units
