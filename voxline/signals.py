"""How a ``voxline`` command stops on a signal: promptly, with 128 + signum, no traceback.

:class:`StopSignals` is installed by :func:`voxline.cli.main` around one command:

- SIGTERM and SIGHUP raise :class:`voxline.commands.Terminated` and SIGINT
  raises ``KeyboardInterrupt`` in the main thread, so ``finally`` blocks run
  (child processes are killed, temporary files removed) and the command line
  prints one line and exits with 128 + signum (SIGINT: 130).
- A signal the parent process ignores (``nohup`` ignores SIGHUP, a shell's
  background job SIGINT) stays ignored.
- A watchdog thread hears every stop signal at once (``signal.set_wakeup_fd``),
  even while the main thread is inside C code that does not return to Python
  (a solver call, a long NumPy operation). If the command has not ended
  :data:`GRACE_SECONDS` after the signal, the watchdog prints the same one
  line, kills this process's child processes (Linux: those listed in
  ``/proc/self/task/*/children``) and ends the process with 128 + signum.
  ``finally`` blocks do not run on that path: a temporary file of an
  unfinished atomic write may be left beside its target (the target itself is
  intact).

On leaving, the previous handlers and wakeup descriptor are restored, so
:func:`voxline.cli.main` can be called in-process (tests) without side effects.
"""

from __future__ import annotations

import contextlib
import glob
import os
import signal
import sys
import threading
from collections.abc import Iterator
from types import FrameType
from typing import NoReturn

from voxline.commands import Terminated

#: The signals that end a command: 128 + signum (SIGINT: 130).
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)

#: How long the main thread has to unwind after a stop signal before the
#: watchdog ends the process itself.
GRACE_SECONDS = 3.0

_DONE = 0  # the byte that tells the watchdog the command has ended


#: the stop signal heard since the last :class:`StopSignals` was entered (0: none)
_HEARD = {"signum": 0}


def _raise_terminated(signum: int, frame: FrameType | None) -> NoReturn:
    _HEARD["signum"] = signum
    raise Terminated(signum)


def _raise_interrupt(signum: int, frame: FrameType | None) -> NoReturn:
    _HEARD["signum"] = signum
    raise KeyboardInterrupt


def raise_if_stopped() -> None:
    """Raise the stop again if a stop signal was heard: for code that had to catch a
    broad error (an ``ImportError`` a library made of the signal's exception, as NumPy's
    import does) and must not turn the stop into that error."""
    signum = _HEARD["signum"]
    if signum == signal.SIGINT:
        raise KeyboardInterrupt
    if signum:
        raise Terminated(signum)


#: taken by the watchdog for good before it prints the stop line and exits
_LAST_WORDS = threading.Lock()


def say_before_stopping(text: str) -> None:
    """Print ``text`` on stderr while a command stops (a note about what finished): before
    the stop line, always. If the watchdog is already ending the process, ``text`` is
    dropped (this waits for the exit instead of printing after the stop line)."""
    with _LAST_WORDS, contextlib.suppress(OSError, ValueError):
        print(text, file=sys.stderr, flush=True)


def stop_message(command: str, signum: int) -> str:
    """The one line printed when ``command`` (empty: not known yet) is stopped by ``signum``."""
    who = f"voxline {command}" if command else "voxline"
    if signum == signal.SIGINT:
        return f"{who}: interrupted"
    return f"{who}: terminated by {signal.Signals(signum).name}"


def child_pids() -> list[int]:
    """This process's direct children (Linux ``/proc``; empty elsewhere)."""
    pids = []
    for path in glob.glob(f"/proc/{os.getpid()}/task/*/children"):
        with contextlib.suppress(OSError, ValueError), open(path) as handle:
            pids += [int(pid) for pid in handle.read().split()]
    return pids


def _kill_children() -> None:
    for pid in child_pids():
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)


