"""Child processes that die with slfm: sandboxes, the HIL emulator, sweep workers.

A SIGKILL of slfm leaves no orphan behind: on Linux every child asks the kernel for SIGKILL when
its parent dies (``PR_SET_PDEATHSIG``), and checks that its parent is still there right after
asking (it may have died in between). Elsewhere the children end when their pipes close.
"""

from __future__ import annotations

import ctypes
import os
import signal
import subprocess
import sys
from typing import Any

_PR_SET_PDEATHSIG = 1


def die_with_parent(parent: int | None = None) -> None:
    """Ask the kernel to SIGKILL this process when its parent dies (Linux; elsewhere nothing).

    Parameters
    ----------
    parent : int, optional
        The parent's pid as the parent knew it; if the parent is already gone, exit at once.
    """
    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        return
    if parent is not None and os.getppid() != parent:
        os._exit(1)


def worker_setup(parent: int) -> None:
    """Initializer of a pool worker: die with the parent, and leave Ctrl-C to it (the terminal sends
    SIGINT to the whole process group; the parent stops the workers it no longer needs)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    die_with_parent(parent)


def _child_setup(parent: int) -> None:
    # Runs in the child between fork and exec (handlers reset by exec; a mask would be inherited).
    signal.pthread_sigmask(signal.SIG_SETMASK, set())
    die_with_parent(parent)


def popen(args: list[str], **kwargs: Any) -> subprocess.Popen:
    """:class:`subprocess.Popen` for a child that must not outlive slfm."""
    parent = os.getpid()
    return subprocess.Popen(args, preexec_fn=lambda: _child_setup(parent), **kwargs)
