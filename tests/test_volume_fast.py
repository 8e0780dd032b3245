"""``voxline.first_hit / visible / project / values_along`` against ``spec.volume``, ray by ray.

Both paths run every test through one fixture: the C kernel (``_volume.read``)
and the exact Python path (the kernel switched off). The oracle is
``voxline.spec.volume`` (itself checked against the definition by filtering
in test_volume_spec.py). The adjoint test is the issue's formula with
``rasterize``; early exit is checked on the steps the kernel reports it walked.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from voxline.fast import volume as fast_volume
from voxline.spec import volume as spec_volume

import voxline
from tests.conftest import fewer_examples
from tests.fast_paths import REQUIRE_NATIVE
from tests.strategies import policies

DTYPES = ("bool", "int8", "int16", "int32", "int64", "uint8", "uint16", "uint32", "uint64",
          "float16", "float32", "float64")


def switch_paths(request):
    """The C kernel, or the exact Python path (``_KERNEL`` switched off): the body of the
    ``path`` fixtures of the volume tests."""
    if request.param == "native" and fast_volume._KERNEL is None:
        if REQUIRE_NATIVE:
            pytest.fail("VOXLINE_REQUIRE_NATIVE=1 but voxline.fast._volume is not built")
        pytest.skip("voxline.fast._volume is not built here")
    with pytest.MonkeyPatch.context() as patch:
        if request.param == "pure":
            patch.setattr(fast_volume, "_KERNEL", None)
        yield request.param


@pytest.fixture(params=("pure", "native"), scope="module")
def path(request):
    """The C kernel, or the exact Python path (``_KERNEL`` switched off)."""
    yield from switch_paths(request)


def layout(array: np.ndarray, how: str) -> np.ndarray:
    """The same values in another memory layout: C, Fortran, or a reversed strided view."""
    if how == "F":
        return np.asfortranarray(array)
    if how == "view":
        base = np.zeros(tuple(2 * s + 1 for s in array.shape), dtype=array.dtype)
        view = base[tuple(slice(2 * s - 1, None, -2) if s else slice(0, 0)
                          for s in array.shape)]
        view[...] = array
        return view
    return array


@st.composite
def scenes(draw, far: bool = False):
    """``(volume, starts, ends)``: an empty, full or random volume of any dtype and layout,
    and rays in, across, grazing, on the boundary of and outside it."""
    dim = draw(st.integers(1, 3))
    shape = tuple(draw(st.integers(0, 7)) for _ in range(dim))
    dtype = np.dtype(draw(st.sampled_from(DTYPES)))
    fill = draw(st.sampled_from(["empty", "full", "random", "random"]))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    raw = rng.integers(-3, 4, size=shape)
    if fill == "random":
        raw = np.where(rng.random(shape) < draw(st.sampled_from([0.05, 0.3, 0.8])), raw, 0)
    elif fill == "full":
        raw = np.where(raw == 0, 1, raw)
    else:
        raw = np.zeros(shape, dtype=np.int64)
    if dtype.kind == "f":  # values whose float sums round: the summation order shows
        raw = raw * draw(st.sampled_from([1, 0.1, 1 / 3, 1e-30]))
    vol = layout((raw if dtype.kind in "if" else np.abs(raw)).astype(dtype),
                 draw(st.sampled_from(["C", "F", "view"])))
    m = draw(st.integers(0, 8))
    reach = st.integers(-3, 10)
    if far:
        reach = reach | st.sampled_from([-(2**40), 2**31, 2**30, 2**30 - 1, -(2**30), 2**62])
    rays = st.lists(st.tuples(*[reach] * dim), min_size=m, max_size=m)
    return (vol, np.array(draw(rays), dtype=np.int64).reshape(m, dim),
            np.array(draw(rays), dtype=np.int64).reshape(m, dim))


def spec_hit(vol, p, q, **kwargs):
    i, v = spec_volume.first_hit(vol, p, q, **kwargs)
    return i, (v if v is not None else (-1,) * len(p))


def wrapped(value: int, dtype: np.dtype) -> int:
    """An exact integer sum as the kernel's 64-bit result holds it."""
    value %= 2**64
    return value if dtype == np.uint64 or value < 2**63 else value - 2**64


@fewer_examples(0.3)
@given(scenes(far=True), policies, st.booleans(), st.sampled_from([None, 0, 1, 2.5, -1]),
       st.sampled_from([1, 2, 5]))
