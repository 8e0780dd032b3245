"""Every command stops promptly on SIGINT, SIGTERM and SIGHUP: 128 + signum, one line,
no traceback, nothing of its process group left running.

Each command and mode that can run long is started in a subprocess (its own
session) and sent the signal while it works. ``make test`` sends SIGTERM to a
few; ``make test-hostile`` sends every signal to every one.
"""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import pytest

from voxline.signals import GRACE_SECONDS

from .run import FAKE, VOXLINE, default_stop_signals, prepared, stop_with_signal

SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)

#: name -> (arguments, seconds to let it work before the signal)
LONG_RUNNING = {
    "line-spec": (["line", "0", "0", "0", "1000000000000", "3", "1"], 1.5),
    "line-reference": (["line", "0", "0", "0", "1000000000000", "3", "1", "--impl",
                        "reference"], 1.5),
    "line-fast": (["line", "0", "0", "0", "20000000", "3", "1", "--impl", "fast"], 2.0),
    "line-fast-pure": (["line", "0", "0", "0", "20000000", "3", "1", "--impl", "fast-pure"],
                       2.0),
    "line-paper": (["line", "0", "0", "0", "1000000", "3", "1", "--impl", "paper"], 1.5),
    "trace": (["trace", "0", "0", "0", "100000", "3", "1"], 0.5),  # ~0.9 s on a quiet machine
    "trace-paper": (["trace", "0", "0", "0", "100000", "3", "1", "--paper"], 1.5),
    "demo": (["demo", "--lines", "10000"], 1.5),
    "check-fuzz": (["check", "spec", "--mode", "fuzz", "--examples", "2**64", "--quiet"], 2.5),
    "check-exhaustive": (["check", "reference", "--mode", "exhaustive", "--cube", "3",
                          "--quiet"], 2.5),
    "prove": (["prove"], 2.5),
    "bench": (["bench", "--x", "500", "--quiet"], 2.5),
}
#: What ``make test`` covers: one signal, three commands (the rest: make test-hostile).
QUICK = {"line-spec", "demo", "prove"}
#: From the signal to the exit: the watchdog's grace and the time to print and exit.
LIMIT = GRACE_SECONDS + 5


def _cases() -> list[object]:
    cases = []
    for name, (args, after) in LONG_RUNNING.items():
        for signum in SIGNALS:
            marks = [] if (name in QUICK and signum == signal.SIGTERM) else [pytest.mark.slow]
            cases.append(pytest.param(args, after, signum, marks=marks,
                                      id=f"{name}-{signal.Signals(signum).name}"))
    return cases


@pytest.mark.parametrize(("args", "after", "signum"), _cases())
def test_a_long_command_stops_with_128_plus_the_signal(args, after, signum):
    status, err, took = stop_with_signal([*VOXLINE, *args], signum, after=after, limit=LIMIT)
    assert status == 128 + signum, err[-3000:]
    assert "Traceback" not in err and "Exception ignored" not in err, err[-3000:]
    last = err.strip().splitlines()[-1]
    word = "interrupted" if signum == signal.SIGINT else f"terminated by {signum.name}"
    assert last == f"voxline {args[0]}: {word}"
    assert took < LIMIT


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP])
def test_a_command_stuck_in_c_code_is_ended_by_the_watchdog(signum):
    pytest.importorskip("z3")
    status, err, took = stop_with_signal([*FAKE, "block", "0"], signum, ready="blocking",
                                         after=1.0, limit=LIMIT)
    assert status == 128 + signum
    assert err.strip().splitlines() == [f"voxline fake: terminated by {signum.name}"]
    assert GRACE_SECONDS - 0.5 < took < LIMIT


def test_a_signal_the_parent_ignores_stays_ignored():
    # as under nohup: SIGHUP is ignored, so the command goes on; SIGTERM still stops it
    argv = prepared("import signal; signal.signal(signal.SIGHUP, signal.SIG_IGN)",
                    [*VOXLINE, "line", "0", "0", "0", "1000000000000", "0", "0"])
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            preexec_fn=default_stop_signals)  # noqa: PLW1509
    try:
        time.sleep(1.5)
        proc.send_signal(signal.SIGHUP)
        time.sleep(1.0)
        assert proc.poll() is None
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=LIMIT)
    finally:
        proc.kill()
    assert proc.returncode == 143
    assert err.strip() == "voxline line: terminated by SIGTERM"


