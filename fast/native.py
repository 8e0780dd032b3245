"""``line``, ``indices``, ``lines`` on the C kernel, falling back to the pure path exactly.

The kernel (:mod:`voxline.fast._native`, kernel :data:`KERNEL`) takes D = 2 or 3
and coordinates in int32. Any other call, D = 1 or D >= 4, or a coordinate
outside int32 (up to the int64 limits), goes to :mod:`voxline.fast.pure`,
which is exact there: the caller never sees which path ran, only the result.
Importing this module raises ``ImportError`` when the extension is not built.
"""

from __future__ import annotations

import numpy as np
from voxline.spec.inputs import Point, PointLike

from . import _native, checks, pure

#: The kernel ``line`` and ``lines`` use: the span algorithm with the double step.
KERNEL = "spans2"


def _native_ok(p: Point, q: Point) -> bool:
    return len(p) in (2, 3) and checks.fits_int32(p, q)


def block(p: Point, q: Point, n: int, ties: str) -> np.ndarray:
    """The ``(D, n + 1)`` block of a validated line, by the kernel when it applies."""
    if not _native_ok(p, q):
        return pure.block(p, q, n, ties)
    out = np.empty((len(p), n + 1), dtype=np.int32)
    _native.fill(KERNEL, p, q, ties, out)
    return out


def _validated_block(p: PointLike, q: PointLike, ties: object) -> np.ndarray:
    """The block of any call, after the spec's validation (errors as the spec's)."""
    p_, q_, policy, n = checks.line_args(p, q, ties)
    return block(p_, q_, n, policy)


#: Arguments of the fast path ``_native.line``: the allocator and the dtype of the block.
_EMPTY, _INT32 = np.empty, np.dtype(np.int32)


def line(p: PointLike, q: PointLike, *, ties: str = "symmetric") -> np.ndarray:
    """The nearest-voxel line from ``p`` to ``q`` as an ``(n + 1, D)`` array.

    Guarantee: equal to ``voxline.spec.line(p, q, ties=ties)``; int32 when every
    coordinate of ``p`` and ``q`` fits int32, else int64.

    >>> line((0, 0, 0), (27, 11, 4))[:5].tolist()
    [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 0], [4, 2, 1]]
    """
    # Fast path: _native.line takes the common call (tuples, lists or int
    # arrays of 2 or 3 ints in int32, a valid policy, at most MAX_VOXELS voxels) with no
    # Python work around the kernel; it returns None for anything else, which
    # is then validated the spec's way: same result, same errors.
    out = _native.line(KERNEL, p, q, ties, _EMPTY, _INT32, checks.MAX_VOXELS)
    return (_validated_block(p, q, ties) if out is None else out).T


def indices(p: PointLike, q: PointLike, *, ties: str = "symmetric") -> tuple[np.ndarray, ...]:
    """The line as ``D`` coordinate arrays, for ``grid[indices(p, q)] = 1``."""
    out = _native.line(KERNEL, p, q, ties, _EMPTY, _INT32, checks.MAX_VOXELS)  # as in line()
    return tuple(_validated_block(p, q, ties) if out is None else out)


def lines(
    starts: object, ends: object, *, ties: str = "symmetric"
) -> tuple[np.ndarray, np.ndarray]:
    """Many lines in one call: ``(voxels, offsets)``; the loop over lines runs in C.

    Same contract as :func:`voxline.fast.pure.lines`. A batch with D = 2 or 3
    and every coordinate in int32 is computed by one kernel call with the GIL
    released; any other batch line by line, each exactly.
    """
    starts_, ends_, policy = checks.batch_args(starts, ends, ties)
    lengths = checks.batch_lengths(starts_, ends_)
    if starts_.shape[1] not in (2, 3) or not checks.arrays_fit_int32(starts_, ends_):
        return pure.batch(starts_, ends_, lengths, policy, block)
    offsets = np.zeros(len(starts_) + 1, dtype=np.int64)
    np.cumsum(lengths, out=offsets[1:])
    out = np.empty((starts_.shape[1], int(offsets[-1])), dtype=np.int32)
    _native.fill_many(KERNEL, starts_, ends_, offsets, policy, out)
    return out.T, offsets
