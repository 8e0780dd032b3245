"""``polyline(points, *, closed=False, ties=...)``: the spec's polyline as arrays, in one batch.

The segments of :mod:`voxline.spec.polyline` go to ``lines`` in one call
with ``endpoint=False`` (each segment's end is the next one's start); an open
polyline then gets its last point appended, which is exactly the end its
last segment left out. Guarantee: equal to ``voxline.spec.polyline``.

Real points (a float or Fraction coordinate): the same rule with the real segments
(:mod:`voxline.fast.real`): every segment's traversal with ``endpoint=False``, the last
segment of an open polyline (or of one whose points are all the same) whole, so its
end voxels are the last segment's own (a real point is no voxel); int64 voxels.

Cost: linear in the points. An ``(m, D)`` integer array goes to the batch
call as two views of itself (no Python work per point: 10**6 points cost what
``lines`` on 10**6 segments costs, in C); a sequence of points is validated
point by point first (its errors name ``points[j]``).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from voxline.spec.inputs import as_policy
from voxline.spec.polyline import as_polyline_points, segments

from . import real


def _array(points: list[list[int]]) -> np.ndarray:
    """int64 when every coordinate fits (``lines`` then checks it), else objects."""
    try:
        return np.array(points, dtype=np.int64)
    except OverflowError:
        return np.array(points, dtype=object)


def polyline(points: object, *, closed: bool = False, ties: str = "symmetric",
             lines: Callable[..., tuple[np.ndarray, np.ndarray]] | None = None,
             family: str = "line", corners: str = "symmetric",
             ) -> tuple[np.ndarray, np.ndarray]:
    """``(voxels, offsets)``: segment ``j`` is ``voxels[offsets[j]:offsets[j + 1]]``.

    ``points``: a sequence of points or an ``(m, D)`` integer array, ``m >= 1``.
    ``voxels`` is ``(total, D)`` (int32 when every coordinate fits, else
    int64), ``offsets`` int64 with one entry per segment plus one.
    ``lines``: the batch function to use (default ``voxline.fast.lines``).
    ``family``: ``"line"`` (``ties``), ``"walk"`` (``corners``) or ``"supercover"``:
    each segment is then that family's half-open traversal (``endpoint=False``
    drops its last voxel, the next segment's start), the same joining rule.

    >>> voxels, offsets = polyline([(0, 0), (3, 1), (3, 3)])
    >>> voxels.tolist(), offsets.tolist()
    ([[0, 0], [1, 0], [2, 1], [3, 1], [3, 2], [3, 3]], [0, 3, 6])
    """
    if not isinstance(closed, bool):
        raise TypeError(f"closed must be True or False, got {type(closed).__name__} {closed!r}")
    policy = as_policy(ties)
    if lines is None:
        from voxline.fast import lines
    extra = {} if family == "line" else {"family": family, "corners": corners}
    if real.takes(points):  # a float or Fraction coordinate: the same rule, real segments
        return _from_table(_real_table(points), closed, policy, lines, extra)
    table = _integer_table(points)
    if table is not None:
        return _from_table(table, closed, policy, lines, extra)
    pts = as_polyline_points(np.asarray(points) if isinstance(points, np.ndarray) else points)
    pieces = segments(pts, closed)
    starts = [list(a) for a, _ in pieces]
    ends = [list(b) for _, b in pieces]
    voxels, offsets = lines(_array(starts), _array(ends), ties=policy, endpoint=False, **extra)
    if closed and any(v != pts[0] for v in pts):
        return voxels, offsets
    last = np.array([pts[-1]], dtype=voxels.dtype)
    offsets = offsets.copy()
    offsets[-1] += 1
    return np.concatenate([voxels, last]), offsets


def _integer_table(points: object) -> np.ndarray | None:
    """``points`` as an int64 ``(m, D)`` array when it is one already (signed or unsigned
    integers inside int64, ``m, D >= 1``); None sends it through the checked path."""
    if type(points) is not np.ndarray or points.ndim != 2 or points.dtype.kind not in "iu":
        return None
    if points.shape[0] < 1 or points.shape[1] < 1:
        return None
    if points.dtype.kind == "u" and points.dtype.itemsize == 8 and (
            points.max() > np.iinfo(np.int64).max):
        return None
    return points.astype(np.int64, copy=False)


def _real_table(points: object) -> np.ndarray:
    """Real points as an ``(m, D)`` float64 or exact object table (errors name
    ``points[j][k]``), ``m >= 1``."""
    if isinstance(points, (list, tuple)):
        dims = [len(v) if hasattr(v, "__len__") else -1 for v in points]
        for j, d in enumerate(dims):
            if d != dims[0]:
                raise ValueError(f"points[{j}] has {d} coordinates, points[0] has {dims[0]}: "
                                 f"every point needs the same dimension")
    table = real.as_real_batch(points, "points")
    if len(table) < 1:
        raise ValueError("points must hold at least one point, got none")
    return table


def _from_table(pts: np.ndarray, closed: bool, policy: str,
                lines: Callable[..., tuple[np.ndarray, np.ndarray]], extra: dict[str, str],
                ) -> tuple[np.ndarray, np.ndarray]:
    """The polyline of a table: the segments are two views of it, one batch call (an
    integer table's end voxel is its last point; a real one's is its last segment's)."""
    if len(pts) == 1:
        starts = ends = pts
    elif closed:
        starts, ends = pts, np.roll(pts, -1, axis=0)
    else:
        starts, ends = pts[:-1], pts[1:]
    voxels, offsets = lines(starts, ends, ties=policy, endpoint=False, **extra)
    if closed and bool((pts != pts[0]).any()):
        return voxels, offsets
    offsets = offsets.copy()
    if pts.dtype.kind in "iu":
        offsets[-1] += 1
        return np.concatenate([voxels, pts[-1:].astype(voxels.dtype)]), offsets
    last = lines(starts[-1:], ends[-1:], ties=policy, **extra)[0]  # endpoint=True
    offsets[-1] = offsets[-2] + len(last)
    return np.concatenate([voxels[:offsets[-2]], last.astype(voxels.dtype)]), offsets
