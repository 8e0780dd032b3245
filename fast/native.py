"""``line``, ``indices``, ``lines`` on the C kernel, falling back to the pure path exactly.

The kernel (:mod:`voxline.fast._native`, kernel :data:`KERNEL`) takes D = 2 or 3
and coordinates in int32. Any other call, D = 1 or D >= 4, or a coordinate
outside int32 (up to the int64 limits), goes to :mod:`voxline.fast.pure`,
which is exact there: the caller never sees which path ran, only the result.
Importing this module raises ``ImportError`` when the extension is not built.
"""

from __future__ import annotations

import functools
import os

import numpy as np
from voxline.spec.inputs import Point, PointLike

from . import _native, _raster, batch, checks, clip, pure, real, walks

#: The kernel ``line`` and ``lines`` use: per line, ``kaufman`` for short lines and
#: ``spans2`` for long ones (the rule and its calibration: docs/fast.md).
KERNEL = "auto"


def _choose_isa() -> None:
    """``VOXLINE_ISA`` (baseline, avx2, avx512) forces the kernel's instruction set; else
    the module chose the best one this CPU supports."""
    wanted = os.environ.get("VOXLINE_ISA", "").strip()
    if wanted:
        try:
            _native.set_isa(wanted)
        except ValueError as exc:
            raise ValueError(f"VOXLINE_ISA: {exc}") from None


_choose_isa()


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


#: The output bound ``_native.line`` and ``_native.lines`` check (a global: read per call).
_MAX_VALUES = checks.MAX_VALUES


def _line_into(p: PointLike, q: PointLike, ties: object, out: object,
               transposed: bool) -> np.ndarray:
    """``line``/``indices`` with ``out=``: validated, then written in place (the kernel
    writes straight into ``out`` when its ``(D, n + 1)`` view is C-contiguous int32)."""
    p_, q_, policy, n = checks.line_args(p, q, ties)
    target = batch.line_out(out, len(p_), n + 1, not checks.fits_int32(p_, q_), transposed)
    rows = target.T if transposed else target
    if _native_ok(p_, q_) and rows.dtype == np.int32 and rows.flags.c_contiguous:
        _native.fill(KERNEL, p_, q_, policy, rows)
    else:
        batch.write_into(block(p_, q_, n, policy), rows)
    return target


def line(p: PointLike, q: PointLike, *, ties: str = "symmetric",
         out: np.ndarray | None = None, box: object = None, shape: object = None,
         endpoint: bool = True) -> np.ndarray:
    """The nearest-voxel line from ``p`` to ``q`` as an ``(n + 1, D)`` array.

    Guarantee: equal to ``voxline.spec.line(p, q, ties=ties)``; int32 when every
    coordinate of ``p`` and ``q`` fits int32, else int64. ``out``: an int32 or
    int64 array of shape ``(n + 1, D)`` to write into and return (int64 when a
    coordinate is outside int32; :func:`voxline.fast.batch.line_out`).

    >>> line((0, 0, 0), (27, 11, 4))[:5].tolist()
    [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 0], [4, 2, 1]]
    """
    if real.takes(p, q):  # a float or Fraction endpoint: fast/real.py
        return real.line(p, q, ties=ties, out=out, box=box, shape=shape, endpoint=endpoint)
    if box is None and shape is None and endpoint is True:
        if out is not None:
            return _line_into(p, q, ties, out, True)
        # Fast path: _native.line takes the common call (tuples, lists or int arrays of 2
        # or 3 ints in int32, a valid policy, at most MAX_VALUES coordinates) and returns
        # the (n + 1, D) array made in C; it returns None for anything else, which is
        # then validated the spec's way: same result, same errors.
        voxels = _native.line(KERNEL, p, q, ties, _MAX_VALUES, True)
        return _validated_block(p, q, ties).T if voxels is None else voxels
    if out is None and endpoint is True and clip.holds_line(p, q, box, shape):
        voxels = _native.line(KERNEL, p, q, ties, _MAX_VALUES, True)  # nothing to clip
        if voxels is not None:
            return voxels
    return clip.block(p, q, ties, box, shape, endpoint, _raster, out).T  # fast/clip.py


# voxline.line's common call, line(p, q) or line(p, q, ties=...), is taken in C before any
# Python frame (_native.entry); every other call runs the function above, unchanged.
line = functools.update_wrapper(_native.entry(line, KERNEL, _MAX_VALUES), line)


