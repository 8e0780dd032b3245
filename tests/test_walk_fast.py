"""``voxline.walk``, ``voxline.supercover`` and ``family=`` against the spec, on both paths.

Every test runs on the C kernel (``native``: ``fast/_walk.c``) and on the
Python twin (``pure``: ``fast/walk_pure.py``, forced by unloading the kernel
from :mod:`voxline.fast.walks`). The expected values are ``spec.walk`` /
``spec.supercover`` (by filtering, for clipping); segments too long to filter
are checked against ``spec.walk_voxel`` (random access) and
``spec.supercover.touch_interval`` (the definition, voxel by voxel).

The bases put segments on every path: small, near the int32 edge (int64
output), near the kernel's limit ``2**61`` (Python beyond it) and near the
int64 edge; the long clipped segments have differences past ``2**30`` (the
kernel's ``__int128`` errors) and past ``2**61`` (Python).
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Iterator

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from voxline.fast import walks
from voxline.fast._env import flag
from voxline.spec.supercover import touch_interval

from tests.clip_cases import boxes
from tests.conftest import THOROUGH, fewer_examples
from tests.strategies import deltas
from voxline import spec

Point = tuple[int, ...]

BASES = st.one_of(
    st.just(0),
    st.integers(-1000, 1000),
    st.sampled_from([2**31, 2**61, 2**63 - 8]).flatmap(
        lambda b: st.integers(-b - 5 if b < 2**63 - 8 else -b, -b + 5)
        | st.integers(b - 5, min(b + 5, 2**63 - 8))),
)
corners = st.sampled_from(spec.CORNERS)


@st.composite
def segments(draw: st.DrawFn, max_len: int = 12, dims: tuple[int, int] = (1, 4)
             ) -> tuple[Point, Point]:
    """``(p, q)`` of dimension 1..4 inside int64; corners are common (small deltas)."""
    dim = draw(st.integers(*dims))
    base = draw(BASES)
    p = tuple(base + draw(st.integers(-3, 3)) for _ in range(dim))
    d = draw(deltas(dim, max_len) | st.lists(st.integers(-4, 4), min_size=dim,
                                             max_size=dim).map(tuple))
    return _in_int64(p), _in_int64(tuple(a + x for a, x in zip(p, d, strict=True)))


def _in_int64(point: Point) -> Point:
    return tuple(max(-2**63, min(2**63 - 1, c)) for c in point)


@pytest.fixture(params=("pure", "native"), scope="module")
def native(request: pytest.FixtureRequest) -> Iterator[bool]:
    """Whether the C kernel runs: ``pure`` unloads it from ``voxline.fast.walks`` meanwhile."""
    kernel = walks._KERNEL
    if request.param == "native" and kernel is None:
        if flag("VOXLINE_REQUIRE_NATIVE"):
            pytest.fail("VOXLINE_REQUIRE_NATIVE=1 but voxline.fast._walk does not import")
        pytest.skip("voxline.fast._walk is not built")
    if request.param == "pure":
        walks._KERNEL = None
    try:
        yield request.param == "native"
    finally:
        walks._KERNEL = kernel


def as_lists(block: np.ndarray) -> list[Point]:
    return [tuple(v) for v in np.asarray(block).tolist()]


@fewer_examples(0.25)
@given(st.data(), segments(), corners, st.booleans(), st.booleans())
@example(None, ((0, 0, 0), (1, 1, 1)), "symmetric", False, True)
@example(None, ((0, 0, 0), (2, 2, 2)), "zyx", False, True)
def test_walk_is_the_spec_walk(native, data, seg, policy, clipped, endpoint):
    p, q = seg
    box = data.draw(boxes(p, q)) if clipped and data is not None else None
    want = spec.walk(p, q, corners=policy, box=box, endpoint=endpoint)
    got = walks.walk(p, q, corners=policy, box=box, endpoint=endpoint)
    assert as_lists(got) == want
    assert got.shape == (len(want), len(p))
    wide = any(not -2**31 <= c < 2**31 for c in (*p, *q))
    assert got.dtype == (np.int64 if wide else np.int32)


@fewer_examples(0.25)
@given(st.data(), segments(), st.booleans(), st.booleans())
@example(None, ((0, 0, 0), (1, 1, 1)), False, True)
@example(None, ((0, 0), (2, -2)), False, False)
def test_supercover_is_the_spec_supercover(native, data, seg, clipped, endpoint):
    p, q = seg
    box = data.draw(boxes(p, q)) if clipped and data is not None else None
    want = spec.supercover(p, q, box=box, endpoint=endpoint)
    got = walks.supercover(p, q, box=box, endpoint=endpoint)
    assert as_lists(got) == want
    assert got.shape == (len(want), len(p))


def _cube(dim: int, r: int) -> list[Point]:
    return list(itertools.product(range(-r, r + 1), repeat=dim))


@functools.cache
def _spec_walk(p: Point, q: Point, policy: str) -> list[Point]:
    """``spec.walk``, computed once for both paths of the exhaustive test."""
    return spec.walk(p, q, corners=policy)


@functools.cache
def _spec_supercover(p: Point, q: Point) -> list[Point]:
    return spec.supercover(p, q)


@pytest.mark.parametrize("dim", [2, 3])
def test_every_segment_of_a_small_cube(native, dim):
    """Every pair of points of [-r, r]^D (r = 2 in 2D, 1 in 3D; 3 and 2 when thorough),
    every corner policy, unclipped and in the box [-1, 1)^D. The Python path (slower per
    call) takes the segments from two starts, 0 and (1, -1, ...), to every point: both
    it and the definition depend on q - p only, up to the box (spec tests translation)."""
    r = (3 if dim == 2 else 2) if THOROUGH else (2 if dim == 2 else 1)
    box = ((-1,) * dim, (1,) * dim)
    starts = _cube(dim, r) if native or THOROUGH else [(0,) * dim, (1, -1, 0)[:dim]]
    for p, q in itertools.product(starts, _cube(dim, r)):
        for policy in spec.CORNERS:
            want = _spec_walk(p, q, policy)
            assert as_lists(walks.walk(p, q, corners=policy)) == want, (p, q, policy)
            clipped = [v for v in want if all(-1 <= c < 1 for c in v)]
            assert as_lists(walks.walk(p, q, corners=policy, box=box)) == clipped
        want = _spec_supercover(p, q)
        assert as_lists(walks.supercover(p, q)) == want, (p, q)
        clipped = [v for v in want if all(-1 <= c < 1 for c in v)]
        assert as_lists(walks.supercover(p, q, box=box)) == clipped


@functools.cache
def _kept_by_bisection(p: Point, q: Point, policy: str, box: tuple[Point, Point]) -> range:
    """The walk's indices inside ``box``, by ``spec.walk_voxel`` alone: each coordinate is
    monotone along the walk (one face move toward q at a time), so the voxels in the box
    are an interval, found by bisection on every face."""
    n = sum(abs(b - a) for a, b in zip(p, q, strict=True))

    def first(holds) -> int:  # the first index in 0..n+1 where a monotone predicate holds
        lo, hi = 0, n + 1
        while lo < hi:
            mid = (lo + hi) // 2
            if holds(spec.walk_voxel(p, q, mid, corners=policy)):
                hi = mid
            else:
                lo = mid + 1
        return lo

    start, stop = 0, n + 1
    for k, (a, b) in enumerate(zip(p, q, strict=True)):
        lo, hi = box[0][k], box[1][k]
        if a == b:
            start, stop = (start, stop) if lo <= a < hi else (0, 0)
        elif b > a:
            start = max(start, first(lambda v, k=k, lo=lo: v[k] >= lo))
            stop = min(stop, first(lambda v, k=k, hi=hi: v[k] >= hi))
        else:
            start = max(start, first(lambda v, k=k, hi=hi: v[k] < hi))
            stop = min(stop, first(lambda v, k=k, lo=lo: v[k] < lo))
    return range(start, max(start, stop))


LONG = st.sampled_from([2**30 + 1, 2**31 + 3, 2**40 + 7, 2**61 - 3, 2**62 + 5])


@st.composite
def long_segments(draw: st.DrawFn) -> tuple[Point, Point, tuple[Point, Point]]:
    """A segment of 2 or 3 axes with differences up to past 2**62 (within int64), and a
    box of side 1..4 around one of its points."""
    dim = draw(st.integers(2, 3))
    p = tuple(draw(st.integers(-2**62, 2**62)) // 2 for _ in range(dim))
    d = tuple(draw(LONG | st.integers(-40, 40)) * draw(st.sampled_from([1, -1]))
              for _ in range(dim))
    q = tuple(max(-2**63, min(2**63 - 1, a + x)) for a, x in zip(p, d, strict=True))
    t = draw(st.fractions(0, 1, max_denominator=7))
    centre = tuple(round(a + t * (b - a)) for a, b in zip(p, q, strict=True))
    lo = tuple(c - draw(st.integers(0, 2)) for c in centre)
    hi = tuple(c + draw(st.integers(1, 2)) for c in centre)
    return p, q, (lo, hi)


@fewer_examples(0.05)
@given(long_segments(), corners)
@example(((0, 0, 0), (2**30 + 1, 2**61 - 3, 2**61 - 3), ((0, 0, 0), (1, 1, 1))), "symmetric")
@example(((-2**63 + 5, 0), (2**63 - 7, 3), ((-2, -5), (3, 5))), "xyz")  # counts past int64
def test_long_clipped_walk_is_the_spec_range(native, seg, policy):
    p, q, box = seg
    kept = _kept_by_bisection(p, q, policy, box)
    assert len(kept) <= 4 * 3
    got = walks.walk(p, q, corners=policy, box=box)
    assert as_lists(got) == [spec.walk_voxel(p, q, i, corners=policy) for i in kept]


@fewer_examples(0.05)
@given(long_segments())
@example(((-2**63 + 5, 0), (2**63 - 7, 3), ((-2, -5), (3, 5))))
def test_long_clipped_supercover_is_the_definition(native, seg):
    p, q, (lo, hi) = seg
    touched = []
    for v in itertools.product(*(range(a, b) for a, b in zip(lo, hi, strict=True))):
        interval = touch_interval(p, q, v)
        if interval is not None:
            touched.append((interval, v))
    touched.sort(key=lambda item: item[1], reverse=not p <= q)
    touched.sort(key=lambda item: item[0])
    got = walks.supercover(p, q, box=(lo, hi))
    assert as_lists(got) == [v for _, v in touched]


@fewer_examples(0.1)
@given(st.lists(segments(dims=(2, 3)), min_size=0, max_size=6), corners,
       st.sampled_from(["walk", "supercover"]), st.booleans())
def test_lines_family_is_each_segment(native, segs, policy, family, endpoint):
    dim = len(segs[0][0]) if segs else 3
    segs = [(p[:dim] + (0,) * (dim - len(p)), q[:dim] + (0,) * (dim - len(q)))
            for p, q in segs]
    starts = np.array([p for p, _ in segs], dtype=np.int64).reshape(-1, dim)
    ends = np.array([q for _, q in segs], dtype=np.int64).reshape(-1, dim)
    one = spec.walk if family == "walk" else spec.supercover
    extra = {"corners": policy} if family == "walk" else {}
    want = [one(p, q, endpoint=endpoint, **extra) for p, q in segs]
    for threads in (1, 3):
        voxels, offsets = walks.lines_of(family, starts, ends, corners=policy,
                                         endpoint=endpoint, threads=threads, native=native)
        assert offsets.tolist() == [0, *itertools.accumulate(len(w) for w in want)]
        assert as_lists(voxels) == [v for w in want for v in w]


def test_family_reaches_lines_indices_polyline_rasterize():
    """The public functions route ``family=`` to the walk module (both paths of voxline.fast)."""
    from voxline.fast import native as fast_native
    from voxline.fast import pure

    import voxline

    p, q = (0, 0, 0), (3, -2, 2)
    want = spec.walk(p, q, corners="yzx")
    for module in (voxline, fast_native, pure):
        voxels, _ = module.lines([p], [q], family="walk", corners="yzx")
        assert as_lists(voxels) == want
        rows = module.indices(p, q, family="supercover")
        assert list(zip(*[r.tolist() for r in rows], strict=True)) == spec.supercover(p, q)
    points = [(0, 0), (3, 1), (3, 3), (0, 0)]
    voxels, offsets = voxline.polyline(points, family="walk", corners="yxz")
    pieces = [spec.walk(a, b, corners="yxz", endpoint=False)
              for a, b in zip(points[:-1], points[1:], strict=True)]
    assert as_lists(voxels) == [v for piece in pieces for v in piece] + [(0, 0)]
    assert offsets.tolist() == [0, *itertools.accumulate(len(w) for w in pieces)][:-1] + [
        sum(len(w) for w in pieces) + 1]


@fewer_examples(0.1)
@given(st.lists(segments(max_len=30, dims=(2, 3)), min_size=1, max_size=8),
       st.sampled_from(["walk", "supercover"]), corners, st.booleans(), st.booleans())
def test_rasterize_family_is_add_at_of_the_clipped_traversals(native, segs, family, policy,
                                                             endpoint, weighted):
    from voxline.fast import raster

    dim = len(segs[0][0])
    small = [(tuple(c % 50 - 10 for c in p[:dim]), tuple(c % 50 - 10 for c in q[:dim]))
             for p, q in segs if len(p) >= dim]
    starts = np.array([p for p, _ in small], dtype=np.int64)
    ends = np.array([q for _, q in small], dtype=np.int64)
    shape = (7, 5, 6)[:dim]
    weights = np.linspace(0.5, 2.0, len(small)) if weighted else None
    grid = np.zeros(shape, dtype=np.float64 if weighted else np.int64)
    one = spec.walk if family == "walk" else spec.supercover
    extra = {"corners": policy} if family == "walk" else {}
    for j, (p, q) in enumerate(small):
        kept = one(p, q, shape=shape, endpoint=endpoint, **extra)
        if kept:
            np.add.at(grid, tuple(np.array(kept).T), 1 if weights is None else weights[j])
    run = raster.rasterize if native else raster.pure_rasterize
    for threads in (1, 4):
        got = run(starts, ends, shape, weights=weights, endpoint=endpoint, threads=threads,
                  family=family, corners=policy)
        assert np.array_equal(got, grid)


def test_errors_name_the_argument_and_the_accepted_values(native):
    with pytest.raises(ValueError, match="corners must be one of 'symmetric', 'xyz'"):
        walks.walk((0, 0), (1, 1), corners="xy")
    with pytest.raises(ValueError, match="family must be one of 'line', 'walk', 'supercover'"):
        walks.lines_of("lines", [[0, 0]], [[1, 1]])
    with pytest.raises(TypeError, match=r"q\[0\] must be an integer, got str '1'"):
        walks.walk((0, 0), ("1", 1))
    with pytest.raises(OverflowError, match="outside the int64 range"):
        walks.supercover((0, 0), (2**63, 1))
    with pytest.raises(ValueError, match="MAX_VALUES"):
        walks.walk((0, 0, 0), (2**40, 1, 1))
    with pytest.raises(ValueError, match="give box or shape, not both"):
        walks.walk((0, 0), (1, 1), box=((0, 0), (1, 1)), shape=(1, 1))


def test_bench_family_walk_runs_its_checks(tmp_path, capsys):
    """``voxline bench --family walk`` on a tiny workload: its untimed checks (the walk
    kernel against voxline.walk, the span experiment against the walk kernel) pass and the
    record is written."""
    from voxline.cli import main

    record = tmp_path / "walk.json"
    status = main(["bench", "--family", "walk", "--x", "8", "--repeat", "1", "--min-time", "0",
                   "--rays", "200", "--grid", "16", "--sample", "3", "--quiet",
                   "--json", str(record)])
    out = capsys.readouterr().out
    assert status == 0, out
    assert "voxline.walk on a 200-line sample: yes; spans = exact walk on every line: yes" in out
    assert "segments differ from the exact walk of its policy (zyx)" in out
    assert record.exists()


def test_docstring_examples_of_the_fast_walk_run():
    import doctest

    result = doctest.testmod(walks, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 2
    assert result.failed == 0


@pytest.mark.parametrize("dtype", [np.int8, np.uint16, np.float32, np.int64])
def test_rasterize_family_adds_into_any_dtype_and_strides(native, dtype):
    """Into a strided view of every kind of grid: the spec's clipped walks and supercovers,
    added one by one (np.add.at), 1 and 3 threads."""
    from voxline.fast import raster

    run = raster.rasterize if native else raster.pure_rasterize
    rng = np.random.default_rng(7)
    starts = rng.integers(-4, 12, size=(40, 3))
    ends = starts + rng.integers(-9, 10, size=(40, 3))
    shape = (8, 5, 7)
    for family, one in (("walk", spec.walk), ("supercover", spec.supercover)):
        want = np.zeros(shape, dtype)
        for p, q in zip(starts.tolist(), ends.tolist(), strict=True):
            kept = one(p, q, shape=shape)
            if kept:
                np.add.at(want, tuple(np.array(kept).T), 1)
        for threads in (1, 3):
            backing = np.zeros((16, 5, 7), dtype)
            run(starts, ends, out=backing[::2], family=family, threads=threads)
            assert np.array_equal(backing[::2], want), (family, threads)
            assert not backing[1::2].any()


def test_out_arrays_take_the_traversal(native):
    """``out=`` of ``indices`` and ``lines`` with a traversal family: written in place, the
    same voxels; a wrong shape is refused naming it."""
    p, q = (0, 0, 0), (4, -3, 2)
    want = spec.walk(p, q, corners="xzy")
    out = np.zeros((3, len(want)), dtype=np.int64)
    rows = walks.indices_of("walk", p, q, corners="xzy", out=out, native=native)
    assert rows[0] is not None and np.shares_memory(rows[0], out)
    assert as_lists(out.T) == want
    sc = spec.supercover(p, q)
    block = np.zeros((3, len(sc)), dtype=np.int32)
    voxels, offsets = walks.lines_of("supercover", [p], [q], out=block, native=native)
    assert as_lists(block.T) == sc and np.shares_memory(voxels, block)
    with pytest.raises(ValueError, match="out must have shape"):
        walks.indices_of("walk", p, q, out=np.zeros((3, 2), np.int64), native=native)
