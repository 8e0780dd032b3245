"""An exact vectorized closed form of the spec, in integer NumPy: the bulk oracle.

For a batch of segments it computes every voxel straight from the definition,
``V_k(i) = round(p_k + i * d_k / n)`` with the policy's tie rule, by one
floor division and one remainder per coordinate: no DDA, no spans, nothing
shared with the code under test. Valid when every coordinate lies in int32
and every ``n < 2**31`` (so ``i * d_k`` and ``p_k + floor + 1`` fit int64);
:func:`closed_form` refuses anything else.
"""

from __future__ import annotations

import numpy as np

LIMIT = 2**31


def tie_goes_up(ties: str, i: np.ndarray, n: np.ndarray, d: np.ndarray,
                lower: np.ndarray) -> np.ndarray:
    """Where a tie between ``lower`` and ``lower + 1`` rounds up, per the definition's table."""
    toward_p_is_up = d < 0  # p_k is the upper neighbour exactly when the axis runs down
    toward_q_is_up = d > 0
    if ties == "symmetric":
        return np.where(2 * i < n, toward_p_is_up, np.where(2 * i > n, toward_q_is_up, False))
    if ties == "start":
        return toward_p_is_up
    if ties == "end":
        return toward_q_is_up
    if ties == "floor":
        return np.zeros_like(lower, dtype=bool)
    if ties == "ceil":
        return np.ones_like(lower, dtype=bool)
    return lower % 2 == 1  # even


def closed_form(starts: np.ndarray, ends: np.ndarray, ties: str) -> tuple[np.ndarray, np.ndarray]:
    """``(voxels, offsets)`` of every segment, int64, in the layout of ``fast.lines``."""
    starts, ends = np.asarray(starts, np.int64), np.asarray(ends, np.int64)
    if starts.size and max(np.abs(starts).max(), np.abs(ends).max()) >= LIMIT:
        raise ValueError("closed_form is only valid for coordinates in int32")
    d = ends - starts
    n = np.abs(d).max(axis=1, initial=0)
    offsets = np.concatenate(([0], np.cumsum(n + 1))).astype(np.int64)
    owner = np.repeat(np.arange(len(n)), n + 1)  # the segment of each voxel
    i = np.arange(offsets[-1], dtype=np.int64) - offsets[owner]
    n_v = n[owner]
    divisor = np.maximum(n_v, 1)  # n == 0: i == 0 and d == 0, any divisor gives p
    voxels = np.empty((len(i), starts.shape[1]), dtype=np.int64)
    for k in range(starts.shape[1]):
        d_k = d[owner, k]
        numerator = i * d_k
        floor = numerator // divisor  # numpy floor division: exact for negatives
        twice_rest = 2 * (numerator - floor * divisor)  # 0 <= 2r < 2n
        lower = starts[owner, k] + floor
        up = (twice_rest > n_v) | ((twice_rest == n_v) & (n_v > 0)
                                   & tie_goes_up(ties, i, n_v, d_k, lower))
        voxels[:, k] = lower + up
    return voxels, offsets
