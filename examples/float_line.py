"""A nearest-voxel line in floating point: right for small coordinates, wrong from 2**52.

This is how a line is often written in a hurry: ``round(a + i * (b - a) / n)``
per coordinate. Python's ``round`` sends ties to the even integer, so for small
coordinates this matches the spec's ``even`` policy exactly. But ``a + ...`` is
a float: from 2**52 on a double has no fractional bit, so ``x.5`` is rounded
away before ``round`` sees it, and past 2**53 not even every integer is a
double: the voxels drift off the segment (``voxline check`` finds where; its
vectors in every magnitude band break it at |coord| = 5686018525868121).
Coordinates beyond a double's range (about 2**1024) cannot be computed at all:
the function raises ``OverflowError`` and the script answers ``overflow`` (it
declines the request, as the line protocol allows).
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
        try:
            voxels = line(values[:half], values[half:])
        except OverflowError:  # a coordinate beyond a double's range
            print("overflow", flush=True)
            continue
        print(" ".join(str(c) for v in voxels for c in v), flush=True)


if __name__ == "__main__":
    serve()
