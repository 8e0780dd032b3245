"""The tie search: every line shape that has a tie, up to a size, in every octant.

A coordinate with ``e = |q_k - p_k|`` moves over ``n`` steps is exactly half-way
between two integers at step ``i`` iff ``2 * i * e = n (mod 2 * n)``; such an
``i`` exists iff ``n`` is even and ``e`` has fewer factors 2 than ``n``. Ties
are where tie policies differ and where float code mis-rounds (its value at a
tie is rarely exactly ``k + 1/2``), so the search asks for every shape with a
tie: in 2D every ``(n, e)`` with ``n <= MAX_2D``, in 3D every ``(n, e1, e2)``
with ``n <= MAX_3D`` and every planar shape ``(n, e, 0)`` up to ``MAX_2D``
(float code breaks on those: its error grows with ``n``), each in every octant
(every sign, every axis order; the planar ones in the 8 octants of their
plane) from the origin, and up to ``MAX_OFFSET_N`` also from an odd, an even
and a large offset, drawn both ways. Shapes come in increasing ``n``, so the
first failures found are the small ones. The sizes are set by the time
budget of a default ``voxline check`` (docs/conformance.md has the timings).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import dataclass

Point = tuple[int, ...]

MAX_2D = 128
MAX_3D = 8
#: the largest ``n`` also asked from the offsets other than the origin
MAX_OFFSET_N = 64


@dataclass(frozen=True)
class Sizes:
    """How far the tie search goes (see the module's docstring)."""

    max_2d: int = MAX_2D
    max_3d: int = MAX_3D
    max_offset_n: int = MAX_OFFSET_N


DEFAULT_SIZES = Sizes()
#: for the project's own implementations (``voxline check --own``), which are
#: checked under every policy in process: the same shapes, smaller
OWN_SIZES = Sizes(16, 4, 8)
#: the origins of the requests (the first ``dim`` components), small to large
OFFSETS = ((0, 0, 0), (3, -5, 7), (-6, 4, 2), (2**21 + 1, -(2**20) - 2, 3 * 2**19 + 4))
#: the largest |coordinate| of the small offsets: a request's magnitude is >= n - this
SMALL_OFFSET = 7


def has_tie(e: int, n: int) -> bool:
    """Whether a coordinate with ``e`` moves over ``n`` steps is ever exactly half-way."""
    if n == 0 or n % 2:
        return False
    return (e & -e) < (n & -n) if e else False


def shapes_2d(max_n: int = MAX_2D) -> Iterator[tuple[int, int]]:
    """Every ``(n, e)``, ``0 < e < n <= max_n``, with a tie, by increasing ``n``."""
    for n in range(2, max_n + 1, 2):
        for e in range(1, n):
            if has_tie(e, n):
                yield n, e


def shapes_3d(max_n: int = MAX_3D) -> Iterator[tuple[int, int, int]]:
    """Every ``(n, e1, e2)``, ``0 <= e1, e2 <= n <= max_n``, with a tie, by increasing ``n``."""
    for n in range(2, max_n + 1, 2):
        for e1, e2 in itertools.product(range(n + 1), repeat=2):
            if has_tie(e1, n) or has_tie(e2, n):
                yield n, e1, e2


def _orientations(shape: tuple[int, ...]) -> Iterator[tuple[int, ...]]:
    """The shape's deltas with the driving axis at every position and every sign."""
    n, minors = shape[0], list(shape[1:])
    dim = len(shape)
    seen = set()
    for position in range(dim):
        delta = minors[:position] + [n] + minors[position:]
        for signs in itertools.product((1, -1), repeat=dim):
            d = tuple(c * s for c, s in zip(delta, signs, strict=True))
            if d not in seen:
                seen.add(d)
                yield d


def _shapes(dim: int, sizes: Sizes) -> Iterator[tuple[tuple[int, ...], bool]]:
    """(delta, from the origin only) in increasing ``n``: every orientation of every shape."""
    if dim == 2:
        for n, e in shapes_2d(sizes.max_2d):
            for d in _orientations((n, e)):
                yield d, n > sizes.max_offset_n
        return
    planar = {(n, e, 0) for n, e in shapes_2d(sizes.max_2d)}
    solid = set(shapes_3d(sizes.max_3d))
    for shape in sorted(planar | solid, key=lambda s: (s[0], s)):
        if shape in planar:  # the 2D octants, in the xy plane
            for d in _orientations(shape[:2]):
                yield (*d, 0), shape[0] > sizes.max_offset_n
        else:
            for d in _orientations(shape):
                yield d, shape[0] > sizes.max_offset_n


def requests(dim: int, sizes: Sizes = DEFAULT_SIZES) -> Iterator[tuple[Point, Point]]:
    """Every tie request ``(p, q)`` of dimension ``dim``, small ``n`` first.

    From the origin every shape in every orientation; from the other offsets
    every shape with ``n <= sizes.max_offset_n``, as drawn and reversed.
    """
    origin = OFFSETS[0][:dim]
    others = [offset[:dim] for offset in OFFSETS[1:]]
    for d, origin_only in _shapes(dim, sizes):
        yield origin, d
        if origin_only or any(c < 0 for c in d) or d[:1] == (0,):
            continue
        for p in others:
            q = tuple(a + c for a, c in zip(p, d, strict=True))
            yield p, q
            yield q, p
