"""Differential: Kaufman's DDA (``reference``) against the spec, every policy."""

from __future__ import annotations

import pytest
from hypothesis import example, given

from tests.conftest import fewer_examples
from tests.invariants import check_line
from tests.strategies import segments
from voxline import reference, spec

PINNED = [
    ((0, 0, 0), (27, 11, 4)),  # the paper's line
    ((7, -3, 2), (7, -3, 2)),  # n == 0
    ((0, 0, 0), (0, -9, 0)),  # axis-aligned
    ((0, 0, 0), (5, -5, 5)),  # exact diagonal
    ((0, 0, 0), (6, -6, 3)),  # |dx| == |dy| > |dz|, with a midpoint tie
    ((0, 0, 0), (6, 3, 1)),  # ties at odd steps, midpoint tie
    ((0, 0), (-4, 2)),  # even n, ties, reflected axis
    ((1, 2, 3), (6, 4, 8)),  # odd n
    ((2**64 + 1, -(2**65), 3), (2**64 + 9, -(2**65) + 4, -1)),  # past 2**64
    ((0, 0, 0, 0), (8, -4, 2, 6)),  # D = 4
]


def differential(p, q, ties):
    got = reference.line(p, q, ties=ties)
    assert got == spec.line(p, q, ties=ties)
    check_line(p, q, got)


@pytest.mark.parametrize("ties", spec.TIES)
@pytest.mark.parametrize(("p", "q"), PINNED)
def test_reference_equals_spec_on_pinned_lines(p, q, ties):
    differential(p, q, ties)


@pytest.mark.parametrize("ties", spec.TIES)
@given(seg=segments())
@example(seg=((0, 0), (2, 1)))
def test_reference_equals_spec(seg, ties):
    differential(*seg, ties)


@pytest.mark.parametrize("ties", spec.TIES)
@fewer_examples(0.1)
@given(seg=segments(max_len=3000))
def test_reference_equals_spec_on_long_lines(seg, ties):
    differential(*seg, ties)


@pytest.mark.parametrize("ties", spec.TIES)
@given(seg=segments())
def test_reference_iter_line_yields_its_line(seg, ties):
    p, q = seg
    assert list(reference.iter_line(p, q, ties=ties)) == reference.line(p, q, ties=ties)
