"""voxline.reference: clear implementations of the line, for reading and for checking.

- :func:`line`, :func:`iter_line`: Kaufman's DDA (:mod:`.kaufman`), equal to
  ``voxline.spec.line`` for every tie policy.

Standard library only.
"""

from .kaufman import iter_line, line

__all__ = ["iter_line", "line"]
