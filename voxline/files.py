"""Every file voxline writes goes through here: checked up front, written atomically.

Guarantees:

- :func:`writable_target` fails *before* any long work when ``path`` cannot be
  written (its directory is missing, is not a directory, or is not writable,
  or ``path`` itself is a directory), with a one-line :class:`OutputError`
  that names the option. It creates the temporary file of the later write
  then and keeps it open, so the write needs no new descriptor (a target of
  ``voxline check`` that lowers the checker's open-file limit cannot make
  the report be lost); an unused one is removed when the command ends.
- :func:`write_atomic` writes to a temporary file in the target's own
  directory, flushes and ``fsync``\\ s it, then renames it over the target. A
  reader sees the old file or the new one, never a partial one; when any step
  fails (disk full, I/O error) the old file is left exactly as it was, the
  temporary file is removed, and an :class:`OutputError` names the path and
  the reason.
- What is not a regular file is never replaced: a character or block device,
  a FIFO, a socket, and every ``/dev/std*``, ``/dev/fd/*``, ``/proc/self/fd/*``
  path (whatever they resolve to) are opened and written in place, directly,
  as a shell's ``>`` would; a symbolic link to a regular file is followed and
  its target replaced atomically (the link stays a link).
- A temporary file an earlier run left behind (``.NAME.*.tmp``, after a
  SIGKILL inside a write) is removed by the next write into that directory,
  once it is older than :data:`STALE_SECONDS` and no process holds it: every
  temporary file is locked (``flock``) by its writer while it is in use, so the
  file a long run reserved at its start (``--json`` of an hour-long check) or a
  concurrent writer's file is left alone however old it is.
- :func:`write_set` writes several files of one folder as a set: all of them
  complete as temporary files first, then a journal naming them, then the
  renames. An interrupted set is finished (rolled forward) by the next write
  into that folder or by :func:`recover`; one interrupted before its journal
  leaves the old set intact. Old and new files are mixed only between the
  interruption and that next run, and the journal says so.

Standard library only.
"""

from __future__ import annotations

import atexit
import contextlib
import fcntl
import json
import os
import stat
import sys
import tempfile
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import IO

#: a leftover temporary file older than this (seconds) is removed by the next write
STALE_SECONDS = 600.0
#: the journal of a set being written (:func:`write_set`)
JOURNAL = ".voxline-set.journal"
#: temporary files created by :func:`writable_target`, by absolute path: (fd, name)
_RESERVED: dict[str, tuple[int, str]] = {}
_STREAMS = ("/dev/stdout", "/dev/stderr", "/dev/stdin", "/dev/fd/", "/proc/self/fd/")


class OutputError(Exception):
    """A file could not be written; the message is one line for the user."""


def _reason(exc: OSError) -> str:
    return exc.strerror or exc.__class__.__name__


def _probe(directory: Path, option: str) -> None:
    """Create and remove a file in ``directory``: the one test of writability that
    holds for root and for special file systems (``/proc``) alike."""
    try:
        fd, name = tempfile.mkstemp(prefix=".voxline-probe.", dir=directory)
    except OSError as exc:
        reason = _reason(exc)
        raise OutputError(f"{option}: directory {directory} is not writable: {reason}") from None
    os.close(fd)
    os.unlink(name)


def writable_target(path: str | os.PathLike[str], *, option: str) -> Path:
    """``path`` as a :class:`Path`, after checking that a file can be written there.

    Raises :class:`OutputError` naming ``option`` (e.g. ``"--json"``) when the
    parent directory does not exist, is not a directory or is not writable, or
    when ``path`` is an existing directory.
    """
    target = Path(path)
    parent = target.parent if str(target.parent) else Path(".")
    if writes_in_place(target) and not target.is_dir():
        fd = _stream_fd(os.fspath(target))
        if fd is not None and not _open_descriptor(fd):
            raise OutputError(f"{option}: {target} names a closed descriptor")
        if fd is None and not os.access(target, os.W_OK):
            raise OutputError(f"{option}: {target} is not writable")
        return target
    if target.is_dir():
        raise OutputError(f"{option}: {target} is a directory, expected a file path")
    if not parent.exists():
        raise OutputError(f"{option}: directory {parent} does not exist")
    if not parent.is_dir():
        raise OutputError(f"{option}: {parent} is not a directory")
    _reserve(target, option)
    return target


def _resolved(path: str | os.PathLike[str]) -> Path:
    """The file a write of ``path`` replaces: a symbolic link's target, else ``path``."""
    return Path(os.path.realpath(path)) if os.path.islink(path) else Path(path)


