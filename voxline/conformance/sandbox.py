"""The container a ``voxline check`` target runs in, chosen at run time, strongest first.

Levels (docs/reliability.md, "Hostile ``voxline check`` targets"):

- ``cgroup``: a cgroup v2 of its own (under the checker's cgroup), which the
  child joins between ``fork`` and ``exec``, before any code of the target
  runs. Ending the target writes ``1`` to ``cgroup.kill``: the kernel kills
  every process in the cgroup at once, so no chain of forks can outrun it.
  Available where a cgroup v2 hierarchy is mounted, the checker may create a
  cgroup in it, and the kernel has ``cgroup.kill`` (Linux 5.14).
- ``pid-namespace``: ``unshare --pid --fork --mount-proc --kill-child``
  starts :mod:`.nsinit` as the first process (PID 1) of a new PID namespace with
  its own ``/proc`` and its own ``/dev/pts``, and nsinit starts the target as
  PID 2: the target cannot name the checker's pid (no signal, ``prlimit``,
  ``/proc/PID/fd`` or ``ptrace`` reaches it, nor the user's terminal); nsinit
  reaps the namespace and reports the target's real exit status or signal on a
  pipe (:class:`Init`), and when it exits the kernel kills every process of the
  namespace. Available where ``unshare`` is installed and may create
  namespaces (root, or user namespaces allowed).
- ``subreaper``: always on, and the only level elsewhere: the target's own
  session and process group, the checker a child subreaper, and the kill loop
  of :mod:`.process` over ``/proc`` (racing a fast enough fork chain).

:func:`levels` says which levels this process can use (probed once);
``VOXLINE_CHECK_CONTAINMENT`` (``cgroup,pid-namespace``, ``pid-namespace``,
``subreaper``, ...) chooses the levels to try (tests use it to exercise each
level); unset, every level. Linux only; standard library only.
"""

from __future__ import annotations

import contextlib
import itertools
import os
import select
import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

#: every level, strongest first
LEVELS = ("cgroup", "pid-namespace", "subreaper")
#: the levels used when ``VOXLINE_CHECK_CONTAINMENT`` is not set: every one this machine
#: has. (Pids a target reports about itself are then its namespace's, not the checker's.)
DEFAULT = LEVELS
#: the environment variable that restricts the levels used (comma-separated)
SWITCH = "VOXLINE_CHECK_CONTAINMENT"
_PROBED: dict[str, object] = {}
_SERIAL = itertools.count()

#: the namespace's first process (a script: it starts without importing voxline)
NS_INIT = Path(__file__).with_name("nsinit.py")
#: how long the checker waits for nsinit to say whether the target started
START_SECONDS = 60.0


def _cgroup2_mount() -> Path | None:
    """Where the cgroup v2 hierarchy is mounted (``/proc/self/mountinfo``), if it is."""
    try:
        lines = Path("/proc/self/mountinfo").read_text().splitlines()
    except OSError:
        return None
    for line in lines:
        left, _, right = line.partition(" - ")
        if right.split(" ", 1)[0] == "cgroup2":
            return Path(left.split()[4])
    return None


def _own_cgroup() -> Path | None:
    """The checker's cgroup v2 folder, if there is a hierarchy and the checker may use it."""
    mount = _cgroup2_mount()
    if mount is None:
        return None
    try:
        entries = Path("/proc/self/cgroup").read_text().splitlines()
    except OSError:
        return None
    for entry in entries:
        if entry.startswith("0::"):
            folder = mount / entry[3:].lstrip("/")
            return folder if folder.is_dir() else None
    return None


def _join(folder: Path) -> Callable[[], None]:
    """A function for a child to run before ``exec``: move itself into ``folder``."""
    procs = os.fsencode(folder / "cgroup.procs")

    def join() -> None:
        fd = os.open(procs, os.O_WRONLY)
        try:
            os.write(fd, b"0")
        finally:
            os.close(fd)
    return join


