"""``walk`` and ``supercover``: every voxel the segment passes through, exact, in C when built.

Public API (also ``voxline.walk``, ``voxline.supercover``, and ``family=`` on
``voxline.lines`` / ``indices`` / ``rasterize`` / ``polyline``):

- ``walk(p, q, *, corners="symmetric", box=None, shape=None, endpoint=True)``:
  the 6-connected walk as an ``(N + 1, D)`` array, ``N = sum_k |q_k - p_k|``;
- ``supercover(p, q, *, box=None, shape=None, endpoint=True)``: every voxel
  whose closed cube meets the segment, in the definition's order;
- ``lines_of(family, starts, ends, ...)``: a batch, ``(voxels, offsets)``.

Guarantee: equal to ``voxline.spec.walk`` / ``voxline.spec.supercover`` with
the same arguments, for every corner policy, box and int64 input; int32 when
every coordinate of the endpoints fits int32, else int64. Coordinates outside
int64 raise ``OverflowError`` (``spec`` takes any size); more than
``MAX_VALUES`` output coordinates raise ``ValueError`` (both as ``voxline.line``).

Paths. ``_walk.c`` (exact integer Amanatides-Woo, int64 errors while every
``|q_k - p_k| <= 2**30``, ``__int128`` up to ``2**62``) takes D = 2, 3 and
coordinates with ``|c| < 2**59``; every other call, and every call when the
extension is not built or ``VOXLINE_PUREPYTHON`` is set, runs
:mod:`.walk_pure`, the same algorithm in Python integers and NumPy. Clipping
(``box``/``shape``) finds the kept range in O(D^2) on both paths and
generates only it (the supercover: the range of the box grown by one voxel).
"""

from __future__ import annotations

from types import ModuleType

import numpy as np
from voxline.spec.box import as_box, as_endpoint
from voxline.spec.corners import CORNERS, as_corners
from voxline.spec.inputs import PointLike, as_points, as_policy

from . import batch, checks, real
from ._env import flag
from .walk_pure import Segment, segment, supercover_block, walk_block

_KERNEL: ModuleType | None = None
if not flag("VOXLINE_PUREPYTHON"):
    try:
        from . import _walk as _KERNEL
    except ImportError:  # no compiler at install: the exact Python path
        if flag("VOXLINE_REQUIRE_NATIVE"):
            raise

#: The families of lines: the nearest-voxel line, the walk, the supercover.
FAMILIES = ("line", "walk", "supercover")
#: Coordinates in (-C_LIMIT, C_LIMIT) go to the C kernel: then every |q_k - p_k| < 2**60
#: and their sum (the walk's moves, D <= 3) < 2**62, the kernel's range (checked there).
C_LIMIT = 2**59
#: Box faces are clamped to +-BOX_LIMIT for the kernel (beyond every such coordinate).
BOX_LIMIT = 2**62
_FAMILY_CODE = {"walk": 0, "supercover": 1}

Region = tuple[tuple[int, ...], tuple[int, ...]]


def as_family(family: object) -> str:
    """``family`` if it is ``"walk"`` or ``"supercover"`` (``"line"`` is served by the
    line's own functions before this is called); else ``ValueError`` naming :data:`FAMILIES`."""
    if isinstance(family, str) and family in FAMILIES[1:]:
        return family
    raise ValueError(f"family must be one of {', '.join(map(repr, FAMILIES))}, got "
                     f"{type(family).__name__} {family!r}")


def _bound(g: Segment, family: str) -> int:
    """An upper bound of the voxel count (exact for the walk): the output-size check."""
    return g.n + 1 if family == "walk" else 1 + g.n + g.n * (len(g.a) - 1) * 3


def _use_kernel(native: bool, dim: int, *arrays: np.ndarray) -> bool:
    """Whether the C kernel takes these segments (built, wanted, D = 2, 3, in range)."""
    return (native and _KERNEL is not None and dim in (2, 3)
            and all(a.size == 0 or int(np.abs(a).max()) < C_LIMIT for a in arrays))


