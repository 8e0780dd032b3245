"""voxline.fast: the span-by-span nearest-voxel line, in C when built, exact everywhere.

Public API (also ``voxline.line``, ``voxline.indices``, ``voxline.lines``):

- ``line(p, q, *, ties="symmetric", out=None) -> ndarray`` of shape ``(n + 1, D)``;
- ``indices(p, q, *, ties, out=None) -> tuple`` of ``D`` arrays, for ``grid[indices] = 1``;
- ``lines(starts, ends, *, ties, out=None, threads=None) -> (voxels, offsets)``:
  line ``j`` is ``voxels[offsets[j]:offsets[j + 1]]``; ``threads=None`` uses every
  usable core, the same result for any ``threads``;
- ``line_lengths(starts, ends, *, ties="symmetric")``: ``n + 1`` per line (with real
  endpoints each line's voxel count, which ``ties`` can change), so ``offsets`` and an
  ``out=`` array of shape ``(D, total)`` can be made before the call;
- ``box=``, ``shape=``, ``endpoint=`` on ``line``/``indices``/``lines``: the
  spec's clipped, half-open lines, only the kept steps generated (:mod:`.clip`);
  ``polyline(points, *, closed, ties)`` and ``rasterize(starts, ends, shape,
  ...)``, rays added into a grid in C on every core (:mod:`.raster`);
- ``walk(p, q, *, corners)``, ``supercover(p, q)``: every voxel the segment
  passes through (:mod:`.walks`, C in ``_walk.c``), and ``family="walk"`` /
  ``"supercover"`` on ``lines``, ``indices``, ``rasterize``, ``polyline``;
- ``first_hit``, ``visible``, ``project`` (rasterize's adjoint), ``values_along``:
  a volume read along rays, in C on every core (:mod:`.volume`);
- :data:`NATIVE`: True when the C kernel :mod:`voxline.fast._native` is in use;
  :func:`build_info` says which kernel runs and how it was built.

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

Environment (switches read by :mod:`._env`: ``1``/``yes``/``true``/``on``, the
same reading as ``setup.py``): ``VOXLINE_PUREPYTHON`` forces the pure path;
``VOXLINE_REQUIRE_NATIVE`` makes this import fail when the C kernel is not
built (``make test`` sets it, so the suite cannot pass on the fallback).
Without it, a missing kernel gives a :class:`NativeUnavailableWarning` at
import, so a build without a compiler (``CC=false pip install .``) is never
silent.
"""

from __future__ import annotations

import sys
import warnings
from typing import Any

from ._env import flag, kernel_problem
from .batch import line_lengths
from .checks import MAX_VALUES, MAX_VOXELS
from .polyline import polyline
from .raster import rasterize
from .ray import ray
from .volume import first_hit, project, values_along, visible
from .walks import supercover, walk

__all__ = ["MAX_VALUES", "MAX_VOXELS", "NATIVE", "NativeUnavailableWarning", "build_info",
           "indices", "line", "line_lengths", "lines", "polyline", "rasterize", "supercover",
           "walk"]
__all__ += ["first_hit", "project", "values_along", "visible"]  # a volume read along rays
__all__ += ["ray"]  # real endpoints (issue 20): every call above takes floats too, fast/real.py


class NativeUnavailableWarning(RuntimeWarning):
    """The C kernel is not built: voxline.fast runs its (exact, slower) pure-Python path."""


def _caller_level() -> int:
    """The ``stacklevel`` of the first frame outside voxline and the import machinery, so
    the warning names the user's line that imported voxline.fast (or used voxline.line)."""
    frame, level = sys._getframe(1), 1
    while frame.f_back is not None:
        module = str(frame.f_globals.get("__name__", ""))
        if not module.startswith(("voxline", "importlib", "_frozen_importlib")):
            break
        frame = frame.f_back
        # warnings.warn skips the import machinery's frames itself: count the others only
        level += not ("importlib" in frame.f_code.co_filename
                      and "_bootstrap" in frame.f_code.co_filename)
    return level


#: Why the C kernel is not in use (None when it is).
_FALLBACK: str | None = None

if flag("VOXLINE_PUREPYTHON"):
    from .pure import indices, line, lines

    NATIVE = False
    _FALLBACK = "VOXLINE_PUREPYTHON is set"
else:
    try:
        from .native import indices, line, lines

        NATIVE = True
    except ImportError as exc:
        if flag("VOXLINE_REQUIRE_NATIVE"):
            raise ImportError(f"VOXLINE_REQUIRE_NATIVE is set but {kernel_problem(exc)}; "
                              "reinstall with a C compiler: pip install -e .") from None
        from .pure import indices, line, lines

        NATIVE = False
        _FALLBACK = kernel_problem(exc)
        warnings.warn(f"{_FALLBACK}: voxline.fast uses its pure-Python path, exact but "
                      "much slower. Install a C compiler and reinstall voxline (from a "
                      "checkout: make clean, then make .venv/.voxline-installed; or "
                      "pip install --force-reinstall voxline, which takes the prebuilt "
                      "wheel), or set VOXLINE_PUREPYTHON=1 to choose the pure path "
                      "without this warning", NativeUnavailableWarning,
                      stacklevel=_caller_level())


def build_info() -> dict[str, Any]:
    """Which path runs and how it was built: ``native`` (bool), ``reason`` (why not, or
    None), and for the C kernel its ``compiler``, ``version`` and ``cflags``; ``real``:
    where the real-endpoint kernel applies (``domain``) and whether it is built."""
    info: dict[str, Any] = {"native": NATIVE, "reason": _FALLBACK}
    if NATIVE:
        from . import _native

        info.update(_native.build_info())
    from . import real

    info["real"] = {"native": real._KERNEL is not None, "domain": real.DOMAIN}
    return info
