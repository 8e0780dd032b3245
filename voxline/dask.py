"""``voxline.dask.rasterize`` and ``project``: rays held in Dask arrays.

``project`` (the forward projector, :func:`voxline.project`) is per ray, so it
splits by rays with nothing to add up: the volume is put in the graph once
(one task every chunk depends on; a distributed scheduler sends it to each
worker once) and each chunk of rays is projected where it runs; the result is
a Dask array chunked like the rays, equal to ``voxline.project`` on the whole
batch bit for bit (every ray's sum is computed the same way, whatever the chunk).

Rasterizing is a sum over rays, so it splits by rays: each chunk of
``starts`` / ``ends`` (chunked along the rays only) is rasterized on its
own by :func:`voxline.rasterize` where the chunk lives, and the partial
grids are added pairwise, a tree of ``log2(chunks)`` levels. The result is a
one-chunk Dask array of the grid's shape; nothing runs until ``.compute()``.
The same code runs on the local schedulers and on a ``dask.distributed``
cluster (docs/grids.md).

Exactness: integer grids equal :func:`voxline.rasterize` on the whole batch
exactly (additions wrap modulo 2**bits, in any order). Float grids add the
partial sums in tree order, so they equal it exactly when every partial sum
is exact (integer or dyadic weights of moderate size) and may differ in the
last bits otherwise.

Needs the optional extra: ``pip install 'voxline[dask]'``.
"""

from __future__ import annotations

from typing import Any

import dask
import dask.array as da
import numpy as np

from voxline.spec.box import as_box
from voxline.spec.inputs import as_policy


def _partial(starts: np.ndarray, ends: np.ndarray, weights: np.ndarray | None,
             shape: tuple[int, ...], dtype: np.dtype, ties: str, endpoint: bool,
             threads: int | None) -> np.ndarray:
    """One chunk's rays into a new grid of zeros (runs on a worker)."""
    from voxline.fast import rasterize

    grid = np.zeros(shape, dtype=dtype)
    return rasterize(starts, ends, ties=ties, weights=weights, out=grid, endpoint=endpoint,
                     threads=threads)


def _as_rays(value: object, name: str) -> da.Array:
    array = da.asarray(value)
    if array.ndim != 2:
        raise ValueError(f"{name} must have shape (m, D), got shape {array.shape}")
    return array.rechunk({1: -1})  # the D coordinates of a ray in one chunk


def _tree_sum(parts: list[Any]) -> Any:
    """Delayed grids added pairwise (``np.add``), until one is left."""
    add = dask.delayed(np.add, pure=True)
    while len(parts) > 1:
        pairs = [add(a, b) for a, b in zip(parts[0::2], parts[1::2], strict=False)]
        parts = pairs + ([parts[-1]] if len(parts) % 2 else [])
    return parts[0]


def rasterize(starts: object, ends: object, shape: object, *, ties: str = "symmetric",
              weights: object = None, endpoint: bool = True, dtype: object = None,
              threads: int | None = None) -> da.Array:
    """The grid of :func:`voxline.rasterize` for rays in Dask arrays, as a lazy Dask array.

    ``starts``, ``ends``: ``(m, D)`` Dask (or NumPy) integer arrays; ``ends``
    and ``weights`` (``None``, or ``m`` values) are rechunked to ``starts``'
    chunks along the rays. ``dtype``: the grid's (default int64, float64 for
    float weights). ``threads``: per partial grid (``None``: every core of
    the worker).
    """
    policy = as_policy(ties)
    starts_, ends_ = _as_rays(starts, "starts"), _as_rays(ends, "ends")
    if starts_.shape != ends_.shape:
        raise ValueError(f"starts and ends must have the same shape, got {starts_.shape} "
                         f"and {ends_.shape}")
    region = as_box(None, shape, starts_.shape[1])
    assert region is not None
    grid_shape = tuple(region[1])
    ends_ = ends_.rechunk(starts_.chunks)
    w = None if weights is None else da.asarray(weights)
    if w is not None and w.shape != (starts_.shape[0],):
        raise ValueError(f"weights must have shape ({starts_.shape[0]},), got {w.shape}")
    if dtype is None:
        dtype = np.float64 if w is not None and w.dtype.kind == "f" else np.int64
    grid_dtype = np.dtype(dtype)
    s_blocks = starts_.to_delayed().ravel()
    e_blocks = ends_.to_delayed().ravel()
    w_blocks = ([None] * len(s_blocks) if w is None
                else w.rechunk((starts_.chunks[0],)).to_delayed().ravel())
    part = dask.delayed(_partial, pure=True)
    parts = [part(s, e, wb, grid_shape, grid_dtype, policy, endpoint, threads)
             for s, e, wb in zip(s_blocks, e_blocks, w_blocks, strict=True)]
    if not parts:  # no rays at all
        return da.zeros(grid_shape, dtype=grid_dtype, chunks=grid_shape)
    return da.from_delayed(_tree_sum(parts), shape=grid_shape, dtype=grid_dtype)


