"""A 6-connected grid walk (a supercover-style traversal): not a 26-connected line at all.

It moves along one axis per step, always toward the axis whose next boundary
the segment crosses first, so it visits every voxel the segment passes
through: ``|dx| + |dy| + |dz| + 1`` voxels instead of ``n + 1``. ``voxline
check`` says so first: the answers are 6-connected traversals.
"""

from fractions import Fraction


def line(p, q):
    """The voxels the segment from ``p`` to ``q`` passes through, one axis step at a time."""
    v = list(p)
    out = [tuple(v)]
    d = [b - a for a, b in zip(p, q, strict=True)]
    t_next = [Fraction(1, 2 * abs(c)) if c else None for c in d]  # crossing of the first face
    while tuple(v) != tuple(q):
        k = min((k for k in range(len(d)) if t_next[k] is not None and v[k] != q[k]),
                key=lambda k: (t_next[k], k))
        v[k] += 1 if d[k] > 0 else -1
        t_next[k] += Fraction(1, abs(d[k]))
        out.append(tuple(v))
    return out
