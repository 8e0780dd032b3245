"""The issue's performance targets, evaluated on a run's medians (reported, never asserted).

Native targets are read at x = 500 when that table was measured, otherwise at
the largest x measured (the entry says which). A target whose measurement is
missing (no C kernel, no scikit-image) is reported with ``met = None``.
"""

from __future__ import annotations

from typing import Any

from voxline.bench.suite import BenchRun


def _target(name: str, wanted: str, value: float | None, met: bool | None,
            where: str) -> dict[str, Any]:
    return {"name": name, "target": wanted, "measured": value, "met": met, "where": where}


def _native_targets(bench: BenchRun) -> list[dict[str, Any]]:
    done = [r for r in bench.native if {"kaufman", "spans", "spans2", "floor"} <= set(r.rows())]
    if not done:
        return [_target(n, w, None, None, "no native table")
                for n, w in (("spans2 vs kaufman", ">= 4x faster"),
                             ("spans2 vs floor", "within 2x"),
                             ("spans2 vs spans", "faster"))]
    at = next((r for r in done if r.work.x == 500), done[-1])
    rows, where = at.rows(), at.work.name
    k_over = rows["spans2"]["speedup_vs_kaufman"]
    vs_floor = rows["spans2"]["cost_vs_floor"]
    s_over = rows["spans"]["median"] / rows["spans2"]["median"]
    return [
        _target("spans2 vs kaufman", ">= 4x faster (paper: 7.8-11.1x)", k_over, k_over >= 4,
                where),
        _target("spans2 vs floor", "within 2x of floor", vs_floor, vs_floor <= 2, where),
        _target("spans2 vs spans", "faster (paper: 1.16-1.27x)", s_over, s_over > 1, where),
    ]


def _python_targets(bench: BenchRun) -> list[dict[str, Any]]:
    if not bench.settings.python:
        return [_target(n, w, None, None, "not measured (--no-python)")
                for n, w in (("voxline.line vs skimage line_nd", ">= 100x faster per call"),
                             ("voxline.lines vs native spans2", "within 1.5x"))]
    out = []
    py = bench.python
    single = py.single.summaries() if py is not None else {}
    if py is not None and {"voxline.line", "skimage line_nd"} <= set(single):
        per = {k: single[k].median / py.single_calls[k] for k in single}
        ratio = per["skimage line_nd"] / per["voxline.line"]
        out.append(_target("voxline.line vs skimage line_nd", ">= 100x faster per call",
                           ratio, ratio >= 100, "one 100-voxel 3D line"))
    else:
        why = ("the Python table did not finish" if py is None or bench.interrupted
               else "no C kernel or no scikit-image")
        out.append(_target("voxline.line vs skimage line_nd", ">= 100x faster per call",
                           None, None, f"not measured ({why})"))
    batch = bench.batch.rounds.summaries() if bench.batch is not None else {}
    if bench.batch is not None and {"voxline.lines", "native spans2"} <= set(batch):
        ratio = batch["voxline.lines"].median / batch["native spans2"].median
        out.append(_target("voxline.lines vs native spans2", "within 1.5x", ratio,
                           ratio <= 1.5, f"pyramid x={bench.batch.x}"))
    else:
        out.append(_target("voxline.lines vs native spans2", "within 1.5x", None, None,
                           "not measured"))
    return out


def targets(bench: BenchRun) -> list[dict[str, Any]]:
    """Every target with its measured ratio and whether it is met."""
    return _native_targets(bench) + _python_targets(bench)
