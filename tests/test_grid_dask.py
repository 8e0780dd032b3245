"""``voxline.dask.rasterize`` on Dask's local schedulers: the same grid as one ``rasterize``."""

from __future__ import annotations

import numpy as np
import pytest

da = pytest.importorskip("dask.array", reason="dask is not installed: pip install 'voxline[dask]'")

import voxline  # noqa: E402
from voxline import dask as vdask  # noqa: E402

RNG = np.random.default_rng(2026)
STARTS = RNG.integers(-10, 50, size=(2000, 3))
ENDS = RNG.integers(-10, 50, size=(2000, 3))
SHAPE = (40, 30, 20)


@pytest.mark.parametrize("scheduler", ["synchronous", "threads"])
@pytest.mark.parametrize("chunks", [2000, 333, 64])
def test_chunked_rays_give_the_whole_batch_grid(scheduler, chunks):
    grid = vdask.rasterize(da.from_array(STARTS, chunks=(chunks, 3)),
                           da.from_array(ENDS, chunks=(chunks, 1)), SHAPE, ties="even")
    assert grid.shape == SHAPE and grid.dtype == np.int64
    want = voxline.rasterize(STARTS, ENDS, SHAPE, ties="even")
    np.testing.assert_array_equal(grid.compute(scheduler=scheduler), want)


def test_weights_are_chunked_with_the_rays():
    weights = RNG.integers(0, 8, size=2000) / 8  # dyadic: every partial sum is exact
    grid = vdask.rasterize(da.from_array(STARTS, chunks=(500, 3)), ENDS, SHAPE,
                           weights=da.from_array(weights, chunks=300), endpoint=False)
    want = voxline.rasterize(STARTS, ENDS, SHAPE, weights=weights, endpoint=False)
    assert grid.dtype == np.float64
    assert grid.compute(scheduler="synchronous").tobytes() == want.tobytes()


def test_no_rays_is_a_grid_of_zeros():
    empty = da.zeros((0, 2), dtype=np.int64, chunks=(10, 2))
    grid = vdask.rasterize(empty, empty, (3, 4), dtype=np.int32)
    assert grid.compute().tolist() == [[0] * 4] * 3 and grid.dtype == np.int32


@pytest.mark.parametrize(("kwargs", "words"), [
    ({"shape": (4, -1, 2)}, "shape[1] must be >= 0"),
    ({"shape": SHAPE, "weights": np.ones(5)}, "weights must have shape (2000,)"),
    ({"shape": SHAPE, "ties": "round"}, "ties must be one of"),
])
def test_bad_arguments_fail_before_anything_runs(kwargs, words):
    with pytest.raises(ValueError) as info:
        vdask.rasterize(STARTS, ENDS, **kwargs)
    assert words in str(info.value)
