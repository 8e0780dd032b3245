"""A check's result as one screen of text, as a JSON report, and as a table of several."""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import Any

from voxline.conformance import coverage as cov
from voxline.conformance import sandbox
from voxline.conformance.checker import MODES, Mismatch, Property, Result, Violation

Point = tuple[int, ...]
#: voxels shown on each side of the first difference
WINDOW = 4


def _point(v: Sequence[int]) -> str:
    return "(" + ", ".join(str(c) for c in v) + ")"


def _voxels(line: Sequence[Sequence[int]], index: int | None) -> str:
    """The voxels as ``x,y,z`` tokens, the one at ``index`` in brackets, long runs elided."""
    lo, hi = 0, len(line)
    if index is not None and len(line) > 2 * WINDOW + 3:
        lo, hi = max(0, index - WINDOW), min(len(line), index + WINDOW + 1)
    tokens = [("[{}]" if i == index else "{}").format(",".join(map(str, v)))
              for i, v in enumerate(line[lo:hi], start=lo)]
    if lo:
        tokens.insert(0, f"...({lo} voxels)")
    if hi < len(line):
        tokens.append(f"...({len(line) - hi} more)")
    if index is not None and index >= len(line):
        tokens.append("[end]")
    return " ".join(tokens) or "(no voxels)"


def mismatch_lines(m: Mismatch, indent: str = "") -> list[str]:
    """p, q, the first differing index, then the expected and the received line."""
    n = len(m.expected) - 1
    extra = "" if len(m.received) == len(m.expected) else (
        f" ({len(m.received)} voxels received, {len(m.expected)} expected)")
    return [
        f"{indent}p {_point(m.p)}  q {_point(m.q)}  n {n}  first differing index {m.index}{extra}",
        f"{indent}expected {_voxels(m.expected, m.index)}",
        f"{indent}received {_voxels(m.received, m.index)}",
    ]


def _exact_point(v: Violation) -> str:
    n = max(abs(b - a) for a, b in zip(v.p, v.q, strict=True))
    if n == 0:
        return _point(v.p)
    coords = [a + Fraction(v.index * (b - a), n) for a, b in zip(v.p, v.q, strict=True)]
    return "(" + ", ".join(str(c) for c in coords) + ")"


def _nearest_text(prop: Property) -> str:
    if prop.holds is None:
        return "not checked (no line received)"
    if prop.holds:
        return (f"yes: every voxel within 1/2 of the segment in every coordinate "
                f"({prop.checked} lines)")
    v = prop.violation
    assert v is not None
    n = max(abs(b - a) for a, b in zip(v.p, v.q, strict=True))
    if v.index > n or v.index >= len(v.received):
        return (f"no: p {_point(v.p)} q {_point(v.q)} got {len(v.received)} voxels, "
                f"a nearest line has {n + 1}")
    return (f"no: p {_point(v.p)} q {_point(v.q)}: voxel {v.index} "
            f"{_point(v.received[v.index])} is farther than 1/2 from {_exact_point(v)}")


def _property_text(prop: Property) -> str:
    if prop.holds is None:
        return "not checked"
    if prop.holds:
        return f"yes ({prop.checked} lines)"
    v = prop.violation
    assert v is not None
    return f"no: p {_point(v.p)} q {_point(v.q)} at voxel {v.index}"


def _cases_text(r: Result) -> str:
    parts = [f"{mode} {r.cases[mode]}" for mode in MODES if mode in r.options.modes]
    parts += [f"shrink {r.cases['shrink']}"] if r.cases["shrink"] else []
    return (f"{sum(r.cases.values())} segments ({', '.join(parts)}); "
            f"{r.failed} failed requests; {r.seconds:.1f} s")


def _domain_text(r: Result) -> str:
    return r.options.domain.describe()


def coverage_text(r: Result) -> str:
    """``every band and shape class covered`` or the cells that were not, and why."""
    c = r.coverage
    if c is None:
        return "coverage not measured"
    missing = c.uncovered()
    lengths = c.uncovered_lengths()
    if not missing and not lengths:
        return "every band and shape class covered"
    why = "time budget" if r.stopped else ("declines and failures" if r.failed else (
        "modes left out (--mode)" if set(MODES) - set(r.options.modes) else "not reached"))
    parts = []
    for cls in cov.CLASSES[r.options.dim]:
        bands = [b for k, b in missing if k == cls]
        if bands:
            parts.append(f"{cls} bits {cov.ranges(bands)}")
    if lengths:
        parts.append(f"n bits {cov.ranges(lengths)}")
    return f"not covered: {'; '.join(parts)} ({why})"


