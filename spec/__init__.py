"""voxline.spec: the executable specification of the nearest-voxel 3D line.

Everything else in voxline is judged against this package. It computes with
integers only (exact at any size) and depends on nothing outside the standard library.

- :func:`line`, :func:`iter_line`, :func:`voxel`: the definition (``spec.line``).
- :func:`polyline`: segments joined without repeating their vertices;
  :mod:`voxline.spec.clip`: the kept steps of a clipped line, in O(D).
- :data:`TIES`: the tie policies, in the order of the definition's table.
- :mod:`voxline.spec.inputs`: what every implementation accepts, and the errors.
"""

from .inputs import TIES
from .line import iter_line, line, voxel
from .polyline import polyline

__all__ = ["TIES", "iter_line", "line", "polyline", "voxel"]
