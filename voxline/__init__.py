"""voxline: the formally specified nearest-voxel discrete line.

Layers, each with the same ``line(p, q, *, ties="symmetric")`` signature:

- :mod:`voxline.spec`: the definition, exact (the truth);
- :mod:`voxline.reference`: Kaufman's DDA, clear and exact;
- :mod:`voxline.fast`: the span algorithm, in Python and C, exact.

``voxline.line``, ``voxline.indices``, ``voxline.lines`` and ``voxline.line_lengths``
are the fast ones; ``voxline.walk`` and ``voxline.supercover`` (every voxel the
segment passes through, :mod:`voxline.fast.walks`) too, and ``voxline.first_hit``,
``visible``, ``project`` and ``values_along`` (a volume read along rays,
:mod:`voxline.fast.volume`).
They are loaded on first use, so ``import voxline.spec`` needs nothing outside
the standard library.
"""

from __future__ import annotations

from typing import Any

from voxline.spec import CORNERS, TIES

__all__ = ["CORNERS", "TIES", "indices", "line", "line_lengths", "lines", "polyline",
           "rasterize", "supercover", "walk"]
__all__ += ["first_hit", "project", "values_along", "visible"]
__all__ += ["ray"]  # a ray through a grid, real endpoints (issue 20)
__version__ = "0.1.0"

_FAST = ("line", "indices", "lines", "line_lengths", "polyline", "rasterize", "supercover",
         "walk")
_FAST += ("first_hit", "visible", "project", "values_along")
_FAST += ("ray",)


def __getattr__(name: str) -> Any:
    """Load ``voxline.fast`` on first use of ``line``/``indices``/``lines``, then bind them here.

    Binding them as module globals means later lookups never come back to this
    function, so ``voxline.line`` costs what ``voxline.fast.line`` costs.
    """
    if name in _FAST:
        from voxline import fast

        for attr in _FAST:
            globals()[attr] = getattr(fast, attr)
        return globals()[name]
    raise AttributeError(f"module 'voxline' has no attribute {name!r}")
