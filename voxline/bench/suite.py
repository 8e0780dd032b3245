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

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from voxline.bench import instructions, workloads
from voxline.bench import native as nat
from voxline.bench import python_table as pyt
from voxline.bench.machine import machine
from voxline.bench.timing import Progress, Rounds, interleaved

#: ``voxline.lines`` over a whole workload is measured only up to this many voxels
#: (its output is 12 bytes per voxel).
BATCH_MAX_VOXELS = 200_000_000

#: The ``voxline.lines`` calls of the batch table: into a reused ``out=`` on one
#: thread and on every core, and a fresh array each call on one thread.
BATCH_CALLS = {"out= threads=1": {"reuse": True, "threads": 1},
               "out= threads=all": {"reuse": True, "threads": None},
               "new array threads=1": {"reuse": False, "threads": 1}}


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
    #: also time the old method (checksum of every voxel inside the timed loop)
    checksummed: bool = False
    #: the Rust line_drawing peer (``--peer rust``), built with cargo when available
    peer_rust: bool = False
    #: pyramid x of the Rust comparison (the issue's: 120)
    peer_x: int = 120

    def as_dict(self) -> dict[str, Any]:
        return {"x": list(self.xs), "repeat": self.repeat, "min_time": self.min_seconds,
                "ties": self.ties,
                "seed": self.seed, "random_lines": self.random_lines, "len": self.max_len,
                "sample": self.sample, "chunk_lines": self.chunk_lines,
                "python": self.python, "callgrind_x": self.callgrind_x,
                "checksummed": self.checksummed, "peer_rust": self.peer_rust,
                "peer_x": self.peer_x}


@dataclass
class Batch:
    """``voxline.lines`` on a whole pyramid workload, interleaved with native ``spans2``."""

    x: int
    lines: int
    voxels: int
    rounds: Rounds


@dataclass
class IsaTable:
    """The write floor and the line kernels on every instruction set the CPU runs."""

    x: int
    voxels: int
    rounds: Rounds


@dataclass
class LengthTable:
    """Lines of one length ``n`` each (random directions): the calibration of ``auto``."""

    lengths: tuple[int, ...]
    voxels: dict[int, int]
    rounds: dict[int, Rounds]


@dataclass
class Peer:
    """``voxline.lines`` beside the Rust crate line_drawing's Bresenham3d, pyramid ``x``."""

    x: int
    voxels: int
    rounds: Rounds
    rustc: str | None


@dataclass
class BenchRun:
    """Everything one run measured; sections not reached stay empty."""

    settings: Settings
    machine: dict[str, Any]
    native: list[nat.NativeResult] = field(default_factory=list)
    random: nat.NativeResult | None = None
    python: pyt.PythonResult | None = None
    batch: Batch | None = None
    isa: IsaTable | None = None
    lengths: LengthTable | None = None
    peer: Peer | None = None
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
        nat.run_native(mod, work, s.ties, s.repeat, progress, result, s.min_seconds,
                       s.checksummed)
        emit("native", bench)
    work = nat.random_workload(s.random_lines, s.max_len, s.seed)
    bench.random = nat.NativeResult(work, s.ties, Rounds(nat.KERNELS))
    nat.run_native(mod, work, s.ties, s.repeat, progress, bench.random, s.min_seconds,
                   s.checksummed)
    emit("random", bench)


#: The kernels timed on every instruction set (at the largest pyramid x up to ISA_MAX_X),
#: and the line lengths of the calibration.
ISA_MAX_X = 200
ISA_KERNELS = ("floor", "spans", "spans2", "lanes", "auto")
CALIBRATION_LENGTHS = (2, 4, 6, 8, 12, 16, 24, 32, 64, 128)
CALIBRATION_KERNELS = ("kaufman", "spans", "spans2", "lanes", "auto")


def _on_isa(mod: ModuleType, isa: str, run: Callable[[], int]) -> Callable[[], int]:
    def switched() -> int:
        mod.set_isa(isa)
        return run()
    return switched


def _isa_section(mod: ModuleType, bench: BenchRun, progress: Progress, emit: Emit) -> None:
    """floor and the span kernels on every variant, at the largest x up to 200, interleaved."""
    s = bench.settings
    x = max([x for x in s.xs if x <= ISA_MAX_X] or [min(s.xs)])
    work = nat.pyramid_workload(x, s.chunk_lines)
    before = mod.isa()
    candidates = {f"{k} {isa}": _on_isa(mod, isa, nat.timed_runner(mod, k, work, s.ties))
                  for isa in mod.supported_isas() for k in ISA_KERNELS}
    bench.isa = IsaTable(x, work.voxels, Rounds(tuple(candidates)))
    try:
        interleaved(candidates, s.repeat, progress, f"instruction sets x={x}",
                    bench.isa.rounds, s.min_seconds)
    finally:
        mod.set_isa(before)
    emit("isa", bench)


