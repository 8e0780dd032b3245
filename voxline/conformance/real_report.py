"""The report of a float64 check (:mod:`.real_check`): one screen of text, and JSON.

Coordinates are printed as the requests wrote them (the shortest round-trip
decimal, ``repr``; with ``--float-format hex`` also in hex), so a
counterexample can be pasted back into the target.
"""

from __future__ import annotations

from typing import Any

from voxline.conformance import real_requests
from voxline.conformance.coverage import CLASSES
from voxline.conformance.real_check import MODES, Counterexample, RealResult
from voxline.conformance.real_protocol import coordinate_text
from voxline.conformance.report import _voxels  # the integer report's voxel tokens


def _point(v: tuple[float, ...], fmt: str = "repr") -> str:
    return "(" + ", ".join(coordinate_text(c, fmt) for c in v) + ")"


def _policy(r: RealResult, c: str) -> str:
    if r.family == "walk":
        return f"corners={c}"
    return c


def counterexample_lines(m: Counterexample, fmt: str = "repr", indent: str = "") -> list[str]:
    """p, q, the first differing index, then the expected and the received voxels."""
    out = [f"{indent}p {_point(m.p)}  q {_point(m.q)}  {len(m.expected)} voxels  "
           f"first differing index {m.index}"]
    if fmt == "hex":
        out.append(f"{indent}  (hex: p {_point(m.p, 'hex')}  q {_point(m.q, 'hex')})")
    out.append(f"{indent}expected {_voxels(m.expected, m.index)}")
    out.append(f"{indent}received {_voxels(m.received, m.index)}")
    return out


def verdict_text(r: RealResult) -> str:
    """``CONFORMS to symmetric`` / ``DOES NOT CONFORM ...`` with the coverage."""
    missing = r.uncovered()
    where = "every magnitude group and shape class covered" if not missing else (
        f"not covered: {len(missing)} (group, class) cells, listed below")
    what = "float64 endpoints; " + where
    if r.verdict == "error":
        return f"ERROR: {r.unavailable or 'the target never gave a valid answer'}"
    if r.nondeterministic is not None:
        return f"NONDETERMINISTIC ({what})"
    if r.verdict == "conforms":
        names = r.matching if r.policy == "auto" else [r.policy]
        return f"CONFORMS to {', '.join(_policy(r, c) for c in names)} ({what})"
    if r.failed and not any(r.mismatches.values()):
        return f"DOES NOT CONFORM: {r.failed} failed requests ({what})"
    if r.policy == "auto":
        kind = "tie policy" if r.family == "line" else (
            "corner policy" if r.family == "walk" else "definition")
        return f"DOES NOT CONFORM to any {kind} ({what})"
    return f"DOES NOT CONFORM to {_policy(r, r.policy)} ({what})"


def _integer_text(r: RealResult) -> str:
    if not r.integer_compared:
        return "none sent"
    names = r.integer_matching
    held = f"match {', '.join(_policy(r, c) for c in names)}" if names else "match no policy"
    return f"{r.integer_compared} answered integer-valued requests (as floats): {held}"


def coverage_lines(r: RealResult) -> list[str]:
    """Per magnitude group and shape class: requests, ties, failures."""
    out = ["coverage    magnitude groups of the largest |coordinate| x shape class",
           f"  {'group':<18} {'class':<10} {'requests':>8} {'ties':>6} {'failures':>8}"]
    missing = set(r.uncovered())
    for label, low, _hi in real_requests.GROUPS:
        for cls in CLASSES[r.options.dim]:
            cell = r.cells.get((label, cls))
            if cell is None:
                if (label, cls) in missing:
                    out.append(f"  {label:<18} {cls:<10} {0:>8} {'-':>6} {'-':>8}  uncovered")
                elif label != "0" and r.int64_voxels and low >= 63:
                    out.append(f"  {label:<18} {cls:<10} {'-':>8} {'-':>6} {'-':>8}  not "
                               "sent (lib: writes int64 voxels)")
                elif label != "0":
                    out.append(f"  {label:<18} {cls:<10} {'-':>8} {'-':>6} {'-':>8}  none "
                               "exist (every axis moves by an ulp above the longest line asked)")
                continue
            out.append(f"  {label:<18} {cls:<10} {cell.sent:>8} {cell.ties:>6} "
                       f"{cell.failures:>8}")
    return out


