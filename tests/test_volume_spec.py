"""``spec.volume``: the readings of a volume along a line, judged from ``spec.line`` itself
(and from ``spec.walk``, ``spec.supercover`` for those families).

The oracle here is the definition written out by filtering every voxel of
``spec.iter_line`` (the definition of the clipped line), so ``spec.volume``'s
use of ``spec.clip.index_range`` is checked too; nested lists stand for the
volume, so the spec is checked without NumPy's indexing.
"""

from __future__ import annotations

import doctest
import math
from fractions import Fraction

import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from voxline.spec import volume
from voxline.spec.box import inside
from voxline.spec.corners import CORNERS
from voxline.spec.line import iter_line
from voxline.spec.supercover import supercover
from voxline.spec.walk import walk

from tests.conftest import fewer_examples
from tests.strategies import policies


def nested(shape, values):
    """A nested-list volume of ``shape`` filled from ``values`` in C order."""
    if not shape:
        return values.pop(0)
    return [nested(shape[1:], values) for _ in range(shape[0])]


def at(vol, v):
    for c in v:
        vol = vol[c]
    return vol


@st.composite
def scenes(draw):
    """``(vol, shape, p, q)``: a nested-list volume (no empty axis) and a ray in, across,
    on the boundary of or outside it."""
    dim = draw(st.integers(1, 3))
    shape = tuple(draw(st.integers(1, 5)) for _ in range(dim))
    size = math.prod(shape)
    fill = draw(st.sampled_from(["empty", "full", "random"]))
    cell = {"empty": st.just(0), "full": st.integers(1, 9),
            "random": st.sampled_from([0, 0, 0, 1, -2, 7])}[fill]
    values = draw(st.lists(cell, min_size=size, max_size=size))
    reach = st.integers(-3, 8)
    p = tuple(draw(reach) for _ in range(dim))
    q = tuple(draw(reach) for _ in range(dim))
    return nested(shape, list(values)), shape, p, q


def kept(p, q, shape, ties, endpoint=True):
    """The definition: ``(i, V(i))`` of the full line with ``V(i)`` inside the volume."""
    region = ((0,) * len(p), shape)
    return [(i, v) for i, v in enumerate(iter_line(p, q, ties=ties, endpoint=endpoint))
            if inside(v, region)]


@given(scenes(), policies, st.booleans())
@example(([[0, 0], [0, 0]], (2, 2), (-1, 0), (2, 3)), "symmetric", True)  # grazing a corner
def test_values_along_are_the_values_at_the_kept_steps_in_order(scene, ties, endpoint):
    vol, shape, p, q = scene
    want = [at(vol, v) for _, v in kept(p, q, shape, ties, endpoint)]
    assert volume.values_along(vol, p, q, ties=ties, endpoint=endpoint) == want


@given(scenes(), policies, st.sampled_from([None, 0, 1, 6.5, -3]))
def test_first_hit_is_the_first_occupied_kept_step(scene, ties, threshold):
    vol, shape, p, q = scene
    hits = [(i, v) for i, v in kept(p, q, shape, ties)
            if (at(vol, v) != 0 if threshold is None else at(vol, v) > threshold)]
    want = hits[0] if hits else (-1, None)
    assert volume.first_hit(vol, p, q, ties=ties, threshold=threshold) == want


@given(scenes(), policies, st.booleans())
def test_visible_means_nothing_occupied_strictly_between_the_ends(scene, ties, ends):
    vol, shape, p, q = scene
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    between = [v for i, v in kept(p, q, shape, ties) if ends or 0 < i < n]
    want = all(at(vol, v) == 0 for v in between)
    assert volume.visible(vol, p, q, ties=ties, include_ends=ends) is want


@given(scenes(), policies, st.integers(-5, 5))
def test_project_is_the_weighted_exact_sum(scene, ties, weight):
    vol, shape, p, q = scene
    want = weight * sum(at(vol, v) for _, v in kept(p, q, shape, ties))
    assert volume.project(vol, p, q, ties=ties, weight=weight) == want


