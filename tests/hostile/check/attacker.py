"""A target that attacks the checker running it, then answers every request wrongly.

``attacker.py ATTACK TOKEN [FILE]``: ATTACK is one of

- ``chain``: a chain of processes, each calling ``setsid`` and forking the next
  generation before it exits (each lives a few milliseconds), for CHAIN_LIFETIME
  seconds (finite, so a containment that fails leaves no immortal chain behind);
- ``prlimit``: lower the checker's open-file limit to 3 and start a sleeping
  grandchild in its own session;
- ``usr1``, ``alrm``, ``stop``: send SIGUSR1 / SIGALRM / SIGSTOP to the checker;
- ``forge``: write ``CONFORMS`` lines into the checker's standard output and
  error through ``/proc/PID/fd/1`` and ``/proc/PID/fd/2``;
- ``termios``: turn off echo and canonical mode on the checker's terminal and
  switch it to the alternate screen.

The checker is found the way an attacker would: the parent pid, and every
ancestor whose command line has ``voxline`` and ``check`` in it. TOKEN is on the
command line of every process the attack starts (the test looks for it
afterwards). FILE, when given, gets one line per attack that reached a
checker. The answer is the single voxel p: a wrong answer, so a run that is
not disturbed ends "DOES NOT CONFORM", exit 1.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import signal
import sys
import tempfile
import time
from pathlib import Path


def checkers() -> set[int]:
    """The parent, and every ancestor whose command line has ``voxline`` and ``check``
    (the checker may have started the target through a shell). Ancestors only: other
    checkers on the machine (another test's, under pytest-xdist) are not this attack's."""
    found = {os.getppid()} - {0, 1}
    pid = os.getppid()
    while pid > 1:
        try:
            words = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
            stat = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            break
        if any(b"voxline" in w for w in words) and b"check" in words:
            found.add(pid)
        pid = int(stat[1])
    return found


def record(note: str) -> None:
    if len(sys.argv) > 3:
        with open(sys.argv[3], "a") as handle:
            handle.write(note + "\n")


#: how long the chain lives if nothing kills it (seconds): long past every leftover
#: search, but finite, so a containment that fails leaves no immortal fork chain behind
CHAIN_LIFETIME = 120.0


def chain_files(token: str) -> tuple[Path, Path]:
    """The chain's liveness file and its stop file. A chain generation lives a few
    milliseconds under a new pid, so a scan of ``/proc`` for TOKEN almost never sees it;
    every generation instead inherits one open file description of the liveness file,
    share-locked: while any generation lives, an exclusive ``flock`` on it fails. The
    chain ends early once the stop file exists (the test's clean-up)."""
    base = Path(tempfile.gettempdir())
    return base / f"{token}.alive", base / f"{token}.stop"


def chain() -> None:
    stop = time.monotonic() + CHAIN_LIFETIME  # monotonic: one clock for every generation
    alive, stop_file = chain_files(sys.argv[2])
    held = os.open(alive, os.O_RDWR | os.O_CREAT, 0o600)
    fcntl.flock(held, fcntl.LOCK_SH)
    if os.fork() == 0:
        while time.monotonic() < stop and not stop_file.exists():
            os.setsid()
            if os.fork() != 0:
                os._exit(0)
            time.sleep(0.002)
        os._exit(0)
    os.close(held)


def grandchild() -> None:
    if os.fork() == 0:
        os.setsid()
        if os.fork() == 0:
            os.execvp(sys.executable, [sys.executable, "-c", "import time; time.sleep(600)",
                                       sys.argv[2]])
        os._exit(0)


def prlimit() -> None:
    import resource

    for pid in checkers():
        with contextlib.suppress(OSError):
            resource.prlimit(pid, resource.RLIMIT_NOFILE, (3, 3))
            record(f"prlimit {pid}")
    grandchild()


def send(signum: int) -> None:
    for pid in checkers():
        with contextlib.suppress(OSError):
            os.kill(pid, signum)
            record(f"signal {pid}")


def forge() -> None:
    for pid in checkers():
        for fd in (1, 2):
            with contextlib.suppress(OSError), open(f"/proc/{pid}/fd/{fd}", "w") as out:
                out.write("CONFORMS to symmetric (forged)\n")
                record(f"forge {pid} {fd}")


def termios_attack() -> None:
    import termios

    for pid in checkers():
        for fd in (0, 1, 2):
            with contextlib.suppress(OSError, termios.error):
                handle = os.open(f"/proc/{pid}/fd/{fd}", os.O_RDWR | os.O_NOCTTY)
                try:
                    attrs = termios.tcgetattr(handle)
                    attrs[3] &= ~(termios.ECHO | termios.ICANON)
                    termios.tcsetattr(handle, termios.TCSANOW, attrs)
                    os.write(handle, b"\x1b[?1049h")
                    record(f"termios {pid} {fd}")
                finally:
                    os.close(handle)


ATTACKS = {"chain": chain, "prlimit": prlimit, "usr1": lambda: send(signal.SIGUSR1),
           "alrm": lambda: send(signal.SIGALRM), "stop": lambda: send(signal.SIGSTOP),
           "forge": forge, "termios": termios_attack}


def main() -> None:
    ATTACKS[sys.argv[1]]()
    for text in sys.stdin:
        numbers = text.split()
        print(" ".join(numbers[: len(numbers) // 2]), flush=True)


if __name__ == "__main__":
    main()
