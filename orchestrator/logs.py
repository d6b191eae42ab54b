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


@contextlib.contextmanager
def run_log(path: Path) -> Iterator[logging.Logger]:
    """Everything slfm logs at INFO and above goes to ``path`` (truncated) while the block runs.

    Yields
    ------
    logging.Logger
        The ``slfm.run`` logger.
    """
    root = logging.getLogger(ROOT)
    handler = logging.FileHandler(path, mode="w", encoding="utf-8")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    handler.setLevel(logging.INFO)
    level = root.level
    root.setLevel(logging.INFO)
    root.addHandler(handler)
    try:
        yield logging.getLogger(f"{ROOT}.run")
    finally:
        root.removeHandler(handler)
        root.setLevel(level)
        handler.close()
