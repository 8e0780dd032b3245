"""A volume read along rays, in C on every core: ``first_hit``, ``visible``, ``project``,
``values_along``.

Meaning (exact; the definitions are :mod:`voxline.spec.volume`, per ray): the
volume is read at the voxels of each ray's line clipped to the volume's shape
(``voxline.lines(..., shape=volume.shape, family=family)``), in order;
``first_hit`` reports the index in the family's full sequence: the step ``i``
on the full line (``voxel == voxline.spec.voxel(p, q, i)``), the walk's index
(its moves, ``sum |v - p|``), the supercover's position (:mod:`.volume_index`).

How. ``_volume.read`` (fast/_volume.c) clips each ray (the line in O(D), the
walk and the supercover in O(D^2), with fast/_raster.c's and fast/_walk.c's own
code), walks only the kept voxels from their exact state, in blocks of byte
offsets into the volume (any strides), and tests or adds each block; first_hit
asks for 4, 8, ... 64 steps per block and stops at the block of its hit, so a
ray costs what it walks. ``project`` walks a large batch in
:func:`memory_order` (rays starting side by side one after the other, so they
share cache lines). Threads take the rays in chunks of 512, the GIL released;
every result is per ray, so any ``threads`` and any order give the same bits.

Volumes: any NumPy numeric dtype (bool read as 0/1, float16 widened to float32:
a copy, exact), any strides and order, non-native byte order or unaligned
arrays copied first, and any object with ``__array__`` or ``__dlpack__`` on
the CPU. Complex volumes raise ``TypeError`` (no order to compare, and
``project`` would need two sums).

Sums (``project``), in ray order ``V(i0), V(i0 + 1), ...``: integer volumes in
64 bits, wrapping modulo ``2**64`` like NumPy's ``add`` (int64; uint64 for
uint64 volumes); float volumes in float64, each value converted exactly and
added one by one in that order (no pairwise or compensated summation), then
multiplied by the ray's weight under NumPy's type promotion.

Rays the kernel does not take (the line: a coordinate outside ``(-2**30,
2**30)``; the walk and the supercover: D other than 2 and 3, or a coordinate
outside ``(-2**59, 2**59)``), and every ray without the C extension, go
through the exact Python path: clipped with Python integers (:mod:`.clip`,
:mod:`.walks`), read by NumPy indexing, summed in the same order.
"""

from __future__ import annotations

import math
from fractions import Fraction
from types import ModuleType
from typing import Any

import numpy as np
from voxline.spec.box import as_endpoint
from voxline.spec.corners import CORNERS
from voxline.spec.inputs import TIES
from voxline.spec.volume import family_policy

from . import batch, checks, clip, walks
from ._env import flag
from .volume_index import supercover_index, walk_index

_KERNEL: ModuleType | None = None
_RASTER: ModuleType | None = None
if not flag("VOXLINE_PUREPYTHON"):
    try:
        from . import _raster as _RASTER
        from . import _volume as _KERNEL
    except ImportError:  # no compiler at install: the exact Python path below
        if flag("VOXLINE_REQUIRE_NATIVE"):
            raise

#: The volume dtypes the kernel reads, by its codes (``_volume.c``'s CODES).
CODES = {np.dtype(t): code for code, t in enumerate(
    (np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint16, np.uint32, np.uint64,
     np.float32, np.float64))}
#: Test modes of the kernel: nonzero, above a threshold, every voxel.
NONZERO, ABOVE, ALWAYS, NEVER = 0, 1, 2, 3
#: Rays per chunk a thread takes in the kernel (its RAY_CHUNK): more threads than chunks idle.
CHUNK = 512
#: The kernel's family codes.
FAMILY_CODES = {"line": 0, "walk": 1, "supercover": 2}


def as_volume(volume: object) -> tuple[np.ndarray, np.dtype]:
    """The volume as an aligned, native-order array of one of :data:`CODES`' dtypes, and
    the dtype it had."""
    if type(volume) is not np.ndarray:
        if hasattr(volume, "__dlpack__") and not hasattr(volume, "__array__"):
            volume = np.from_dlpack(volume)
        elif not isinstance(volume, np.ndarray):
            volume = np.asarray(volume)
    array: np.ndarray = volume  # type: ignore[assignment]
    original, kind = array.dtype, array.dtype.kind
    if kind == "b":
        array = array.view(np.uint8)
    elif kind == "f" and array.dtype.itemsize == 2:
        array = array.astype(np.float32)
    elif kind not in "iuf" or array.dtype.itemsize > 8:
        raise TypeError(f"volume must have a real numeric dtype (bool, int8..int64, "
                        f"uint8..uint64, float16..float64), got {array.dtype}")
    if not array.dtype.isnative or not array.flags.aligned:
        array = array.astype(array.dtype.newbyteorder("="), order="K")
    if array.ndim == 0:
        raise ValueError("volume must have at least one axis, got a 0-d array")
    return array, original


