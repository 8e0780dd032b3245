"""The position of a voxel in the walk's or the supercover's sequence, in closed form.

``first_hit`` reports the index of its hit in the family's full sequence
(``voxline.spec.volume``): for the walk it is the number of face moves made,
``sum_k |v_k - p_k|``; for the supercover it is that count plus the voxels
the supercover adds at the corners before ``v``. A corner is an instant ``t``
at which a set ``A`` of ``m >= 2`` axes cross their half-integer planes
together; the supercover lists there the ``2^m - 2`` voxels around the edge or
vertex (:mod:`voxline.spec.supercover`), ``2^m - 1 - m`` more than the walk's
``m - 1``, which is the number of subsets ``S`` of ``A`` with ``|S| >= 2``. So
the extra voxels up to time ``t`` are, summed over the sets ``S`` of ``>= 2``
axes, the instants up to ``t`` at which every axis of ``S`` crosses: with
``G = gcd(a_S)``, exactly the times ``j / 2G`` (``j`` odd) when every
``a_k / G`` is odd, and none otherwise. ``_volume.c``'s ``sc_index`` is the
same arithmetic for ``D <= 3``; this is the Python path's (any ``D``, Python
integers and Fractions, exact at any size). ``tests/test_volume_family.py``
checks both against ``enumerate(spec.supercover(p, q))`` voxel by voxel.
"""

from __future__ import annotations

import math
from fractions import Fraction
from itertools import combinations

Point = tuple[int, ...]


def walk_index(p: Point, v: Point) -> int:
    """The index of ``v`` in the walk from ``p`` (any corner policy): the moves made."""
    return sum(abs(b - a) for a, b in zip(p, v, strict=True))


def _together(sizes: list[int], t: Fraction, strict: bool) -> int:
    """The instants ``<= t`` (``< t`` when strict) at which axes of these moves all cross."""
    if 0 in sizes:
        return 0
    g = math.gcd(*sizes)
    if any((a // g) % 2 == 0 for a in sizes):
        return 0
    x = 2 * g * t  # the odd j with j <= x (j < x when strict)
    top = math.ceil(x) - 1 if strict else math.floor(x)
    return max(0, (top + 1) // 2)


def _extras(a: list[int], t: Fraction, strict: bool) -> int:
    return sum(_together([a[k] for k in axes], t, strict)
               for size in range(2, len(a) + 1) for axes in combinations(range(len(a)), size))


def supercover_index(p: Point, q: Point, v: Point) -> int:
    """The index of ``v`` (a voxel of the supercover of ``p -> q``) in its order.

    ``v`` with counts ``c_k = |v_k - p_k|`` either follows the group of its
    instant (every crossing made is earlier than every one pending): its index
    is ``sum c`` plus the extras up to its last crossing; or it is a corner
    voxel at the instant ``t`` of both its last crossing made and its next:
    after the voxel ``u`` before that corner, in the corner's lexicographic order.
    """
    a = [abs(y - x) for x, y in zip(p, q, strict=True)]
    step = [1 if y >= x else -1 for x, y in zip(p, q, strict=True)]
    c = [s * (y - x) for x, y, s in zip(p, v, step, strict=True)]
    if sum(c) == 0:
        return 0
    done = {k: Fraction(2 * c[k] - 1, 2 * a[k]) for k in range(len(a)) if c[k] >= 1}
    pending = {k: Fraction(2 * c[k] + 1, 2 * a[k]) for k in range(len(a)) if c[k] < a[k]}
    t = max(done.values())
    if not pending or t < min(pending.values()):
        return sum(c) + _extras(a, t, strict=False)
    axes = [k for k in range(len(a)) if done.get(k) == t or pending.get(k) == t]
    u = [ck - (done.get(k) == t) for k, ck in enumerate(c)]
    before = tuple(x + s * uk for x, s, uk in zip(p, step, u, strict=True))
    corner = sorted((tuple(x + step[k] * (k in subset) for k, x in enumerate(before))
                     for size in range(1, len(axes)) for subset in combinations(axes, size)),
                    reverse=not tuple(p) <= tuple(q))
    return sum(u) + _extras(a, t, strict=True) + 1 + corner.index(tuple(v))
