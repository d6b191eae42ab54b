"""Extracting an FMU archive safely: nothing can land outside its extraction folder.

Before anything is written every member is checked: no absolute path, no drive letter, no ``..``,
no backslash, no symbolic link, device or pipe, at most :data:`MAX_MEMBERS` members and
:data:`MAX_BYTES` in all (counted while writing, so a member that lies about its size is caught
too). Files are created one by one below a fresh folder with ``O_EXCL | O_NOFOLLOW``; no link is
ever made, so no path can lead out of it. Folders of this process are removed when it exits,
except those of an FMU whose code may still run (see :func:`keep`).
"""

from __future__ import annotations

import atexit
import os
import shutil
import stat
import tempfile
import zipfile
from pathlib import Path, PurePosixPath

from orchestrator.errors import FMUDescriptionError, clip

MAX_MEMBERS = 20_000
MAX_BYTES = 2 << 30  # 2 GiB uncompressed; SLFM_FMU_MAX_BYTES raises it
_CHUNK = 1 << 20
_LIVE: set[str] = set()
_KEPT: set[str] = set()


def _limit() -> int:
    return int(os.environ.get("SLFM_FMU_MAX_BYTES", MAX_BYTES))


def _problem(info: zipfile.ZipInfo) -> str | None:
    name = info.filename
    mode = info.external_attr >> 16
    if name.startswith("/") or (len(name) > 1 and name[1] == ":"):
        return "an absolute path"
    if "\\" in name:
        return "a backslash (a Windows path)"
    if any(part == ".." for part in PurePosixPath(name).parts):
        return "'..' (a path out of the archive)"
    if "\0" in name:
        return "a NUL character"
    if stat.S_ISLNK(mode):
        return "a symbolic link"
    if stat.S_IFMT(mode) not in (0, stat.S_IFREG, stat.S_IFDIR):
        return "a device, pipe or socket"
    return None


def _open(path: Path, what: str = "FMU") -> zipfile.ZipFile:
    try:
        return zipfile.ZipFile(path)
    except (OSError, zipfile.BadZipFile) as exc:
        raise FMUDescriptionError(f"{path} is not a readable {what}: {exc}") from None


def _checked_members(archive: zipfile.ZipFile, path: Path) -> list[zipfile.ZipInfo]:
    members = archive.infolist()
    if len(members) > MAX_MEMBERS:
        raise FMUDescriptionError(f"{path} has {len(members)} members; at most {MAX_MEMBERS} are extracted")
    for info in members:
        why = _problem(info)
        if why:
            raise FMUDescriptionError(f"{path}: member {clip(repr(info.filename))} is {why}; refusing to extract")
    members = _unique(members, path)
    declared = sum(info.file_size for info in members)
    if declared > _limit():
        raise FMUDescriptionError(
            f"{path} declares {declared} bytes uncompressed; at most {_limit()} are extracted "
            "(SLFM_FMU_MAX_BYTES raises the limit)"
        )
    return members


def _contents(info: zipfile.ZipInfo) -> tuple[int, int, bool]:
    return info.CRC, info.file_size, info.is_dir()


def _unique(members: list[zipfile.ZipInfo], path: Path) -> list[zipfile.ZipInfo]:
    """Each member once: a name repeated with the same contents (some zip tools add a folder twice) is
    one member; repeated with other contents it is ambiguous, and refused."""
    seen: dict[str, zipfile.ZipInfo] = {}
    for info in members:
        first = seen.setdefault(info.filename.rstrip("/"), info)
        if first is not info and _contents(first) != _contents(info):
            raise FMUDescriptionError(
                f"{path}: member {clip(repr(info.filename))} appears twice with different contents; refusing to extract"
            )
    return list(seen.values())


def check_archive(path: str | Path) -> None:
    """Every check :func:`extract_fmu` makes before writing anything, without writing anything.

    Raises
    ------
    FMUDescriptionError
    """
    path = Path(path)
    with _open(path) as archive:
        _checked_members(archive, path)


def extract_fmu(path: str | Path) -> Path:
    """Extract an FMU into a new temporary folder and return the folder.

    Raises
    ------
    FMUDescriptionError
        The archive is unreadable, has an unsafe member (named with the reason) or exceeds a limit;
        nothing is left behind.
    """
    return extract_archive(path)


def extract_archive(path: str | Path, what: str = "FMU") -> Path:
    """Extract a zip archive (an FMU, an SSP package) like :func:`extract_fmu`; ``what`` names it in messages."""
    path = Path(path)
    with _open(path, what) as archive:
        members = _checked_members(archive, path)
        root = Path(tempfile.mkdtemp(prefix="slfm-fmu-"))
        _LIVE.add(str(root))
        try:
            _write_all(archive, members, root, path)
        except BaseException:
            release(root)
            raise
    return root


def _write_all(archive: zipfile.ZipFile, members: list[zipfile.ZipInfo], root: Path, path: Path) -> None:
    budget = _limit()
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0)
    for info in members:
        target = root.joinpath(*PurePosixPath(info.filename).parts)
        if info.is_dir():
            target.mkdir(parents=True, exist_ok=True)
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        try:
            fd = os.open(target, flags, 0o644)
        except FileExistsError:
            raise FMUDescriptionError(f"{path}: member {clip(repr(info.filename))} appears twice") from None
        with os.fdopen(fd, "wb") as out, archive.open(info) as src:
            while chunk := src.read(_CHUNK):
                budget -= len(chunk)
                if budget < 0:
                    raise FMUDescriptionError(
                        f"{path} extracts to more than {_limit()} bytes (SLFM_FMU_MAX_BYTES raises the limit)"
                    )
                out.write(chunk)


def release(root: str | Path) -> None:
    """Remove an extraction folder now (unless :func:`keep` was called for it)."""
    key = str(root)
    if key in _KEPT:
        return
    _LIVE.discard(key)
    shutil.rmtree(key, ignore_errors=True)


def keep(root: str | Path) -> None:
    """Never remove this folder while the process lives: an FMU that returned Fatal may still run code from it."""
    _KEPT.add(str(root))


@atexit.register
def _clean_up() -> None:
    for key in list(_LIVE):
        shutil.rmtree(key, ignore_errors=True)
    _LIVE.clear()


def live_folders() -> int:
    """Extraction folders this process holds (a leak test counts them)."""
    return len(_LIVE)
