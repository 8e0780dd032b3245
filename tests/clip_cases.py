"""Boxes for clipping tests, and an oracle for lines too long to filter.

Boxes are drawn from coordinates at and next to the line's own range, so
boxes that graze a face (one coordinate of the line equal to ``lo_k`` or
``hi_k - 1``), an edge or a corner, that cut the line in the middle, contain
it, miss it, or are empty, are all common.

:func:`oracle_range` finds the kept steps of a line of any length with the
spec's ``voxel`` alone: on each axis the kept steps form an interval (the
coordinate is monotone and moves by at most one per step), located by
bisection on ``voxel`` and checked at its ends and just outside them.
"""

from __future__ import annotations

from hypothesis import strategies as st

from voxline import spec

Point = tuple[int, ...]


def tie_bounds(p: Point, q: Point, k: int) -> list[int]:
    """The integers ``t`` such that ``c_k(i) == t - 1/2`` at some step: a tie at a box face."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    d = q[k] - p[k]
    return [p[k] + (2 * i * d + n) // (2 * n) for i in range(n + 1)
            if n and (2 * i * d) % (2 * n) == n]


@st.composite
def boxes(draw: st.DrawFn, p: Point, q: Point) -> tuple[Point, Point]:
    """A half-open box ``(lo, hi)`` placed around, across, on the edge of or off the line.

    A face is often put exactly where the line has a tie on that axis, so the
    tie policy decides whether the voxel there is kept.
    """
    lo, hi = [], []
    for k, (a, b) in enumerate(zip(p, q, strict=True)):
        small, large = min(a, b), max(a, b)
        edge = st.sampled_from([small - 1, small, small + 1, large - 1, large, large + 1])
        near = st.integers(small - 3, large + 3)
        ties = tie_bounds(p, q, k)
        bound = (st.sampled_from(ties) | edge) if ties else edge
        start = draw(bound | near)
        width = draw(st.sampled_from([0, 1, 2]) | st.integers(0, large - small + 4))
        end = draw(st.sampled_from([start + width, *[t for t in ties if t >= start]]))
        lo.append(start)
        hi.append(end)
    return tuple(lo), tuple(hi)


def _first(n: int, test) -> int:
    """The first step in 0..n + 1 where the monotone predicate ``test`` holds."""
    lo, hi = 0, n + 1
    while lo < hi:
        mid = (lo + hi) // 2
        if test(mid):
            hi = mid
        else:
            lo = mid + 1
    return lo


def oracle_range(p: Point, q: Point, region: tuple[Point, Point] | None, ties: str,
                 endpoint: bool = True) -> range:
    """The steps whose voxels lie in ``region`` (and before ``q`` without ``endpoint``)."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    start, stop = 0, (n + 1 if endpoint else n)
    for k in range(len(p)) if region is not None else ():
        lo, hi = region[0][k], region[1][k]
        sign = 1 if q[k] >= p[k] else -1

        def coord(i: int, k: int = k) -> int:
            return spec.voxel(p, q, i, ties=ties)[k]

        # sign * V_k is nondecreasing: bisect for where it reaches each bound
        def reaches(bound: int, sign: int = sign, coord=coord):
            return lambda step: step <= n and sign * coord(step) >= bound

        if sign > 0:
            a, b = _first(n, reaches(lo)), _first(n, reaches(hi))
        else:
            a, b = _first(n, reaches(-hi + 1)), _first(n, reaches(-lo + 1))
        inside = range(a, b)
        for i in (inside.start - 1, inside.start, inside.stop - 1, inside.stop):
            if 0 <= i <= n:
                assert (i in inside) == (lo <= coord(i) < hi), (p, q, k, i)
        start, stop = max(start, a), min(stop, b)
    return range(start, max(start, stop))
