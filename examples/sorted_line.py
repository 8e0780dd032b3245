"""Bresenham from the smaller endpoint, as OpenCV's ``LINE_8`` draws.

Code that wants the same voxels for ``p -> q`` and ``q -> p`` often orders the
endpoints first (lexicographically), draws from the smaller one, and returns
the voxels in request order. Integer Bresenham keeps a tie on the side it
starts from, so this is the spec's ``start`` policy *from the smaller
endpoint*: ``voxline check`` reports ``start (from the smaller endpoint)``.
"""


def line(p, q):
    """The voxels from ``p`` to ``q`` (either dimension), drawn from ``min(p, q)``."""
    p, q = tuple(p), tuple(q)
    if q < p:
        return _bresenham(q, p)[::-1]
    return _bresenham(p, q)


def _bresenham(p, q):
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    v, step, err, two = list(p), [], [], []
    for a, b in zip(p, q, strict=True):
        step.append(1 if b >= a else -1)
        two.append(2 * abs(b - a))
        err.append(2 * abs(b - a) - n)
    out = [tuple(v)]
    for _ in range(n):
        for k in range(len(v)):
            if err[k] > 0:  # step only past the half-way mark: a tie stays put
                v[k] += step[k]
                err[k] -= 2 * n
            err[k] += two[k]
        out.append(tuple(v))
    return out
