"""``first_hit / visible / project / values_along`` along the walk and the supercover.

Both paths run every test (the fixture of test_volume_fast.py): the C kernel
(``_volume.read`` over fast/_walk.c's stepping) and the exact Python path.
Oracles: ``voxline.spec.volume`` (itself checked by filtering ``spec.walk`` /
``spec.supercover`` in test_volume_spec.py) on rays near the volume, where the
spec's enumeration is short; for rays from far away, ``voxline.walk`` /
``voxline.supercover`` clipped to the volume with the index in closed form
(:mod:`voxline.fast.volume_index`, checked against ``enumerate(spec.supercover)``
here). The adjoint test is the issue's formula with ``rasterize(family=...)``.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from voxline.fast import volume as fast_volume
from voxline.fast.volume_index import supercover_index, walk_index
from voxline.spec import volume as spec_volume
from voxline.spec.corners import CORNERS
from voxline.spec.supercover import supercover
from voxline.spec.walk import walk

import voxline
from tests.conftest import fewer_examples
from tests.fast_paths import REQUIRE_NATIVE
from tests.test_volume_fast import scenes, spec_hit, switch_paths, wrapped

#: The kernel, taken at import: the ``path`` fixture switches ``_KERNEL`` off for a
#: module's worth of tests, and under pytest-xdist other tests may run meanwhile.
NATIVE = fast_volume._KERNEL

families = st.sampled_from(["walk", "supercover"])


@pytest.fixture(params=("pure", "native"), scope="module")
def path(request):
    """The C kernel, or the exact Python path (``_KERNEL`` switched off)."""
    yield from switch_paths(request)


@pytest.fixture
def native(monkeypatch):
    """The C kernel, switched on for this test whatever ``path`` did."""
    if NATIVE is None:
        if REQUIRE_NATIVE:
            pytest.fail("VOXLINE_REQUIRE_NATIVE=1 but voxline.fast._volume is not built")
        pytest.skip("voxline.fast._volume is not built here")
    monkeypatch.setattr(fast_volume, "_KERNEL", NATIVE)
    return NATIVE
corner_policies = st.sampled_from(CORNERS)


def full(family, p, q, corners="symmetric"):
    return walk(p, q, corners=corners) if family == "walk" else supercover(p, q)


@fewer_examples(0.3)
@given(scenes(), families, corner_policies, st.booleans(), st.sampled_from([None, 0, 2.5]),
       st.sampled_from([1, 3]))
@example((np.ones((3, 3), np.uint8), np.array([[-1, 0]]), np.array([[3, 2]])), "supercover",
         "symmetric", True, None, 1)  # enters at a corner: the kept voxels start mid-chain
@example((np.ones((2, 2), bool), np.array([[0, 0]]), np.array([[1, 1]])), "walk", "yxz",
         False, None, 1)
def test_first_hit_and_visible_are_the_spec_per_ray(path, scene, family, corners, endpoint,
                                                    threshold, threads):
    vol, starts, ends = scene
    args = {"family": family, "corners": corners, "threshold": threshold, "threads": threads}
    index, voxel = voxline.first_hit(vol, starts, ends, endpoint=endpoint, **args)
    seen = voxline.visible(vol, starts, ends, include_ends=not endpoint, **args)
    for j, (p, q) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        spec = {"family": family, "corners": corners, "threshold": threshold}
        assert (int(index[j]), tuple(voxel[j].tolist())) == spec_hit(
            vol, p, q, endpoint=endpoint, **spec), (p, q)
        assert bool(seen[j]) is spec_volume.visible(vol, p, q, include_ends=not endpoint,
                                                    **spec), (p, q)


@fewer_examples(0.3)
@given(scenes(), families, corner_policies, st.booleans())
def test_project_and_values_along_are_the_spec_per_ray(path, scene, family, corners,
                                                       endpoint):
    vol, starts, ends = scene
    args = {"family": family, "corners": corners, "endpoint": endpoint}
    got = voxline.project(vol, starts, ends, **args)
    for j, (p, q) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        values = spec_volume.values_along(vol, p, q, **args)
        along = voxline.values_along(vol, p, q, **args)
        assert along.dtype == vol.dtype and along.tolist() == values, (p, q)
        if vol.dtype.kind == "f":
            total = 0.0  # the stated order: float64, one value at a time, along the ray
            for x in values:
                total += float(x)
            assert got[j] == total, (p, q)
        else:
            assert int(got[j]) == wrapped(int(spec_volume.project(vol, p, q, **args)),
                                          got.dtype), (p, q)


FAR = [-(2**40), -(2**31) - 7, 2**30 + 3, 2**58, 2**59 + 1, 2**62]


@fewer_examples(0.3)
@given(families, st.integers(2, 3), st.data())
def test_rays_from_far_away_read_their_kept_voxels(path, family, dim, data):
    """Far rays (int64 coordinates; the kernel takes |c| < 2**59): the oracle is the
    family's own clipped voxels (voxline.walk / voxline.supercover with shape=) and the
    closed-form index, each checked against the spec elsewhere."""
    shape = tuple(data.draw(st.integers(1, 6)) for _ in range(dim))
    rng = np.random.default_rng(data.draw(st.integers(0, 2**32 - 1)))
    vol = (rng.random(shape) < 0.3).astype(np.int16) * rng.integers(1, 9, size=shape)
    coord = st.integers(-3, 8) | st.sampled_from(FAR) | st.sampled_from([-c for c in FAR])
    p, q = (tuple(data.draw(coord) for _ in range(dim)) for _ in range(2))
    corners = data.draw(corner_policies)
    clipped = (voxline.walk(p, q, corners=corners, shape=shape) if family == "walk" else
               voxline.supercover(p, q, shape=shape))
    values = [int(vol[tuple(v)]) for v in clipped.tolist()]
    args = {"family": family, "corners": corners}
    assert voxline.values_along(vol, p, q, **args).tolist() == values
    assert voxline.project(vol, [p], [q], **args).tolist() == [sum(values)]
    index, voxel = voxline.first_hit(vol, [p], [q], **args)
    hits = [v for v, x in zip(clipped.tolist(), values, strict=True) if x]
    if not hits:
        assert index.tolist() == [-1] and voxel.tolist() == [[-1] * dim]
    else:
        want = walk_index(p, hits[0]) if family == "walk" else supercover_index(p, q, hits[0])
        assert index.tolist() == [want] and voxel.tolist() == [list(hits[0])]


def segments(dim, reach):
    points = list(itertools.product(range(-reach, reach + 1), repeat=dim))
    return [(p, q) for p in points[::3] for q in points]


@pytest.mark.parametrize("dim", [1, 2, 3, 4])
def test_the_supercover_index_in_closed_form_is_the_position_in_the_order(dim):
    reach = {1: 4, 2: 3, 3: 2, 4: 1}[dim]
    for p, q in segments(dim, reach)[::1 if dim < 3 else 4]:
        for i, v in enumerate(supercover(p, q)):
            assert supercover_index(p, q, v) == i, (p, q, v)
        for i, v in enumerate(walk(p, q)):
            assert walk_index(p, v) == i


@pytest.mark.parametrize(("family", "dim"), [("walk", 2), ("walk", 3), ("supercover", 2),
                                             ("supercover", 3)])
def test_first_hit_reports_every_position_of_the_sequence(path, family, dim):
    """A volume numbered along one segment's sequence (value = position + 1): the first
    voxel above the threshold t is the one at position t, for every t, so the kernel's
    index (sc_index in C for the supercover) is checked at every voxel."""
    rng = np.random.default_rng(dim)
    for _ in range(12):
        p = tuple(rng.integers(0, 9, size=dim).tolist())
        q = tuple(rng.integers(0, 9, size=dim).tolist())
        corners = CORNERS[int(rng.integers(len(CORNERS)))]
        sequence = full(family, p, q, corners)
        vol = np.zeros((10,) * dim, np.int32)
        for i, v in enumerate(sequence):
            vol[v] = i + 1
        for t in range(len(sequence)):
            index, voxel = voxline.first_hit(vol, [p], [q], family=family, corners=corners,
                                             threshold=t)
            assert (int(index[0]), tuple(voxel[0].tolist())) == (t, sequence[t]), (p, q, t)


@fewer_examples(0.3)
@given(scenes(), families, corner_policies, st.booleans(), st.data())
def test_project_is_the_exact_adjoint_of_rasterize_for_integers(path, scene, family, corners,
                                                                endpoint, data):
    vol, starts, ends = scene
    if vol.ndim not in (2, 3):  # rasterize's families take D = 2, 3 in C, any D in Python
        vol = vol.reshape(vol.shape + (1,) * (2 - vol.ndim)) if vol.ndim < 2 else vol
        starts = np.pad(starts, ((0, 0), (0, vol.ndim - starts.shape[1])))
        ends = np.pad(ends, ((0, 0), (0, vol.ndim - ends.shape[1])))
    g = vol.astype(np.int64) * data.draw(st.sampled_from([1, 2**61 + 3]))  # and wrapping
    w = np.array(data.draw(st.lists(st.integers(-2**40, 2**40), min_size=len(starts),
                                    max_size=len(starts))), dtype=np.int64)
    args = {"family": family, "corners": corners, "endpoint": endpoint}
    grid = voxline.rasterize(starts, ends, g.shape, weights=w, **args)
    left = (grid * g).sum(dtype=np.int64)
    assert left == (w * voxline.project(g, starts, ends, **args)).sum(dtype=np.int64)
    assert left == voxline.project(g, starts, ends, weights=w, **args).sum(dtype=np.int64)


def test_native_results_do_not_depend_on_the_thread_count(native):
    rng = np.random.default_rng(9)
    starts = rng.integers(-10, 50, size=(1500, 3))
    ends = rng.integers(-10, 50, size=(1500, 3))
    vol = rng.random((40, 36, 30)) * (rng.random((40, 36, 30)) < 0.02)
    for family in ("walk", "supercover"):
        runs = [(voxline.first_hit(vol, starts, ends, family=family, threads=t),
                 voxline.project(vol, starts, ends, family=family, threads=t)) for t in (1, 2, 5)]
        for (index, voxel), sums in runs[1:]:
            np.testing.assert_array_equal(index, runs[0][0][0])
            np.testing.assert_array_equal(voxel, runs[0][0][1])
            assert sums.tobytes() == runs[0][1].tobytes()


@pytest.mark.parametrize("family", ["walk", "supercover"])
def test_native_first_hit_stops_at_the_block_of_its_hit(native, family):
    vol = np.zeros((3, 1_000_000), np.uint8)
    vol[1, 100] = 1
    starts, ends = [[1, -5]], [[1, 2_000_000]]
    index, _, walked = fast_volume.first_hits(vol, starts, ends, "symmetric", family, None,
                                              False, False, 1, native)
    assert index.tolist() == [105]
    assert 101 <= walked <= 101 + 64  # the kept voxels up to the hit's block
    vol[1, 100] = 0
    _, _, walked = fast_volume.first_hits(vol, starts, ends, "symmetric", family, None,
                                          False, False, 1, native)
    assert walked == 1_000_000  # no hit: every kept voxel, none of the outside ones


def test_native_first_hit_along_a_long_diagonal_supercover(native):
    """The supercover of a diagonal has 2^D - 1 voxels per corner: its blocks (walk
    windows) hold more voxels than steps, and the hit is found at the right position."""
    vol = np.zeros((300, 300, 300), np.uint8)
    vol[200, 201, 200] = 7  # a corner voxel of the diagonal's supercover
    p, q = (0, 0, 0), (299, 299, 299)
    index, voxel = voxline.first_hit(vol, [p], [q], family="supercover")
    assert tuple(voxel[0].tolist()) == (200, 201, 200)
    assert int(index[0]) == supercover(p, q).index((200, 201, 200))


@pytest.mark.parametrize("family", ["line", "walk", "supercover"])
@pytest.mark.parametrize("dim", [2, 3])
def test_the_ends_of_a_visible_ray_may_be_occupied(path, family, dim):
    """Two occupied voxels see each other through empty space; with include_ends they
    do not; p == q sees itself unless include_ends; a ray whose ends lie outside."""
    vol = np.zeros((6,) * dim, np.uint8)
    p, q = (1,) * dim, (4,) + (2,) * (dim - 1)
    vol[p] = vol[q] = 1
    rays = [p, p, (-3,) * dim, q], [q, p, (9,) * dim, (1,) * (dim - 1) + (5,)]
    assert voxline.visible(vol, *rays, family=family).tolist() == [True, True, False, True]
    assert voxline.visible(vol, *rays, family=family, include_ends=True).tolist() == [
        False, False, False, False]
    for j in range(4):
        assert spec_volume.visible(vol, rays[0][j], rays[1][j], family=family) is bool(
            voxline.visible(vol, [rays[0][j]], [rays[1][j]], family=family)[0])


@pytest.mark.parametrize("family", ["walk", "supercover"])
@pytest.mark.parametrize("shape", [(90, 80), (30, 28, 26)])
def test_long_rays_cross_many_blocks_as_the_spec_says(path, family, shape):
    """Rays of hundreds of voxels: the kernel's blocks (4, 8, ... 64 steps; windows of
    the walk for the supercover) join without a voxel lost or repeated."""
    rng = np.random.default_rng(len(shape))
    vol = rng.integers(1, 50, size=shape) * (rng.random(shape) < 0.01)
    starts = rng.integers(-5, max(shape) + 5, size=(25, len(shape)))
    ends = rng.integers(-5, max(shape) + 5, size=(25, len(shape)))
    corners = "symmetric" if family == "supercover" else "zxy"
    args = {"family": family, "corners": corners}
    index, voxel = voxline.first_hit(vol, starts, ends, **args)
    sums = voxline.project(vol, starts, ends, **args)
    seen = voxline.visible(vol, starts, ends, **args)
    for j, (p, q) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        assert (int(index[j]), tuple(voxel[j].tolist())) == spec_hit(vol, p, q, **args)
        assert int(sums[j]) == spec_volume.project(vol, p, q, **args)
        assert bool(seen[j]) is spec_volume.visible(vol, p, q, **args)
        assert voxline.values_along(vol, p, q, **args).tolist() == spec_volume.values_along(
            vol, p, q, **args)
