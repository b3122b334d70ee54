"""The project's exception hierarchy; the CLI maps each class to an exit code (docs/architecture.md)."""

from __future__ import annotations

__all__ = [
    "TiagoFtcError",
    "ConfigError",
    "ModelStructureError",
    "InfeasibleError",
    "NumericalError",
    "SynthesisFailures",
    "RefusedControllers",
    "DivergenceError",
    "RunConflictError",
]


class TiagoFtcError(Exception):
    """Base class of every error the project raises on purpose.

    Picklable with its attributes (a worker process's failure reaches the CLI whole): it is
    rebuilt from its message and state, not by calling ``__init__`` again, whose signature
    differs from class to class.
    """

    exit_code = 1

    def __reduce__(self):
        return (_rebuild, (type(self), self.args, dict(self.__dict__)))


def _rebuild(cls: type, args: tuple, state: dict) -> TiagoFtcError:
    err = cls.__new__(cls)
    Exception.__init__(err, *args)
    err.__dict__.update(state)
    return err


class ConfigError(TiagoFtcError):
    """Invalid user input: a config file, an argument or a data file (exit code 2).

    Parameters
    ----------
    message : str
        What was wrong and what was expected.
    file : str, optional
        The file the problem is in.
    key_path : str, optional
        Dotted key path inside the file, e.g. ``links[1].inertia.ixx``.
    suggestion : str, optional
        What would work instead (appended to the message after " — ").
    """

    exit_code = 2

    def __init__(
        self,
        message: str,
        file: str | None = None,
        key_path: str | None = None,
        suggestion: str | None = None,
    ):
        self.file = file
        self.key_path = key_path
        self.detail = message
        self.suggestion = suggestion
        where = ": ".join(p for p in (file, key_path) if p)
        text = f"{message} — {suggestion}" if suggestion else message
        super().__init__(f"{where}: {text}" if where else text)


class ModelStructureError(TiagoFtcError):
    """The robot chain does not have the structure the TS model of docs/model.md assumes."""

    exit_code = 2


class InfeasibleError(TiagoFtcError):
    """An LMI problem is infeasible or its solution failed independent verification (exit 3).

    Parameters
    ----------
    message : str
        Human-readable explanation.
    group : str
        Name of the failing constraint group (e.g. ``strip-lower``, ``disk``).
    problem : str
        Which synthesis problem failed (``pdc:weighted-bryson``, ``ruio`` ...).
    suggestion : str
        The config value that relaxes that group, if there is one.
    """

    exit_code = 3

    def __init__(self, message: str, group: str, problem: str, suggestion: str = ""):
        self.group = group
        self.problem = problem
        self.suggestion = suggestion
        self.detail = message
        tail = f" — {suggestion}" if suggestion else ""
        super().__init__(f"{problem}: constraint group '{group}': {message}{tail}")


class NumericalError(TiagoFtcError):
    """The solver failed without a certificate of infeasibility (exit 3, "numerical: …").

    Parameters
    ----------
    message : str
        What every attempt returned.
    problem : str
        Which synthesis problem failed.
    suggestion : str
        What the user can change.
    failing_group : str, optional
        The constraint group a returned solution failed in the independent check, if any.
    """

    exit_code = 3

    def __init__(
        self, message: str, problem: str, suggestion: str = "", failing_group: str | None = None
    ):
        self.problem = problem
        self.group = "numerical"
        self.suggestion = suggestion
        self.failing_group = failing_group
        tail = f" — {suggestion}" if suggestion else ""
        super().__init__(f"numerical: {problem}: {message}{tail}")


class SynthesisFailures(TiagoFtcError):
    """Several designs of one synthesis failed; each failure is listed (exit 3).

    Parameters
    ----------
    failures : list of InfeasibleError or NumericalError
    """

    exit_code = 3

    def __init__(self, failures: list[TiagoFtcError]):
        self.failures = list(failures)
        lines = "\n".join(f"  - {f}" for f in self.failures)
        super().__init__(f"{len(self.failures)} design(s) failed:\n{lines}")


class RefusedControllers(TiagoFtcError):
    """Controllers that need a design which failed (exit 3); the others ran or may run.

    Parameters
    ----------
    refused : dict[str, str]
        Controller name → the failed design it needs and why that design failed.
    ran : int
        How many runs were made without them (stored as usual).
    """

    exit_code = 3

    def __init__(self, refused: dict[str, str], ran: int = 0):
        self.refused = dict(refused)
        self.ran = ran
        lines = "\n".join(f"  - {name}: {why}" for name, why in self.refused.items())
        done = f"{ran} run(s) of the other controllers stored; " if ran else ""
        super().__init__(
            f"{done}{len(self.refused)} controller(s) refused, a design they need failed:\n{lines}"
        )


class DivergenceError(TiagoFtcError):
    """A simulation diverged (NaN, or states beyond 10x the operating limits) (exit 4).

    Raised after the diverged runs were stored (they are recorded as diverged).

    Parameters
    ----------
    message : str
        Which runs diverged and when.
    detail : object, optional
        The summary of everything that ran (printed by the CLI with ``--json``).
    """

    exit_code = 4

    def __init__(self, message: str, detail: object = None):
        self.detail = detail
        super().__init__(message)


class RunConflictError(ConfigError):
    """A stored run of the same name was made from other inputs (exit 2, nothing written)."""
