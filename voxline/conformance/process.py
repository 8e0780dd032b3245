"""A child process spoken to one line at a time, with deadlines, that never outlives us.

Guarantees (Linux; see docs/conformance.md for other systems):

- The child runs in its own session (``start_new_session=True``) and carries
  a private marker in its environment; the checker is a child subreaper
  (``prctl(PR_SET_CHILD_SUBREAPER)``), so a descendant that escapes with
  ``setsid``/``setpgid`` and a double fork is re-parented to the checker, not
  to init. When the child ends (:meth:`Child.close`, after a failure, at exit)
  every descendant is killed: the child's process group, every process whose
  parent chain leads to the child, every process carrying the marker, and
  every new child of the checker that no other live target owns; repeated
  until none is left, each one reaped.
- The kernel kills the child (``PR_SET_PDEATHSIG``) if the checker dies
  without running its exit handlers.
- Reads and writes are non-blocking and wait with :mod:`selectors` until a
  deadline, so a child that hangs, stops reading, or floods its output cannot
  hang the checker. Its stderr is read through a pipe and only the last
  :data:`STDERR_KEPT` bytes are kept: a child writing stderr at full speed
  costs neither disk nor memory.

Elsewhere (no ``/proc``, no ``prctl``) only the child's process group is killed.
"""

from __future__ import annotations

import atexit
import contextlib
import os
import secrets
import selectors
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

from voxline.conformance import sandbox
from voxline.conformance.escape import one_line, tail

_LIVE: set[Child] = set()
#: the bytes of the child's stderr kept for error messages
STDERR_KEPT = 4096
#: the environment variable that marks every process started for a target
MARKER = "VOXLINE_CHECK_TARGET"
_PROC = Path("/proc")


class ChildError(Exception):
    """The child crashed, hung, flooded its output or could not be started."""


def _kill_all() -> None:
    for child in list(_LIVE):
        child.close(grace=0.0)


atexit.register(_kill_all)


def _linux_prctl() -> Any:
    if not sys.platform.startswith("linux"):
        return None
    import ctypes

    try:
        return ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):
        return None


_PRCTL = _linux_prctl()
PR_SET_PDEATHSIG, PR_SET_DUMPABLE, PR_SET_CHILD_SUBREAPER = 1, 4, 36
_SUBREAPER: dict[str, Any] = {"set": False, "limits": None}


def become_subreaper() -> bool:
    """Make this process a child subreaper (Linux); whether it is one.

    The first call also makes the checker not dumpable (``PR_SET_DUMPABLE`` 0:
    a process of the same user without ``CAP_SYS_PTRACE`` can no longer open
    ``/proc/PID/fd``, ``/proc/PID/mem`` or ``ptrace`` it) and records its
    resource limits, which :func:`restore_limits` puts back.
    """
    if _SUBREAPER["limits"] is None:
        _SUBREAPER["limits"] = _limits()
    if not _SUBREAPER["set"] and _PRCTL is not None:
        _PRCTL(PR_SET_DUMPABLE, 0, 0, 0, 0)
        _SUBREAPER["set"] = _PRCTL(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0) == 0
    return bool(_SUBREAPER["set"])


def _limits() -> dict[int, tuple[int, int]]:
    try:
        import resource
    except ImportError:
        return {}
    found = {}
    for name in dir(resource):
        if name.startswith("RLIMIT_"):
            with contextlib.suppress(OSError, ValueError):
                found[getattr(resource, name)] = resource.getrlimit(getattr(resource, name))
    return found


def restore_limits() -> None:
    """Put back the resource limits this process had before its first target started
    (a target of the same user can lower them with ``prlimit``)."""
    saved = _SUBREAPER["limits"]
    if not saved:
        return
    import resource

    for which, limit in saved.items():
        with contextlib.suppress(OSError, ValueError):
            if resource.getrlimit(which) != limit:
                resource.setrlimit(which, limit)


def _parent_death_signal() -> Any:
    """A function for the child to call before exec: SIGKILL it when we die (Linux).

    ``prctl`` is looked up here, in the parent, so the child runs no import
    between fork and exec. None elsewhere.
    """
    if _PRCTL is None:
        return None
    prctl = _PRCTL
    return lambda: prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)


_PREEXEC = _parent_death_signal()


def _before_exec(join: Callable[[], None] | None) -> Callable[[], None] | None:
    """What the child runs between fork and exec: join its cgroup, then ask for PDEATHSIG."""
    if join is None:
        return _PREEXEC
    death = _PREEXEC

    def prepare() -> None:
        join()
        if death is not None:
            death()
    return prepare


def describe_exit(status: int) -> str:
    """``exited with status 3`` or ``was killed by signal SIGSEGV``."""
    if status < 0:
        try:
            name = signal.Signals(-status).name
        except ValueError:
            name = str(-status)
        return f"was killed by signal {name}"
    return f"exited with status {status}"


