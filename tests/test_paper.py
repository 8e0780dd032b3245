"""The paper's printed algorithm (``voxline.reference.paper``): Table 1, its domain, its departures.

Expected values here are typed from the paper (Table 1 and the worked
example) or worked out by hand from the definitions, never taken from the
code under test. The departures from the nearest-voxel spec are pinned at
the smallest examples Hypothesis found; exhaustive tests show nothing
shorter departs the same way.
"""

from __future__ import annotations

import doctest
import itertools
from fractions import Fraction

import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from voxline.reference import paper

from tests.conftest import THOROUGH
from tests.invariants import check_line
from tests.strategies import bases, segments
from voxline import spec

P, Q = (0, 0, 0), (27, 11, 4)

#: Table 1 of the paper, typed row by row as printed (span 6 is in both rows).
TABLE_1 = [
    (
        (1, 2, 3, 4, 5, 6),
        ("S", "D", "S2", "D", "S", "D2"),
        ("001", "01", "0012", "01", "001", "012"),
    ),
    (
        (6, 7, 8, 9, 10, 11),
        ("D2", "S", "D", "S2", "D", "D2"),
        ("012", "001", "01", "0012", "01", "012"),
    ),
]


def test_table_1_is_reproduced_verbatim():
    spans = paper.trace(P, Q).spans
    assert len(spans) == 11
    for indices, labels, moves in TABLE_1:
        assert tuple(spans[i - 1].label for i in indices) == labels
        assert tuple(spans[i - 1].codes for i in indices) == moves


def test_worked_example_parameters_are_those_of_the_text():
    """``u = 27, v = 11, t = 4, m = 2, S = 001, D = 01`` (the text's 21 is a typo for 27)."""
    frame = paper.trace(P, Q).frame
    assert (frame.u, frame.v, frame.t, frame.m) == (27, 11, 4, 2)
    square = paper.PlacedSpan("S", False, "front")
    diagonal = paper.PlacedSpan("D", False, "front")
    assert "".join(paper.span_moves(square, 2)) == "001"
    assert "".join(paper.span_moves(diagonal, 2)) == "01"


def test_the_middle_span_is_placed_from_both_sides():
    """Figure 1 writes spans 2..6 from the front and 10..6 from the back: 6 twice."""
    placed = [s.placed for s in paper.symmetric_compute(11, 6, 4)]
    assert placed == ["front"] * 5 + ["both"] + ["back"] * 5


def test_figure_1_counts_its_spans_and_vertical_moves():
    """``i = v`` spans, ``j = v - u % v`` of them diagonal, ``k = t`` vertical moves."""
    spans = paper.symmetric_compute(11, 11 - 27 % 11, 4)
    assert sum(s.kind == "D" for s in spans) == 6
    assert sum(s.kind == "S" for s in spans) == 5
    assert sum(s.vertical for s in spans) == 4


