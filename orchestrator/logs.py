"""The one ``slfm`` logger: what a run does goes to its run.log; warnings also to the terminal (CLI).

Modules log to children of ``slfm`` (``slfm.run``, ``slfm.native``, ...). Nothing is configured at
import: the command line adds a terminal handler (:func:`configure_cli`), and each run adds a file
handler for its run.log while it lasts (:func:`run_log`).
"""

from __future__ import annotations

import contextlib
import logging
import sys
from collections.abc import Iterator
from pathlib import Path

from orchestrator import files
from orchestrator.errors import WriteError

ROOT = "slfm"


class _Terminal(logging.Handler):
    """``slfm: message`` on standard error, looked up when emitting (pytest swaps sys.stderr)."""

    def emit(self, record: logging.LogRecord) -> None:
        try:
            sys.stderr.write(f"slfm: {record.getMessage()}\n")
        except (OSError, ValueError):  # a closed or broken stderr: nowhere to say it
            pass


def configure_cli() -> None:
    """Warnings and errors of every slfm module on the terminal (once per process)."""
    root = logging.getLogger(ROOT)
    if not any(isinstance(h, _Terminal) for h in root.handlers):
        handler = _Terminal(logging.WARNING)
        root.addHandler(handler)


class _RunLogFile(logging.Handler):
    """A run.log that never prints a traceback: the first failed write is kept (see :func:`run_log`)
    and the log stops there, the run goes on."""

    def __init__(self, path: Path) -> None:
        super().__init__(logging.INFO)
        self.path = Path(path)
        self.error: WriteError | None = None
        files.start(self.path)

    def emit(self, record: logging.LogRecord) -> None:
        if self.error is not None:
            return
        try:
            files.append(self.path, (self.format(record) + "\n").encode("utf-8", "replace"))
        except WriteError as exc:
            self.error = exc


@contextlib.contextmanager
def run_log(path: Path) -> Iterator[logging.Logger]:
    """Everything slfm logs at INFO and above goes to ``path`` (truncated) while the block runs.

    Yields
    ------
    logging.Logger
        The ``slfm.run`` logger.

    Raises
    ------
    WriteError
        ``path`` is not a regular file, or a line could not be written (after the block, unless
        the block raised: the block's own error is the one to report).
    """
    root = logging.getLogger(ROOT)
    handler = _RunLogFile(path)
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    level = root.level
    root.setLevel(logging.INFO)
    root.addHandler(handler)
    try:
        yield logging.getLogger(f"{ROOT}.run")
    finally:
        root.removeHandler(handler)
        root.setLevel(level)
        handler.close()
    if handler.error is not None:
        raise handler.error