def _below(t: Any) -> float:
    """The largest float64 ``f`` with ``f <= t`` (``t`` a finite int or Fraction)."""
    try:
        f = float(t)
    except OverflowError:
        return -math.inf if t < 0 else float(np.finfo(np.float64).max)
    return f if Fraction(f) <= t else float(np.nextafter(f, -math.inf))


def _exact(threshold: object) -> Any:
    if isinstance(threshold, bool) or not isinstance(
            threshold, (int, float, Fraction, np.integer, np.floating)):
        raise TypeError(f"threshold must be None or a real number, got "
                        f"{type(threshold).__name__} {threshold!r}")
    value = threshold.item() if isinstance(threshold, np.generic) else threshold
    return value


def occupancy(threshold: object, dtype: np.dtype) -> tuple[int, int, int, float]:
    """``(mode, ti, tu, tf)``: the kernel's exact form of "occupied" for ``dtype``."""
    if threshold is None:
        return NONZERO, 0, 0, 0.0
    t = _exact(threshold)
    if isinstance(t, float) and math.isnan(t):
        return NEVER, 0, 0, 0.0
    if dtype.kind == "f":
        if isinstance(t, float):
            return ABOVE, 0, 0, t
        return ABOVE, 0, 0, _below(Fraction(t))
    if isinstance(t, float) and math.isinf(t):
        return (ALWAYS if t < 0 else NEVER), 0, 0, 0.0
    floor = math.floor(Fraction(t))  # integer x > t  <=>  x > floor(t)
    info = np.iinfo(dtype)
    if floor < info.min:
        return ALWAYS, 0, 0, 0.0
    if floor >= info.max:
        return NEVER, 0, 0, 0.0
    return ABOVE, (floor if dtype.kind == "i" else 0), (floor if dtype.kind == "u" else 0), 0.0


def _occupied(values: np.ndarray, test: tuple[int, int, int, float]) -> np.ndarray:
    """The Python path's reading of :func:`test_of` (the kernel's, in NumPy)."""
    mode, ti, tu, tf = test
    if mode == NONZERO:
        return values != 0
    if mode == ALWAYS:
        return np.ones(values.shape, dtype=bool)
    if values.dtype.kind == "f":
        return values.astype(np.float64) > tf
    return values > (ti if values.dtype.kind == "i" else np.uint64(tu))


class Rays:
    """A checked batch: ``starts``, ``ends`` (int64 ``(m, D)``), the family and its policy
    (by name, and by the kernel's code)."""

    def __init__(self, volume: np.ndarray, starts: object, ends: object, ties: object,
                 corners: object, family: object) -> None:
        self.policy = family_policy(family, ties, corners)
        self.family = str(family)
        self.starts, self.ends, _ = checks.batch_args(starts, ends, ties)
        if volume.ndim != self.starts.shape[1]:
            raise ValueError(f"volume must have D = {self.starts.shape[1]} axes (one per "
                             f"coordinate of the rays), got {volume.ndim}")
        self.code = FAMILY_CODES[self.family]
        self.policy_code = (TIES.index(self.policy) if self.family == "line" else
                            CORNERS.index(self.policy) if self.family == "walk" else 0)

    def near(self, kernel: ModuleType | None) -> np.ndarray:
        """The rays the kernel takes: the line's with D <= 32 and every coordinate in
        ``(-2**30, 2**30)``; the walk's and the supercover's with D = 2, 3 and every
        coordinate in ``(-2**59, 2**59)``."""
        dim = self.starts.shape[1]
        if self.family == "line":
            limit, fits = clip.C_LIMIT, dim <= clip.MAX_DIM
        else:
            limit, fits = walks.C_LIMIT, dim in (2, 3)
        if kernel is None or not fits:
            return np.zeros(len(self.starts), dtype=bool)
        if len(self.starts) and all(-limit < a.min() and a.max() < limit
                                    for a in (self.starts, self.ends)):
            return np.ones(len(self.starts), dtype=bool)  # the usual case, in 4 passes
        return ((np.abs(self.starts) < limit) & (np.abs(self.ends) < limit)).all(axis=1)

    def kernel_args(self, near: np.ndarray) -> tuple[Any, ...]:
        """``family, starts, ends, m, dim, policy``: the first arguments of ``read`` (every
        ray without a copy when the kernel takes them all, the usual case)."""
        starts, ends = ((self.starts, self.ends) if near.all() else
                        (self.starts[near], self.ends[near]))
        return self.code, starts, ends, len(starts), starts.shape[1], self.policy_code


