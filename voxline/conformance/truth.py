"""Which spec policies many answers match, judged at once by voxline's exact fast path.

The checker's exact oracle (:mod:`.oracle`) builds every expected line as a
list of tuples, one request at a time; for the hundred thousand requests of a
default run that bookkeeping, not the target, is most of the time. Here a
whole batch is judged in a few NumPy operations: ``voxline.lines`` (the C
kernel, exact, held to the spec by the fast-path tests and by
``tests/test_check_truth.py`` on a default run's requests) draws every
request's line under each of the spec's six policies, and each answer is
compared with them voxel by voxel.

Only requests whose coordinates all lie in int32 (:func:`eligible`) are judged
here, where the kernel computes them; the checker sends every other request,
and every answer that matches no policy, to the exact oracle, which also
builds each counterexample it prints.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from voxline.spec import TIES

Point = tuple[int, ...]
#: the largest |coordinate| of a request judged here (the kernel's int32 range)
LIMIT = 2**31 - 1


def available() -> bool:
    """Whether the C kernel is built here (without it the oracle alone is faster)."""
    try:
        from voxline import fast
    except ImportError:  # pragma: no cover - a broken install: the oracle judges
        return False
    return bool(getattr(fast, "NATIVE", False))


def eligible(p: Point, q: Point) -> bool:
    """Whether the request is judged here: every coordinate in ``[-LIMIT, LIMIT]``."""
    return -LIMIT <= min(*p, *q) and max(*p, *q) <= LIMIT


def voxel_array(answer: object, dim: int) -> np.ndarray | None:
    """``answer`` as an ``(m, dim)`` int64 array when it already is an array of integers
    of that shape (or a list NumPy reads as one); ``None`` for anything else, which the
    checker then reads voxel by voxel (and refuses floats, bools, ragged lines)."""
    try:
        a = np.asarray(answer)
    except (ValueError, TypeError, OverflowError):
        return None
    if a.ndim != 2 or a.shape[1] != dim or a.shape[0] == 0:
        return None
    if a.dtype.kind == "i" or (a.dtype.kind == "u" and a.dtype.itemsize < 8):
        return a.astype(np.int64, copy=False)
    return None


def matches(requests: Sequence[tuple[Point, Point]], answers: Sequence[np.ndarray]
            ) -> np.ndarray:
    """``M[j, k]``: whether ``answers[j]`` is ``spec.line(*requests[j], ties=TIES[k])``.

    Every request must be :func:`eligible`; ``answers[j]`` is an ``(m, D)``
    integer array. An answer of the wrong length matches nothing.
    """
    import voxline

    found = np.zeros((len(requests), len(TIES)), dtype=bool)
    if not requests:
        return found
    starts = np.array([p for p, _ in requests], dtype=np.int64)
    ends = np.array([q for _, q in requests], dtype=np.int64)
    lengths = np.abs(ends - starts).max(axis=1) + 1
    right = np.array([len(a) for a in answers]) == lengths
    if not right.any():
        return found
    chosen = np.flatnonzero(right)
    received = np.concatenate([answers[j] for j in chosen])
    for k, ties in enumerate(TIES):
        voxels, offsets = voxline.lines(starts[chosen], ends[chosen], ties=ties)
        same = (voxels == received).all(axis=1)
        found[chosen, k] = np.logical_and.reduceat(same, offsets[:-1])
    return found


def tied(requests: Sequence[tuple[Point, Point]]) -> list[bool]:
    """For each eligible request, whether some coordinate is ever exactly half-way
    (:func:`.ties.has_tie` on every axis, at once)."""
    if not requests:
        return []
    d = np.abs(np.array([q for _, q in requests], dtype=np.int64)
               - np.array([p for p, _ in requests], dtype=np.int64))
    n = d.max(axis=1, keepdims=True)
    half = (n % 2 == 0) & (d != 0) & ((d & -d) < (n & -n))
    return half.any(axis=1).tolist()  # type: ignore[no-any-return]
