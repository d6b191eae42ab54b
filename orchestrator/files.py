"""Reading inputs and writing outputs without surprises.

Reading: only regular files of bounded size are read as scenarios, tables and parameter sets (a
named pipe would block forever, ``/dev/zero`` never ends).

Writing: slfm replaces or truncates only regular files. A path that is a symbolic link, a device,
a pipe or a folder is refused before anything is written, so ``--out /dev/full`` cannot replace a
device node and a results.csv that someone linked to another file is not followed. Whole files are
written to a temporary file beside the target and renamed over it, so a full disk or a file-size
limit leaves either the old file or no file, never half of one. Every failure is a
:class:`~orchestrator.errors.WriteError` naming the file and the operating system's reason.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path

from orchestrator.errors import InputError, WriteError

MAX_INPUT_BYTES = 16 << 20  # a scenario, table or parameter set larger than 16 MiB is refused
MAX_PATH_CHARS = 4096  # Linux's PATH_MAX
MAX_NAME_CHARS = 255  # one file or folder name (NAME_MAX)
SHOWN_PATH_CHARS = 160  # a longer path is named by its first characters and its length


def named(path: object) -> str:
    """A path as messages name it: whole, or (when long) its first characters and its length."""
    text = str(path)
    return text if len(text) <= SHOWN_PATH_CHARS else f"{text[:60]}… ({len(text)} characters)"


def path_problem(path: object) -> str | None:
    """Why ``path`` cannot name a file on this system (too long, or a part too long), or None."""
    text = str(path)
    if len(text) > MAX_PATH_CHARS:
        return f"{named(text)}: a path is at most {MAX_PATH_CHARS} characters"
    longest = max((len(part.encode("utf-8", "replace")) for part in text.split("/")), default=0)
    if longest > MAX_NAME_CHARS:
        return f"{named(text)}: has a file or folder name of {longest} bytes (at most {MAX_NAME_CHARS})"
    return None


def reason(exc: OSError) -> str:
    """The operating system's reason, with what it means when that is not obvious."""
    text = exc.strerror or str(exc)
    if exc.errno in (errno.ENOSPC, errno.EDQUOT):
        return f"{text} (the disk is full)"
    if exc.errno == errno.EFBIG:
        return f"{text} (a file-size limit, ulimit -f)"
    if exc.errno == errno.EROFS:
        return f"{text} (a read-only file system)"
    return text


def read_input(path: Path, what: str = "file", limit: int = MAX_INPUT_BYTES) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes.

    Raises
    ------
    InputError
        Missing, not a regular file (a pipe, a device, a folder), unreadable or too large; the
        message names the file.
    OSError
        Never: every failure is an InputError.
    """
    too_long = path_problem(path)
    if too_long:
        raise InputError(f"cannot read {what} {too_long}")
    shown = named(path)
    try:
        info = os.stat(path)
    except OSError as exc:
        raise InputError(f"cannot read {what} {shown}: {reason(exc)}") from None
    if not stat.S_ISREG(info.st_mode):
        raise InputError(f"cannot read {what} {shown}: not a regular file (a folder, pipe or device)")
    if info.st_size > limit:
        raise InputError(f"{what} {shown} has {info.st_size} bytes; at most {limit} are read")
    try:
        with open(path, "rb") as fh:
            data = fh.read(limit + 1)
    except OSError as exc:
        raise InputError(f"cannot read {what} {shown}: {reason(exc)}") from None
    if len(data) > limit:
        raise InputError(f"{what} {shown} grew past {limit} bytes while it was read")
    return data


def make_folder(path: Path) -> Path:
    """Create a folder (and its parents) for outputs, or use the one there.

    Raises
    ------
    InputError
        A file is in the way (the path, or a folder on it, is a file): a mistake in the path given.
    WriteError
        The folder cannot be created (no permission, a read-only file system, a full disk).
    """
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise InputError(f"cannot write {path}: it, or a folder on its path, is a file and not a folder") from None
    except OSError as exc:
        raise WriteError(path, reason(exc)) from None
    return path


def check_target(path: Path) -> None:
    """Refuse a target that exists and is not a regular file.

    Raises
    ------
    WriteError
    """
    try:
        info = os.lstat(path)
    except FileNotFoundError:
        return
    except OSError as exc:
        raise WriteError(path, reason(exc)) from None
    if not stat.S_ISREG(info.st_mode):
        mode = info.st_mode
        kind = "a symbolic link" if stat.S_ISLNK(mode) else "a folder" if stat.S_ISDIR(mode) else "a device or pipe"
        raise WriteError(path, f"it is {kind}, not a regular file; slfm replaces only regular files")


def write_atomic(path: Path, data: bytes | str) -> Path:
    """Write a whole file by a rename over ``path``: the old file or the new one, never half of one.

    Raises
    ------
    WriteError
        The target is not a regular file, or writing failed (the temporary file is removed).
    """
    path = Path(path)
    check_target(path)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    partial: Path | None = None
    try:
        # a fresh name (O_EXCL): two writers of one file, or a link planted at the name, cannot meet
        fd, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        partial = Path(name)
        os.fchmod(fd, 0o644)
        try:
            view = memoryview(payload)
            while view:
                view = view[os.write(fd, view) :]
        finally:
            os.close(fd)
        os.replace(partial, path)
    except OSError as exc:
        if partial is not None:
            partial.unlink(missing_ok=True)
        raise WriteError(path, reason(exc)) from None
    return path


@contextlib.contextmanager
def replacing(path: Path) -> Iterator[Path]:
    """A fresh temporary path beside ``path`` for a writer that needs a file name (a zip archive);
    renamed over ``path`` when the block succeeds, removed when it fails.

    Raises
    ------
    WriteError
        ``path`` is not a regular file (checked before and after the block), or writing failed.
    """
    path = Path(path)
    check_target(path)
    try:
        fd, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as exc:
        raise WriteError(path, reason(exc)) from None
    os.close(fd)
    partial = Path(name)
    try:
        yield partial
        check_target(path)
        os.chmod(partial, 0o644)
        os.replace(partial, path)
    except WriteError:
        raise
    except OSError as exc:
        raise WriteError(path, reason(exc)) from None
    finally:
        partial.unlink(missing_ok=True)


def start(path: Path, data: bytes = b"") -> None:
    """Create (or truncate) a file slfm then appends to, beginning with ``data`` (never through a symlink).

    Raises
    ------
    WriteError
    """
    path = Path(path)
    check_target(path)
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | getattr(os, "O_NOFOLLOW", 0), 0o644)
    except OSError as exc:
        raise WriteError(path, reason(exc)) from None
    os.close(fd)
    if data:
        append(path, data)


def append(path: Path, data: bytes) -> None:
    """Append to a file slfm created; on failure the file is cut back to where it was (whole lines stay whole).

    Raises
    ------
    WriteError
    """
    try:
        fd = os.open(path, os.O_WRONLY | os.O_APPEND | getattr(os, "O_NOFOLLOW", 0))
    except OSError as exc:
        raise WriteError(path, reason(exc)) from None
    size = os.fstat(fd).st_size
    try:
        view = memoryview(data)
        while view:
            view = view[os.write(fd, view) :]
    except OSError as exc:
        try:
            os.ftruncate(fd, size)
        except OSError:
            pass
        raise WriteError(path, reason(exc)) from None
    finally:
        os.close(fd)
