"""The hand-written lerp idiom ``round(a + (b - a) * (i / n))``: wrong on small lines.

``i / n`` is rounded to a double before the multiplication, so a coordinate
that is exactly half-way (``k + 1/2``) often comes out a hair above or below
it, and ``round`` then goes the other way than any tie policy would. (Python's
``round`` on the exact value would be the spec's ``even``.)
"""


def line(p, q):
    """The voxels from ``p`` to ``q``, interpolated in floating point."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    if n == 0:
        return [tuple(p)]
    return [tuple(round(a + (b - a) * (i / n)) for a, b in zip(p, q, strict=True))
            for i in range(n + 1)]