@example((np.ones(1, bool), np.array([[0]]), np.array([[1]])), "symmetric", True, None, 1)
@example((np.ones((3, 3)), np.array([[-1, 1]]), np.array([[3, 1]])), "end", True, None, 1)
def test_first_hit_and_visible_are_the_spec_per_ray(path, scene, ties, endpoint, threshold,
                                                    threads):
    vol, starts, ends = scene
    index, voxel = voxline.first_hit(vol, starts, ends, ties=ties, endpoint=endpoint,
                                     threshold=threshold, threads=threads)
    seen = voxline.visible(vol, starts, ends, ties=ties, threshold=threshold,
                           include_ends=not endpoint, threads=threads)
    assert index.shape == (len(starts),) and voxel.shape == starts.shape
    for j, (p, q) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        want = spec_hit(vol, p, q, ties=ties, endpoint=endpoint, threshold=threshold)
        assert (int(index[j]), tuple(voxel[j].tolist())) == want
        assert bool(seen[j]) is spec_volume.visible(vol, p, q, ties=ties, threshold=threshold,
                                                    include_ends=not endpoint)


@fewer_examples(0.3)
@given(scenes(far=True), policies, st.booleans(), st.sampled_from([1, 3]))
def test_project_and_values_along_are_the_spec_per_ray(path, scene, ties, endpoint, threads):
    vol, starts, ends = scene
    got = voxline.project(vol, starts, ends, ties=ties, endpoint=endpoint, threads=threads)
    for j, (p, q) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        values = spec_volume.values_along(vol, p, q, ties=ties, endpoint=endpoint)
        along = voxline.values_along(vol, p, q, ties=ties, endpoint=endpoint)
        assert along.dtype == vol.dtype and along.tolist() == values
        exact = spec_volume.project(vol, p, q, ties=ties, endpoint=endpoint)
        if vol.dtype.kind == "f":
            total = 0.0  # the stated order: float64, one value at a time, along the ray
            for x in values:
                total += float(x)
            assert got.dtype == np.float64 and got[j] == total
            assert abs(Fraction(total) - exact) <= len(values) * 2**-52 * sum(
                abs(Fraction(x)) for x in values)
        else:
            assert int(got[j]) == wrapped(int(exact), got.dtype)


@st.composite
def long_lines(draw):
    """``(volume, starts, ends)``: an int16 volume of 1 to 5 axes, up to 40 voxels along
    each, its values spread over -99..99 (so a wrong voxel shows in every reading), and
    rays of up to ~100 steps inside, across and outside it: the kernel's blocks join,
    its symmetric ties turn at the middle step, clipped rays start mid-line."""
    dim = draw(st.integers(1, 5))
    shape = tuple(draw(st.integers(1, 40 if dim <= 3 else 9)) for _ in range(dim))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    vol = rng.integers(-99, 100, size=shape).astype(np.int16)
    m = draw(st.integers(1, 12))
    inside = st.tuples(*[st.integers(0, s - 1) for s in shape])
    around = st.tuples(*[st.integers(-30, s + 30) for s in shape])
    ray = inside | around
    starts = np.array(draw(st.lists(ray, min_size=m, max_size=m)), np.int64)
    ends = np.array(draw(st.lists(ray, min_size=m, max_size=m)), np.int64)
    return layout(vol, draw(st.sampled_from(["C", "F", "view"]))), starts, ends


TIE_AT_THE_MIDDLE = (np.arange(50, dtype=np.int16).reshape(5, 10), np.array([[0, 0], [1, 8]]),
                     np.array([[1, 8], [0, 0]]))


@fewer_examples(0.3)
@given(long_lines(), policies, st.booleans(), st.sampled_from([None, 90, 97, 200]))
@example(TIE_AT_THE_MIDDLE, "symmetric", True, None)
@example(TIE_AT_THE_MIDDLE, "start", True, 20)
@example(TIE_AT_THE_MIDDLE, "end", False, 10)
@example((TIE_AT_THE_MIDDLE[0], np.array([[-1, -1], [5, 9]]), np.array([[4, 9], [-1, 1]])),
         "floor", True, 30)  # rays entering at step 1
