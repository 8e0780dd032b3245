"""Untrusted targets: crashes, hangs, garbage and short answers are reported, never fatal.

Each bad target is a small program written into a temporary folder. Every
test also checks that no child (nor grandchild) outlives the check. A failure
does not end the check: the program is restarted and the check goes on until
the --budget of time lost to failures runs out; a target that never answered
is an error (exit 2), one that failed some requests does not conform (exit 1).
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from tests.clib import shared_library
from voxline.cli import main
from voxline.conformance import process

ANSWER_P = "print(' '.join(line.split()[:len(line.split()) // 2]), flush=True)"
PROGRAMS = {
    "crash": "import os, signal, sys\nsys.stdin.readline()\nos.kill(os.getpid(), signal.SIGSEGV)",
    "exits": "import sys\nsys.stdin.readline()\nsys.stderr.write('bye\\n')\nsys.exit(3)",
    "garbage": "import sys\nfor line in sys.stdin:\n    print('hello world', flush=True)",
    "odd_count": "import sys\nfor line in sys.stdin:\n    print('1 2', flush=True)",
    "short": f"import sys\nfor line in sys.stdin:\n    {ANSWER_P}",
    "twice": f"import sys\nfor line in sys.stdin:\n    {ANSWER_P}\n    {ANSWER_P}",
    "flood": "import sys\nsys.stdin.readline()\nwhile True:\n    sys.stdout.write('1 ' * 4096)",
    "declines": "import sys\nfor line in sys.stdin:\n    print('overflow', flush=True)",
}
HANG = """
import os, subprocess, sys, time
folder = sys.argv[1]
grandchild = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(300)', folder])
with open(os.path.join(folder, f'pids-{os.getpid()}'), 'w') as f:
    f.write(f'{os.getpid()} {grandchild.pid}')
sys.stdin.readline()
time.sleep(300)
"""


def alive(pid: int) -> bool:
    """Whether ``pid`` is a running (not zombie) process."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return False
    return state not in ("Z", "X")


def run_check(target: str, tmp_path: Path, capsys, *extra: str):
    report = tmp_path / "report.json"
    status = main(["check", target, "--mode", "vectors", "--timeout", "10", "--budget", "3",
                   "--json", str(report), *extra])
    assert not process._LIVE, "a child process was left running"
    return status, capsys.readouterr().out, json.loads(report.read_text())


def script(tmp_path: Path, name: str, body: str) -> str:
    path = tmp_path / f"{name}.py"
    path.write_text(textwrap.dedent(body))
    return f"cmd:{sys.executable} {path}"


@pytest.mark.parametrize(("name", "says"), [
    ("crash", "was killed by signal SIGSEGV"),
    ("exits", "exited with status 3"),
    ("flood", "without ending the line"),
])
def test_a_program_that_never_answers_is_an_error_with_its_requests(name, says, tmp_path,
                                                                    capsys):
    status, text, report = run_check(script(tmp_path, name, PROGRAMS[name]), tmp_path, capsys)
    assert status == 2 and report["verdict"] == "error"
    assert says in report["errors"][0]["message"]
    assert report["cases"]["failed"] > 3  # restarted after each failure, not stopped at 3
    assert "p" in report["errors"][0] and "q" in report["errors"][0]
    assert "ERROR: the target never answered" in text and says in text


@pytest.mark.parametrize(("name", "says"), [
    ("garbage", "printed garbage: token 1 is 'hello'"),
    ("odd_count", "printed 2 integers, not a multiple of the dimension 3"),
    ("declines", "declined ('overflow') a request inside the domain int64"),
])
def test_a_program_answering_garbage_does_not_conform(name, says, tmp_path, capsys):
    status, text, report = run_check(script(tmp_path, name, PROGRAMS[name]), tmp_path, capsys)
    assert status == 1 and report["verdict"] == "nonconforming"
    assert says in report["errors"][0]["message"] and says in text
    assert report["cases"]["failed"] == report["cases"]["vectors"] > 300  # all asked


def test_extra_output_is_a_failure_of_a_target_that_also_answers(tmp_path, capsys):
    status, text, report = run_check(script(tmp_path, "twice", PROGRAMS["twice"]), tmp_path,
                                     capsys)
    assert status == 1 and report["verdict"] == "nonconforming"
    assert "printed output nobody asked for" in report["errors"][0]["message"]


def test_the_stderr_of_a_crashed_program_is_quoted(tmp_path, capsys):
    _, _, report = run_check(script(tmp_path, "exits", PROGRAMS["exits"]), tmp_path, capsys)
    assert "stderr: bye" in report["errors"][0]["message"]


def test_too_few_voxels_is_a_wrong_answer_not_an_error(tmp_path, capsys):
    status, text, report = run_check(script(tmp_path, "short", PROGRAMS["short"]), tmp_path,
                                     capsys)
    assert status == 1 and report["verdict"] == "nonconforming" and not report["errors"]
    assert report["nearest"]["holds"] is False
    c = report["counterexample"]
    assert len(c["received"]) == 1 < len(c["expected"])
    assert "voxels received" in text


def test_a_hanging_program_times_out_and_leaves_no_process(tmp_path, capsys):
    target = script(tmp_path, "hang", HANG) + f" {tmp_path}"
    start = time.monotonic()
    status, _, report = run_check(target, tmp_path, capsys, "--timeout", "1", "--budget", "6")
    assert time.monotonic() - start < 30
    assert status == 2
    assert all("did not answer within 1 s" in e["message"] for e in report["errors"])
    assert report["cases"]["failed"] >= 3  # restarted after each failure
    assert "budget" in report["stopped"]  # then stopped by the --budget
    # (a very slow start may be killed before it writes its pids); the pids are those of
    # the target's PID namespace, so the leftover search is by the folder on the command line
    assert list(tmp_path.glob("pids-*"))
    deadline = time.monotonic() + 5
    while (left := with_argument(str(tmp_path))) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not left, "a child or grandchild survived"


