"""``reference.real`` (scaled-integer stepping) against ``spec.real`` / ``spec.real_walk``.

Two algorithms for one definition: the spec evaluates each plane in closed form,
the reference steps from plane to plane with additions (the line), by
Amanatides & Woo's ``tMax`` (the walk) and event by event (the supercover),
all on integers over the common denominator. Exhaustive on a dyadic grid,
hypothesis on floats and on non-dyadic fractions.
"""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st
from voxline.reference import real as ref
from voxline.spec import real, real_supercover, real_walk
from voxline.spec.corners import CORNERS
from voxline.spec.inputs import TIES

from tests.conftest import fewer_examples
from tests.test_real_spec import ALL, float_segments, tied_float_segments


@pytest.mark.parametrize("ties", TIES)
def test_reference_line_is_the_spec_on_the_dyadic_grid(ties):
    for p, q in ALL:
        assert ref.line(p, q, ties=ties) == real.line(p, q, ties=ties), (p, q)


@pytest.mark.parametrize("corners", CORNERS)
def test_reference_walk_is_the_spec_on_the_dyadic_grid(corners):
    for p, q in ALL:
        assert ref.walk(p, q, corners=corners) == real_walk.walk(p, q, corners=corners), (p, q)


def test_reference_supercover_is_the_spec_on_the_dyadic_grid():
    for p, q in ALL:
        assert ref.supercover(p, q) == real_supercover.supercover(p, q), (p, q)


thirds = st.tuples(st.integers(-40, 40), st.sampled_from([1, 3, 6, 7, 12])).map(
    lambda t: Fraction(*t))


@fewer_examples(0.5)
@given(float_segments() | tied_float_segments()
       | st.integers(1, 3).flatmap(lambda d: st.tuples(st.tuples(*[thirds] * d),
                                                       st.tuples(*[thirds] * d))),
       st.sampled_from(TIES), st.sampled_from(CORNERS))
def test_reference_is_the_spec_on_floats_and_fractions(pq, ties, corners):
    p, q = pq
    assert ref.line(p, q, ties=ties) == real.line(p, q, ties=ties)
    assert ref.walk(p, q, corners=corners) == real_walk.walk(p, q, corners=corners)
    assert ref.supercover(p, q) == real_supercover.supercover(p, q)
