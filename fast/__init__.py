"""voxline.fast: the span-by-span nearest-voxel line, in C when built, exact everywhere.

Public API (also ``voxline.line``, ``voxline.indices``, ``voxline.lines``):

- ``line(p, q, *, ties="symmetric") -> ndarray`` of shape ``(n + 1, D)``;
- ``indices(p, q, *, ties) -> tuple`` of ``D`` arrays, for ``grid[indices] = 1``;
- ``lines(starts, ends, *, ties) -> (voxels, offsets)``: line ``j`` is
  ``voxels[offsets[j]:offsets[j + 1]]``;
- :data:`NATIVE`: True when the C kernel :mod:`voxline.fast._native` is in use.

Every result equals ``voxline.spec.line`` for every tie policy. Output is int32
when every coordinate of the endpoints fits int32, else int64; coordinates
outside int64 raise ``OverflowError`` (``spec`` and ``reference`` take any
size). More than :data:`MAX_VOXELS` voxels in one call raise ``ValueError``.

The algorithm (paper sections 4-5, made exact; details in :mod:`.spans`):
each axis of the line is computed on its own. A minor axis (``0 < e < n``
moves over ``n`` steps) is a sequence of spans, runs of constant value whose
ends are the change points ``c_y``: the first step past the crossing
``(2y + 1) n / 2e``, or the crossing itself at a tie that moves up. An
incremental quotient/remainder recurrence gives each change point with one
addition and one comparison; only the first half is computed, the second
half is its mirror image (the symmetry lemma, with an exact correction for
ties whose mirror goes the same way), and the recurrence advances two spans
per decision (Rokne's double step). The values are then written span by span:
by ``np.repeat`` in :mod:`.pure`, by fill loops in ``_native.c``.

Environment: ``VOXLINE_PUREPYTHON=1`` forces the pure path;
``VOXLINE_REQUIRE_NATIVE=1`` makes this import fail when the C kernel is not
built (``make test`` sets it, so the suite cannot pass on the fallback).
"""

from __future__ import annotations

import os

from .checks import MAX_VOXELS

__all__ = ["MAX_VOXELS", "NATIVE", "indices", "line", "lines"]


def _truthy(name: str) -> bool:
    return os.environ.get(name, "") not in ("", "0")


if _truthy("VOXLINE_PUREPYTHON"):
    from .pure import indices, line, lines

    NATIVE = False
else:
    try:
        from .native import indices, line, lines

        NATIVE = True
    except ImportError:
        if _truthy("VOXLINE_REQUIRE_NATIVE"):
            raise ImportError(
                "VOXLINE_REQUIRE_NATIVE is set but the C kernel voxline.fast._native "
                "is not built (reinstall with a C compiler: pip install -e .)"
            ) from None
        from .pure import indices, line, lines

        NATIVE = False
