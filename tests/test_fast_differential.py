"""``voxline.fast`` equals ``voxline.spec``: every policy, D = 2, 3, 4, every octant, int64.

Every test runs on the pure and the native path (the ``fast`` fixture). The
native module falls back to the pure path for D = 4 and for coordinates outside
int32, so those cases check the fallback boundary as well.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from voxline.fast import line_lengths
from voxline.spec import TIES

from tests.conftest import fewer_examples
from tests.fast_paths import fast  # noqa: F401 - the fixture
from tests.invariants import check_line
from voxline import spec

INT64_MIN, INT64_MAX = -(2**63), 2**63 - 1
Point = tuple[int, ...]

#: Where a segment sits: small, around the int32 edge, around 2**62, at the int64 limits.
bases = st.one_of(
    st.just(0),
    st.integers(-1000, 1000),
    st.sampled_from([2**31, -(2**31), 2**62, -(2**62), INT64_MAX, INT64_MIN]).flatmap(
        lambda b: st.integers(b - 70, b + 70)
    ),
    st.integers(INT64_MIN, INT64_MAX),
)


def clip(c: int) -> int:
    return max(INT64_MIN, min(INT64_MAX, c))


@st.composite
def segments(draw: st.DrawFn, dim: int, max_len: int = 60) -> tuple[Point, Point]:
    """Endpoints in int64, in every octant, with equal and zero components common."""
    base = draw(bases)
    p = tuple(clip(base + draw(st.integers(-3, 3))) for _ in range(dim))
    comp = st.integers(-max_len, max_len)
    delta = list(draw(st.tuples(*[comp] * dim)))
    shape = draw(st.sampled_from(["free", "diagonal", "axis", "half"] if dim > 1 else ["free"]))
    if shape == "diagonal":
        delta[1] = -delta[0] if draw(st.booleans()) else delta[0]
    elif shape == "axis":
        delta = [delta[0]] + [0] * (dim - 1)
    elif shape == "half":
        delta[1] = delta[0] // 2
    return p, tuple(clip(a + b) for a, b in zip(p, delta, strict=True))


def as_tuples(voxels: np.ndarray) -> list[Point]:
    return [tuple(v) for v in voxels.tolist()]


@given(segments(3), st.sampled_from(TIES))
@example(((0, 0, 0), (27, 11, 4)), "symmetric")  # the paper's line
@example(((0, 0, 0), (6, 3, 1)), "symmetric")  # ties in y at every odd step, midpoint tie
@example(((0, 0, 0), (-6, 3, -1)), "even")
@example(((2**31 - 1, 0, 0), (2**31 - 7, 3, 1)), "symmetric")  # last int32 value
@example(((2**31 - 3, 0, 0), (2**31 + 3, 3, 1)), "symmetric")  # crosses the int32 edge
@example(((INT64_MAX - 6, 0, 0), (INT64_MAX, -3, 1)), "ceil")
@example(((INT64_MIN, 5, 5), (INT64_MIN + 6, 2, 4)), "floor")
def test_3d_line_equals_spec(fast, segment, ties):  # noqa: F811
    p, q = segment
    assert as_tuples(fast.line(p, q, ties=ties)) == spec.line(p, q, ties=ties)


@given(segments(2), st.sampled_from(TIES))
@example(((0, 0), (6, 3)), "symmetric")
@example(((0, 0), (-4, 2)), "start")
def test_2d_line_equals_spec(fast, segment, ties):  # noqa: F811
    p, q = segment
    assert as_tuples(fast.line(p, q, ties=ties)) == spec.line(p, q, ties=ties)


@fewer_examples(0.25)
@given(st.integers(1, 4).flatmap(segments), st.sampled_from(TIES))
def test_line_equals_spec_in_every_dimension(fast, segment, ties):  # noqa: F811
    p, q = segment
    assert as_tuples(fast.line(p, q, ties=ties)) == spec.line(p, q, ties=ties)


@fewer_examples(0.1)
@given(st.integers(2, 3).flatmap(lambda d: segments(d, max_len=3000)), st.sampled_from(TIES))
def test_long_lines_equal_spec(fast, segment, ties):  # noqa: F811
    p, q = segment
    assert as_tuples(fast.line(p, q, ties=ties)) == spec.line(p, q, ties=ties)


@fewer_examples(0.25)
@given(st.integers(2, 3).flatmap(segments), st.sampled_from(TIES))
def test_every_line_is_a_nearest_voxel_line(fast, segment, ties):  # noqa: F811
    p, q = segment
    check_line(p, q, as_tuples(fast.line(p, q, ties=ties)))


@given(st.integers(2, 3).flatmap(segments))
def test_dtype_is_int32_exactly_when_every_coordinate_fits(fast, segment):  # noqa: F811
    p, q = segment
    fits = all(-(2**31) <= c < 2**31 for c in p + q)
    assert fast.line(p, q).dtype == (np.int32 if fits else np.int64)


@given(segments(3, max_len=12), st.sampled_from(TIES))
def test_indices_mark_exactly_the_voxels_of_the_line(fast, segment, ties):  # noqa: F811
    p, q = segment
    lo = [min(a, b) for a, b in zip(p, q, strict=True)]
    idx = fast.indices(p, q, ties=ties)
    assert len(idx) == 3
    grid = np.zeros([abs(b - a) + 1 for a, b in zip(p, q, strict=True)], dtype=bool)
    local = [np.array([int(c) - o for c in a.tolist()], dtype=np.int64)
             for a, o in zip(idx, lo, strict=True)]
    grid[tuple(local)] = True
    want = {tuple(c - o for c, o in zip(v, lo, strict=True)) for v in spec.line(p, q, ties=ties)}
    assert set(zip(*np.nonzero(grid), strict=True)) == want


def test_indices_follow_scikit_image_convention(fast):  # noqa: F811
    grid = np.zeros((5, 3), dtype=np.uint8)
    grid[fast.indices((0, 0), (4, 2))] = 1
    assert grid.tolist() == [[1, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 1]]


@st.composite
def batches(draw: st.DrawFn) -> tuple[list[Point], list[Point]]:
    """Batches of up to 12 segments of one dimension, some empty (``p == q``)."""
    dim = draw(st.integers(1, 4))
    pairs = draw(st.lists(segments(dim, max_len=40), max_size=12))
    pairs += [(p, p) for p, _ in draw(st.lists(segments(dim), max_size=2))]
    order = draw(st.permutations(range(len(pairs))))
    return [pairs[j][0] for j in order], [pairs[j][1] for j in order]


@fewer_examples(0.5)
@given(batches(), st.sampled_from(TIES))
def test_lines_equal_line_by_line(fast, batch, ties):  # noqa: F811
    starts, ends = batch
    if not starts:
        return  # an empty Python list has no D; empty arrays are tested below
    voxels, offsets = fast.lines(np.array(starts, dtype=object), np.array(ends, dtype=object),
                                 ties=ties)
    assert offsets.dtype == np.int64 and offsets.shape == (len(starts) + 1,)
    assert offsets[0] == 0 and offsets[-1] == len(voxels)
    for j, (p, q) in enumerate(zip(starts, ends, strict=True)):
        one = fast.line(p, q, ties=ties)
        got = voxels[offsets[j]:offsets[j + 1]]
        assert got.tolist() == one.tolist()
        assert as_tuples(got) == spec.line(p, q, ties=ties)
    fits = all(-(2**31) <= c < 2**31 for p in starts + ends for c in p)
    assert voxels.dtype == (np.int32 if fits else np.int64)


@pytest.mark.parametrize("dim", [2, 3, 4])
def test_an_empty_batch_gives_no_voxels_and_one_offset(fast, dim):  # noqa: F811
    empty = np.empty((0, dim), dtype=np.int64)
    voxels, offsets = fast.lines(empty, empty)
    assert voxels.shape == (0, dim) and offsets.tolist() == [0]


def test_a_batch_of_empty_lines_gives_their_points(fast):  # noqa: F811
    points = np.array([[1, 2, 3], [-4, 5, -6]], dtype=np.int32)
    voxels, offsets = fast.lines(points, points)
    assert voxels.tolist() == points.tolist() and offsets.tolist() == [0, 1, 2]


def test_lines_take_every_integer_dtype(fast):  # noqa: F811
    starts = [[0, 0, 0], [5, 5, 5]]
    ends = [[27, 11, 4], [0, 7, 3]]
    want = fast.lines(np.array(starts), np.array(ends))
    for dtype in (np.int8, np.int16, np.uint16, np.int32, np.uint32, np.uint64):
        got = fast.lines(np.array(starts, dtype=dtype), np.array(ends, dtype=dtype))
        assert got[0].tolist() == want[0].tolist() and got[1].tolist() == want[1].tolist()


def as_layout(points: list[Point], dtype: type, layout: str) -> np.ndarray:
    """``points`` as an ``(m, D)`` integer array, C-ordered, Fortran-ordered or a strided view."""
    array = np.array(points, dtype=dtype)
    if layout == "fortran":
        return np.asfortranarray(array)
    if layout == "strided":  # every other column of a wider array, rows reversed twice
        wide = np.zeros((len(points), 2 * array.shape[1]), dtype=dtype)[::-1]
        wide[:, ::2] = array
        return wide[:, ::2]
    return array


@fewer_examples(0.25)
@given(batches(), st.sampled_from(TIES), st.sampled_from([np.int32, np.int64]),
       st.sampled_from(["c", "fortran", "strided"]), st.sampled_from([None, "block", "voxels"]),
       st.sampled_from([np.int32, np.int64]))
def test_lines_of_integer_arrays_equal_spec(fast, batch, ties, dtype, layout, out_as,  # noqa: F811
                                            out_dtype):
    """Integer arrays in any layout, ``out=`` as a block or as voxels: the common call the
    native module takes in C (D = 2, 3 in int32) and every other batch, line by line."""
    starts, ends = batch
    fits = all(-(2**31) <= c < 2**31 for p in starts + ends for c in p)
    if not starts or (dtype is np.int32 and not fits):
        return
    s, e = as_layout(starts, dtype, layout), as_layout(ends, dtype, layout)
    dim, total = len(starts[0]), int(line_lengths(s, e).sum())
    out_dtype = out_dtype if fits else np.int64
    block = None if out_as is None else np.full((dim, total), -5, dtype=out_dtype)
    target = block.T if out_as == "voxels" else block
    voxels, offsets = fast.lines(s, e, ties=ties, out=target)
    assert voxels.shape == (total, dim) and offsets.tolist()[-1] == total
    assert voxels.dtype == (np.dtype(out_dtype) if block is not None else
                            np.int32 if fits else np.int64)
    if block is not None:
        assert np.shares_memory(voxels, block) and voxels is not target
    for j, (p, q) in enumerate(zip(starts, ends, strict=True)):
        assert as_tuples(voxels[offsets[j]:offsets[j + 1]]) == spec.line(p, q, ties=ties)


@fewer_examples(0.25)
@given(batches(), st.sampled_from(TIES), st.sampled_from([None, 1, 2, 5]),
       st.sampled_from([np.int32, np.int64]), st.booleans())
def test_lines_into_out_equal_lines(fast, batch, ties, threads, dtype, as_voxels):  # noqa: F811
    """``out=`` (a (D, total) block, or the (total, D) voxels of a call) and any ``threads``
    give the lines of a plain call, written into ``out``."""
    starts, ends = batch
    if not starts:
        return
    s, e = np.array(starts, dtype=object), np.array(ends, dtype=object)
    want, offsets = fast.lines(s, e, ties=ties)
    if want.dtype == np.int64:
        dtype = np.int64
    total = int(line_lengths(s, e).sum())
    assert total == len(want)
    block = np.full((len(starts[0]), total), -5, dtype=dtype)
    target = block.T if as_voxels else block
    got, got_offsets = fast.lines(s, e, ties=ties, out=target, threads=threads)
    assert np.shares_memory(got, block) and got.shape == want.shape
    assert np.array_equal(got, want) and np.array_equal(got_offsets, offsets)


@fewer_examples(0.25)
@given(segments(3) | segments(2) | segments(4), st.sampled_from(TIES),
       st.sampled_from([np.int32, np.int64]))
def test_line_and_indices_into_out_equal_them(fast, segment, ties, dtype):  # noqa: F811
    p, q = segment
    want = fast.line(p, q, ties=ties)
    if want.dtype == np.int64:
        dtype = np.int64
    out = np.full(want.shape, -5, dtype=dtype)
    assert fast.line(p, q, ties=ties, out=out) is out and as_tuples(out) == spec.line(
        p, q, ties=ties)
    rows = np.full(want.T.shape, -5, dtype=dtype)
    got = fast.indices(p, q, ties=ties, out=rows)
    assert all(np.shares_memory(r, rows) for r in got)
    assert np.array_equal(rows, want.T)
