"""``voxline bench --volume``: a volume read along rays (first_hit, project), side by side.

Table 1 (rays/s): ``rays`` random rays, both ends uniform in an ``n``-cube,
through a uint8 volume whose voxels are occupied with probability 1%, 10% and
50%. Candidates, interleaved round by round, medians reported:

- ``first_hit``, 1 thread and every usable core (the C kernel, early exit);
- ``lines + indexing + argmax``: what a user writes today, ``voxline.lines(...,
  shape=)`` in chunks of ``CHUNK`` rays, the volume indexed at every voxel, the
  first hit per ray by ``np.minimum.reduceat`` of the hit positions;
- ``octomap castRay`` (``pyoctomap``, when it installs) on the first
  ``sample`` rays: an OcTree of resolution 1 holding the same occupied voxels,
  a ray from the start's centre toward the end, unknown cells ignored. Its own
  float ray walk, not the same voxels: a throughput peer only.

Table 2 (voxel-steps/s): ``project`` of a float32 phantom (spheres of several
densities in an ``n``-cube) along parallel-beam-like rays: ``angles`` views
about axis 0, a ``n x n`` detector each, every ray crossing the volume. Against
``lines + indexing + np.add.reduceat`` on the rays of the first
``numpy_angles`` views (its rate per voxel-step is what is compared), and the
machine's floors: a contiguous read (``np.sum``) and write (``fill``) of the
volume, elements per second.

Exactness, counted in the tables: every candidate of voxline's is checked
against the NumPy path (every ray: equal hits, equal sums up to the NumPy
path's own float32 summation, which is not the kernel's float64 order: there the
kernel is checked ray by ray against the spec instead), and ``check`` rays of
each workload against :mod:`voxline.spec.volume` itself.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable
from typing import Any

import numpy as np

import voxline
from voxline.bench.machine import describe, machine
from voxline.spec import volume as spec_volume

#: Rays per ``voxline.lines`` call in the NumPy candidates.
CHUNK = 20_000
#: The walk's rows of table 1: the exact walk and its float twin (strict-< order: "zyx").
WALK = 'first_hit(family="walk", corners="zyx"), 1 thread'
FLOAT_AW = "float Amanatides-Woo in C (a user's walk), 1 thread"
OCCUPANCIES = (0.01, 0.10, 0.50)


def cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (
        os.cpu_count() or 1)


def occupancy_volume(n: int, fraction: float, seed: int) -> np.ndarray:
    """A uint8 ``n``-cube, each voxel 1 with probability ``fraction``."""
    return (np.random.default_rng(seed).random((n, n, n), dtype=np.float32)
            < fraction).astype(np.uint8)


def random_rays(rays: int, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Both ends uniform in the cube: every line starts inside, so the step ``first_hit``
    reports is also the position in the clipped line the NumPy path sees."""
    rng = np.random.default_rng(seed)
    return rng.integers(0, n, size=(rays, 3)), rng.integers(0, n, size=(rays, 3))


def phantom(n: int) -> np.ndarray:
    """A float32 ``n``-cube: a large sphere of density 1 holding smaller ones of 0.25..2."""
    axis = (np.arange(n, dtype=np.float32) + 0.5) / n - 0.5
    z, y, x = np.meshgrid(axis, axis, axis, indexing="ij", sparse=True)
    vol = np.where(x**2 + y**2 + z**2 < 0.45**2, 1.0, 0.0).astype(np.float32)
    for (cz, cy, cx), r, d in (((0.1, 0.1, 0.0), 0.12, 2.0), ((-0.15, 0.0, 0.1), 0.08, 0.25),
                               ((0.0, -0.2, -0.1), 0.1, 1.5)):
        vol[(x - cx)**2 + (y - cy)**2 + (z - cz)**2 < r**2] = d
    return vol


