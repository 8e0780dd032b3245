"""A nearest-voxel line in floating point: right for small coordinates, wrong past 2**53.

This is how a line is often written in a hurry: ``round(a + i * (b - a) / n)``
per coordinate. Python's ``round`` sends ties to the even integer, so for small
coordinates this matches the spec's ``even`` policy exactly. But ``a + ...`` is
a float, and a double holds every integer only up to 2**53: beyond that the
voxels drift off the segment (``voxline check`` finds where).
"""


def line(p, q):
    """The voxels from ``p`` to ``q``, computed in floating point."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    if n == 0:
        return [tuple(p)]
    return [tuple(round(a + i * (b - a) / n) for a, b in zip(p, q, strict=True))
            for i in range(n + 1)]


def serve() -> None:
    """Speak voxline's line protocol on stdin/stdout (``voxline check cmd:'python3 ...'``)."""
    import sys

    for request in sys.stdin:
        values = [int(t) for t in request.split()]
        half = len(values) // 2
        voxels = line(values[:half], values[half:])
        print(" ".join(str(c) for v in voxels for c in v), flush=True)


if __name__ == "__main__":
    serve()
