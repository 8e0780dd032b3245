"""Helpers of the hostile-input suite: run ``voxline`` as a user would, judge the result."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).parent
VOXLINE = [sys.executable, "-m", "voxline"]
FAKE = [sys.executable, str(HERE / "fake_command.py")]


def prepared(setup: str, argv: list[str]) -> list[str]:
    """``argv`` run after the Python statements ``setup`` (``os`` and ``sys`` imported), in
    the same process (``exec``): a resource limit, a closed descriptor, an ignored signal."""
    return [sys.executable, "-c", f"import os, sys; {setup}; os.execv(sys.argv[1], sys.argv[1:])",
            *argv]


def default_stop_signals() -> None:
    """For a child, before ``exec``: the stop signals at their defaults, as a user's shell
    starts a command. A suite started under ``nohup`` or as a background job of a
    non-interactive shell inherits SIGHUP or SIGINT ignored, and voxline rightly leaves an
    ignored signal ignored (``test_a_signal_the_parent_ignores_stays_ignored``): the
    signal tests would then wait for nothing."""
    for signum in (signal.SIGINT, signal.SIGHUP, signal.SIGTERM, signal.SIGQUIT):
        signal.signal(signum, signal.SIG_DFL)


def voxline(*args: str, timeout: float = 120, **kwargs: object) -> subprocess.CompletedProcess[str]:
    """``voxline ARGS`` in a subprocess, output captured."""
    return subprocess.run([*VOXLINE, *args], capture_output=True, text=True, timeout=timeout,
                          check=False, **kwargs)  # type: ignore[call-overload]


def assert_one_line_error(result: subprocess.CompletedProcess[str], fragment: str = "") -> None:
    """Exit status 2, nothing on stdout, one line on stderr (containing ``fragment``)."""
    assert result.returncode == 2, (result.returncode, result.stderr[-2000:])
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr[-2000:]
    assert fragment in lines[0], lines[0]


def stop_with_signal(argv: list[str], signum: int, *, after: float = 1.5,
                     ready: str | None = None, limit: float = 10.0,
                     env: dict[str, str] | None = None) -> tuple[int, str, float]:
    """Start ``argv`` in its own session, send ``signum`` once it runs, wait.

    The signal goes ``after`` seconds after ``ready`` appears on stderr (when
    given; else after the start); the process must still be running then (otherwise the
    test would prove nothing). ``env`` is added to the inherited environment.
    Returns the exit status, stderr, and the seconds from the signal to the exit.
    Asserts that nothing of the session (no child, no grandchild that stayed in it)
    is left running, and kills it if so.
    """
    proc = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, start_new_session=True,
                            preexec_fn=default_stop_signals,  # noqa: PLW1509
                            env=None if env is None else {**os.environ, **env})
    try:
        if ready is not None:
            assert proc.stderr is not None
            for line in proc.stderr:
                if ready in line:
                    break
        time.sleep(after)
        assert proc.poll() is None, f"{argv} ended before the signal: nothing to test"
        sent = time.monotonic()
        proc.send_signal(signum)
        _, err = proc.communicate(timeout=limit)
        took = time.monotonic() - sent
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.communicate()
    assert_session_ended(proc.pid, argv)
    return proc.returncode, err, took


def assert_session_ended(pgid: int, what: object, wait: float = 3.0) -> None:
    """No process of the process group ``pgid`` is left (waiting up to ``wait`` s)."""
    deadline = time.monotonic() + wait
    while True:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return
        if time.monotonic() > deadline:
            os.killpg(pgid, signal.SIGKILL)
            raise AssertionError(f"{what}: processes of its session were left running")
        time.sleep(0.1)
