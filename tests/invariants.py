"""Independent checks of what every line must satisfy, run after every case.

These do not compute a line; they judge one, from the definition, with exact
``Fraction`` arithmetic: ``n + 1`` voxels, both endpoints, the driving axis
moving by exactly one per step, 26-connectivity, and every coordinate within
1/2 of the exact point ``c(i) = p + i * (q - p) / n``.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

Point = tuple[int, ...]


def exact_point(p: Point, q: Point, i: int) -> tuple[Fraction, ...]:
    """``c(i)``, the point of the continuous segment at step ``i``."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    if n == 0:
        return tuple(Fraction(a) for a in p)
    return tuple(a + Fraction(i * (b - a), n) for a, b in zip(p, q, strict=True))


def check_line(p: Point, q: Point, voxels: Sequence[Point]) -> None:
    """Raise ``AssertionError`` unless ``voxels`` is a nearest-voxel line from p to q."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    assert len(voxels) == n + 1, f"{len(voxels)} voxels, expected n + 1 = {n + 1}"
    assert tuple(voxels[0]) == tuple(p), f"first voxel {voxels[0]} is not p = {p}"
    assert tuple(voxels[-1]) == tuple(q), f"last voxel {voxels[-1]} is not q = {q}"
    driving = [k for k in range(len(p)) if abs(q[k] - p[k]) == n]
    for i in range(1, n + 1):
        step = [b - a for a, b in zip(voxels[i - 1], voxels[i], strict=True)]
        assert all(abs(s) <= 1 for s in step), f"step {i} is not 26-connected: {step}"
        assert all(abs(step[k]) == 1 for k in driving), f"driving axis did not move at {i}"
    for i, v in enumerate(voxels):
        for k, c in enumerate(exact_point(p, q, i)):
            assert abs(v[k] - c) <= Fraction(1, 2), (
                f"voxel {i} coordinate {k} is {v[k]}, more than 1/2 from {c}"
            )


def runs(values: Sequence[int]) -> list[int]:
    """Lengths of the maximal runs of equal consecutive values."""
    lengths: list[int] = []
    for i, v in enumerate(values):
        if i and v == values[i - 1]:
            lengths[-1] += 1
        else:
            lengths.append(1)
    return lengths
