"""Rays accumulated into a grid: ``rasterize(starts, ends, shape, ...)``, in C on every core.

Meaning (exact): for every ray ``j``, ``weights[j]`` (default 1) is added to
every voxel of its line clipped to the grid, that is::

    voxels, offsets = voxline.lines(starts, ends, ties=..., shape=grid.shape,
                                    endpoint=...)
    w = np.asarray(weights).astype(grid.dtype)  # cast first: the grid's own type is added
    np.add.at(grid, tuple(voxels.T), np.repeat(w, np.diff(offsets)))

without ever building ``voxels``. The weights are cast to the grid's dtype
before any addition (``same_kind`` casting, so float weights into an integer
grid are refused): f64 weights into an f32 grid add ``float32(w)``, as a
float32 kernel must. Integer grids wrap like NumPy's ``add``.

How. ``_raster.rasterize`` (fast/_raster.c) clips each ray to the grid in
O(D) and walks only the kept steps from their exact DDA state (as
:mod:`voxline.fast.clip`), adding to the grid in place, with the GIL released.
Threads split the grid, not the rays: thread ``t`` owns a slab of axis 0 and
adds every ray's voxels that fall in it. No two threads write the same cell,
so there are no atomics and no per-thread copies of the grid, and every cell
receives its additions in ray order, the order ``np.add.at`` uses: the result
is bit for bit the same for any number of threads, floating point included.
Each thread clips every ray that reaches its slab, so a ray crossing ``t``
slabs is clipped ``t`` times (O(D) each).

Rays with a coordinate outside ``(-2**30, 2**30)`` are clipped with Python
integers (:mod:`.clip`, exact) and added by ``np.add.at``, in their place in
the ray order. Without the C extension every ray goes that way.
"""

from __future__ import annotations

from types import ModuleType
from typing import Any

import numpy as np
from voxline.spec.box import as_box, as_endpoint
from voxline.spec.corners import as_corners
from voxline.spec.inputs import TIES

from . import batch, checks, clip, real, walks
from ._env import flag, kernel_problem

_KERNEL: ModuleType | None = None
if not flag("VOXLINE_PUREPYTHON"):
    try:
        from . import _raster as _KERNEL
    except ImportError as exc:  # no compiler at install: the exact Python path below
        if flag("VOXLINE_REQUIRE_NATIVE"):
            raise ImportError(f"VOXLINE_REQUIRE_NATIVE is set but {kernel_problem(exc)}; "
                              "reinstall with a C compiler: pip install -e .") from None

#: The grid dtypes, by the code ``_raster.rasterize`` takes (its GRID_CODES).
GRID_CODES = {np.dtype(t): code for code, t in enumerate(
    (np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint16, np.uint32, np.uint64,
     np.float32, np.float64))}


def _grid(out: object, shape: object, dim: int, weights: np.ndarray | None) -> np.ndarray:
    """The grid to add into: ``out`` (checked) or zeros of ``shape``."""
    if out is None:
        if shape is None:
            raise ValueError("give shape (the grid's shape) or out (a grid to add into)")
        region = as_box(None, shape, dim)
        assert region is not None
        dtype = np.float64 if weights is not None and weights.dtype.kind == "f" else np.int64
        return np.zeros(region[1], dtype=dtype)
    if type(out) not in (np.ndarray, np.memmap):  # memmap: the usual big grid, a plain buffer
        raise TypeError(f"out must be a numpy.ndarray or numpy.memmap, got {type(out).__name__}")
    if out.ndim != dim:
        raise ValueError(f"out must have D = {dim} axes (one per coordinate), got {out.ndim}")
    if shape is not None and tuple(as_box(None, shape, dim)[1]) != out.shape:
        raise ValueError(f"shape {tuple(shape)} does not match out.shape {out.shape}")
    if out.dtype not in GRID_CODES or not out.dtype.isnative:
        names = ", ".join(str(t) for t in GRID_CODES)
        raise TypeError(f"out must have one of the dtypes {names} (native byte order), "
                        f"got {out.dtype}")
    if not out.flags.writeable or not out.flags.aligned:
        raise ValueError("out must be writable and aligned")
    return out


def _weights(weights: object, m: int, dtype: np.dtype) -> np.ndarray | None:
    """``weights`` as ``m`` values of the grid's dtype (NumPy's same-kind casting rule)."""
    if weights is None:
        return None
    w = np.asarray(weights)
    if w.ndim == 0:
        w = np.broadcast_to(w, (m,))
    if w.shape != (m,):
        raise ValueError(f"weights must be a scalar or have shape ({m},) (one per ray), "
                         f"got shape {w.shape}")
    if not np.can_cast(w.dtype, dtype, casting="same_kind"):
        raise TypeError(f"weights of dtype {w.dtype} cannot be added to a grid of dtype "
                        f"{dtype} (NumPy's same_kind rule)")
    return np.ascontiguousarray(w, dtype=dtype)


def _add_in_python(grid: np.ndarray, p: tuple[int, ...], q: tuple[int, ...], policy: str,
                   endpoint: bool, weight: Any, kernel: ModuleType | None) -> None:
    """One ray, clipped with Python integers, added by ``np.add.at``."""
    block = clip.block(p, q, policy, None, grid.shape, endpoint, kernel)
    np.add.at(grid, tuple(block), weight)


