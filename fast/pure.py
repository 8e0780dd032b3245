"""The span algorithm in pure Python plus NumPy: ``line``, ``indices``, ``lines``.

Each axis of the line is a row of ``n + 1`` values, built independently:

- ``e == 0``: the constant ``p_k``;
- ``e == n`` (a driving axis): ``p_k, p_k + s, ..., q_k``;
- ``0 < e < n`` (a minor axis): the change points of :mod:`voxline.fast.spans`
  (half computed, half mirrored, two spans per decision), then the ``e + 1``
  values ``p_k + s*y`` each repeated over its span with ``np.repeat``. Python
  does constant work per span, NumPy writes the voxels.

Rows are assembled into one ``(D, n + 1)`` block (the native kernel's layout),
and ``line`` returns its transposed view of shape ``(n + 1, D)``. Exact for
coordinates in the whole int64 range and any dimension ``D >= 1``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from voxline.spec.inputs import Point, PointLike

from . import batch, checks, clip, real, walks
from .spans import change_points, run_lengths


def axis_row(a: int, b: int, n: int, ties: str, dtype: type) -> np.ndarray:
    """The ``n + 1`` values of one coordinate running from ``a`` (at p) to ``b`` (at q)."""
    e, s = abs(b - a), (1 if b >= a else -1)
    if e == 0:
        return np.full(n + 1, a, dtype=dtype)
    values = a + s * np.arange(e + 1, dtype=np.int64)  # between a and b: no overflow
    if e == n:
        return values.astype(dtype)
    c = change_points(n, e, ties, s < 0, a % 2)
    return np.repeat(values, run_lengths(n, c)).astype(dtype)


def block(p: Point, q: Point, n: int, ties: str) -> np.ndarray:
    """The line as a ``(D, n + 1)`` block: one row per axis (validated arguments)."""
    dtype = checks.output_dtype(p, q)
    out = np.empty((len(p), n + 1), dtype=dtype)
    for k, (a, b) in enumerate(zip(p, q, strict=True)):
        out[k] = axis_row(a, b, n, ties, dtype)
    return out


def line(p: PointLike, q: PointLike, *, ties: str = "symmetric",
         out: np.ndarray | None = None, box: object = None, shape: object = None,
         endpoint: bool = True) -> np.ndarray:
    """The nearest-voxel line from ``p`` to ``q`` as an ``(n + 1, D)`` array.

    Guarantee: ``line(p, q, ties=t).tolist()`` equals ``voxline.spec.line(p, q,
    ties=t)`` (as lists) for every policy and every ``D >= 1``; int32 when every
    coordinate of ``p`` and ``q`` fits int32, else int64. ``out``: an int32 or
    int64 array of shape ``(n + 1, D)`` to write into and return
    (:func:`voxline.fast.batch.line_out`).

    >>> line((0, 0, 0), (27, 11, 4))[:5].tolist()
    [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 0], [4, 2, 1]]

    ``box``, ``shape``, ``endpoint``: the spec's clipped, half-open line,
    only the kept steps generated (:mod:`voxline.fast.clip`).
    """
    if real.takes(p, q):  # a float or Fraction endpoint: fast/real.py
        return real.line(p, q, ties=ties, out=out, box=box, shape=shape, endpoint=endpoint)
    if box is not None or shape is not None or endpoint is not True:
        return clip.block(p, q, ties, box, shape, endpoint, None, out).T
    p_, q_, policy, n = checks.line_args(p, q, ties)
    if out is None:
        return block(p_, q_, n, policy).T
    target = batch.line_out(out, len(p_), n + 1, not checks.fits_int32(p_, q_), True)
    batch.write_into(block(p_, q_, n, policy), target.T)
    return target


def indices(p: PointLike, q: PointLike, *, ties: str = "symmetric",
            out: np.ndarray | None = None, box: object = None, shape: object = None,
            endpoint: bool = True, family: str = "line",
            corners: str = "symmetric") -> tuple[np.ndarray, ...]:
    """The line as ``D`` coordinate arrays, for ``grid[indices(p, q)] = 1``.

    ``out``: an int32 or int64 array of shape ``(D, n + 1)``; its rows are returned.

    >>> [a.tolist() for a in indices((0, 0), (4, 2))]
    [[0, 1, 2, 3, 4], [0, 0, 1, 2, 2]]

    ``family``: ``"line"``, ``"walk"`` (``corners``) or ``"supercover"``
    (:func:`voxline.fast.walks.indices_of`).
    """
    if real.takes(p, q):  # a float or Fraction endpoint: fast/real.py
        return real.indices(p, q, ties=ties, out=out, box=box, shape=shape,
                            endpoint=endpoint, family=family, corners=corners)
    if family != "line":
        return walks.indices_of(family, p, q, ties, corners, box, shape, endpoint, out,
                               native=False)
    if box is not None or shape is not None or endpoint is not True:
        return tuple(clip.block(p, q, ties, box, shape, endpoint, None, out))
    p_, q_, policy, n = checks.line_args(p, q, ties)
    if out is None:
        return tuple(block(p_, q_, n, policy))
    target = batch.line_out(out, len(p_), n + 1, not checks.fits_int32(p_, q_), False)
    batch.write_into(block(p_, q_, n, policy), target)
    return tuple(target)


def batch_block(starts: np.ndarray, ends: np.ndarray, lengths: np.ndarray,
                out: object) -> tuple[np.ndarray, np.ndarray]:
    """The ``(D, total)`` block a batch is written into (``out``, checked, or a new one)
    and its offsets."""
    offsets = batch.offsets_of(lengths)
    wide = not checks.arrays_fit_int32(starts, ends)
    dim, total = starts.shape[1], int(offsets[-1])
    if out is not None:
        return batch.batch_out(out, dim, total, wide), offsets
    return np.empty((dim, total), dtype=np.int64 if wide else np.int32), offsets


def line_by_line(
    starts: np.ndarray,
    ends: np.ndarray,
    lengths: np.ndarray,
    ties: str,
    out: np.ndarray,
    offsets: np.ndarray,
    line_block: Callable[[Point, Point, int, str], np.ndarray] = block,
) -> tuple[np.ndarray, np.ndarray]:
    """``lines`` on validated int64 arrays and their lengths ``n + 1``, line by line,
    into the block ``out`` (:func:`batch_block`)."""
    for j, (s, t) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        n = int(lengths[j]) - 1
        out[:, offsets[j]:offsets[j + 1]] = line_block(tuple(s), tuple(t), n, ties)
    return out.T, offsets


def lines(
    starts: object, ends: object, *, ties: str = "symmetric", out: np.ndarray | None = None,
    threads: int | None = None, box: object = None, shape: object = None,
    endpoint: bool = True, family: str = "line", corners: str = "symmetric",
) -> tuple[np.ndarray, np.ndarray]:
    """Many lines in one call: ``(voxels, offsets)``.

    Line ``j`` is ``voxels[offsets[j]:offsets[j + 1]]``.
    ``starts`` and ``ends`` have shape ``(m, D)`` and an integer dtype;
    ``voxels`` has shape ``(total, D)`` (int32 when every coordinate fits,
    else int64) and ``offsets`` has ``m + 1`` int64 entries from 0 to ``total``.
    ``out``: a ``(D, total)`` array to write into (:func:`voxline.fast.batch.batch_out`);
    ``threads`` is checked like the native path's and has no effect here (one thread).
    With ``box``, ``shape`` or ``endpoint=False`` every line is clipped (:mod:`.clip`).
    ``family="walk"`` (``corners``) or ``"supercover"``: :func:`voxline.fast.walks.lines_of`.
    """
    if real.takes(starts, ends):  # float or Fraction endpoints: fast/real.py
        batch.thread_count(threads)
        return real.lines(starts, ends, ties=ties, out=out, box=box, shape=shape,
                          endpoint=endpoint, family=family, corners=corners)
    if family != "line":
        return walks.lines_of(family, starts, ends, ties, corners, box, shape, endpoint, out,
                             threads, native=False)
    if box is not None or shape is not None or endpoint is not True:
        return clip.lines(starts, ends, ties, box, shape, endpoint, None, out, threads)
    starts_, ends_, policy = checks.batch_args(starts, ends, ties)
    batch.thread_count(threads)
    lengths = checks.batch_lengths(starts_, ends_)
    block_, offsets = batch_block(starts_, ends_, lengths, out)
    return line_by_line(starts_, ends_, lengths, policy, block_, offsets)
