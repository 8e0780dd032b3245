"""Amanatides & Woo's voxel traversal in floating point, as it is usually written.

The ray starts at the centre of voxel ``p`` (``p + 0.5`` in cell units, cells
``[i, i + 1)``) and runs to the centre of ``q``, ``t`` from 0 to 1. Per axis:
``tDelta = 1 / |d|``, ``tMax`` = the ``t`` of the first cell boundary, and
each turn steps the axis with the smallest ``tMax`` (strict ``<``, the
published branch) and adds ``tDelta`` to it; ``sum |d_k|`` turns.

It is right nearly everywhere, and wrong where it matters: at a corner (the
segment through an edge or a vertex of the grid) two ``tMax`` values that
are equal in exact arithmetic were reached by different float sums, and
compare either way. ``voxline check --family walk`` finds the smallest such
segment and shows the corner it walks in the wrong order.
"""

import math


def line(p, q):
    """The voxels from ``p`` to ``q``, by the float ``tMax`` / ``tDelta`` loop."""
    dim = len(p)
    origin = [c + 0.5 for c in p]
    direction = [float(b - a) for a, b in zip(p, q, strict=True)]
    step, t_max, t_delta = [], [], []
    for o, d in zip(origin, direction, strict=True):
        if d == 0:
            step.append(0)
            t_max.append(math.inf)
            t_delta.append(math.inf)
            continue
        step.append(1 if d > 0 else -1)
        boundary = math.floor(o) + 1 if d > 0 else math.floor(o)
        t_max.append((boundary - o) / d)
        t_delta.append(1.0 / abs(d))
    v = list(p)
    out = [tuple(v)]
    for _ in range(sum(abs(b - a) for a, b in zip(p, q, strict=True))):
        k = 0
        for j in range(1, dim):
            if not t_max[k] < t_max[j]:  # strict <: a tie goes to the later axis
                k = j
        v[k] += step[k]
        t_max[k] += t_delta[k]
        out.append(tuple(v))
    return out


if __name__ == "__main__":
    import sys

    for request in sys.stdin:
        values = [int(t) for t in request.split()]
        half = len(values) // 2
        print(" ".join(str(c) for v in line(values[:half], values[half:]) for c in v),
              flush=True)