def test_long_lines_are_the_spec_in_every_policy(path, scene, ties, endpoint, threshold):
    """Every reading of the line family equals the spec on rays much longer than a block
    (a threshold of 90 or 97 leaves ~5% or ~1% of the voxels occupied)."""
    vol, starts, ends = scene
    args = {"ties": ties, "endpoint": endpoint}
    index, voxel = voxline.first_hit(vol, starts, ends, threshold=threshold, **args)
    sums = voxline.project(vol, starts, ends, **args)
    seen = voxline.visible(vol, starts, ends, ties=ties, threshold=threshold)
    for j, (p, q) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        values = spec_volume.values_along(vol, p, q, **args)
        assert voxline.values_along(vol, p, q, **args).tolist() == values
        assert (int(index[j]), tuple(voxel[j].tolist())) == spec_hit(
            vol, p, q, threshold=threshold, **args)
        assert int(sums[j]) == sum(values)
        assert bool(seen[j]) is spec_volume.visible(vol, p, q, ties=ties, threshold=threshold)


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_float_sums_are_float64_additions_in_ray_order(path, dtype):
    rng = np.random.default_rng(3)
    vol = rng.random((20, 16, 12)).astype(dtype)
    starts, ends = rng.integers(-5, 25, size=(200, 3)), rng.integers(-5, 25, size=(200, 3))
    got = voxline.project(vol, starts, ends)
    for j, (p, q) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        total = 0.0
        for x in spec_volume.values_along(vol, p, q):
            total += x  # a Python float: float64, exact from float32
        assert got[j] == total, (p, q)


def test_integer_sums_wrap_modulo_2_to_the_64(path):
    vol = np.full((1, 4), 2**62, np.int64)
    assert voxline.project(vol, [[0, 0]], [[0, 3]]).tolist() == [0]  # 4 * 2**62 = 2**64
    big = np.full((1, 3), 2**64 - 1, np.uint64)
    assert voxline.project(big, [[0, 0]], [[0, 2]]).tolist() == [2**64 - 3]


@fewer_examples(0.3)
@given(scenes(far=True), policies, st.booleans(), st.data())
def test_project_is_the_exact_adjoint_of_rasterize_for_integers(path, scene, ties, endpoint,
                                                                data):
    vol, starts, ends = scene
    g = vol.astype(np.int64) * data.draw(st.sampled_from([1, 2**61 + 3]))  # and wrapping
    w = np.array(data.draw(st.lists(st.integers(-2**40, 2**40), min_size=len(starts),
                                    max_size=len(starts))), dtype=np.int64)
    grid = voxline.rasterize(starts, ends, g.shape, ties=ties, weights=w, endpoint=endpoint)
    forward = voxline.project(g, starts, ends, ties=ties, endpoint=endpoint)
    left = (grid * g).sum(dtype=np.int64)
    assert left == (w * forward).sum(dtype=np.int64)  # bit for bit, modulo 2**64
    weighted = voxline.project(g, starts, ends, ties=ties, weights=w, endpoint=endpoint)
    assert left == weighted.sum(dtype=np.int64)


def test_project_is_the_adjoint_of_rasterize_for_floats(path):
    rng = np.random.default_rng(21)
    starts = rng.integers(-8, 40, size=(400, 3))
    ends = rng.integers(-8, 40, size=(400, 3))
    shape = (32, 24, 16)
    # dyadic values of a few bits: every partial sum is exact, so both sides are one number
    g = rng.integers(-64, 64, size=shape) / 8.0
    w = rng.integers(-64, 64, size=400) / 4.0
    grid = voxline.rasterize(starts, ends, shape, weights=w)
    assert (grid * g).sum() == (w * voxline.project(g, starts, ends)).sum()
    # any floats: both sides within the float64 error bound of the exact value
    g, w = rng.standard_normal(shape), rng.standard_normal(400)
    grid = voxline.rasterize(starts, ends, shape, weights=w)
    left = (grid * g).sum()
    right = (w * voxline.project(g, starts, ends)).sum()
    voxels, offsets = voxline.lines(starts, ends, shape=shape)
    exact = sum(Fraction(w[j]) * Fraction(g[tuple(v)]) for j in range(400)
                for v in voxels[offsets[j]:offsets[j + 1]].tolist())
    terms = sum(abs(Fraction(w[j]) * Fraction(g[tuple(v)])) for j in range(400)
                for v in voxels[offsets[j]:offsets[j + 1]].tolist())
    bound = (len(voxels) + g.size + 400) * 2**-53 * 1.01 * terms
    assert abs(Fraction(left) - exact) <= bound and abs(Fraction(right) - exact) <= bound


