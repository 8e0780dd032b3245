"""``voxline bench --endpoints float64``: the exact real-endpoint kernel against float code.

One run, the same machine, two workloads of ``--lines`` random 3-D rays (seeded):
``uniform`` (both endpoints uniform in ``[0.5, --grid)``, the usual float rays) and
``grid`` (endpoints on multiples of 1/8: voxel faces, centres and ties, where float
arithmetic has to round exact halves). Every ray is in the C kernel's domain.

Candidates, each writing the whole batch into a preallocated ``(3, total)`` int64 array
(interleaved rounds; the median, min and max; ns per voxel of each one's own output):

- ``exact line (C)``: ``fast/_real.c``'s line, ``ties="ceil"`` (the tie rule of
  ``floor(x + 0.5)``, which the float baseline uses);
- ``float DDA line (C)``: the same definition written in doubles as a user would
  (``_real.float_lines`` kind 0: end voxels ``floor(x + 0.5)``, minor coordinates
  stepped by ``d_k / |d_a|`` per plane);
- ``exact walk (C)`` (``corners="zyx"``) and ``float Amanatides-Woo (C)`` (kind 1:
  ``<`` comparisons, whose ties follow ``zyx``);
- ``skimage.draw.line_nd`` on the float endpoints, one Python call per ray (timed on
  the first ``--sample`` rays), when scikit-image is installed;
- ``voxline.lines(starts, ends)`` end to end (reading the floats, the domain check, the
  allocation), for the line.

Correctness, untimed: the exact kernel's rays are compared with ``voxline.spec.real``
on a seeded sample (``--sample`` rays; they must all agree), and every ray of every
baseline with the exact kernel of the same policy: the number of rays it draws
differently (a wrong voxel, a missing or an extra one). ``line_nd`` is compared with
``spec.real.line(ties="even")`` (it rounds with ``np.round``, half to even); it draws
``ceil(max |d_k|) + 1`` points along a linspace, a different definition, so its count
says how often a user of it gets a voxel set other than the exact line's.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from voxline.bench.machine import describe, machine
from voxline.bench.timing import Progress, interleaved

WORKLOADS = ("uniform", "grid")


def workload(kind: str, rays: int, grid: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``rays`` seeded 3-D rays of the workload ``kind`` in a grid of ``grid`` voxels a side."""
    rng = np.random.default_rng(seed)
    if kind == "uniform":
        return rng.uniform(0.5, grid, (rays, 3)), rng.uniform(0.5, grid, (rays, 3))
    eighths = grid * 8
    return (rng.integers(4, eighths, (rays, 3)) / 8.0, rng.integers(4, eighths, (rays, 3)) / 8.0)


class Batch:
    """One family's exact and float outputs of a workload, with their runners."""

    def __init__(self, kernel: Any, family: int, policy: int, starts: np.ndarray,
                 ends: np.ndarray) -> None:
        from voxline.fast import batch, real

        self.kernel, self.family, self.policy = kernel, family, policy
        self.starts, self.ends = starts, ends
        m = len(starts)
        self.P, self.Q, self.F, inside = real.domain(starts, ends)
        if not inside.all():
            raise RuntimeError("a benchmark ray is outside the kernel's domain")
        exact_lengths = np.empty(m, dtype=np.int64)
        kernel.lengths(family, self.P, self.Q, self.F, m, 3, policy, exact_lengths)
        float_lengths = np.empty(m, dtype=np.int64)
        kernel.float_lines(family, starts, ends, m, 3, None, float_lengths)
        self.exact_offsets = batch.offsets_of(exact_lengths)
        self.float_offsets = batch.offsets_of(float_lengths)
        self.exact = np.empty((3, int(self.exact_offsets[-1])), dtype=np.int64)
        self.floats = np.empty((3, int(self.float_offsets[-1])), dtype=np.int64)

    def run_exact(self) -> None:
        self.kernel.fill(self.family, self.P, self.Q, self.F, len(self.P), 3, self.policy,
                         self.exact_offsets, self.exact)

    def run_float(self) -> None:
        self.kernel.float_lines(self.family, self.starts, self.ends, len(self.starts), 3,
                                self.float_offsets, self.floats)

    def ray(self, j: int, which: str) -> np.ndarray:
        offsets, block = ((self.exact_offsets, self.exact) if which == "exact"
                          else (self.float_offsets, self.floats))
        return block[:, offsets[j]:offsets[j + 1]]

    def wrong(self) -> np.ndarray:
        """Per ray, whether the float baseline draws it differently from the exact kernel."""
        same_length = np.diff(self.exact_offsets) == np.diff(self.float_offsets)
        return np.array([not (same_length[j] and np.array_equal(self.ray(j, "exact"),
                                                                self.ray(j, "float")))
                         for j in range(len(self.starts))], dtype=bool)


