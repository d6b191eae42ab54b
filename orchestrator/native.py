"""Native artifacts (FMUs compiled from C, the CSV sink program) in a per-user build cache.

Nothing is ever written into the installed package. An artifact lives in the cache folder
(``$SLFM_CACHE_DIR``, else ``$XDG_CACHE_HOME/slfm``, else ``~/.cache/slfm``) under a name made of
what goes into it::

    <name>-<source digest>-<compiler digest><suffix>     e.g. Model-fmi2-3f9c0a1b2c3d-5e6f7a8b.fmu

The source digest covers every input file and option the caller names; the compiler digest the
compiler's identity (``cc --version``, ``-dumpmachine``) and the flags. Every environment of a user
(several virtualenvs, an editable checkout) therefore shares one build, and a change of any input
makes a new one. Each artifact has a ``.sha256`` beside it: a file that does not match it (a
truncated copy, an edited one) is rebuilt. Concurrent builders (parallel tests, sweep workers,
two shells) serialise on a lock file per artifact, and an artifact appears by an atomic rename, so a
reader never sees half of one.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import functools
import hashlib
import logging
import os
import shutil
import subprocess
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

from orchestrator.errors import BuildError, CacheError, CompilerNotFoundError

CFLAGS = ("-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror")
log = logging.getLogger("slfm.native")

INSTALL_HINT = "install a C compiler (Debian/Ubuntu: apt-get install gcc; Fedora: dnf install gcc) or set CC"


def cache_dir() -> Path:
    """The per-user build cache folder (not created here)."""
    if os.environ.get("SLFM_CACHE_DIR"):
        return Path(os.environ["SLFM_CACHE_DIR"]).expanduser()
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg).expanduser() if xdg else Path.home() / ".cache") / "slfm"


@dataclass(frozen=True)
class Compiler:
    """The C compiler in use: what to run and what identifies its output."""

    command: str
    path: str
    identity: str

    @property
    def digest(self) -> str:
        """Short digest of the identity and the project's flags (part of an artifact's name)."""
        return hashlib.sha256((self.identity + " ".join(CFLAGS)).encode()).hexdigest()[:8]


@functools.cache
def _compiler(command: str, path: str | None) -> Compiler | None:
    if path is None:
        return None
    parts = []
    for args in (["--version"], ["-dumpmachine"]):
        try:
            proc = subprocess.run([path, *args], capture_output=True, text=True, timeout=30)
        except (OSError, subprocess.TimeoutExpired):
            return None
        parts.append(proc.stdout.strip().splitlines()[0] if proc.stdout.strip() else "")
    return Compiler(command, path, " | ".join(parts))


def find_compiler() -> Compiler | None:
    """The compiler named by ``$CC`` (default ``cc``), or None if there is none on PATH."""
    command = os.environ.get("CC", "cc")
    return _compiler(command, shutil.which(command))


def require_compiler(what: str) -> Compiler:
    """The compiler, or a :class:`CompilerNotFoundError` naming what needed it.

    Parameters
    ----------
    what : str
        The artifact to be built, for the message.
    """
    cc = find_compiler()
    if cc is None:
        command = os.environ.get("CC", "cc")
        raise CompilerNotFoundError(
            f"building {what} needs a C compiler, and {command!r} is not on PATH: {INSTALL_HINT}"
        )
    return cc


def compile_c(
    sources: Sequence[Path],
    out: Path,
    include: Sequence[Path] = (),
    shared: bool = True,
    flags: Sequence[str] = (),
    libraries: Sequence[str] = ("m",),
) -> Path:
    """Compile C sources into a shared library (or a program) with the project's flags; warnings are errors.

    Parameters
    ----------
    sources : sequence of Path
    out : Path
        The library or program to write.
    include : sequence of Path
        Extra header folders.
    shared : bool
        A shared library (``-fPIC -shared``), else a program.
    flags : sequence of str
        Extra compiler flags (for example ``-fvisibility=hidden``).
    libraries : sequence of str
        Libraries to link (``-l``).

    Raises
    ------
    CompilerNotFoundError
        No compiler (``$CC``, default ``cc``).
    BuildError
        It failed; the message carries its output.
    """
    cc = require_compiler(out.name)
    args = [arg for d in include for arg in ("-I", str(d))]
    kind = ["-fPIC", "-shared"] if shared else []
    cmd = [cc.path, *CFLAGS, *kind, *flags, *args, *(str(f) for f in sources), "-o", str(out)]
    cmd += [f"-l{lib}" for lib in libraries]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise BuildError(f"compiling {out.name} failed ({' '.join(cmd)}):\n{proc.stderr}")
    return out


def digest(*parts: bytes | str) -> str:
    """A 12-hex-digit digest of the given inputs, for :func:`cached`."""
    h = hashlib.sha256()
    for part in parts:
        data = part.encode() if isinstance(part, str) else part
        h.update(len(data).to_bytes(8, "little"))
        h.update(data)
    return h.hexdigest()[:12]


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _valid(path: Path) -> bool:
    """True if ``path`` exists and matches the checksum written beside it."""
    try:
        return path.is_file() and path.with_name(path.name + ".sha256").read_text().strip() == _sha256(path)
    except OSError:
        return False


@contextlib.contextmanager
def _cache_errors(folder: Path) -> Iterator[None]:
    try:
        yield
    except OSError as exc:
        if isinstance(exc, CacheError):
            raise
        reason = exc.strerror or str(exc)
        if exc.errno in (errno.ENOSPC, errno.EDQUOT):
            reason += " (the disk is full)"
        raise CacheError(
            f"cannot use the build cache {folder}: {reason}; "
            "free space there or set SLFM_CACHE_DIR to a writable folder"
        ) from None


def cached(name: str, source_digest: str, suffix: str, build: Callable[[Path], object]) -> Path:
    """The cached artifact for these inputs, built by ``build(path)`` when missing or damaged.

    Parameters
    ----------
    name : str
        What it is (``Model-fmi2``); the first part of the file name.
    source_digest : str
        Digest of every input (see :func:`digest`).
    suffix : str
        File suffix (``.fmu``, or empty for a program).
    build : callable
        Writes the artifact at the path it is given (any file there may be replaced).

    Returns
    -------
    Path

    Raises
    ------
    CompilerNotFoundError
        Nothing usable is cached and there is no compiler.
    CacheError
        The cache folder cannot be created or written (which folder, why).
    BuildError
        The compiler failed.
    """
    folder = cache_dir()
    cc = find_compiler()
    if cc is None:  # without a compiler any valid build of the same sources will do
        for path in sorted(folder.glob(f"{name}-{source_digest}-*{suffix}")):
            if path.name.count(".") == suffix.count(".") and _valid(path):
                log.info("using cached %s (no C compiler here): %s", name, path)
                return path
        require_compiler(name)
    assert cc is not None
    target = folder / f"{name}-{source_digest}-{cc.digest}{suffix}"
    if _valid(target):
        log.info("using cached %s: %s (compiled nothing)", name, target)
        return target
    with _cache_errors(folder):
        folder.mkdir(parents=True, exist_ok=True)
        with open(folder / f".{target.name}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if _valid(target):  # another process built it while this one waited
                log.info("using cached %s: %s (built by another process)", name, target)
                return target
            if target.exists():
                log.warning("cached %s does not match its checksum: rebuilding %s", name, target)
            start = time.perf_counter()
            partial = target.with_name(f".{target.name}.{os.getpid()}.tmp")
            check = target.with_name(target.name + ".sha256")
            check_partial = check.with_name(f".{check.name}.{os.getpid()}.tmp")
            try:
                build(partial)
                check_partial.write_text(_sha256(partial) + "\n")
                os.replace(partial, target)
                os.replace(check_partial, check)
            finally:
                partial.unlink(missing_ok=True)
                check_partial.unlink(missing_ok=True)
            log.info("compiled %s in %.2f s: %s", name, time.perf_counter() - start, target)
    return target