def _probe_cgroup() -> Path | None:
    """The folder new target cgroups go in, after a trial child joined one with
    ``cgroup.kill`` (None when any step fails)."""
    base = _own_cgroup()
    if base is None:
        return None
    trial = base / f"voxline-probe-{os.getpid()}"
    try:
        trial.mkdir()
    except OSError:
        return None
    try:
        if not (trial / "cgroup.kill").exists():
            return None
        done = subprocess.run(["/bin/sh", "-c", "exit 0"], preexec_fn=_join(trial),  # noqa: PLW1509
                              stdin=subprocess.DEVNULL, capture_output=True, timeout=10,
                              check=False)
        return base if done.returncode == 0 else None
    except (OSError, subprocess.SubprocessError):
        return None
    finally:
        _remove(trial)


def _remove(folder: Path, wait: float = 2.0) -> bool:
    """Remove an emptied cgroup folder (it refuses while a process is left in it)."""
    deadline = time.monotonic() + wait
    while True:
        try:
            folder.rmdir()
            return True
        except FileNotFoundError:
            return True
        except OSError:
            if time.monotonic() > deadline:
                return False
            time.sleep(0.005)


def _unshare_argv(program: str, fd: int, argv: list[str]) -> list[str]:
    return [program, "--pid", "--fork", "--mount-proc", "--kill-child", "--", sys.executable,
            "-I", "-S", str(NS_INIT), str(fd), *argv]


def _probe_unshare() -> str | None:
    """The ``unshare`` program, if nsinit runs under it as PID 1 of a new PID namespace
    here and reports a trial target's status (``sh -c 'test $PPID = 1 && exit 3'``)."""
    program = shutil.which("unshare")
    if program is None or not sys.platform.startswith("linux") or not NS_INIT.is_file():
        return None
    read_end, write_end = os.pipe()
    try:
        done = subprocess.run(_unshare_argv(program, write_end, ["/bin/sh", "-c",
                                                                 "test $PPID = 1 && exit 3"]),
                              stdin=subprocess.DEVNULL, capture_output=True, timeout=30,
                              check=False, pass_fds=(write_end,))
        os.close(write_end)
        write_end = -1
        lines = os.read(read_end, 256).decode("ascii", "replace").split()
    except (OSError, subprocess.SubprocessError):
        return None
    finally:
        for fd in (read_end, write_end):
            if fd >= 0:
                os.close(fd)
    return program if done.returncode == 3 and lines == ["started", "exited", "3"] else None


def _allowed() -> tuple[str, ...]:
    wanted = os.environ.get(SWITCH, "")
    if not wanted.strip():
        return DEFAULT
    return tuple(level for level in LEVELS if level in {w.strip() for w in wanted.split(",")})


def levels() -> tuple[str, ...]:
    """The containment levels this process uses for every target, strongest first."""
    if "levels" not in _PROBED:
        allowed = _allowed()
        found = []
        if "cgroup" in allowed and sys.platform.startswith("linux"):
            _PROBED["cgroup"] = _probe_cgroup()
            if _PROBED["cgroup"] is not None:
                found.append("cgroup")
        if "pid-namespace" in allowed:
            _PROBED["unshare"] = _probe_unshare()
            if _PROBED["unshare"] is not None:
                found.append("pid-namespace")
        found.append("subreaper")
        _PROBED["levels"] = tuple(found)
    return _PROBED["levels"]  # type: ignore[return-value]


def describe_levels(names: tuple[str, ...]) -> str:
    """Levels in words: ``cgroup v2 + PID namespace + subreaper``."""
    words = {"cgroup": "cgroup v2", "pid-namespace": "PID namespace", "subreaper": "subreaper"}
    return " + ".join(words[level] for level in names)


def describe() -> str:
    """The containment this process uses, in words, for the report."""
    return describe_levels(levels())


def contains(label: str) -> bool:
    """Whether the target named ``label`` runs as a child process (so in the container)."""
    return label.partition(":")[0] in ("cmd", "python", "lib")


def wrapped(argv: list[str], fd: int) -> list[str]:
    """``argv`` as started: under nsinit in a new PID namespace, reporting on the pipe
    ``fd``, when that level is on."""
    if "pid-namespace" not in levels():
        return argv
    return _unshare_argv(str(_PROBED["unshare"]), fd, argv)


