"""A polyline: consecutive segments joined without repeating their shared vertices.

Definition. For points ``P_0, ..., P_{m-1}`` (``m >= 1``, one dimension) the
segments are ``(P_0, P_1), ..., (P_{m-2}, P_{m-1})``, plus ``(P_{m-1}, P_0)``
when ``closed``. Every segment contributes its half-open line
(:func:`voxline.spec.line` with ``endpoint=False``: its end is the next
segment's start), except the last segment of an open polyline, which keeps
its end ``P_{m-1}``. A single point is one segment ``(P_0, P_0)``. When every
point is the same, open or closed, the polyline is the one voxel ``P_0`` (in
its last segment). Segment ``j``'s voxels are
``voxels[offsets[j]:offsets[j + 1]]``; a segment of length 0 contributes none.
"""

from __future__ import annotations

from collections.abc import Sequence

from .inputs import Point, PointLike, as_point, as_policy
from .line import line


def as_polyline_points(points: Sequence[PointLike]) -> list[Point]:
    """The points as tuples of one dimension; errors name ``points[j]``."""
    if isinstance(points, (str, bytes)) or not hasattr(points, "__len__"):
        raise TypeError(f"points must be a sequence of points, got {type(points).__name__}")
    checked = [as_point(v, f"points[{j}]") for j, v in enumerate(points)]
    if not checked:
        raise ValueError("points must hold at least one point, got none")
    for j, v in enumerate(checked):
        if len(v) != len(checked[0]):
            raise ValueError(f"points[{j}] has {len(v)} coordinates, points[0] has "
                             f"{len(checked[0])}: every point needs the same dimension")
    return checked


def segments(points: list[Point], closed: bool) -> list[tuple[Point, Point]]:
    """The segments of the definition, in order."""
    if len(points) == 1:
        return [(points[0], points[0])]
    pairs = list(zip(points[:-1], points[1:], strict=True))
    return [*pairs, (points[-1], points[0])] if closed else pairs


def polyline(
    points: Sequence[PointLike], *, closed: bool = False, ties: str = "symmetric"
) -> tuple[list[Point], list[int]]:
    """``(voxels, offsets)`` of the polyline through ``points`` (see the module doc).

    >>> polyline([(0, 0), (3, 1), (3, 3)])
    ([(0, 0), (1, 0), (2, 1), (3, 1), (3, 2), (3, 3)], [0, 3, 6])
    """
    if not isinstance(closed, bool):
        raise TypeError(f"closed must be True or False, got {type(closed).__name__} {closed!r}")
    policy = as_policy(ties)
    pts = as_polyline_points(points)
    pieces = segments(pts, closed)
    voxels: list[Point] = []
    offsets = [0]
    one_voxel = all(v == pts[0] for v in pts)
    for j, (a, b) in enumerate(pieces):
        keep_end = j == len(pieces) - 1 and (not closed or one_voxel)
        voxels += line(a, b, ties=policy, endpoint=keep_end)
        offsets.append(len(voxels))
    return voxels, offsets
