"""The native table: the C kernels over a whole workload, the loop over lines in C.

Timing the paper's way (issue 11): each kernel writes every line into one
reused buffer with a compiler barrier after each line and nothing else in the
timed loop (``workload(..., checksum=False)``), one Python call per chunk of
endpoints, with the GIL released. Rounds are interleaved (see
:mod:`voxline.bench.timing`). Correctness is checked in rounds that are not
timed: before the timing, every kernel computes the whole workload once more
with the position-weighted checksum of every voxel (the line kernels must all
return the same one), and a sample of lines is compared with
``voxline.spec.line`` kernel by kernel. ``floor`` writes ``n + 1`` voxels per
line with the same stores and no line logic: the cost of the output alone.
With ``checksummed``, the old method (the checksum inside the timed loop) is
timed too, in its own interleaved rounds, so both stay visible.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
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

#: The kernels in table order, and the ones that compute the line: the paper's (kaufman,
#: spans, spans2), voxline's own multi-lane DDA (``lanes``), and ``auto``, the per-line
#: choice voxline.line and voxline.lines use.
KERNELS = ("kaufman", "spans", "spans2", "lanes", "floor", "auto")
LINE_KERNELS = ("kaufman", "spans", "spans2", "lanes", "auto")
#: The kernels that are not the paper's (the tables mark them).
OWN_KERNELS = ("lanes", "auto")
#: The lines of each workload compared with voxline.spec, kernel by kernel (untimed).
SPEC_SAMPLE = 60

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


def timed_runner(native: ModuleType, kernel: str, work: Workload,
                 ties: str) -> Callable[[], int]:
    """A call computing every line of ``work`` with ``kernel`` the paper's way (reused
    buffer, a compiler barrier per line); returns the number of voxels written."""
    def run() -> int:
        return sum(int(native.workload(kernel, starts, ends, ties, checksum=False))
                   for starts, ends in work.parts)
    return run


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
        native.workload(kernel, starts[:4096], ends[:4096], ties, checksum=False)


def spec_mismatches(native: ModuleType, work: Workload, ties: str,
                    count: int = SPEC_SAMPLE) -> dict[str, int]:
    """Per line kernel, how many of ``count`` evenly spaced lines of ``work`` differ from
    ``voxline.spec.line`` (0 for an exact kernel); untimed."""
    from voxline import spec

    starts = np.concatenate([p[0] for p in work.parts])
    ends = np.concatenate([p[1] for p in work.parts])
    picks = np.unique(np.linspace(0, len(starts) - 1, num=min(count, len(starts))).astype(int))
    wrong = dict.fromkeys(LINE_KERNELS, 0)
    for j in picks.tolist():
        p, q = tuple(starts[j].tolist()), tuple(ends[j].tolist())
        want = spec.line(p, q, ties=ties)
        for kernel in LINE_KERNELS:
            out = np.empty((len(p), len(want)), dtype=np.int32)
            native.fill(kernel, p, q, ties, out)
            wrong[kernel] += [tuple(v) for v in out.T.tolist()] != want
    return wrong


@dataclass
class NativeResult:
    """The rounds of one workload and what the table derives from them."""

    work: Workload
    ties: str
    rounds: Rounds
    #: the instruction set the kernels ran on (``_native.isa()``)
    isa: str = "baseline"
    #: untimed verification: each kernel's checksum over the whole workload
    verified: dict[str, int] = field(default_factory=dict)
    #: untimed verification: sample lines differing from voxline.spec, per line kernel
    spec_wrong: dict[str, int] = field(default_factory=dict)
    #: the old method, checksum in the timed loop (only with ``checksummed``)
    summed: Rounds | None = None

    def summaries(self) -> dict[str, Summary]:
        return self.rounds.summaries()

    def checksums(self) -> dict[str, int]:
        return dict(self.verified)

    def checksums_agree(self) -> bool:
        """The line kernels returned one checksum in verification, no sample line differs
        from spec, and every timed round wrote the same number of voxels."""
        sums = {self.verified.get(k) for k in LINE_KERNELS}
        counts = {self.rounds.results.get(k) for k in self.rounds.results}
        exact = all(v == 0 for v in self.spec_wrong.values()) and bool(self.spec_wrong)
        stable = not self.rounds.unstable
        return len(sums) == 1 and None not in sums and len(counts) <= 1 and exact and stable

    def rows(self) -> dict[str, dict[str, float]]:
        """Per kernel: median/min/max seconds, ns per voxel, x faster than kaufman, x floor.

        ``logic_ns_per_voxel`` is the kernel's ns/voxel minus floor's: what the
        line logic costs beyond writing the voxels (noisy: a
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
            if self.summed is not None:
                summed = self.summed.summaries()
                if kernel in summed:
                    row["checksummed_ns_per_voxel"] = (summed[kernel].median * 1e9
                                                       / max(self.work.voxels, 1))
                    if "kaufman" in summed:
                        row["checksummed_speedup_vs_kaufman"] = (summed["kaufman"].median
                                                                 / summed[kernel].median)
            rows[kernel] = row
        return rows


def run_native(native: ModuleType, work: Workload, ties: str, repeat: int,
               progress: Progress, result: NativeResult | None = None,
               min_seconds: float = 0.0, checksummed: bool = False) -> NativeResult:
    """Verify every kernel on ``work`` (untimed), then time them: ``repeat`` interleaved
    rounds, more while under ``min_seconds`` (see :func:`voxline.bench.timing.interleaved`).

    ``result``, if given, is filled in place (what finished survives a Ctrl-C).
    """
    out = result if result is not None else NativeResult(work, ties, Rounds(KERNELS))
    out.isa = str(native.isa()) if hasattr(native, "isa") else "baseline"
    progress.note(f"{work.name}: {work.lines} lines, {work.voxels} voxels, verifying")
    warm_up(native, work, ties)
    out.verified = {k: checksum_runner(native, k, work, ties)() for k in KERNELS}
    out.spec_wrong = spec_mismatches(native, work, ties)
    candidates = {k: timed_runner(native, k, work, ties) for k in KERNELS}
    interleaved(candidates, repeat, progress, work.name, out.rounds, min_seconds)
    if checksummed:
        out.summed = Rounds(KERNELS)
        summed = {k: checksum_runner(native, k, work, ties) for k in KERNELS}
        interleaved(summed, repeat, progress, f"{work.name} (checksummed)", out.summed,
                    min_seconds)
    return out


def random_workload(count: int, max_len: int, seed: int) -> Workload:
    """``count`` seeded lines in all directions, lengths up to ``max_len``, one chunk."""
    starts, ends = random_lines(count, max_len, seed)
    recipe = {"kind": "random", "count": count, "max_len": max_len, "seed": seed,
              "rule": "n uniform in 1..max_len; driving axis and sign uniform; "
                      "other components uniform in [-n, n]; start uniform in [-1e6, 1e6]^3"}
    return Workload(f"random lines len<={max_len}", None, count, total_voxels(starts, ends),
                    ((starts, ends),), recipe)
