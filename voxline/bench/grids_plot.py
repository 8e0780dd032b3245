"""The picture of ``voxline bench --grids --plot``: a fan of rays rasterized into a volume.

A point source outside a 128^3 grid sends rays to a square of detector cells
beyond the far face (a cone-beam projector's rays), each counted once per voxel
it crosses by :func:`voxline.rasterize`; the figure shows the middle slice
(the rays of the detector row in that plane, denser toward the source) and
one ray's voxels from :func:`voxline.line` with ``shape=``.
Needs matplotlib (the ``bench`` extra); written through
:func:`voxline.files.write_atomic_with`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

import voxline
from voxline.files import write_atomic_with

SIZE = 128


def fan(pitch: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """Rays from a source on the plane ``x = -SIZE`` to a square of detector cells (every
    ``pitch``-th integer, the middle one included) on ``x = 2 * SIZE``."""
    source = np.array([-SIZE, SIZE // 2, SIZE // 2])
    cells = np.arange(SIZE // 2 - SIZE, 2 * SIZE - SIZE // 2 + 1, pitch, dtype=np.int64)
    yy, zz = np.meshgrid(cells, cells, indexing="ij")
    ends = np.stack([np.full(yy.size, 2 * SIZE), yy.ravel(), zz.ravel()], axis=1)
    return np.broadcast_to(source, ends.shape).copy(), ends


def plot(path: Path) -> None:
    """Draw the slice ``z = SIZE / 2`` of the fan's grid and write it to ``path`` (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    starts, ends = fan()
    grid = voxline.rasterize(starts, ends, (SIZE,) * 3, out=np.zeros((SIZE,) * 3, np.int32))
    one = voxline.line((-SIZE, 100, SIZE // 2), (2 * SIZE, 10, SIZE // 2),
                       shape=(SIZE,) * 3)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.6))
    image = left.imshow(grid[:, :, SIZE // 2].T, origin="lower", cmap="magma")
    left.set_title(f"{len(starts)} rays rasterized, slice z = {SIZE // 2}")
    left.set_xlabel("x")
    left.set_ylabel("y")
    fig.colorbar(image, ax=left, label="rays through the voxel")
    mask = np.zeros((SIZE, SIZE), bool)
    mask[one[:, 0], one[:, 1]] = True
    right.imshow(mask.T, origin="lower", cmap="Greys")
    right.set_title(f"one ray clipped to the grid: {len(one)} voxels")
    right.set_xlabel("x")
    fig.tight_layout()
    write_atomic_with(path, lambda handle: fig.savefig(handle, format="png", dpi=90))
    plt.close(fig)
