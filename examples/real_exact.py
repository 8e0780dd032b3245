"""An exact target for float endpoints: voxline itself, called with floats.

``line(p, q)`` is ``voxline.line`` (the nearest-voxel line, ``symmetric`` ties),
``walk`` the 6-connected walk and ``supercover`` the supercover, each with real
endpoints, each bit-identical to the spec (``voxline.spec.real*``); a ray whose
voxels do not fit int64 (``voxline.line`` raises ``OverflowError``) gets the
spec's own list. Check it
with ``voxline check python:examples/real_exact.py:line --endpoints float64``
(CONFORMS to symmetric), ``...:walk --family walk`` or ``...:supercover
--family supercover``. Run as a script it speaks the float line protocol
(``cmd:'python examples/real_exact.py'``; decimal or hex coordinates).
"""

from voxline.spec import real, real_supercover, real_walk

import voxline


def line(p, q):
    """The nearest-voxel line from ``p`` to ``q`` (floats), ties ``symmetric``."""
    try:
        return voxline.line(p, q)
    except OverflowError:  # voxels beyond int64 (|coordinate| >= 2**63): the spec's list
        return real.line(p, q)


def walk(p, q):
    """The 6-connected walk from ``p`` to ``q``, corners ``symmetric``."""
    try:
        return voxline.walk(p, q)
    except OverflowError:
        return real_walk.walk(p, q)


def supercover(p, q):
    """Every voxel the closed segment from ``p`` to ``q`` meets."""
    try:
        return voxline.supercover(p, q)
    except OverflowError:
        return real_supercover.supercover(p, q)


def _coordinate(token):
    return float.fromhex(token) if "x" in token.lower() else float(token)


if __name__ == "__main__":
    import sys

    for request in sys.stdin:
        values = [_coordinate(t) for t in request.split()]
        half = len(values) // 2
        voxels = line(tuple(values[:half]), tuple(values[half:]))
        rows = voxels.tolist() if hasattr(voxels, "tolist") else voxels
        print(" ".join(str(c) for v in rows for c in v), flush=True)