def parallel_beam(n: int, angles: int) -> tuple[np.ndarray, np.ndarray]:
    """``angles * n * n`` rays: views about axis 0, each an ``n x n`` detector of rays
    perpendicular to it, ends rounded to integers outside the volume."""
    c = (n - 1) / 2
    theta = np.pi * np.arange(angles) / angles
    u, z = np.meshgrid(np.arange(n) - c, np.arange(n), indexing="ij")
    starts, ends = [], []
    for t in theta:
        d, perp = np.array([np.cos(t), np.sin(t)]), np.array([-np.sin(t), np.cos(t)])
        mid = c + u[..., None] * perp  # (n, n, 2): the ray's point nearest the axis, in (y, x)
        a, b = mid - n * d, mid + n * d
        starts.append(np.stack([z, a[..., 0], a[..., 1]], axis=-1).reshape(-1, 3))
        ends.append(np.stack([z, b[..., 0], b[..., 1]], axis=-1).reshape(-1, 3))
    return (np.rint(np.concatenate(starts)).astype(np.int64),
            np.rint(np.concatenate(ends)).astype(np.int64))


def numpy_first_hit(vol: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """The first hit's index in each clipped ray (-1 for none), by ``lines`` and NumPy."""
    out = np.empty(len(starts), np.int64)
    for j in range(0, len(starts), CHUNK):
        voxels, offsets = voxline.lines(starts[j:j + CHUNK], ends[j:j + CHUNK],
                                        shape=vol.shape)
        hit = vol[tuple(voxels.T)] != 0
        pos = np.where(hit, np.arange(len(hit)), len(hit))
        first = np.minimum.reduceat(np.append(pos, len(hit)), offsets[:-1])
        first = np.where(np.diff(offsets) > 0, first, len(hit))
        out[j:j + CHUNK] = np.where(first < offsets[1:], first - offsets[:-1], -1)
    return out


def numpy_project(vol: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Each ray's sum, by ``lines``, indexing and ``np.add.reduceat``."""
    out = np.empty(len(starts), np.float64)
    for j in range(0, len(starts), CHUNK):
        voxels, offsets = voxline.lines(starts[j:j + CHUNK], ends[j:j + CHUNK],
                                        shape=vol.shape)
        values = np.append(vol[tuple(voxels.T)].astype(np.float64), 0.0)
        sums = np.add.reduceat(values, offsets[:-1])
        out[j:j + CHUNK] = np.where(np.diff(offsets) > 0, sums, 0.0)
    return out


def octomap_tree(vol: np.ndarray) -> Any:
    import pyoctomap

    tree = pyoctomap.OcTree(1.0)
    tree.updateNodes(np.argwhere(vol != 0).astype(np.float64) + 0.5, True)
    tree.updateInnerOccupancy()
    return tree


def octomap_first_hit(tree: Any, starts: np.ndarray, ends: np.ndarray) -> int:
    """``castRay`` per ray (the number of hits: the result is not comparable voxel by voxel)."""
    end, hits = np.zeros(3), 0
    for p, q in zip(starts.astype(np.float64) + 0.5, ends.astype(np.float64) + 0.5,
                    strict=True):
        d = q - p
        length = float(np.abs(d).max())
        if length == 0:
            continue
        hits += bool(tree.castRay(p, d, end, True, float(np.linalg.norm(d))))
    return hits


def float_first_hit(vol: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """The float Amanatides-Woo baseline in C (``_volume.float_first_hit``): each ray's
    first hit's index on its walk, as a user would write it (not exact)."""
    out = np.empty(len(starts), np.int64)
    _float_kernel().float_first_hit(np.ascontiguousarray(starts, np.int64),
                                    np.ascontiguousarray(ends, np.int64), len(starts),
                                    np.ascontiguousarray(vol, np.uint8), out)
    return out


def _float_kernel() -> Any:
    from voxline.fast import volume as fast_volume

    if fast_volume._KERNEL is None:
        raise ImportError("voxline.fast._volume is not built")
    return fast_volume._KERNEL


def _spec_mismatches(vol: np.ndarray, starts: np.ndarray, ends: np.ndarray,
                     index: np.ndarray | None, sums: np.ndarray | None,
                     family: str = "line") -> int:
    bad = 0
    corners = "zyx" if family == "walk" else "symmetric"
    for j, (p, q) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        if index is not None:
            bad += int(spec_volume.first_hit(vol, p, q, family=family,
                                             corners=corners)[0] != index[j])
        if sums is not None:
            total = 0.0  # the kernel's stated order: float64, along the ray
            for x in spec_volume.values_along(vol, p, q):
                total += x
            bad += int(total != sums[j])
    return bad


def _timed(fn: Callable[[], Any], cpu: list[float]) -> tuple[float, Any]:
    """Wall seconds of ``fn()``, its result; this process's CPU seconds appended to ``cpu``
    (on a shared machine the CPU time of a 1-thread candidate is the steadier measure)."""
    start, start_cpu = time.perf_counter(), time.process_time()
    result = fn()
    cpu.append(time.process_time() - start_cpu)
    return time.perf_counter() - start, result


def hit_table(args: argparse.Namespace, note: Callable[[str], None]) -> dict[str, Any]:
    """Table 1's raw rounds, per occupancy: seconds per candidate, and the checks."""
    starts, ends = random_rays(args.rays, args.grid, args.seed)
    k = min(args.sample, args.rays)
    result: dict[str, Any] = {"rays": args.rays, "grid": args.grid, "cores": cores(),
                              "occupancies": {}}
    many = cores()
    for fraction in OCCUPANCIES:
        vol = occupancy_volume(args.grid, fraction, args.seed)
        candidates: dict[str, tuple[int, Callable[[], Any]]] = {
            "first_hit, 1 thread": (args.rays, lambda v=vol: voxline.first_hit(
                v, starts, ends, threads=1)[0]),
            f"first_hit, {many} threads": (args.rays, lambda v=vol: voxline.first_hit(
                v, starts, ends, threads=many)[0]),
            "lines + indexing + argmax": (args.rays, lambda v=vol: numpy_first_hit(
                v, starts, ends)),
            WALK: (args.rays, lambda v=vol: voxline.first_hit(
                v, starts, ends, family="walk", corners="zyx", threads=1)[0]),
        }
        try:
            _float_kernel()
            candidates[FLOAT_AW] = (args.rays, lambda v=vol: float_first_hit(v, starts, ends))
        except ImportError:
            note("voxline.fast._volume is not built: no float Amanatides-Woo row")
        try:
            tree = octomap_tree(vol)
            candidates[f"octomap castRay ({k} rays)"] = (
                k, lambda t=tree: octomap_first_hit(t, starts[:k], ends[:k]))
        except ImportError:
            note("pyoctomap is not installed: no castRay row (pip install pyoctomap)")
        seconds: dict[str, list[float]] = {name: [] for name in candidates}
        cpu: dict[str, list[float]] = {name: [] for name in candidates}
        disagree = float_wrong = 0
        for r in range(args.repeat):
            for name, (_, fn) in candidates.items():
                note(f"volume {fraction:.0%} round {r + 1}/{args.repeat}: {name}")
                elapsed, got = _timed(fn, cpu[name])
                seconds[name].append(elapsed)
                if name == "first_hit, 1 thread":
                    reference = got
                elif name == WALK:
                    walk_reference = got
                elif name == FLOAT_AW:
                    float_wrong += int((got != walk_reference).sum())
                elif not name.startswith("octomap"):
                    disagree += int((got != reference).sum())
        c = min(args.check, args.rays)
        result["occupancies"][f"{fraction:.0%}"] = {
            "seconds": seconds, "cpu_seconds": cpu,
            "rays_per_candidate": {n: v[0] for n, v in candidates.items()},
            "disagreeing_rays": disagree, "spec_checked": c,
            "spec_mismatches": _spec_mismatches(vol, starts[:c], ends[:c], reference[:c], None),
            "walk_spec_mismatches": _spec_mismatches(vol, starts[:c], ends[:c],
                                                     walk_reference[:c], None, "walk"),
            "float_rays_wrong": float_wrong,
            "hits": int((reference >= 0).sum())}
    return result


def project_table(args: argparse.Namespace, note: Callable[[str], None]) -> dict[str, Any]:
    """Table 2's raw rounds: the projector, the NumPy path on the first views, the floors."""
    vol = phantom(args.grid)
    starts, ends = parallel_beam(args.grid, args.angles)
    per_view = args.grid * args.grid
    few = slice(0, per_view * min(args.numpy_angles, args.angles))
    many = cores()
    walked = _walked(vol, starts, ends)
    walked_few = _walked(vol, starts[few], ends[few])
    candidates: dict[str, tuple[int, Callable[[], Any]]] = {
        "project, 1 thread": (walked, lambda: voxline.project(vol, starts, ends, threads=1)),
        f"project, {many} threads": (walked, lambda: voxline.project(vol, starts, ends,
                                                                     threads=many)),
        f"lines + indexing + np.add.reduceat ({min(args.numpy_angles, args.angles)} views)": (
            walked_few, lambda: numpy_project(vol, starts[few], ends[few])),
        "floor: contiguous read (np.sum)": (vol.size, lambda: vol.sum(dtype=np.float32)),
        "floor: contiguous write (fill)": (vol.size, lambda: vol.copy().fill(0.0)),
    }
    seconds: dict[str, list[float]] = {name: [] for name in candidates}
    cpu: dict[str, list[float]] = {name: [] for name in candidates}
    disagree = 0
    for r in range(args.repeat):
        for name, (_, fn) in candidates.items():
            note(f"project round {r + 1}/{args.repeat}: {name}")
            elapsed, got = _timed(fn, cpu[name])
            seconds[name].append(elapsed)
            if name == "project, 1 thread":
                reference = got
            elif name.startswith("project"):
                disagree += int((got != reference).sum())
            elif name.startswith("lines"):  # float64 sums of float32 values: tiny rounding
                disagree += int((~np.isclose(got, reference[few], rtol=1e-12, atol=0)).sum())
    c = min(args.check, len(starts))
    pick = np.linspace(0, len(starts) - 1, c).astype(np.int64)
    return {"grid": args.grid, "angles": args.angles, "rays": len(starts),
            "voxel_steps": walked, "seconds": seconds, "cpu_seconds": cpu,
            "steps_per_candidate": {n: v[0] for n, v in candidates.items()},
            "disagreeing_rays": disagree, "spec_checked": c,
            "spec_mismatches": _spec_mismatches(vol, starts[pick], ends[pick], None,
                                                reference[pick])}


def _walked(vol: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> int:
    """The voxel-steps a projection of these rays makes (the kernel's own count)."""
    from voxline.fast import volume as fast_volume

    return int(fast_volume.sums(vol, starts, ends, "symmetric", "line", True, None,
                                fast_volume._KERNEL)[1])


def _rate_rows(seconds: dict[str, list[float]], cpu: dict[str, list[float]],
               per: dict[str, int], unit: str) -> list[str]:
    rows = [f"{'candidate':<52} {unit + ' (median)':>22} {'low':>14} {'high':>14} "
            f"{'by CPU time':>14}"]
    for name, s in seconds.items():
        rows.append(f"{name:<52} {per[name] / float(np.median(s)):>22,.0f} "
                    f"{per[name] / max(s):>14,.0f} {per[name] / min(s):>14,.0f} "
                    f"{per[name] / max(float(np.median(cpu[name])), 1e-9):>14,.0f}")
    return rows


def rates(seconds: dict[str, list[float]], per: dict[str, int]) -> dict[str, float]:
    return {name: per[name] / float(np.median(s)) for name, s in seconds.items()}


def format_hits(result: dict[str, Any]) -> str:
    lines, many = [], result["cores"]
    for occ, table in result["occupancies"].items():
        rate = rates(table["seconds"], table["rays_per_candidate"])
        lines.append(f"first_hit, {result['rays']} random rays in a {result['grid']}^3 uint8 "
                     f"volume, {occ} occupied ({table['hits']} rays hit)")
        lines += _rate_rows(table["seconds"], table["cpu_seconds"], table["rays_per_candidate"],
                            "rays/s")
        by_cpu = rates(table["cpu_seconds"], table["rays_per_candidate"])
        cpu_ratio = by_cpu["first_hit, 1 thread"] / by_cpu["lines + indexing + argmax"]
        base = rate["lines + indexing + argmax"]
        one, all_ = rate["first_hit, 1 thread"], rate[f"first_hit, {many} threads"]
        target = " (target >= 20x)" if occ == "10%" else ""
        lines.append(f"first_hit / NumPy path: 1 thread {one / base:.1f}x, {many} threads "
                     f"{all_ / base:.1f}x{target}; 1 -> {many} threads {all_ / one:.2f}x; "
                     f"by CPU time, 1 thread: {cpu_ratio:.1f}x")
        lines.append(f"exact: {table['disagreeing_rays']} rays disagree with the NumPy path "
                     f"(all rounds), {table['spec_mismatches']} of {table['spec_checked']} "
                     "with spec.volume")
        if WALK in rate:
            walk = rate[WALK]
            lines.append(f"the walk: exact first_hit {walk / base:.1f}x the NumPy path (of "
                         f"the line); {table['walk_spec_mismatches']} of "
                         f"{table['spec_checked']} differ from spec.volume")
        if FLOAT_AW in rate:
            lines.append(f"float Amanatides-Woo / exact walk: {rate[FLOAT_AW] / walk:.2f}x the "
                         f"rays/s; its first hit is wrong on {table['float_rays_wrong']} rays "
                         f"(all rounds, of {result['rays']} x rounds)")
        lines.append("")
    return "\n".join(lines)


def format_project(result: dict[str, Any]) -> str:
    many = (next(n for n in result["seconds"] if n.startswith("project, ") and
                 not n.endswith("1 thread")))
    rate = rates(result["seconds"], result["steps_per_candidate"])
    numpy_name = next(n for n in result["seconds"] if n.startswith("lines"))
    lines = [f"project, a {result['grid']}^3 float32 phantom, {result['angles']} views of "
             f"{result['grid']}x{result['grid']} parallel rays ({result['rays']} rays, "
             f"{result['voxel_steps']} voxel-steps)"]
    lines += _rate_rows(result["seconds"], result["cpu_seconds"], result["steps_per_candidate"],
                        "steps/s")
    one, all_ = rate["project, 1 thread"], rate[many]
    by_cpu = rates(result["cpu_seconds"], result["steps_per_candidate"])
    lines.append(f"project / NumPy path (per voxel-step): 1 thread {one / rate[numpy_name]:.1f}x, "
                 f"{many.split(', ')[1]} {all_ / rate[numpy_name]:.1f}x (target >= 10x); "
                 f"1 -> {many.split(', ')[1]} {all_ / one:.2f}x (target >= 1.7x); by CPU time, "
                 f"1 thread: {by_cpu['project, 1 thread'] / by_cpu[numpy_name]:.1f}x")
    lines.append(f"exact: {result['disagreeing_rays']} rays disagree (threads bit for bit; "
                 f"NumPy path within 1e-12), {result['spec_mismatches']} of "
                 f"{result['spec_checked']} with spec.volume in the float64 ray order")
    return "\n".join(lines)


def command(args: argparse.Namespace) -> int:
    """``voxline bench --volume``: both tables, then ``--json`` if asked."""
    from voxline.bench.timing import Progress

    progress = Progress(enabled=not args.quiet)
    info = machine()
    print(f"Machine: {describe(info)}", end="\n\n")
    hits = hit_table(args, progress.note)
    print(format_hits(hits))
    proj = project_table(args, progress.note)
    print(format_project(proj))
    info["load_average_at_end"] = list(os.getloadavg()) if hasattr(os, "getloadavg") else None
    print(f"load average at start {info['load_average_at_start']}, "
          f"at end {info['load_average_at_end']}")
    if args.json is not None:
        import json

        from voxline.files import write_atomic

        write_atomic(args.json, json.dumps({"machine": info, "first_hit": hits,
                                            "project": proj}, indent=1) + "\n")
        print(f"wrote {args.json}")
    bad = sum(t["disagreeing_rays"] + t["spec_mismatches"]
              for t in hits["occupancies"].values())
    bad += proj["disagreeing_rays"] + proj["spec_mismatches"]
    return 0 if bad == 0 else 1