def _kernel_box(region: Region | None) -> tuple[object, object]:
    """The box's faces as int64 arrays for the kernel, clamped to +-BOX_LIMIT."""
    if region is None:
        return None, None
    lo, hi = (np.array([min(max(c, -BOX_LIMIT), BOX_LIMIT) for c in face], dtype=np.int64)
              for face in region)
    return lo, hi


def _block(family: str, p: tuple[int, ...], q: tuple[int, ...], corners: str,
           region: Region | None, endpoint: bool, native: bool = True) -> np.ndarray:
    """One segment's kept voxels as a ``(D, count)`` block, validated arguments."""
    checks.check_int64(p, "p")
    checks.check_int64(q, "q")
    dtype = checks.output_dtype(p, q)
    g = segment(p, q, corners)
    if region is None:  # the supercover has at least the walk's N + 1 voxels
        checks.check_length(g.n + 1, len(p))
    starts = np.array([p], dtype=np.int64)
    ends = np.array([q], dtype=np.int64)
    if _use_kernel(native, len(p), starts, ends):
        voxels, _ = _kernel_lines(family, starts, ends, corners, region, endpoint, 1)
        return voxels.T
    if region is None:
        checks.check_length(_bound(g, family), len(p))
    make = walk_block if family == "walk" else supercover_block
    return make(g, region, endpoint, dtype)


def walk(p: PointLike, q: PointLike, *, corners: str = "symmetric", box: object = None,
         shape: object = None, endpoint: bool = True) -> np.ndarray:
    """The 6-connected walk from ``p`` to ``q`` as an ``(N + 1, D)`` array (clipped: the
    kept voxels, in order).

    Guarantee: equal to ``voxline.spec.walk(p, q, corners=corners, box=box,
    shape=shape, endpoint=endpoint)``.

    >>> walk((0, 0), (3, 1)).tolist()
    [[0, 0], [1, 0], [2, 0], [2, 1], [3, 1]]
    """
    if real.takes(p, q):  # a float or Fraction endpoint: fast/real.py
        return real.walk(p, q, corners=corners, box=box, shape=shape, endpoint=endpoint)
    p_, q_ = as_points(p, q)
    policy = as_corners(corners)
    region = as_box(box, shape, len(p_))
    return _block("walk", p_, q_, policy, region, as_endpoint(endpoint)).T


def supercover(p: PointLike, q: PointLike, *, box: object = None, shape: object = None,
               endpoint: bool = True) -> np.ndarray:
    """Every voxel whose closed cube meets the segment ``p``–``q``, as a ``(count, D)`` array.

    Guarantee: equal to ``voxline.spec.supercover(p, q, box=box, shape=shape,
    endpoint=endpoint)``.

    >>> supercover((0, 0), (2, 2)).tolist()
    [[0, 0], [0, 1], [1, 0], [1, 1], [1, 2], [2, 1], [2, 2]]
    """
    if real.takes(p, q):  # a float or Fraction endpoint: fast/real.py
        return real.supercover(p, q, box=box, shape=shape, endpoint=endpoint)
    p_, q_ = as_points(p, q)
    region = as_box(box, shape, len(p_))
    return _block("supercover", p_, q_, "symmetric", region, as_endpoint(endpoint)).T


def _kernel_lines(family: str, starts: np.ndarray, ends: np.ndarray, corners: str,
                  region: Region | None, endpoint: bool, threads: int,
                  out: object = None) -> tuple[np.ndarray, np.ndarray]:
    """A batch on the C kernel (D = 2, 3, coordinates in the kernel's range)."""
    assert _KERNEL is not None
    m, dim = starts.shape
    lo, hi = _kernel_box(region)
    code, policy = _FAMILY_CODE[family], CORNERS.index(corners)
    starts, ends = np.ascontiguousarray(starts), np.ascontiguousarray(ends)
    lengths = np.empty(m, dtype=np.int64)
    _KERNEL.lengths(code, starts, ends, m, dim, policy, lo, hi, endpoint, lengths)
    offsets = batch.offsets_of(lengths)
    total = int(offsets[-1])
    checks.check_length(total, dim, f"the batch of {m} {family}s" if m != 1 else
                        f"the {family} from p to q")
    wide = not checks.arrays_fit_int32(starts, ends)
    if out is None:
        block = np.empty((dim, total), dtype=np.int64 if wide else np.int32)
    else:
        block = batch.batch_out(out, dim, total, wide)
    _KERNEL.fill(code, starts, ends, m, dim, policy, lo, hi, endpoint, offsets, block, threads)
    return block.T, offsets


