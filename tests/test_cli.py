"""The command line: output formats, help, and bad input (exit 2, one line, no traceback)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from voxline import spec
from voxline.cli import main

PAPER = ["0", "0", "0", "27", "11", "4"]


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "voxline", *args],
        capture_output=True, text=True, timeout=120, check=False,
    )


@pytest.mark.parametrize("impl", ["spec", "reference"])
def test_line_prints_one_voxel_per_line(impl, capsys):
    assert main(["line", *PAPER, "--impl", impl]) == 0
    rows = capsys.readouterr().out.splitlines()
    assert [tuple(map(int, r.split())) for r in rows] == spec.line((0, 0, 0), (27, 11, 4))


def test_line_json_and_csv_formats(capsys):
    assert main(["line", "0", "0", "-4", "2", "--ties", "end", "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out) == [
        list(v) for v in spec.line((0, 0), (-4, 2), ties="end")
    ]
    assert main(["line", "0", "0", "2", "1", "--format", "csv"]) == 0
    assert capsys.readouterr().out.splitlines() == ["x,y", "0,0", "1,0", "2,1"]


def test_line_works_in_any_dimension(capsys):
    assert main(["line", "0", "3"]) == 0
    assert capsys.readouterr().out.split() == ["0", "1", "2", "3"]
    assert main(["line", "0", "0", "0", "0", "1", "2", "3", "4", "--format", "csv"]) == 0
    assert capsys.readouterr().out.splitlines()[0] == "x0,x1,x2,x3"


def test_python_dash_m_voxline_runs_the_command_line():
    result = run_cli("line", *PAPER)
    assert result.returncode == 0
    assert result.stdout.splitlines()[-1] == "27 11 4"


@pytest.mark.parametrize("args", [["--help"], ["line", "--help"], ["demo", "--help"]])
def test_help_explains_the_options(args):
    result = run_cli(*args)
    assert result.returncode == 0
    if args[0] == "line":
        for option in ("--ties", "--impl", "--format", "symmetric", "even"):
            assert option in result.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["line", "0", "0", "1.5", "2"], "coordinate 3 must be an integer, got '1.5'"),
        (["line", "0", "0", "x", "2"], "coordinate 3 must be an integer, got 'x'"),
        (["line", "0", "0", "1"], "expected an even number of integers (p then q), got 3"),
        (["line", "0", "0", "1", "2", "--ties", "up"], "ties must be one of 'symmetric'"),
        (["line", "0", "0", "1", "2", "--impl", "nope"], "--impl must be one of spec, reference"),
        (["line", "0", "0", "1", "2", "--format", "xml"], "invalid choice: 'xml'"),
        (["line"], "the following arguments are required: INT"),
        (["nosuchcommand"], "invalid choice: 'nosuchcommand'"),
        (["demo", "--lines", "0"], "--lines must be a positive integer, got 0"),
    ],
)
def test_bad_input_exits_2_with_one_line_and_no_traceback(args, message):
    result = run_cli(*args)
    assert result.returncode == 2
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert message in lines[0]
    assert "Traceback" not in result.stderr


def test_no_command_prints_help_and_exits_2(capsys):
    assert main([]) == 2
    assert "COMMAND" in capsys.readouterr().out


def test_demo_prints_the_policy_tables_and_an_agreeing_summary(capsys):
    assert main(["demo", "--lines", "30"]) == 0
    out = capsys.readouterr().out
    assert "(0, 0, 0) -> (27, 11, 4): 28 voxels" in out
    assert "all agree with spec" in out
    assert "reference      even" in out
