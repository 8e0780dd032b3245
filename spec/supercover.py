"""The supercover of a segment: every voxel whose closed cube meets it, by its definition.

Definition. A voxel ``v`` is the closed cube ``[v - 1/2, v + 1/2]^D``; the
segment is ``S(t) = p + t*d``, ``d = q - p``, ``0 <= t <= 1``. The supercover
is the set of voxels ``v`` with ``S(t)`` in ``v``'s cube for some ``t``; for
each the times form one closed interval ``[t_first(v), t_last(v)]``
(:func:`touch_interval`). Unique: there is no policy.

Order. By ``(t_first, t_last)`` ascending; voxels with the same interval (a
voxel touched at one instant only, at an edge or vertex passage, has
``t_first == t_last``) in lexicographic order of their coordinates, ascending
when ``p <= q`` lexicographically, else descending.

Why reversal reverses it. Take two distinct voxels ``u``, ``v`` of the
supercover of a segment with integer endpoints. They differ on some axis
``k``, which has ``d_k != 0`` (on an axis with ``d_k == 0`` every voxel of
the supercover has ``v_k == p_k``). On that axis the times at which ``S_k``
lies in ``[u_k - 1/2, u_k + 1/2]`` and in ``[v_k - 1/2, v_k + 1/2]`` are two
intervals that meet at most at one end, so the whole interval of one voxel
ends no later than the other's begins: ``t_last(u) <= t_first(v)`` or the
other way round. Intervals never nest strictly, and sorting by
``(t_first, t_last)`` and by ``(t_last, t_first)`` agree; reversing the
segment maps ``t`` to ``1 - t``, and the lexicographic tie rule flips with the
direction, so ``supercover(q, p) == supercover(p, q)[::-1]``.

Structure (how :func:`iter_supercover` lists it without searching). With
integer endpoints every voxel of the supercover is either one that the walk
(:mod:`voxline.spec.walk`) enters between corners, or, at a corner at time
``t`` where the axes ``A`` cross together, the voxel before the corner moved
on a subset ``B`` of ``A``: the ``2^|A|`` voxels around the edge or vertex.
The proper nonempty subsets are the ones touched only at ``t``.
``tests/test_walk_spec.py`` checks this against :func:`touch_interval` over
the bounding box, on every segment of a small cube.

``touch_interval`` is written for rational points (``Fraction``); the rest
uses integer endpoints, the inputs of this module. Rational endpoints (issue
20): :mod:`voxline.spec.real_supercover`, the same definition and order.
"""

from __future__ import annotations

from collections.abc import Iterator
from fractions import Fraction
from itertools import combinations

from .box import as_box, as_endpoint, kept
from .crossings import iter_corners
from .inputs import Point, PointLike, as_points

__all__ = ["iter_supercover", "supercover", "touch_interval"]

Rational = int | Fraction


def _axis_interval(a: Rational, d: Rational, c: int) -> tuple[Fraction, Fraction] | None:
    """The ``t`` in ``[0, 1]`` with ``a + t*d`` in ``[c - 1/2, c + 1/2]``, or ``None``."""
    lo, hi = Fraction(2 * c - 1, 2), Fraction(2 * c + 1, 2)
    if d == 0:
        return (Fraction(0), Fraction(1)) if lo <= a <= hi else None
    t0, t1 = (lo - a) / d, (hi - a) / d
    first, last = max(min(t0, t1), Fraction(0)), min(max(t0, t1), Fraction(1))
    return (first, last) if first <= last else None


def touch_interval(
    p: tuple[Rational, ...], q: tuple[Rational, ...], v: Point
) -> tuple[Fraction, Fraction] | None:
    """``(t_first, t_last)``: the times at which ``S`` lies in voxel ``v``'s closed cube.

    ``None`` when ``S`` misses the cube. Exact for rational ``p``, ``q``
    (``int`` or ``Fraction`` coordinates) and integer ``v``.

    >>> touch_interval((0, 0), (2, 1), (1, 0))
    (Fraction(1, 4), Fraction(1, 2))
    """
    first, last = Fraction(0), Fraction(1)
    for a, b, c in zip(p, q, v, strict=True):
        axis = _axis_interval(a, b - a, c)
        if axis is None:
            return None
        first, last = max(first, axis[0]), min(last, axis[1])
        if first > last:
            return None
    return first, last


def _around(v: Point, axes: tuple[int, ...], steps: Point, forward: bool) -> list[Point]:
    """The voxels ``v`` moved on a proper nonempty subset of ``axes``, in the tie order."""
    found = []
    for size in range(1, len(axes)):
        for subset in combinations(axes, size):
            found.append(tuple(c + steps[k] * (k in subset) for k, c in enumerate(v)))
    return sorted(found, reverse=not forward)


def _voxels(p: Point, q: Point) -> Iterator[Point]:
    steps = tuple((b > a) - (b < a) for a, b in zip(p, q, strict=True))
    forward = p <= q
    v = p
    yield v
    for _, axes in iter_corners(p, q):
        yield from _around(v, axes, steps, forward)
        v = tuple(c + steps[k] * (k in axes) for k, c in enumerate(v))
        yield v


def iter_supercover(
    p: PointLike,
    q: PointLike,
    *,
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> Iterator[Point]:
    """Yield the voxels of :func:`supercover` lazily, in its order.

    Guarantee: the same voxels as :func:`supercover`, one at a time, in memory
    ``O(D)`` plus the ``2^|A|`` voxels of one corner. The arguments are
    validated when this function is called.

    >>> next(iter_supercover((0, 0, 0), (27, 11, 4)))
    (0, 0, 0)
    """
    p_, q_ = as_points(p, q)
    region = as_box(box, shape, len(p_))
    keep_last = as_endpoint(endpoint)
    voxels = _voxels(p_, q_)
    if not keep_last:
        voxels = (v for v in voxels if v != q_)
    return kept(voxels, region)


def supercover(
    p: PointLike,
    q: PointLike,
    *,
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> list[Point]:
    """Every voxel whose closed cube meets the segment from ``p`` to ``q``, in order.

    Guarantee: exactly the voxels ``v`` with a ``t`` in ``[0, 1]`` at which
    ``p + t*(q - p)`` lies in ``[v - 1/2, v + 1/2]^D``, each once, sorted by
    :func:`touch_interval` and then lexicographically (ascending when
    ``p <= q``, else descending). Exact for integers of any size.

    Clipping and half-open segments, by filtering as for
    :func:`voxline.spec.line`: ``endpoint=False`` drops the voxel ``q`` (the
    last one); ``shape``/``box`` keep the voxels inside, in their order.

    >>> supercover((0, 0), (2, 2))
    [(0, 0), (0, 1), (1, 0), (1, 1), (1, 2), (2, 1), (2, 2)]
    """
    return list(iter_supercover(p, q, box=box, shape=shape, endpoint=endpoint))
