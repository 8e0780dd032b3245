"""A family check's result as one screen of text and as a JSON report."""

from __future__ import annotations

from typing import Any

from voxline.conformance import report
from voxline.conformance.checker import MODES
from voxline.conformance.family import Counterexample, FamilyResult, Property
from voxline.conformance.traversal_oracle import SAME_IN_2D


def policy_name(r: FamilyResult, c: str) -> str:
    """``walk corners=xyz`` (with the other 2D names of the same order), or ``supercover``."""
    if r.family == "supercover":
        return "supercover"
    same = SAME_IN_2D.get(c) if r.options.dim == 2 else None
    return f"walk corners={c}" + (f" (= {', '.join(same)} in 2D)" if same else "")


def verdict_text(r: FamilyResult) -> str:
    """One line: the verdict, the domain and the coverage."""
    where = f" (domain {r.options.domain.name}; {report.coverage_text(r)})"  # type: ignore[arg-type]
    if r.verdict == "error":
        if r.unavailable:
            return f"ERROR: the target cannot be run: {r.unavailable}"
        return f"ERROR: the target never answered ({r.failed} requests failed)"
    failed = f": the target failed on {r.failed} request(s)" if r.failed else ""
    if r.nondeterministic is not None:
        failed += ": NONDETERMINISTIC (an answer changed when asked again)"
    if r.verdict == "conforms":
        names = r.matching if r.corners == "auto" else [r.corners]
        return "CONFORMS to " + ", ".join(policy_name(r, c) for c in names) + where
    what = ("the supercover" if r.family == "supercover" else
            "any corner policy of the walk" if r.corners == "auto" else
            policy_name(r, r.corners))
    return f"DOES NOT CONFORM to {what}" + where + failed


def counterexample_lines(m: Counterexample, indent: str = "") -> list[str]:
    """p, q, the defect, then the expected and the received answer around it."""
    extra = "" if len(m.received) == len(m.expected) else (
        f" ({len(m.received)} voxels received, {len(m.expected)} expected)")
    return [f"{indent}p {report._point(m.p)}  q {report._point(m.q)}  "  # noqa: SLF001
            f"first differing index {m.index}{extra}",
            f"{indent}defect   {m.defect}",
            f"{indent}expected {report._voxels(m.expected, m.index)}",  # noqa: SLF001
            f"{indent}received {report._voxels(m.received, m.index)}"]  # noqa: SLF001


def _property_text(prop: Property) -> str:
    if prop.holds is None:
        return "not checked"
    if prop.holds:
        return f"yes ({prop.checked} answers)"
    assert prop.broken is not None
    p, q, why = prop.broken
    return f"no: p {report._point(p)} q {report._point(q)}: {why}"  # noqa: SLF001


def _cases_text(r: FamilyResult) -> str:
    names = {"ties": "corners"}
    parts = [f"{names.get(m, m)} {r.cases[m]}" for m in MODES if m in r.options.modes]
    passages = ", ".join(f"{k.lower()} {r.corner_requests[k]}"
                         for k in ("Edge", "Vertex", "Midpoint") if r.corner_requests[k])
    return (f"{sum(r.cases.values())} segments ({', '.join(parts)}); corner passages: "
            f"{passages or 'none'}; {r.failed} failed requests; {r.seconds:.1f} s")


def text(r: FamilyResult) -> str:
    """The one-screen report."""
    o = r.options
    out = [f"voxline check {r.target}  (family {r.family}, dimension {o.dim}, "
           f"corners {r.corners})",
           f"domain      {o.domain.describe()}",
           f"cases       {_cases_text(r)}",
           *([f"corners     {r.corner_search}"] if r.corner_search else []),
           f"verdict     {verdict_text(r)}"]
    out.extend(report._failure_lines(r))  # type: ignore[arg-type]  # noqa: SLF001
    out.extend(report._nondeterminism_lines(r))  # type: ignore[arg-type]  # noqa: SLF001
    if r.stopped:
        out.append(f"stopped     {r.stopped}")
    out.append("")
    for c in r.scope:
        m = r.mismatches[c]
        status = "conforms" if m is None and r.compared[c] else (
            "no answer compared" if m is None else "does not conform")
        differ = f", {r.differing[c]} differ" if r.differing[c] else ""
        out.append(f"{policy_name(r, c):<24} {status} ({r.compared[c]} answers{differ})")
        if m is not None:
            out.extend(counterexample_lines(m, indent="    "))
    out.append("")
    for name, prop in r.properties.items():
        if r.family == "supercover" and name in ("face-connected", "1 + sum |d_k| voxels"):
            continue
        out.append(f"{name:<30} {_property_text(prop)}")
    out.append(f"{'deterministic':<30} {report._determinism_text(r)}")  # type: ignore[arg-type]  # noqa: SLF001
    out.append("")
    out.extend(report.coverage_table(r))  # type: ignore[arg-type]
    out.extend(f"note: {note}" for note in r.notes)
    return "\n".join(out)


def describe_failure(r: FamilyResult) -> str:
    """The failure of a non-conforming result, for an ``AssertionError`` message."""
    lines = [f"{r.target} {verdict_text(r)} (family {r.family}, dimension {r.options.dim})"]
    lines.extend(report._failure_lines(r))  # type: ignore[arg-type]  # noqa: SLF001
    m = r.counterexample
    if m is not None:
        lines.append(f"smallest counterexample found for {policy_name(r, m.policy)}:")
        lines.extend(counterexample_lines(m, indent="  "))
    lines.extend(report._nondeterminism_lines(r))  # type: ignore[arg-type]  # noqa: SLF001
    return "\n".join(lines)


def _json_of(m: Counterexample | None) -> dict[str, Any] | None:
    if m is None:
        return None
    return {"policy": m.policy, "p": list(m.p), "q": list(m.q), "index": m.index,
            "defect": m.defect, "expected": [list(v) for v in m.expected],
            "received": [list(v) for v in m.received]}


def as_json(r: FamilyResult) -> dict[str, Any]:
    """The JSON report: ``target``, ``family``, ``verdict``, ``matching_policies``, ..."""
    return {
        "target": r.target, "family": r.family, "dimension": r.options.dim,
        "corners": r.corners,
        "domain": {"name": r.options.domain.name, "bound": r.options.domain.bound},
        "verdict": r.verdict, "stopped": r.stopped or None,
        "matching_policies": r.matching,
        "policies": {c: {"conforms": (r.mismatches[c] is None) if r.compared[c] else None,
                         "compared": r.compared[c], "differing": r.differing[c],
                         "counterexample": _json_of(r.mismatches[c])} for c in r.scope},
        "counterexample": _json_of(r.counterexample),
        "properties": {name: {"holds": p.holds, "checked": p.checked,
                              "broken": None if p.broken is None else {
                                  "p": list(p.broken[0]), "q": list(p.broken[1]),
                                  "why": p.broken[2]}}
                       for name, p in r.properties.items()},
        "cases": {"total": sum(r.cases.values()), **{m: r.cases[m] for m in MODES},
                  "failed": r.failed, "outside_domain": r.outside,
                  "corner_passages": dict(r.corner_requests)},
        "corner_search": r.corner_search or None,
        "errors": [{"p": list(f.p), "q": list(f.q), "message": f.message} for f in r.errors],
        "deterministic": {"rechecked": r.rechecked,
                          "holds": None if not r.rechecked else r.nondeterministic is None},
        "coverage": report._coverage_json(r),  # type: ignore[arg-type]  # noqa: SLF001
        "notes": r.notes, "seconds": round(r.seconds, 3),
    }
