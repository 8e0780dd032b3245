"""The corner search of the family checker: every corner-passage shape up to a size.

Walks differ between corner policies only where the segment passes exactly
through an edge or a vertex of the grid (a *corner*), and float traversal code
goes wrong there: two crossing times that are equal in exact arithmetic
compare either way after rounding. Two axes cross together iff their
``|d_k|`` have the same power of two (:mod:`.traversal_oracle`), so the search
asks, in increasing ``max |d_k|``, every shape ``d`` (``d_k >= 0``) with a
corner, per shape class:

- 2D: every ``(a, b)`` up to ``max_2d``;
- 3D with all three axes moving (edges with the third axis moving, and
  vertices): every ``(a, b, c)`` up to ``max_3d``;
- 3D planar (one axis still, in each of the three planes): every shape up to
  ``max_planar`` (by default ``max_2d``, the 2D bound);

each in every orientation: every sign octant (the axis orders are in the list,
as ``(a, b, c)`` and its permutations are all shapes), from the origin, and up
to ``max_offset`` also from an odd, a mixed and a large offset (integer
translation does not move the corners, but float code computes with absolute
coordinates). Beyond ``max_3d``, up to ``max_3d_one``, every 3D shape with all
three axes moving (``a <= b <= c``) is asked in one of its 48 orientations
(axis order x signs), taken in turn, from the origin. :func:`band_requests`
builds corner passages at every magnitude band of the domain, for the band
mode. Deterministic: the same requests on
every run.

"""

from __future__ import annotations

import itertools
import random
from collections.abc import Iterator
from dataclasses import dataclass

from voxline.conformance import coverage
from voxline.conformance.domain import Domain
from voxline.conformance.traversal_oracle import corner_kinds

Point = tuple[int, ...]
SEED = 20261218


@dataclass(frozen=True)
class Sizes:
    """How far the corner search goes (see the module's docstring): the largest
    ``max |d_k|`` of a 2D shape, of a 3D shape with all three axes moving, of a shape
    asked from the offsets too, of a 3D planar shape (``None``: ``max_2d``), and of a
    3D shape with all three axes moving asked in one orientation (0: none)."""

    max_2d: int = 48
    max_3d: int = 16
    max_offset: int = 8
    max_planar: int | None = None
    max_3d_one: int = 0

    @property
    def planar(self) -> int:
        """The bound of the 3D shapes with one axis still."""
        return self.max_2d if self.max_planar is None else self.max_planar

    def top(self, dim: int) -> int:
        """The largest ``max |d_k|`` asked in dimension ``dim``."""
        return self.max_2d if dim == 2 else max(self.max_3d, self.planar, self.max_3d_one)


DEFAULT_SIZES = Sizes(max_3d_one=32)
#: the origins of the requests (the first ``dim`` components)
OFFSETS = ((0, 0, 0), (3, -5, 7), (-6, 4, 2), (2**21 + 1, -(2**20) - 2, 3 * 2**19 + 4))


def _moving(m: int, count: int) -> Iterator[tuple[int, ...]]:
    """Every ``count``-tuple of ``1..m`` with ``max == m`` and a corner."""
    for d in itertools.product(range(1, m + 1), repeat=count):
        if max(d) == m and corner_kinds((0,) * count, d):
            yield d


def shapes(dim: int, sizes: Sizes = DEFAULT_SIZES) -> Iterator[tuple[int, ...]]:
    """Every nonnegative ``d`` with a corner in the search (module docstring), in
    increasing ``max d`` (a shape with two axes still has no corner)."""
    for m in range(1, sizes.top(dim) + 1):
        if dim == 2:
            yield from _moving(m, 2) if m <= sizes.max_2d else ()
            continue
        if m <= sizes.max_3d:
            yield from _moving(m, 3)
        if m <= sizes.planar:
            for a, b in _moving(m, 2):
                yield from ((0, a, b), (a, 0, b), (a, b, 0))


