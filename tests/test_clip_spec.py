"""The clipped, half-open line of the spec: the filter definition and its O(D) index range."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given
from hypothesis import strategies as st
from voxline.spec.clip import index_range
from voxline.spec.inputs import TIES

from tests.clip_cases import boxes, oracle_range, tie_bounds
from tests.conftest import fewer_examples
from tests.strategies import policies, segments
from voxline import spec

PAPER = ((0, 0, 0), (27, 11, 4))


@fewer_examples(0.25)
@given(st.data(), segments(max_len=30), policies, st.booleans())
def test_index_range_keeps_exactly_the_filtered_voxels(data, seg, ties, endpoint):
    p, q = seg
    box = data.draw(boxes(p, q))
    want = spec.line(p, q, ties=ties, box=box, endpoint=endpoint)
    full = spec.line(p, q, ties=ties)
    lo, hi = box
    assert want == [v for v in full[: len(full) - (not endpoint)]
                    if all(a <= c < b for a, c, b in zip(lo, v, hi, strict=True))]
    kept = index_range(p, q, ties=ties, box=box, endpoint=endpoint)
    assert [spec.voxel(p, q, i, ties=ties) for i in kept] == want


@fewer_examples(0.1)
@given(st.data(), segments(max_len=30), policies)
def test_shape_is_the_box_from_the_origin(data, seg, ties):
    p, q = seg
    shape = tuple(data.draw(st.integers(0, 40)) for _ in p)
    box = ((0,) * len(p), shape)
    assert spec.line(p, q, ties=ties, shape=shape) == spec.line(p, q, ties=ties, box=box)
    assert index_range(p, q, ties=ties, shape=shape) == index_range(p, q, ties=ties, box=box)


@fewer_examples(0.1)
@given(segments(max_len=30), policies)
def test_without_endpoint_the_last_voxel_is_dropped(seg, ties):
    p, q = seg
    full = spec.line(p, q, ties=ties)
    assert spec.line(p, q, ties=ties, endpoint=False) == full[:-1]
    assert list(spec.iter_line(p, q, ties=ties, endpoint=False)) == full[:-1]


def test_the_paper_line_clipped_to_a_cube_keeps_its_first_ten_voxels():
    p, q = PAPER
    assert spec.line(p, q, shape=(10, 10, 10)) == spec.line(p, q)[:10]
    assert spec.line(p, q, box=((5, 2, 1), (9, 3, 2))) == [(5, 2, 1), (6, 2, 1)]


def test_a_single_voxel_line_without_endpoint_is_empty():
    assert spec.line((3, 4), (3, 4), endpoint=False) == []
    assert index_range((3, 4), (3, 4), endpoint=False) == range(0, 0)


@fewer_examples(0.1)
@given(st.data(), st.integers(1, 3), policies, st.booleans())
def test_far_endpoints_are_clipped_exactly(data, dim, ties, endpoint):
    far = data.draw(st.sampled_from([2**20, 2**40, 2**63, 10**30]))
    p = tuple(data.draw(st.integers(-far, far)) for _ in range(dim))
    q = tuple(data.draw(st.integers(-far, far)) for _ in range(dim))
    shape = tuple(data.draw(st.integers(0, 600)) for _ in range(dim))
    want = oracle_range(p, q, ((0,) * dim, shape), ties, endpoint)
    assert index_range(p, q, ties=ties, shape=shape, endpoint=endpoint) == want


def test_the_issue_segment_keeps_512_voxels_in_the_middle():
    p, q = (-2**40, 0, 0), (2**40, 5, 7)
    kept = index_range(p, q, shape=(512, 512, 512))
    assert kept == range(2**40, 2**40 + 512)
    # x = 0 is the middle step: y = 5/2 and z = 7/2 are ties, symmetric takes the lower
    assert spec.voxel(p, q, kept[0]) == (0, 2, 3)
    # one step on, both are just past their half: rounded up
    assert spec.voxel(p, q, kept[1]) == (1, 3, 4)
    assert spec.voxel(p, q, kept[-1]) == (511, 3, 4)


@pytest.mark.parametrize(("kwargs", "error", "words"), [
    ({"box": ((0, 0), (1, 1)), "shape": (1, 1)}, ValueError, "box or shape, not both"),
    ({"shape": (4,)}, ValueError, "shape must have 2 integers"),
    ({"shape": (4, -1)}, ValueError, "shape[1] must be >= 0, got -1"),
    ({"shape": (4, 1.5)}, TypeError, "shape[1] must be an integer, got float 1.5"),
    ({"shape": 4}, TypeError, "shape must be a sequence of 2 integers"),
    ({"box": (0, 4)}, TypeError, "box lo must be a sequence"),
    ({"box": ((0, 0),)}, TypeError, "box must be a pair (lo, hi)"),
    ({"box": ((0, 5), (4, 4))}, ValueError, "box hi[1] must be >= lo[1], got lo 5 and hi 4"),
    ({"endpoint": 1}, TypeError, "endpoint must be True or False, got int 1"),
    ({"endpoint": None}, TypeError, "endpoint must be True or False"),
])
def test_bad_regions_are_rejected_by_name(kwargs, error, words):
    for fn in (spec.line, spec.iter_line, index_range):
        with pytest.raises(error) as info:
            fn((0, 0), (3, 1), **kwargs)
        assert words in str(info.value)


def test_faces_at_ties_are_decided_by_the_policy():
    """Every box face placed on a tie of a small line, every policy, both sides."""
    checked = 0
    for q in itertools.product(range(-6, 7), repeat=2):
        p = (0, 0)
        for k, ties in itertools.product(range(2), TIES):
            for t in tie_bounds(p, q, k):
                for lo, hi in ((t, 50), (-50, t)):
                    box = (tuple(lo if j == k else -50 for j in range(2)),
                           tuple(hi if j == k else 50 for j in range(2)))
                    kept = index_range(p, q, ties=ties, box=box)
                    want = spec.line(p, q, ties=ties, box=box)
                    assert [spec.voxel(p, q, i, ties=ties) for i in kept] == want
                    checked += 1
    assert checked == 960  # 80 ties on the two axes of the 169 lines, 6 policies, 2 sides
