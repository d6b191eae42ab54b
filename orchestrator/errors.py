"""Error types whose messages are part of the tested contract."""

from __future__ import annotations

from dataclasses import dataclass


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


class ScenarioError(ValueError):
    """A scenario is invalid; carries every problem found, each with file, line and key path."""

    def __init__(self, problems: list[Problem]) -> None:
        self.problems = list(problems)
        count = len(self.problems)
        head = f"{count} problem{'s' if count != 1 else ''} in scenario"
        super().__init__(head + ":\n" + "\n".join(f"  {p}" for p in self.problems))


class SimulationError(RuntimeError):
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


class WatchdogError(SimulationError):
    """A real-time or hardware watchdog stopped the run."""