def _processes() -> Iterator[tuple[int, int]]:
    """(pid, ppid) of every process visible in ``/proc`` (nothing elsewhere)."""
    try:
        entries = list(_PROC.iterdir())
    except OSError:
        return
    for entry in entries:
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        fields = stat.rsplit(")", 1)[-1].split()
        if len(fields) > 1 and fields[0] not in ("Z", "X"):
            yield int(entry.name), int(fields[1])


def _marked(pid: int, marker: bytes) -> bool:
    try:
        return marker in (_PROC / str(pid) / "environ").read_bytes().split(b"\0")
    except OSError:
        return False


def _descendants(roots: set[int], table: list[tuple[int, int]]) -> set[int]:
    children: dict[int, list[int]] = {}
    for pid, ppid in table:
        children.setdefault(ppid, []).append(pid)
    found, todo = set(), list(roots)
    while todo:
        for pid in children.get(todo.pop(), []):
            if pid not in found:
                found.add(pid)
                todo.append(pid)
    return found


def _reap(pids: set[int]) -> None:
    me = os.getpid()
    for pid in pids:
        with contextlib.suppress(ChildProcessError, OSError):
            if _parent_of(pid) == me:
                os.waitpid(pid, os.WNOHANG)


def _parent_of(pid: int) -> int | None:
    try:
        return int((_PROC / str(pid) / "stat").read_text().rsplit(")", 1)[-1].split()[1])
    except (OSError, IndexError, ValueError):
        return None


