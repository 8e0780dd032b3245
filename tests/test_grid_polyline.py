"""Polylines: the spec's definition, the fast arrays, joints, offsets and reversal."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from voxline.fast import pure
from voxline.fast.polyline import polyline
from voxline.spec import real as spec_real
from voxline.spec.polyline import polyline as spec_polyline
from voxline.spec.polyline import segments

from tests.conftest import fewer_examples
from tests.strategies import policies

REVERSIBLE = ("symmetric", "floor", "ceil", "even")


@st.composite
def point_lists(draw, min_size: int = 1):
    dim = draw(st.integers(1, 3))
    big = draw(st.sampled_from([0, 0, 2**31, 2**62]))
    coord = st.integers(-9, 9).map(lambda c: c + big)
    return draw(st.lists(st.tuples(*[coord] * dim), min_size=min_size, max_size=7))


@fewer_examples(0.15)
@given(point_lists(), st.booleans(), policies, st.sampled_from(["native", "pure"]))
def test_fast_polyline_is_the_spec_polyline(points, closed, ties, path):
    batch = pure.lines if path == "pure" else None
    voxels, offsets = polyline(points, closed=closed, ties=ties, lines=batch)
    want, want_offsets = spec_polyline(points, closed=closed, ties=ties)
    assert [tuple(v) for v in voxels.tolist()] == want
    assert offsets.tolist() == want_offsets


@fewer_examples(0.15)
@given(point_lists(), st.booleans(), policies)
def test_joints_are_drawn_once_and_the_path_is_connected(points, closed, ties):
    voxels, offsets = spec_polyline(points, closed=closed, ties=ties)
    pieces = segments([tuple(p) for p in points], closed)
    lengths = [max(abs(b - a) for a, b in zip(p, q, strict=True)) for p, q in pieces]
    one_voxel = all(tuple(p) == tuple(points[0]) for p in points)
    assert len(voxels) == sum(lengths) + (not closed or one_voxel)
    assert len(offsets) == len(pieces) + 1
    for j, (p, _) in enumerate(pieces):
        if lengths[j]:
            assert voxels[offsets[j]] == p  # every segment starts at its vertex
    loop = voxels + voxels[:1] if closed else voxels
    for a, b in zip(loop[:-1], loop[1:], strict=True):
        assert all(abs(x - y) <= 1 for x, y in zip(a, b, strict=True))
    assert voxels[0] == tuple(points[0])
    if not closed:
        assert voxels[-1] == tuple(points[-1])


@fewer_examples(0.15)
@given(point_lists(min_size=2), st.sampled_from(REVERSIBLE))
def test_reversing_an_open_polyline_reverses_its_voxels(points, ties):
    voxels, _ = polyline(points, ties=ties)
    back, _ = polyline(points[::-1], ties=ties)
    assert back.tolist() == voxels.tolist()[::-1]


@fewer_examples(0.15)
@given(point_lists(min_size=2), st.sampled_from(REVERSIBLE))
def test_reversing_a_closed_polyline_walks_the_loop_backwards(points, ties):
    voxels, _ = polyline(points, closed=True, ties=ties)
    back, _ = polyline([points[0], *points[:0:-1]], closed=True, ties=ties)
    got = voxels.tolist()
    assert back.tolist() == got[:1] + got[:0:-1]


def test_start_and_end_policies_do_not_reverse():
    # (0,0)-(2,1) has a tie at its middle step: "start" rounds it toward each start
    points = [(0, 0), (2, 1)]
    forward = polyline(points, ties="start")[0].tolist()
    backward = polyline(points[::-1], ties="start")[0].tolist()
    assert forward == [[0, 0], [1, 0], [2, 1]] and backward == [[2, 1], [1, 1], [0, 0]]


def test_one_point_is_one_voxel_open_or_closed():
    for closed in (False, True):
        voxels, offsets = polyline([(4, 5, 6)], closed=closed)
        assert voxels.tolist() == [[4, 5, 6]] and offsets.tolist() == [0, 1]
        voxels, offsets = polyline([(4, 5, 6)] * 3, closed=closed)
        assert voxels.tolist() == [[4, 5, 6]]
        assert offsets.tolist() == ([0, 0, 0, 1] if closed else [0, 0, 1])


@pytest.mark.parametrize(("points", "kwargs", "error", "words"), [
    ([], {}, ValueError, "points must hold at least one point"),
    ([(0, 0), (1, 1, 1)], {}, ValueError, "points[1] has 3 coordinates"),
    ([(0, 0)], {"closed": 1}, TypeError, "closed must be True or False"),
    ([(0, 0)], {"ties": "up"}, ValueError, "ties must be one of"),
    (5, {}, TypeError, "points must be a sequence of points"),
])
def test_bad_polylines_are_named(points, kwargs, error, words):
    for fn in (polyline, spec_polyline):
        with pytest.raises(error) as info:
            fn(points, **kwargs)
        assert words in str(info.value)


def test_real_points_are_for_the_fast_polyline_only():
    with pytest.raises(TypeError, match=r"points\[1\]\[0\] must be an integer, got float 1.5"):
        spec_polyline([(0, 0), (1.5, 1)])
    voxels = polyline([(0, 0), (1.5, 1)])[0]  # one segment, whole: its real line
    assert [tuple(v) for v in voxels.tolist()] == spec_real.line((0, 0), (1.5, 1))


def test_an_array_of_points_works_like_a_list():
    points = np.array([[0, 0, 0], [27, 11, 4], [27, 0, 0]])
    assert polyline(points)[0].tolist() == polyline(points.tolist())[0].tolist()
