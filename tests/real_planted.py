"""Targets with float endpoints for ``tests/test_check_real.py``, each wrong in one known way.

Every one wraps the exact line with real endpoints (``voxline.spec.real.line``,
``symmetric`` ties) and breaks it only where its name says, so a check that
misses the defect, or blames another request, is the checker's fault.
"""

from __future__ import annotations

import math
from fractions import Fraction

from voxline.spec import real

Point = tuple[float, ...]


def exact(p: Point, q: Point) -> list[tuple[int, ...]]:
    """The spec's line (symmetric ties)."""
    return real.line(p, q)


def float_line(p: Point, q: Point) -> list[tuple[int, ...]]:
    """The usual float64 line: per driving-axis plane ``m``, ``floor(p_k + (m - p_a) *
    (d_k / d_a) + 0.5)`` in floats, the exact end voxels around it (wrong near ties)."""
    d = [b - a for a, b in zip(p, q, strict=True)]
    if not any(d):
        return exact(p, q)
    a = max(range(len(p)), key=lambda k: abs(d[k]))
    first, last = real.end_voxels(p, q)
    lo, hi = math.floor(p[a]) + 1, math.ceil(q[a]) - 1
    planes = range(lo, hi + 1) if d[a] > 0 else range(math.ceil(p[a]) - 1, math.floor(q[a]), -1)
    out = [first]
    for m in planes:
        if not min(p[a], q[a]) < m < max(p[a], q[a]):
            continue
        v = tuple(m if k == a else math.floor(p[k] + (m - p[a]) * (d[k] / d[a]) + 0.5)
                  for k in range(len(p)))
        if v != out[-1]:
            out.append(v)
    if last != out[-1]:
        out.append(last)
    return out


def integer_only(p: Point, q: Point) -> list[tuple[int, ...]]:
    """Exact on integer-valued endpoints; other endpoints are rounded to integers first
    (code written for integer endpoints, given floats)."""
    return real.line(tuple(round(c) for c in p), tuple(round(c) for c in q))


def fine_bits(p: Point, q: Point) -> list[tuple[int, ...]]:
    """Exact unless a coordinate has more than 12 binary digits after the point (a
    near-tie moved by an ulp has about 50): then the last voxel is moved up by one."""
    line = exact(p, q)
    if any(Fraction(c).denominator > 2**12 for c in (*p, *q)):
        *rest, end = line
        return [*rest, tuple(c + 1 for c in end)]
    return line




class Flaky:
    """Exact, but every 97th call moves the last voxel: nondeterministic."""

    def __init__(self) -> None:
        self.calls = 0

    def __call__(self, p: Point, q: Point) -> list[tuple[int, ...]]:
        self.calls += 1
        line = exact(p, q)
        if self.calls % 97 == 0:
            *rest, end = line
            return [*rest, tuple(c + 1 for c in end)]
        return line


flaky = Flaky()


def raises_left(p: Point, q: Point) -> list[tuple[int, ...]]:
    """Exact, but raises ``ValueError`` when ``p`` has a negative first coordinate."""
    if p[0] < 0:
        raise ValueError("no negative x, please")
    return exact(p, q)
