"""The module's exceptions (the library's cd_status, raised with the library's own message), and the
ImportError of an optional part (pandas, matplotlib) that is not installed."""


class CutdriveError(Exception):
    """Base class: .status is the library's status in words ("bad input", "tripped", ...)."""

    def __init__(self, message, status=None):
        super().__init__(message)
        self.status = status


class InputError(CutdriveError, ValueError):
    """A case, override, key or value the library refuses (cutdrive's exit status 2): the
    message names the file and line (or the override), the section and the key."""


class SolverError(CutdriveError, RuntimeError):
    """A run that failed: the integrator, a step or wall-time budget, or a drive tripped by its
    inverter (exit status 1). .result holds what the run measured up to the failure: its summary
    and its trace up to there, as cutdrive simulate keeps them."""

    def __init__(self, message, status=None, result=None):
        super().__init__(message, status)
        self.result = result


def optional(module, what, package):
    """Imports an optional module (pandas, matplotlib.pyplot), or raises ImportError saying what
    needs it and which Debian package has it."""
    import importlib
    try:
        return importlib.import_module(module)
    except ImportError as e:
        raise ImportError(f"cutdrive: {what} needs {module.split('.')[0]} (Debian: {package})") from e