def test_float_values_are_summed_and_compared_exactly():
    vol = [[0.1, 0.2, 0.3]]
    assert volume.project(vol, (0, 0), (0, 2)) == Fraction(0.1) + Fraction(0.2) + Fraction(0.3)
    assert volume.project(vol, (0, 0), (0, 2)) != 0.1 + 0.2 + 0.3  # not the float sum
    assert volume.first_hit(vol, (0, 0), (0, 2), threshold=0.2) == (2, (0, 2))
    assert volume.first_hit([[2**53 + 1]], (0, 0), (0, 0), threshold=float(2**53)) == (
        0, (0, 0))  # an int above a float by one: exact comparison


def test_non_finite_values_follow_ieee_754():
    inf, nan = math.inf, math.nan
    assert volume.project([[1.0, inf]], (0, 0), (0, 1)) == inf
    assert math.isnan(volume.project([[inf, -inf]], (0, 0), (0, 1)))
    assert math.isnan(volume.project([[nan, 1.0]], (0, 0), (0, 1)))
    assert volume.first_hit([[nan]], (0, 0), (0, 0)) == (0, (0, 0))  # nan is nonzero
    assert volume.first_hit([[nan]], (0, 0), (0, 0), threshold=0) == (-1, None)


def test_a_ray_from_far_outside_costs_its_kept_steps():
    vol = [[0] * 8 for _ in range(8)]
    vol[3][5] = 1
    p, q = (-(2**60), 5), (2**60, 5)
    assert volume.first_hit(vol, p, q) == (2**60 + 3, (3, 5))
    assert volume.project(vol, p, q) == 1


@pytest.mark.parametrize("family", ["Line", "walks", None])
def test_an_unknown_family_is_named(family):
    with pytest.raises(ValueError, match="family must be one of 'line', 'walk', 'supercover'"):
        volume.first_hit([[1]], (0, 0), (0, 0), family=family)


@pytest.mark.parametrize(("kwargs", "words"), [({"corners": "xy"}, "corners must be one of"),
                                               ({"ties": "up"}, "ties must be one of")])
def test_every_policy_is_checked_whatever_the_family(kwargs, words):
    for family in ("line", "walk", "supercover"):
        with pytest.raises(ValueError, match=words):
            volume.project([[1]], (0, 0), (0, 0), family=family, **kwargs)


def family_kept(family, p, q, shape, corners, endpoint=True):
    """The definition for the traversal families: ``(i, V(i))`` of the whole sequence
    (``spec.walk`` / ``spec.supercover`` as lists) with ``V(i)`` inside the volume."""
    region = ((0,) * len(p), shape)
    full = walk(p, q, corners=corners) if family == "walk" else supercover(p, q)
    if not endpoint:
        full = full[:-1]
    return [(i, v) for i, v in enumerate(full) if inside(v, region)]


families = st.sampled_from(["walk", "supercover"])


@fewer_examples(0.5)
@given(scenes(), families, st.sampled_from(CORNERS), st.booleans(),
       st.sampled_from([None, 0, 6.5]))
def test_the_traversal_families_read_their_kept_voxels(scene, family, corners, endpoint,
                                                       threshold):
    vol, shape, p, q = scene
    kept_steps = family_kept(family, p, q, shape, corners, endpoint)
    args = {"family": family, "corners": corners}
    assert volume.values_along(vol, p, q, endpoint=endpoint, **args) == [
        at(vol, v) for _, v in kept_steps]
    assert volume.project(vol, p, q, endpoint=endpoint, weight=3, **args) == 3 * sum(
        at(vol, v) for _, v in kept_steps)
    hits = [(i, v) for i, v in kept_steps
            if (at(vol, v) != 0 if threshold is None else at(vol, v) > threshold)]
    assert volume.first_hit(vol, p, q, endpoint=endpoint, threshold=threshold, **args) == (
        hits[0] if hits else (-1, None))
    everything = family_kept(family, p, q, shape, corners)
    last = len(walk(p, q, corners=corners) if family == "walk" else supercover(p, q)) - 1
    for ends in (False, True):
        between = [v for i, v in everything if ends or 0 < i < last]
        assert volume.visible(vol, p, q, include_ends=ends, threshold=threshold, **args) is all(
            not (at(vol, v) != 0 if threshold is None else at(vol, v) > threshold)
            for v in between)


def test_a_volume_of_the_wrong_dimension_is_named():
    with pytest.raises(ValueError, match="volume must have D = 3 axes"):
        volume.project([[1]], (0, 0, 0), (1, 1, 1))


def test_docstring_examples():
    result = doctest.testmod(volume)
    assert result.attempted >= 5 and result.failed == 0
