"""A plain adapter for scikit-image's ``skimage.draw.line_nd`` (no exception handling).

``line_nd(start, stop, endpoint=True)`` returns one array of indices per axis;
the adapter stacks them into voxels. It computes the coordinates in floats, so
it mis-rounds ties (``voxline check python:examples/skimage_line.py:line``).
Needs scikit-image (``pip install 'voxline[bench]'``).
"""

import numpy as np
from skimage.draw import line_nd


def line(p, q):
    """The voxels of ``line_nd`` from ``p`` to ``q``, as an ``(n + 1, D)`` array."""
    return np.stack(line_nd(p, q, endpoint=True), axis=1)
