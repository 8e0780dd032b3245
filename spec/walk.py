"""The 6-connected (face-connected) walk along a segment, by its definition, exactly.

Definition. A voxel ``v`` is the closed cube ``[v - 1/2, v + 1/2]^D``; the
segment is ``S(t) = p + t*d``, ``d = q - p``, ``0 <= t <= 1``. The walk starts in
the voxel of ``p`` and follows ``S``: each time ``S`` crosses a half-integer
plane ``x_k = m + 1/2`` (``0 < t < 1``, ``d_k != 0``) it makes one face move,
``+-1`` on axis ``k`` in the direction of ``d_k``. Where ``S`` crosses several
planes at the same ``t`` (it passes exactly through an edge or a vertex of the
grid) their moves are made one after another in the order the corner policy
``corners`` gives (:mod:`voxline.spec.corners`); the voxels in between form
the *corner chain*. So the walk is: every voxel whose interior ``S`` passes
through, in order, and at every corner exactly one chain of face moves.

For integer ``p``, ``q`` (what this module accepts) axis ``k`` crosses at
``t = (2j - 1) / (2|d_k|)``, ``j = 1 .. |d_k|`` (:mod:`voxline.spec.crossings`),
so the walk has exactly ``N + 1`` voxels ``V(0) = p, ..., V(N) = q``,
``N = sum_k |d_k|``, and consecutive voxels differ by one unit on one axis.
``V(i)`` is ``p`` moved by the first ``i`` moves in that order.

Stated consequences (all tested in ``tests/test_walk_spec.py``; the count,
the face moves, the walk within the supercover and the symmetric policy at
corners also proved in ``proofs/walk.py``, see ``docs/traversal.md``): every
voxel of the walk meets ``S`` (it lies in
:func:`voxline.spec.supercover.supercover`), and the supercover is, as a set,
the union of the walks over every order of the axes (over :data:`CORNERS` for
``D <= 3``). With ``corners="symmetric"``: ``walk(q, p) == walk(p, q)[::-1]``
for every ``p``, ``q``, and ``V(i) + V(N - i) == p + q`` for every ``i`` except
the indices strictly inside a corner chain at ``t = 1/2`` (where no
face-connected walk can be symmetric: ``(0, 0, 0) -> (1, 1, 1)``).

Written for rational points: nothing above needs ``p``, ``q`` integer except
the crossing times and the count ``N``. Rational endpoints (issue 20) are
:mod:`voxline.spec.real_walk`: it adds the end-voxel rule (an endpoint on a
face is in the voxel on the segment's side; a segment lying in a face plane
takes the upper side) and equals this module on integer endpoints.

Integer arithmetic only (times are integer pairs compared by
cross-multiplication). Nothing here is written for speed.
"""

from __future__ import annotations

from collections.abc import Iterator

from .box import all_but_last, as_box, as_endpoint, kept
from .corners import CORNERS, as_corners, order_at
from .crossings import (
    Time,
    crossed_before,
    crossed_by,
    crossing_time,
    earlier,
    iter_corners,
    lengths,
)
from .inputs import Point, PointLike, as_points, as_step

__all__ = ["CORNERS", "iter_walk", "walk", "walk_length", "walk_voxel"]


def _sign(x: int) -> int:
    return (x > 0) - (x < 0)


def _moves(p: Point, q: Point, corners: str) -> Iterator[int]:
    """The axis of every face move of the walk, in order (``N`` of them)."""
    dim, forward = len(p), p <= q
    for (num, den), axes in iter_corners(p, q):
        for k in order_at(corners, dim, num, den, forward):
            if k in axes:
                yield k


def _voxels(p: Point, q: Point, corners: str) -> Iterator[Point]:
    """``V(0), ..., V(N)``: ``p``, then ``p`` after each move."""
    steps = tuple(_sign(b - a) for a, b in zip(p, q, strict=True))
    v = list(p)
    yield p
    for k in _moves(p, q, corners):
        v[k] += steps[k]
        yield tuple(v)


def walk_length(p: PointLike, q: PointLike) -> int:
    """``N = sum_k |q_k - p_k|``: the walk from ``p`` to ``q`` has ``N + 1`` voxels."""
    p_, q_ = as_points(p, q)
    return sum(lengths(p_, q_))


