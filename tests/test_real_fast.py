"""Real endpoints in voxline.fast (issue 20): the C kernel and the API against the spec.

The truth is ``voxline.spec.real`` (line), ``spec.real_walk`` (walk) and
``spec.real_supercover``; ``fast/_real.c`` must equal them bit for bit on every
segment of its domain, and every other segment must reach the spec's exact path.
Tests whose name holds ``native`` run under the sanitizers too (make test-sanitize).
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, example, given
from hypothesis import strategies as st
from voxline.fast import real
from voxline.spec import real as spec_real
from voxline.spec import real_supercover, real_walk

import voxline
from tests.conftest import THOROUGH, fewer_examples
from voxline import fast, spec

needs_kernel = pytest.mark.skipif(real._KERNEL is None, reason="fast._real is not built")


def _ties_and_faces(scale: int = 4, reach: int = 12) -> st.SearchStrategy[float]:
    """Coordinates on the quarter grid (faces at .5, ties in between) and their float
    neighbours one or two ulps away: the places float arithmetic rounds the wrong way."""
    grid = st.integers(-reach * scale, reach * scale).map(lambda i: i / scale)
    nudge = st.sampled_from([0, 1, 2, -1, -2])

    def nudged(pair: tuple[float, int]) -> float:
        x, steps = pair
        for _ in range(abs(steps) if x else 0):  # next to 0 are the subnormals: OUTSIDE
            x = math.nextafter(x, math.inf if steps > 0 else -math.inf)
        return x

    return st.tuples(grid, nudge).map(nudged)


coordinates = st.one_of(
    _ties_and_faces(),
    st.floats(-20, 20, allow_nan=False, allow_infinity=False),
    st.integers(-20, 20).map(float),
)


@st.composite
def float_segments(draw: st.DrawFn, dim: int | None = None) -> tuple[list[float], list[float]]:
    d = dim or draw(st.sampled_from([2, 3]))
    p = draw(st.lists(coordinates, min_size=d, max_size=d))
    if draw(st.booleans()):  # a short segment from p: ties and faces near both ends
        q = [c + draw(_ties_and_faces(reach=3)) for c in p]
    else:
        q = draw(st.lists(coordinates, min_size=d, max_size=d))
    return p, q


def _in_kernel(p: list[float], q: list[float]) -> bool:
    inside = real.domain(np.array([p]), np.array([q]))[3]
    return bool(inside[0])


def _rows(array: np.ndarray) -> list[tuple[int, ...]]:
    return [tuple(v) for v in array.tolist()]


@needs_kernel
@fewer_examples(0.5)
@given(float_segments(), st.sampled_from(spec.TIES))
@example(([0.0, 0.5], [3.0, 3.5]), "symmetric")  # an axis as steep as the driving axis
@example(([0.5, 0.25], [3.75, 2.0]), "symmetric")  # p on a face
@example(([0.7, 0.4], [5.7, 5.4]), "even")
@example(([0.25, 0.5], [-0.25, 0.5]), "symmetric")  # a still axis on a face, tie at t = 1/2
@example(([0.5, 0.5, 0.5], [0.5, 0.5, 0.5]), "floor")  # one point on a vertex
def test_native_line_is_the_spec(segment, ties):
    p, q = segment
    assume(_in_kernel(p, q))  # a float in (0, 0.5) needs F > 53: the test below takes those
    assert _rows(voxline.line(p, q, ties=ties)) == spec_real.line(p, q, ties=ties)


@needs_kernel
@fewer_examples(0.5)
@given(float_segments(), st.sampled_from(spec.CORNERS))
@example(([0.5, 0.5], [-1.0, 2.0]), "symmetric")  # p on an edge
@example(([0.0, 0.0], [2.5, 1.0]), "xyz")  # q on a face, arriving from below
@example(([0.5, 0.5, 0.5], [2.5, 2.5, 2.5]), "symmetric")  # vertices all along
def test_native_walk_is_the_spec(segment, corners):
    p, q = segment
    assume(_in_kernel(p, q))
    assert _rows(voxline.walk(p, q, corners=corners)) == real_walk.walk(p, q, corners=corners)


def _random_rays(rng: np.random.Generator, m: int, dim: int) -> tuple[np.ndarray, np.ndarray]:
    return rng.uniform(0.5, 60, (m, dim)), rng.uniform(0.5, 60, (m, dim))


@needs_kernel
@pytest.mark.parametrize("dim", [2, 3])
def test_native_batch_of_random_float64_rays_is_the_spec(dim):
    rng = np.random.default_rng(20 + dim)
    starts, ends = _random_rays(rng, 300, dim)
    assert real.domain(starts, ends)[3].all()
    for family, policy in (("line", "symmetric"), ("walk", "symmetric"), ("line", "even"),
                           ("walk", "zyx")):
        kw = {"ties": policy} if family == "line" else {"corners": policy}
        voxels, offsets = voxline.lines(starts, ends, family=family, **kw)
        make = spec_real.line if family == "line" else real_walk.walk
        for j in range(0, len(starts), 7):
            got = _rows(voxels[offsets[j]:offsets[j + 1]])
            assert got == make(starts[j].tolist(), ends[j].tolist(), **kw), (family, j)


#: Rows the kernel does not take, beside rows it does: a subnormal next to a large
#: coordinate (no shift fits), beyond 2**62 / 2**F, a coordinate of 2**61.
OUTSIDE = [
    ([5e-324, 1.0], [3.0, 2.0]),
    ([2.0**-60, 3.0], [100.0, 2.5]),
    ([2.0**61, 0.0], [2.0**61 + 64, 3.0]),
]


@needs_kernel
@pytest.mark.parametrize("family", ["line", "walk"])
def test_native_mixed_batch_in_and_out_of_the_domain_is_the_spec(family):
    inside = [([0.25, 0.5], [7.75, 3.5]), ([1.5, -2.5], [-3.0, 4.0])]
    rows = [inside[0], OUTSIDE[0], inside[1], *OUTSIDE[1:], inside[0]]
    starts = np.array([r[0] for r in rows])
    ends = np.array([r[1] for r in rows])
    assert real.domain(starts, ends)[3].tolist() == [True, False, True, False, False, True]
    voxels, offsets = voxline.lines(starts, ends, family=family)
    make = spec_real.line if family == "line" else real_walk.walk
    for j, (p, q) in enumerate(rows):
        assert _rows(voxels[offsets[j]:offsets[j + 1]]) == make(p, q), j


@needs_kernel
def test_native_kernel_refuses_rows_outside_its_domain():
    P = np.array([[0, 0], [2**62, 0], [4, 4]], dtype=np.int64)
    Q = np.array([[8, 8], [0, 0], [8, 8]], dtype=np.int64)
    F = np.array([1, 1, 62], dtype=np.int64)
    lengths = np.zeros(3, dtype=np.int64)
    real._KERNEL.lengths(0, P, Q, F, 3, 2, 0, lengths)
    assert lengths.tolist() == [len(spec_real.line((0, 0), (4, 4))), -1, -1]


def test_exact_fractions_and_any_dimension_are_the_spec():
    p, q = (Fraction(1, 3), 0, Fraction(5, 2), 1), (Fraction(22, 7), 2, -1, Fraction(1, 2))
    assert _rows(voxline.line(p, q, ties="end")) == spec_real.line(p, q, ties="end")
    assert _rows(voxline.walk(p[:3], q[:3])) == real_walk.walk(p[:3], q[:3])
    assert _rows(voxline.walk([0.25], [9.5])) == real_walk.walk([0.25], [9.5])


def test_supercover_is_the_spec():
    for p, q in (([0.5, 0.25], [3.75, 2.0]), ([0.5, 0.0], [0.5, 3.0]),
                 ([0.2, 0.5, 0.5], [2.5, 2.5, 1.0])):
        assert _rows(voxline.supercover(p, q)) == real_supercover.supercover(p, q)
        assert (_rows(voxline.supercover(p, q, endpoint=False))
                == real_supercover.supercover(p, q, endpoint=False))


# ---- the supercover in C ----

@needs_kernel
@fewer_examples(0.5)
@given(float_segments(), st.booleans())
@example(([0.5, 0.5], [2.5, -1.5]), True)  # vertices all along, p and q on vertices
@example(([0.5, 0.5, 0.5], [0.5, 0.5, 0.5]), False)  # one point on a vertex: 8 cubes, all dropped
@example(([0.25, 0.5], [3.75, 0.5]), True)  # a still axis on a face: two rows
@example(([3.0, 1.5, 0.5], [-1.0, 2.5, 0.5]), False)  # edges and a still face, backwards
def test_native_supercover_is_the_spec(segment, endpoint):
    p, q = segment
    assume(_in_kernel(p, q))
    got = _rows(voxline.supercover(p, q, endpoint=endpoint))
    assert got == real_supercover.supercover(p, q, endpoint=endpoint)


#: Every segment between points of a small dyadic grid, per dimension: faces (x.5),
#: centres and quarter points, so every event kind (p, q or a crossing on a face, edge or
#: vertex; still axes on a face) occurs, forwards and backwards.
SMALL_GRIDS = {2: [-1.0, -0.5, 0.0, 0.25, 0.5, 1.5] + ([-0.25, 0.75, 1.0] if THOROUGH else []),
               3: [-0.5, 0.0, 0.5, 1.25] if THOROUGH else [0.0, 0.5, 1.25]}


@needs_kernel
@pytest.mark.parametrize("dim", [2, 3])
def test_native_supercover_of_every_small_dyadic_segment_is_the_spec(dim):
    points = list(itertools.product(SMALL_GRIDS[dim], repeat=dim))
    segments = [(p, q) for p in points for q in points]
    starts = np.array([p for p, _ in segments])
    ends = np.array([q for _, q in segments])
    assert real.domain(starts, ends)[3].all()
    for endpoint in (True, False):
        voxels, offsets = voxline.lines(starts, ends, family="supercover", endpoint=endpoint)
        for j, (p, q) in enumerate(segments):
            got = _rows(voxels[offsets[j]:offsets[j + 1]])
            assert got == real_supercover.supercover(p, q, endpoint=endpoint), (p, q, endpoint)


@needs_kernel
def test_native_fill_refuses_offsets_that_do_not_fit_the_rows():
    P, Q = np.array([[1, 1]], dtype=np.int64), np.array([[5, -3]], dtype=np.int64)
    F = np.array([1], dtype=np.int64)  # (0.5, 0.5) -> (2.5, -1.5): 7 voxels
    lengths = np.zeros(1, dtype=np.int64)
    real._KERNEL.lengths(2, P, Q, F, 1, 2, 0, lengths)
    assert lengths.tolist() == [len(real_supercover.supercover((0.5, 0.5), (2.5, -1.5)))]
    for family in (0, 1, 2):
        rows = np.full((2, 4), -7, dtype=np.int64)  # room for 4 voxels, offsets say 4
        with pytest.raises(ValueError, match="offsets do not match"):
            real._KERNEL.fill(family, P, Q, F, 1, 2, 0, np.array([0, 4]), rows)
        if family == 2:  # the supercover wrote its first 4 voxels and stopped there
            assert rows.T.tolist() == [list(v) for v in real_supercover.supercover(
                (0.5, 0.5), (2.5, -1.5))[:4]]


# ---- threads ----

@needs_kernel
@pytest.mark.parametrize("family", ["line", "walk", "supercover"])
def test_native_threads_share_the_rows_and_give_the_same_voxels(family):
    rng = np.random.default_rng(4)
    starts, ends = rng.uniform(0.5, 12, (200, 3)), rng.uniform(0.5, 12, (200, 3))
    starts[[5, 77, 150]] = OUTSIDE[1][0] + [0.0]  # rows for the exact path in between
    one = voxline.lines(starts, ends, family=family, threads=1)
    for threads in (2, 3, 64, None):
        many = voxline.lines(starts, ends, family=family, threads=threads)
        assert np.array_equal(one[0], many[0]) and np.array_equal(one[1], many[1])
    make = {"line": spec_real.line, "walk": real_walk.walk,
            "supercover": real_supercover.supercover}[family]
    for j in (0, 1, 99, 199):
        assert _rows(one[0][one[1][j]:one[1][j + 1]]) == make(starts[j].tolist(),
                                                               ends[j].tolist())
    grid = voxline.rasterize(starts, ends, (8, 8, 8), family=family, threads=4)
    assert grid.sum() == len(voxline.lines(starts, ends, family=family, shape=(8, 8, 8))[0])


@pytest.mark.parametrize("p, q", [((0, 0, 0), (27, 11, 4)), ((3, -2), (-5, 7))])
def test_integer_valued_floats_give_the_integer_result(p, q):
    floats = [float(c) for c in p], [float(c) for c in q]
    for ties in spec.TIES:
        assert voxline.line(*floats, ties=ties).tolist() == voxline.line(p, q, ties=ties).tolist()
    for corners in spec.CORNERS:
        assert (voxline.walk(*floats, corners=corners).tolist()
                == voxline.walk(p, q, corners=corners).tolist())


def test_integer_calls_keep_their_path_and_dtype():
    assert voxline.line((0, 0), (3, 1)).dtype == np.int32
    assert voxline.line((0.0, 0.0), (3.0, 1.0)).dtype == np.int64


CLIPS = [{"shape": (4, 3)}, {"box": ((1, 0), (3, 2))}, {"endpoint": False},
         {"shape": (4, 3), "endpoint": False}]


@pytest.mark.parametrize("clip", CLIPS)
def test_clipping_and_endpoint_filter_the_spec(clip):
    p, q = [0.5, 0.25], [5.75, 2.5]
    assert _rows(voxline.line(p, q, **clip)) == spec_real.line(p, q, **clip)
    assert _rows(voxline.walk(p, q, **clip)) == real_walk.walk(p, q, **clip)
    assert _rows(voxline.supercover(p, q, **clip)) == real_supercover.supercover(p, q, **clip)
    starts, ends = np.array([p, [4.0, 0.5]]), np.array([q, [0.25, 2.75]])
    voxels, offsets = voxline.lines(starts, ends, family="walk", **clip)
    assert _rows(voxels[offsets[1]:]) == real_walk.walk([4.0, 0.5], [0.25, 2.75], **clip)
    ind = voxline.indices(p, q, family="walk", corners="yxz", **clip)
    assert list(zip(*(a.tolist() for a in ind), strict=True)) == real_walk.walk(
        p, q, corners="yxz", **clip)


def test_rasterize_adds_the_clipped_voxels():
    starts = np.array([[0.5, 0.25], [3.9, -1.2], [-2.0, 1.5]])
    ends = np.array([[3.75, 2.0], [0.1, 3.3], [5.0, 1.6]])
    for family in ("line", "walk", "supercover"):
        grid = voxline.rasterize(starts, ends, (4, 4), family=family, weights=[1.0, 2.0, 4.0])
        expected = np.zeros((4, 4))
        make = {"line": spec_real.line, "walk": real_walk.walk,
                "supercover": real_supercover.supercover}[family]
        for (p, q), w in zip(zip(starts.tolist(), ends.tolist(), strict=True), [1.0, 2.0, 4.0],
                             strict=True):
            for v in make(p, q, shape=(4, 4)):
                expected[v] += w
        assert grid.tolist() == expected.tolist(), family


@pytest.mark.parametrize("bad, error, message", [
    ((0.0, math.nan), ValueError, r"q\[1\] must be finite, got float nan"),
    ((math.inf, 0.0), ValueError, r"q\[0\] must be finite, got float inf"),
    ((0.5, "a"), TypeError, r"q\[1\] must be a real number"),
    ((0.5, 1.0, 2.0), ValueError, "same dimension"),
])
def test_bad_real_points_are_named(bad, error, message):
    with pytest.raises(error, match=message):
        voxline.line((0.5, 0.5), bad)
    with pytest.raises(error, match=message):
        voxline.walk((0.5, 0.5), bad)


def test_bad_real_batches_are_named():
    good = np.zeros((2, 3))
    with pytest.raises(ValueError, match=r"ends\[1\]\[2\] must be finite, got float nan"):
        voxline.lines(good, np.array([[1.0, 2, 3], [1, 2, np.nan]]))
    with pytest.raises(ValueError, match=r"starts\[0\]\[0\] must be finite, got float -inf"):
        voxline.lines(np.array([[-np.inf, 0, 0]]), np.ones((1, 3)))
    with pytest.raises(ValueError, match=r"starts must have shape \(m, D\)"):
        voxline.lines(np.zeros(3), np.ones(3) + 0.5)
    with pytest.raises(ValueError, match="same shape"):
        voxline.lines(good + 0.5, np.zeros((2, 2)))
    with pytest.raises(ValueError, match="ties must be one of"):
        voxline.lines(good + 0.5, good, ties="round")
    with pytest.raises(ValueError, match="family must be one of"):
        voxline.lines(good + 0.5, good, family="spiral")


def test_float32_is_read_exactly():
    p = np.array([0.1, 0.7], dtype=np.float32)
    q = np.array([5.3, 2.5], dtype=np.float32)
    exact_p, exact_q = [Fraction(float(c)) for c in p], [Fraction(float(c)) for c in q]
    assert _rows(voxline.line(p, q)) == spec_real.line(exact_p, exact_q)
    voxels, _ = voxline.lines(p[None, :], q[None, :], family="walk")
    assert _rows(voxels) == real_walk.walk(exact_p, exact_q)


# ---- voxline.ray ----

@fewer_examples(0.15)
@given(st.lists(coordinates, min_size=3, max_size=3),
       st.lists(st.floats(-3, 3, allow_nan=False), min_size=3, max_size=3),
       st.floats(0, 8, allow_nan=False), st.sampled_from(spec.CORNERS))
def test_ray_is_the_walk_of_its_segment(origin, direction, t_max, corners):
    end = [Fraction(o) + Fraction(t_max) * Fraction(d)
           for o, d in zip(origin, direction, strict=True)]
    expected = real_walk.walk(origin, end, corners=corners, shape=(6, 5, 4))
    got = voxline.ray(origin, direction, t_max=t_max, shape=(6, 5, 4), corners=corners)
    assert _rows(got) == expected


@fewer_examples(0.15)
@given(st.lists(_ties_and_faces(reach=8), min_size=2, max_size=2),
       st.lists(_ties_and_faces(reach=2), min_size=2, max_size=2))
@example([0.25, 2.5], [1.0, 1.0])  # leaves through the grid's corner (5.5, 5.5)... at y
@example([4.5, 4.5], [1.0, 1.0])  # leaves through the vertex (5.5, 5.5) at once
@example([0.0, 0.0], [0.25, 0.25])  # vertices in the second half of the walk to T = 32
def test_ray_to_the_grid_edge_is_every_longer_walk_clipped(origin, direction):
    shape = (6, 6)  # the exit time is below 14 / 0.24: T = 128 and 1000 are past twice it
    got = _rows(voxline.ray(origin, direction, shape=shape))
    for t in (128, 1000):
        far = [Fraction(o) + t * Fraction(d) for o, d in zip(origin, direction, strict=True)]
        assert got == real_walk.walk(origin, far, shape=shape), t


def test_ray_without_a_grid_needs_t_max():
    with pytest.raises(ValueError, match="give shape"):
        voxline.ray((0.5, 0.5), (1.0, 0.0))
    with pytest.raises(ValueError, match="t_max must be None or >= 0"):
        voxline.ray((0.5, 0.5), (1.0, 0.0), t_max=-1.0)
    with pytest.raises(ValueError, match=r"direction\[1\] must be finite"):
        voxline.ray((0.5, 0.5), (1.0, math.nan), shape=(3, 3))
    assert voxline.ray((1.0, 1.0), (0.0, 0.0), shape=(3, 3)).tolist() == [[1, 1]]
    assert voxline.ray((1.0, 1.0), (-1.0, 0.0), shape=(3, 3)).tolist() == [[1, 1], [0, 1]]
    assert voxline.ray((-1.0, 1.0), (-1.0, 0.0), shape=(3, 3)).shape == (0, 2)


def test_build_info_says_where_the_real_kernel_applies():
    info = fast.build_info()["real"]
    assert info["native"] is (real._KERNEL is not None)
    assert "2**62" in info["domain"] and "2**-F" in info["domain"]


# ---- the benchmark's float baselines and command ----

@needs_kernel
def test_native_float_walk_misorders_the_readme_figures_vertex():
    s, e = np.array([[0.0, 0.0]]), np.array([[5.25, 3.75]])
    length = np.empty(1, dtype=np.int64)
    real._KERNEL.float_lines(1, s, e, 1, 2, None, length)
    rows = np.empty((2, int(length[0])), dtype=np.int64)
    real._KERNEL.float_lines(1, s, e, 1, 2, np.array([0, length[0]], dtype=np.int64), rows)
    floats = _rows(rows.T)
    exact = real_walk.walk((0, 0), (5.25, 3.75), corners="zyx")
    assert [v for v in floats if v not in exact] == [(4, 2)]
    assert _rows(voxline.walk((0.0, 0.0), (5.25, 3.75))) == exact  # symmetric: y first too


@needs_kernel
def test_bench_endpoints_float64_runs_and_counts_wrong_rays(capsys):
    from voxline.cli import main

    assert main(["bench", "--endpoints", "float64", "--lines", "300", "--repeat", "1",
                 "--min-time", "0", "--sample", "20", "--grid", "32", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "exact kernel == spec.real on 20 sampled rays: True" in out
    assert out.count("float DDA line (C)") == 2 and "wrong rays:" in out


def test_without_the_kernel_every_call_is_the_spec(monkeypatch):
    monkeypatch.setattr(real, "_KERNEL", None)
    p, q = [0.5, 0.25, 1.0], [3.75, 2.0, -2.5]
    assert _rows(voxline.line(p, q, ties="start")) == spec_real.line(p, q, ties="start")
    voxels, offsets = voxline.lines(np.array([p]), np.array([q]), family="walk", corners="yxz")
    assert _rows(voxels) == real_walk.walk(p, q, corners="yxz")


# ---- line_lengths and polyline ----

@pytest.mark.parametrize("ties", spec.TIES)
def test_line_lengths_of_real_endpoints_are_the_lines_voxel_counts(ties):
    rng = np.random.default_rng(7)
    starts, ends = rng.uniform(-3, 9, (40, 2)), rng.uniform(-3, 9, (40, 2))
    starts[:3], ends[:3] = [[0, 0], [0, 1], [0.5, 0.5]], [[0.75, 1.5], [1.5, 0.25], [0.5, 0.5]]
    starts[20], ends[20] = OUTSIDE[0]
    lengths = voxline.line_lengths(starts, ends, ties=ties)
    assert lengths.dtype == np.int64
    assert lengths.tolist() == [len(spec_real.line(p, q, ties=ties))
                                for p, q in zip(starts.tolist(), ends.tolist(), strict=True)]
    assert lengths.tolist() == np.diff(voxline.lines(starts, ends, ties=ties)[1]).tolist()


def test_line_lengths_count_the_voxels_a_tie_merges():
    p, q = [[0.0, 0.0]], [[0.75, 1.5]]  # the tie at y = 1/2 merges (0, 0) and its neighbour
    assert [voxline.line_lengths(p, q, ties=t)[0] for t in ("symmetric", "start")] == [2, 3]
    assert voxline.line_lengths([[Fraction(1, 3), 0]], [[2, 1]]).tolist() == [
        len(spec_real.line((Fraction(1, 3), 0), (2, 1)))]
    with pytest.raises(ValueError, match="ties must be one of"):
        voxline.line_lengths(p, q, ties="round")


def _spec_polyline(points, closed, family, policy):
    """spec.polyline's rule on the real definitions: every segment half-open, the last
    of an open polyline (or of one whose points are all the same) whole."""
    from voxline.spec.polyline import segments

    make = {"line": lambda p, q, e: spec_real.line(p, q, ties=policy, endpoint=e),
            "walk": lambda p, q, e: real_walk.walk(p, q, corners=policy, endpoint=e),
            "supercover": lambda p, q, e: real_supercover.supercover(p, q, endpoint=e)}[family]
    pieces = segments([tuple(v) for v in points], closed)
    one_point = all(tuple(v) == tuple(points[0]) for v in points)
    voxels, offsets = [], [0]
    for j, (a, b) in enumerate(pieces):
        voxels += make(a, b, j == len(pieces) - 1 and (not closed or one_point))
        offsets.append(len(voxels))
    return voxels, offsets


@fewer_examples(0.3)
@given(st.lists(st.lists(_ties_and_faces(reach=4), min_size=2, max_size=2), min_size=1,
                max_size=4),
       st.booleans(), st.sampled_from(["line", "walk", "supercover"]))
@example([[0.5, 0.5], [2.5, 0.5], [0.5, 0.5]], True, "supercover")  # closed on a vertex
@example([[0.25, 0.75], [0.25, 0.75]], False, "line")  # all points the same
@example([[0.5, 0.0], [2.0, 0.5], [-1.0, 1.5]], False, "walk")
def test_polyline_of_real_points_is_the_spec_rule_on_real_segments(points, closed, family):
    policy = "symmetric" if family != "walk" else "yxz"
    kw = {"ties": policy} if family == "line" else {"corners": policy, "family": family}
    voxels, offsets = voxline.polyline(points, closed=closed, **kw)
    expected, expected_offsets = _spec_polyline(points, closed, family, policy)
    assert _rows(voxels) == expected and offsets.tolist() == expected_offsets
    table_voxels, table_offsets = voxline.polyline(np.array(points), closed=closed, **kw)
    assert np.array_equal(table_voxels, voxels) and np.array_equal(table_offsets, offsets)


def test_polyline_of_real_points_names_bad_points():
    with pytest.raises(ValueError, match=r"points\[1\] has 3 coordinates, points\[0\] has 2"):
        voxline.polyline([(0.5, 0.5), (1.0, 2.0, 3.0)])
    with pytest.raises(ValueError, match=r"points\[1\]\[0\] must be finite, got float nan"):
        voxline.polyline([(0.5, 0.5), (math.nan, 2.0)])
    with pytest.raises(ValueError, match="at least one point"):
        voxline.polyline(np.zeros((0, 2)) + 0.5)
    assert voxline.polyline([(Fraction(1, 3), 0), (2, 1)])[0].tolist() == [
        list(v) for v in spec_real.line((Fraction(1, 3), 0), (2, 1))]


# ---- clipping in the kernel ----

@st.composite
def boxes(draw: st.DrawFn, dim: int) -> tuple[tuple[int, ...], tuple[int, ...]]:
    lo = draw(st.lists(st.integers(-6, 8), min_size=dim, max_size=dim))
    return tuple(lo), tuple(a + draw(st.integers(0, 6)) for a in lo)


@needs_kernel
@fewer_examples(0.6)
@given(float_segments(), st.data(), st.booleans(),
       st.sampled_from(["line", "walk", "supercover"]))
@example(([0.5, 0.5], [6.5, 2.5]), None, False, "walk")  # vertices at the box's corners
@example(([0.0, 0.5], [8.0, 0.5]), None, True, "line")  # a still axis on a face
def test_native_clipping_is_the_spec(segment, data, endpoint, family):
    p, q = segment
    assume(_in_kernel(p, q))
    box = data.draw(boxes(len(p))) if data is not None else ((1, 0), (5, 2))
    policy = data.draw(st.sampled_from(spec.TIES if family == "line" else spec.CORNERS)) if (
        data is not None) else "symmetric"
    if family == "line":
        got, want = (voxline.line(p, q, ties=policy, box=box, endpoint=endpoint),
                     spec_real.line(p, q, ties=policy, box=box, endpoint=endpoint))
    elif family == "walk":
        got, want = (voxline.walk(p, q, corners=policy, box=box, endpoint=endpoint),
                     real_walk.walk(p, q, corners=policy, box=box, endpoint=endpoint))
    else:
        got, want = (voxline.supercover(p, q, box=box, endpoint=endpoint),
                     real_supercover.supercover(p, q, box=box, endpoint=endpoint))
    assert _rows(got) == want


#: Long segments through small boxes, and coordinates near the kernel's limits: |X| =
#: 2**61 with F = 8, and F = 61 (X = x * 2**F); a box face at the ends of int64.
LONG = [((0.5, 0.25, 0.125), (2000.5, 600.25, 10.375), ((1000, 0, 0), (1010, 10**6, 10**6))),
        ((2.0**53, 2.0**-8), (2.0**53 - 40.5, 3.5), ((2**53 - 30, 0), (2**53 - 20, 3))),
        ((2.0**-61, 0.5), (2 - 2.0**-52, -1.5), ((1, -1), (2, 0))),
        ((0.25, 1.5), (1.75, 0.125), ((1, 0), (2, 2))),
        ((-3.5, 200.5, 7.0), (3.5, -200.5, 7.25), ((-1, -3, -(2**63)), (2, 3, 2**63 - 1)))]


@needs_kernel
@pytest.mark.parametrize("p, q, box", LONG)
@pytest.mark.parametrize("endpoint", [True, False])
def test_native_clipping_of_long_and_large_segments_is_the_spec(p, q, box, endpoint):
    assert real.domain(np.array([p]), np.array([q]))[3][0]
    for ties in ("symmetric", "even") if endpoint else ("start", "floor"):
        want = spec_real.line(p, q, ties=ties, box=box, endpoint=endpoint)
        assert _rows(voxline.line(p, q, ties=ties, box=box, endpoint=endpoint)) == want
    for corners in ("symmetric", "zyx") if endpoint else ("xyz", "yxz"):
        want = real_walk.walk(p, q, corners=corners, box=box, endpoint=endpoint)
        assert _rows(voxline.walk(p, q, corners=corners, box=box, endpoint=endpoint)) == want


def _split(voxels: np.ndarray, offsets: np.ndarray) -> list[list[tuple[int, ...]]]:
    return [_rows(voxels[a:b]) for a, b in zip(offsets[:-1], offsets[1:], strict=True)]


def _filtered(voxels, offsets, shape, endpoint):
    """Every row of an unclipped batch kept as the definitions keep it: its last voxel
    dropped unless ``endpoint``, then the voxels inside ``shape``."""
    return [[v for v in row[:None if endpoint else -1]
             if all(0 <= c < s for c, s in zip(v, shape, strict=True))]
            for row in _split(voxels, offsets)]


@needs_kernel
def test_native_clipped_batches_are_the_spec_row_by_row():
    rng = np.random.default_rng(11)
    starts, ends = rng.uniform(-4, 20, (150, 3)), rng.uniform(-4, 20, (150, 3))
    starts[[3, 90]] = OUTSIDE[1][0] + [0.0]
    shape = (9, 7, 12)
    for family in ("line", "walk", "supercover"):
        for endpoint in (True, False):
            voxels, offsets = voxline.lines(starts, ends, family=family, shape=shape,
                                            endpoint=endpoint, threads=3)
            make = {"line": spec_real.line, "walk": real_walk.walk,
                    "supercover": real_supercover.supercover}[family]
            for j in range(0, 150, 7):
                assert _rows(voxels[offsets[j]:offsets[j + 1]]) == make(
                    starts[j].tolist(), ends[j].tolist(), shape=shape, endpoint=endpoint)
            own_end = family == "supercover"  # drops the cubes holding q itself
            whole = voxline.lines(starts, ends, family=family, endpoint=endpoint or not own_end)
            assert _filtered(*whole, shape, endpoint or own_end) == _split(voxels, offsets)


@needs_kernel
@pytest.mark.parametrize("p, q, box", [
    ((0.0, 0.0), (4.0, 2.0), ((0, 1), (5, 3))),  # y = 1/2 on plane x = 1: a tie on lo's face
    ((4.0, 2.0), (0.0, 0.0), ((0, 1), (5, 3))),
    ((0.0, 2.0), (4.0, 0.0), ((0, 0), (5, 1))),  # the tie y = 3/2 on hi's face
    ((0.25, 0.25), (0.375, 0.125), ((0, 0), (1, 1))),  # one voxel: no step
    ((5.25, 0.5), (6.75, 4.75), ((4, 0), (8, 1))),  # the box only touched at p, on a face
    ((4.25, -1.5, 5.25), (6.0, 2.0, 4.75), ((3, -2, 3), (5, -1, 8))),  # ... at an edge
])
def test_native_clipping_on_the_box_faces_is_the_spec(p, q, box):
    for ties in spec.TIES:
        for endpoint in (True, False):
            want = spec_real.line(p, q, ties=ties, box=box, endpoint=endpoint)
            assert _rows(voxline.line(p, q, ties=ties, box=box, endpoint=endpoint)) == want
    for endpoint in (True, False):
        want = real_walk.walk(p, q, box=box, endpoint=endpoint)
        assert _rows(voxline.walk(p, q, box=box, endpoint=endpoint)) == want
        want = real_supercover.supercover(p, q, box=box, endpoint=endpoint)
        assert _rows(voxline.supercover(p, q, box=box, endpoint=endpoint)) == want


@pytest.mark.parametrize("family", ["line", "walk", "supercover"])
def test_voxels_past_int64_are_an_error_naming_the_coordinate(family):
    """Endpoints whose voxels do not fit int64 raise OverflowError naming the endpoint
    coordinate and the definition that takes any size, not NumPy's bare conversion error."""
    draw = getattr(voxline, family)
    with pytest.raises(OverflowError, match=r"^p\[0\] = 1e\+300: .*int64.*voxline\.spec\.real"):
        draw((1e300, 0.5, 0.0), (1e300, 3.0, 0.0))
    with pytest.raises(OverflowError, match=r"^p\[1\] = -7\.378697629483821e\+19: "):
        draw((0.5, -2.0**66), (2.5, -2.0**66))
