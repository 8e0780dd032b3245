"""The benchmark figure: ns per voxel against x, and speed-up over Kaufman beside the paper's.

Left panel: the median ns/voxel of each kernel for every pyramid x measured
(bars from the fastest to the slowest round), ``floor`` drawn dashed (the
cost of writing the voxels with no line logic).
Right panel: ``kaufman / spans`` and ``kaufman / spans2`` for each x, ours
(filled) beside the paper's Table 2 (hollow), x = 100, 500, 1000.
Needs matplotlib (the ``bench`` extra); drawn off-screen (Agg).
"""

from __future__ import annotations

from pathlib import Path

from voxline.bench import table2
from voxline.bench.native import KERNELS
from voxline.bench.suite import BenchRun
from voxline.files import write_atomic_with

STYLE = {"kaufman": "tab:red", "spans": "tab:blue", "spans2": "tab:green", "floor": "black",
         "auto": "tab:purple", "lanes": "tab:orange"}


class PlotUnavailable(RuntimeError):
    """matplotlib is not installed."""


def plot(bench: BenchRun, path: Path) -> None:
    """Draw the figure of ``bench`` into ``path`` (PNG)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise PlotUnavailable("--plot needs matplotlib: pip install 'voxline[bench]'") from None
    done = [r for r in bench.native if r.rows()]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for kernel in KERNELS:
        pts = [(r.work.x, r.rows()[kernel], r.work.voxels) for r in done if kernel in r.rows()]
        if pts:
            xs = [x for x, _, _ in pts]
            ys = [row["ns_per_voxel"] for _, row, _ in pts]
            low = [y - row["min"] * 1e9 / v for y, (_, row, v) in zip(ys, pts, strict=True)]
            high = [row["max"] * 1e9 / v - y for y, (_, row, v) in zip(ys, pts, strict=True)]
            left.errorbar(xs, ys, yerr=[low, high], marker="o", color=STYLE[kernel],
                          label=kernel, capsize=3,
                          linestyle="--" if kernel == "floor" else "-")
    left.set(xlabel="x (pyramid size)", ylabel="ns per voxel (median; bars: min..max)",
             ylim=(0, None),
             title="C kernels, whole pyramid workload")
    left.legend()
    for kernel, offset in (("spans", -0.15), ("spans2", 0.15)):
        ours = [(r.work.x, r.rows()[kernel]["speedup_vs_kaufman"]) for r in done
                if kernel in r.rows() and "speedup_vs_kaufman" in r.rows()[kernel]]
        paper = [(x, row["kaufman"] / row[kernel]) for x, row in table2.SECONDS.items()]
        for series, fill, tag in ((ours, True, "ours"), (paper, False, "paper")):
            if not series:
                continue
            xs, ys = zip(*series, strict=True)
            right.plot([x * (1 + offset / 10) for x in xs], ys, marker="s" if fill else "D",
                       linestyle="-" if fill else ":", color=STYLE[kernel],
                       markerfacecolor=STYLE[kernel] if fill else "none",
                       label=f"kaufman/{kernel}, {tag}")
    right.set(xlabel="x (pyramid size)", ylabel="speed-up over kaufman (median)",
              xscale="log", ylim=(0, None), title="speed-up: this machine vs the paper")
    right.legend(fontsize="small")
    machine = bench.machine
    fig.suptitle(f"voxline bench on {machine['cpu_model']} ({machine['usable_cores']} cores), "
                 f"{machine['native'].get('compiler')}", fontsize="small")
    fig.tight_layout()
    write_atomic_with(path, lambda handle: fig.savefig(handle, format="png", dpi=110))
    plt.close(fig)