class Child:
    """One running program: :meth:`exchange` sends a line and returns its answer line."""

    def __init__(self, argv: Sequence[str], *, env: dict[str, str] | None = None) -> None:
        self.argv = list(argv)
        become_subreaper()
        self._marker = f"{MARKER}={secrets.token_hex(8)}"
        environment = dict(os.environ if env is None else env)
        if environment.pop("VOXLINE_SET_OPENBLAS_NUM_THREADS", None) is not None:
            environment.pop("OPENBLAS_NUM_THREADS", None)  # set by voxline.cli, not the user
        environment[MARKER] = self._marker.partition("=")[2]
        self._before = self._own_children()
        self._cgroup = sandbox.Cgroup()
        self._init = sandbox.Init()
        try:
            self._proc = subprocess.Popen(
                sandbox.wrapped(self.argv, self._init.write_fd), stdin=subprocess.PIPE,
                stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True,
                bufsize=0, env=environment, pass_fds=self._init.pass_fds(),
                preexec_fn=_before_exec(self._cgroup.joiner()),  # noqa: PLW1509 - no imports
            )
        except (OSError, ValueError, subprocess.SubprocessError) as exc:
            self._init.close()
            self._cgroup.kill()
            reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else exc
            raise ChildError(f"cannot start {one_line(self.argv[0], 40)}: {reason}") from None
        _LIVE.add(self)
        assert self._proc.stdin and self._proc.stdout and self._proc.stderr
        self._in, self._out = self._proc.stdin.fileno(), self._proc.stdout.fileno()
        self._err = self._proc.stderr.fileno()
        for fd in (self._in, self._out, self._err):
            os.set_blocking(fd, False)
        self._buffer = bytearray()
        self._stderr = bytearray()
        self._selector = selectors.DefaultSelector()
        self._not_started(self._init.started())

    def _not_started(self, reason: str | None) -> None:
        """Raise "cannot start" (after ending everything) when nsinit says so."""
        if reason is None:
            return
        tail = self.stderr_tail()
        self.close(grace=0.0)
        raise ChildError(f"cannot start {one_line(self.argv[0], 40)}: {reason}"
                         + (f"; stderr: {tail}" if tail else ""))

    @staticmethod
    def _own_children() -> set[int]:
        me = os.getpid()
        return {pid for pid, ppid in _processes() if ppid == me}

    # -- waiting ---------------------------------------------------------------------
    def _wait(self, fd: int, event: int, deadline: float) -> bool:
        """Wait for ``fd`` (reading stderr meanwhile); False at the deadline."""
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return False
            self._selector.register(fd, event)
            if self._err >= 0:
                self._selector.register(self._err, selectors.EVENT_READ)
            try:
                ready = {key.fd for key, _ in self._selector.select(remaining)}
            finally:
                for key in list(self._selector.get_map().values()):
                    self._selector.unregister(key.fd)
            if self._err in ready:
                self._read_stderr()
            if fd in ready:
                return True

    def _read_stderr(self) -> None:
        try:
            chunk = os.read(self._err, 1 << 16)
        except BlockingIOError:
            return
        except OSError:
            chunk = b""
        if not chunk:
            self._err = -1  # closed: stop watching it
            return
        self._stderr += chunk
        del self._stderr[:-STDERR_KEPT]

    def _died(self, doing: str) -> ChildError:
        try:
            status = self._proc.wait(timeout=2.0)
            reported = self._init.status()  # the target's own status inside a namespace
            how = describe_exit(status if reported is None else reported)
        except subprocess.TimeoutExpired:
            how = "closed its output but kept running"
        tail = self.stderr_tail()
        return ChildError(f"the program {how} {doing}" + (f"; stderr: {tail}" if tail else ""))

    def stderr_tail(self, limit: int = 300) -> str:
        """The end of what the child wrote to stderr, on one line, escaped and cut at a
        line or word boundary, ``…`` marking the cut (:func:`.escape.tail`)."""
        if self._err >= 0:
            self._read_stderr()
        return tail(bytes(self._stderr).decode("utf-8", "replace"), limit)

    # -- talking ---------------------------------------------------------------------
    def _send(self, data: bytes, deadline: float) -> None:
        view = memoryview(data)
        while view:
            try:
                view = view[os.write(self._in, view):]
            except BlockingIOError:
                if not self._wait(self._in, selectors.EVENT_WRITE, deadline):
                    raise ChildError("stopped reading its input (timed out writing the "
                                     "request)") from None
            except (BrokenPipeError, ConnectionResetError):
                raise self._died("before reading the request") from None

    def _drain(self) -> bytes | None:
        """What the child printed so far (``b""`` at end of file, ``None`` if nothing yet)."""
        try:
            return os.read(self._out, 1 << 16)
        except BlockingIOError:
            return None

    def _stale_output(self) -> None:
        """Raise if the child printed something since its last answer."""
        chunk = self._drain()
        if chunk:
            self._buffer += chunk
        if self._buffer:
            raise ChildError(
                f"printed output nobody asked for (more than one line per request?): "
                f"{bytes(self._buffer[:60])!r}"
            )

    def exchange(self, request: bytes, timeout: float, limit: int) -> bytes:
        """Send ``request`` and return the next line the child prints (without newline).

        Raises :class:`ChildError` (and kills the child) if it crashes, does not
        answer within ``timeout`` seconds, or prints more than ``limit`` bytes
        without a newline.
        """
        try:
            self._stale_output()
            deadline = time.monotonic() + timeout
            self._send(request, deadline)
            return self._receive(deadline, limit, timeout)
        except ChildError:
            self.close(grace=0.0)
            raise

    def send_all(self, requests: Sequence[bytes], timeout: float) -> None:
        """Send several requests at once (their answers are read with :meth:`receive`)."""
        try:
            self._stale_output()
            self._send(b"".join(requests), time.monotonic() + timeout)
        except ChildError:
            self.close(grace=0.0)
            raise

    def receive(self, timeout: float, limit: int) -> bytes:
        """The next answer line, within ``timeout`` s and ``limit`` bytes (see :meth:`exchange`)."""
        try:
            return self._receive(time.monotonic() + timeout, limit, timeout)
        except ChildError:
            self.close(grace=0.0)
            raise

    def _receive(self, deadline: float, limit: int, timeout: float) -> bytes:
        while True:
            end = self._buffer.find(b"\n")
            if end >= 0:
                line = bytes(self._buffer[:end])
                del self._buffer[: end + 1]
                return line
            if len(self._buffer) > limit:
                raise ChildError(f"printed more than {limit} bytes without ending the line")
            chunk = self._drain()
            if chunk is None:
                if not self._wait(self._out, selectors.EVENT_READ, deadline):
                    raise ChildError(f"did not answer within {timeout:g} s (hung?)")
                continue
            if not chunk:
                raise self._died("before answering")
            self._buffer += chunk

    # -- ending ----------------------------------------------------------------------
    def close(self, grace: float = 1.0) -> None:
        """End the child: close its input, wait up to ``grace`` s, kill it and every
        descendant (see the module's guarantees)."""
        if self not in _LIVE:
            return
        _LIVE.discard(self)
        restore_limits()
        for stream in (self._proc.stdin, self._proc.stdout, self._proc.stderr):
            with contextlib.suppress(OSError):
                if stream is not None:
                    stream.close()
        with contextlib.suppress(subprocess.TimeoutExpired):
            self._proc.wait(timeout=grace)
        self._cgroup.kill()
        self._kill_descendants()
        with contextlib.suppress(subprocess.TimeoutExpired):
            self._proc.wait(timeout=5.0)
        self._cgroup.kill()
        self._init.close()
        self._selector.close()

    def _kill_descendants(self) -> None:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(self._proc.pid, signal.SIGKILL)
        marker = self._marker.encode()
        others = {child.pid for child in _LIVE}
        me = os.getpid()
        for _ in range(50):
            table = list(_processes())
            mine = {pid for pid, ppid in table if ppid == me}
            alive = {pid for pid, _ in table}
            roots = ({self._proc.pid} & alive) | (mine - self._before - others)
            targets = roots | _descendants(roots, table)
            targets |= {pid for pid, _ in table if pid != me and _marked(pid, marker)}
            targets -= others | _descendants(others, table) | {me}
            if not targets:
                return
            for pid in targets:
                with contextlib.suppress(ProcessLookupError, PermissionError):
                    os.kill(pid, signal.SIGKILL)
            time.sleep(0.005)
            _reap(targets - {self._proc.pid})

    @property
    def pid(self) -> int:
        """The child's process id (its process group id too)."""
        return self._proc.pid