def requests(dim: int, sizes: Sizes = DEFAULT_SIZES) -> Iterator[tuple[Point, Point]]:
    """The corner search's requests, in increasing ``max |d_k|`` (the shapes in one
    orientation after those of their size in every orientation)."""
    signs = list(itertools.product((1, -1), repeat=dim))
    for d in shapes(dim, sizes):
        starts = OFFSETS if max(d) <= sizes.max_offset else OFFSETS[:1]
        for origin, s in itertools.product(starts, signs):
            if any(sk < 0 and dk == 0 for sk, dk in zip(s, d, strict=True)):
                continue  # the same request as the one with that sign +
            p = origin[:dim]
            yield p, tuple(a + sk * dk for a, sk, dk in zip(p, s, d, strict=True))
    if dim == 3:
        yield from _one_orientation(sizes)


#: the 48 orientations of a 3D shape: (axis order, signs)
ORIENTATIONS = list(itertools.product(itertools.permutations(range(3)),
                                      itertools.product((1, -1), repeat=3)))


def _one_orientation(sizes: Sizes) -> Iterator[tuple[Point, Point]]:
    """Every sorted 3D shape ``a <= b <= c`` with a corner and ``max_3d < c <= max_3d_one``,
    in one orientation each, the 48 taken in turn, from the origin."""
    turn = 0
    for c in range(sizes.max_3d + 1, sizes.max_3d_one + 1):
        for a in range(1, c + 1):
            for b in range(a, c + 1):
                if not corner_kinds((0, 0, 0), (a, b, c)):
                    continue
                order, s = ORIENTATIONS[turn % len(ORIENTATIONS)]
                turn += 1
                shape = (a, b, c)
                yield (0, 0, 0), tuple(s[k] * shape[order[k]] for k in range(3))


def describe(dim: int, sizes: Sizes = DEFAULT_SIZES) -> str:
    """The search's bound in words, for the report."""
    bound = (f"max |d_k| <= {sizes.max_2d}" if dim == 2 else
             f"max |d_k| <= {sizes.max_3d} with all three axes moving, <= {sizes.planar} "
             "planar (one axis still)")
    beyond = (f"; beyond, up to {sizes.max_3d_one} with all three axes moving, in one "
              "orientation each (taken in turn)") if (
        dim == 3 and sizes.max_3d_one > sizes.max_3d) else ""
    return (f"every corner shape with {bound}, in every sign octant and axis order, from "
            f"the origin (and 3 offsets up to {sizes.max_offset}){beyond}")


def _direction(rng: random.Random, cls: str, dim: int, limit: int) -> list[int]:
    """Odd components up to ``limit`` times one common factor (so every pair of moving
    axes has the same power of two and crosses together), one zeroed for a plane."""
    odd = [v for v in (1, 3, 5, 7, 9, 15) if v <= limit] or [1]
    scale = rng.choice([s for s in (1, 2, 4, 6) if s * max(odd) <= max(limit, 1)] or [1])
    d = [scale * rng.choice(odd) * rng.choice((1, -1)) for _ in range(dim)]
    still = {"planar xy": 2, "planar xz": 1, "planar yz": 0}.get(cls)
    if still is not None:
        d[still] = 0
    return d


def band_requests(dim: int, domain: Domain, per_cell: int = 2) -> Iterator[tuple[Point, Point]]:
    """For every shape class and magnitude band of ``domain``, ``per_cell`` requests with
    a corner passage whose largest ``|coordinate|`` lies in the band (inside the domain).

    One axis of ``p`` carries the band's magnitude and the segment moves it toward 0;
    the other coordinates stay below the band's low end, so the request's magnitude
    is that of ``p`` exactly."""
    rng = random.Random(SEED)
    for cls in coverage.CLASSES[dim]:
        for b in range(1, coverage.top_band(domain) + 1):
            low, high = coverage.band_range(b, domain)
            for _ in range(per_cell):
                d = _direction(rng, cls, dim, max(1, low // 4))
                moving = [k for k in range(dim) if d[k]]
                axis = rng.choice(moving)
                big = rng.randint(low, high) * rng.choice((1, -1))
                p = [rng.randint(-(low // 2), low // 2) for _ in range(dim)]
                p[axis] = big
                if (d[axis] > 0) == (big > 0):  # move the big coordinate toward 0
                    d = [-c for c in d]
                pt = tuple(p)
                qt = tuple(a + c for a, c in zip(p, d, strict=True))
                if domain.contains(pt, qt):
                    yield pt, qt
