"""Amanatides & Woo's voxel traversal in integers, as a careful user writes it: exact.

The 1987 loop keeps, per axis, ``tMax`` (when the segment next crosses a voxel
boundary on that axis) and ``tDelta`` (the time between two crossings), and
each turn steps the axis with the smallest ``tMax``. From the centre of voxel
``p`` toward ``q`` on an axis with ``a = |q_k - p_k|``, ``tMax`` starts at
``1 / (2a)`` and grows by ``1 / a``: so keep the numerator ``m`` over ``2a``
(start 1, step 2) and compare two axes by cross-multiplication. No float, no
division: exact for integers of any size. The loop runs ``sum |d_k|`` turns.

The comparisons are the published ones, strict ``<``: on a tie the later axis
steps first. ``voxline check --family walk`` names that corner order:
``zyx`` in 3D (in 2D, where y is the later axis, ``yxz``).
"""


def line(p, q):
    """The voxels the segment from ``p`` to ``q`` passes through, face move by face move."""
    dim = len(p)
    a = [abs(y - x) for x, y in zip(p, q, strict=True)]
    step = [1 if y > x else -1 for x, y in zip(p, q, strict=True)]
    m = [1] * dim  # tMax_k = m[k] / (2 * a[k])
    v = list(p)
    out = [tuple(v)]
    for _ in range(sum(a)):
        k = _next_axis(m, a)
        v[k] += step[k]
        m[k] += 2
        out.append(tuple(v))
    return out


def _before(m, a, k, j):
    """tMax_k < tMax_j, exactly; an axis that does not move never comes first."""
    if a[k] == 0 or a[j] == 0:
        return a[j] == 0 and a[k] != 0
    return m[k] * a[j] < m[j] * a[k]


def _done(m, a, k):
    return 2 * a[k] < m[k]  # every crossing of axis k made (tMax_k > 1)


def _next_axis(m, a):
    """The textbook branch: ``if tx < ty: (tx < tz ? x : z) else (ty < tz ? y : z)``."""
    live = [k for k in range(len(a)) if a[k] and not _done(m, a, k)]
    best = live[0]
    for k in live[1:]:
        if not _before(m, a, best, k):  # strict <: a tie goes to the later axis
            best = k
    return best


def serve():
    """Speak voxline's line protocol on stdin/stdout."""
    import sys

    for request in sys.stdin:
        values = [int(t) for t in request.split()]
        half = len(values) // 2
        print(" ".join(str(c) for v in line(values[:half], values[half:]) for c in v),
              flush=True)


if __name__ == "__main__":
    serve()