def _domain_name(r: Result) -> str:
    return r.options.domain.name


def verdict_text(r: Result) -> str:
    """One line: the verdict and the policies it concerns, the domain, and the coverage."""
    where = f" (domain {_domain_name(r)}; {coverage_text(r)})"
    if r.verdict == "error":
        if r.unavailable:
            return f"ERROR: the target cannot be run: {r.unavailable}"
        return f"ERROR: the target never answered ({r.failed} requests failed)"
    failed = f": the target failed on {r.failed} request(s)" if r.failed else ""
    if r.nondeterministic is not None:
        failed += ": NONDETERMINISTIC (an answer changed when asked again)"
    if r.options.ties == "auto":
        if r.matching:
            return "CONFORMS to " + ", ".join(r.matching) + where
        return "DOES NOT CONFORM to any tie policy" + where + failed
    if r.verdict == "conforms":
        return f"CONFORMS to {r.options.ties}" + where
    return f"DOES NOT CONFORM to {r.options.ties}" + where + failed


def _failure_lines(r: Result) -> list[str]:
    shown = list(r.errors)
    if r.smallest_failure is not None and r.smallest_failure not in shown:
        shown.append(r.smallest_failure)
    out = [f"  p {_point(f.p)} q {_point(f.q)}: {f.message}" for f in shown]
    if r.failed > len(shown):
        out.append(f"  ... {r.failed - len(shown)} more failed requests "
                   "(the first and the smallest are shown)")
    return out


def breaks_text(r: Result) -> str | None:
    """``conforms to even for |coord| < 2**26; first failure at 94906264`` or None."""
    found = r.breaks()
    if found is None or r.verdict == "conforms":
        return None
    policy, k, first = found
    return (f"{policy} held for every request with |coord| < 2**{k}; "
            f"first failure at |coord| = {first}")


def text(r: Result) -> str:
    """The one-screen report of :class:`Result` ``r``."""
    o = r.options
    out = [f"voxline check {r.target}  (dimension {o.dim}, ties {o.ties})",
           f"domain      {_domain_text(r)}",
           f"cases       {_cases_text(r)}",
           f"verdict     {verdict_text(r)}"]
    if sandbox.contains(r.target):
        out.append(f"contained   {sandbox.describe()}")
    out.extend(_failure_lines(r))
    out.extend(_nondeterminism_lines(r))
    if r.different_object:
        out.append(f"what        {r.different_object}")
    hint = domain_hint(r)
    if hint:
        out.append(f"hint        {hint}")
    broke = breaks_text(r)
    if broke:
        out.append(f"breaks      {broke}")
    if r.stopped:
        out.append(f"stopped     {r.stopped}")
    out.append("")
    for t in _shown_policies(r):
        m = r.mismatches[t]
        status = "conforms" if m is None and r.compared[t] else (
            "no line compared" if m is None else "does not conform")
        differ = f", {r.differing[t]} differ" if r.differing[t] else ""
        out.append(f"{t:<11} {status} ({r.compared[t]} lines{differ})")
        if m is not None:
            out.extend(mismatch_lines(m, indent=" " * 12))
    out.append("")
    if r.different_object:
        out.append(f"{'nearest':<21} not judged: {r.different_object}")
    else:
        out.append(f"{'nearest':<21} {_nearest_text(r.nearest)}")
    if r.policy_aware:
        out.append(f"properties of its ties={r.scope[0]} lines:")
    for name, prop in r.properties.items():
        if r.different_object and name == "26-connected":
            continue
        out.append(f"{name:<21} {_property_text(prop)}")
    out.append(f"{'deterministic':<21} {_determinism_text(r)}")
    out.append("")
    out.extend(coverage_table(r))
    out.extend(f"note: {note}" for note in r.notes)
    return "\n".join(out)


def _determinism_text(r: Result) -> str:
    if r.nondeterministic is not None:
        return "no: see above"
    if not r.rechecked:
        return "not checked"
    return f"yes ({r.rechecked} requests asked again in another order, the same answers)"