class StopSignals:
    """Context manager: the stop handlers and the watchdog for one command."""

    def __init__(self, command: str, grace: float = GRACE_SECONDS) -> None:
        self.command = command
        self.grace = grace
        self._saved: dict[int, object] = {}
        self._pipe: tuple[int, int] | None = None
        self._saved_wakeup = -1
        self._ended = threading.Event()
        self._thread: threading.Thread | None = None

    def __enter__(self) -> StopSignals:
        if threading.current_thread() is not threading.main_thread():
            return self  # signal handlers can only be set from the main thread
        _HEARD["signum"] = 0
        for signum in STOP_SIGNALS:
            previous = signal.getsignal(signum)
            if previous == signal.SIG_IGN:
                continue
            self._saved[signum] = previous
            handler = _raise_interrupt if signum == signal.SIGINT else _raise_terminated
            signal.signal(signum, handler)
        self._start_watchdog()
        return self

    def _start_watchdog(self) -> None:
        read_end, write_end = os.pipe()
        os.set_blocking(write_end, False)
        self._pipe = (read_end, write_end)
        self._saved_wakeup = signal.set_wakeup_fd(write_end, warn_on_full_buffer=False)
        self._thread = threading.Thread(target=self._watch, name="voxline-watchdog", daemon=True)
        self._thread.start()

    def _watch(self) -> None:
        assert self._pipe is not None
        while True:
            data = os.read(self._pipe[0], 1)
            if not data or data[0] == _DONE:
                return
            if data[0] in self._saved and not self._ended.wait(self.grace):
                self._force_exit(data[0])

    def _force_exit(self, signum: int) -> NoReturn:
        _LAST_WORDS.acquire(timeout=1.0)  # held until the exit: nothing is said after the line
        with contextlib.suppress(OSError):
            os.write(2, (stop_message(self.command, signum) + "\n").encode())
        _kill_children()
        os._exit(128 + signum)

    def ended(self) -> None:
        """Mark the command as ended: from now on the watchdog never forces an exit."""
        self._ended.set()

    def ignore(self) -> None:
        """Ignore further stop signals (while the final message is printed)."""
        for signum in self._saved:
            signal.signal(signum, signal.SIG_IGN)

    def __exit__(self, *exc: object) -> None:
        self.ended()
        _HEARD["signum"] = 0
        for signum, handler in self._saved.items():
            signal.signal(signum, handler)  # type: ignore[arg-type]
        if self._pipe is None:
            return
        signal.set_wakeup_fd(self._saved_wakeup)
        with contextlib.suppress(OSError):
            os.write(self._pipe[1], bytes([_DONE]))
        if self._thread is not None:
            self._thread.join(timeout=1.0)
        for fd in self._pipe:
            os.close(fd)


#: Signals that are never shielded: the stop signals (handled above), those the
#: kernel sends for a fault of this process (a handler that returns would fault
#: again), SIGCHLD (children are reaped by waiting) and those Python sets itself.
_NOT_SHIELDED = {*STOP_SIGNALS, signal.SIGKILL, signal.SIGSTOP, signal.SIGCHLD,
                 signal.SIGSEGV, signal.SIGBUS, signal.SIGFPE, signal.SIGILL,
                 signal.SIGABRT, signal.SIGTRAP, signal.SIGSYS, signal.SIGPIPE,
                 signal.SIGXFSZ, signal.SIGCONT, signal.SIGWINCH, signal.SIGURG}


def _unheard(signum: int, frame: FrameType | None) -> None:
    """A signal the command does not use: heard and dropped."""


def shielded_signals() -> list[int]:
    """Every catchable signal :func:`shield` handles (SIGUSR1, SIGALRM, SIGTSTP, ...)."""
    return sorted(int(s) for s in signal.valid_signals() if s not in _NOT_SHIELDED)


@contextlib.contextmanager
def shield() -> Iterator[list[int]]:
    """While inside: every catchable signal the command does not use is dropped (by a
    handler, not ``SIG_IGN``, so a child started meanwhile gets the default back at
    ``exec``), and the termios settings of a terminal on fds 0-2 are put back as
    they were on leaving. Yields the signals handled. Main thread only (else a no-op).
    """
    if threading.current_thread() is not threading.main_thread():
        yield []
        return
    saved: dict[int, object] = {}
    for signum in shielded_signals():
        with contextlib.suppress(OSError, ValueError, RuntimeError):
            saved[signum] = signal.signal(signum, _unheard)
    terminals = _terminal_settings()
    try:
        yield sorted(saved)
    finally:
        _restore_terminals(terminals)
        for signum, handler in saved.items():
            with contextlib.suppress(OSError, ValueError, TypeError):
                signal.signal(signum, handler)  # type: ignore[arg-type]


def _terminal_settings() -> dict[int, list[object]]:
    try:
        import termios
    except ImportError:
        return {}
    found: dict[int, list[object]] = {}
    for fd in (0, 1, 2):
        with contextlib.suppress(OSError, termios.error):
            if os.isatty(fd):
                found[fd] = termios.tcgetattr(fd)
    return found


def _restore_terminals(settings: dict[int, list[object]]) -> None:
    if not settings:
        return
    import termios

    for fd, attributes in settings.items():
        with contextlib.suppress(OSError, termios.error):
            if termios.tcgetattr(fd) != attributes:
                termios.tcsetattr(fd, termios.TCSANOW, attributes)