def _length_section(mod: ModuleType, bench: BenchRun, progress: Progress, emit: Emit) -> None:
    s = bench.settings
    table = LengthTable(CALIBRATION_LENGTHS, {}, {})
    bench.lengths = table
    for n in CALIBRATION_LENGTHS:
        # as many voxels per length as 4 x the random workload's lines (400,000 by default)
        count = max(20, 4 * s.random_lines // (n + 1))
        starts, ends = workloads.fixed_length_lines(count, n, s.seed)
        work = nat.Workload(f"length {n}", None, len(starts), len(starts) * (n + 1),
                            ((starts, ends),), {"kind": "fixed length", "n": n})
        candidates = {k: nat.timed_runner(mod, k, work, s.ties) for k in CALIBRATION_KERNELS}
        table.voxels[n] = work.voxels
        table.rounds[n] = Rounds(tuple(candidates))
        interleaved(candidates, s.repeat, progress, f"lines of length {n}", table.rounds[n],
                    s.min_seconds / 4)
    emit("lengths", bench)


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


def _whole(work: nat.Workload) -> tuple[np.ndarray, np.ndarray]:
    return (np.concatenate([part[0] for part in work.parts]),
            np.concatenate([part[1] for part in work.parts]))


def _batch_section(mod: ModuleType, bench: BenchRun, progress: Progress, emit: Emit) -> None:
    x = _batch_x(bench)
    if x is None:
        bench.notes.append("voxline.lines batch skipped: the smallest x is too large")
        return
    work = nat.pyramid_workload(x, bench.settings.chunk_lines)
    starts, ends = _whole(work)
    ties = bench.settings.ties
    runners = {f"voxline.lines {label}": pyt.batch_runner(starts, ends, ties, **kw)
               for label, kw in BATCH_CALLS.items()}
    if None in runners.values():
        return
    into_out = {f"{k} into out= threads=1": pyt.kernel_runner(starts, ends, ties, k)
                for k in ("auto", "floor")}  # like for like: the same memory as out=
    candidates = {**runners, "kernel auto": nat.timed_runner(mod, "auto", work, ties),
                  **into_out, "output only": output_only(3, work.voxels)}
    bench.batch = Batch(x, work.lines, work.voxels, Rounds(tuple(candidates)))
    interleaved(candidates, bench.settings.repeat, progress, f"voxline.lines x={x}",
                bench.batch.rounds, bench.settings.min_seconds)
    emit("batch", bench)


#: The Rust peer's two ways (rust_peer's ``seconds`` and ``seconds_all``), and what each
#: is compared with: the same memory written, on one thread (targets.py).
RUST_REUSED, RUST_ALL = "rust Bresenham3d", "rust Bresenham3d one Vec of every line"


def _peer_section(mod: ModuleType, bench: BenchRun, progress: Progress, emit: Emit) -> None:
    """Rounds alternate: one Rust round (its own clock: one timed pass of each way after an
    untimed one), then each voxline.lines call and the kernel in a reused buffer."""
    from voxline.bench import rust_peer

    s = bench.settings
    try:
        progress.note("building the Rust line_drawing peer with cargo")
        binary = rust_peer.build(Path("build") / "rust-peer")
    except (rust_peer.PeerUnavailable, OSError) as exc:
        bench.notes.append(f"Rust peer skipped: {exc}")
        return
    work = nat.pyramid_workload(s.peer_x, s.chunk_lines)
    starts, ends = _whole(work)
    runners = {f"voxline.lines {label}": pyt.batch_runner(starts, ends, s.ties, **kw)
               for label, kw in BATCH_CALLS.items() if kw["reuse"]}
    runners["kernel auto"] = nat.timed_runner(mod, "auto", work, s.ties)
    names = (RUST_REUSED, RUST_ALL, *runners)
    bench.peer = Peer(s.peer_x, work.voxels, Rounds(names), rust_peer.rustc_version())
    for r in range(s.repeat):
        progress.note(f"Rust peer x={s.peer_x}: round {r + 1}")
        try:
            got = rust_peer.run(binary, s.peer_x, 1)
        except rust_peer.PeerUnavailable as exc:
            bench.notes.append(f"Rust peer stopped: {exc}")
            break
        if got["voxels"] != work.voxels:
            bench.notes.append(f"Rust peer wrote {got['voxels']} voxels, expected {work.voxels}")
        bench.peer.rounds.seconds.setdefault(RUST_REUSED, []).append(got["seconds"][0])
        bench.peer.rounds.seconds.setdefault(RUST_ALL, []).append(got["seconds_all"][0])
        for name, run in runners.items():
            assert run is not None
            began = time.perf_counter()
            run()
            bench.peer.rounds.seconds.setdefault(name, []).append(time.perf_counter() - began)
    emit("peer", bench)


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
        if mod is not None:
            section = "isa"
            _isa_section(mod, bench, progress, emit)
            section = "lengths"
            _length_section(mod, bench, progress, emit)
        if settings.peer_rust and settings.python and mod is not None:
            section = "peer"
            _peer_section(mod, bench, progress, emit)
    except KeyboardInterrupt:
        bench.interrupted = section
    return bench
