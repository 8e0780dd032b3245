"""The batch and output arguments of ``voxline.fast``: ``out=``, ``threads=``, line lengths.

Shared by the pure and the native paths, so both accept and refuse the same
calls with the same messages:

- :func:`line_lengths` gives ``n + 1`` for every line of a batch before any
  voxel is computed, so ``offsets`` and the size of an ``out=`` array are known
  up front (``offsets = [0, *cumsum(lengths)]``, ``total = offsets[-1]``);
- :func:`batch_out` checks an ``out=`` array of ``lines``: shape ``(D, total)``
  C-contiguous (or the ``(total, D)`` voxels a previous call returned, whose
  transpose is), writable, int32 or int64 (int32 only when every coordinate
  fits int32);
- :func:`line_out` does the same for ``line`` (shape ``(n + 1, D)``) and
  ``indices`` (shape ``(D, n + 1)``);
- :func:`thread_count` reads ``threads=``: ``None`` is every usable core,
  else a positive integer.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from . import checks

#: The most threads ``lines`` starts (more are refused: a typo, not a machine).
MAX_THREADS = 256


def line_lengths(starts: object, ends: object, *, ties: object = "symmetric") -> np.ndarray:
    """``n + 1`` (int64) for every line ``starts[j] -> ends[j]``; the batch checked as ``lines``
    checks it (shapes, dtypes, int64 range, the output bound). ``ties`` only matters for
    real endpoints (:func:`voxline.fast.real.line_lengths`: the voxel count of each line
    of ``lines(starts, ends, ties=ties)``, where a tie can merge two voxels).

    >>> line_lengths([[0, 0, 0], [1, 1, 1]], [[27, 11, 4], [1, 1, 1]]).tolist()
    [28, 1]
    """
    from . import real  # fast/real.py imports this module

    if real.takes(starts, ends):
        return real.line_lengths(starts, ends, ties=ties)
    starts_, ends_, _ = checks.batch_args(starts, ends, ties)
    return checks.batch_lengths(starts_, ends_)


def offsets_of(lengths: np.ndarray) -> np.ndarray:
    """``[0, l0, l0 + l1, ...]``: where each line starts in the output (int64, m + 1 entries)."""
    offsets = np.zeros(len(lengths) + 1, dtype=np.int64)
    np.cumsum(lengths, out=offsets[1:])
    return offsets


def thread_count(threads: object) -> int:
    """``threads=`` as a number of threads: ``None`` is every core this process may use."""
    if threads is None:
        usable = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
        return max(1, len(usable) if usable else (os.cpu_count() or 1))
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)):
        raise TypeError(f"threads must be None or a positive integer, got "
                        f"{type(threads).__name__} {threads!r}")
    if not 1 <= int(threads) <= MAX_THREADS:
        raise ValueError(f"threads must be None or an integer in 1..{MAX_THREADS}, got {threads}")
    return int(threads)


def _dtype_for(out: np.ndarray, wide: bool, name: str) -> None:
    if out.dtype not in (np.dtype(np.int32), np.dtype(np.int64)):
        raise TypeError(f"{name} must have dtype int32 or int64, got {out.dtype}")
    if wide and out.dtype != np.dtype(np.int64):
        raise TypeError(f"{name} must have dtype int64: a coordinate lies outside int32")
    if not out.flags.writeable:
        raise ValueError(f"{name} must be writable")


def _as_array(out: object, name: str) -> np.ndarray:
    if type(out) is not np.ndarray:
        raise TypeError(f"{name} must be a numpy.ndarray (exactly), got {type(out).__name__}")
    return out


def batch_out(out: object, dim: int, total: int, wide: bool) -> np.ndarray:
    """The ``(D, total)`` C-contiguous block ``lines`` writes into (see the module doc)."""
    array = _as_array(out, "out")
    if array.shape == (total, dim) and array.T.flags.c_contiguous:
        array = array.T  # the voxels a previous call returned
    if array.shape != (dim, total) or not array.flags.c_contiguous:
        raise ValueError(f"out must be a C-contiguous array of shape (D, total) = ({dim}, "
                         f"{total}) (or the (total, D) voxels of a previous call), got shape "
                         f"{array.shape}")
    _dtype_for(array, wide, "out")
    return array


def line_out(out: object, dim: int, voxels: int, wide: bool, transposed: bool) -> np.ndarray:
    """The ``out=`` of ``line`` (``transposed``: shape ``(n + 1, D)``) or ``indices``
    (``(D, n + 1)``); any strides, written in place."""
    array = _as_array(out, "out")
    shape = (voxels, dim) if transposed else (dim, voxels)
    if array.shape != shape:
        raise ValueError(f"out must have shape {shape}, got {array.shape}")
    _dtype_for(array, wide, "out")
    return array


def write_into(block: np.ndarray, out: Any) -> None:
    """Copy a computed ``(D, n)`` block into a checked ``(D, n)`` target."""
    np.copyto(out, block, casting="same_kind")
