"""The two shared libraries through ctypes: libcutdrive.so (core/cutdrive.h: cases, their
right-hand side and Jacobian, runs, summaries, resolved parameters) and libcutdrive_batch.so
(optim/cutdrive_batch.h: many runs at once on the library's threads, the design optimiser).

Where they are: $CUTDRIVE_LIBRARY_DIR when set, else the folder _paths.py names relative to
this package (written by CMake: the build tree's BUILD/, or an install's P/lib). ctypes.CDLL
releases the GIL for the length of every call, so a run on one Python thread does not hold up
the others.
"""
import ctypes
import os

from . import _paths

_here = os.path.dirname(os.path.abspath(__file__))
LIBRARY_DIR = os.environ.get("CUTDRIVE_LIBRARY_DIR") or os.path.normpath(os.path.join(_here, _paths.LIBRARY_DIR))


def _open(name):
    path = os.path.join(LIBRARY_DIR, name)
    try:
        return ctypes.CDLL(path)
    except OSError as e:
        raise ImportError(f"cutdrive: cannot load {path} ({e}); build the project (cmake --build BUILD) and use "
                          f"PYTHONPATH=BUILD/python, or install it (cmake --install BUILD --prefix P)") from e


core = _open("libcutdrive.so")
batch = _open("libcutdrive_batch.so")

c_int, c_double, c_char_p, c_size_t, c_void_p = ctypes.c_int, ctypes.c_double, ctypes.c_char_p, ctypes.c_size_t, ctypes.c_void_p
P_double = ctypes.POINTER(c_double)
P_char_p = ctypes.POINTER(c_char_p)


class RunOptions(ctypes.Structure):
    """cd_run_options (cutdrive.h)."""
    _fields_ = [("trace_path", c_char_p), ("trace_columns", c_char_p), ("trace_every", c_int),
                ("probes", c_void_p), ("n_probes", c_int)]


class ParamUse(ctypes.Structure):
    """cd_param_use (cutdrive.h)."""
    _fields_ = [("section", c_char_p), ("key", c_char_p), ("value", c_char_p), ("default_value", c_char_p),
                ("where", c_char_p), ("required", c_int)]


def _declare(lib, name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)


_CORE = [
    ("cd_version", c_char_p), ("cd_build_id", c_char_p), ("cd_status_str", c_char_p, c_int),
    ("cd_case_load", c_void_p, c_char_p, c_int, P_char_p, c_char_p, c_size_t),
    ("cd_case_destroy", None, c_void_p),
    ("cd_case_n_states", c_int, c_void_p), ("cd_case_state_name", c_char_p, c_void_p, c_int),
    ("cd_case_state_unit", c_char_p, c_void_p, c_int), ("cd_case_initial_state", None, c_void_p, P_double),
    ("cd_case_rhs", c_int, c_void_p, c_double, P_double, P_double),
    ("cd_case_jacobian", c_int, c_void_p, c_double, P_double, P_double),
    ("cd_case_start_cutting", None, c_void_p, P_double),
    ("cd_case_n_signals", c_int, c_void_p), ("cd_case_signal_name", c_char_p, c_void_p, c_int),
    ("cd_case_signal_unit", c_char_p, c_void_p, c_int), ("cd_case_find_signal", c_int, c_void_p, c_char_p),
    ("cd_case_signals", None, c_void_p, c_double, P_double, P_double),
    ("cd_case_run", c_int, c_void_p, ctypes.POINTER(RunOptions), c_void_p, c_char_p, c_size_t),
    ("cd_summary_size", c_size_t), ("cd_summary_n_figures", c_int, c_void_p),
    ("cd_summary_figure", c_char_p, c_void_p, c_int, P_double), ("cd_summary_warning", c_char_p, c_void_p),
    ("cd_summary_get", c_int, c_void_p, c_char_p, P_double),
    ("cd_case_n_params", c_int, c_void_p), ("cd_case_param", c_int, c_void_p, c_int, ctypes.POINTER(ParamUse)),
    ("cd_case_param_value", c_int, c_void_p, c_char_p, P_double),
    ("cd_param_describe", c_int, c_char_p, c_char_p, P_char_p, P_char_p, P_char_p),
    ("cd_case_notes", c_char_p, c_void_p),
    ("cd_case_drive_description", None, c_void_p, c_char_p, c_size_t),
    ("cd_case_solver_description", None, c_void_p, c_char_p, c_size_t),
]
_BATCH = [
    ("cd_batch_max_overrides", c_int), ("cd_batch_max_keys", c_int),
    ("cd_batch_create", c_void_p, c_char_p, c_int, P_char_p, c_int, P_char_p, c_int, c_char_p, c_size_t),
    ("cd_batch_destroy", None, c_void_p),
    ("cd_batch_add", c_int, c_void_p, c_int, P_char_p, c_int, c_char_p, c_size_t),
    ("cd_batch_n_runs", c_int, c_void_p), ("cd_batch_run", c_int, c_void_p, c_int),
    ("cd_batch_status", c_int, c_void_p, c_int), ("cd_batch_row", c_char_p, c_void_p, c_int),
    ("cd_batch_message", c_char_p, c_void_p, c_int), ("cd_batch_value", c_double, c_void_p, c_int, c_int),
    ("cd_batch_wall_s", c_double, c_void_p, c_int),
    ("cd_optimisation_create", c_void_p, c_char_p, c_int, P_char_p, c_char_p, c_int, c_int, c_char_p, c_size_t),
    ("cd_optimisation_destroy", None, c_void_p),
    ("cd_optimisation_add_parameter", c_int, c_void_p, c_char_p, c_double, c_double, c_int, c_char_p, c_size_t),
    ("cd_optimisation_add_constraint", c_int, c_void_p, c_char_p, c_double, c_int, c_char_p, c_size_t),
    ("cd_optimisation_add_report", c_int, c_void_p, c_char_p, c_char_p, c_size_t),
    ("cd_optimisation_configure", c_int, c_void_p, c_char_p, c_double, c_int, c_int, c_char_p, c_size_t),
    ("cd_optimisation_solve", c_int, c_void_p, c_int, c_char_p, c_size_t),
    ("cd_optimisation_feasible", c_int, c_void_p), ("cd_optimisation_row", c_char_p, c_void_p),
    ("cd_optimisation_x", c_double, c_void_p, c_int), ("cd_optimisation_objective", c_double, c_void_p),
    ("cd_optimisation_constraint", c_double, c_void_p, c_int, ctypes.POINTER(c_int)),
    ("cd_optimisation_report", c_double, c_void_p, c_int), ("cd_optimisation_evals", c_int, c_void_p),
    ("cd_optimisation_result", c_char_p, c_void_p),
]
for _decl in _CORE:
    _declare(core, *_decl)
for _decl in _BATCH:
    _declare(batch, *_decl)

# cd_status (cutdrive.h)
OK, ERR_INPUT, ERR_SOLVER, ERR_BUDGET, ERR_MEMORY, ERR_IO, ERR_TRIPPED = 0, -1, -2, -3, -4, -5, -6
ERR_LEN = 2048


def text(b):
    """A C string (bytes or None) as str."""
    return None if b is None else b.decode("utf-8", "replace")


def strings(items):
    """A list of str as a C array of char * (the array keeps its bytes alive)."""
    encoded = [s.encode("utf-8") for s in items]
    arr = (c_char_p * max(1, len(encoded)))(*encoded)
    return arr


def err_buffer():
    return ctypes.create_string_buffer(ERR_LEN)


def status_words(status):
    return text(core.cd_status_str(status))
