"""The supercover of a segment between real endpoints, by its definition, exactly.

Definition (unchanged from :mod:`voxline.spec.supercover`, now for rational
``p``, ``q``): every voxel whose closed cube ``[v - 1/2, v + 1/2]^D`` meets the
closed segment ``S(t) = p + t*d``, ``0 <= t <= 1``, each once, ordered by
``(t_first, t_last)`` (:func:`voxline.spec.supercover.touch_interval`) and then
lexicographically, ascending when ``p <= q`` and descending otherwise.
``endpoint=False`` drops the voxels whose cube holds ``q`` (``t_last == 1``;
for integer endpoints that is the voxel ``q`` alone, as in ``spec.supercover``).

How it is listed without searching a box. Call the *events* ``t = 0``, every
time ``0 < t < 1`` at which the segment crosses a half-integer plane
(:func:`voxline.spec.real_walk.iter_corners`), and ``t = 1``. Between two
events no moving coordinate is half way, so the set of cubes holding
``S(t)`` is the same all along the open interval; a cube is convex, so a
voxel that holds ``S`` on that interval also holds it at the event before.
Hence the voxels first touched at an event ``t_e`` are exactly those whose
cube holds ``S(t_e)`` and not ``S`` at the middle of the interval before it,
and the supercover is their union, event after event. The point's cubes are
read off per axis (:func:`cubes_at`): the nearest integer, and both
neighbours of a coordinate that is half way.

Exact: ``Fraction`` for the times and points (the spec may; the reference
does not). Memory ``O(2^D)`` per event.
"""

from __future__ import annotations

from collections.abc import Iterator
from fractions import Fraction
from itertools import product

from .box import as_box, as_endpoint, kept
from .inputs import Point, PointLike, as_real_points
from .real_walk import iter_corners
from .supercover import touch_interval

__all__ = ["cubes_at", "iter_supercover", "supercover"]


def _axis_cubes(x: Fraction) -> tuple[int, ...]:
    """The integers ``c`` with ``|x - c| <= 1/2``: one, or two when ``x`` is half way."""
    twice = 2 * x
    if twice.denominator == 1 and twice.numerator % 2 != 0:
        return (twice.numerator - 1) // 2, (twice.numerator + 1) // 2
    return (int((twice + 1) // 2),)


def cubes_at(x: tuple[Fraction, ...]) -> set[Point]:
    """Every voxel whose closed cube holds the point ``x``: up to ``2^D`` of them.

    >>> sorted(cubes_at((Fraction(1, 2), Fraction(3))))
    [(0, 3), (1, 3)]
    """
    return set(product(*(_axis_cubes(c) for c in x)))


def _events(big_p: Point, big_q: Point, scale: int) -> Iterator[Fraction]:
    yield Fraction(0)
    for (num, den), _ in iter_corners(big_p, big_q, scale):
        yield Fraction(num, den)
    if big_p != big_q:
        yield Fraction(1)


def _voxels(big_p: Point, big_q: Point, scale: int) -> Iterator[Point]:
    p = tuple(Fraction(c, scale) for c in big_p)
    q = tuple(Fraction(c, scale) for c in big_q)

    def at(t: Fraction) -> tuple[Fraction, ...]:
        return tuple(a + t * (b - a) for a, b in zip(p, q, strict=True))

    forward = big_p <= big_q
    previous: Fraction | None = None
    for t in _events(big_p, big_q, scale):
        new = cubes_at(at(t))
        if previous is not None:
            new -= cubes_at(at((previous + t) / 2))
        last = {v: touch_interval(p, q, v)[1] for v in new}  # type: ignore[index]
        ordered = sorted(new, reverse=not forward)
        yield from sorted(ordered, key=lambda v: last[v])
        previous = t


def iter_supercover(
    p: PointLike,
    q: PointLike,
    *,
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> Iterator[Point]:
    """Yield the voxels of :func:`supercover` lazily, in its order.

    >>> next(iter_supercover((0.5, 0), (2, 0)))
    (0, 0)
    """
    big_p, big_q, scale = as_real_points(p, q)
    region = as_box(box, shape, len(big_p))
    keep_last = as_endpoint(endpoint)
    voxels = _voxels(big_p, big_q, scale)
    if not keep_last:
        q_cubes = cubes_at(tuple(Fraction(c, scale) for c in big_q))
        voxels = (v for v in voxels if v not in q_cubes)
    return kept(voxels, region)


def supercover(
    p: PointLike,
    q: PointLike,
    *,
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> list[Point]:
    """Every voxel whose closed cube meets the segment from real ``p`` to real ``q``, in order.

    Guarantee: the definition of this module, exactly; for integer endpoints
    ``supercover(p, q) == spec.supercover(p, q)``.

    >>> supercover((0.5, 0), (2, 0))  # p on a face: both voxels beside it
    [(0, 0), (1, 0), (2, 0)]
    """
    return list(iter_supercover(p, q, box=box, shape=shape, endpoint=endpoint))
