"""What is wrong with a received traversal, in one phrase, judged exactly.

The family checker keeps the smallest counterexample of each corner policy;
this module names its defect at the first differing index: a voxel repeated,
a corner voxel skipped (a diagonal move), a jump, an overshoot past ``q``, an
answer that stops short, a voxel off the segment, or a corner passed in
another order. Exact: "meets the segment" is
:func:`voxline.spec.supercover.touch_interval` (rational arithmetic).
"""

from __future__ import annotations

from collections.abc import Sequence

from voxline.spec.supercover import touch_interval

Point = tuple[int, ...]
AXES = "xyzw"


def _axis(k: int) -> str:
    return AXES[k] if k < len(AXES) else f"axis {k}"


def first_difference(expected: Sequence[Point], received: Sequence[Point]) -> int | None:
    """The first index where the answers differ (a length mismatch counts), or ``None``."""
    for i, (a, b) in enumerate(zip(expected, received, strict=False)):
        if a != b:
            return i
    if len(expected) != len(received):
        return min(len(expected), len(received))
    return None


def _moved(a: Point, b: Point) -> list[int]:
    return [k for k, (x, y) in enumerate(zip(a, b, strict=True)) if x != y]


def _meets(p: Point, q: Point, v: Point) -> bool:
    return len(v) == len(p) and touch_interval(p, q, v) is not None


def walk_defect(p: Point, q: Point, expected: Sequence[Point], received: Sequence[Point]) -> str:
    """The defect of a received walk at its first difference from ``expected``."""
    i = first_difference(expected, received)
    if i is None:
        return "no defect"
    if not received:
        return "no voxels"
    if i == len(received):
        return (f"stops after {len(received)} voxels at {received[-1]}: "
                f"{len(expected) - len(received)} missing, the walk ends at q {q}")
    v = received[i]
    if i == 0:
        return f"starts at {v}, not at p {p}"
    if not _meets(p, q, v):
        after = " past q" if i >= len(expected) or received[i - 1] == q else ""
        return f"voxel {i} {v} does not meet the segment (off the segment{after})"
    prev = received[i - 1]
    moved = _moved(prev, v)
    if not moved:
        return f"voxel {i} repeats voxel {i - 1} {v}"
    if i == len(expected):
        return f"overshoots past q: voxel {i} {v} after the walk ended at q {q}"
    if len(moved) > 1 or abs(v[moved[0]] - prev[moved[0]]) > 1:
        if len(moved) > 1 and all(abs(v[k] - prev[k]) == 1 for k in moved):
            return (f"skips the corner voxel between {prev} and {v}: a diagonal move "
                    f"({'+'.join(_axis(k) for k in moved)} at once)")
        return f"jumps from {prev} to {v}: not a face move"
    want = _moved(prev, expected[i])
    if len(want) == 1 and want != moved:
        return (f"order at voxel {i}: moves {_axis(moved[0])} where the walk moves "
                f"{_axis(want[0])}")
    return f"voxel {i} {v} where the walk has {expected[i]}"


def supercover_defect(p: Point, q: Point, expected: Sequence[Point],
                      received: Sequence[Point]) -> str:
    """The defect of a received supercover: a missing, extra, repeated or misordered voxel."""
    i = first_difference(expected, received)
    if i is None:
        return "no defect"
    seen = set(received)
    if len(seen) < len(received):
        first = next(j for j, v in enumerate(received) if v in received[:j])
        return f"voxel {first} {received[first]} appears twice"
    off = next((v for v in received if not _meets(p, q, v)), None)
    if off is not None:
        return f"{off} does not meet the segment"
    missing = [v for v in expected if v not in seen]
    if missing:
        return (f"misses {len(missing)} voxel(s) the segment meets, the first {missing[0]}"
                f"{' (a corner voxel)' if _touched_once(p, q, missing[0]) else ''}")
    return f"order: voxel {i} is {received[i]}, the supercover's order has {expected[i]}"


def _touched_once(p: Point, q: Point, v: Point) -> bool:
    span = touch_interval(p, q, v)
    return span is not None and span[0] == span[1]