def _nondeterminism_lines(r: Result) -> list[str]:
    found = r.nondeterministic
    if found is None:
        return []

    def shown(answer: object) -> str:
        return _voxels(answer, None) if isinstance(answer, list) else "(a failure)"
    return [f"  nondeterministic: p {_point(found.p)} q {_point(found.q)} answered twice "
            "differently",
            f"    first  {shown(found.first)}",
            f"    second {shown(found.second)}"]


#: int32's bound, for the --domain int32 hint
INT32 = 2**31 - 1


def domain_hint(r: Result) -> str | None:
    """``--domain int32`` when every decline was beyond int32 and answers came inside."""
    if not r.declined or r.smallest_declined is None or r.smallest_declined <= INT32:
        return None
    bound = r.options.domain.bound
    if bound is not None and bound <= INT32:
        return None
    return (f"every one of the {r.declined} declined requests has |coord| > 2**31 - 1 "
            f"(the smallest {r.smallest_declined}) while requests inside int32 were "
            "answered: if the code is meant for 32-bit coordinates, check it with "
            "--domain int32")


#: magnitude bands per row of the text table
GROUP = 8


def coverage_rows(r: Result) -> list[dict[str, Any]]:
    """Every (class, band) cell: requests sent and answered, ties exercised, failures."""
    c = r.coverage
    if c is None:
        return []
    missing = set(c.uncovered())
    return [{"class": cls, "band": b, "magnitude": list(cov.band_range(b, r.options.domain)),
             "sent": cell.sent, "answered": cell.answered, "ties": cell.ties,
             "failures": cell.failures, "covered": (cls, b) not in missing}
            for cls, b, cell in c.rows()]


def coverage_table(r: Result) -> list[str]:
    """The coverage table, bands grouped by GROUP bits per row (the JSON has every cell)."""
    c = r.coverage
    if c is None:
        return []
    out = [f"coverage    {coverage_text(r)}; magnitude bands 0-{c.top} (bit length of the "
           f"largest |coord|), lines up to n = {c.max_length}",
           f"  {'shape class':<11} {'bits':<7} {'requests':>9} {'ties':>8} {'failures':>9}"
           "  uncovered bits"]
    rows = coverage_rows(r)
    for cls in cov.CLASSES[r.options.dim]:
        mine = [row for row in rows if row["class"] == cls]
        for start in range(0, c.top + 1, GROUP):
            group = [row for row in mine if start <= row["band"] < start + GROUP]
            if not group:
                continue
            bits = f"{group[0]['band']}-{group[-1]['band']}"
            holes = cov.ranges([row["band"] for row in group if not row["covered"]]) or "-"
            out.append(f"  {cls:<11} {bits:<7} {sum(g['sent'] for g in group):>9} "
                       f"{sum(g['ties'] for g in group):>8} "
                       f"{sum(g['failures'] for g in group):>9}  {holes}")
    lengths = " ".join(f"{b}:{c.lengths[b]}" for b in range(cov.band(c.max_length) + 1))
    out.append(f"  requests per bit length of n: {lengths}")
    return out


def _shown_policies(r: Result) -> list[str]:
    """The spec's policies, and the variants that matched or are asked for."""
    from voxline.conformance.policies import VARIANTS

    keep = set(r.matching) | set(r.answers_match) | {r.options.ties}
    return [t for t in r.scope if t not in VARIANTS or t in keep]


def describe_failure(r: Result) -> str:
    """The failure of a non-conforming result, for an ``AssertionError`` message."""
    lines = [f"{r.target} {verdict_text(r)} (dimension {r.options.dim})"]
    lines.extend(_failure_lines(r))
    m = r.counterexample
    if m is not None:
        lines.append(f"smallest counterexample found for ties={m.ties}:")
        lines.extend(mismatch_lines(m, indent="  "))
    broke = breaks_text(r)
    if broke:
        lines.append(broke)
    lines.extend(_nondeterminism_lines(r))
    lines.append(f"nearest: {_nearest_text(r.nearest)}")
    return "\n".join(lines)


def _lines(line: Sequence[Point]) -> list[list[int]]:
    return [list(v) for v in line]


def _mismatch_json(m: Mismatch | None) -> dict[str, Any] | None:
    if m is None:
        return None
    return {"ties": m.ties, "p": list(m.p), "q": list(m.q), "index": m.index,
            "expected": _lines(m.expected), "received": _lines(m.received)}


