"""The expected answers for float64 endpoints, by the exact spec (``spec.real*``).

:func:`expected` gives, for a batch of requests, each policy's line (or the
walk of each corner policy, or the supercover) as lists of integer tuples. By
default the line and the walk are drawn by ``voxline.lines`` on the batch's
float64 arrays: its C path is bit-identical to the spec inside its domain
(``voxline.fast.build_info()["real"]``) and it runs the spec itself outside it.
With ``exact=True`` every answer comes from ``spec.real.line``,
``spec.real_walk.walk`` or ``spec.real_supercover.supercover`` one request at a
time (the same answers, slower); :func:`exact_one` is that for one request, and
the checker uses it for every counterexample it prints, so a difference between
the two paths cannot hide.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from voxline.conformance.traversal_oracle import policies_for
from voxline.spec import TIES

Point = tuple[float, ...]
Voxels = list[tuple[int, ...]]
FAMILIES = ("line", "walk", "supercover")


def scope_of(family: str, dim: int) -> tuple[str, ...]:
    """The policies an answer is compared with: every tie policy, every distinct corner
    order of the dimension, or the supercover alone."""
    if family == "line":
        return TIES
    if family == "walk":
        return policies_for(dim)
    if family == "supercover":
        return ("supercover",)
    raise ValueError(f"--family must be one of {', '.join(FAMILIES)}, got {family!r}")


def exact_one(family: str, policy: str, p: Point, q: Point) -> Voxels:
    """The spec's answer for one request, in exact arithmetic."""
    from voxline.spec import real, real_supercover, real_walk

    if family == "line":
        return real.line(p, q, ties=policy)
    if family == "walk":
        return real_walk.walk(p, q, corners=policy)
    return real_supercover.supercover(p, q)


#: voxline.lines returns int64 voxels: a request with a larger |coordinate| goes to the spec
BATCH_LIMIT = 2.0**62


def _batched(family: str, policy: str, requests: Sequence[tuple[Point, Point]]) -> list[Voxels]:
    import voxline

    if any(abs(c) >= BATCH_LIMIT for p, q in requests for c in (*p, *q)):
        small = [s for s in requests if max(abs(c) for c in (*s[0], *s[1])) < BATCH_LIMIT]
        known = dict(zip(small, _batched(family, policy, small), strict=True)) if small else {}
        return [known[s] if s in known else exact_one(family, policy, *s) for s in requests]

    starts = np.array([p for p, _ in requests], dtype=np.float64)
    ends = np.array([q for _, q in requests], dtype=np.float64)
    if family == "line":
        voxels, offsets = voxline.lines(starts, ends, ties=policy)
    else:
        voxels, offsets = voxline.lines(starts, ends, family="walk", corners=policy)
    rows = [tuple(v) for v in voxels.tolist()]
    return [rows[offsets[i]:offsets[i + 1]] for i in range(len(requests))]


def expected(family: str, scope: Sequence[str], requests: Sequence[tuple[Point, Point]], *,
             exact: bool = False) -> list[dict[str, Voxels]]:
    """Per request, ``{policy: voxels}`` for every policy in ``scope``."""
    out: list[dict[str, Voxels]] = [{} for _ in requests]
    for policy in scope:
        if exact or family == "supercover" or not requests:
            answers = [exact_one(family, policy, p, q) for p, q in requests]
        else:
            answers = _batched(family, policy, requests)
        for row, answer in zip(out, answers, strict=True):
            row[policy] = answer
    return out
