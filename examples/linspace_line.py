"""The NumPy idiom for a line: ``np.round(np.linspace(p, q, n + 1))``. Wrong on small lines.

``np.linspace`` computes ``p + i * ((q - p) / n)`` in float64. At a tie the
exact coordinate is ``k + 1/2``, but the float one is often a hair off:
``np.linspace(0, 29, 55)[27]`` is ``14.500000000000002``, which ``np.round``
sends to 15, while the exact 14.5 goes to 14 under half-to-even. So this
line matches no tie policy, already from ``(0, 0) -> (54, 29)``:
``voxline check python:examples/linspace_line.py:line`` finds it.
"""

import numpy as np


def line(p, q):
    """The voxels from ``p`` to ``q``: linspace, then round half to even."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    return np.round(np.linspace(p, q, n + 1)).astype(np.int64)
