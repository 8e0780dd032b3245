"""``voxline bench --grids``: rays into a volume, and what clipping costs.

Table 1 (rays per second; the issue's workload): ``rays`` random rays, each
from a uniform voxel of an ``n``-cube grid to that point plus an offset whose
components are uniform in ``[-L, L]``, ``L`` uniform in ``1..256`` per ray, so
many rays leave the grid and are clipped. Candidates, interleaved round by
round (one round each, then the next round), medians reported:

- ``rasterize``, 1 thread and every usable core (slabs of axis 0);
- ``partial grids``: the other way to use the cores, measured rather than
  assumed: the rays split in one chunk per core, each rasterized on one
  thread into its own grid (the C walker, GIL released), the grids then summed;
- ``lines + np.add.at``: what a user does with ``voxline.lines(...,
  shape=...)``, in chunks of ``CHUNK`` rays so the voxels fit in memory;
- ``skimage line_nd``: a Python loop over ``skimage.draw.line_nd``, masked to
  the grid and added with ``np.add.at``, on the first ``sample`` rays only
  (a different rounding rule: a throughput peer, not the same voxels).

Table 2 (clipping): ``voxline.line((-2**40, 0, 0), (2**40, 5, 7),
shape=(512,) * 3)`` (2**41 steps, 512 kept) against the 512-voxel line it
keeps, drawn unclipped; that line again with ``shape=`` and ``box=`` (inside: nothing
to clip, so it should cost the unclipped call), and a 1024-step line of which
``shape=`` keeps the middle 512 (partly clipped); microseconds per call.

Every grid is checked against the 1-thread one (equal counts), so a fast
wrong answer cannot be reported.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np

import voxline
from voxline.bench.machine import describe, machine

#: Rays per ``voxline.lines`` call in the ``lines + np.add.at`` candidate.
CHUNK = 50_000


def workload(rays: int, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``(starts, ends)``, int64 ``(rays, 3)``: starts in the grid, offsets up to 256 long."""
    rng = np.random.default_rng(seed)
    starts = rng.integers(0, n, size=(rays, 3))
    reach = rng.integers(1, 257, size=(rays, 1))
    ends = starts + rng.integers(-reach, reach + 1, size=(rays, 3))
    return starts, ends


def _partial_grids(starts: np.ndarray, ends: np.ndarray, shape: tuple[int, ...],
                   threads: int) -> np.ndarray:
    chunks = np.array_split(np.arange(len(starts)), threads)
    with ThreadPoolExecutor(threads) as pool:
        grids = list(pool.map(lambda idx: voxline.rasterize(
            starts[idx], ends[idx], out=np.zeros(shape, np.int32), threads=1), chunks))
    return np.sum(grids, axis=0, dtype=np.int32)


