"""The span trace (``voxline.reference.trace``, ``voxline trace``): frame, spans, command line.

The expected spans of the spec line for the paper's segment were worked out
by hand from its voxels (y steps at x = 2, 4, 7, 9, 12, 14, 16, 19, 21, 24, 26;
z steps at x = 4, 11, 17, 24).
"""

from __future__ import annotations

import doctest
import subprocess
import sys

import pytest
from hypothesis import example, given
from voxline.reference.trace import frame_of, kind_of, move_code, spec_trace

from tests.strategies import policies, segments
from voxline import spec
from voxline.cli import main

P, Q = (0, 0, 0), (27, 11, 4)
SPEC_LABELS = "D D2 S D S2 D D S2 D S2 D -"
SPEC_CODES = "01 012 001 01 0021 01 01 0201 01 0012 01 0"
PAPER_LABELS = "S D S2 D S D2 S D S2 D D2"
PAPER_CODES = "001 01 0012 01 001 012 001 01 0012 01 012"


def test_the_spec_line_of_the_paper_example_in_spans():
    trace = spec_trace(P, Q)
    assert trace.labels == SPEC_LABELS
    assert trace.codes == SPEC_CODES
    assert trace.spans[4].voxels == ((10, 4, 1), (11, 4, 2), (12, 5, 2))


def test_the_frame_orders_the_axes_by_length_and_orients_them():
    frame = frame_of((5, 5, 5), (1, 16, 5 - 27))
    assert frame.axes == (2, 1, 0)
    assert frame.signs == (-1, 1, -1)
    assert (frame.u, frame.v, frame.t, frame.m) == (27, 11, 4, 2)
    assert frame.world((0, 0, 0)) == (5, 5, 5)
    assert frame.world((27, 11, 4)) == (1, 16, -22)
    assert frame_of((0, 0, 0), (3, 0, 0)).m is None


def test_equal_lengths_go_to_the_lower_world_axis():
    assert frame_of((0, 0, 0), (3, -3, 1)).axes == (0, 1, 2)
    assert frame_of((0, 0, 0), (1, 2, -2)).axes == (1, 2, 0)
    assert frame_of((0, 0, 0), (0, 0, 0)).axes == (0, 1, 2)


@pytest.mark.parametrize(
    ("moves", "m", "kind"),
    [
        (("0", "0", "1"), 2, "S"),
        (("0", "12"), 2, "D"),
        (("02", "0", "1"), 2, "S"),
        (("1",), 2, "-"),
        (("0", "0", "0", "1"), 2, "-"),
        (("0", "1", "1"), 2, "-"),
        (("0", "0"), 2, "-"),
        (("1",), 1, "D"),
        (("0", "1"), None, "-"),
    ],
)
def test_span_kinds_follow_the_paper(moves, m, kind):
    """``S = 0^m 1``, ``D = 0^(m-1) 1``; anything else is partial."""
    assert kind_of(moves, m) == kind


def test_move_codes():
    assert [move_code(s) for s in ((1, 0, 0), (1, 1, 0), (1, 0, 1), (1, 1, 1))] == [
        "0", "1", "02", "12"
    ]
    with pytest.raises(ValueError, match="not a monotone"):
        move_code((1, 2, 0))


@given(segments(3), policies)
@example(((0, 0, 0), (27, 11, 4)), "symmetric")
@example(((0, 0, 0), (4, 2, 0)), "symmetric")
def test_the_spans_cut_the_spec_line_without_loss(segment, ties):
    p, q = segment
    trace = spec_trace(p, q, ties=ties)
    line = spec.line(p, q, ties=ties)
    assert list(trace.voxels) == line
    assert [p, *(v for s in trace.spans for v in s.voxels)] == line
    moves = [move for s in trace.spans for move in s.moves]
    frame = trace.frame
    assert len(moves) == frame.u
    assert sum("1" in move for move in moves) == frame.v
    assert sum("2" in move for move in moves) == frame.t
    assert all(move in ("0", "1", "02", "12") for move in moves)
    for s in trace.spans[:-1]:
        assert "1" in s.moves[-1] and not any("1" in move for move in s.moves[:-1])


@given(segments(3))
def test_without_ties_the_inner_spans_are_square_or_diagonal(segment):
    """With ``n`` odd no coordinate ties, and every inner run is ``m`` or ``m + 1`` long."""
    p, q = segment
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    trace = spec_trace(p, q)
    if n % 2 == 1 and trace.frame.v:
        assert all(s.kind in "SD" for s in trace.spans[1:-1])


def test_bad_dimension_and_policy():
    with pytest.raises(ValueError, match="3 coordinates, got 2"):
        spec_trace((0, 0), (1, 1))
    with pytest.raises(ValueError, match="ties must be one of"):
        spec_trace(P, Q, ties="round")


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "voxline", "trace", *args],
        check=False, capture_output=True, text=True, timeout=60,
    )


def squeezed(text: str) -> list[str]:
    """The lines of ``text`` with runs of spaces made single."""
    return [" ".join(line.split()) for line in text.splitlines()]


def test_trace_command_prints_the_spec_trace(capsys):
    assert main(["trace", "0", "0", "0", "27", "11", "4"]) == 0
    out = capsys.readouterr().out
    assert "u = 27, v = 11, t = 4, m = 2: S = 001, D = 01" in out
    assert "driving axis +x, first minor axis +y, second minor axis +z" in out
    assert f"spans: {SPEC_LABELS}\n" in out
    assert f"moves: {SPEC_CODES}\n" in out
    assert "5 S2 3 0021 (10, 4, 1) (11, 4, 2) (12, 5, 2)" in squeezed(out)


def test_trace_command_prints_the_paper_trace_as_table_1(capsys):
    assert main(["trace", "0", "0", "0", "27", "11", "4", "--paper", "--table"]) == 0
    out = capsys.readouterr().out
    assert f"spans: {PAPER_LABELS}\n" in out
    assert f"moves: {PAPER_CODES}\n" in out
    assert "6 D2 2 012 both (14, 5, 1) (15, 6, 2)" in squeezed(out)
    rows = [line.split() for line in out.splitlines() if line.startswith("  i ")]
    assert rows == [["i", "1", "2", "3", "4", "5", "6"], ["i", "6", "7", "8", "9", "10", "11"]]
    assert "differs from the spec line (ties=symmetric) at" in out


def test_trace_command_reports_a_line_that_misses_q(capsys):
    assert main(["trace", "0", "0", "0", "5", "2", "0", "--paper"]) == 0
    out = capsys.readouterr().out
    assert "not a line from p to q" in out
    assert "note: the printed algorithm ends at (5, 2, 1), not at q = (5, 2, 0)" in out


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["0", "0", "0", "1", "1"], "expected six integers"),
        (["0", "0", "0", "1", "1", "x"], "coordinate 6 must be an integer, got 'x'"),
        (["0", "0", "0", "3", "1", "1", "--ties", "round"], "ties must be one of"),
        (["0", "0", "0", "3", "1", "1", "--paper", "--ties", "end"], "--ties does not apply"),
        (["0", "0", "0", "100", "1", "1", "--limit", "10"], "more than --limit 10"),
    ],
)
def test_trace_command_rejects_bad_input_in_one_line(args, message):
    result = run_cli(*args)
    assert result.returncode == 2
    assert result.stdout == ""
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_docstring_examples_hold():
    import voxline.reference.trace

    result = doctest.testmod(voxline.reference.trace, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0
    assert result.failed == 0