def _move_time(size: tuple[int, ...], i: int) -> Time:
    """The time of the ``i``-th move (``1 <= i <= N``): the ``i``-th smallest crossing time.

    For each axis, binary search for its first crossing by which ``i`` moves
    have been made; the earliest of those is the time of move ``i``.
    """
    def total(t: Time) -> int:
        return sum(crossed_by(a, t) for a in size)

    best: Time | None = None
    for a in size:
        if a == 0 or total(crossing_time(a, a)) < i:
            continue
        lo, hi = 1, a
        while lo < hi:
            mid = (lo + hi) // 2
            if total(crossing_time(mid, a)) >= i:
                hi = mid
            else:
                lo = mid + 1
        t = crossing_time(lo, a)
        if best is None or earlier(t, best):
            best = t
    assert best is not None  # some axis makes its last move at or after move i
    return best


def _walk_voxel(p: Point, q: Point, i: int, corners: str) -> Point:
    size = lengths(p, q)
    if i == 0:
        return p
    t = _move_time(size, i)
    before = [crossed_before(a, t) for a in size]
    crossing = {k for k, a in enumerate(size) if crossed_by(a, t) > before[k]}
    order = order_at(corners, len(p), t[0], t[1], p <= q)
    moving = [k for k in order if k in crossing][: i - sum(before)]
    return tuple(
        a + _sign(b - a) * (before[k] + (k in moving))
        for k, (a, b) in enumerate(zip(p, q, strict=True))
    )


def walk_voxel(p: PointLike, q: PointLike, i: int, *, corners: str = "symmetric") -> Point:
    """The voxel ``V(i)`` of the walk from ``p`` to ``q``, without walking to it.

    Guarantee: ``walk_voxel(p, q, i, corners=c) == walk(p, q, corners=c)[i]``
    for every ``0 <= i <= N``; any other ``i`` raises ``IndexError``.
    ``O(D^2 log N)`` exact integer operations: the time of move ``i`` is found
    by binary search on each axis's crossings, then every axis's count of
    moves made by then is read off in closed form.

    >>> walk_voxel((0, 0, 0), (27, 11, 4), 20)
    (13, 5, 2)
    """
    p_, q_ = as_points(p, q)
    corners = as_corners(corners)
    return _walk_voxel(p_, q_, as_step(i, sum(lengths(p_, q_))), corners)


def iter_walk(
    p: PointLike,
    q: PointLike,
    *,
    corners: str = "symmetric",
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> Iterator[Point]:
    """Yield the voxels ``V(0), ..., V(N)`` of the walk from ``p`` to ``q`` lazily.

    Guarantee: the same voxels as :func:`walk`, one at a time, in memory
    ``O(D)``. The arguments are validated when this function is called, not at
    the first ``next()``. With ``box`` or ``shape`` every voxel of the full
    walk is still visited (this is the definition).

    >>> next(iter_walk((0, 0, 0), (27, 11, 4)))
    (0, 0, 0)
    """
    p_, q_ = as_points(p, q)
    corners = as_corners(corners)
    region = as_box(box, shape, len(p_))
    keep_last = as_endpoint(endpoint)
    voxels = _voxels(p_, q_, corners)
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
    """The 6-connected walk from ``p`` to ``q``, both included: every voxel ``S`` passes through.

    Guarantee: ``N + 1`` voxels, ``N = sum_k |q_k - p_k|``, from ``p`` to ``q``,
    each one face move (one unit on one axis, toward ``q``) from the previous;
    the moves are made in the order in which the segment crosses the
    half-integer planes, and at a corner (several planes crossed at the same
    time) in the order of ``corners`` (one of :data:`CORNERS`). Exact for
    integers of any size.

    Clipping and half-open segments (the definition, by filtering, as for
    :func:`voxline.spec.line`): ``endpoint=False`` drops ``V(N) = q`` (for
    ``p == q`` the walk is then empty); ``shape=s`` keeps the voxels with
    ``0 <= v_k < s_k`` and ``box=(lo, hi)`` those with ``lo_k <= v_k < hi_k``,
    in their order on the full walk.

    >>> walk((0, 0), (3, 1))  # a corner at t = 1/2: x moves, then y
    [(0, 0), (1, 0), (2, 0), (2, 1), (3, 1)]
    >>> walk((0, 0), (2, 2), corners="yxz")
    [(0, 0), (0, 1), (1, 1), (1, 2), (2, 2)]
    """
    return list(iter_walk(p, q, corners=corners, box=box, shape=shape, endpoint=endpoint))