def _property_json(prop: Property) -> dict[str, Any]:
    v = prop.violation
    return {"holds": prop.holds, "checked": prop.checked,
            "violation": None if v is None else {
                "p": list(v.p), "q": list(v.q), "index": v.index, "ties": v.ties,
                "received": _lines(v.received)}}


def as_json(r: Result) -> dict[str, Any]:
    """The JSON report: ``target``, ``family`` (``line``; a traversal's report is
    :func:`.family_report.as_json`), ``verdict``, ``matching_policies``, ``nearest``,
    ``counterexample``, ``cases`` and the details."""
    return {
        "target": r.target,
        "family": "line",
        "dimension": r.options.dim,
        "ties": r.options.ties,
        "domain": {"name": r.options.domain.name, "bound": r.options.domain.bound},
        "verdict": r.verdict,
        "what": r.different_object,
        "breaks": None if r.breaks() is None else dict(zip(
            ("policy", "conforms_below_power_of_two", "first_failure_magnitude"),
            r.breaks() or (), strict=True)),
        "stopped": r.stopped or None,
        "containment": sandbox.describe() if sandbox.contains(r.target) else None,
        "matching_policies": r.matching,
        "policies": {t: {"conforms": (r.mismatches[t] is None) if r.compared[t] else None,
                         "compared": r.compared[t],
                         "counterexample": _mismatch_json(r.mismatches[t])} for t in r.scope},
        "nearest": _property_json(r.nearest),
        "properties": {name: _property_json(p) for name, p in r.properties.items()},
        "counterexample": _mismatch_json(r.counterexample),
        "cases": {"total": sum(r.cases.values()), **{m: r.cases[m] for m in MODES},
                  "shrink": r.cases["shrink"],
                  "failed": r.failed, "outside_domain": r.outside},
        "errors": [{"p": list(f.p), "q": list(f.q), "message": f.message} for f in r.errors],
        "smallest_failure": None if r.smallest_failure is None else {
            "p": list(r.smallest_failure.p), "q": list(r.smallest_failure.q),
            "message": r.smallest_failure.message},
        "notes": r.notes,
        "seconds": round(r.seconds, 3),
        "coverage": _coverage_json(r),
        "deterministic": {"rechecked": r.rechecked,
                          "holds": None if not r.rechecked else r.nondeterministic is None,
                          "changed": None if r.nondeterministic is None else {
                              "p": list(r.nondeterministic.p), "q": list(r.nondeterministic.q),
                              "first": _answer_json(r.nondeterministic.first),
                              "second": _answer_json(r.nondeterministic.second)}},
        "hint": domain_hint(r),
    }


def _answer_json(answer: object) -> list[list[int]] | None:
    return _lines(answer) if isinstance(answer, list) else None  # type: ignore[arg-type]


def _coverage_json(r: Result) -> dict[str, Any] | None:
    c = r.coverage
    if c is None:
        return None
    return {"summary": coverage_text(r), "complete": not c.uncovered() and not (
        c.uncovered_lengths()), "top_band": c.top, "max_length": c.max_length,
        "cells": coverage_rows(r),
        "length_bands": [{"band": b, "requests": c.lengths[b], "ties": c.length_ties[b]}
                         for b in range(cov.band(c.max_length) + 1)]}


def table(results: Sequence[Result]) -> str:
    """One row per result, then each non-conforming one's smallest counterexample."""
    if not results:
        return "no implementation to check"
    o = results[0].options
    out = [f"Conformance of the project's implementations (dimension {o.dim}, "
           f"{' + '.join(o.modes)})",
           f"  {'implementation':<15}{'verdict':<15}{'matching policies':<40}"
           f"{'nearest':<9}{'cases':>7}{'seconds':>9}"]
    for r in results:
        nearest = {True: "yes", False: "no", None: "-"}[r.nearest.holds]
        out.append(f"  {r.target:<15}{r.verdict:<15}{' '.join(r.matching) or '-':<40}"
                   f"{nearest:<9}{sum(r.cases.values()):>7}{r.seconds:>9.1f}")
    for r in results:
        m = r.counterexample
        if r.verdict != "conforms" and m is not None:
            out.append(f"{r.target}: smallest counterexample (ties={m.ties}):")
            out.extend(mismatch_lines(m, indent="  "))
        out.extend(f"{r.target}:{line}" for line in _failure_lines(r))
    return "\n".join(out)
