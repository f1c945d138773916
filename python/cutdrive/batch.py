"""Many runs at once: sweep() and optimise() over libcutdrive_batch (optim/cutdrive_batch.h),
that is over the case runner and the design optimiser that `cutdrive sweep` and `cutdrive
optimise` use. The runs go on the library's OpenMP threads; the calling Python thread waits
without the GIL (ctypes releases it), so other Python threads go on meanwhile. Every run loads
its own case, so the numbers do not depend on the thread count.
"""
import ctypes
import itertools
import math

import numpy as np

from . import _lib
from ._lib import batch as lib
from .case import Case, format_value, override_strings
from .errors import InputError, optional


class SweepResult:
    """A sweep's rows, as `cutdrive sweep`'s table has them: .parameters (their keys), .figures
    (the summary keys asked for), .points (one row of parameter values per case), .rows (each
    case's status cell: "ok", "warning: CHECK", "failed: STATUS, REASON"), .status (the
    library's status of each run in words) and .values (cases x figures; NaN where a figure does
    not apply and, as the table leaves them blank, in a failed row). .table is all of it as a
    NumPy structured array (fields "case", the parameters, "status", the figures)."""

    def __init__(self, case_path, parameters, figures, points, rows, status, values, wall_s):
        self.case_path = case_path
        self.parameters = parameters
        self.figures = figures
        self.points = points
        self.rows = rows
        self.status = status
        self.values = values
        self.wall_s = wall_s

    def __len__(self):
        return len(self.rows)

    @property
    def table(self):
        width = max([len(r) for r in self.rows] + [1])
        dtype = [("case", np.int64)] + [(k, np.float64) for k in self.parameters] + [("status", f"U{width}")] + \
                [(k, np.float64) for k in self.figures]
        t = np.zeros(len(self.rows), dtype=dtype)
        t["case"] = np.arange(len(self.rows))
        for i, k in enumerate(self.parameters):
            t[k] = self.points[:, i]
        t["status"] = self.rows
        for i, k in enumerate(self.figures):
            t[k] = self.values[:, i]
        return t

    def to_pandas(self):
        """The table as a pandas DataFrame."""
        pd = optional("pandas", "SweepResult.to_pandas", "python3-pandas")
        t = self.table
        return pd.DataFrame({name: t[name] for name in t.dtype.names})

    def __repr__(self):
        ok = sum(r == "ok" for r in self.rows)
        return f"<cutdrive.SweepResult of {self.case_path}: {len(self.rows)} cases, {ok} ok>"


def _points(parameters, mode):
    keys = list(parameters)
    values = [list(parameters[k]) for k in keys]
    if not keys:
        raise InputError("sweep: no parameter to vary (parameters={'section.key': [values], ...})", "bad input")
    for k, v in zip(keys, values):
        if not v:
            raise InputError(f"sweep: parameter {k} has no values", "bad input")
    if mode == "grid":  # every combination, the first parameter slowest (as cutdrive sweep)
        return keys, list(itertools.product(*values))
    if mode == "list":  # the i-th values of every parameter together
        if len({len(v) for v in values}) != 1:
            raise InputError("sweep: mode 'list' needs as many values of every parameter: "
                             + ", ".join(f"{k} {len(v)}" for k, v in zip(keys, values)), "bad input")
        return keys, list(zip(*values))
    raise InputError(f"sweep: mode '{mode}': expected grid or list", "bad input")


def _base(case, overrides):
    """The case file and the fixed overrides: a path and overrides, or a Case (its file and
    overrides first, then these)."""
    if isinstance(case, Case):
        return case.path, list(case.overrides) + override_strings(overrides)
    return str(case), override_strings(overrides)


def _check_threads(threads):
    if not isinstance(threads, int) or threads < 0:
        raise InputError(f"threads = {threads!r}: expected 0 (OpenMP's default) or a number of threads", "bad input")


def sweep(case, parameters, figures, overrides=None, mode="grid", replicates=0, threads=0):
    """Runs the case at every point of parameters and returns a SweepResult.

    case: the case file (or a Case: its file and overrides); parameters: {"section.key": [values], ...} (grid: every combination,
    the first parameter slowest; mode="list": the i-th values together); figures: the summary
    keys to report; overrides: fixed ones for every case ({"run.duration_s": 3.5}); replicates:
    0 runs each case as its file says, N over N rocks (a figure may then be FIGURE_p95, a plain
    figure being the mean); threads: 0 for OpenMP's default. Every case is loaded before any
    runs: a key or value the case refuses raises InputError naming the case."""
    _check_threads(threads)
    keys, points = _points(parameters, mode)
    figures = [figures] if isinstance(figures, str) else list(figures)
    case, fixed = _base(case, overrides)
    err = _lib.err_buffer()
    b = lib.cd_batch_create(case.encode(), len(fixed), _lib.strings(fixed), len(figures), _lib.strings(figures),
                            replicates, err, len(err))
    if not b:
        raise InputError(f"sweep: {_lib.text(err.value)}", "bad input")
    try:
        for c, point in enumerate(points):
            own = [f"{k}={format_value(v)}" for k, v in zip(keys, point)]
            if lib.cd_batch_add(b, len(own), _lib.strings(own), 1, err, len(err)) < 0:
                raise InputError(f"sweep: case {c} ({', '.join(own)}): {_lib.text(err.value)}", "bad input")
        lib.cd_batch_run(b, threads)
        n = lib.cd_batch_n_runs(b)
        rows = [_lib.text(lib.cd_batch_row(b, i)) for i in range(n)]
        status = [_lib.status_words(lib.cd_batch_status(b, i)) for i in range(n)]
        # a failed row's figures are those of a run cut short: NaN, as the table leaves them blank
        values = np.array([[lib.cd_batch_value(b, i, k) if lib.cd_batch_status(b, i) == _lib.OK else math.nan
                            for k in range(len(figures))] for i in range(n)], dtype=np.float64).reshape(n, len(figures))
        wall = np.array([lib.cd_batch_wall_s(b, i) for i in range(n)])
    finally:
        lib.cd_batch_destroy(b)
    pts = np.array(points, dtype=np.float64).reshape(len(points), len(keys))
    return SweepResult(case, keys, figures, pts, rows, status, values, wall)


