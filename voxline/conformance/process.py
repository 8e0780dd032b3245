"""A child process spoken to one line at a time, with deadlines, that never outlives us.

The child runs in its own session (``start_new_session=True``), so killing its
process group also kills anything it started. Reads and writes are
non-blocking and wait with :mod:`selectors` until a deadline, so a child that
hangs, stops reading, or floods its output cannot hang the checker. Every live
child is killed at interpreter exit (:mod:`atexit`) if it was not closed before,
and on Linux the kernel kills it if the checker dies without exiting.
"""

from __future__ import annotations

import atexit
import os
import selectors
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from typing import Any

_LIVE: set[Child] = set()


class ChildError(Exception):
    """The child crashed, hung, flooded its output or could not be started."""


def _kill_all() -> None:
    for child in list(_LIVE):
        child.close(grace=0.0)


atexit.register(_kill_all)


def _parent_death_signal() -> Any:
    """On Linux, a function for the child to call before exec: SIGKILL it when we die.

    This covers the one case ``atexit`` cannot: the checker itself killed by a
    signal it cannot catch. ``prctl`` is looked up here, in the parent, so the
    child runs no import between fork and exec. None elsewhere.
    """
    if not sys.platform.startswith("linux"):
        return None
    import ctypes

    prctl = ctypes.CDLL(None, use_errno=True).prctl
    pr_set_pdeathsig = 1
    return lambda: prctl(pr_set_pdeathsig, signal.SIGKILL, 0, 0, 0)


_PREEXEC = _parent_death_signal()


def describe_exit(status: int) -> str:
    """``exited with status 3`` or ``was killed by signal SIGSEGV``."""
    if status < 0:
        try:
            name = signal.Signals(-status).name
        except ValueError:
            name = str(-status)
        return f"was killed by signal {name}"
    return f"exited with status {status}"


class Child:
    """One running program: :meth:`exchange` sends a line and returns its answer line."""

    def __init__(self, argv: Sequence[str], *, env: dict[str, str] | None = None) -> None:
        self.argv = list(argv)
        self._stderr = tempfile.TemporaryFile()
        try:
            self._proc = subprocess.Popen(
                self.argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                stderr=self._stderr, start_new_session=True, bufsize=0, env=env,
                preexec_fn=_PREEXEC,  # noqa: PLW1509 - one C call; the checker runs no threads
            )
        except OSError as exc:
            self._stderr.close()
            raise ChildError(f"cannot start {self.argv[0]!r}: {exc.strerror or exc}") from None
        _LIVE.add(self)
        assert self._proc.stdin is not None and self._proc.stdout is not None
        self._in, self._out = self._proc.stdin.fileno(), self._proc.stdout.fileno()
        os.set_blocking(self._in, False)
        os.set_blocking(self._out, False)
        self._buffer = bytearray()

    def _wait(self, fd: int, event: int, deadline: float) -> bool:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return False
        with selectors.DefaultSelector() as selector:
            selector.register(fd, event)
            return bool(selector.select(remaining))

    def _died(self, doing: str) -> ChildError:
        try:
            status = self._proc.wait(timeout=2.0)
            how = describe_exit(status)
        except subprocess.TimeoutExpired:
            how = "closed its output but kept running"
        tail = self.stderr_tail()
        return ChildError(f"the program {how} {doing}" + (f"; stderr: {tail}" if tail else ""))

    def stderr_tail(self, limit: int = 300) -> str:
        """The end of what the child wrote to stderr, on one line."""
        self._stderr.seek(0, os.SEEK_END)
        size = self._stderr.tell()
        self._stderr.seek(max(0, size - limit))
        return " | ".join(self._stderr.read().decode("utf-8", "replace").split("\n")).strip(" |")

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

    def _receive(self, deadline: float, limit: int, timeout: float) -> bytes:
        while True:
            end = self._buffer.find(b"\n")
            if end >= 0:
                line = bytes(self._buffer[:end])
                del self._buffer[: end + 1]
                return line
            if len(self._buffer) > limit:
                raise ChildError(f"printed more than {limit} bytes without ending the line")
            if not self._wait(self._out, selectors.EVENT_READ, deadline):
                raise ChildError(f"did not answer within {timeout:g} s (hung?)")
            chunk = self._drain()
            if chunk is None:
                continue
            if not chunk:
                raise self._died("before answering")
            self._buffer += chunk

    def close(self, grace: float = 1.0) -> None:
        """End the child: close its input, wait up to ``grace`` s, kill its process group."""
        if self not in _LIVE:
            return
        _LIVE.discard(self)
        for stream in (self._proc.stdin, self._proc.stdout):
            try:
                if stream is not None:
                    stream.close()
            except OSError:
                pass
        try:
            self._proc.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            pass
        try:
            os.killpg(self._proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        try:
            self._proc.wait(timeout=5.0)
        except subprocess.TimeoutExpired:
            pass
        self._stderr.close()

    @property
    def pid(self) -> int:
        """The child's process id (its process group id too)."""
        return self._proc.pid