def with_argument(word: str) -> list[int]:
    """Live processes with ``word`` as one of their command-line arguments."""
    found = []
    for entry in Path("/proc").iterdir():
        with contextlib.suppress(OSError):
            if entry.name.isdigit() and alive(int(entry.name)) and word.encode() in (
                    entry / "cmdline").read_bytes().split(b"\0"):
                found.append(int(entry.name))
    return found


def test_a_missing_program_cannot_be_run(tmp_path, capsys):
    status, _, report = run_check("cmd:/nonexistent/line-program", tmp_path, capsys)
    assert status == 2 and "cannot start" in report["errors"][0]["message"]
    assert report["verdict"] == "error"


def test_python_targets_failures_are_reported(tmp_path, capsys):
    module = tmp_path / "bad.py"
    module.write_text(textwrap.dedent("""
        def raises(p, q):
            return 1 / 0
        def noisy(p, q):
            from voxline import spec
            print("chatter on stdout")
            return spec.line(p, q)
        def flat(p, q):
            return [1, 2, 3]
    """))
    status, _, report = run_check(f"python:{module}:raises", tmp_path, capsys)
    assert status == 1 and "raised ZeroDivisionError" in report["errors"][0]["message"]
    status, _, report = run_check(f"python:{module}:noisy", tmp_path, capsys)
    assert status == 0 and report["matching_policies"] == ["symmetric"]
    status, _, report = run_check(f"python:{module}:flat", tmp_path, capsys)
    assert status == 1 and "voxel 0 is not a sequence of integers" in (
        report["errors"][0]["message"])
    status, _, report = run_check(f"python:{module}:missing", tmp_path, capsys)
    assert status == 2 and "has no function 'missing'" in report["errors"][0]["message"]


BAD_LIBS = """
#include <stdint.h>
#include <stddef.h>
int64_t segfaults(const int64_t p[3], const int64_t q[3], int64_t *out, int64_t cap) {
    (void)p; (void)q; (void)out; (void)cap;
    return *(volatile int64_t *)NULL;
}
int64_t overruns(const int64_t p[3], const int64_t q[3], int64_t *out, int64_t cap) {
    for (int64_t i = 0; i < 3 * (cap + 1); i++) out[i] = p[i % 3] + 0 * q[0];
    return cap;
}
"""


@pytest.fixture(scope="module")
def bad_lib(tmp_path_factory):
    return shared_library(tmp_path_factory, "bad", BAD_LIBS)


def test_a_crashing_shared_library_does_not_crash_the_checker(bad_lib, tmp_path, capsys):
    status, _, report = run_check(f"lib:{bad_lib}:segfaults", tmp_path, capsys)
    assert status == 2 and "SIGSEGV" in report["errors"][0]["message"]


def test_a_library_writing_past_its_capacity_is_caught(bad_lib, tmp_path, capsys):
    status, _, report = run_check(f"lib:{bad_lib}:overruns", tmp_path, capsys)
    assert status == 1 and "wrote past the capacity" in report["errors"][0]["message"]


def test_a_missing_symbol_cannot_be_run(bad_lib, tmp_path, capsys):
    status, _, report = run_check(f"lib:{bad_lib}:nosuch", tmp_path, capsys)
    assert status == 2 and "cannot load nosuch" in report["errors"][0]["message"]
    assert report["verdict"] == "error"


def _checker_with_a_hanging_target(tmp_path: Path) -> tuple[subprocess.Popen, list[int]]:
    target = script(tmp_path, "hang", HANG) + f" {tmp_path}"
    checker = subprocess.Popen([sys.executable, "-m", "voxline", "check", target,
                                "--mode", "vectors", "--timeout", "60"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 30
    while not list(tmp_path.glob("pids-*")) and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.2)  # let the file be written completely
    assert list(tmp_path.glob("pids-*")), "the hanging target never started"
    # the target and its child, by this namespace's pids (not the ones it wrote: inside
    # the target's PID namespace they are that namespace's)
    return checker, sorted(with_argument(str(tmp_path)))


def _all_dead(pids: list[int]) -> bool:
    deadline = time.monotonic() + 10
    while any(alive(pid) for pid in pids) and time.monotonic() < deadline:
        time.sleep(0.05)
    return not any(alive(pid) for pid in pids)


def _cleanup(checker: subprocess.Popen, pids: list[int]) -> None:
    """Kill what a failed test may have left (the test started these processes)."""
    checker.kill()
    checker.wait(timeout=30)
    for pid in pids:
        if alive(pid):
            os.kill(pid, signal.SIGKILL)


def test_a_terminated_checker_kills_its_target_and_the_targets_children(tmp_path):
    checker, pids = _checker_with_a_hanging_target(tmp_path)
    try:
        checker.terminate()
        assert checker.wait(timeout=30) == 128 + signal.SIGTERM
        assert _all_dead(pids)
    finally:
        _cleanup(checker, pids)


def test_a_killed_checker_takes_its_target_with_it(tmp_path):
    checker, pids = _checker_with_a_hanging_target(tmp_path)
    try:
        checker.kill()
        checker.wait(timeout=30)
        assert _all_dead(pids[:1])  # the kernel's parent-death signal (Linux); its own
        # children are beyond reach once the checker is gone: cleaned up below
    finally:
        _cleanup(checker, pids)
