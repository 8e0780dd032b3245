"""The nearest-voxel line between real endpoints, by its definition, in exact arithmetic.

Definition (issue 20; ``docs/real-endpoints.md`` has the literature and the
proofs). The endpoints ``p``, ``q`` are rational (every float is one); let
``d = q - p`` and ``S(t) = p + t*d``, ``0 <= t <= 1``.

- **One point.** If ``d == 0`` the line is the one voxel :func:`end_voxels` gives.
- **Driving axis.** ``a`` is the axis of largest ``|d_k|``, the lowest index
  when several tie.
- **End voxels.** ``V_start`` is the voxel the segment is in just after it
  leaves ``p``, ``V_end`` the voxel it is in just before it reaches ``q``:
  each coordinate is the nearest integer; a coordinate exactly half way
  (the point lies on a face) goes in the direction the segment comes from or
  goes to (at ``p``: up when ``d_k > 0``, down when ``d_k < 0``; at ``q`` the
  other way round), and on an axis with ``d_k == 0`` by the tie policy.
- **Planes.** For every integer ``m`` strictly between ``p_a`` and ``q_a``
  (so ``0 < t_m < 1``, ``t_m = (m - p_a) / d_a``), in order from ``p``, one
  voxel: ``m`` on axis ``a``, and on every other axis ``k`` the integer
  nearest to ``S_k(t_m)``; a tie (``S_k(t_m)`` half way between two integers)
  goes by ``ties`` (:func:`tie_goes_down`).
- **The line** is ``V_start``, the plane voxels, ``V_end``, with a voxel
  equal to the one before it dropped (only an end voxel can repeat its
  neighbour: the plane voxels differ on axis ``a``).

For integer ``p``, ``q`` this is exactly :func:`voxline.spec.line` for every
policy (``V_start = p``, ``V_end = q``, the planes are the steps ``0 < i < n``
at ``t = i/n``): tested, and proved for all integers by z3 (``proofs/real.py``).

The endpoints are read exactly (:func:`voxline.spec.inputs.as_real_points`)
and scaled to integers ``P = L*p``, ``Q = L*q`` over one common denominator
``L``; every function below is integer arithmetic, ``divmod`` and
:func:`~voxline.spec._select.select` on those, so ``proofs/`` evaluates them
on z3 terms. No floating point anywhere. Nothing here is written for speed.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from ._select import select
from .box import all_but_last, as_box, as_endpoint, kept
from .inputs import Point, PointLike, as_policy, as_real_points, distance
from .line import nearest

__all__ = ["driving_axis", "end_voxels", "iter_line", "line"]


def tie_goes_down(ties: str, tnum: Any, tden: Any, dk: Any, equal: Any, lower: Any) -> Any:
    """Whether a tie between ``lower`` and ``lower + 1`` goes to ``lower``.

    The tie is at time ``t = tnum / tden`` (``tden > 0``) on an axis that moves
    by ``dk`` (any sign; the scale does not matter); ``equal`` is whether
    ``|d_k| == |d_a|`` (the axis is as steep as the driving axis). "Toward
    ``p``" is down exactly when ``dk > 0``, "toward ``q``" when ``dk < 0``, and
    on an axis with ``dk == 0`` neither: the tie goes up.

    ``symmetric``: toward ``p`` when ``2t < 1``, toward ``q`` when ``2t > 1``,
    down at ``2t == 1`` (up on an axis with ``dk == 0``, as everywhere on it)
    -- except on an axis with ``equal``, where it is the other way round
    (toward ``q`` first, then toward ``p``). Such an axis only has ties with
    non-integer endpoints, and then at every plane; the integer rule would
    jump two voxels there, at the middle (``docs/real-endpoints.md``).
    ``start``: toward ``p``; ``end``: toward ``q``; ``floor``; ``ceil``;
    ``even``: the even one of ``lower``, ``lower + 1``.
    """
    if ties == "symmetric":
        first = select(equal, dk < 0, dk > 0)
        second = select(equal, dk > 0, dk < 0)
        twice = 2 * tnum
        return select(twice < tden, first, select(twice > tden, second, dk != 0))
    if ties == "start":
        return dk > 0
    if ties == "end":
        return dk < 0
    if ties == "floor":
        return True
    if ties == "ceil":
        return False
    return lower % 2 == 0  # "even"


def plane_coordinate(ties: str, pk: Any, dk: Any, pa: Any, da: Any, m: Any, scale: Any) -> Any:
    """``V_k`` at the plane ``x_a = m``: the integer nearest ``S_k(t_m)``, ties by ``ties``.

    ``pk``, ``pa`` are ``L*p_k``, ``L*p_a``, ``dk``, ``da`` are ``L*d_k``,
    ``L*d_a`` (``da != 0``), ``scale`` is ``L > 0``. Then
    ``t_m = (m*L - pa) / da`` and ``S_k(t_m) = (pk*da + (m*L - pa)*dk) / (L*da)``,
    both kept as integer pairs with a positive denominator.
    """
    sign = select(da < 0, -1, 1)
    tnum, tden = (m * scale - pa) * sign, da * sign
    num, den = (pk * da + (m * scale - pa) * dk) * sign, scale * tden
    lower, rem = divmod(num, den)
    equal = distance(0, dk) == tden
    return nearest(lower, rem, den, tie_goes_down(ties, tnum, tden, dk, equal, lower))


def end_coordinate(ties: str, ck: Any, dk: Any, scale: Any, at_q: bool) -> Any:
    """``V_k`` of an end voxel: the integer nearest ``ck / L``, a face by the end rule.

    ``ck`` is ``L*p_k`` (``at_q`` false) or ``L*q_k`` (``at_q`` true), ``dk``
    is ``L*d_k``. ``up = floor(ck/L + 1/2)``; the point is on a face exactly
    when ``ck/L + 1/2`` is an integer, and then the voxel is ``up - 1`` when
    the segment lies below the face there: at ``p`` when ``dk < 0``, at ``q``
    when ``dk > 0``, and for ``dk == 0`` when the tie policy sends a tie down.
    """
    up, rem = divmod(2 * ck + scale, 2 * scale)
    moving_down = select(at_q, dk > 0, dk < 0)
    still_down = tie_goes_down(ties, 0, 1, 0, False, up - 1)
    down = select(dk == 0, still_down, moving_down)
    return select(rem == 0, select(down, up - 1, up), up)


def driving_axis(big_d: Point) -> int:
    """The axis of largest ``|d_k|``, the lowest index when several tie."""
    best = 0
    for k, dk in enumerate(big_d):
        if abs(dk) > abs(big_d[best]):
            best = k
    return best


def _end_voxels(big_p: Point, big_q: Point, scale: int, ties: str) -> tuple[Point, Point]:
    big_d = tuple(b - a for a, b in zip(big_p, big_q, strict=True))
    start = tuple(end_coordinate(ties, c, dk, scale, False)
                  for c, dk in zip(big_p, big_d, strict=True))
    end = tuple(end_coordinate(ties, c, dk, scale, True)
                for c, dk in zip(big_q, big_d, strict=True))
    return start, end


def end_voxels(p: PointLike, q: PointLike, *, ties: str = "symmetric") -> tuple[Point, Point]:
    """``(V_start, V_end)``: the voxels holding ``p`` and ``q``, by the end rule.

    Guarantee: each coordinate is within 1/2 of the endpoint's (the endpoint
    lies in the voxel's closed cube); on a face, the voxel on the segment's
    side (:func:`end_coordinate`). For ``p == q`` both are the one voxel of the line.

    >>> end_voxels((0.5, 0.2), (2.5, 1.0))  # p on a face, moving up; q arriving from below
    ((1, 0), (2, 1))
    """
    big_p, big_q, scale = as_real_points(p, q)
    return _end_voxels(big_p, big_q, scale, as_policy(ties))


def _planes(pa: int, qa: int, scale: int) -> range:
    """The integers ``m`` strictly between ``pa/L`` and ``qa/L``, in order from ``pa``."""
    if pa <= qa:
        return range(pa // scale + 1, -(-qa // scale))
    return range(-(-pa // scale) - 1, qa // scale, -1)


def _voxels(big_p: Point, big_q: Point, scale: int, ties: str) -> Iterator[Point]:
    """The line's voxels before the repeats are dropped."""
    start, end = _end_voxels(big_p, big_q, scale, ties)
    yield start
    if big_p == big_q:
        return
    big_d = tuple(b - a for a, b in zip(big_p, big_q, strict=True))
    a = driving_axis(big_d)
    for m in _planes(big_p[a], big_q[a], scale):
        yield tuple(
            m if k == a else plane_coordinate(ties, pk, dk, big_p[a], big_d[a], m, scale)
            for k, (pk, dk) in enumerate(zip(big_p, big_d, strict=True))
        )
    yield end