def _reserve(target: Path, option: str) -> None:
    """Create the temporary file of ``target``'s write now and keep it open: the test of
    writability, and a descriptor no later limit (``prlimit --nofile``) can take away."""
    key = os.path.abspath(target)
    if key in _RESERVED:
        return
    real = _resolved(target)
    directory = real.parent if str(real.parent) else Path(".")
    try:
        _RESERVED[key] = _locked(tempfile.mkstemp(prefix=f".{real.name}.", suffix=".tmp",
                                                  dir=directory))
    except OSError as exc:
        raise OutputError(f"{option}: directory {directory} is not writable: "
                          f"{_reason(exc)}") from None


def release_reserved() -> None:
    """Remove the temporary files :func:`writable_target` reserved and no write used
    (:func:`voxline.cli.main` calls it when a command ends; also run at exit)."""
    while _RESERVED:
        _, (fd, name) = _RESERVED.popitem()
        with contextlib.suppress(OSError):
            os.close(fd)
        with contextlib.suppress(OSError):
            os.unlink(name)


atexit.register(release_reserved)


def _open_descriptor(fd: int) -> bool:
    try:
        os.fstat(fd)
    except OSError:
        return False
    return True


def writable_directory(path: str | os.PathLike[str], *, option: str) -> Path:
    """``path`` as a :class:`Path` to a directory files can be written into.

    The directory is created (with its parents) when missing. Raises
    :class:`OutputError` naming ``option`` when ``path`` is an existing
    non-directory, cannot be created, or is not writable.
    """
    target = Path(path)
    if target.exists() and not target.is_dir():
        raise OutputError(f"{option}: {target} exists and is not a directory")
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{option}: cannot create directory {target}: {_reason(exc)}") from None
    _probe(target, option)
    return target


