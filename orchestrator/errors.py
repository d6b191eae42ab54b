"""Every error slfm raises on purpose, in one hierarchy.

Each class derives from :class:`SlfmError` and from the builtin it stands for, so callers can catch
either ``SlfmError`` (anything slfm reports) or the builtin (a ``ValueError`` for bad input, an
``OSError`` for a file that cannot be written). Messages are part of the tested contract: they say
what was expected and what was found, and where.

Exit codes of the ``slfm`` command follow the kind: :class:`InputError` subclasses exit 2, failures of
a run (:class:`RunError` subclasses) exit 1.
"""

from __future__ import annotations

from dataclasses import dataclass

ECHO_LIMIT = 300
"""Characters of a user's input echoed in a message before it is cut with '…'."""


def clip(text: object, limit: int = ECHO_LIMIT) -> str:
    """``str(text)`` cut to ``limit`` characters with '…' (a megabyte class string is not echoed whole)."""
    text = str(text)
    return text if len(text) <= limit else text[: limit - 1] + "…"


def shown(value: object, limit: int = ECHO_LIMIT) -> str:
    """``repr(value)`` cut like :func:`clip`: how a value the user gave is quoted in a message."""
    return clip(repr(value), limit)


class SlfmError(Exception):
    """Base of every error slfm reports; never a bug of slfm itself."""


class InputError(SlfmError, ValueError):
    """Bad input from the user: a scenario, an option, a file (exit code 2)."""


class RunError(SlfmError, RuntimeError):
    """Something failed while running (exit code 1)."""


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a scenario, located as precisely as the input allows."""

    file: str
    line: int | None
    key: str
    message: str

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}" if self.line else self.file
        key = f" {self.key}:" if self.key else ""
        return f"{where}:{key} {self.message}"


class ScenarioError(InputError):
    """A scenario is invalid; carries every problem found, each with file, line and key path."""

    SHOWN = 100  # problems listed in the message; the rest are counted

    def __init__(self, problems: list[Problem], more: int = 0) -> None:
        self.problems = list(problems)
        self.more = more  # problems found but not kept (a file with thousands of mistakes)
        count = len(self.problems) + more
        head = f"{count} problem{'s' if count != 1 else ''} in scenario"
        lines = [f"  {p}" for p in self.problems[: self.SHOWN]]
        if count > self.SHOWN:
            lines.append(f"  … and {count - self.SHOWN} more (the first {self.SHOWN} are shown)")
        super().__init__(head + ":\n" + "\n".join(lines))


class YAMLSyntaxError(InputError):
    """The file is not valid YAML, repeats a key, or exceeds a limit of the loader."""

    def __init__(self, file: str, line: int | None, message: str) -> None:
        self.file, self.line, self.message = file, line, message
        super().__init__(f"{file}:{line}: {message}" if line else f"{file}: {message}")


class AlgebraicLoopError(InputError):
    """The connections contain a cycle of direct-feedthrough dependencies (see orchestrator.engine.graph)."""

    def __init__(self, cycle: list) -> None:
        self.cycle = cycle
        path = ", ".join(str(c) for c in cycle)
        super().__init__(
            f"algebraic loop: {path}; every output in it depends directly on its slave's inputs. "
            "Declare one of these connections delayed (with an initial value) to break it, or run every "
            "connection one step late with --set algorithm=jacobi"
        )


class FMUDescriptionError(InputError):
    """An FMU file cannot be used: missing, not an FMU, unsafe archive, or an interface slfm cannot run."""


class SlaveClassError(InputError):
    """A ``package.module:Class`` path does not name a usable slave class."""


class TableError(InputError):
    """A signal table file cannot be read."""


class SweepError(InputError):
    """The sweep section or the output folder cannot be used."""


class SSPError(InputError):
    """An SSP package or parameter set cannot be used; names the file inside the package and its line."""


class ProtocolError(SlfmError, ValueError):
    """A datagram is not a valid packet of the HIL protocol (counted and dropped, never fatal)."""


class CompilerNotFoundError(InputError):
    """A run needs a C compiler and there is none: the message names the tool and how to install it."""


class BuildError(RunError):
    """The C compiler failed; the message carries its output."""


class CacheError(SlfmError, OSError):
    """The per-user build cache cannot be used (which directory, why); exit code 1."""


class WriteError(SlfmError, OSError):
    """An output file cannot be written: ``cannot write PATH: reason``; exit code 1."""

    def __init__(self, path: object, reason: str) -> None:
        self.path, self.reason = path, reason
        super().__init__(f"cannot write {path}: {reason}")


class SimulationError(RunError):
    """A run failed; names the slave, the time, the variable when known, and the reason."""

    def __init__(self, slave: str, t: float, reason: str, variable: str | None = None, log: list[str] | None = None):
        self.slave = slave
        self.t = t
        self.variable = variable
        self.reason = reason
        self.log = list(log or [])
        what = f"{slave}.{variable}" if variable else slave
        text = f"slave {what} failed at t = {t:.6g} s: {reason}"
        if self.log:
            text += "\n  last log lines of the slave:\n" + "\n".join(f"    {line}" for line in self.log)
        super().__init__(text)


class InternalError(SimulationError):
    """A run failed in slfm's own code, in no slave's: a bug of slfm (reported as one, with exit 1)."""

    def __init__(self, t: float, reason: str) -> None:
        super().__init__("slfm", t, reason)
        text = f"slfm itself failed at t = {t:.6g} s: {reason} (in no slave's code: please report it)"
        Exception.__init__(self, text)


class WatchdogError(SimulationError):
    """A real-time or hardware watchdog stopped the run."""


class StopRequested(SlfmError):  # noqa: N818 - a request, not an error
    """A slave asked to end the simulation (FMI: terminate, terminateSimulation): not a failure.

    ``t`` is the time the slave reached; the run ends normally there, every slave is terminated.
    """

    def __init__(self, slave: str, t: float, reason: str) -> None:
        self.slave, self.t, self.reason = slave, t, reason
        super().__init__(f"terminated by {slave} at t = {t:.6g} s: {reason}")