def _without_repeats(voxels: Iterator[Point]) -> Iterator[Point]:
    previous = None
    for v in voxels:
        if v != previous:
            yield v
        previous = v


def iter_line(
    p: PointLike,
    q: PointLike,
    *,
    ties: str = "symmetric",
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> Iterator[Point]:
    """Yield the voxels of :func:`line` lazily, in constant memory.

    The arguments are validated when this function is called. With ``box`` or
    ``shape`` every voxel of the full line is still visited (the definition).

    >>> next(iter_line((0.5, 0.25), (3.75, 2.0)))
    (1, 0)
    """
    big_p, big_q, scale = as_real_points(p, q)
    ties = as_policy(ties)
    region = as_box(box, shape, len(big_p))
    keep_last = as_endpoint(endpoint)
    voxels = _without_repeats(_voxels(big_p, big_q, scale, ties))
    if not keep_last:
        voxels = all_but_last(voxels)
    return kept(voxels, region)


def line(
    p: PointLike,
    q: PointLike,
    *,
    ties: str = "symmetric",
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> list[Point]:
    """The nearest-voxel line from real ``p`` to real ``q``, both end voxels included.

    Guarantee: the definition of this module, exactly, for ``int``, ``float``,
    ``Fraction`` and NumPy coordinates of any size (NaN and infinities raise
    ``ValueError``); for integer endpoints ``line(p, q) == spec.line(p, q)``
    for every policy. The voxels are 26-connected, one per integer plane of the
    driving axis that the segment crosses plus the two end voxels (which may
    share a plane with their neighbour), each plane voxel within 1/2 of the
    crossing point on every axis (``docs/real-endpoints.md`` states which
    policies keep which symmetry).

    ``endpoint=False`` drops the last voxel (a one-voxel line is then empty);
    ``shape``/``box`` keep the voxels inside, in order, as for :func:`voxline.spec.line`.

    >>> line((0.5, 0.25), (3.75, 2.0))  # p on a face: the end voxel, then the plane x = 1
    [(1, 0), (1, 1), (2, 1), (3, 2), (4, 2)]
    >>> line((0, 0, 0), (27, 11, 4))[:4]
    [(0, 0, 0), (1, 0, 0), (2, 1, 0), (3, 1, 0)]
    """
    return list(iter_line(p, q, ties=ties, box=box, shape=shape, endpoint=endpoint))
