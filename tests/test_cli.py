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
        (["demo", "--lines", "0"], "--lines must be an integer in 1..10000, got 0"),
        (["demo", "--lines", "10001"], "--lines must be an integer in 1..10000, got 10001"),
        (["line", "0", "0", "1", "2", "--impl", "paper"], "must have 3 coordinates, got 2"),
        (["line", "0", "0", "0", "1", "1", "1", "--impl", "paper", "--ties", "bogus"],
         "--ties does not apply to --impl paper"),
        (["line", "0", "0", "0", "1", "1", "1", "--impl", "paper", "--ties", "symmetric"],
         "--ties does not apply to --impl paper"),
        (["line", "0", "0", "1_0", "2"], "coordinate 3 must be an integer, got '1_0'"),
        (["line", "0", "0", " 1", "2"], "coordinate 3 must be an integer, got ' 1'"),
        (["line", "0", "9" * 5000], "coordinate 2 has 5000 digits, more than the limit of "),
        (["line", "0", "-" + "9" * 5000], "coordinate 2 has 5000 digits"),
        (["trace", "0", "0", "0", "1099511627776", "1", "1", "--paper", "--limit",
          "2199023255552"], "--limit must be an integer in 0..1000000"),
        (["trace", "0", "0", "0", "1", "1", "1", "--limit", "-5"],
         "--limit must be an integer in 0..1000000"),
        (["demo", "--lines", "9" * 5000], "invalid int value: '99999"),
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
    assert len(lines[0]) < 300  # a long value typed is never echoed whole


def test_no_command_prints_help_and_exits_2(capsys):
    assert main([]) == 2
    assert "COMMAND" in capsys.readouterr().out


def test_demo_prints_the_policy_tables_and_an_agreeing_summary(capsys):
    assert main(["demo", "--lines", "30"]) == 0
    out = capsys.readouterr().out
    assert "(0, 0, 0) -> (27, 11, 4): 28 voxels" in out
    assert "all agree with spec" in out
    assert "reference      even" in out


@pytest.mark.parametrize("fmt", ["text", "json", "csv"])
@pytest.mark.parametrize(("p", "q"), [((0, 0, 0), (27, 11, 4)), ((5,), (5,)), ((0, 0), (-9000, 4))])
def test_the_streamed_output_is_the_whole_line_in_every_format(fmt, p, q, capsys):
    assert main(["line", *map(str, p + q), "--format", fmt]) == 0
    out = capsys.readouterr().out
    want = spec.line(p, q)
    if fmt == "json":
        assert out == json.dumps([list(v) for v in want]) + "\n"
    elif fmt == "csv":
        assert out.splitlines()[1:] == [",".join(map(str, v)) for v in want]
    else:
        assert out.splitlines() == [" ".join(map(str, v)) for v in want]


@pytest.mark.parametrize("impl", ["fast", "fast-pure", "reference", "paper"])
def test_every_implementation_streams_what_it_computes(impl, capsys, monkeypatch):
    from voxline import implementations
    from voxline.commands import line as line_command

    monkeypatch.setattr(line_command, "CHUNK", 7)  # many pieces, one partly filled
    monkeypatch.setattr(implementations, "CHUNK", 5)
    p, q = (0, 0, 0), (60, -25, 7)
    assert main(["line", *map(str, p + q), "--impl", impl, "--format", "json"]) == 0
    assert json.loads(capsys.readouterr().out) == [
        list(v) for v in implementations.available()[impl].line(p, q)]


#: A command interrupted inside a constructor whose __del__ needs an attribute the
#: constructor sets last (as z3's Context does with `owner`); run as a real process,
#: since pytest replaces the hook that prints "Exception ignored".
_HALF_BUILT = """
import sys
from voxline import cli
from voxline.commands import demo

class HalfBuilt:
    def __init__(self):
        raise KeyboardInterrupt
    def __del__(self):
        if self.owner:
            pass

def run(args):
    HalfBuilt()
    return 0

demo.run = run
hook = sys.unraisablehook
status = cli.main(["demo"])
assert sys.unraisablehook is hook, "the quiet hook outlived the command"
sys.exit(status)
"""


def test_a_signal_inside_a_constructor_still_ends_with_the_one_stop_line():
    done = subprocess.run([sys.executable, "-c", _HALF_BUILT], check=False, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 130, done.stderr
    assert done.stderr.strip().splitlines() == ["voxline demo: interrupted"], done.stderr
