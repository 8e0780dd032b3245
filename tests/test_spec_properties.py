"""Properties of the specification itself, one test per claim of the definition."""

from __future__ import annotations

import itertools
from fractions import Fraction

import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from tests.invariants import check_line, exact_point, runs
from tests.strategies import policies, segments
from voxline import spec

PAPER = ((0, 0, 0), (27, 11, 4))
REVERSIBLE = ("symmetric", "floor", "ceil", "even")


def reverse(points):
    return list(reversed(points))


@given(segments(), policies)
@example(PAPER, "symmetric")
@example(((5, 5, 5), (5, 5, 5)), "symmetric")
def test_line_is_a_nearest_voxel_line_with_both_endpoints(seg, ties):
    p, q = seg
    check_line(p, q, spec.line(p, q, ties=ties))


@given(segments(), policies)
def test_ties_go_where_the_table_says(seg, ties):
    p, q = seg
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    for i, v in enumerate(spec.line(p, q, ties=ties)):
        for k, c in enumerate(exact_point(p, q, i)):
            if c.denominator != 2:
                continue
            lower, upper = c - Fraction(1, 2), c + Fraction(1, 2)
            toward_p = lower if p[k] < c else upper
            toward_q = upper if p[k] < c else lower
            want = {
                "start": toward_p,
                "end": toward_q,
                "floor": lower,
                "ceil": upper,
                "even": lower if lower % 2 == 0 else upper,
                "symmetric": toward_p if 2 * i < n else toward_q if 2 * i > n else lower,
            }[ties]
            assert v[k] == want, f"tie at step {i} axis {k}: {v[k]}, table says {want}"


@given(segments(), policies, st.data())
def test_voxel_i_is_the_ith_voxel_of_the_line(seg, ties, data):
    p, q = seg
    voxels = spec.line(p, q, ties=ties)
    i = data.draw(st.integers(0, len(voxels) - 1))
    assert spec.voxel(p, q, i, ties=ties) == voxels[i]


@given(segments(), policies)
def test_iter_line_yields_the_line(seg, ties):
    p, q = seg
    assert list(spec.iter_line(p, q, ties=ties)) == spec.line(p, q, ties=ties)


def test_iter_line_walks_a_line_of_a_trillion_voxels_lazily():
    p, q = (0, 0, 0), (10**12, 3 * 10**11, 7)
    first = list(itertools.islice(spec.iter_line(p, q), 4))
    assert first == [(0, 0, 0), (1, 0, 0), (2, 1, 0), (3, 1, 0)]
    assert spec.voxel(p, q, 10**12) == q


@given(segments(dim=3), policies, st.tuples(*[st.integers(-(2**70), 2**70)] * 3))
def test_translation_moves_the_line_with_its_endpoints(seg, ties, offset):
    p, q = seg
    if ties == "even":
        offset = tuple(2 * c for c in offset)  # parity is not translation invariant
    move = lambda v: tuple(a + b for a, b in zip(v, offset, strict=True))  # noqa: E731
    assert spec.line(move(p), move(q), ties=ties) == [move(v) for v in spec.line(p, q, ties=ties)]


@given(segments(), policies, st.randoms(use_true_random=False))
def test_permuting_axes_permutes_the_voxels(seg, ties, rng):
    p, q = seg
    order = list(range(len(p)))
    rng.shuffle(order)
    perm = lambda v: tuple(v[k] for k in order)  # noqa: E731
    assert spec.line(perm(p), perm(q), ties=ties) == [perm(v) for v in spec.line(p, q, ties=ties)]


@pytest.mark.parametrize("ties", REVERSIBLE)
@given(seg=segments())
@example(seg=((0, 0), (6, 3)))
def test_reversal_invariance(seg, ties):
    p, q = seg
    assert spec.line(q, p, ties=ties) == reverse(spec.line(p, q, ties=ties))


@given(segments())
@example(((0, 0), (6, 3)))
def test_start_reversed_equals_end(seg):
    p, q = seg
    assert spec.line(q, p, ties="start") == reverse(spec.line(p, q, ties="end"))


@given(segments())
@example(((0, 0), (6, 3)))
@example(((0, 0, 0), (4, 1, 3)))
def test_symmetric_line_is_centrally_symmetric(seg):
    p, q = seg
    voxels = spec.line(p, q)
    n = len(voxels) - 1
    for i in range(n + 1):
        if 2 * i == n:
            assert voxels[i] == tuple((a + b) // 2 for a, b in zip(p, q, strict=True))
        else:
            mirrored = tuple(a + b for a, b in zip(voxels[i], voxels[n - i], strict=True))
            assert mirrored == tuple(a + b for a, b in zip(p, q, strict=True)), i


def centrally_symmetric(p, q, ties):
    voxels = spec.line(p, q, ties=ties)
    n = len(voxels) - 1
    total = tuple(a + b for a, b in zip(p, q, strict=True))
    return all(
        tuple(a + b for a, b in zip(voxels[i], voxels[n - i], strict=True)) == total
        for i in range(n + 1)
        if 2 * i != n
    )


@pytest.mark.parametrize("ties", spec.TIES)
def test_symmetric_is_the_only_policy_with_both_symmetries(ties):
    cases = [((0, 0), (6, 3)), ((0, 0), (2, 1)), ((0, 0), (-6, 3)), ((1, 0), (7, 3))]
    both = all(
        spec.line(q, p, ties=ties) == reverse(spec.line(p, q, ties=ties))
        and centrally_symmetric(p, q, ties)
        for p, q in cases
    )
    assert both == (ties == "symmetric")


def test_symmetric_runs_near_the_middle_are_not_the_regular_two():
    # Issue 5 states it: for u = 6, v = 3 the runs of constant y are 2, 2, 1, 2.
    ys = [v[1] for v in spec.line((0, 0), (6, 3))]
    assert runs(ys) == [2, 2, 1, 2]


@pytest.mark.parametrize(
    ("p", "q", "expected"),
    [
        ((3,), (-2,), [(3,), (2,), (1,), (0,), (-1,), (-2,)]),
        ((0, 0), (0, 0), [(0, 0)]),
        ((0, 0), (3, 3), [(0, 0), (1, 1), (2, 2), (3, 3)]),
        ((0, 0, 0), (2, -2, 1), [(0, 0, 0), (1, -1, 0), (2, -2, 1)]),
        ((10**30, 0), (10**30 + 2, 1), [(10**30, 0), (10**30 + 1, 0), (10**30 + 2, 1)]),
    ],
)
def test_small_lines_worked_by_hand(p, q, expected):
    # (0,0,0)-(2,-2,1): z at step 1 is 1/2, 2i == n, so it goes to the lower integer 0.
    assert spec.line(p, q) == expected
