"""The native table: the four C kernels over a whole workload, the loop over lines in C.

For each workload every kernel of ``voxline.fast._native`` (``kaufman``,
``spans``, ``spans2``, ``floor``) computes every line, one Python call per
chunk of endpoints (one call in all unless the workload exceeds the chunk
size), with the GIL released. Rounds are interleaved (see
:mod:`voxline.bench.timing`). Each call returns the kernel's checksum of every
voxel it wrote; the three line kernels must return the same checksum (the same
position-weighted formula over the same voxels), so a kernel that skips work
cannot win unnoticed. ``floor`` writes ``n + 1`` voxels per line with no line
logic, so its checksum differs by design: it is the cost of the output alone.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

from voxline.bench.timing import Progress, Rounds, Summary, interleaved
from voxline.bench.workloads import (
    pyramid_chunks,
    pyramid_lines,
    pyramid_voxels,
    random_lines,
    total_voxels,
)

#: The kernels in table order, and the ones that compute the line.
KERNELS = ("kaufman", "spans", "spans2", "floor")
LINE_KERNELS = ("kaufman", "spans", "spans2")

MASK64 = (1 << 64) - 1


class NativeUnavailable(RuntimeError):
    """The C extension ``voxline.fast._native`` is not built here."""


def load_native() -> ModuleType:
    """``voxline.fast._native``, or :class:`NativeUnavailable` saying how to build it."""
    try:
        from voxline.fast import _native
    except ImportError as exc:
        raise NativeUnavailable(
            "the C kernels (voxline.fast._native) are not built: install with a C "
            "compiler (`make test` or `.venv/bin/pip install -e .`), "
            f"then rerun ({exc})"
        ) from None
    missing = [k for k in KERNELS if k not in getattr(_native, "KERNELS", ())]
    if missing:
        raise NativeUnavailable(f"voxline.fast._native lacks the kernels {missing}")
    return _native


@dataclass(frozen=True)
class Workload:
    """A named list of lines, held as chunks of (starts, ends) int64 arrays."""

    name: str
    x: int | None
    lines: int
    voxels: int
    parts: tuple[tuple[np.ndarray, np.ndarray], ...]
    #: how the lines were made, for the JSON record
    recipe: dict[str, Any]


def pyramid_workload(x: int, chunk_lines: int) -> Workload:
    """The paper's pyramid for ``x`` (see :mod:`voxline.bench.workloads`), in chunks."""
    chunks = tuple(pyramid_chunks(x, chunk_lines))
    parts = tuple((c.starts, c.ends) for c in chunks)
    lines, voxels = pyramid_lines(x), pyramid_voxels(x)
    assert sum(len(e) for _, e in parts) == lines
    assert sum(c.voxels for c in chunks) == voxels
    recipe = {"kind": "pyramid", "x": x, "rule": "0 <= a <= x, 0 <= b, c <= floor(a/2)"}
    return Workload(f"pyramid x={x}", x, lines, voxels, parts, recipe)


def checksum_runner(native: ModuleType, kernel: str, work: Workload,
                    ties: str) -> Callable[[], int]:
    """A call computing every line of ``work`` with ``kernel``; returns the folded checksum.

    Chunk checksums are combined as ``h = (h * 1000003 + c) mod 2**64``, the
    same way for every kernel.
    """
    def run() -> int:
        h = 0
        for starts, ends in work.parts:
            h = (h * 1000003 + int(native.workload(kernel, starts, ends, ties))) & MASK64
        return h
    return run


def warm_up(native: ModuleType, work: Workload, ties: str) -> None:
    """One untimed call per kernel on the first few thousand lines (code and pages hot)."""
    starts, ends = work.parts[0]
    for kernel in KERNELS:
        native.workload(kernel, starts[:4096], ends[:4096], ties)


@dataclass
class NativeResult:
    """The rounds of one workload and what the table derives from them."""

    work: Workload
    ties: str
    rounds: Rounds

    def summaries(self) -> dict[str, Summary]:
        return self.rounds.summaries()

    def checksums(self) -> dict[str, int]:
        return dict(self.rounds.results)

    def checksums_agree(self) -> bool:
        """The three line kernels returned one checksum, the same in every round."""
        sums = {self.rounds.results.get(k) for k in LINE_KERNELS}
        stable = not (self.rounds.unstable & set(LINE_KERNELS))
        return len(sums) == 1 and None not in sums and stable

    def rows(self) -> dict[str, dict[str, float]]:
        """Per kernel: median/min/max seconds, ns per voxel, x faster than kaufman, x floor.

        ``logic_ns_per_voxel`` is the kernel's ns/voxel minus floor's: what the
        line logic costs beyond writing and checksumming the voxels (noisy: a
        difference of two medians; it can come out slightly negative).
        """
        s = self.summaries()
        rows = {}
        for kernel, summary in s.items():
            row = {"median": summary.median, "min": summary.low, "max": summary.high,
                   "ns_per_voxel": summary.median * 1e9 / max(self.work.voxels, 1)}
            if "kaufman" in s:
                row["speedup_vs_kaufman"] = s["kaufman"].median / summary.median
            if "floor" in s:
                row["cost_vs_floor"] = summary.median / s["floor"].median
                floor_ns = s["floor"].median * 1e9 / max(self.work.voxels, 1)
                row["logic_ns_per_voxel"] = row["ns_per_voxel"] - floor_ns
            rows[kernel] = row
        return rows


def run_native(native: ModuleType, work: Workload, ties: str, repeat: int,
               progress: Progress, result: NativeResult | None = None,
               min_seconds: float = 0.0) -> NativeResult:
    """Time every kernel on ``work``: ``repeat`` interleaved rounds, more while under
    ``min_seconds`` (see :func:`voxline.bench.timing.interleaved`).

    ``result``, if given, is filled in place (what finished survives a Ctrl-C).
    """
    out = result if result is not None else NativeResult(work, ties, Rounds(KERNELS))
    progress.note(f"{work.name}: {work.lines} lines, {work.voxels} voxels, warming up")
    warm_up(native, work, ties)
    candidates = {k: checksum_runner(native, k, work, ties) for k in KERNELS}
    interleaved(candidates, repeat, progress, work.name, out.rounds, min_seconds)
    return out


def random_workload(count: int, max_len: int, seed: int) -> Workload:
    """``count`` seeded lines in all directions, lengths up to ``max_len``, one chunk."""
    starts, ends = random_lines(count, max_len, seed)
    recipe = {"kind": "random", "count": count, "max_len": max_len, "seed": seed,
              "rule": "n uniform in 1..max_len; driving axis and sign uniform; "
                      "other components uniform in [-n, n]; start uniform in [-1e6, 1e6]^3"}
    return Workload(f"random lines len<={max_len}", None, count, total_voxels(starts, ends),
                    ((starts, ends),), recipe)
