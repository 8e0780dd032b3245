"""An exact vectorized closed form of the spec, in integer NumPy: the bulk oracle.

For a batch of segments it computes every voxel straight from the definition,
``V_k(i) = round(p_k + i * d_k / n)`` with the policy's tie rule, by one
floor division and one remainder per coordinate: no DDA, no spans, nothing
shared with the code under test. Valid when every coordinate lies in int32
and every ``n < 2**31`` (so ``i * d_k`` and ``p_k + floor + 1`` fit int64);
:class:`ClosedForm` refuses anything else.

The policy-independent part (floor, remainder, the ties' positions) is
computed once per batch; :meth:`ClosedForm.voxels` then settles the ties,
which are few, for one policy.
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
        return np.zeros(lower.shape, dtype=bool)
    if ties == "ceil":
        return np.ones(lower.shape, dtype=bool)
    return lower % 2 == 1  # even


class ClosedForm:
    """The voxels of a batch of segments, in the layout of ``fast.lines``, int64."""

    #: voxels per chunk: small enough that the temporaries stay in the allocator's pool
    CHUNK = 2**17

    def __init__(self, starts: np.ndarray, ends: np.ndarray) -> None:
        starts, ends = np.asarray(starts, np.int64), np.asarray(ends, np.int64)
        if starts.size and max(np.abs(starts).max(), np.abs(ends).max()) >= LIMIT:
            raise ValueError("ClosedForm is only valid for coordinates in int32")
        d = ends - starts
        n = np.abs(d).max(axis=1, initial=0)
        self.offsets = np.concatenate(([0], np.cumsum(n + 1))).astype(np.int64)
        self.base = np.empty((int(self.offsets[-1]), starts.shape[1]), dtype=np.int64)
        parts: list[list[tuple[np.ndarray, ...]]] = [[] for _ in range(starts.shape[1])]
        first = 0
        while first < len(n):  # lines [first, last) hold about CHUNK voxels
            last = max(first + 1, int(np.searchsorted(self.offsets, self.offsets[first]
                                                      + self.CHUNK, side="right")) - 1)
            self._chunk(starts, d, n, first, min(last, len(n)), parts)
            first = min(last, len(n))
        empty = (np.empty(0, np.int64),) * 5  # an empty batch has no chunk
        self.ties = [tuple(np.concatenate(c) for c in zip(*part, strict=True)) if part else empty
                     for part in parts]

    def _chunk(self, starts: np.ndarray, d: np.ndarray, n: np.ndarray, first: int, last: int,
               parts: list[list[tuple[np.ndarray, ...]]]) -> None:
        lo = int(self.offsets[first])
        owner = np.repeat(np.arange(first, last), n[first:last] + 1)
        i = np.arange(lo, int(self.offsets[last]), dtype=np.int64) - self.offsets[owner]
        n_v = n[owner]
        divisor = np.maximum(n_v, 1)  # n == 0: i == 0 and d == 0, any divisor gives p
        for k in range(starts.shape[1]):
            d_k = d[owner, k]
            numerator = i * d_k
            floor = numerator // divisor  # numpy floor division: exact for negatives
            twice_rest = 2 * (numerator - floor * divisor)  # 0 <= 2r < 2n
            lower = starts[owner, k] + floor
            self.base[lo:lo + len(i), k] = lower + (twice_rest > n_v)
            at = np.flatnonzero((twice_rest == n_v) & (n_v > 0))  # exactly half way
            parts[k].append((at + lo, i[at], n_v[at], d_k[at], lower[at]))

    def voxels(self, ties: str) -> np.ndarray:
        """Every voxel of every segment under policy ``ties``, shape ``(total, D)``."""
        out = self.base.copy()
        for k, (at, i, n, d, lower) in enumerate(self.ties):
            out[at, k] += tie_goes_up(ties, i, n, d, lower)
        return out


def closed_form(starts: np.ndarray, ends: np.ndarray, ties: str) -> tuple[np.ndarray, np.ndarray]:
    """``(voxels, offsets)`` of every segment under ``ties``, like ``fast.lines``."""
    form = ClosedForm(starts, ends)
    return form.voxels(ties), form.offsets
