"""One benchmark run: settings in, every table's raw rounds out (partial if interrupted).

:func:`run` measures, in this order, the native table for each pyramid ``x``,
the native table on the random-lines workload, the callgrind instruction
counts if asked, the Python table (sample,
single 100-voxel line, ``voxline.lines`` batch against native ``spans2``).
It calls ``emit("machine", run)`` first, then after each section
``emit(section_name, run)`` so the command can
print that table at once. On Ctrl-C it stops, records which section was
interrupted and returns what finished; rounds already timed are kept.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any

import numpy as np

from voxline.bench import instructions
from voxline.bench import native as nat
from voxline.bench import python_table as pyt
from voxline.bench.machine import machine
from voxline.bench.timing import Progress, Rounds, interleaved

#: ``voxline.lines`` over a whole workload is measured only up to this many voxels
#: (its output is 12 bytes per voxel).
BATCH_MAX_VOXELS = 200_000_000


@dataclass(frozen=True)
class Settings:
    """What to measure. Defaults are the command's."""

    xs: tuple[int, ...] = (100, 200)
    repeat: int = 5
    #: native tables get extra rounds until they have run this long (seconds)
    min_seconds: float = 2.0
    ties: str = "symmetric"
    seed: int = 2026
    random_lines: int = 100_000
    max_len: int = 100
    sample: int = 200
    chunk_lines: int = 1 << 24
    python: bool = True
    #: pyramid x at which to count instructions with callgrind (None: skip)
    callgrind_x: int | None = None

    def as_dict(self) -> dict[str, Any]:
        return {"x": list(self.xs), "repeat": self.repeat, "min_time": self.min_seconds,
                "ties": self.ties,
                "seed": self.seed, "random_lines": self.random_lines, "len": self.max_len,
                "sample": self.sample, "chunk_lines": self.chunk_lines,
                "python": self.python, "callgrind_x": self.callgrind_x}


@dataclass
class Batch:
    """``voxline.lines`` on a whole pyramid workload, interleaved with native ``spans2``."""

    x: int
    lines: int
    voxels: int
    rounds: Rounds


@dataclass
class BenchRun:
    """Everything one run measured; sections not reached stay empty."""

    settings: Settings
    machine: dict[str, Any]
    native: list[nat.NativeResult] = field(default_factory=list)
    random: nat.NativeResult | None = None
    python: pyt.PythonResult | None = None
    batch: Batch | None = None
    #: callgrind instruction counts (:func:`voxline.bench.instructions.per_kernel`)
    instructions: dict[str, Any] | None = None
    #: the section a Ctrl-C stopped, or None if the run finished
    interrupted: str | None = None
    notes: list[str] = field(default_factory=list)


Emit = Callable[[str, BenchRun], None]


def _native_section(mod: ModuleType, bench: BenchRun, progress: Progress, emit: Emit) -> None:
    s = bench.settings
    for x in s.xs:
        work = nat.pyramid_workload(x, s.chunk_lines)
        result = nat.NativeResult(work, s.ties, Rounds(nat.KERNELS))
        bench.native.append(result)
        nat.run_native(mod, work, s.ties, s.repeat, progress, result, s.min_seconds)
        emit("native", bench)
    work = nat.random_workload(s.random_lines, s.max_len, s.seed)
    bench.random = nat.NativeResult(work, s.ties, Rounds(nat.KERNELS))
    nat.run_native(mod, work, s.ties, s.repeat, progress, bench.random, s.min_seconds)
    emit("random", bench)


def output_only(dim: int, voxels: int) -> Callable[[], int]:
    """Allocate and write a fresh ``(dim, voxels)`` int32 array: what any batch API pays
    to hand back its output (page faults and memory traffic), with no line logic."""
    def run() -> int:
        out = np.empty((dim, voxels), dtype=np.int32)
        out.fill(1)
        return int(out.shape[1])
    return run


def _batch_x(bench: BenchRun) -> int | None:
    xs = bench.settings.xs
    x = 100 if 100 in xs else min(xs)
    fits = nat.pyramid_voxels(x) <= BATCH_MAX_VOXELS
    return x if fits else None


def _batch_section(mod: ModuleType, bench: BenchRun, progress: Progress, emit: Emit) -> None:
    x = _batch_x(bench)
    if x is None:
        bench.notes.append("voxline.lines batch skipped: the smallest x is too large")
        return
    work = nat.pyramid_workload(x, bench.settings.chunk_lines)
    starts = np.concatenate([part[0] for part in work.parts])
    ends = np.concatenate([part[1] for part in work.parts])
    runner = pyt.batch_runner(starts, ends, bench.settings.ties)
    if runner is None:
        return
    names = ("voxline.lines", "native spans2", "output only")
    bench.batch = Batch(x, work.lines, work.voxels, Rounds(names))
    candidates = {"voxline.lines": runner,
                  "native spans2": nat.checksum_runner(mod, "spans2", work, bench.settings.ties),
                  "output only": output_only(3, work.voxels)}
    interleaved(candidates, bench.settings.repeat, progress, f"voxline.lines x={x}",
                bench.batch.rounds, bench.settings.min_seconds)
    emit("batch", bench)


def _python_section(bench: BenchRun, progress: Progress, emit: Emit) -> None:
    s = bench.settings
    x = min(s.xs)
    bench.python = pyt.PythonResult(x=x, count=s.sample, voxels=0, seed=s.seed)
    pyt.run_sample(bench.python, s.ties, s.repeat, progress)
    pyt.run_single(bench.python, s.ties, s.repeat, progress)
    emit("python", bench)


def run(settings: Settings, progress: Progress, emit: Emit) -> BenchRun:
    """Measure everything ``settings`` asks for; see the module docstring."""
    bench = BenchRun(settings, machine())
    emit("machine", bench)
    section = "native"
    try:
        mod: ModuleType | None
        try:
            mod = nat.load_native()
        except nat.NativeUnavailable as exc:
            mod = None
            bench.notes.append(str(exc))
        if mod is not None:
            _native_section(mod, bench, progress, emit)
            if settings.callgrind_x is not None:
                section = "callgrind"
                bench.instructions = instructions.per_kernel(settings.callgrind_x,
                                                             settings.ties, progress)
                emit("callgrind", bench)
        if settings.python:
            section = "python"
            _python_section(bench, progress, emit)
            if mod is not None:
                section = "batch"
                _batch_section(mod, bench, progress, emit)
    except KeyboardInterrupt:
        bench.interrupted = section
    return bench
