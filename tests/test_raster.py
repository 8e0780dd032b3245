"""``rasterize`` is ``np.add.at`` over the clipped lines, bit for bit: C and Python paths.

The oracle is the issue's definition: ``lines(..., shape=grid.shape)`` then
``np.add.at`` with each ray's weight repeated over its voxels (``lines`` is
itself tested against the spec in test_clip_fast.py); one test also builds
the grid from ``spec.line`` directly.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from voxline.fast import lines
from voxline.fast import raster as raster_module

from tests.conftest import fewer_examples
from tests.fast_paths import REQUIRE_NATIVE
from tests.strategies import policies
from voxline import spec

DTYPES = ("int8", "int16", "int32", "int64", "uint8", "uint16", "uint32", "uint64",
          "float32", "float64")


@pytest.fixture(params=("pure", "native"), scope="module")
def rasterize(request):
    """``rasterize`` on the C kernel, or the exact Python path (``pure_rasterize``)."""
    if request.param == "pure":
        return raster_module.pure_rasterize
    if raster_module._KERNEL is None:
        if REQUIRE_NATIVE:
            pytest.fail("VOXLINE_REQUIRE_NATIVE=1 but voxline.fast._raster is not built")
        pytest.skip("voxline.fast._raster is not built here")
    return raster_module.rasterize


def add_at(starts, ends, grid, ties="symmetric", weights=None, endpoint=True):
    """The definition: ``np.add.at`` over the voxels of ``lines`` clipped to the grid."""
    voxels, offsets = lines(starts, ends, ties=ties, shape=grid.shape, endpoint=endpoint)
    m = len(offsets) - 1
    w = np.ones(m, grid.dtype) if weights is None else np.broadcast_to(weights, (m,))
    np.add.at(grid, tuple(voxels.T), np.repeat(w.astype(grid.dtype), np.diff(offsets)))
    return grid


@st.composite
def rays(draw, far: bool = False):
    """``(starts, ends, shape)``: rays in, across, grazing and outside a small grid."""
    dim = draw(st.integers(1, 3))
    shape = tuple(draw(st.integers(0, 9)) for _ in range(dim))
    m = draw(st.integers(0, 12))
    reach = st.integers(-4, 13)
    if far:
        reach = reach | st.sampled_from([-(2**40), 2**31, 2**30, -(2**30), 2**62])
    coords = st.lists(st.tuples(*[reach] * dim), min_size=m, max_size=m)
    return (np.array(draw(coords), dtype=np.int64).reshape(m, dim),
            np.array(draw(coords), dtype=np.int64).reshape(m, dim), shape)


@fewer_examples(0.2)
@given(rays(), policies, st.booleans(), st.sampled_from([1, 3]))
def test_counts_are_np_add_at_over_the_clipped_lines(rasterize, case, ties, endpoint, threads):
    starts, ends, shape = case
    got = rasterize(starts, ends, shape, ties=ties, endpoint=endpoint, threads=threads)
    want = add_at(starts, ends, np.zeros(shape, np.int64), ties, None, endpoint)
    assert got.dtype == np.int64 and got.shape == shape
    np.testing.assert_array_equal(got, want)


@fewer_examples(0.25)
@given(rays(far=True), policies, st.sampled_from(DTYPES), st.sampled_from([1, 2, 4]),
       st.data())
def test_weights_into_out_of_every_dtype_bit_for_bit(rasterize, case, ties, dtype, threads,
                                                     data):
    starts, ends, shape = case
    m = len(starts)
    kind = np.dtype(dtype).kind
    values = (st.floats(-1e6, 1e6, allow_nan=False) if kind == "f"
              else st.integers(0, 300) if kind == "u" else st.integers(-300, 300))
    weights = np.array(data.draw(st.lists(values, min_size=m, max_size=m)))
    weights = weights.astype(dtype) if m else np.zeros(0, dtype)
    start = np.arange(np.prod(shape), dtype=np.int64).reshape(shape).astype(dtype)
    out = start.copy()
    got = rasterize(starts, ends, ties=ties, weights=weights, out=out, threads=threads)
    assert got is out
    want = add_at(starts, ends, start.copy(), ties, weights)
    assert got.tobytes() == want.tobytes()  # same bits: the same additions in the same order


def test_native_grid_is_the_spec_lines_counted():
    rng = np.random.default_rng(13)
    starts = rng.integers(-6, 18, size=(40, 3))
    ends = rng.integers(-6, 18, size=(40, 3))
    for ties in spec.TIES:
        want = np.zeros((12, 10, 8), np.int64)
        for p, q in zip(starts.tolist(), ends.tolist(), strict=True):
            for v in spec.line(p, q, ties=ties, shape=want.shape):
                want[v] += 1
        got = raster_module.rasterize(starts, ends, want.shape, ties=ties, threads=2)
        np.testing.assert_array_equal(got, want)


def test_native_float_sums_do_not_depend_on_the_thread_count():
    rng = np.random.default_rng(5)
    starts = rng.integers(-20, 84, size=(3000, 3))
    ends = rng.integers(-20, 84, size=(3000, 3))
    weights = rng.random(3000)  # not exactly summable: the order of additions shows
    grids = [raster_module.rasterize(starts, ends, (64, 64, 64), weights=weights, threads=t)
             for t in (1, 2, 7)]
    want = add_at(starts, ends, np.zeros((64, 64, 64)), weights=weights)
    for grid in grids:
        assert grid.tobytes() == want.tobytes()


def test_out_may_be_a_strided_view(rasterize):
    base = np.zeros((10, 20, 6), np.int32)
    view = base[::-1, ::2, 1:5]  # negative and non-unit strides
    starts, ends = np.array([[0, 0, 0], [9, -3, 2]]), np.array([[9, 9, 3], [-2, 12, 0]])
    rasterize(starts, ends, out=view, weights=[5, 7])
    want = add_at(starts, ends, np.zeros(view.shape, np.int32), weights=np.array([5, 7]))
    np.testing.assert_array_equal(view, want)
    assert base.sum() == want.sum()  # nothing outside the view was touched


def test_integer_grids_wrap_like_numpy(rasterize):
    out = np.full((4,), 250, np.uint8)
    rasterize([[0]] * 3, [[3]] * 3, out=out, weights=np.uint8(3))
    assert out.tolist() == [3, 3, 3, 3]  # 250 + 9 = 259 = 3 modulo 256


@pytest.mark.parametrize(("kwargs", "error", "words"), [
    ({}, ValueError, "give shape (the grid's shape) or out"),
    ({"shape": (4, -1)}, ValueError, "shape[1] must be >= 0"),
    ({"shape": (4,)}, ValueError, "shape must have 2 integers"),
    ({"out": np.zeros((4, 4), bool)}, TypeError, "out must have one of the dtypes"),
    ({"out": np.zeros((4, 4, 4))}, ValueError, "out must have D = 2 axes"),
    ({"out": [[0]]}, TypeError, "out must be a numpy.ndarray"),
    ({"out": np.zeros((4, 4)), "shape": (4, 5)}, ValueError, "does not match out.shape"),
    ({"out": np.zeros((4, 4), np.int32), "weights": [0.5, 1]}, TypeError, "same_kind"),
    ({"shape": (4, 4), "weights": [1, 2, 3]}, ValueError, "weights must be a scalar or"),
    ({"shape": (4, 4), "threads": 0}, ValueError, "threads must be None or an integer"),
    ({"shape": (4, 4), "endpoint": 0}, TypeError, "endpoint must be True or False"),
    ({"shape": (4, 4), "ties": "round"}, ValueError, "ties must be one of"),
])
def test_bad_arguments_are_named(rasterize, kwargs, error, words):
    with pytest.raises(error) as info:
        rasterize([[0, 0], [1, 1]], [[3, 3], [3, 0]], **kwargs)
    assert words in str(info.value)


def test_a_read_only_out_is_refused(rasterize):
    out = np.zeros((4, 4))
    out.flags.writeable = False
    with pytest.raises(ValueError, match="out must be writable"):
        rasterize([[0, 0]], [[3, 3]], out=out)
