"""``voxline.dask.project``: rays in Dask arrays, the volume broadcast once, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

import voxline

da = pytest.importorskip("dask.array")
vdask = pytest.importorskip("voxline.dask")


@pytest.mark.parametrize("scheduler", ["synchronous", "threads"])
def test_chunks_of_rays_give_the_whole_batch_bit_for_bit(scheduler):
    import dask

    rng = np.random.default_rng(4)
    vol = rng.random((24, 20, 16))
    starts, ends = rng.integers(-5, 30, size=(1000, 3)), rng.integers(-5, 30, size=(1000, 3))
    w = rng.random(1000)
    lazy = vdask.project(vol, da.from_array(starts, chunks=(137, 3)),
                         da.from_array(ends, chunks=(300, 3)), weights=w)
    assert isinstance(lazy, da.Array) and lazy.shape == (1000,)
    with dask.config.set(scheduler=scheduler):
        got = lazy.compute()
    assert got.tobytes() == voxline.project(vol, starts, ends, weights=w).tobytes()


def test_integer_volumes_and_no_rays():
    vol = np.arange(64, dtype=np.int16).reshape(4, 4, 4)
    starts = da.from_array(np.array([[0, 0, 0], [3, 0, 1]]), chunks=(1, 3))
    ends = da.from_array(np.array([[3, 3, 3], [0, 3, 2]]), chunks=(1, 3))
    got = vdask.project(vol, starts, ends).compute()
    np.testing.assert_array_equal(got, voxline.project(vol, starts.compute(), ends.compute()))
    assert got.dtype == np.int64
    empty = vdask.project(vol, np.zeros((0, 3), np.int64), np.zeros((0, 3), np.int64))
    assert empty.compute().shape == (0,)


@pytest.mark.parametrize("family", ["walk", "supercover"])
def test_the_traversal_families_project_chunk_by_chunk(family):
    rng = np.random.default_rng(5)
    vol = rng.integers(0, 9, size=(12, 10, 8))
    starts, ends = rng.integers(-3, 15, size=(200, 3)), rng.integers(-3, 15, size=(200, 3))
    lazy = vdask.project(vol, da.from_array(starts, chunks=(37, 3)), ends, family=family,
                         corners="yzx")
    want = voxline.project(vol, starts, ends, family=family, corners="yzx")
    np.testing.assert_array_equal(lazy.compute(), want)
    with pytest.raises(ValueError, match="family must be one of"):
        vdask.project(vol, starts, ends, family="walks")


def test_mismatched_rays_are_named():
    with pytest.raises(ValueError, match="starts and ends must have the same shape"):
        vdask.project(np.ones((2, 2)), np.zeros((3, 2), np.int64), np.zeros((2, 2), np.int64))