class OptimisationResult:
    """An optimisation's answer: .feasible, .row (the table's cell: "ok", "infeasible: LIMITS",
    "failed: REASON", ...), .x (parameter -> value at the end point; None when no point is
    feasible), .objective (its figure there), .constraints (key -> (value, active): active when
    within 1 % of its limit or violated), .report (key -> value), .evals (over every start) and
    .result (NLopt's: "XTOL_REACHED", "MAXEVAL_REACHED", ...)."""

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def __repr__(self):
        return f"<cutdrive.OptimisationResult {self.row!r}: {self.objective_key} = {self.objective} at {self.x}>"


def _constraints(constraints):
    """[(key, "<=" | ">=", limit), ...] from that list or from {key: ("<=", limit)}."""
    items = constraints.items() if isinstance(constraints, dict) else [(c[0], tuple(c[1:])) for c in constraints]
    out = []
    for key, rule in items:
        if len(rule) != 2 or rule[0] not in ("<=", ">="):
            raise InputError(f"optimise: constraint on {key}: expected ('<=', limit) or ('>=', limit), got {rule!r}",
                             "bad input")
        out.append((key, rule[0], float(rule[1])))
    return out


def optimise(case, parameters, objective, maximise=False, constraints=(), report=(), overrides=None, algorithm=None,
             xtol=None, max_evals=None, starts=None, replicates=0, threads=0):
    """Minimises (or, maximise=True, maximises) the summary figure objective over the parameters
    with design_opt's multistart (every start a deterministic point; the best feasible end point
    wins), the starts in parallel on threads (0: OpenMP's default).

    parameters: {"section.key": (min, max)} or (min, max, "log") for a log-scaled search (at most
    4); constraints: {figure: ("<=", limit)} or [(figure, ">=", limit), ...] (at most 8; a run
    that fails or whose checks fire is infeasible); report: further figures at the optimum;
    algorithm: cobyla (the default), neldermead, sbplx or bobyqa; xtol (in the unit box),
    max_evals (per start) and starts as `cutdrive optimise`'s [optimiser] section (1e-3, 40, 3)."""
    _check_threads(threads)
    case, fixed = _base(case, overrides)
    cons = _constraints(constraints)
    report = [report] if isinstance(report, str) else list(report)
    err = _lib.err_buffer()

    def refuse(what):
        raise InputError(f"optimise: {what}{_lib.text(err.value)}", "bad input")

    o = lib.cd_optimisation_create(case.encode(), len(fixed), _lib.strings(fixed), objective.encode(), 1 if maximise else 0,
                                   replicates, err, len(err))
    if not o:
        refuse("")
    try:
        for key, bounds in parameters.items():
            if len(bounds) not in (2, 3) or (len(bounds) == 3 and bounds[2] not in ("log", "linear")):
                raise InputError(f"optimise: parameter {key}: expected (min, max) or (min, max, 'log'), got {bounds!r}",
                                 "bad input")
            log = len(bounds) == 3 and bounds[2] == "log"
            if lib.cd_optimisation_add_parameter(o, key.encode(), float(bounds[0]), float(bounds[1]), log, err, len(err)) != 0:
                refuse("")
        for key, rel, limit in cons:
            if lib.cd_optimisation_add_constraint(o, key.encode(), limit, rel == "<=", err, len(err)) != 0:
                refuse("")
        for key in report:
            if lib.cd_optimisation_add_report(o, key.encode(), err, len(err)) != 0:
                refuse("report: ")
        if lib.cd_optimisation_configure(o, algorithm.encode() if algorithm else None, xtol or 0.0, max_evals or 0,
                                         starts or 0, err, len(err)) != 0:
            refuse("")
        if lib.cd_optimisation_solve(o, threads, err, len(err)) != 0:
            refuse("")
        feasible = bool(lib.cd_optimisation_feasible(o))
        active = ctypes.c_int()
        con = {}
        for i, (key, rel, limit) in enumerate(cons):
            v = lib.cd_optimisation_constraint(o, i, ctypes.byref(active))
            con[key] = (None if not math.isfinite(v) else v, bool(active.value))
        res = OptimisationResult(
            case_path=case, feasible=feasible, row=_lib.text(lib.cd_optimisation_row(o)),
            x={k: lib.cd_optimisation_x(o, i) for i, k in enumerate(parameters)} if feasible else None,
            objective_key=objective, objective=_finite(lib.cd_optimisation_objective(o)), constraints=con,
            report={k: _finite(lib.cd_optimisation_report(o, i)) for i, k in enumerate(report)},
            evals=lib.cd_optimisation_evals(o), result=_lib.text(lib.cd_optimisation_result(o)))
    finally:
        lib.cd_optimisation_destroy(o)
    return res


def _finite(v):
    return v if math.isfinite(v) else None
