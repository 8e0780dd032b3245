"""``voxline.testing.assert_conforms(endpoints="float64")``: a function on float endpoints."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from voxline.conformance.checker import Options
from voxline.conformance.real_check import RealCheck, RealResult
from voxline.conformance.real_report import counterexample_lines, verdict_text
from voxline.conformance.targets import FunctionTarget


def describe_failure(r: RealResult) -> str:
    """The verdict, the first failures and the smallest counterexample, as text."""
    lines = [f"{r.target} {verdict_text(r)} (family {r.family}, dimension {r.options.dim})"]
    lines.extend(f"failure p {f.p} q {f.q}: {f.message}" for f in r.errors)
    m = r.counterexample
    if m is not None:
        lines.append(f"smallest counterexample found for {m.policy}:")
        lines.extend(counterexample_lines(m, indent="  "))
    if r.nondeterministic is not None:
        n = r.nondeterministic
        lines.append(f"nondeterministic: p {n.p} q {n.q} answered {n.first!r:.80} "
                     f"then {n.second!r:.80}")
    return "\n".join(lines)


def assert_real(func: Callable[[Any, Any], Any], *, family: str, policy: str, dim: int,
                examples: int) -> None:
    """Run the float vectors, the dyadic grids and near-ties, and ``examples`` fuzzed
    requests of each kind on ``func(p, q)`` (tuples of ``float``); raise
    ``AssertionError`` with the smallest counterexample unless every answer is the
    exact spec's for real endpoints under ``policy``."""
    options = Options(dim=dim, modes=("vectors", "ties", "fuzz"), max_length=64,
                      examples=examples)
    name = getattr(func, "__qualname__", repr(func))
    result = RealCheck(FunctionTarget(func, name), options, family, policy).run()
    if result.verdict != "conforms":
        raise AssertionError(describe_failure(result))