def floor_line(u: int, v: int, t: int) -> list[tuple[int, int, int]]:
    """The line the paper describes, by formula: ``y = floor(xv/u)``, ``z = floor(yt/v)``."""
    return [(x, x * v // u, (x * v // u) * t // v) for x in range(u + 1)]


def reduced(u: int, v: int, t: int) -> bool:
    from math import gcd

    return t >= 1 and gcd(u, v) == 1 and gcd(v, t) == 1


def test_it_draws_the_floor_line_exactly_on_the_reduced_slopes():
    """Exhaustive over ``u >= v >= t``: equal to :func:`floor_line` iff the slopes are reduced."""
    top = 70 if THOROUGH else 36
    for v, u in itertools.combinations_with_replacement(range(1, top + 1), 2):
        for t in range(v + 1):
            drawn = paper.line((0, 0, 0), (u, v, t))
            assert paper.in_domain((0, 0, 0), (u, v, t)) == reduced(u, v, t)
            assert (drawn == floor_line(u, v, t)) == reduced(u, v, t), (u, v, t)


@st.composite
def reduced_segments(draw: st.DrawFn) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """A segment in any octant and axis order whose normalized slopes are reduced."""
    u = draw(st.integers(1, 60))
    v = draw(st.integers(1, u))
    t = draw(st.integers(1, v))
    if not reduced(u, v, t):
        u, t = 2 * v + 1, 1  # gcd(2v + 1, v) == gcd(v, 1) == 1
    order = draw(st.permutations(range(3)))
    signs = draw(st.tuples(*[st.sampled_from((-1, 1))] * 3))
    base = draw(bases)
    p = tuple(base + draw(st.integers(-3, 3)) for _ in range(3))
    delta = [0, 0, 0]
    for magnitude, axis in zip((u, v, t), order, strict=True):
        delta[axis] = signs[axis] * magnitude
    return p, tuple(a + b for a, b in zip(p, delta, strict=True))


@given(reduced_segments())
def test_in_any_octant_it_is_the_floor_line_mapped_back(segment):
    p, q = segment
    frame = paper.trace(p, q).frame
    assert paper.line(p, q) == [frame.world(c) for c in floor_line(frame.u, frame.v, frame.t)]


def distances(p, q, voxels):
    """Per voxel, per coordinate, the exact distance to ``c(i) = p + i (q - p) / n``."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    return [
        [abs(c - (a + Fraction(i * (b - a), n))) for c, a, b in zip(v, p, q, strict=True)]
        for i, v in enumerate(voxels)
    ]


@given(reduced_segments())
@example(((0, 0, 0), (-5, -3, 2)))
def test_on_its_domain_it_stays_within_1_and_2_of_the_segment(segment):
    """First minor axis within 1 (a floor), second within 2 (a floor of a floor)."""
    p, q = segment
    frame = paper.trace(p, q).frame
    for row in distances(p, q, paper.line(p, q)):
        assert row[frame.axes[0]] == 0
        assert row[frame.axes[1]] < 1
        assert row[frame.axes[2]] < 2


# The smallest departures, each found by Hypothesis (``find`` over
# ``tests.strategies.segments(3)``), checked by hand from the definitions.
#
# 1. Off the domain (t = 0 here) the printed prologue still places one vertical
#    move, so the line misses q. Normalized (u, v, t) = (1, 1, 0).
MISSES_Q = ((0, 0, 0), (0, 1, 1))
MISSES_Q_DRAWN = [(0, 0, 0), (1, 1, 1)]
# 2. On the domain, at a tie: voxel 1 of (0,0,0)-(-1,1,2) is c(1) = (-1/2, 1/2, 1);
#    symmetric ties (2i == n) take the lower integers, (-1, 0, 1); the paper
#    draws (0, 0, 1), still within 1/2.
AT_A_TIE = ((0, 0, 0), (-1, 1, 2))
AT_A_TIE_DRAWN = [(0, 0, 0), (0, 0, 1), (-1, 1, 2)]
# 3. On the domain, farther than 1/2: c(2) = (2, 2/3, 2/3), the paper draws (2, 0, 0).
FARTHER_THAN_HALF = ((0, 0, 0), (3, 1, 1))
FARTHER_THAN_HALF_DRAWN = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 1, 1)]
# 4. On the domain, farther than 1: c(3) = (-3, -9/5, 6/5), the paper draws
#    (-3, -1, 0): its z comes from the already rounded span count (y' = 1,
#    floor(1 * 2/3) = 0), not from the segment.
FARTHER_THAN_ONE = ((0, 0, 0), (-5, -3, 2))
FARTHER_THAN_ONE_DRAWN = [(0, 0, 0), (-1, 0, 0), (-2, -1, 0), (-3, -1, 0), (-4, -2, 1), (-5, -3, 2)]


@pytest.mark.parametrize(
    ("segment", "drawn", "nearest"),
    [
        (MISSES_Q, MISSES_Q_DRAWN, False),
        (AT_A_TIE, AT_A_TIE_DRAWN, True),
        (FARTHER_THAN_HALF, FARTHER_THAN_HALF_DRAWN, False),
        (FARTHER_THAN_ONE, FARTHER_THAN_ONE_DRAWN, False),
    ],
)
def test_the_pinned_departures_are_what_the_algorithm_draws(segment, drawn, nearest):
    """Each differs from the spec line; all but the tie fail the nearest-line checks."""
    assert paper.line(*segment) == drawn
    assert paper.line(*segment) != spec.line(*segment)
    if nearest:
        check_line(*segment, paper.line(*segment))
    else:
        with pytest.raises(AssertionError):
            check_line(*segment, paper.line(*segment))


def test_the_tie_departure_is_the_start_policy():
    """At (0,0,0)-(-1,1,2) the paper agrees with ties="start", not with "symmetric"."""
    assert paper.line(*AT_A_TIE) == spec.line(*AT_A_TIE, ties="start")


def test_the_worked_example_itself_is_not_a_nearest_line():
    """Voxel 22 of Table 1's line is (22, 8, 2); c(22) = (22, 242/27, 88/27): z is 34/27 off."""
    voxels = paper.line(P, Q)
    assert voxels[22] == (22, 8, 2)
    assert distances(P, Q, voxels)[22][2] == Fraction(34, 27)
    assert voxels[-1] == Q


def all_segments(n: int):
    """Every segment from the origin with ``max |d_k| == n``, all octants."""
    for d in itertools.product(range(-n, n + 1), repeat=3):
        if max(map(abs, d)) == n:
            yield (0, 0, 0), d


def far(segment, limit: Fraction) -> bool:
    return any(c > limit for row in distances(*segment, paper.line(*segment)) for c in row)


@pytest.mark.parametrize(
    ("pinned", "departs"),
    [
        (MISSES_Q, lambda s: paper.line(*s) != spec.line(*s)),
        (AT_A_TIE, lambda s: paper.in_domain(*s) and paper.line(*s) != spec.line(*s)),
        (FARTHER_THAN_HALF, lambda s: paper.in_domain(*s) and far(s, Fraction(1, 2))),
        (FARTHER_THAN_ONE, lambda s: paper.in_domain(*s) and far(s, Fraction(1))),
    ],
)
def test_no_shorter_segment_departs_the_same_way(pinned, departs):
    n = max(map(abs, pinned[1]))
    assert departs(pinned)
    for shorter in range(n):
        assert not any(departs(s) for s in all_segments(shorter))


# The claims the paper's line does *not* satisfy, stated as properties; each
# must keep failing, at its pinned example.


@given(segments(3))
@example(MISSES_Q)
def claim_it_is_the_spec_line(segment):
    assert paper.line(*segment) == spec.line(*segment)


@given(reduced_segments())
@example(FARTHER_THAN_HALF)
def claim_on_its_domain_it_is_a_nearest_line(segment):
    check_line(*segment, paper.line(*segment))


@given(reduced_segments())
@example(FARTHER_THAN_ONE)
def claim_on_its_domain_it_stays_within_1(segment):
    assert not far(segment, Fraction(1))


@pytest.mark.parametrize(
    "claim",
    [
        claim_it_is_the_spec_line,
        claim_on_its_domain_it_is_a_nearest_line,
        claim_on_its_domain_it_stays_within_1,
    ],
)
def test_the_false_claims_fail(claim):
    with pytest.raises(AssertionError):
        claim()


@given(segments(3))
def test_trace_and_line_agree_and_the_moves_are_26_connected(segment):
    p, q = segment
    trace = paper.trace(p, q)
    voxels = paper.line(p, q)
    assert list(trace.voxels) == voxels
    assert voxels[0] == p
    frame = trace.frame
    for a, b in itertools.pairwise(voxels):
        step = [y - x for x, y in zip(frame.local(a), frame.local(b), strict=True)]
        assert step[0] == 1 and step[1] in (0, 1) and step[2] in (0, 1)


def test_inputs_are_checked_like_everywhere_else():
    with pytest.raises(TypeError, match=r"q\[0\] must be an integer, got float 1.5"):
        paper.line((0, 0, 0), (1.5, 0, 0))
    with pytest.raises(ValueError, match="3 coordinates"):
        paper.line((0, 0), (1, 2))
    with pytest.raises(ValueError, match="number of spans"):
        paper.symmetric_compute(0, 0, 0)


def test_degenerate_segments():
    assert paper.line((4, 5, 6), (4, 5, 6)) == [(4, 5, 6)]
    assert paper.line((0, 0, 0), (0, 0, -3)) == [(0, 0, 0), (0, 0, -1), (0, 0, -2), (0, 0, -3)]


def test_docstring_examples_hold():
    result = doctest.testmod(paper, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0
    assert result.failed == 0