def text(r: RealResult) -> str:
    """The one-screen report."""
    o = r.options
    parts = [f"{m} {r.cases[m]}" for m in (*MODES, "shrink") if r.cases[m]]
    out = [f"voxline check {r.target} --endpoints float64  (family {r.family}, dimension "
           f"{o.dim}, {'ties' if r.family == 'line' else 'corners'} {r.policy}, requests "
           f"as {r.float_format})",
           f"cases       {sum(r.cases.values())} segments ({', '.join(parts)}); "
           f"{r.failed} failed requests; {r.seconds:.1f} s",
           f"verdict     {verdict_text(r)}",
           f"integers    {_integer_text(r)}"]
    for f in r.errors:
        out.append(f"failure     p {_point(f.p)}  q {_point(f.q)}: {f.message}")  # type: ignore[arg-type]
    if r.smallest_failure is not None and r.smallest_failure not in r.errors:
        f = r.smallest_failure
        out.append(f"smallest    p {_point(f.p)}  q {_point(f.q)}: {f.message}")  # type: ignore[arg-type]
    if r.stopped:
        out.append(f"stopped     {r.stopped}")
    out.append("")
    for c in r.scope:
        m = r.mismatches[c]
        status = "conforms" if m is None and r.compared[c] else (
            "no answer compared" if m is None else "does not conform")
        differ = f", {r.differing[c]} differ" if r.differing[c] else ""
        out.append(f"{_policy(r, c):<18} {status} ({r.compared[c]} answers{differ})")
        if m is not None:
            out.extend(counterexample_lines(m, r.float_format, indent="    "))
            off = r.off_face.get(c)
            if off is not None and off is not m:
                out.append("    smallest found with no endpoint on a face:")
                out.extend(counterexample_lines(off, r.float_format, indent="    "))
    out.append("")
    if r.nondeterministic is not None:
        n = r.nondeterministic
        out.append(f"deterministic      no: p {_point(n.p)} q {_point(n.q)} "  # type: ignore[arg-type]
                   f"answered {n.first!r:.80} then {n.second!r:.80}")
    elif r.rechecked:
        out.append(f"deterministic      yes ({r.rechecked} requests asked again in reverse "
                   "order, the same answers)")
    else:
        out.append("deterministic      not measured (nothing answered)")
    out.append("")
    out.extend(coverage_lines(r))
    out.extend(f"note: {note}" for note in r.notes)
    return "\n".join(out)


def _json_of(m: Counterexample | None) -> dict[str, Any] | None:
    if m is None:
        return None
    return {"policy": m.policy, "p": [repr(c) for c in m.p], "q": [repr(c) for c in m.q],
            "pHex": [c.hex() for c in m.p], "qHex": [c.hex() for c in m.q],
            "index": m.index, "expected": [list(v) for v in m.expected],
            "received": [list(v) for v in m.received]}


def as_json(r: RealResult) -> dict[str, Any]:
    """The JSON report (coordinates as ``repr`` strings and as hex)."""
    return {
        "target": r.target, "endpoints": "float64", "family": r.family,
        "dimension": r.options.dim, "policy": r.policy, "float_format": r.float_format,
        "verdict": r.verdict, "stopped": r.stopped or None, "matching_policies": r.matching,
        "integer_valued": {"answered": r.integer_compared,
                           "matching_policies": r.integer_matching},
        "policies": {c: {"conforms": (r.mismatches[c] is None) if r.compared[c] else None,
                         "compared": r.compared[c], "differing": r.differing[c],
                         "counterexample": _json_of(r.mismatches[c]),
                         "off_face_counterexample": _json_of(r.off_face.get(c))}
                     for c in r.scope},
        "counterexample": _json_of(r.counterexample),
        "cases": {"total": sum(r.cases.values()),
                  **{m: r.cases[m] for m in (*MODES, "shrink")}, "failed": r.failed},
        "errors": [{"p": [repr(c) for c in f.p], "q": [repr(c) for c in f.q],  # type: ignore[attr-defined]
                    "message": f.message} for f in r.errors],
        "deterministic": {"rechecked": r.rechecked,
                          "holds": None if not r.rechecked else r.nondeterministic is None},
        "coverage": {"uncovered": [list(c) for c in r.uncovered()],
                     "cells": [{"group": g, "class": c, "sent": cell.sent,
                                "answered": cell.answered, "ties": cell.ties,
                                "failures": cell.failures}
                               for (g, c), cell in sorted(r.cells.items())]},
        "notes": r.notes, "seconds": round(r.seconds, 3),
    }
