"""Draw docs/real.png: a float ray's exact walk, and the voxel a float Amanatides-Woo gets wrong.

Run ``.venv/bin/python docs/real_figure.py`` (needs the ``bench`` extra for matplotlib
and the built extension). The ray is ``(0, 0) -> (5.25, 3.75)``: it passes exactly
through the grid vertex ``(3.5, 2.5)`` at ``t = 2/3``. The exact walk
(``voxline.walk``, corners ``symmetric``: after ``t = 1/2`` the last axis moves first)
goes up to ``(3, 3)`` there; the float Amanatides-Woo of ``voxline bench --endpoints
float64`` (``fast/_real.c``'s ``float_walk``, whose ``<`` comparisons also move y first
on an exact tie) computes ``tMax_x`` one rounding below ``tMax_y`` and goes right to
``(4, 2)``, a voxel the segment only touches at that one point.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402
from voxline.fast import _real  # noqa: E402

import voxline  # noqa: E402

P, Q = (0.0, 0.0), (5.25, 3.75)
OUT = Path(__file__).with_name("real.png")


def float_walk(p: tuple[float, ...], q: tuple[float, ...]) -> list[tuple[int, ...]]:
    """The float baseline's walk of one segment."""
    s, e = np.array([p]), np.array([q])
    length = np.empty(1, dtype=np.int64)
    _real.float_lines(1, s, e, 1, len(p), None, length)
    rows = np.empty((len(p), int(length[0])), dtype=np.int64)
    _real.float_lines(1, s, e, 1, len(p), np.array([0, length[0]], dtype=np.int64), rows)
    return [tuple(v) for v in rows.T.tolist()]


def _cell(ax, v, **style) -> None:
    ax.add_patch(Rectangle((v[0] - 0.5, v[1] - 0.5), 1, 1, **style))


def draw(out: Path = OUT) -> Path:
    exact = [tuple(v) for v in voxline.walk(P, Q).tolist()]
    floats = float_walk(P, Q)
    wrong = [v for v in floats if v not in exact]
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    for v in exact:
        _cell(ax, v, facecolor="#9ecae1", edgecolor="#3182bd", linewidth=1)
    for v in wrong:
        _cell(ax, v, facecolor="none", edgecolor="#d62728", linewidth=2.5, hatch="//")
    ax.plot([P[0], Q[0]], [P[1], Q[1]], color="black", linewidth=1.5)
    ax.plot([3.5], [2.5], "o", color="#d62728", markersize=6)
    ax.annotate("vertex (3.5, 2.5) at t = 2/3", (3.5, 2.5), (3.9, 1.1), fontsize=9,
                arrowprops={"arrowstyle": "->", "color": "#d62728"})
    ax.set_xlim(-0.5, 6.5)
    ax.set_ylim(-0.5, 4.5)
    ax.set_xticks(range(7))
    ax.set_yticks(range(5))
    ax.set_xticks([i - 0.5 for i in range(8)], minor=True)
    ax.set_yticks([i - 0.5 for i in range(6)], minor=True)
    ax.grid(which="minor", color="#cccccc", linewidth=0.6)
    ax.set_aspect("equal")
    ax.legend(handles=[Patch(facecolor="#9ecae1", edgecolor="#3182bd",
                             label="voxline.walk((0, 0), (5.25, 3.75)): exact"),
                       Patch(facecolor="none", edgecolor="#d62728", hatch="//",
                             label="float Amanatides-Woo: its wrong voxel")],
              loc="upper left", fontsize=8)
    ax.set_title("A float ray through a grid vertex", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


if __name__ == "__main__":
    print(draw(Path(sys.argv[1]) if len(sys.argv) > 1 else OUT))
