"""The line protocol with float64 endpoints (``voxline check --endpoints float64``).

Request: one line of the ``2D`` float64 coordinates of ``p`` then ``q``,
space-separated, each written exactly: by default the shortest decimal that
reads back as the same double (Python's ``repr``: ``0.1``, ``2.5e-310``,
``1e+300``; an integral value keeps its ``.0``), or with ``--float-format hex``
C99's hexadecimal form (``float.hex``: ``0x1.999999999999ap-4``), which
``strtod`` and ``float.fromhex`` read exactly. Neither is ever NaN, an infinity
or ``-0.0``. The answer is the integer protocol's (:mod:`.protocol`): one line of
the voxels' integers, ``overflow`` or ``error MESSAGE``.

:func:`room` is how many voxels an answer may hold at most, for every family
(the line, the walk and the supercover of a segment with real endpoints).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction

Point = tuple[float, ...]
#: the ways a coordinate may be written in a request (``--float-format``)
FORMATS = ("repr", "hex")


def as_format(name: object) -> str:
    """``name`` if it is a request format; ``ValueError`` naming the accepted ones."""
    if isinstance(name, str) and name in FORMATS:
        return name
    raise ValueError(f"--float-format must be one of {', '.join(FORMATS)}, got {name!r}")


def coordinate_text(x: float, fmt: str = "repr") -> str:
    """One coordinate as the request writes it: exact, so the target reads ``x`` itself."""
    if not math.isfinite(x):
        raise ValueError(f"a request coordinate must be finite, got {x!r}")
    x = x + 0.0  # -0.0 is written as 0
    return x.hex() if fmt == "hex" else repr(x)


def request_line(p: Sequence[float], q: Sequence[float], fmt: str = "repr") -> bytes:
    """The request for the segment from ``p`` to ``q``, newline included."""
    return (" ".join(coordinate_text(float(c), fmt) for c in (*p, *q)) + "\n").encode("ascii")


def read_coordinate(token: str) -> float:
    """A request token as the float it denotes (decimal or hex); ``ValueError`` otherwise."""
    value = float.fromhex(token) if "x" in token.lower() else float(token)
    if not math.isfinite(value):
        raise ValueError(f"a request coordinate must be finite, got {token!r}")
    return value


def parse_request(line: bytes) -> tuple[Point, Point]:
    """``(p, q)`` from one request line (either format); ``ValueError`` if malformed."""
    values = [read_coordinate(t) for t in line.decode("ascii").split()]
    if not values or len(values) % 2:
        raise ValueError(f"bad request {line!r:.60}")
    half = len(values) // 2
    return tuple(values[:half]), tuple(values[half:])


def span(p: Sequence[float], q: Sequence[float]) -> int:
    """``ceil(max_k |q_k - p_k|)``, in exact arithmetic."""
    return max(math.ceil(abs(Fraction(b) - Fraction(a))) for a, b in zip(p, q, strict=True))


def room(p: Sequence[float], q: Sequence[float]) -> int:
    """The most voxels any family's answer has: ``2**D * (span + 2)``.

    The line has at most ``span + 3`` voxels (one per plane crossed and the two
    end voxels), the walk ``1 + sum_k (ceil |d_k| + 1)``, the supercover at most
    ``2**D`` voxels per unit of the driving axis plus the ``2**D`` an endpoint
    on a vertex touches at either end."""
    return 2 ** len(p) * (span(p, q) + 2)