def _project_part(volume: np.ndarray, starts: np.ndarray, ends: np.ndarray,
                  weights: np.ndarray | None, ties: str, endpoint: bool,
                  threads: int | None, family: str = "line",
                  corners: str = "symmetric") -> np.ndarray:
    """One chunk of rays projected (runs on a worker)."""
    from voxline.fast import project as forward

    return forward(volume, starts, ends, ties=ties, weights=weights, endpoint=endpoint,
                   threads=threads, family=family, corners=corners)


def project(volume: object, starts: object, ends: object, *, ties: str = "symmetric",
            weights: object = None, endpoint: bool = True, threads: int | None = None,
            family: str = "line", corners: str = "symmetric") -> da.Array:
    """:func:`voxline.project` for rays in Dask arrays, as a lazy 1-D Dask array.

    ``volume``: a NumPy array (or anything :func:`voxline.project` reads; a Dask
    array is computed once, here), broadcast to every chunk. ``starts``, ``ends``:
    ``(m, D)`` Dask or NumPy integer arrays, ``ends`` and ``weights`` rechunked to
    ``starts``' chunks along the rays. ``threads``: per chunk. ``family``, ``corners``:
    as :func:`voxline.project` (checked here, before any chunk runs).
    """
    from voxline.fast.volume import as_volume, sum_dtype
    from voxline.spec.volume import family_policy

    policy = as_policy(ties)
    family_policy(family, ties, corners)
    vol = np.asarray(volume.compute()) if isinstance(volume, da.Array) else as_volume(volume)[0]
    starts_, ends_ = _as_rays(starts, "starts"), _as_rays(ends, "ends")
    if starts_.shape != ends_.shape:
        raise ValueError(f"starts and ends must have the same shape, got {starts_.shape} "
                         f"and {ends_.shape}")
    ends_ = ends_.rechunk(starts_.chunks)
    w = None if weights is None else da.asarray(weights)
    if w is not None and w.ndim == 1 and w.shape != (starts_.shape[0],):
        raise ValueError(f"weights must have shape ({starts_.shape[0]},), got {w.shape}")
    dtype = sum_dtype(vol.dtype) if w is None else np.result_type(sum_dtype(vol.dtype), w.dtype)
    shared = dask.delayed(vol, pure=True)
    w_blocks = ([None] * len(starts_.chunks[0]) if w is None else
                w.rechunk((starts_.chunks[0],)).to_delayed().ravel() if w.ndim == 1 else
                [w.compute()] * len(starts_.chunks[0]))
    part = dask.delayed(_project_part, pure=True)
    pieces = [da.from_delayed(part(shared, s, e, wb, policy, endpoint, threads, family,
                                   corners),
                              shape=(size,), dtype=dtype)
              for s, e, wb, size in zip(starts_.to_delayed().ravel(), ends_.to_delayed().ravel(),
                                        w_blocks, starts_.chunks[0], strict=True)]
    return da.concatenate(pieces) if pieces else da.zeros((0,), dtype=dtype)