class Init:
    """The checker's end of nsinit's report pipe (every method a no-op without the
    namespace): whether the target started, then how it ended."""

    def __init__(self) -> None:
        self.fd = self._write = -1
        self.ended: int | None = None  # as Popen.returncode: the status, or -signal
        if "pid-namespace" in levels():
            self.fd, self._write = os.pipe()

    @property
    def write_fd(self) -> int:
        """The descriptor nsinit writes to (the same number in the child)."""
        return self._write

    def pass_fds(self) -> tuple[int, ...]:
        """The descriptors the child must inherit."""
        return () if self._write < 0 else (self._write,)

    def started(self, timeout: float = START_SECONDS) -> str | None:
        """After the child was started: None when the target runs, else why not."""
        if self._write >= 0:
            os.close(self._write)
            self._write = -1
        if self.fd < 0:
            return None
        words = self._line(timeout)
        if words == ["started"]:
            return None
        if len(words) == 2 and words[0] == "cannot-start" and words[1].isdigit():
            return os.strerror(int(words[1]))
        return "the PID namespace could not be set up"

    def status(self, timeout: float = 2.0) -> int | None:
        """How the target ended (None when not reported within ``timeout`` s)."""
        if self.ended is None and self.fd >= 0:
            words = self._line(timeout)
            if len(words) == 2 and words[1].isdigit():
                if words[0] == "exited":
                    self.ended = int(words[1])
                elif words[0] == "killed":
                    self.ended = -int(words[1])
        return self.ended

    def _line(self, timeout: float) -> list[str]:
        data = b""
        deadline = time.monotonic() + timeout
        while not data.endswith(b"\n") and len(data) < 256:
            remaining = deadline - time.monotonic()
            if remaining <= 0 or not select.select([self.fd], [], [], remaining)[0]:
                break
            chunk = os.read(self.fd, 1)
            if not chunk:
                break
            data += chunk
        return data.decode("ascii", "replace").split()

    def close(self) -> None:
        for fd in (self.fd, self._write):
            if fd >= 0:
                with contextlib.suppress(OSError):
                    os.close(fd)
        self.fd = self._write = -1


def _checker_alive(pid: int) -> bool:
    """Whether ``pid`` may still be the checker that made a cgroup (a reused pid counts
    as alive: its folder is left alone rather than another program's processes killed)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def sweep(base: Path) -> int:
    """Kill and remove the target cgroups left in ``base`` by checkers that no longer run
    (a checker killed by SIGKILL cannot empty its target's cgroup; at the cgroup level
    alone, without the PID namespace, a fork chain in it would live on). The number
    removed."""
    removed = 0
    for folder in base.glob("voxline-check-*-*"):
        owner = folder.name.split("-")[2]
        if not owner.isdigit() or int(owner) == os.getpid() or _checker_alive(int(owner)):
            continue
        with contextlib.suppress(OSError):
            (folder / "cgroup.kill").write_text("1")
        removed += _remove(folder)
    return removed


class Cgroup:
    """One target's cgroup: :meth:`joiner` puts the child in it, :meth:`kill` empties it."""

    def __init__(self) -> None:
        self.folder: Path | None = None
        self._kill_fd = -1
        on = "cgroup" in levels()  # probes first: then _PROBED holds the base folder
        base = _PROBED.get("cgroup")
        if not on or not isinstance(base, Path):
            return
        if "swept" not in _PROBED:  # once per checker: what dead checkers left behind
            _PROBED["swept"] = sweep(base)
        folder = base / f"voxline-check-{os.getpid()}-{next(_SERIAL)}"
        with contextlib.suppress(OSError):
            folder.mkdir()
            self.folder = folder
            # opened now: a target that lowers our open-file limit cannot stop the kill
            self._kill_fd = os.open(folder / "cgroup.kill", os.O_WRONLY | os.O_CLOEXEC)

    def joiner(self) -> Callable[[], None] | None:
        """A function for the child to run before ``exec``: join the cgroup (or fail)."""
        return None if self.folder is None else _join(self.folder)

    def kill(self, wait: float = 5.0) -> bool:
        """Kill every process in the cgroup and remove it; whether it ended empty."""
        if self.folder is None:
            return True
        with contextlib.suppress(OSError):
            if self._kill_fd < 0:
                self._kill_fd = os.open(self.folder / "cgroup.kill", os.O_WRONLY | os.O_CLOEXEC)
            os.write(self._kill_fd, b"1")
        if _remove(self.folder, wait):
            self.folder = None
            with contextlib.suppress(OSError):
                os.close(self._kill_fd)
            return True
        return False
