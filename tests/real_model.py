"""Independent models of the real-endpoint line, walk and supercover, in ``Fraction``.

Written from the words of ``docs/real-endpoints.md``, not from ``spec/real*.py``:
no scaling to a common denominator, no ``divmod`` pairs, no ``select``. The
line samples ``S(t)`` at ``t = 0``, at every integer plane of the driving axis
crossed strictly inside, and at ``t = 1``; the walk sorts every half-integer
crossing by time and the policy's rank; the supercover searches the bounding
box with the closed-cube test of ``tests/walk_model.py``. The tests compare
the spec (and the reference) to these, and check the stated properties on
both.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from fractions import Fraction

from tests.walk_model import meets, rank_order

Real = tuple[Fraction, ...]
Point = tuple[int, ...]
HALF = Fraction(1, 2)


def exact(point) -> Real:
    """Every coordinate as the ``Fraction`` of its exact value (``Fraction(0.1)`` is exact)."""
    return tuple(Fraction(c) if not hasattr(c, "dtype") else Fraction(float(c)) for c in point)


def is_half(x: Fraction) -> bool:
    """Whether ``x`` is half way between two integers."""
    return x - math.floor(x) == HALF


def round_with(x: Fraction, down: bool) -> int:
    """The integer nearest ``x``; half way: the lower one iff ``down``."""
    lower = math.floor(x)
    if x - lower != HALF:
        return lower if x - lower < HALF else lower + 1
    return lower if down else lower + 1


def tie_down(ties: str, t: Fraction, dk: Fraction, steep: bool, lower: int) -> bool:
    """The policy table of the docs: does a tie at time ``t`` go down?"""
    toward_p, toward_q = dk > 0, dk < 0  # "toward p" is down when the axis moves up
    if ties == "symmetric":
        if t == HALF:
            return dk != 0  # the middle goes down, but a still axis goes up everywhere
        early = t < HALF
        return (toward_q if early else toward_p) if steep else (toward_p if early else toward_q)
    if ties == "even":
        return lower % 2 == 0
    return {"start": toward_p, "end": toward_q, "floor": True, "ceil": False}[ties]


def end_voxel(x: Real, d: Real, at_q: bool, still: str | None) -> Point:
    """The voxel the segment is in just after ``p`` (``at_q`` false) or just before ``q``.

    ``still``: on an axis with ``d_k == 0`` a face goes by this tie policy
    (the line) or, for ``None``, up (the walk).
    """
    out = []
    for c, dk in zip(x, d, strict=True):
        if dk == 0:
            down = False if still is None else tie_down(still, Fraction(0), dk, False,
                                                        math.floor(c))
        else:
            down = (dk > 0) if at_q else (dk < 0)
        out.append(round_with(c, down))
    return tuple(out)


def model_line(p, q, ties: str) -> Iterator[Point]:
    """The line, lazily: end voxel, one voxel per integer plane strictly inside, end voxel."""
    p, q = exact(p), exact(q)
    d = tuple(b - a for a, b in zip(p, q, strict=True))
    first = end_voxel(p, d, False, ties)
    yield first
    if all(c == 0 for c in d):
        return
    a = max(range(len(d)), key=lambda k: (abs(d[k]), -k))
    step = 1 if d[a] > 0 else -1
    m = math.floor(p[a]) + 1 if step > 0 else math.ceil(p[a]) - 1
    previous = first
    while (m - q[a]) * step < 0:
        t = (m - p[a]) / d[a]
        here = tuple(
            m if k == a else round_with(
                p[k] + t * d[k],
                tie_down(ties, t, d[k], abs(d[k]) == abs(d[a]), math.floor(p[k] + t * d[k])))
            for k in range(len(d)))
        if here != previous:
            yield here
        previous = here
        m += step
    last = end_voxel(q, d, True, ties)
    if last != previous:
        yield last


def crossings(p: Real, q: Real) -> list[tuple[Fraction, int]]:
    """Every ``(t, k)``, ``0 < t < 1``, at which ``S_k(t)`` is half way (``d_k != 0``)."""
    found = []
    for k, (a, b) in enumerate(zip(p, q, strict=True)):
        if a == b:
            continue
        lo, hi = sorted((a, b))
        j = math.floor(lo - HALF) + 1  # the first plane j + 1/2 above lo
        while j + HALF < hi:
            if j + HALF > lo:
                found.append(((j + HALF - a) / (b - a), k))
            j += 1
    return found


def model_walk(p, q, corners: str) -> list[Point]:
    """The walk: the start voxel, then the crossings by time, a corner by the policy's rank."""
    p, q = exact(p), exact(q)
    d = tuple(b - a for a, b in zip(p, q, strict=True))
    dim = len(p)
    up, down = list(range(dim)), list(range(dim))[::-1]

    def order_of(t: Fraction) -> list[int]:
        if corners != "symmetric":
            return rank_order(corners, dim)
        if t != HALF:
            return up if t < HALF else down
        return up if p <= q else down

    events = sorted(crossings(p, q), key=lambda e: (e[0], order_of(e[0]).index(e[1])))
    v = list(end_voxel(p, d, False, None))
    out = [tuple(v)]
    for _, k in events:
        v[k] += 1 if d[k] > 0 else -1
        out.append(tuple(v))
    return out


def model_supercover(p, q) -> list[Point]:
    """Search the bounding box grown by one; sort by touch interval, then lexicographically."""
    p, q = exact(p), exact(q)
    ranges = [range(math.floor(min(a, b)) - 1, math.ceil(max(a, b)) + 2)
              for a, b in zip(p, q, strict=True)]
    hits = [(span, v) for v in itertools.product(*ranges)
            if (span := meets(p, q, v)) is not None]
    hits.sort(key=lambda h: h[1], reverse=not p <= q)
    hits.sort(key=lambda h: h[0])
    return [v for _, v in hits]


def grid(step: Fraction, lo: Fraction, hi: Fraction, dim: int) -> list[Real]:
    """Every point of ``[lo, hi]^dim`` whose coordinates are multiples of ``step``."""
    count = int((hi - lo) / step)
    axis = [lo + i * step for i in range(count + 1)]
    return list(itertools.product(axis, repeat=dim))