def test_ctrl_c_during_a_proof_stops_prove_with_130():
    pytest.importorskip("z3")
    # the progress lines go to a pipe only when asked for (voxline.terminal)
    status, err, took = stop_with_signal([*VOXLINE, "prove"], signal.SIGINT, ready="[2/",
                                         after=0.5, limit=LIMIT, env={"VOXLINE_PROGRESS": "1"})
    assert status == 130, err[-2000:]
    assert err.strip().splitlines()[-1] == "voxline prove: interrupted"


def test_ctrl_c_during_the_bench_tables_says_what_finished_then_the_stop_line():
    # the progress lines (on a pipe only when asked for) show the native section runs
    status, err, took = stop_with_signal([*VOXLINE, "bench", "--x", "100", "--repeat", "100",
                                          "--no-python"],
                                         signal.SIGINT, ready=": round ", after=0.3,
                                         limit=LIMIT, env={"VOXLINE_PROGRESS": "1"})
    lines = err.strip().splitlines()
    assert status == 130, err[-2000:]
    assert lines[-2:] == ["interrupted during the native section; tables above are what "
                          "finished", "voxline bench: interrupted"], err[-2000:]
    assert took < LIMIT


# -- issue 24: stop signals during start-up -----------------------------------------------

_SIGNAL_IN_NUMPY_IMPORT = """
import os, signal, sys
class Finder:
    # stands for NumPy's import, which turns an exception raised inside it (here: the
    # stop signal's) into an ImportError
    def find_spec(self, name, path=None, target=None):
        if name == "numpy":
            try:
                os.kill(os.getpid(), signal.SIGTERM)
                for _ in range(10**7):
                    pass
            except BaseException as exc:
                raise ImportError("numpy could not be imported") from exc
        return None
sys.meta_path.insert(0, Finder())
from voxline.cli import main
sys.exit(main(["line", "0", "0", "0", "5", "3", "1", "--impl", "fast"]))
"""


def test_a_stop_signal_inside_an_import_is_a_stop_not_a_missing_module():
    """It used to end as "--impl must be one of spec, reference, paper" (exit 2)."""
    result = subprocess.run([sys.executable, "-c", _SIGNAL_IN_NUMPY_IMPORT],
                            capture_output=True, text=True, timeout=120, check=False)
    assert result.returncode == 128 + signal.SIGTERM, result.stderr
    assert result.stderr.strip() == "voxline line: terminated by SIGTERM"


def test_a_stop_signal_inside_the_signal_set_up_exits_128_plus_n(monkeypatch, capsys):
    """A signal landing inside ``StopSignals.__enter__`` (here: its watchdog's start)."""
    from voxline import signals
    from voxline.cli import main
    from voxline.commands import Terminated

    def interrupted(self):
        raise Terminated(signal.SIGHUP)
    before = {s: signal.getsignal(s) for s in signals.STOP_SIGNALS}
    monkeypatch.setattr(signals.StopSignals, "_start_watchdog", interrupted)
    assert main(["line", "0", "0", "1", "1"]) == 128 + signal.SIGHUP
    err = capsys.readouterr().err
    assert err == "voxline line: terminated by SIGHUP\n"
    assert {s: signal.getsignal(s) for s in signals.STOP_SIGNALS} == before


def test_a_stop_signal_while_the_command_line_is_imported_is_one_line():
    """``python -m voxline``: a signal before :func:`voxline.cli.main` runs (here: while
    ``voxline.cli`` is imported) exits 128 + N with one line."""
    code = ("import os, signal, sys, runpy\n"
            "class Finder:\n"
            "    def find_spec(self, name, path=None, target=None):\n"
            "        if name == 'voxline.cli':\n"
            "            os.kill(os.getpid(), signal.SIGTERM)\n"
            "            for _ in range(10**7): pass\n"
            "sys.meta_path.insert(0, Finder())\n"
            "sys.argv = ['voxline', 'line', '0', '0', '1', '1']\n"
            "runpy.run_module('voxline', run_name='__main__', alter_sys=True)\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            timeout=120, check=False)
    assert result.returncode == 128 + signal.SIGTERM, result.stderr
    assert result.stderr == "voxline line: terminated by SIGTERM\n"
