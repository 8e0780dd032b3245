"""The JSON record of a run: every raw timing, the machine, the paper's numbers, the targets.

The layout is fixed by :data:`voxline.bench.schema.SCHEMA` (checked in the
tests). Seconds are wall-clock (``time.perf_counter``) per call; ``median``,
``min`` and ``max`` are over the rounds. Checksums are written as hexadecimal
strings (they are unsigned 64-bit and JSON readers often are not).
"""

from __future__ import annotations

import datetime
import json
import sys
from pathlib import Path
from typing import Any

from voxline.bench import table2
from voxline.bench.native import NativeResult
from voxline.bench.python_table import SINGLE_P, SINGLE_Q
from voxline.bench.suite import BenchRun
from voxline.bench.targets import targets
from voxline.files import write_atomic

FORMAT = "voxline-bench/2"


def _native(result: NativeResult) -> dict[str, Any]:
    summaries = result.summaries()
    rows = result.rows()
    paper = table2.SECONDS.get(result.work.x) if result.work.x is not None else None
    return {
        "workload": result.work.name,
        "recipe": result.work.recipe,
        "x": result.work.x,
        "lines": result.work.lines,
        "voxels": result.work.voxels,
        "calls_per_round": len(result.work.parts),
        "ties": result.ties,
        "rounds_completed": result.rounds.complete_rounds,
        "order": list(result.rounds.order),
        "timing": "paper: reused buffer, a compiler barrier per line, no checksum",
        "isa": result.isa,
        "kernels": {k: {**summaries[k].as_dict(), **rows[k],
                        "checksum": f"{result.verified[k]:#018x}"}
                    for k in summaries if k in result.verified},
        "checksummed": ({k: v.as_dict() for k, v in result.summed.summaries().items()}
                        if result.summed is not None else None),
        "spec_sample_differing": result.spec_wrong,
        "checksums_agree": result.checksums_agree(),
        "unstable_checksums": sorted(result.rounds.unstable),
        "paper_seconds": paper,
        "paper_ratios": table2.paper_ratios(result.work.x) if result.work.x else None,
    }


def _python(bench: BenchRun) -> dict[str, Any] | None:
    py = bench.python
    if py is None:
        return None
    sample = py.sample.summaries()
    single = py.single.summaries()
    return {
        "x": py.x, "lines": py.count, "voxels": py.voxels, "seed": py.seed,
        "skipped": py.skipped,
        "paths": {name: {**sample[name].as_dict(),
                         "per_line_median": sample[name].median / py.count,
                         "ns_per_voxel": sample[name].median * 1e9 / max(py.voxels, 1),
                         "lines_differing_from_spec": py.differing[name],
                         "note": py.notes[name]}
                  for name in sample},
        "single_line": {"p": list(SINGLE_P), "q": list(SINGLE_Q), "voxels": 100,
                        "paths": {name: {**single[name].as_dict(),
                                         "calls": py.single_calls[name],
                                         "per_call_median":
                                             single[name].median / py.single_calls[name]}
                                  for name in single}},
    }


def _batch(bench: BenchRun) -> dict[str, Any] | None:
    b = bench.batch
    if b is None:
        return None
    return {"x": b.x, "lines": b.lines, "voxels": b.voxels,
            "paths": {k: v.as_dict() for k, v in b.rounds.summaries().items()}}


def _isa(bench: BenchRun) -> dict[str, Any] | None:
    t = bench.isa
    if t is None:
        return None
    return {"x": t.x, "voxels": t.voxels,
            "paths": {k: v.as_dict() for k, v in t.rounds.summaries().items()}}


def _lengths(bench: BenchRun) -> dict[str, Any] | None:
    t = bench.lengths
    if t is None:
        return None
    return {str(n): {"voxels": t.voxels[n],
                     "kernels": {k: v.as_dict() for k, v in t.rounds[n].summaries().items()}}
            for n in t.lengths if n in t.rounds}


def _peer(bench: BenchRun) -> dict[str, Any] | None:
    p = bench.peer
    if p is None:
        return None
    return {"x": p.x, "voxels": p.voxels, "rustc": p.rustc,
            "paths": {k: v.as_dict() for k, v in p.rounds.summaries().items()}}


def record(bench: BenchRun, argv: list[str]) -> dict[str, Any]:
    """The whole run as a JSON-ready dict (see :data:`voxline.bench.schema.SCHEMA`)."""
    return {
        "format": FORMAT,
        "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "command": ["voxline", "bench", *argv],
        "interrupted": bench.interrupted,
        "settings": bench.settings.as_dict(),
        "machine": bench.machine,
        "paper_table2": {"seconds": {str(x): row for x, row in table2.SECONDS.items()},
                         "machine": "Silicon Graphics Elan, user time (profile)",
                         "names": table2.PAPER_NAMES},
        "native": [_native(r) for r in bench.native if r.summaries()],
        "random": _native(bench.random) if bench.random and bench.random.summaries()
        else None,
        "python": _python(bench),
        "batch": _batch(bench),
        "isa": _isa(bench),
        "lengths": _lengths(bench),
        "peer": _peer(bench),
        "instructions": bench.instructions,
        "targets": targets(bench),
        "notes": bench.notes,
    }


def write(bench: BenchRun, path: Path, argv: list[str] | None = None) -> None:
    """Write :func:`record` to ``path`` as indented JSON, atomically (voxline.files)."""
    data = record(bench, list(sys.argv[2:] if argv is None else argv))
    write_atomic(path, json.dumps(data, indent=1) + "\n")
