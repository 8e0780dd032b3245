"""``voxline check --family auto``: which line family a target draws, from a few answers.

The families differ in length before they differ in anything else: a
nearest-voxel line from ``p`` to ``q`` has ``n + 1`` voxels (``n = max |d_k|``),
the walk ``1 + sum |d_k|``, the supercover ``len(spec.supercover(p, q))``.
:func:`detect` asks the target every segment of a small cube with a corner
passage (where the three lengths all differ) and names the family whose length
most answers have; ties and failures fall back to ``line``, so a broken
target is judged as a line and its report says what its answers are.

:func:`detect` leaves the target running: ``voxline check`` (the default
``--family auto``) goes on checking a line target on the same process, so a
line check starts its target once (:mod:`voxline.commands._check_family`).
"""

from __future__ import annotations

import itertools
from collections import Counter

from voxline.conformance.targets import Target
from voxline.conformance.traversal_oracle import corner_kinds
from voxline.spec.supercover import supercover

Point = tuple[int, ...]
#: the half-width of the probe cube by dimension
PROBE_CUBE = {2: 2, 3: 1}


def probes(dim: int) -> list[tuple[Point, Point]]:
    """The segments from the origin to every point of the probe cube with a corner."""
    side = range(-PROBE_CUBE[dim], PROBE_CUBE[dim] + 1)
    origin = (0,) * dim
    return [(origin, q) for q in itertools.product(side, repeat=dim)
            if corner_kinds(origin, q) and sum(c != 0 for c in q) >= 2]


def lengths(p: Point, q: Point) -> dict[str, int]:
    """The answer length of each family for the request."""
    d = [abs(b - a) for a, b in zip(p, q, strict=True)]
    return {"line": max(d) + 1, "walk": sum(d) + 1, "supercover": len(supercover(p, q))}


def detect(target: Target, dim: int) -> tuple[str, str]:
    """``(family, why)``: the family most answers' lengths name (``line`` when none does).

    The target is not closed (the caller checks it next, or closes it);
    :class:`~.targets.TargetUnavailable` from a target that cannot start is
    the caller's to report."""
    asked = probes(dim)
    votes: Counter[str] = Counter()
    for (p, q), answer in zip(asked, target.lines(asked, "symmetric"), strict=False):
        if isinstance(answer, list):
            votes.update(name for name, n in lengths(p, q).items() if n == len(answer))
    if not votes:
        return "line", f"no answer to {len(asked)} probes: judged as a line"
    (best, count), *rest = votes.most_common()
    if rest and rest[0][1] == count:
        return "line", "answer lengths do not tell the family apart: judged as a line"
    return best, (f"{count} of {len(asked)} probe answers have the length of a {best} "
                  f"(line {votes['line']}, walk {votes['walk']}, supercover "
                  f"{votes['supercover']})")
