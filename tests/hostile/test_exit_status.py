"""Exit statuses scripts can trust: closed pipes, full disks, no memory, all one line.

A closed standard output never turns a failing status into success (141 =
128 + SIGPIPE when the command had nothing worse to report, as coreutils and
git), and never prints "Exception ignored ... BrokenPipeError".
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest

from .run import FAKE, VOXLINE, assert_one_line_error, prepared


def closed_pipe(argv: list[str]) -> subprocess.CompletedProcess[str]:
    """Run ``argv`` with its standard output a pipe whose reader is already gone
    (and block-buffered, as a pipe is by default, so a short output is written by
    the last flush)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env)
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()
    err = proc.stderr.read()
    return subprocess.CompletedProcess(argv, proc.wait(timeout=60), "", err)


@pytest.mark.parametrize(
    ("mode", "status", "expected"),
    [
        ("print", 0, 141),  # cut short by the closed pipe
        ("print", 1, 141),  # cut short before it could decide: still not a success
        ("report", 1, 1),  # a verdict reported through voxline.stdout.report is kept
        ("report", 2, 2),
        ("report", 0, 141),  # a success whose report was lost is not a success
        ("small", 1, 1),  # the final flush fails: the status is kept
        ("small", 0, 141),
    ],
)
def test_a_closed_pipe_never_turns_a_status_into_success(mode, status, expected):
    result = closed_pipe([*FAKE, mode, str(status)])
    assert result.returncode == expected
    assert result.stderr == ""  # no "Exception ignored", no traceback


def test_line_into_head_prints_the_first_voxel_at_once_and_exits_141():
    proc = subprocess.Popen([*VOXLINE, "line", "0", "0", "0", "1000000000000", "0", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stdout is not None and proc.stderr is not None
    start = time.monotonic()
    assert proc.stdout.readline() == "0 0 0\n"
    assert time.monotonic() - start < 30
    proc.stdout.close()
    assert proc.wait(timeout=30) == 141
    assert proc.stderr.read() == ""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="/dev/full is Linux")
def test_a_full_standard_output_is_one_line_and_exit_2():
    with open("/dev/full", "w") as full:
        result = subprocess.run([*VOXLINE, "line", "0", "0", "0", "27", "11", "4"],
                                stdout=full, stderr=subprocess.PIPE, text=True, check=False)
    assert_one_line_error(subprocess.CompletedProcess([], result.returncode, "", result.stderr),
                          "No space left on device")


def test_a_closed_standard_output_is_one_line_and_exit_2():
    argv = prepared("os.close(1)", [*VOXLINE, "line", "0", "0", "0", "1", "1", "1"])
    result = subprocess.run(argv, stderr=subprocess.PIPE, text=True, check=False)
    assert_one_line_error(result, "standard output is closed")


def test_a_memory_error_anywhere_is_one_line_and_exit_2():
    result = subprocess.run([*FAKE, "memory", "0"], capture_output=True, text=True, check=False)
    assert_one_line_error(result, "voxline fake: error: out of memory")


@pytest.mark.full  # make test-full: 8-11 s of filling memory (make test: the fake one)
def test_running_out_of_memory_for_real_is_one_line_and_exit_2():
    # the paper's printed algorithm draws the whole line at once: 10**7 voxels take more
    # than the 1 GB of address space allowed
    argv = prepared("import resource; resource.setrlimit(resource.RLIMIT_AS, (10**9, 10**9))",
                    [*VOXLINE, "line", "0", "0", "0", str(10**7), "3", "1", "--impl", "paper"])
    result = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            check=False, timeout=300)
    result.stdout = ""
    assert_one_line_error(result, "voxline line: error: out of memory")


# -- issue 24: exit 1 only ever means "does not conform" --------------------------------

_RUNS_OUT = """
import sys
from voxline.implementations import available
impl = available()["reference"]
module = __import__(impl.module, fromlist=[impl.function])
real, calls = getattr(module, impl.function), [0]
def line(*args, **kwargs):
    calls[0] += 1
    if calls[0] > 300:  # memory runs out gradually, part-way through the cube
        raise MemoryError
    return real(*args, **kwargs)
setattr(module, impl.function, line)
from voxline.cli import main
sys.exit(main(["check", "reference", "--mode", "exhaustive", "--cube", "1", "--quiet"]))
"""


def test_memory_running_out_inside_a_check_is_exit_2_not_a_verdict():
    """An in-process target that runs out of memory is the checker's failure (exit 2, one
    line), never 'does not conform' (used to be ~45 chained tracebacks and exit 1)."""
    result = subprocess.run([sys.executable, "-c", _RUNS_OUT], capture_output=True, text=True,
                            timeout=300, check=False)
    assert_one_line_error(result, "voxline check: error: out of memory")


@pytest.mark.parametrize("argv", [
    ["check", "spec", "--mode", "exhaustive", "--cube", "1000"],
    ["check", "spec", "--mode", "exhaustive", "--cube", "40"],
])
def test_a_cube_that_cannot_fit_in_memory_is_refused_up_front(argv):
    result = subprocess.run([*VOXLINE, *argv], capture_output=True, text=True, timeout=60,
                            check=False)
    assert_one_line_error(result, "--cube")
    assert "of memory" in result.stderr


def test_a_cube_under_an_address_space_limit_is_one_line_and_exit_2():
    """The issue's case: ``prlimit --as=300000000 voxline check spec --mode exhaustive
    --cube 40``."""
    argv = prepared("import resource; resource.setrlimit(resource.RLIMIT_AS, (300000000, "
                    "300000000))", [*VOXLINE, "check", "spec", "--mode", "exhaustive",
                                    "--cube", "40"])
    result = subprocess.run(argv, capture_output=True, text=True, timeout=120, check=False)
    assert_one_line_error(result, "--cube 40")


@pytest.mark.parametrize("megabytes", [pytest.param(150, marks=pytest.mark.slow), 200,
                                       pytest.param(250, marks=pytest.mark.slow)])
def test_bench_under_a_memory_limit_is_a_result_or_one_line_and_exit_2(megabytes):
    """Near the size of NumPy's import, a limit used to give an ImportError traceback or
    OpenBLAS's "Memory allocation still failed" and exit 1."""
    limit = megabytes * 10**6
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    argv = prepared(f"import resource; resource.setrlimit(resource.RLIMIT_AS, ({limit}, "
                    f"{limit}))", [*VOXLINE, "bench", "--x", "10", "--quiet"])
    result = subprocess.run(argv, capture_output=True, text=True, timeout=120, check=False,
                            env=env)
    if result.returncode != 0:
        assert_one_line_error(result, "voxline bench: error: out of memory")
