"""The checker's verdict policies: the spec's six, and each after ordering the endpoints.

Much real line code makes itself reversal-invariant by always drawing from one
end: from the lexicographically smaller endpoint (OpenCV ``LINE_8``), or from
the end with the smaller driving coordinate (textbook Bresenham "draw left to
right"). Such code computes ``spec.line`` under some policy *from that end*,
then returns the voxels in request order. These are checker verdicts only; the
spec keeps its six policies.

A variant is named ``POLICY (from the smaller endpoint)`` or ``POLICY (from the
lower end of the driving axis)``; ``--ties`` also accepts the short forms
``POLICY@smaller`` and ``POLICY@driving``.
"""

from __future__ import annotations

from functools import lru_cache

from voxline.conformance import oracle
from voxline.spec import TIES

Point = tuple[int, ...]
Line = list[Point]

SMALLER = "from the smaller endpoint"
DRIVING = "from the lower end of the driving axis"
ORIENTATIONS = {"smaller": SMALLER, "driving": DRIVING}


def variant(policy: str, orientation: str) -> str:
    """The display name: ``start (from the smaller endpoint)``."""
    return f"{policy} ({ORIENTATIONS[orientation]})"


#: every variant name -> (spec policy, orientation key)
VARIANTS = {variant(t, o): (t, o) for o in ORIENTATIONS for t in TIES}


def all_variants() -> tuple[str, ...]:
    """Every orientation variant, in the order of the spec's policies."""
    return tuple(VARIANTS)


def parse(name: str) -> str:
    """The canonical policy name for ``name`` (a spec policy, a variant, or ``P@o``)."""
    if name in TIES or name in VARIANTS:
        return name
    policy, at, orientation = name.partition("@")
    if at and policy in TIES and orientation in ORIENTATIONS:
        return variant(policy, orientation)
    raise ValueError(f"--ties must be auto, one of {', '.join(TIES)}, or POLICY@smaller / "
                     f"POLICY@driving (that policy after ordering the endpoints), got {name!r}")


def _flipped(p: Point, q: Point, orientation: str) -> bool:
    """Whether code of this orientation draws from ``q`` rather than from ``p``."""
    if orientation == "smaller":
        return q < p
    d = [b - a for a, b in zip(p, q, strict=True)]
    driving = max(range(len(d)), key=lambda k: abs(d[k]))
    return d[driving] < 0


#: reversing a line maps policy t to MIRROR[t]: reversed(line(q, p, t)) == line(p, q,
#: MIRROR[t]) (symmetric, floor, ceil and even do not depend on the direction)
MIRROR = {"start": "end", "end": "start"}


def bases(p: Point, q: Point, names: tuple[str, ...]) -> tuple[str, ...]:
    """For each name, the spec policy whose line ``line(p, q, policy)`` a target of that
    name returns from ``p`` to ``q`` (a variant drawn from ``q`` returns
    ``reversed(line(q, p, t))``, which is ``line(p, q, MIRROR.get(t, t))``)."""
    return _bases(names, _flipped(p, q, "smaller"), _flipped(p, q, "driving"))


@lru_cache(maxsize=256)
def _bases(names: tuple[str, ...], smaller: bool, driving: bool) -> tuple[str, ...]:
    flipped = {"smaller": smaller, "driving": driving}
    found = []
    for name in names:
        if name not in VARIANTS:
            found.append(name)
            continue
        policy, orientation = VARIANTS[name]
        found.append(MIRROR.get(policy, policy) if flipped[orientation] else policy)
    return tuple(found)


def expected(p: Point, q: Point, names: tuple[str, ...]) -> dict[str, Line]:
    """``{name: the line a target of policy name returns from p to q}`` (see :func:`bases`).

    ``p`` and ``q`` are tuples of ``int`` of one dimension (the checker's own
    requests).
    """
    forward = oracle.lines_of(p, q, TIES)
    return {name: forward[base] for name, base in zip(names, bases(p, q, names), strict=True)}