class _Indices:
    """``steps[h]``: the family's index of column ``h`` of a block, computed when asked."""

    def __init__(self, block: np.ndarray, index: Any) -> None:
        self.block, self.index = block, index

    def __getitem__(self, h: int) -> int:
        return int(self.index(tuple(self.block[:, h].tolist())))


def _python_ray(volume: np.ndarray, p: tuple[int, ...], q: tuple[int, ...], rays: Rays,
                skip_first: bool, skip_last: bool) -> tuple[Any, np.ndarray, np.ndarray]:
    """One ray's kept voxels as a ``(D, count)`` block, their values, and ``steps``
    (``steps[h]``: the family's index of column ``h``), with Python integers (exact at
    any size)."""
    region = ((0,) * len(p), volume.shape)
    if rays.family == "line":
        n = max(abs(b - a) for a, b in zip(p, q, strict=True))
        steps = clip.kept(p, q, n, region, rays.policy, not skip_last)
        if skip_first:
            steps = range(max(steps.start, 1), max(steps.stop, 1))
        block = (clip.pure_block(p, q, n, steps, rays.policy) if _RASTER is None
                 else clip.native_block(_RASTER, p, q, n, steps, rays.policy))
        return steps, block, volume[tuple(block.astype(np.intp))]
    block = walks._block(rays.family, p, q, rays.policy or "symmetric", region,
                         not skip_last)
    if skip_first and block.shape[1] and tuple(block[:, 0].tolist()) == p:
        block = block[:, 1:]  # p: the first voxel of the family's order, when kept
    if rays.family == "walk":
        steps = _Indices(block, lambda v: walk_index(p, v))
    else:
        steps = _Indices(block, lambda v: supercover_index(p, q, v))
    return steps, block, volume[tuple(block.astype(np.intp))]


