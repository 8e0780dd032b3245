"""Amanatides & Woo's traversal on float endpoints, in floating point, as usually written.

Voxel ``v`` is the cube ``[v - 1/2, v + 1/2)``. The walk starts in the voxel
holding ``p`` (``floor(p + 0.5)``); per axis ``tDelta = 1 / |d|`` and ``tMax``
is the ``t`` of the first voxel boundary; each turn steps the axis with the
smallest ``tMax`` (strict ``<``) while that ``tMax`` is at most 1. Everything
is float64.

It is right on most rays and wrong where exactness matters: at a corner two
``tMax`` values equal in exact arithmetic were reached by different float sums
and compare either way, and a boundary crossed exactly at ``t = 1`` (``q`` on
a face) is stepped over or not depending on rounding. ``voxline check
python:examples/aw_real.py:walk --endpoints float64 --family walk`` finds the
smallest such ray.
"""

import math


def walk(p, q):
    """The voxels from ``p`` to ``q`` (floats), by the float ``tMax`` / ``tDelta`` loop."""
    dim = len(p)
    d = [b - a for a, b in zip(p, q, strict=True)]
    v = [math.floor(c + 0.5) for c in p]
    step, t_max, t_delta = [], [], []
    for k in range(dim):
        if d[k] == 0:
            step.append(0)
            t_max.append(math.inf)
            t_delta.append(math.inf)
            continue
        step.append(1 if d[k] > 0 else -1)
        boundary = v[k] + 0.5 * step[k]
        t_max.append((boundary - p[k]) / d[k])
        t_delta.append(1.0 / abs(d[k]))
    out = [tuple(v)]
    while True:
        k = 0
        for j in range(1, dim):
            if t_max[j] < t_max[k]:
                k = j
        if not t_max[k] < 1.0:
            return out
        v[k] += step[k]
        t_max[k] += t_delta[k]
        out.append(tuple(v))
