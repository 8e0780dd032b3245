"""voxline.spec: the executable specification of the nearest-voxel 3D line.

Everything else in voxline is judged against this package. It computes with
integers only (exact at any size) and depends on nothing outside the standard library.

- :func:`line`, :func:`iter_line`, :func:`voxel`: the definition (``spec.line``).
- :func:`polyline`: segments joined without repeating their vertices;
  :mod:`voxline.spec.clip`: the kept steps of a clipped line, in O(D).
- :data:`TIES`: the tie policies, in the order of the definition's table.
- :func:`walk`, :func:`iter_walk`, :func:`walk_voxel`: the 6-connected walk
  (``spec.walk``), its corner policies :data:`CORNERS` (``spec.corners``);
  :func:`supercover`, :func:`iter_supercover`: every voxel the segment touches
  (``spec.supercover``).
- :mod:`voxline.spec.inputs`: what every implementation accepts, and the errors
  (``as_real_points``: float, ``Fraction`` and NumPy endpoints, read exactly).
- :mod:`voxline.spec.real`, :mod:`voxline.spec.real_walk`,
  :mod:`voxline.spec.real_supercover`: the three families between real
  endpoints (issue 20, ``docs/real-endpoints.md``); on integers, the above.
"""

from .corners import CORNERS
from .inputs import TIES
from .line import iter_line, line, voxel
from .polyline import polyline
from .supercover import iter_supercover, supercover
from .walk import iter_walk, walk, walk_voxel

__all__ = [
    "CORNERS", "TIES", "iter_line", "iter_supercover", "iter_walk", "line", "polyline",
    "supercover", "voxel", "walk", "walk_voxel",
]