def test_results_do_not_depend_on_the_thread_count(path):
    rng = np.random.default_rng(8)
    starts = rng.integers(-10, 70, size=(3000, 3))
    ends = rng.integers(-10, 70, size=(3000, 3))
    vol = rng.random((64, 48, 40)) * (rng.random((64, 48, 40)) < 0.02)
    runs = [(voxline.first_hit(vol, starts, ends, threads=t),
             voxline.project(vol, starts, ends, threads=t)) for t in (1, 2, 7)]
    for (index, voxel), sums in runs[1:]:
        np.testing.assert_array_equal(index, runs[0][0][0])
        np.testing.assert_array_equal(voxel, runs[0][0][1])
        assert sums.tobytes() == runs[0][1].tobytes()


@pytest.mark.parametrize("family", ["line", "walk"])
def test_a_large_batch_walked_in_memory_order_gives_each_ray_its_own_sum(path, family):
    """``project`` walks a batch of SORT_FROM rays or more in another order
    (``memory_order``); each ray's sum is still its own, bit for bit."""
    if path == "pure":
        pytest.skip("the kernel's rays are the ones walked in memory order")
    rng = np.random.default_rng(5)
    shape = (30, 20, 25)
    vol = layout(rng.standard_normal(shape), "F")  # floats: the order of each sum shows
    m = fast_volume.SORT_FROM + 37
    starts, ends = rng.integers(-8, 38, size=(m, 3)), rng.integers(-8, 38, size=(m, 3))
    order = fast_volume.memory_order(vol, starts)
    assert order is not None and not (order == np.arange(m)).all()
    whole = voxline.project(vol, starts, ends, family=family)
    small = np.concatenate([voxline.project(vol, starts[j:j + 100], ends[j:j + 100],
                                            family=family) for j in range(0, m, 100)])
    assert whole.tobytes() == small.tobytes()
    for j in range(0, m, 97):
        total = 0.0
        for x in spec_volume.values_along(vol, starts[j].tolist(), ends[j].tolist(),
                                          family=family):
            total += x
        assert whole[j] == total


#: The kernel, taken at import (the ``path`` fixture switches ``_KERNEL`` off for a
#: module's worth of tests; under pytest-xdist other tests may run meanwhile).
NATIVE = fast_volume._KERNEL


def test_native_first_hit_stops_at_the_block_of_its_hit():
    if NATIVE is None:
        if REQUIRE_NATIVE:
            pytest.fail("VOXLINE_REQUIRE_NATIVE=1 but voxline.fast._volume is not built")
        pytest.skip("voxline.fast._volume is not built here")
    vol = np.zeros((1, 1, 1_000_000), np.uint8)
    vol[0, 0, 100] = 1
    starts, ends = [[0, 0, -5]], [[0, 0, 2_000_000]]
    index, _, walked = fast_volume.first_hits(vol, starts, ends, "symmetric", "line", None,
                                              False, False, 1, NATIVE)
    assert index.tolist() == [105]
    # the kept steps from the face up to the hit's block (blocks of 4, 8, ... 64 steps)
    assert 101 <= walked <= 101 + 64
    vol[0, 0, 100] = 0
    _, _, walked = fast_volume.first_hits(vol, starts, ends, "symmetric", "line", None,
                                          False, False, 1, NATIVE)
    assert walked == 1_000_000  # no hit: every kept step, none of the outside ones


def test_thresholds_are_compared_exactly(path):
    f32 = np.array([[np.float32(0.1), 5]], np.float32)
    assert voxline.first_hit(f32, [[0, 0]], [[0, 1]], threshold=0.1)[0].tolist() == [0]
    f64 = np.array([[float(2**53), 2**53 + 2]])
    assert voxline.first_hit(f64, [[0, 0]], [[0, 1]], threshold=2**53 + 1)[0].tolist() == [1]
    ints = np.array([[2, 3]], np.int8)
    assert voxline.first_hit(ints, [[0, 0]], [[0, 1]], threshold=2.5)[0].tolist() == [1]
    assert voxline.first_hit(ints, [[0, 0]], [[0, 1]], threshold=-1000)[0].tolist() == [0]
    assert voxline.first_hit(ints, [[0, 0]], [[0, 1]], threshold=1000)[0].tolist() == [-1]
    assert voxline.first_hit(f64, [[0, 0]], [[0, 1]], threshold=math.nan)[0].tolist() == [-1]
    nan = np.array([[math.nan]])
    assert voxline.first_hit(nan, [[0, 0]], [[0, 0]])[0].tolist() == [0]  # nonzero


class ArrayLike:
    """Only ``__array__``."""

    def __init__(self, array):
        self.array = array

    def __array__(self, dtype=None, copy=None):
        return self.array