def _threads(threads: object, m: int) -> int:
    return max(1, min(batch.thread_count(threads), -(-m // CHUNK)))


def first_hits(volume: object, starts: object, ends: object, ties: object, family: object,
               threshold: object, skip_first: bool, skip_last: bool, threads: object,
               kernel: ModuleType | None,
               corners: object = "symmetric") -> tuple[np.ndarray, np.ndarray, int]:
    """``(index, voxel, walked)``: every ray's first hit among its kept voxels (less ``p``
    with ``skip_first``, less ``q`` with ``skip_last``), and the steps the kernel
    generated (early exit)."""
    vol, _ = as_volume(volume)
    rays = Rays(vol, starts, ends, ties, corners, family)
    m, dim = rays.starts.shape
    count = _threads(threads, m)
    test = occupancy(threshold, vol.dtype)
    index = np.full(m, -1, dtype=np.int64)
    voxel = np.full((m, dim), -1, dtype=_voxel_dtype(rays.starts, rays.ends))
    walked = 0
    if test[0] == NEVER or m == 0:
        return index, voxel, walked
    near = rays.near(kernel)
    if near.any():
        assert kernel is not None
        every = bool(near.all())
        k = m if every else int(near.sum())
        idx = index if every else np.empty(k, np.int64)
        vox = voxel if every and voxel.dtype == np.int64 else np.empty((k, dim), np.int64)
        walked = kernel.read(0, *rays.kernel_args(near), skip_first, skip_last, vol,
                             CODES[vol.dtype], *test, count, idx, vox)
        if every:
            voxel = vox.astype(voxel.dtype, copy=False)
        else:
            index[near], voxel[near] = idx, vox
    for j in np.flatnonzero(~near).tolist():
        p, q = tuple(rays.starts[j].tolist()), tuple(rays.ends[j].tolist())
        steps, block, values = _python_ray(vol, p, q, rays, skip_first, skip_last)
        hits = np.flatnonzero(_occupied(values, test))
        if len(hits):
            index[j], voxel[j] = steps[int(hits[0])], block[:, int(hits[0])]
    return index, voxel, walked


def _voxel_dtype(starts: np.ndarray, ends: np.ndarray) -> type:
    return np.int32 if checks.arrays_fit_int32(starts, ends) else np.int64


def first_hit(volume: object, starts: object, ends: object, *, ties: str = "symmetric",
              family: str = "line", corners: str = "symmetric", threshold: object = None,
              endpoint: bool = True,
              threads: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """For every ray, ``(index, voxel)`` of the first voxel of its line (``family``:
    ``"line"``, ``"walk"`` with ``corners``, ``"supercover"``), clipped to the volume,
    that is nonzero (or ``> threshold``); ``-1`` and ``(-1, ..., -1)`` if none.

    Guarantee: ``index[j], voxel[j]`` equal ``voxline.spec.volume.first_hit(volume,
    starts[j], ends[j], ...)`` (``(-1, None)`` there), for any ``threads``; ``index`` is
    the position in the family's full sequence. ``voxel`` is int32 when every endpoint
    coordinate fits int32, else int64.

    >>> vol = np.zeros((4, 4), np.uint8); vol[2, 2] = 1
    >>> first_hit(vol, [[0, 0], [0, 3]], [[3, 3], [3, 3]])
    (array([ 2, -1]), array([[ 2,  2],
           [-1, -1]], dtype=int32))
    >>> first_hit(vol, [[0, 0]], [[3, 3]], family="walk")[0]
    array([4])
    """
    ends_flag = as_endpoint(endpoint)
    index, voxel, _ = first_hits(volume, starts, ends, ties, family, threshold, False,
                                 not ends_flag, threads, _KERNEL, corners)
    return index, voxel


def visible(volume: object, starts: object, ends: object, *, ties: str = "symmetric",
            family: str = "line", corners: str = "symmetric", threshold: object = None,
            include_ends: bool = False, threads: int | None = None) -> np.ndarray:
    """For every ray, whether no voxel strictly between its ends (every kept voxel but
    ``p`` and ``q``; every kept voxel with ``include_ends=True``) is occupied; voxels
    outside the volume are empty. Guarantee: ``voxline.spec.volume.visible`` per ray.

    >>> visible(np.eye(3, dtype=bool), [[0, 0], [0, 2]], [[2, 2], [2, 0]])
    array([False, False])
    """
    ends_flag = not as_endpoint(include_ends)
    index, _, _ = first_hits(volume, starts, ends, ties, family, threshold, ends_flag,
                             ends_flag, threads, _KERNEL, corners)
    return index < 0


def sum_dtype(dtype: np.dtype) -> np.dtype:
    """The dtype of ``project``'s sums for a volume of ``dtype`` (before ``weights``)."""
    if dtype.kind == "f":
        return np.dtype(np.float64)
    return np.dtype(np.uint64 if dtype == np.dtype(np.uint64) else np.int64)


def _python_sum(values: np.ndarray, dtype: np.dtype) -> Any:
    """The kernel's sum in Python: wrapped 64-bit integers, or float64 in order."""
    if dtype.kind == "f":
        total = 0.0
        for x in values.astype(np.float64).tolist():
            total += x
        return total
    wrapped = int(values.astype(object).sum()) % 2**64 if len(values) else 0
    return wrapped if dtype.kind == "u" or wrapped < 2**63 else wrapped - 2**64


#: ``project`` walks a batch of at least this many kernel rays in :func:`memory_order`.
SORT_FROM = 4 * CHUNK


def memory_order(vol: np.ndarray, starts: np.ndarray) -> np.ndarray | None:
    """The order in which ``project`` walks its rays: by the memory offset of each start
    clamped into the volume, so that rays which start side by side (a detector's row of
    parallel rays, whatever order the caller gave them in) run one after the other and
    read the same cache lines; ``None`` (the given order) for batches under
    :data:`SORT_FROM` rays or an empty volume. Only the order of the rays changes:
    each ray's sum is still its own, in its own order, so the result is the same bits."""
    if len(starts) < SORT_FROM or vol.size == 0:
        return None
    clamped = np.clip(starts, 0, np.array(vol.shape, np.int64) - 1)
    return np.argsort(clamped @ np.array(vol.strides, np.int64))


def sums(volume: object, starts: object, ends: object, ties: object, family: object,
         endpoint: bool, threads: object, kernel: ModuleType | None,
         corners: object = "symmetric") -> tuple[np.ndarray, int]:
    """Every ray's sum of the volume along its clipped line (see the module doc), and the
    steps the kernel walked."""
    vol, _ = as_volume(volume)
    rays = Rays(vol, starts, ends, ties, corners, family)
    m = len(rays.starts)
    count = _threads(threads, m)
    dtype = sum_dtype(vol.dtype)
    out = np.zeros(m, dtype=dtype)
    near = rays.near(kernel)
    walked = 0
    if near.any():
        assert kernel is not None
        raw = np.empty(int(near.sum()), np.uint64 if dtype.kind != "f" else np.float64)
        code, first, last, k, dim, policy = rays.kernel_args(near)
        order = memory_order(vol, first)
        if order is not None:
            first, last = first[order], last[order]
        walked = kernel.read(1, code, first, last, k, dim, policy, False, not endpoint, vol,
                             CODES[vol.dtype], NONZERO, 0, 0, 0.0, count, raw, None)
        if order is not None:
            walked_order, raw = raw, np.empty_like(raw)
            raw[order] = walked_order
        if near.all():
            out = raw.view(dtype)
        else:
            out[near] = raw.view(dtype)
    for j in np.flatnonzero(~near).tolist():
        p, q = tuple(rays.starts[j].tolist()), tuple(rays.ends[j].tolist())
        values = _python_ray(vol, p, q, rays, False, not endpoint)[2]
        out[j] = _python_sum(values, dtype)
    return out, walked


def project(volume: object, starts: object, ends: object, *, ties: str = "symmetric",
            family: str = "line", corners: str = "symmetric", weights: object = None,
            endpoint: bool = True, threads: int | None = None) -> np.ndarray:
    """The forward projector: for every ray, the sum of the volume along its line
    (``family``, ``corners`` as :func:`first_hit`) clipped to the volume, times
    ``weights[j]`` (``None``: 1; a scalar or ``m`` values).

    Guarantee: the adjoint of :func:`voxline.rasterize` with the same family,
    ``sum(rasterize(starts, ends, volume.shape, weights=w, family=f) * g) == sum(w *
    project(g, starts, ends, family=f))``, bit for bit for integer dtypes (both wrap
    modulo 2**64); each ray's sum is ``voxline.spec.volume.project`` exactly for
    integers (modulo 2**64) and, for floats, that sum rounded by float64 additions in
    the ray's order (module doc).

    >>> project(np.arange(16).reshape(4, 4), [[0, 0], [0, 3]], [[3, 3], [3, 3]])
    array([30, 36])
    """
    ends_flag = as_endpoint(endpoint)
    out, _ = sums(volume, starts, ends, ties, family, ends_flag, threads, _KERNEL, corners)
    if weights is None:
        return out
    w = np.asarray(weights)
    if w.ndim > 1 or (w.ndim == 1 and w.shape != out.shape):
        raise ValueError(f"weights must be a scalar or have shape ({len(out)},) (one per "
                         f"ray), got shape {w.shape}")
    if w.dtype.kind not in "biuf":
        raise TypeError(f"weights must be real numbers, got dtype {w.dtype}")
    return np.multiply(out, w, dtype=np.result_type(out, w))


def values_along(volume: object, p: object, q: object, *, ties: str = "symmetric",
                 family: str = "line", corners: str = "symmetric",
                 endpoint: bool = True) -> np.ndarray:
    """The volume's values along the line ``p -> q`` (``family``, ``corners`` as
    :func:`first_hit`) clipped to it, in order, as a 1-D array of the volume's dtype.
    Guarantee: ``voxline.spec.volume.values_along``.

    >>> values_along(np.arange(16).reshape(4, 4), (0, 0), (3, 3)).tolist()
    [0, 5, 10, 15]
    >>> values_along(np.arange(16).reshape(4, 4), (0, 0), (1, 1), family="supercover").tolist()
    [0, 1, 4, 5]
    """
    vol, original = as_volume(volume)
    rays = Rays(vol, [p], [q], ties, corners, family)
    skip_last = not as_endpoint(endpoint)
    if rays.near(_KERNEL)[0]:
        assert _KERNEL is not None
        args = (rays.code, rays.starts[0], rays.ends[0], vol.ndim, rays.policy_code, False,
                skip_last, vol, CODES[vol.dtype])
        out = np.empty(_KERNEL.kept(*args), dtype=vol.dtype)
        _KERNEL.gather(*args, out)
    else:
        p_, q_ = tuple(rays.starts[0].tolist()), tuple(rays.ends[0].tolist())
        out = _python_ray(vol, p_, q_, rays, False, skip_last)[2]
    return out.view(original) if original.kind == "b" else out.astype(original, copy=False)
