"""The 6-connected walk between real endpoints, by its definition, in exact integers.

Definition (issue 20, ``docs/real-endpoints.md``): the walk of
:mod:`voxline.spec.walk` with rational ``p``, ``q``. It starts in the voxel
the segment is in just after it leaves ``p`` (the end-voxel rule of
:mod:`voxline.spec.real`; on an axis with ``d_k == 0`` an endpoint on a face
is in the upper voxel) and makes one face move, ``+-1`` on axis ``k`` toward
``q``, each time ``0 < t < 1`` at which ``S(t) = p + t*d`` crosses a
half-integer plane ``x_k = j + 1/2``. Moves at the same time (an edge, a
vertex) are made in the order of the corner policy (:mod:`voxline.spec.corners`).
A plane met at ``t = 0`` or ``t = 1`` is no move: an endpoint on a face is
already on the segment's side of it, so the last voxel is the end-voxel
rule's voxel of ``q``.

In integers, with ``P = L*p``, ``Q = L*q``, ``D = Q - P``: the ``i``-th plane
crossed on axis ``k`` (``i = 1, 2, ...``) is crossed at
``t = (first_k + 2*L*(i - 1)) / (2*|D_k|)``, ``0 < first_k <= 2*L``
(:func:`axis_crossings`). For integer endpoints (``L == 1``, ``first_k == 1``)
these are the times ``(2i - 1) / (2|d_k|)`` of :mod:`voxline.spec.crossings`,
so the walk is :func:`voxline.spec.walk` exactly (tested, and in ``proofs/real.py``).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from ._select import select
from .box import all_but_last, as_box, as_endpoint, kept
from .corners import as_corners, order_at
from .inputs import Point, PointLike, as_real_points

__all__ = ["axis_crossings", "crossing_time", "iter_walk", "start_voxel", "walk", "walk_length"]

#: A time ``num / den`` (``den > 0``) as an integer pair.
Time = tuple[int, int]


def axis_crossings(pk: Any, qk: Any, scale: Any) -> tuple[Any, Any, Any]:
    """``(start, count, first)`` on one axis: the start voxel's coordinate, the planes crossed.

    ``pk``, ``qk`` are ``L*p_k``, ``L*q_k``. ``count`` half-integer planes
    ``j + 1/2`` lie strictly between ``p_k`` and ``q_k``: from ``j0`` to ``j1``,
    ``2*lo < (2j + 1)*L < 2*hi`` for the lower and upper end ``lo``, ``hi``. The
    first of them from ``p`` is crossed at ``t = first / (2*|qk - pk|)``, the
    others ``2*L`` apart in that numerator. ``start`` is the voxel next to the
    first plane on ``p``'s side (for ``count == 0`` the one holding the whole
    axis range); for ``qk == pk`` it is ``floor(p_k + 1/2)`` and ``count == 0``.
    Integer operations and :func:`select` only: ``proofs/real.py`` evaluates it.
    """
    up, down = qk > pk, qk < pk
    lo, hi = select(up, pk, qk), select(up, qk, pk)
    j0 = (2 * lo - scale) // (2 * scale) + 1
    j1 = -(-(2 * hi - scale) // (2 * scale)) - 1
    count = select(j1 - j0 + 1 > 0, j1 - j0 + 1, 0)  # 0 when qk == pk: no plane inside
    still = (2 * pk + scale) // (2 * scale)
    start = select(up, j0, select(down, j1 + 1, still))
    first = select(up, (2 * j0 + 1) * scale - 2 * pk,
                   select(down, 2 * pk - (2 * j1 + 1) * scale, 2 * scale))
    return start, count, first


def crossing_time(first: Any, scale: Any, size: Any, done: Any) -> tuple[Any, Any]:
    """The time of an axis's crossing after ``done`` others: ``(first + 2*L*done) / size``.

    ``first`` is :func:`axis_crossings`' numerator of the first crossing,
    ``size`` is ``2*|qk - pk|``; the planes are ``L`` apart in ``L*x``, so
    ``2*L`` apart in the numerator. Integer operations only: ``proofs/real.py``
    evaluates it.
    """
    return first + 2 * scale * done, size


def _earlier(t: Time, u: Time) -> bool:
    return t[0] * u[1] < u[0] * t[1]


def _same(t: Time, u: Time) -> bool:
    return t[0] * u[1] == u[0] * t[1]


def iter_corners(big_p: Point, big_q: Point, scale: int) -> Iterator[tuple[Time, tuple[int, ...]]]:
    """Yield every crossing time ``0 < t < 1`` in increasing order, with the axes crossing then.

    As :func:`voxline.spec.crossings.iter_corners`, for scaled real endpoints;
    one counter per axis.
    """
    axes = [axis_crossings(a, b, scale) for a, b in zip(big_p, big_q, strict=True)]
    size = [2 * abs(b - a) for a, b in zip(big_p, big_q, strict=True)]
    done = [0] * len(axes)
    while True:
        live = [k for k, (_, count, _) in enumerate(axes) if done[k] < count]
        if not live:
            return
        times = {k: crossing_time(axes[k][2], scale, size[k], done[k]) for k in live}
        first = times[live[0]]
        for k in live[1:]:
            if _earlier(times[k], first):
                first = times[k]
        crossing = tuple(k for k in live if _same(times[k], first))
        for k in crossing:
            done[k] += 1
        yield first, crossing


def _start(big_p: Point, big_q: Point, scale: int) -> Point:
    return tuple(axis_crossings(a, b, scale)[0] for a, b in zip(big_p, big_q, strict=True))


def start_voxel(p: PointLike, q: PointLike) -> Point:
    """The walk's first voxel: the one the segment is in just after it leaves ``p``.

    >>> start_voxel((0.5, 0.5), (-1, 2))  # on an edge: x goes down, y goes up
    (0, 1)
    """
    return _start(*as_real_points(p, q))


def walk_length(p: PointLike, q: PointLike) -> int:
    """``N``: the number of half-integer planes strictly inside the segment; ``N + 1`` voxels."""
    big_p, big_q, scale = as_real_points(p, q)
    return sum(axis_crossings(a, b, scale)[1] for a, b in zip(big_p, big_q, strict=True))


def _voxels(big_p: Point, big_q: Point, scale: int, corners: str) -> Iterator[Point]:
    steps = tuple((b > a) - (b < a) for a, b in zip(big_p, big_q, strict=True))
    forward = big_p <= big_q
    v = list(_start(big_p, big_q, scale))
    yield tuple(v)
    for (num, den), axes in iter_corners(big_p, big_q, scale):
        for k in order_at(corners, len(v), num, den, forward):
            if k in axes:
                v[k] += steps[k]
                yield tuple(v)


def iter_walk(
    p: PointLike,
    q: PointLike,
    *,
    corners: str = "symmetric",
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> Iterator[Point]:
    """Yield the voxels of :func:`walk` lazily, in memory ``O(D)``.

    >>> next(iter_walk((0.5, 0.25), (3.75, 2.0)))
    (1, 0)
    """
    big_p, big_q, scale = as_real_points(p, q)
    corners = as_corners(corners)
    region = as_box(box, shape, len(big_p))
    keep_last = as_endpoint(endpoint)
    voxels = _voxels(big_p, big_q, scale, corners)
    if not keep_last:
        voxels = all_but_last(voxels)
    return kept(voxels, region)


def walk(
    p: PointLike,
    q: PointLike,
    *,
    corners: str = "symmetric",
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> list[Point]:
    """The 6-connected walk from real ``p`` to real ``q``: every voxel the segment passes through.

    Guarantee: ``N + 1`` voxels (:func:`walk_length`), from the end-voxel
    rule's voxel of ``p`` to that of ``q``, each one face move toward ``q``
    from the previous, in the order the segment crosses the half-integer
    planes (corners by ``corners``); every voxel's closed cube meets the
    segment. For integer endpoints ``walk(p, q) == spec.walk(p, q)`` for every
    corner policy. ``endpoint``, ``box``, ``shape`` as for :func:`voxline.spec.walk`.

    >>> walk((0.5, 0.25), (3.75, 2.0))
    [(1, 0), (1, 1), (2, 1), (3, 1), (3, 2), (4, 2)]
    """
    return list(iter_walk(p, q, corners=corners, box=box, shape=shape, endpoint=endpoint))
