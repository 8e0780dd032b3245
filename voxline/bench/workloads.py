"""The benchmark workloads: the paper's pyramid (section 6) and seeded random lines.

Pyramid. Section 6 of the paper computes "every line starting at the origin and
ending within the pyramid ((0,0,0), (x,0,0), (x,x/2,0), (x,x/2,x/2),
(x,0,x/2))". Its integer points are the ``(a, b, c)`` with ``0 <= a <= x`` and
``0 <= b, c <= a/2``; since ``b`` and ``c`` are integers, ``b <= a/2`` is
``b <= floor(a/2)`` exactly, whether ``x`` is even or odd. The apex (the origin
itself, a one-voxel line) is included. The driving axis is always x, so the
line to ``(a, b, c)`` has ``a + 1`` voxels, and

    lines(x)  = sum over a = 0..x of (floor(a/2) + 1)**2          (about x**3 / 12)
    voxels(x) = sum over a = 0..x of (a + 1) * (floor(a/2) + 1)**2 (about x**4 / 16)

Endpoints are listed in the order a, then b, then c (all ascending). They are
produced in chunks of whole ``a`` layers so that x = 1000 (84 million lines)
never needs all of its endpoints in memory at once.

Random lines. The pyramid covers one sixteenth of the directions (one
hexadecant), so :func:`random_lines` draws lines in every direction: the
driving axis, its sign and the length ``n`` (1..``max_len``) uniformly, the
other components uniformly in ``[-n, n]``, the start point uniformly in
``[-spread, spread]**3``. The same seed gives the same lines on every machine.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

#: int64 arrays of shape (m, 3), C-contiguous: what the native kernels take.
Endpoints = tuple[np.ndarray, np.ndarray]


def pyramid_lines(x: int) -> int:
    """The number of lines of the pyramid workload for ``x`` (apex included)."""
    return sum((a // 2 + 1) ** 2 for a in range(x + 1))


def pyramid_voxels(x: int) -> int:
    """The number of voxels those lines have in total (each line to ``(a,b,c)`` has a+1)."""
    return sum((a + 1) * (a // 2 + 1) ** 2 for a in range(x + 1))


def layer(a: int) -> np.ndarray:
    """The endpoints ``(a, b, c)``, ``0 <= b, c <= a // 2``, ordered by b then c."""
    h = a // 2 + 1
    ends = np.empty((h * h, 3), dtype=np.int64)
    ends[:, 0] = a
    ends[:, 1] = np.repeat(np.arange(h, dtype=np.int64), h)
    ends[:, 2] = np.tile(np.arange(h, dtype=np.int64), h)
    return ends


@dataclass(frozen=True)
class Chunk:
    """Consecutive pyramid layers ``a_first..a_last``: their endpoints and their size."""

    a_first: int
    a_last: int
    starts: np.ndarray
    ends: np.ndarray
    voxels: int


def _make_chunk(layers: list[np.ndarray], a_first: int, a_last: int) -> Chunk:
    ends = np.ascontiguousarray(np.concatenate(layers))
    starts = np.zeros_like(ends)
    voxels = int((ends[:, 0] + 1).sum())
    return Chunk(a_first, a_last, starts, ends, voxels)


def pyramid_chunks(x: int, max_lines: int) -> Iterator[Chunk]:
    """The pyramid for ``x`` as chunks of whole layers, each at most ``max_lines`` lines.

    A single layer larger than ``max_lines`` still forms one chunk on its own.
    Together the chunks hold exactly :func:`pyramid_lines` lines, in order.
    """
    if x < 0:
        raise ValueError(f"x must be a non-negative integer, got {x}")
    if max_lines < 1:
        raise ValueError(f"max_lines must be a positive integer, got {max_lines}")
    pending: list[np.ndarray] = []
    count, first = 0, 0
    for a in range(x + 1):
        size = (a // 2 + 1) ** 2
        if pending and count + size > max_lines:
            yield _make_chunk(pending, first, a - 1)
            pending, count, first = [], 0, a
        pending.append(layer(a))
        count += size
    yield _make_chunk(pending, first, x)


def pyramid_sample(x: int, count: int, seed: int) -> Endpoints:
    """``count`` pyramid lines drawn uniformly (with replacement), seeded.

    Drawn by rejection from the bounding box ``[0,x] x [0,x//2]**2`` so every
    pyramid line is equally likely.
    """
    rng = np.random.default_rng(seed)
    chosen: list[np.ndarray] = []
    have = 0
    while have < count:
        box = np.column_stack([
            rng.integers(0, x + 1, size=2 * count),
            rng.integers(0, x // 2 + 1, size=(2 * count, 2)),
        ]).astype(np.int64)
        keep = box[(box[:, 1] <= box[:, 0] // 2) & (box[:, 2] <= box[:, 0] // 2)]
        chosen.append(keep)
        have += len(keep)
    ends = np.ascontiguousarray(np.concatenate(chosen)[:count])
    return np.zeros_like(ends), ends


def random_lines(count: int, max_len: int, seed: int, spread: int = 1_000_000) -> Endpoints:
    """``count`` seeded lines in every direction, ``n`` uniform in ``1..max_len``.

    Every coordinate stays within ``spread + max_len`` of the origin, so the
    lines fit every kernel's 32-bit output when that is below ``2**31``.
    """
    if count < 1:
        raise ValueError(f"count must be a positive integer, got {count}")
    if max_len < 1:
        raise ValueError(f"max_len must be a positive integer, got {max_len}")
    rng = np.random.default_rng(seed)
    n = rng.integers(1, max_len + 1, size=count)
    delta = rng.integers(-n[:, None], n[:, None] + 1, size=(count, 3)).astype(np.int64)
    axis = rng.integers(0, 3, size=count)
    sign = rng.choice(np.array([-1, 1]), size=count)
    delta[np.arange(count), axis] = sign * n
    starts = rng.integers(-spread, spread + 1, size=(count, 3)).astype(np.int64)
    return np.ascontiguousarray(starts), np.ascontiguousarray(starts + delta)


def fixed_length_lines(count: int, n: int, seed: int) -> Endpoints:
    """``count`` seeded lines of exactly ``n`` steps in every direction (as
    :func:`random_lines`, with ``n`` fixed): the by-length calibration of ``auto``."""
    rng = np.random.default_rng(seed + n)
    delta = rng.integers(-n, n + 1, size=(count, 3)).astype(np.int64)
    delta[np.arange(count), rng.integers(0, 3, size=count)] = rng.choice(
        np.array([-n, n]), size=count)
    starts = rng.integers(-1000, 1001, size=(count, 3)).astype(np.int64)
    return np.ascontiguousarray(starts), np.ascontiguousarray(starts + delta)


def total_voxels(starts: np.ndarray, ends: np.ndarray) -> int:
    """The number of voxels of all lines ``starts[i] -> ends[i]``: sum of ``n + 1``."""
    return int((np.abs(ends - starts).max(axis=1) + 1).sum())