def indices(p: PointLike, q: PointLike, *, ties: str = "symmetric",
            out: np.ndarray | None = None, box: object = None, shape: object = None,
            endpoint: bool = True, family: str = "line",
            corners: str = "symmetric") -> tuple[np.ndarray, ...]:
    """The line as ``D`` coordinate arrays, for ``grid[indices(p, q)] = 1``.

    ``out``: an int32 or int64 array of shape ``(D, n + 1)``; its rows are returned.
    ``family``: ``"line"``, ``"walk"`` (``corners``) or ``"supercover"``
    (:func:`voxline.fast.walks.indices_of`).
    """
    if real.takes(p, q):  # a float or Fraction endpoint: fast/real.py
        return real.indices(p, q, ties=ties, out=out, box=box, shape=shape,
                            endpoint=endpoint, family=family, corners=corners)
    if family != "line":
        return walks.indices_of(family, p, q, ties, corners, box, shape, endpoint, out,
                               native=True)
    if box is None and shape is None and endpoint is True:
        if out is not None:
            return tuple(_line_into(p, q, ties, out, False))
        block_ = _native.line(KERNEL, p, q, ties, _MAX_VALUES)  # as line(), the (D, n + 1) block
        return tuple(_validated_block(p, q, ties) if block_ is None else block_)
    if out is None and endpoint is True and clip.holds_line(p, q, box, shape):
        block_ = _native.line(KERNEL, p, q, ties, _MAX_VALUES)  # nothing to clip
        if block_ is not None:
            return tuple(block_)
    return tuple(clip.block(p, q, ties, box, shape, endpoint, _raster, out))  # fast/clip.py


def lines(
    starts: object, ends: object, *, ties: str = "symmetric", out: np.ndarray | None = None,
    threads: int | None = None, box: object = None, shape: object = None,
    endpoint: bool = True, family: str = "line", corners: str = "symmetric",
) -> tuple[np.ndarray, np.ndarray]:
    """Many lines in one call: ``(voxels, offsets)``; the loop over lines runs in C.

    Same contract as :func:`voxline.fast.pure.lines`. A batch with D = 2 or 3
    and every coordinate in int32 is computed by the kernel with the GIL
    released, on up to ``threads`` threads (``None``: every usable core), the
    work split by voxel count; the result is the same for any ``threads``. The
    inputs are copied before they are checked, so another thread changing them
    meanwhile cannot change what is computed. Any other batch goes line by line,
    each exactly. ``out``: a ``(D, total)`` int32 or int64 array to write into
    (``total`` from :func:`voxline.fast.batch.line_lengths`). With ``box``,
    ``shape`` or ``endpoint=False``: :func:`voxline.fast.clip.lines`. ``family="walk"``
    (``corners``) or ``"supercover"``: :func:`voxline.fast.walks.lines_of`.
    Float or Fraction endpoints: :func:`voxline.fast.real.lines`.
    """
    if real.takes(starts, ends):  # float or Fraction endpoints: fast/real.py
        return real.lines(starts, ends, ties=ties, out=out, box=box, shape=shape,
                          endpoint=endpoint, family=family, corners=corners,
                          threads=batch.thread_count(threads))
    if family != "line":
        return walks.lines_of(family, starts, ends, ties, corners, box, shape, endpoint, out,
                             threads, native=True)
    if box is not None or shape is not None or endpoint is not True:
        return clip.lines(starts, ends, ties, box, shape, endpoint, _raster, out, threads)
    count = _plain_threads(threads)
    if count:
        # Fast path: _native.lines takes the common call (int32/int64 arrays of 2 or 3
        # columns in int32, out= None or of the batch's size) with no Python work around
        # the kernel, copying the inputs before checking them; None for anything else.
        result = _native.lines(KERNEL, starts, ends, ties, out, count, _MAX_VALUES)
        if result is not None:
            return result  # type: ignore[no-any-return]
    return _checked_lines(starts, ends, ties, out, threads)


def _plain_threads(threads: object) -> int:
    """``threads=`` as a count when it is None or a plain int in range, else 0 (nothing
    raised: :func:`_checked_lines` then raises the error, after the batch's own)."""
    if threads is None:
        return batch.thread_count(None)
    if type(threads) is int and 1 <= threads <= batch.MAX_THREADS:
        return threads
    return 0


def _checked_lines(starts: object, ends: object, ties: object, out: object,
                   threads: object) -> tuple[np.ndarray, np.ndarray]:
    """``lines`` checked in Python: any input the spec accepts, every error."""
    starts_, ends_, policy = checks.batch_args(starts, ends, ties)
    count = batch.thread_count(threads)
    lengths = checks.batch_lengths(starts_, ends_)
    block_, offsets = pure.batch_block(starts_, ends_, lengths, out)
    if starts_.shape[1] not in (2, 3) or not checks.arrays_fit_int32(starts_, ends_):
        return pure.line_by_line(starts_, ends_, lengths, policy, block_, offsets, block)
    _native.fill_many(KERNEL, starts_, ends_, offsets, policy, block_, count)
    return block_.T, offsets
