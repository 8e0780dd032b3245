"""Every file voxline writes goes through here: checked up front, written atomically.

Guarantees:

- :func:`writable_target` fails *before* any long work when ``path`` cannot be
  written (its directory is missing, is not a directory, or is not writable,
  or ``path`` itself is a directory), with a one-line :class:`OutputError`
  that names the option.
- :func:`write_atomic` writes to a temporary file in the target's own
  directory, flushes and ``fsync``\\ s it, then renames it over the target. A
  reader sees the old file or the new one, never a partial one; when any step
  fails (disk full, I/O error) the old file is left exactly as it was, the
  temporary file is removed, and an :class:`OutputError` names the path and
  the reason.

Standard library only.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO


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
    if target.is_dir():
        raise OutputError(f"{option}: {target} is a directory, expected a file path")
    if not parent.exists():
        raise OutputError(f"{option}: directory {parent} does not exist")
    if not parent.is_dir():
        raise OutputError(f"{option}: {parent} is not a directory")
    _probe(parent, option)
    return target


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


def write_atomic_with(path: str | os.PathLike[str], write: Callable[[IO[bytes]], None]) -> None:
    """Atomically replace ``path`` with what ``write(binary_file)`` writes (see module doc)."""
    target = Path(path)
    directory = target.parent if str(target.parent) else Path(".")
    try:
        fd, tmp_name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    except OSError as exc:
        raise OutputError(f"cannot write {target}: {_reason(exc)}") from None
    try:
        with os.fdopen(fd, "wb") as handle:
            write(handle)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp_name, _mode_for(target))
        os.replace(tmp_name, target)
    except OSError as exc:
        with contextlib.suppress(OSError):
            os.unlink(tmp_name)
        raise OutputError(f"cannot write {target}: {_reason(exc)}") from None
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp_name)
        raise


def write_atomic(path: str | os.PathLike[str], data: str | bytes) -> None:
    """Atomically replace ``path`` with ``data`` (text is written as UTF-8)."""
    payload = data.encode("utf-8") if isinstance(data, str) else data
    write_atomic_with(path, lambda handle: handle.write(payload))
