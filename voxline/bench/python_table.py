"""The Python table: what one line costs through each public path, and its peers.

Three measurements, each with interleaved rounds (:mod:`voxline.bench.timing`):

- *sample*: a fixed seeded sample of pyramid lines, computed one call per line
  by ``voxline.spec``, ``voxline.reference``, ``voxline.fast.pure``,
  ``voxline.line`` (the C kernel behind the public API), the NumPy closed form
  of :mod:`voxline.bench.closed_form`, and ``skimage.draw.line_nd(p, q,
  endpoint=True)`` when scikit-image is installed; and in one batch call by
  ``voxline.lines`` and by the closed form's batch version (cost amortized per
  line). Every path's output is compared with ``voxline.spec`` on the whole
  sample and the number of differing lines is reported: "exact" is measured
  here, not claimed.
- *single*: one 100-voxel 3D line, per call (the target against ``line_nd``).
- *batch*: ``voxline.lines`` over a whole pyramid workload in one call,
  against the kernel alone on the same workload, both into a reused buffer
  of one line (the paper's timing) and into the same ``out=`` array
  (:func:`kernel_runner`: like for like, the same memory written).
"""

from __future__ import annotations

import importlib
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from voxline.bench import closed_form
from voxline.bench.timing import Progress, Rounds, interleaved
from voxline.bench.workloads import pyramid_sample, total_voxels

#: The 100-voxel line of the per-call measurement (n = 99, all three axes move).
SINGLE_P, SINGLE_Q = (0, 0, 0), (99, 41, 17)

Line = list[tuple[int, ...]]


@dataclass(frozen=True)
class Path:
    """One way to compute lines: per-line ``line(p, q)`` or batch ``lines(starts, ends)``."""

    name: str
    note: str
    line: Callable[[tuple[int, ...], tuple[int, ...]], Any] | None = None
    lines: Callable[[np.ndarray, np.ndarray], tuple[Any, Any]] | None = None
    #: ``line`` returns one array per axis (skimage's convention), not ``(n + 1, D)``
    per_axis: bool = False


def _optional(module: str) -> Any:
    try:
        return importlib.import_module(module)
    except ImportError:
        return None


def paths(ties: str) -> tuple[list[Path], list[str]]:
    """The paths importable here, and a note for each one left out."""
    from voxline import reference, spec

    found = [
        Path("spec", "the definition; Fractions, exact",
             line=lambda p, q: spec.line(p, q, ties=ties)),
        Path("reference", "Kaufman's DDA in Python, exact",
             line=lambda p, q: reference.line(p, q, ties=ties)),
    ]
    skipped = []
    fast = _optional("voxline.fast")
    pure = _optional("voxline.fast.pure")
    if pure is not None:
        found.append(Path("fast pure", "span algorithm, Python + NumPy, exact",
                          line=lambda p, q: pure.line(p, q, ties=ties)))
    else:
        skipped.append("fast pure: voxline.fast.pure is not importable")
    if fast is not None and getattr(fast, "NATIVE", False):
        found.append(Path("voxline.line", "public API, C span kernel, exact",
                          line=lambda p, q: fast.line(p, q, ties=ties)))
        found.append(Path("voxline.lines", "public batch API, one call for the sample",
                          lines=lambda s, e: fast.lines(s, e, ties=ties)))
    else:
        skipped.append("voxline.line / voxline.lines: the C kernel is not built")
    found.append(Path("numpy closed form", "the formula vectorized per line, exact ints",
                      line=lambda p, q: closed_form.line(p, q, ties)))
    found.append(Path("numpy closed form, batch", "the formula over the whole sample at once",
                      lines=lambda s, e: closed_form.lines(s, e, ties)))
    draw = _optional("skimage.draw")
    if draw is not None:
        found.append(Path("skimage line_nd", "float linspace + rounding; not exact",
                          line=lambda p, q: draw.line_nd(p, q, endpoint=True),
                          per_axis=True))
    else:
        skipped.append("skimage line_nd: scikit-image is not installed "
                       "(pip install 'voxline[bench]')")
    return found, skipped


def _as_lists(result: Any, per_axis: bool) -> Line:
    """A path's result as a list of voxel tuples."""
    arr = np.asarray(result)
    if per_axis:
        arr = arr.T
    return [tuple(int(c) for c in v) for v in arr.tolist()]


def _split(result: tuple[Any, Any]) -> list[Line]:
    voxels, offsets = (np.asarray(r) for r in result)
    return [[tuple(int(c) for c in v) for v in voxels[offsets[j]:offsets[j + 1]].tolist()]
            for j in range(len(offsets) - 1)]


def mismatches(path: Path, starts: np.ndarray, ends: np.ndarray,
               expected: list[Line]) -> int:
    """How many sample lines ``path`` computes differently from ``voxline.spec``."""
    pts = [(tuple(map(int, s)), tuple(map(int, e))) for s, e in zip(starts, ends, strict=True)]
    if path.lines is not None:
        got = _split(path.lines(starts, ends))
    else:
        assert path.line is not None
        got = [_as_lists(path.line(p, q), path.per_axis) for p, q in pts]
    return sum(g != w for g, w in zip(got, expected, strict=True))


