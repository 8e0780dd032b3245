"""Segments where Amanatides & Woo in doubles walks a corner in the wrong order.

The usual float loop (``tMax = (boundary - origin) / d`` from the centre of
voxel ``p``, ``tMax += tDelta`` with ``tDelta = 1 / |d|``, the axis with the
least ``tMax`` steps) reaches two ``tMax`` values that are equal in exact
arithmetic by different float sums, so at a corner they compare either way.
:func:`search` walks that loop in float64, with the published strict ``<``
(a tie steps the later axis: the exact policy ``zyx``) and with ``<=`` (the
earlier axis: ``xyz``), over every ``d`` up to a size from the origin, and
keeps the first segments where it differs from the exact walk of that policy.
The traversal vectors flag them ``FloatTrap``. Deterministic, standard library.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator

from voxline.conformance.traversal_oracle import walks_of

Point = tuple[int, ...]
#: the formulations searched: the comparison and the exact policy it means
FORMULATIONS = {"float64 Amanatides-Woo, strict <": "zyx",
                "float64 Amanatides-Woo, <=": "xyz"}
#: the largest |d_k| searched, by dimension, and the segments kept per formulation
TOP = {2: 24, 3: 10}
KEPT = 3


def float_walk(p: Point, q: Point, strict: bool) -> list[Point]:
    """The float64 loop's voxels from ``p`` to ``q`` (``sum |d_k|`` moves)."""
    t_max, t_delta, step = [], [], []
    for a, b in zip(p, q, strict=True):
        d = float(b - a)
        if d == 0:
            t_max.append(math.inf)
            t_delta.append(math.inf)
            step.append(0)
            continue
        origin = a + 0.5
        boundary = math.floor(origin) + 1 if d > 0 else math.floor(origin)
        t_max.append((boundary - origin) / d)
        t_delta.append(1.0 / abs(d))
        step.append(1 if d > 0 else -1)
    v = list(p)
    out = [tuple(v)]
    for _ in range(sum(abs(b - a) for a, b in zip(p, q, strict=True))):
        k = 0
        for j in range(1, len(p)):
            if (t_max[j] <= t_max[k]) if strict else (t_max[j] < t_max[k]):
                k = j
        v[k] += step[k]
        t_max[k] += t_delta[k]
        out.append(tuple(v))
    return out


def search(dim: int) -> Iterator[tuple[Point, Point, str]]:
    """``(p, q, formulation)``: the first :data:`KEPT` traps of each formulation."""
    origin = (0,) * dim
    for name, policy in FORMULATIONS.items():
        found = 0
        for m in range(1, TOP[dim] + 1):
            for d in itertools.product(range(m + 1), repeat=dim):
                if max(d) != m or found >= KEPT:
                    continue
                if float_walk(origin, d, "strict" in name) != walks_of(origin, d, (policy,))[
                        policy]:
                    found += 1
                    yield origin, d, name
