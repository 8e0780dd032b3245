"""Hostile targets (issue 10, items 6, 7, 9, 10 for ``voxline check``): each gets its verdict.

Fast cases run in ``make test``; the slow ones (floods, hangs, the signal
matrix over every mode) only with ``VOXLINE_HOSTILE_SLOW=1``.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
SLOW = pytest.mark.skipif(os.environ.get("VOXLINE_HOSTILE_SLOW") != "1",
                          reason="slow hostile case: VOXLINE_HOSTILE_SLOW=1 (make test-hostile)")


def voxline(*argv: str, timeout: float = 120,
            env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "voxline", *argv], capture_output=True,
                          text=True, timeout=timeout, check=False, env=env)


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state not in ("Z", "X")


def with_argument(word: str) -> list[int]:
    """Live processes with ``word`` on their command line (pids of this namespace: a pid
    the target writes is its own namespace's once the PID-namespace level is on)."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and alive(int(entry.name)):
            try:
                if word.encode() in (entry / "cmdline").read_bytes().split(b"\0"):
                    found.append(int(entry.name))
            except OSError:
                continue
    return found


@pytest.mark.parametrize("level", ["default", "subreaper"])
def test_an_escaped_grandchild_is_killed(level, tmp_path):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None or not Path("/proc").is_dir():
        pytest.skip("needs a C compiler and /proc")
    program = tmp_path / "escape"
    subprocess.run([cc, "-O1", "-o", str(program), str(HERE / "escape.c")], check=True)
    pidfile = tmp_path / "grandchild.pid"
    env = None if level == "default" else {**os.environ, "VOXLINE_CHECK_CONTAINMENT": level}
    run = voxline("check", f"cmd:{program} {pidfile}", "--mode", "exhaustive", "--cube", "1",
                  "--quiet", env=env)
    assert run.returncode == 1 and "Traceback" not in run.stderr
    assert pidfile.read_text().strip().isdigit()  # the grandchild ran
    deadline = time.monotonic() + 5
    while (left := with_argument(str(pidfile))) and time.monotonic() < deadline:
        time.sleep(0.05)
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert not left, "the setsid + double-fork grandchild survived the check"


def test_a_4400_digit_token_is_garbage_with_a_clear_message(tmp_path):
    report = tmp_path / "r.json"
    run = voxline("check", f"cmd:{sys.executable} {HERE / 'digits.py'}", "--mode", "vectors",
                  "--quiet", "--json", str(report), "--budget", "5")
    assert "Traceback" not in run.stderr
    assert run.returncode == 1  # an answer, but garbage: a failing case
    message = json.loads(report.read_text())["errors"][0]["message"]
    assert "has 4400 digits" in message


@pytest.mark.parametrize("name", ["empty", "too_long"])
def test_empty_and_too_long_answers_are_wrong_answers(name):
    run = voxline("check", f"python:{HERE / name}.py:line", "--dim", "2", "--mode",
                  "exhaustive", "--cube", "1", "--quiet")
    assert run.returncode == 1 and "Traceback" not in run.stderr
    assert "DOES NOT CONFORM" in run.stdout


def test_a_closed_stdout_keeps_the_verdict_and_the_json(tmp_path):
    report = tmp_path / "r.json"
    command = (f"{sys.executable} -m voxline check paper --mode vectors --quiet --json "
               f"{report} | true; echo ${{PIPESTATUS[0]}}")
    out = subprocess.run(["bash", "-c", command], capture_output=True, text=True, timeout=120,
                         check=False)
    assert out.stdout.strip() == "1" and "Traceback" not in out.stderr
    assert json.loads(report.read_text())["verdict"] == "nonconforming"


def test_an_unwritable_json_is_refused_before_any_work(tmp_path):
    start = time.monotonic()
    run = voxline("check", "spec", "--json", "/proc/x.json", "--quiet")
    assert run.returncode == 2 and run.stderr.count("\n") == 1 and "--json" in run.stderr
    assert time.monotonic() - start < 30


def test_a_failed_json_write_leaves_the_old_file(tmp_path, monkeypatch, capsys):
    from voxline.cli import main

    report = tmp_path / "r.json"
    report.write_text("old\n")

    def broken(*args, **kwargs):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(os, "fsync", broken)
    assert main(["check", "reference", "--mode", "vectors", "--quiet",
                 "--json", str(report)]) == 2
    assert report.read_text() == "old\n"
    assert "No space left on device" in capsys.readouterr().err


@pytest.mark.parametrize("argv", [["--out", "FILE"], ["--out", "FILE/sub"], ["--out", "/proc/x"]])
def test_vectors_out_bad_paths_are_one_line(argv, tmp_path):
    (tmp_path / "FILE").write_text("a file\n")
    argv = [a.replace("FILE", str(tmp_path / "FILE")) for a in argv]
    run = voxline("vectors", *argv)
    assert run.returncode == 2 and run.stderr.count("\n") == 1, run.stderr
    assert "Traceback" not in run.stderr and (tmp_path / "FILE").read_text() == "a file\n"


def _stop(argv: list[str], signum: int, tmp_path: Path) -> tuple[int, str, float]:
    """Start ``voxline check ARGV``, signal it once it works, return (status, stderr, s)."""
    checker = subprocess.Popen([sys.executable, "-m", "voxline", "check", *argv],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        assert checker.stderr is not None
        line = checker.stderr.readline()  # the first progress line: the mode is running
        assert "voxline check" in line, line
        time.sleep(1.0)
        checker.send_signal(signum)
        start = time.monotonic()
        status = checker.wait(timeout=30)
        return status, checker.stderr.read(), time.monotonic() - start
    finally:
        if checker.poll() is None:
            checker.kill()
            checker.wait()


SLEEPY = """
import sys, time
from voxline import spec
for line in sys.stdin:
    v = [int(t) for t in line.split()]
    time.sleep(0.01)
    print(' '.join(str(c) for voxel in spec.line(v[:len(v)//2], v[len(v)//2:]) for c in voxel),
          flush=True)
"""

MODES = {
    "vectors": lambda folder: [f"cmd:{sys.executable} {folder / 'sleepy.py'}", "--mode",
                               "vectors"],
    "ties": lambda folder: ["spec", "--mode", "ties"],
    "fuzz": lambda folder: ["spec", "--mode", "fuzz", "--examples", "2**64"],
    "exhaustive": lambda folder: ["spec", "--mode", "exhaustive", "--cube", "3"],
}


@pytest.mark.parametrize("mode", ["fuzz", "exhaustive"])
def test_sigterm_stops_a_check_promptly_without_a_traceback(mode, tmp_path):
    status, err, seconds = _stop(MODES[mode](tmp_path), signal.SIGTERM, tmp_path)
    assert status == 128 + signal.SIGTERM and "Traceback" not in err, err
    assert "terminated by SIGTERM" in err and seconds < 10


@SLOW
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
@pytest.mark.parametrize("mode", sorted(MODES))
def test_every_signal_in_every_mode(mode, signum, tmp_path):
    (tmp_path / "sleepy.py").write_text(SLEEPY)
    status, err, seconds = _stop(MODES[mode](tmp_path), signum, tmp_path)
    expected = 130 if signum == signal.SIGINT else 128 + signum
    assert status == expected and "Traceback" not in err, err
    assert seconds < 10


@SLOW
def test_a_stderr_flood_is_capped_and_never_answers(tmp_path):
    report = tmp_path / "r.json"
    start = time.monotonic()
    run = voxline("check", f"cmd:{sys.executable} {HERE / 'flood.py'}", "--mode", "vectors",
                  "--timeout", "2", "--budget", "6", "--quiet", "--json", str(report))
    assert run.returncode == 2 and "Traceback" not in run.stderr
    assert time.monotonic() - start < 60
    message = json.loads(report.read_text())["errors"][0]["message"]
    assert "did not answer within 2 s" in message and len(message) < 1000


@SLOW
def test_a_hanging_target_stops_at_the_budget(tmp_path):
    report = tmp_path / "r.json"
    start = time.monotonic()
    run = voxline("check", f"cmd:{sys.executable} {HERE / 'hang.py'}", "--mode", "vectors",
                  "--timeout", "1", "--budget", "5", "--quiet", "--json", str(report))
    assert run.returncode == 2 and time.monotonic() - start < 60
    data = json.loads(report.read_text())
    assert "budget" in data["stopped"]


def test_a_closed_pipe_for_both_streams_keeps_the_status(tmp_path):
    command = (f"{sys.executable} -m voxline check paper --mode vectors,exhaustive --cube 1 "
               "2>&1 | head -c 1 > /dev/null; echo ${PIPESTATUS[0]}")
    out = subprocess.run(["bash", "-c", command], capture_output=True, text=True, timeout=120,
                         check=False)
    assert out.stdout.strip() == "1"
