"""Standard output that goes away: a closed pipe never turns a failure into success.

What ``git`` and the coreutils do, and what :func:`voxline.cli.main` does:

- When the reader of standard output goes away (``voxline line ... | head -1``)
  the command stops at its next write with :data:`BROKEN_PIPE_STATUS`
  (141 = 128 + SIGPIPE, the status a shell shows for ``seq 1 1000000 | head -1``),
  printing nothing more.
- A command that has already decided its exit status (a check's verdict)
  prints its report with :func:`report` and returns that status: a failing
  status is kept however the output fared; a success whose output was lost
  becomes 141 (:func:`status`).
- Any other failure to write standard output (``> /dev/full``) is one line on
  standard error and exit status 2.

:func:`silence` points file descriptor 1 at ``/dev/null``, so the interpreter's
own flush at exit cannot print "Exception ignored ... BrokenPipeError".
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys

#: The exit status of a command whose standard output was closed under it.
BROKEN_PIPE_STATUS = 128 + signal.SIGPIPE


class _Output:
    """Whether standard output was lost during this run of the command line."""

    lost = False


_OUTPUT = _Output()


def silence() -> None:
    """Discard whatever is still buffered for, or later written to, standard output."""
    _OUTPUT.lost = True
    with contextlib.suppress(OSError, ValueError, AttributeError):
        fd = sys.stdout.fileno()
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, fd)
        os.close(devnull)


def flush() -> OSError | None:
    """Flush standard output; return the error instead of raising it.

    After a ``BrokenPipeError`` standard output is silenced (:func:`silence`).
    """
    if sys.stdout is None:  # started with standard output closed
        return None
    try:
        sys.stdout.flush()
    except OSError as exc:
        silence()
        return exc
    return None


def say(line: str) -> None:
    """Print one line on standard error, even when standard error is closed."""
    with contextlib.suppress(OSError, ValueError):
        print(line, file=sys.stderr, flush=True)


def report(text: str) -> bool:
    """Print ``text`` and flush; ``False`` (and standard output silenced) if the
    reader has gone away. Other write errors propagate."""
    try:
        print(text, flush=True)
    except BrokenPipeError:
        silence()
        return False
    return True


def status(decided: int) -> int:
    """The exit status of a command that returned ``decided``: kept unless it is
    0 and standard output was lost, then :data:`BROKEN_PIPE_STATUS`."""
    return decided or (BROKEN_PIPE_STATUS if _OUTPUT.lost else 0)


def reset() -> None:
    """Forget a lost output (for one more in-process run of the command line)."""
    _OUTPUT.lost = False