def _runner(path: Path, starts: np.ndarray, ends: np.ndarray) -> Callable[[], None]:
    if path.lines is not None:
        batch = path.lines

        def run_batch() -> None:
            batch(starts, ends)
        return run_batch
    pts = [(tuple(map(int, s)), tuple(map(int, e))) for s, e in zip(starts, ends, strict=True)]
    one = path.line
    assert one is not None

    def run() -> None:
        for p, q in pts:
            one(p, q)
    return run


@dataclass
class PythonResult:
    """Rounds and exactness of the sample table, and the per-call single-line rounds."""

    x: int
    count: int
    voxels: int
    seed: int
    notes: dict[str, str] = field(default_factory=dict)
    differing: dict[str, int] = field(default_factory=dict)
    skipped: list[str] = field(default_factory=list)
    sample: Rounds = field(default_factory=lambda: Rounds(()))
    single_calls: dict[str, int] = field(default_factory=dict)
    single: Rounds = field(default_factory=lambda: Rounds(()))


def run_sample(result: PythonResult, ties: str, repeat: int, progress: Progress) -> None:
    """Fill ``result.sample`` (seconds for the whole sample) and ``result.differing``."""
    from voxline import spec

    starts, ends = pyramid_sample(result.x, result.count, result.seed)
    result.voxels = total_voxels(starts, ends)
    found, result.skipped = paths(ties)
    pts = zip(starts.tolist(), ends.tolist(), strict=True)
    expected = [spec.line(p, q, ties=ties) for p, q in pts]
    for path in found:
        result.notes[path.name] = path.note
        result.differing[path.name] = mismatches(path, starts, ends, expected)
    result.sample.order = tuple(p.name for p in found)
    candidates = {p.name: _runner(p, starts, ends) for p in found}
    interleaved(candidates, repeat, progress, f"python table ({result.count} lines)",
                result.sample)


def _calls_for(func: Callable[[], Any], budget: float) -> int:
    """How many calls of ``func`` take about ``budget`` seconds (at least 1)."""
    start = time.perf_counter()
    func()
    once = max(time.perf_counter() - start, 1e-7)
    return max(1, int(budget / once))


def run_single(result: PythonResult, ties: str, repeat: int, progress: Progress,
               budget: float = 0.05) -> None:
    """Fill ``result.single``: seconds for ``single_calls[name]`` calls on the 100-voxel line."""
    found, _ = paths(ties)
    loops = {}
    for path in found:
        if path.line is None:
            continue
        one = path.line
        calls = _calls_for(lambda one=one: one(SINGLE_P, SINGLE_Q), budget)
        result.single_calls[path.name] = calls

        def loop(one: Callable[..., Any] = one, calls: int = calls) -> None:
            for _ in range(calls):
                one(SINGLE_P, SINGLE_Q)
        loops[path.name] = loop
    result.single.order = tuple(loops)
    interleaved(loops, repeat, progress, "single 100-voxel line", result.single)


def batch_runner(starts: np.ndarray, ends: np.ndarray, ties: str, reuse: bool = False,
                 threads: int | None = 1) -> Callable[[], int] | None:
    """One ``voxline.lines`` call over the given lines (None without the C kernel): into
    one ``out=`` array made up front (``reuse``) or a new one each call, on ``threads``."""
    fast = _optional("voxline.fast")
    if fast is None or not getattr(fast, "NATIVE", False):
        return None
    out = None
    if reuse:
        out = np.empty((starts.shape[1], int(fast.line_lengths(starts, ends).sum())), np.int32)

    def run() -> int:
        voxels, _ = fast.lines(starts, ends, ties=ties, out=out, threads=threads)
        return len(voxels)
    return run


def kernel_runner(starts: np.ndarray, ends: np.ndarray, ties: str,
                  kernel: str = "auto") -> Callable[[], int] | None:
    """``kernel`` alone writing every line into one ``out=`` array made up front, on one
    thread (``_native.fill_many``, offsets computed before timing): ``voxline.lines(out=,
    threads=1)`` without the API around it, the same memory written (None without the C
    kernel)."""
    fast = _optional("voxline.fast")
    if fast is None or not getattr(fast, "NATIVE", False):
        return None
    from voxline.fast import _native, batch

    starts_ = np.ascontiguousarray(starts, dtype=np.int64)
    ends_ = np.ascontiguousarray(ends, dtype=np.int64)
    offsets = batch.offsets_of(fast.line_lengths(starts_, ends_))
    out = np.empty((starts_.shape[1], int(offsets[-1])), np.int32)

    def run() -> int:
        _native.fill_many(kernel, starts_, ends_, offsets, ties, out, 1)
        return int(offsets[-1])
    return run