def _run(starts: object, ends: object, shape: object, ties: object, weights: object,
         out: object, endpoint: object, threads: object,
         kernel: ModuleType | None, family: object = "line",
         corners: object = "symmetric") -> np.ndarray:
    if real.takes(starts, ends):  # float or Fraction endpoints: fast/real.py
        return _run_real(starts, ends, shape, ties, weights, out, endpoint, threads, family,
                         corners)
    starts_, ends_, policy = checks.batch_args(starts, ends, ties)
    m, dim = starts_.shape
    kind = family if family == "line" else walks.as_family(family)
    corner_policy = as_corners(corners)
    ends_flag = as_endpoint(endpoint)
    count = batch.thread_count(threads)
    w0 = None if weights is None else np.asarray(weights)
    grid = _grid(out, shape, dim, w0)
    w = _weights(weights, m, grid.dtype)
    if kind != "line":  # the walk or the supercover (fast/walks.py, fast/_walk.c)
        walks.rasterize_into(kind, grid, starts_, ends_, corner_policy, ends_flag, w,
                            GRID_CODES[grid.dtype], count, native=kernel is not None)
        return grid
    near = np.ones(m, dtype=bool) if kernel is not None else np.zeros(m, dtype=bool)
    if kernel is not None and m:
        near = ((np.abs(starts_) < clip.C_LIMIT) & (np.abs(ends_) < clip.C_LIMIT)).all(axis=1)
        near &= dim <= clip.MAX_DIM
    # runs of near rays in C, each far ray in Python: the ray order is kept
    cuts = [0, *(np.flatnonzero(near[1:] != near[:-1]) + 1).tolist(), m]
    for j, stop in zip(cuts[:-1], cuts[1:], strict=True):
        if j == stop:
            continue
        if near[j]:
            _kernel_run(kernel, grid, starts_[j:stop], ends_[j:stop], policy, ends_flag,
                        None if w is None else w[j:stop], count)
            continue
        for i in range(j, stop):
            _add_in_python(grid, tuple(starts_[i].tolist()), tuple(ends_[i].tolist()),
                           policy, ends_flag, 1 if w is None else w[i], kernel)
    return grid


def _run_real(starts: object, ends: object, shape: object, ties: object, weights: object,
              out: object, endpoint: object, threads: object, family: object,
              corners: object) -> np.ndarray:
    """Real rays: the meaning in the module doc, literally (their voxels from
    :func:`voxline.fast.real.lines` clipped to the grid, added by ``np.add.at``)."""
    dim = real.as_real_batch(starts, "starts").shape[1]
    count = batch.thread_count(threads)
    w0 = None if weights is None else np.asarray(weights)
    grid = _grid(out, shape, dim, w0)
    voxels, offsets = real.lines(starts, ends, ties=ties, shape=grid.shape, endpoint=endpoint,
                                 family=family, corners=corners, threads=count)
    w = _weights(weights, len(offsets) - 1, grid.dtype)
    np.add.at(grid, tuple(voxels.T), 1 if w is None else np.repeat(w, np.diff(offsets)))
    return grid


def _kernel_run(kernel: ModuleType, grid: np.ndarray, starts: np.ndarray, ends: np.ndarray,
                policy: str, endpoint: bool, weights: np.ndarray | None, threads: int) -> None:
    m, dim = starts.shape
    kernel.rasterize(np.ascontiguousarray(starts), np.ascontiguousarray(ends), m, dim,
                     TIES.index(policy), endpoint, weights, grid, GRID_CODES[grid.dtype],
                     threads)


def rasterize(starts: object, ends: object, shape: object = None, *, ties: str = "symmetric",
              weights: object = None, out: np.ndarray | None = None, endpoint: bool = True,
              threads: int | None = None, family: str = "line",
              corners: str = "symmetric") -> np.ndarray:
    """Add every ray's weight to every voxel of its line inside the grid; return the grid.

    Guarantee: the result equals ``np.add.at(grid, tuple(voxels.T), w)`` with
    ``voxels, offsets = lines(starts, ends, ties=ties, shape=grid.shape,
    endpoint=endpoint)`` and ``w`` each ray's weight repeated over its voxels,
    bit for bit, for any ``threads``.

    ``starts``, ``ends``: ``(m, D)`` integer arrays (as :func:`voxline.lines`).
    ``shape``: the grid's shape, for a new grid of zeros (int64, or float64
    for float weights); or ``out``: an existing grid to add into (int8..int64,
    uint8..uint64, float32 or float64; any strides). ``weights``: ``None``
    (1), a scalar or ``m`` values, cast to the grid's dtype under NumPy's
    same-kind rule. ``threads``: ``None`` for every usable core.
    ``family``: ``"line"`` (``ties``), ``"walk"`` (``corners``) or ``"supercover"``;
    the same meaning with ``lines(..., family=family, corners=corners)``, in C
    (``_walk.rasterize``: every ray clipped in O(D^2) to each thread's slab of
    axis 0, so the result is the same for any ``threads``).

    >>> rasterize([[0, 0], [0, 2]], [[3, 3], [3, 2]], (4, 4)).tolist()
    [[1, 0, 1, 0], [0, 1, 1, 0], [0, 0, 2, 0], [0, 0, 1, 1]]
    """
    return _run(starts, ends, shape, ties, weights, out, endpoint, threads, _KERNEL, family,
                corners)


def pure_rasterize(starts: object, ends: object, shape: object = None, *,
                   ties: str = "symmetric", weights: object = None,
                   out: np.ndarray | None = None, endpoint: bool = True,
                   threads: int | None = None, family: str = "line",
                   corners: str = "symmetric") -> np.ndarray:
    """:func:`rasterize` by the exact Python path alone (ray by ray, ``np.add.at``)."""
    return _run(starts, ends, shape, ties, weights, out, endpoint, threads, None, family,
                corners)