class DLPackOnly:
    """Only ``__dlpack__`` (and its device), as a GPU-free array library would offer."""

    def __init__(self, array):
        self.array = array

    def __dlpack__(self, **kwargs):
        return self.array.__dlpack__(**kwargs)

    def __dlpack_device__(self):
        return self.array.__dlpack_device__()


@pytest.mark.parametrize("wrap", [ArrayLike, DLPackOnly, lambda a: a.tolist(),
                                  lambda a: a.astype(a.dtype.newbyteorder(">"))])
def test_array_likes_and_foreign_byte_orders_are_read(path, wrap):
    vol = np.arange(60, dtype=np.int32).reshape(3, 4, 5) % 7
    starts, ends = [[0, 0, 0], [2, 3, 4]], [[2, 3, 4], [-1, 0, 9]]
    want = voxline.project(vol, starts, ends)
    np.testing.assert_array_equal(voxline.project(wrap(vol), starts, ends), want)
    np.testing.assert_array_equal(voxline.first_hit(wrap(vol), starts, ends)[0],
                                  voxline.first_hit(vol, starts, ends)[0])


def test_int32_rays_and_the_voxel_dtype(path):
    vol = np.ones((4, 4), np.uint8)
    starts = np.array([[0, 0]], np.int32)
    _, voxel = voxline.first_hit(vol, starts, np.array([[3, 3]], np.int32))
    assert voxel.dtype == np.int32
    _, voxel = voxline.first_hit(vol, [[0, 0]], [[2**40, 2**40]])
    assert voxel.dtype == np.int64 and voxel.tolist() == [[0, 0]]


@pytest.mark.parametrize(("call", "error", "words"), [
    (lambda: voxline.first_hit(np.ones((2, 2)), [[0, 0]], [[1, 1]], family="walks"),
     ValueError, "family must be one of 'line', 'walk', 'supercover', got str 'walks'"),
    (lambda: voxline.project(np.ones((2, 2)), [[0, 0]], [[1, 1]], family=None),
     ValueError, "family must be one of 'line', 'walk', 'supercover'"),
    (lambda: voxline.values_along(np.ones((2, 2)), (0, 0), (1, 1), family="walk",
                                  corners="zz"),
     ValueError, "corners must be one of"),
    (lambda: voxline.project(np.ones((2, 2), complex), [[0, 0]], [[1, 1]]),
     TypeError, "volume must have a real numeric dtype"),
    (lambda: voxline.project(np.ones((2, 2)), [[0, 0, 0]], [[1, 1, 1]]),
     ValueError, "volume must have D = 3 axes"),
    (lambda: voxline.first_hit(np.ones((2, 2)), [[0, 0]], [[1, 1]], threshold="1"),
     TypeError, "threshold must be None or a real number"),
    (lambda: voxline.project(np.ones((2, 2)), [[0, 0]], [[1, 1]], weights=[1, 2]),
     ValueError, "weights must be a scalar or have shape (1,)"),
    (lambda: voxline.visible(np.ones((2, 2)), [[0, 0]], [[1, 1]], include_ends=1),
     TypeError, "endpoint must be True or False"),
    (lambda: voxline.first_hit(np.ones((2, 2)), [[0, 0]], [[1, 1]], threads=0),
     ValueError, "threads must be None or an integer"),
    (lambda: voxline.first_hit(np.ones((2, 2)), [[0, 0]], [[1, 1]], ties="round"),
     ValueError, "ties must be one of"),
    (lambda: voxline.project(np.ones((2, 2)), [[0.5, 0]], [[1, 1]]),
     TypeError, "starts must be an array of integers"),
])
def test_bad_arguments_are_named(path, call, error, words):
    with pytest.raises(error) as info:
        call()
    assert words in str(info.value)


def test_the_volume_kernel_under_test_is_the_expected_build(path):
    """``make test-sanitize`` names its build: the sanitized ``_volume`` must be the one loaded."""
    import os

    expected = os.environ.get("VOXLINE_EXPECT_NATIVE_FROM")
    if not expected or path == "pure":
        pytest.skip("VOXLINE_EXPECT_NATIVE_FROM is not set (only make test-sanitize sets it)")
    from voxline.fast import _volume

    assert os.path.realpath(_volume.__file__).startswith(os.path.realpath(expected) + os.sep)


def test_docstring_examples():
    import doctest

    result = doctest.testmod(fast_volume)
    assert result.attempted >= 5 and result.failed == 0
