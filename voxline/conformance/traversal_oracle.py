"""The expected traversals of a request, and what makes one hard, for the family checker.

The family checker (:mod:`.family`) compares each received answer with the
walk of every corner policy in scope, or with the supercover. Calling
``spec.walk`` once per policy walks the crossings seven times; here the
crossings are merged once (the spec's own :func:`~voxline.spec.crossings.iter_corners`)
and only a corner (two or more axes crossing at the same time) asks each
policy for its order (the spec's own :func:`~voxline.spec.corners.order_at`).
The result is ``{c: spec.walk(p, q, corners=c) for c in names}``;
``tests/test_check_family.py`` holds it to that on every segment of a cube,
every policy and huge coordinates.

Corner passages are decided in closed form from ``|d_k|`` alone (no walk): axis
``k`` crosses at the times ``(2j - 1) / (2|d_k|)``, so two axes ever cross
together iff ``|d_k|`` and ``|d_m|`` have the same power of two (the same
2-adic valuation), and then at the times ``odd / (2 * gcd)``
(:func:`corner_kinds`; checked against the crossings by the tests).
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from math import gcd

from voxline.spec.corners import CORNERS, order_at
from voxline.spec.crossings import iter_corners
from voxline.spec.supercover import supercover as spec_supercover

Point = tuple[int, ...]
Line = list[Point]
FAMILIES = ("walk", "supercover")
#: the corner policies that are distinct orders in each dimension (in D = 2 the
#: names xyz, xzy, zxy all move x first, and yxz, yzx, zyx all move y first)
DISTINCT = {2: ("symmetric", "xyz", "yxz"), 3: CORNERS}
#: the other names of a 2D policy (reports list them beside the one checked)
SAME_IN_2D = {"xyz": ("xzy", "zxy"), "yxz": ("yzx", "zyx")}


def policies_for(dim: int) -> tuple[str, ...]:
    """The corner policies checked in dimension ``dim`` (the distinct orders)."""
    return DISTINCT.get(dim, CORNERS)


def as_family(family: object) -> str:
    """``family`` if it is a traversal family; ``ValueError`` naming them otherwise."""
    if isinstance(family, str) and family in FAMILIES:
        return family
    raise ValueError(f"family must be one of {', '.join(map(repr, FAMILIES))}, got {family!r}")


def _sign(x: int) -> int:
    return (x > 0) - (x < 0)


@lru_cache(maxsize=256)
def _order(name: str, dim: int, half: int, forward: bool) -> tuple[int, ...]:
    """``order_at`` for a corner before (``half < 0``), at (0) or after (1) ``t = 1/2``.

    The spec's order depends on the time only through the comparison of ``2t``
    with 1 (:mod:`voxline.spec.corners`); a representative time of each side is asked.
    """
    num, den = {-1: (1, 4), 0: (1, 2), 1: (3, 4)}[half]
    return order_at(name, dim, num, den, forward)


def walks_of(p: Point, q: Point, names: Sequence[str]) -> dict[str, Line]:
    """``{c: spec.walk(p, q, corners=c)}`` for every policy ``c`` in ``names``.

    ``p``, ``q``: tuples of ``int`` of one dimension (the checker's own
    requests; not validated). Policies that give the same walk share one
    list object: do not modify the result.
    """
    dim, forward = len(p), p <= q
    steps = tuple(_sign(b - a) for a, b in zip(p, q, strict=True))
    names = tuple(dict.fromkeys(names))
    walks: dict[str, Line] = {c: [p] for c in names}
    shared: Line = [p]  # the walk while no corner has split the policies
    split = False
    v = list(p)
    for (num, den), axes in iter_corners(p, q):
        if len(axes) == 1:
            v[axes[0]] += steps[axes[0]]
            voxel = tuple(v)
            if split:
                for line in walks.values():
                    line.append(voxel)
            else:
                shared.append(voxel)
            continue
        if not split:
            walks = {c: list(shared) for c in names}
            split = True
        half = _sign(2 * num - den)
        for c in names:
            chain = list(v)
            for k in _order(c, dim, half, forward):
                if k in axes:
                    chain[k] += steps[k]
                    walks[c].append(tuple(chain))
        for k in axes:
            v[k] += steps[k]
    if not split:
        return dict.fromkeys(names, shared)
    distinct: dict[tuple[Point, ...], Line] = {}
    return {c: distinct.setdefault(tuple(line), line) for c, line in walks.items()}


def expected(family: str, p: Point, q: Point, names: Sequence[str]) -> dict[str, Line]:
    """The answer each name in scope expects: walks per policy, or ``{"supercover": ...}``."""
    if family == "supercover":
        return {"supercover": spec_supercover(p, q)}
    return walks_of(p, q, names)


def _valuation(a: int) -> int:
    return (a & -a).bit_length()


def corner_kinds(p: Sequence[int], q: Sequence[int]) -> set[str]:
    """Which corner passages the segment from ``p`` to ``q`` makes, in closed form.

    ``Edge``: some time at which exactly two axes cross; ``Vertex``: three or
    more at once; ``Midpoint``: a corner at ``t = 1/2`` (two or more odd
    ``|d_k|``). Exact for D <= 3 (the checker's dimensions); for D >= 4
    ``Edge`` is not claimed when a third axis shares the valuation.
    """
    a = [abs(y - x) for x, y in zip(p, q, strict=True)]
    live = [e for e in a if e]
    found: set[str] = set()
    if sum(e % 2 for e in live) >= 2:
        found.add("Midpoint")
    by_valuation: dict[int, list[int]] = {}
    for e in live:
        by_valuation.setdefault(_valuation(e), []).append(e)
    for group in by_valuation.values():
        if len(group) >= 3:
            found.add("Vertex")
        if len(group) == 2 or (len(group) == 3 and _pair_alone(group)):
            found.add("Edge")
    return found


def _pair_alone(group: list[int]) -> bool:
    """For three lengths of one valuation: whether some pair crosses together without the
    third. Pair ``(a, b)`` crosses together at ``odd / (2 gcd(a, b))``; all three at
    ``odd / (2 g)``, ``g = gcd(a, b, c)``, a subset of the pair's times, equal iff
    ``gcd(a, b) == g``."""
    x, y, z = group
    g = gcd(x, y, z)
    return any(gcd(u, w) != g for u, w in ((x, y), (x, z), (y, z)))


def has_corner(p: Sequence[int], q: Sequence[int]) -> bool:
    """Whether the segment passes through an edge or a vertex of the grid at all."""
    return bool(corner_kinds(p, q))