def _lines_add_at(starts: np.ndarray, ends: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    grid = np.zeros(shape, np.int32)
    for j in range(0, len(starts), CHUNK):
        voxels, _ = voxline.lines(starts[j:j + CHUNK], ends[j:j + CHUNK], shape=shape)
        np.add.at(grid, tuple(voxels.T), 1)
    return grid


def _line_nd(starts: np.ndarray, ends: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    from skimage.draw import line_nd

    grid = np.zeros(shape, np.int32)
    size = np.array(shape)[:, None]
    for p, q in zip(starts, ends, strict=True):
        idx = np.array(line_nd(p, q, endpoint=True))
        keep = ((idx >= 0) & (idx < size)).all(axis=0)
        np.add.at(grid, tuple(idx[:, keep]), 1)
    return grid


def _timed(fn: Callable[[], Any]) -> tuple[float, Any]:
    start = time.perf_counter()
    result = fn()
    return time.perf_counter() - start, result


def rays_table(rays: int, n: int, sample: int, repeat: int, seed: int,
               note: Callable[[str], None]) -> dict[str, Any]:
    """Table 1's raw rounds: seconds per candidate per round, and the rays each covers."""
    starts, ends = workload(rays, n, seed)
    shape = (n, n, n)
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (
        os.cpu_count() or 1)
    candidates: dict[str, tuple[int, Callable[[], np.ndarray]]] = {
        "rasterize, 1 thread": (rays, lambda: voxline.rasterize(
            starts, ends, out=np.zeros(shape, np.int32), threads=1)),
        f"rasterize, {cores} threads": (rays, lambda: voxline.rasterize(
            starts, ends, out=np.zeros(shape, np.int32), threads=cores)),
        f"partial grids, {cores} threads": (rays, lambda: _partial_grids(
            starts, ends, shape, cores)),
        "lines + np.add.at": (rays, lambda: _lines_add_at(starts, ends, shape)),
    }
    try:
        import skimage  # noqa: F401

        k = min(sample, rays)
        candidates[f"skimage line_nd loop ({k} rays)"] = (
            k, lambda: _line_nd(starts[:k], ends[:k], shape))
    except ImportError:
        note("scikit-image is not installed: no line_nd row (pip install 'voxline[bench]')")
    seconds: dict[str, list[float]] = {name: [] for name in candidates}
    reference = None
    for r in range(repeat):
        for name, (_, fn) in candidates.items():
            note(f"grids round {r + 1}/{repeat}: {name}")
            elapsed, grid = _timed(fn)
            seconds[name].append(elapsed)
            if name.startswith("rasterize, 1"):
                reference = grid
            elif not name.startswith("skimage") and not np.array_equal(grid, reference):
                raise AssertionError(f"{name} disagrees with rasterize on 1 thread")
    voxels = int(reference.sum()) if reference is not None else 0
    return {"rays": rays, "grid": n, "voxels": voxels, "cores": cores, "seconds": seconds,
            "rays_per_candidate": {name: k for name, (k, _) in candidates.items()}}


def clip_table(repeat: int, calls: int = 2000) -> dict[str, Any]:
    """Table 2's raw rounds: microseconds per call of the clipped and the short line."""
    far = ((-2**40, 0, 0), (2**40, 5, 7))
    kept = voxline.line(*far, shape=(512, 512, 512))
    near = (tuple(kept[0].tolist()), tuple(kept[-1].tolist()))
    redrawn = voxline.line(*near)  # the classic clipping bug: not the same voxels
    box = ((0, 0, 0), (512, 512, 512))
    half = ((-256, 2, 3), (767, 3, 4))  # 1024 steps, the middle 512 inside
    if len(kept) != 512 or len(redrawn) != 512 or len(voxline.line(*half, shape=box[1])) != 512:
        raise AssertionError("the clipped line does not keep 512 voxels")
    candidates = {
        "line(-2**40..2**40, shape=512**3)": lambda: voxline.line(*far, shape=(512,) * 3),
        "a 512-voxel line, unclipped": lambda: voxline.line(*near),
        "the same, with shape=512**3": lambda: voxline.line(*near, shape=(512,) * 3),
        "the same, with box=(0, 512**3)": lambda: voxline.line(*near, box=box),
        "1024 steps, 512 kept (partly clipped)": lambda: voxline.line(*half, shape=(512,) * 3),
        "the same 1024, with box=(0, 512**3)": lambda: voxline.line(*half, box=box),
    }
    micros: dict[str, list[float]] = {name: [] for name in candidates}
    for _ in range(repeat):
        for name, fn in candidates.items():
            start = time.perf_counter()
            for _ in range(calls):
                fn()
            micros[name].append((time.perf_counter() - start) / calls * 1e6)
    differ = int((redrawn != kept).any(axis=1).sum())
    return {"calls": calls, "microseconds": micros, "redrawn_differ": differ,
            "clipped_ends": [list(near[0]), list(near[1])]}


def _median(values: list[float]) -> float:
    return float(np.median(values))


def format_rays(result: dict[str, Any]) -> str:
    """Table 1 as text: rays per second (median, low, high) and the ratios the issue asks."""
    secs, per = result["seconds"], result["rays_per_candidate"]
    rate = {name: per[name] / _median(s) for name, s in secs.items()}
    lines = [f"Rays into a {result['grid']}^3 grid: {result['rays']} random rays of length up "
             f"to 256 ({result['voxels']} voxels kept), {len(next(iter(secs.values())))} rounds",
             f"{'candidate':<36} {'rays/s (median)':>16} {'low':>12} {'high':>12}"]
    for name, s in secs.items():
        lines.append(f"{name:<36} {rate[name]:>16,.0f} {per[name] / max(s):>12,.0f} "
                     f"{per[name] / min(s):>12,.0f}")
    cores = result["cores"]
    one, many = rate["rasterize, 1 thread"], rate[f"rasterize, {cores} threads"]
    partial = rate[f"partial grids, {cores} threads"]
    lines.append(f"rasterize ({cores} threads) / lines + np.add.at: "
                 f"{many / rate['lines + np.add.at']:.1f}x (target >= 10x)")
    lines.append(f"rasterize 1 -> {cores} threads: {many / one:.2f}x (target >= 1.6x at 2); "
                 f"slabs / partial grids at {cores} threads: {many / partial:.2f}x")
    return "\n".join(lines)


def format_clip(result: dict[str, Any]) -> str:
    """Table 2 as text: microseconds per call."""
    lines = [f"Clipping cost ({result['calls']} calls per round, median microseconds per call)"]
    micros = result["microseconds"]
    for name, values in micros.items():
        lines.append(f"{name:<40} {_median(values):>10.2f} us")
    far, near, inside, _, partial = (_median(v) for v in list(micros.values())[:5])
    lines.append(f"clipped 2**41-step line / 512-voxel line: {far / near:.2f}x")
    lines.append(f"a line inside shape= / the same line unclipped: {inside / near:.2f}x; "
                 f"partly clipped (512 of 1024 kept) / 512-voxel line: {partial / near:.2f}x")
    a, b = (tuple(e) for e in result["clipped_ends"])
    lines.append(f"re-drawing a line between the clipped ends {a}-{b} changes "
                 f"{result['redrawn_differ']} of the 512 voxels (the clipping bug avoided)")
    return "\n".join(lines)


def command(args: argparse.Namespace) -> int:
    """``voxline bench --grids``: both tables, then ``--json`` / ``--plot`` if asked."""
    from voxline.bench.timing import Progress

    progress = Progress(enabled=not args.quiet)
    info = machine()
    print(f"Machine: {describe(info)}", end="\n\n")
    rays = rays_table(args.rays, args.grid, args.sample, args.repeat, args.seed, progress.note)
    print(format_rays(rays), end="\n\n")
    clip = clip_table(args.repeat)
    print(format_clip(clip))
    info["load_average_at_end"] = list(os.getloadavg()) if hasattr(os, "getloadavg") else None
    print(f"load average at start {info['load_average_at_start']}, "
          f"at end {info['load_average_at_end']}")
    if args.json is not None:
        import json

        from voxline.files import write_atomic

        record = {"machine": info, "rays": rays, "clip": clip}
        write_atomic(args.json, json.dumps(record, indent=1) + "\n")
        print(f"wrote {args.json}")
    if args.plot is not None:
        from voxline.bench.grids_plot import plot

        plot(args.plot)
        print(f"wrote {args.plot}")
    return 0
