"""The first process (PID 1) of a target's PID namespace: start the target, reap every
process of the namespace, report how the target really ended.

:mod:`.sandbox` runs it as ``unshare --pid --fork --mount-proc --kill-child --
PYTHON -I -S nsinit.py FD ARGV...``. It is a script on purpose: standard library
only, no voxline import, so it starts in a few milliseconds.

Why a process of its own: the kernel treats a namespace's first process as its
``init``, which signals sent from inside the namespace cannot kill unless it set a
handler. A target that is PID 1 itself survives its own ``abort()`` or
``raise(SIGSEGV)`` and its crash looks like a normal exit. Here the target is PID 2,
an ordinary process, and this init only waits.

Guarantees, each a line written to the pipe FD (the checker reads them):

- ``started`` once ``exec`` of ARGV succeeded, or ``cannot-start ERRNO`` when it
  failed (then nothing else runs; the checker says "cannot start" as it does
  without a namespace);
- ``exited N`` or ``killed N`` when the target ended: its real exit status or the
  signal that killed it;
- every other process of the namespace is reaped while the target runs, and when
  the target has ended this init exits: the kernel then kills whatever is left in
  the namespace, so nothing the target started outlives it.

The target starts with the signal dispositions the checker gave this init (the
``SIG_IGN`` of SIGPIPE and SIGXFSZ and the SIGINT handler that Python adds are
undone). Signals sent to this init from inside the namespace are dropped by the
kernel (no handler is set), so the target cannot stop or kill it.

The lines are a report, not a verdict: a target that can write to this init's pipe
(root, through ``/proc/1/fd``) can only misdescribe its own end, which the checker
uses for the error message alone.
"""

import os
import signal
import sys


def _fresh_terminals() -> None:
    """A private devpts on /dev/pts (the user's terminals cannot be opened by name);
    a failing mount changes nothing else. The mount namespace is the target's own."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.mount(b"devpts", b"/dev/pts", b"devpts", 0, b"newinstance,ptmxmode=0666")
    except (OSError, AttributeError):
        pass


def _exec_target(argv: list, report: int, errors: int, sigint: object) -> None:
    """In the forked child: the checker's signal dispositions back (``sigint``: what
    SIGINT was when this init started), then exec ARGV; on failure the errno goes to
    ``errors`` (close-on-exec: nothing is written when exec works)."""
    os.close(report)
    for signum in (signal.SIGPIPE, signal.SIGXFSZ):
        signal.signal(signum, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.SIG_IGN if sigint is signal.SIG_IGN else signal.SIG_DFL)
    try:
        os.execvp(argv[0], argv)
    except OSError as exc:
        os.write(errors, str(exc.errno or 0).encode())
    os._exit(127)


def _say(report: int, line: str) -> None:
    try:
        os.write(report, (line + "\n").encode())
    except OSError:
        pass


def _wait_for(target: int) -> int:
    """Reap every child until ``target`` ends; its wait status."""
    while True:
        try:
            pid, status = os.wait()
        except ChildProcessError:
            return 0
        if pid == target:
            return status


def main(argv: list) -> int:
    report, target_argv = int(argv[0]), argv[1:]
    inherited_int = signal.getsignal(signal.SIGINT)
    _fresh_terminals()
    read_end, write_end = os.pipe()  # both close-on-exec
    pid = os.fork()
    if pid == 0:
        os.close(read_end)
        _exec_target(target_argv, report, write_end, inherited_int)
    os.close(write_end)
    signal.signal(signal.SIGINT, signal.SIG_DFL)  # then dropped by the kernel from inside
    failed = os.read(read_end, 64)
    os.close(read_end)
    for fd in (0, 1):  # the protocol's pipes are the target's alone
        os.close(fd)
    if failed:
        os.waitpid(pid, 0)
        _say(report, f"cannot-start {int(failed)}")
        return 127
    _say(report, "started")
    status = _wait_for(pid)
    if os.WIFSIGNALED(status):
        _say(report, f"killed {os.WTERMSIG(status)}")
        return 128 + os.WTERMSIG(status)
    code = os.WEXITSTATUS(status) if os.WIFEXITED(status) else 0
    _say(report, f"exited {code}")
    return code


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
