"""A NumPy peer written for the benchmark: the spec's formula, vectorized, exact.

Voxel ``i`` of the line from ``p`` to ``q`` (``d = q - p``, ``n = max|d_k|``)
rounds ``p_k + i*d_k/n`` to the nearest integer. In integers: with
``t = 2*i*d_k + n``, ``u = floor(t / 2n)`` is that value rounded half up, and
the exact point is a tie exactly when ``t`` is a multiple of ``2n``; the tie
policy then decides between ``u - 1`` and ``u`` (see ``voxline.spec``). No
float is involved, so this is exact while ``2*n*max|d_k| + n < 2**63`` (every
line of the benchmark workloads); it is the "just write the formula with NumPy"
competitor, not one of the project's implementations.
"""

from __future__ import annotations

import numpy as np

from voxline.spec import TIES


def _tie_goes_down(ties: str, i: np.ndarray, n: np.ndarray, d: np.ndarray,
                   lower: np.ndarray) -> np.ndarray:
    """Where a tie between ``lower`` and ``lower + 1`` goes down, per policy (arrays)."""
    if ties == "symmetric":
        return (2 * i == n) | ((2 * i < n) & (d > 0)) | ((2 * i > n) & (d < 0))
    if ties == "start":
        return d > 0
    if ties == "end":
        return d < 0
    if ties == "floor":
        return np.ones_like(d, dtype=bool)
    if ties == "ceil":
        return np.zeros_like(d, dtype=bool)
    return lower % 2 == 0  # "even"


def _round(p: np.ndarray, d: np.ndarray, i: np.ndarray, n: np.ndarray,
           ties: str) -> np.ndarray:
    """``p + round(i*d/n)`` per the policy, elementwise; ``n`` must be >= 1."""
    t = 2 * i * d + n
    up = t // (2 * n)
    tie = t % (2 * n) == 0
    down = tie & _tie_goes_down(ties, i, n, d, p + up - 1)
    return p + up - down


def _check(ties: str) -> None:
    if ties not in TIES:
        raise ValueError(f"ties must be one of {', '.join(map(repr, TIES))}, got {ties!r}")


def line(p: tuple[int, ...], q: tuple[int, ...], ties: str = "symmetric") -> np.ndarray:
    """The spec's line from ``p`` to ``q`` as an ``(n + 1, D)`` int64 array."""
    _check(ties)
    p_ = np.asarray(p, dtype=np.int64)
    d = np.asarray(q, dtype=np.int64) - p_
    n = int(np.abs(d).max())
    if n == 0:
        return p_[None, :].copy()
    i = np.arange(n + 1, dtype=np.int64)[:, None]
    return _round(p_[None, :], d[None, :], i, np.int64(n), ties)


def lines(starts: np.ndarray, ends: np.ndarray,
          ties: str = "symmetric") -> tuple[np.ndarray, np.ndarray]:
    """Every line ``starts[j] -> ends[j]`` at once: ``(voxels, offsets)``.

    ``voxels`` is ``(sum(n_j + 1), D)`` int64, line ``j`` being
    ``voxels[offsets[j]:offsets[j + 1]]``.
    """
    _check(ties)
    starts = np.asarray(starts, dtype=np.int64)
    delta = np.asarray(ends, dtype=np.int64) - starts
    n = np.abs(delta).max(axis=1) if len(delta) else np.zeros(0, dtype=np.int64)
    offsets = np.zeros(len(n) + 1, dtype=np.int64)
    np.cumsum(n + 1, out=offsets[1:])
    owner = np.repeat(np.arange(len(n)), n + 1)
    i = (np.arange(offsets[-1], dtype=np.int64) - offsets[owner])[:, None]
    nn = np.maximum(n, 1)[owner][:, None]
    return _round(starts[owner], delta[owner], i, nn, ties), offsets