def _mode_for(target: Path) -> int:
    """The permission bits the new file gets: the old file's, else 0o666 minus the umask."""
    try:
        return stat.S_IMODE(target.stat().st_mode)
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def writes_in_place(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` is written directly (not replaced): it exists and is not a
    regular file once links are followed, or it names a standard stream."""
    text = os.fspath(path)
    if text.startswith(_STREAMS) or text in _STREAMS:
        return True
    try:
        mode = os.stat(text).st_mode
    except OSError:
        return False
    return not stat.S_ISREG(mode)


def _stream_fd(text: str) -> int | None:
    """The descriptor a ``/dev/std*`` or ``/dev/fd/N`` path names (None for other paths)."""
    named = {"/dev/stdin": 0, "/dev/stdout": 1, "/dev/stderr": 2}
    if text in named:
        return named[text]
    for prefix in ("/dev/fd/", "/proc/self/fd/"):
        if text.startswith(prefix) and text[len(prefix):].isdigit():
            return int(text[len(prefix):])
    return None


def _write_in_place(target: Path, write: Callable[[IO[bytes]], None]) -> None:
    """Write into a device, FIFO or stream as it is (no temporary file, no rename).

    A standard stream is written through the descriptor the process already has
    (after flushing :data:`sys.stdout`/:data:`sys.stderr`), so a report sent to
    ``/dev/stdout`` follows what was printed before it instead of overwriting it.
    """
    fd = _stream_fd(os.fspath(target))
    try:
        if fd is not None:
            for stream in (sys.stdout, sys.stderr):
                with contextlib.suppress(Exception):
                    if stream is not None:
                        stream.flush()
            with os.fdopen(os.dup(fd), "wb") as handle:
                write(handle)
            return
        with open(target, "wb") as handle:
            write(handle)
    except OSError as exc:
        raise OutputError(f"cannot write {target}: {_reason(exc)}") from None


def _locked(reserved: tuple[int, str]) -> tuple[int, str]:
    """Hold an exclusive ``flock`` on a temporary file while it is in use, so that
    :func:`remove_stale` (in this process or another) never takes it away."""
    with contextlib.suppress(OSError):
        fcntl.flock(reserved[0], fcntl.LOCK_EX | fcntl.LOCK_NB)
    return reserved


def _unlink_if_unused(path: str) -> bool:
    """Remove ``path`` unless some open descriptor holds its lock (or it cannot be
    opened to find out: then it is left alone)."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        os.unlink(path)
        return True
    except OSError:  # locked by its writer (BlockingIOError), or gone already
        return False
    finally:
        os.close(fd)


def remove_stale(directory: Path, *, older: float = STALE_SECONDS) -> list[Path]:
    """Remove the ``.NAME.*.tmp`` files an interrupted write left in ``directory``:
    older than ``older`` seconds and held by no writer (see the module doc)."""
    removed = []
    now = time.time()
    mine = {os.path.abspath(name) for _, name in _RESERVED.values()}
    with contextlib.suppress(OSError):
        for entry in os.scandir(directory):
            name = entry.name
            if not (name.startswith(".") and name.endswith(".tmp") and name.count(".") >= 3):
                continue
            if os.path.abspath(entry.path) in mine:
                continue
            with contextlib.suppress(OSError):
                if entry.is_file(follow_symlinks=False) and (
                        now - entry.stat(follow_symlinks=False).st_mtime) >= older and (
                        _unlink_if_unused(entry.path)):
                    removed.append(Path(entry.path))
    return removed


def _temporary(target: Path, directory: Path) -> tuple[int, str]:
    try:
        return _locked(tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp",
                                        dir=directory))
    except OSError as exc:
        raise OutputError(f"cannot write {target}: {_reason(exc)}") from None


def _fill(fd: int, tmp_name: str, target: Path, write: Callable[[IO[bytes]], None]) -> None:
    """Write, flush and fsync the temporary file; on any failure remove it."""
    try:
        with os.fdopen(fd, "wb") as handle:
            write(handle)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp_name, _mode_for(target))
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp_name)
        raise OutputError(f"cannot write {target}: {_reason(exc)}") from None
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp_name)
        raise


def _replace(tmp_name: str, target: Path) -> None:
    try:
        os.replace(tmp_name, target)
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp_name)
        raise OutputError(f"cannot write {target}: {_reason(exc)}") from None


def write_atomic_with(path: str | os.PathLike[str], write: Callable[[IO[bytes]], None]) -> None:
    """Atomically replace ``path`` with what ``write(binary_file)`` writes (see module doc);
    a device, FIFO, socket or standard stream is written in place instead."""
    if writes_in_place(path):
        _write_in_place(Path(path), write)
        return
    reserved = _RESERVED.pop(os.path.abspath(path), None)
    target = _resolved(path)
    directory = target.parent if str(target.parent) else Path(".")
    recover(directory)
    remove_stale(directory)
    fd, tmp_name = reserved if reserved is not None else _temporary(target, directory)
    _fill(fd, tmp_name, target, write)
    _replace(tmp_name, target)


def write_atomic(path: str | os.PathLike[str], data: str | bytes) -> None:
    """Atomically replace ``path`` with ``data`` (text is written as UTF-8)."""
    payload = data.encode("utf-8") if isinstance(data, str) else data
    write_atomic_with(path, lambda handle: handle.write(payload))


def _fsync_directory(directory: Path) -> None:
    with contextlib.suppress(OSError):
        fd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def recover(directory: str | os.PathLike[str]) -> list[str]:
    """Finish a set :func:`write_set` left half renamed in ``directory``; the names moved.

    The journal is written only once every file of the set is complete, so the
    set can always be finished; a temporary file already renamed is skipped.
    """
    folder = Path(directory)
    journal = folder / JOURNAL
    try:
        pairs = json.loads(journal.read_text(encoding="utf-8"))["files"]
    except (OSError, ValueError, KeyError, TypeError):
        return []
    moved = []
    for tmp_name, name in pairs:
        if Path(tmp_name).name != tmp_name or Path(name).name != name:
            continue  # a journal only ever names files of its own folder
        with contextlib.suppress(FileNotFoundError):
            os.replace(folder / tmp_name, folder / name)
            moved.append(name)
    _fsync_directory(folder)
    with contextlib.suppress(OSError):
        os.unlink(journal)
    return moved


def write_set(directory: str | os.PathLike[str], files: Mapping[str, str | bytes]) -> list[Path]:
    """Write ``files`` (name -> content) into ``directory`` as one set (see module doc).

    Raises :class:`OutputError` naming the file and the reason when a file cannot
    be written; then no file of the set has been replaced.
    """
    folder = Path(directory)
    recover(folder)
    remove_stale(folder)
    done: list[tuple[str, str]] = []
    try:
        for name, data in files.items():
            payload = data.encode("utf-8") if isinstance(data, str) else data
            target = folder / name
            fd, tmp_name = _temporary(target, folder)
            done.append((Path(tmp_name).name, name))
            _fill(fd, tmp_name, target, lambda handle, p=payload: handle.write(p))
        text = json.dumps({"files": done}) + "\n"
        fd, tmp_name = _temporary(folder / JOURNAL, folder)
        _fill(fd, tmp_name, folder / JOURNAL, lambda handle: handle.write(text.encode()))
        _replace(tmp_name, folder / JOURNAL)
    except BaseException:
        for tmp_name, _ in done:
            with contextlib.suppress(OSError):
                os.unlink(folder / tmp_name)
        raise
    recover(folder)
    return [folder / name for name in files]