def on_a_face(starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Per ray, whether an endpoint coordinate lies on a voxel face (``x + 1/2`` an
    integer): there ``floor(x + 0.5)`` and the end-voxel rule may choose differently."""
    both = np.concatenate([starts, ends], axis=1) + 0.5  # exact for these magnitudes
    return (both == np.floor(both)).any(axis=1)


def _spec_agrees(b: Batch, sample: np.ndarray, family: str, policy: str) -> bool:
    from voxline.spec import real as spec_real
    from voxline.spec import real_walk

    for j in sample.tolist():
        p, q = b.starts[j].tolist(), b.ends[j].tolist()
        want = (spec_real.line(p, q, ties=policy) if family == "line"
                else real_walk.walk(p, q, corners=policy))
        if [tuple(v) for v in b.ray(j, "exact").T.tolist()] != want:
            return False
    return True


def _skimage() -> Any:
    try:
        from skimage.draw import line_nd
    except ImportError:
        return None
    return line_nd


def _line_nd_wrong(line_nd: Any, starts: np.ndarray, ends: np.ndarray,
                   exact_even: Batch) -> int:
    wrong = 0
    for j in range(len(starts)):
        got = np.array(line_nd(starts[j], ends[j], endpoint=True), dtype=np.int64)
        want = exact_even.ray(j, "exact")
        wrong += not (got.shape == want.shape and np.array_equal(got, want))
    return wrong


def run_workload(kind: str, args: argparse.Namespace, progress: Progress) -> dict[str, Any]:
    """Timings and wrong counts for one workload."""
    import voxline
    from voxline.fast import _real
    from voxline.spec import CORNERS, TIES

    starts, ends = workload(kind, args.random_lines, args.grid, args.seed)
    line = Batch(_real, 0, TIES.index("ceil"), starts, ends)
    walk = Batch(_real, 1, CORNERS.index("zyx"), starts, ends)
    candidates: dict[str, Callable[[], Any]] = {
        "exact line (C)": line.run_exact, "float DDA line (C)": line.run_float,
        "exact walk (C)": walk.run_exact, "float Amanatides-Woo (C)": walk.run_float,
        "voxline.lines (end to end)": lambda: len(voxline.lines(starts, ends, ties="ceil")[1]),
    }
    voxels = {"exact line (C)": line.exact.shape[1], "float DDA line (C)": line.floats.shape[1],
              "exact walk (C)": walk.exact.shape[1],
              "float Amanatides-Woo (C)": walk.floats.shape[1],
              "voxline.lines (end to end)": line.exact.shape[1]}
    for run in candidates.values():  # warm up
        run()
    rounds = interleaved(candidates, args.repeat, progress, f"--endpoints float64 ({kind})",
                         min_seconds=args.min_seconds)
    result: dict[str, Any] = {"workload": kind, "rays": len(starts), "voxels": voxels,
                              "seconds": {k: list(v) for k, v in rounds.seconds.items()}}
    sample = np.random.default_rng(args.seed + 1).choice(len(starts), size=min(
        args.sample, len(starts)), replace=False)
    result["exact_agrees_with_spec_on_sample"] = (
        _spec_agrees(line, sample, "line", "ceil") and _spec_agrees(walk, sample, "walk", "zyx"))
    result["sample"] = len(sample)
    faces = on_a_face(starts, ends)
    result["rays_with_an_endpoint_on_a_face"] = int(faces.sum())
    result["wrong"], result["wrong_off_faces"] = {}, {}
    for name, b in (("float DDA line (C)", line), ("float Amanatides-Woo (C)", walk)):
        wrong = b.wrong()
        result["wrong"][name] = int(wrong.sum())
        result["wrong_off_faces"][name] = int((wrong & ~faces).sum())
    line_nd = _skimage()
    if line_nd is None:
        result["skimage"] = "scikit-image is not installed: line_nd skipped"
        return result
    even = Batch(_real, 0, TIES.index("even"), starts, ends)
    even.run_exact()
    first = min(args.sample, len(starts))
    began = time.perf_counter()
    drawn = sum(len(line_nd(starts[j], ends[j], endpoint=True)[0]) for j in range(first))
    result["line_nd"] = {"seconds": time.perf_counter() - began, "rays": first, "voxels": drawn}
    result["wrong"]["skimage.draw.line_nd"] = _line_nd_wrong(line_nd, starts, ends, even)
    return result


def _table(result: dict[str, Any]) -> str:
    rows = [f"workload {result['workload']}: {result['rays']} rays, ns per voxel of each "
            f"one's own output (median [min, max]), ratio to the float baseline of its family"]
    seconds, voxels = result["seconds"], result["voxels"]

    def ns(name: str) -> float:
        return float(np.median(seconds[name])) / voxels[name] * 1e9

    baseline = {"exact line (C)": "float DDA line (C)", "voxline.lines (end to end)":
                "float DDA line (C)", "exact walk (C)": "float Amanatides-Woo (C)"}
    for name in seconds:
        low, high = (min(seconds[name]) / voxels[name] * 1e9,
                     max(seconds[name]) / voxels[name] * 1e9)
        ratio = f"  {ns(name) / ns(baseline[name]):.2f}x" if name in baseline else ""
        wrong = result["wrong"].get(name)
        wrong_text = (f"  wrong rays: {wrong} ({result['wrong_off_faces'][name]} of them "
                      f"with no endpoint on a face)" if wrong is not None else "")
        rows.append(f"  {name:30s} {ns(name):7.2f} [{low:.2f}, {high:.2f}]{ratio}{wrong_text}")
    if "line_nd" in result:
        nd = result["line_nd"]
        rows.append(f"  {'skimage.draw.line_nd (Python)':30s} "
                    f"{nd['seconds'] / nd['voxels'] * 1e9:7.2f} ({nd['rays']} rays)  "
                    f"{nd['seconds'] / nd['voxels'] / (ns('float DDA line (C)') * 1e-9):.0f}x"
                    f"  wrong rays: {result['wrong']['skimage.draw.line_nd']}")
    else:
        rows.append(f"  {result['skimage']}")
    rows.append(f"  rays with an endpoint coordinate on a face: "
                f"{result['rays_with_an_endpoint_on_a_face']}")
    rows.append(f"  exact kernel == spec.real on {result['sample']} sampled rays: "
                f"{result['exact_agrees_with_spec_on_sample']}")
    return "\n".join(rows)


def command(args: argparse.Namespace) -> int:
    """Run both workloads, print the tables (and write ``--json``); exit 1 if the exact
    kernel disagreed with the spec on its sample."""
    import json

    progress = Progress(enabled=not args.quiet)
    info = machine()
    print(f"machine: {describe(info)}")
    results = [run_workload(kind, args, progress) for kind in WORKLOADS]
    for result in results:
        print(_table(result))
    if args.json is not None:
        args.json.write_text(json.dumps({"bench": "endpoints float64", "machine": info,
                                         "results": results}, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0 if all(r["exact_agrees_with_spec_on_sample"] for r in results) else 1