def lines_of(family: object, starts: object, ends: object, ties: object = "symmetric",
             corners: object = "symmetric", box: object = None, shape: object = None,
             endpoint: object = True, out: object = None, threads: object = None,
             native: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """``lines(..., family=family)`` for the walk and the supercover: ``(voxels, offsets)``,
    segment ``j`` being ``voxels[offsets[j]:offsets[j + 1]]``, each equal to
    :func:`walk` / :func:`supercover` of its endpoints with the same arguments.

    ``ties`` is checked (a line's policy) and not used; ``corners`` is the walk's
    policy (checked for the supercover too, which has none). ``native=False``: the
    Python path only (``voxline.fast.pure``).
    """
    kind = as_family(family)
    starts_, ends_, _ = checks.batch_args(starts, ends, ties)
    policy = as_corners(corners)
    m, dim = starts_.shape
    region = as_box(box, shape, dim)
    keep_end = as_endpoint(endpoint)
    count = batch.thread_count(threads)
    if _use_kernel(native, dim, starts_, ends_):
        return _kernel_lines(kind, starts_, ends_, policy, region, keep_end, count, out)
    blocks = [_block(kind, tuple(s), tuple(t), policy, region, keep_end, native)
              for s, t in zip(starts_.tolist(), ends_.tolist(), strict=True)]
    offsets = batch.offsets_of(np.array([b.shape[1] for b in blocks], dtype=np.int64))
    total = int(offsets[-1])
    checks.check_length(total, dim, f"the batch of {m} {kind}s")
    wide = not checks.arrays_fit_int32(starts_, ends_)
    block = (np.empty((dim, total), dtype=np.int64 if wide else np.int32) if out is None
             else batch.batch_out(out, dim, total, wide))
    for j, b in enumerate(blocks):
        block[:, offsets[j]:offsets[j + 1]] = b
    return block.T, offsets


def indices_of(family: object, p: PointLike, q: PointLike, ties: object = "symmetric",
               corners: object = "symmetric", box: object = None, shape: object = None,
               endpoint: object = True, out: object = None,
               native: bool = True) -> tuple[np.ndarray, ...]:
    """``indices(p, q, ..., family=family)`` for the walk and the supercover: ``D`` arrays;
    ``out``: an int32 or int64 array of shape ``(D, count)`` to write into."""
    kind = as_family(family)
    p_, q_ = as_points(p, q)
    as_policy(ties)
    policy = as_corners(corners)
    region = as_box(box, shape, len(p_))
    block = _block(kind, p_, q_, policy, region, as_endpoint(endpoint), native)
    if out is None:
        return tuple(block)
    target = batch.line_out(out, len(p_), block.shape[1], not checks.fits_int32(p_, q_), False)
    batch.write_into(block, target)
    return tuple(target)


def rasterize_into(family: str, grid: np.ndarray, starts: np.ndarray, ends: np.ndarray,
                   corners: str, endpoint: bool, weights: np.ndarray | None,
                   code: int, threads: int, native: bool = True) -> None:
    """Add every segment's kept voxels (the walk or the supercover inside ``grid``) to
    ``grid`` (checked by :mod:`.raster`; ``code``: its GRID_CODES entry), in C when the
    batch is in the kernel's range, else segment by segment with ``np.add.at``."""
    m, dim = starts.shape
    if m and _use_kernel(native, dim, starts, ends):
        assert _KERNEL is not None
        _KERNEL.rasterize(_FAMILY_CODE[family], np.ascontiguousarray(starts),
                          np.ascontiguousarray(ends), m, dim, CORNERS.index(corners),
                          None, None, endpoint, weights, grid, code, threads)
        return
    region = ((0,) * dim, grid.shape)
    for j, (s, t) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        block = _block(family, tuple(s), tuple(t), corners, region, endpoint, native)
        np.add.at(grid, tuple(block), 1 if weights is None else weights[j])
