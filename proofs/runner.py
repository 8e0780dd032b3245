"""Check a lemma: write its SMT-LIB2 text, have z3 decide that text, keep a record.

The text is built in a fixed order from named constants only, in a fresh z3
context (z3 names the shared subterms of its output after internal term ids,
which depend on everything built before in the same context), so the same
lemma at the same bound always gives the same bytes: the tests regenerate and
compare. The solver is handed the *text*, parsed back, not the Python terms:
the ``.smt2`` file is exactly what was checked, and the whole sequence (build,
print, parse, solve) runs in one fresh context, so a ``sat`` model does not
depend on what else the process checked before.
"""

from __future__ import annotations

import hashlib
import json
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import z3

from .lemma import REFORMULATIONS, Lemma, Query

SCHEMA = "voxline-proof-record/3"
#: z3's budget per query: ``rlimit``, a count of z3's own operations (the same count
#: for the same z3 build and text on any machine at any load, unlike a clock). Every
#: committed lemma is decided within it (proofs/README.md, "z3's budget").
Z3_RLIMIT = 200_000_000
#: the wall-clock net far above what the budget takes: a verdict it cuts (``unknown``,
#: reason ``timeout``) depends on the machine, and ``voxline prove`` says so.
#: (z3 5.4.1's Python API gives the reason ``canceled`` for the resource budget.)
WALL_NET_S = 3600.0
#: what ``check`` returns beside the stored record, for the run only (not written)
RUN_ONLY = ("seconds", "cvc5_text")


@contextmanager
def fresh_context() -> Iterator[None]:
    """Make z3's default context a new one for the duration (terms built inside use it).

    z3's Python API keeps its default context in ``z3.z3._main_ctx``; swapping
    it is the one use of a private name here (z3 is pinned in the proofs extra).
    """
    saved = z3.z3._main_ctx
    z3.z3._main_ctx = z3.Context()
    try:
        yield
    finally:
        z3.z3._main_ctx = saved


def bound_text(bound: int | None) -> str:
    """``unbounded`` or ``u <= N``: how the records and the table name a bound."""
    return "unbounded" if bound is None else f"u <= {bound}"


def smt2_text(lemma: Lemma, bound: int | None) -> str:
    """The exact SMT-LIB2 text of ``lemma`` at ``bound``, as :func:`check` writes it."""
    with fresh_context():
        return render(lemma, bound, lemma.build(bound))


def cvc5_smt2_text(lemma: Lemma, bound: int | None) -> str | None:
    """The text of ``lemma``'s cvc5 formulation (``NAME.cvc5.smt2``), or None if it has none."""
    if lemma.cvc5_form is None:
        return None
    with fresh_context():
        return render(lemma, bound, lemma.cvc5_form.build(bound), cvc5_form=True)


def render(lemma: Lemma, bound: int | None, query: Query, cvc5_form: bool = False) -> str:
    """The SMT-LIB2 text of ``query``: a comment header, ``(set-logic ...)``, the query.

    The last assertion is always ``(not claim)`` (:attr:`Query.assertions`);
    the header's ``goal`` line is that claim printed by z3, from the same term.
    ``cvc5_form``: the query is the lemma's cvc5 formulation, and the header
    says how it is the same claim.
    """
    solver = z3.Solver()
    solver.add(*query.assertions)
    header = [
        f"; voxline lemma {lemma.name} ({lemma.group})",
        f"; claim: {lemma.statement}",
        f"; formula: {lemma.formula}",
        f"; bound: {bound_text(bound)}",
        f"; world coordinates: {lemma.world}",
        f"; ties to: {lemma.ties_to}",
        f"; goal (the last assertion is its negation): {goal_text(query)}",
        f"; expected: {lemma.expected}"
        + (" (no counterexample: the claim holds)" if lemma.expected == "unsat"
           else " (a model is a counterexample: the claim is false)"),
    ]
    if cvc5_form and lemma.cvc5_form is not None:
        header[1:1] = [
            f"; the cvc5 formulation ({lemma.cvc5_form.kind}) of {lemma.name}.smt2: "
            f"{lemma.cvc5_form.note}",
            f"; why it is the same claim: {REFORMULATIONS[lemma.cvc5_form.kind]}",
        ]
    logic = lemma.logic
    if cvc5_form and lemma.cvc5_form is not None and lemma.cvc5_form.logic:
        logic = lemma.cvc5_form.logic
    return "\n".join(header) + f"\n(set-logic {logic})\n" + solver.to_smt2()


def goal_text(query: Query) -> str:
    """The claim as one line of SMT-LIB (what the record's ``goal`` field holds)."""
    return " ".join(query.claim.sexpr().split())


def sha256(text: str) -> str:
    """The hex SHA-256 of ``text`` encoded as UTF-8 (what the records store)."""
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _value(term: z3.ExprRef, model: z3.ModelRef) -> Any:
    value = model.eval(term, model_completion=True)
    if z3.is_int_value(value) or z3.is_bv_value(value):
        return value.as_long()
    if z3.is_true(value) or z3.is_false(value):
        return z3.is_true(value)
    return str(value)


def z3_solver(tactic: str | None) -> z3.Solver:
    """z3's default solver, or the solver of ``tactic`` (the record names which)."""
    return z3.Tactic(tactic).solver() if tactic else z3.Solver()


def z3_config(tactic: str | None) -> str:
    """How the record names the z3 configuration (and how to repeat it with the binary)."""
    if tactic:
        return (f"z3 {z3.get_full_version()} (z3.Tactic({tactic!r}).solver(); binary: "
                f"z3 tactic.default_tactic={tactic} FILE)")
    return f"z3 {z3.get_full_version()} (z3.Solver(), default tactic; binary: z3 FILE)"


def limited(solver: z3.Solver, rlimit: int, wall_s: float = WALL_NET_S) -> z3.Solver:
    """``solver`` with z3's resource budget ``rlimit`` and the wall-clock net ``wall_s``."""
    solver.set("rlimit", int(rlimit))
    solver.set("timeout", int(wall_s * 1000))
    return solver


def cut_by_net(reason: str | None) -> bool:
    """Whether an ``unknown`` was cut by the wall-clock net (machine-dependent, reason
    ``timeout``), not by the resource budget (``canceled``) or by z3's incompleteness."""
    return bool(reason) and "timeout" in reason


def decide(text: str, shown: dict[str, z3.ExprRef], rlimit: int = Z3_RLIMIT,
           tactic: str | None = None, wall_s: float = WALL_NET_S,
           ) -> tuple[str, dict[str, Any] | None, str]:
    """``(verdict, counterexample or None, reason if unknown)`` for ``text``.

    z3 stops at ``rlimit`` resource units (reason ``canceled``) or, as a net only,
    at ``wall_s`` seconds of wall clock. The counterexample gives the value of every
    term in ``shown`` in the model.
    """
    solver = limited(z3_solver(tactic), rlimit, wall_s)
    solver.from_string(text)
    verdict = str(solver.check())
    if verdict == "sat":
        model = solver.model()
        return verdict, {k: _value(t, model) for k, t in shown.items()}, ""
    return verdict, None, solver.reason_unknown() if verdict == "unknown" else ""


def witness(text: str, rlimit: int = Z3_RLIMIT,
            wall_s: float = WALL_NET_S) -> dict[str, Any] | None:
    """A model of the hypotheses alone (``text`` without its last assertion), or None.

    Stored in each ``unsat`` record: the hypotheses are satisfiable, so the
    ``unsat`` is not vacuous. The tests re-check it. Same budget as :func:`decide`.
    """
    solver = z3.Solver()
    solver.from_string(text)
    hypotheses = list(solver.assertions())[:-1]
    solver = limited(z3.Solver(), rlimit, wall_s)
    solver.add(*hypotheses)
    if solver.check() != z3.sat:
        return None
    model = solver.model()
    return {str(d): _value(d(), model) for d in sorted(model.decls(), key=str)
            if d.arity() == 0}


def check(lemma: Lemma, bound: int | None, rlimit: int | None = None,
          solvers: tuple[str, ...] = ("z3",), timeout_s: float | None = None,
          ) -> tuple[dict[str, Any], str]:
    """Run ``lemma`` at ``bound``; return its JSON record and the ``.smt2`` text.

    z3's budget is ``rlimit`` resource units (default: the lemma's own,
    :attr:`Lemma.z3_rlimit`, else :data:`Z3_RLIMIT`); ``timeout_s`` replaces the
    wall-clock net :data:`WALL_NET_S`. The record names both (``z3_rlimit``,
    ``z3_wall_clock_net_s``).

    ``solvers`` may add ``"cvc5"``: its verdict is recorded beside z3's
    (:mod:`.cvc5_check`), on ``NAME.smt2`` and on the lemma's cvc5
    formulation if it has one. The record holds no timing, so it is
    reproducible byte for byte; ``record["seconds"]`` (both solvers, the whole
    check) and ``record["cvc5_text"]`` (the formulation's text, or None) are set on
    the returned dict only.
    """
    budget = rlimit_of(lemma) if rlimit is None else int(rlimit)
    net = WALL_NET_S if timeout_s is None else float(timeout_s)
    with fresh_context():
        query = lemma.build(bound)
        text = render(lemma, bound, query)
        goal = goal_text(query)
        start = time.perf_counter()
        verdict, counterexample, reason = decide(text, query.shown, budget, lemma.tactic, net)
    vacuity = None
    if verdict == "unsat":
        # in a context of its own: after a long solve in the same context, z3's model of
        # the hypotheses varied from run to run (fast-loop-single-*), so the record did too
        with fresh_context():
            vacuity = witness(text, budget, net)
    record: dict[str, Any] = {
        "schema": SCHEMA,
        "lemma": lemma.name,
        "group": lemma.group,
        "statement": lemma.statement,
        "formula": lemma.formula,
        "policy": lemma.policy,
        "bound": bound,
        "bounds": bound_text(bound),
        "expected": lemma.expected,
        "verdict": verdict,
        "agrees": verdict == lemma.expected,
        "z3_rlimit": budget,
        "z3_wall_clock_net_s": net,
        "solver": z3_config(lemma.tactic),
        "z3_version": z3.get_full_version(),
        "z3_tactic": lemma.tactic,
        "logic": lemma.logic,
        "goal": goal,
        "vacuity_witness": vacuity,
        "smt2": f"{lemma.name}.smt2",
        "smt2_sha256": sha256(text),
        "counterexample": counterexample,
        "reason_unknown": reason or None,
        "world": lemma.world,
        "ties_to": lemma.ties_to,
        "recheck": f"voxline prove {lemma.name}"
        + ("" if bound is None else f" --bound {bound}")
        + f"   (or: z3 {lemma.name}.smt2)",
    }
    form_text = cvc5_smt2_text(lemma, bound)
    record["cvc5"] = cvc5_entry(lemma, text, form_text, budget, "cvc5" in solvers, net)
    record["cvc5_required"] = lemma.cvc5
    record_seconds = dict(record)
    record_seconds["seconds"] = round(time.perf_counter() - start, 3)
    record_seconds["cvc5_text"] = form_text
    return record_seconds, text


def rlimit_of(lemma: Lemma) -> int:
    """The z3 budget of ``lemma``'s files: its own ``z3_rlimit``, else :data:`Z3_RLIMIT`."""
    return Z3_RLIMIT if lemma.z3_rlimit is None else lemma.z3_rlimit


def cvc5_entry(lemma: Lemma, text: str, form_text: str | None, z3_rlimit: int,
               asked: bool, wall_s: float = WALL_NET_S) -> dict[str, Any]:
    """The record's ``cvc5`` entry: cvc5 on ``NAME.smt2``, and on its cvc5 formulation.

    ``verdict`` is cvc5's answer on the file named by ``smt2``: the formulation
    when the lemma has one (z3's verdict on it is ``z3_verdict``), else the
    original; ``original_verdict`` is always cvc5's answer on ``NAME.smt2``.
    """
    from . import cvc5_check

    rlimit = lemma.cvc5_rlimit or cvc5_check.RLIMIT
    form = lemma.cvc5_form
    entry: dict[str, Any] = {
        "version": cvc5_check.version(), "rlimit_per": rlimit,
        "verdict": "not run", "reason": None,
        "formulation": "original" if form is None else form.kind,
        "smt2": f"{lemma.name}.smt2" if form is None else f"{lemma.name}.cvc5.smt2",
        "smt2_sha256": sha256(text if form_text is None else form_text),
        "note": None if form is None else form.note,
        "z3_verdict": None,
        "original_verdict": "not run", "original_reason": None,
    }
    if form_text is not None:
        with fresh_context():
            entry["z3_verdict"] = decide(form_text, {}, z3_rlimit, lemma.tactic, wall_s)[0]
    if entry["version"] is None or not asked:
        entry["reason"] = entry["original_reason"] = (
            "cvc5 is not installed (pip install 'voxline[proofs]')"
            if entry["version"] is None else "cvc5 not requested (--no-cvc5)")
        return entry
    original = cvc5_check.run(text, rlimit)
    entry["original_verdict"], entry["original_reason"] = original["verdict"], original["reason"]
    decided = original if form_text is None else cvc5_check.run(form_text, rlimit)
    entry["verdict"], entry["reason"] = decided["verdict"], decided["reason"]
    return entry


#: the cvc5 entry's fields a run carries over from the previous record (``--keep-cvc5``)
CVC5_CARRIED = ("verdict", "reason", "original_verdict", "original_reason")


def carry_cvc5(record: dict[str, Any], old: dict[str, Any] | None) -> bool:
    """Copy cvc5's verdicts from the previous record ``old`` into ``record`` (a z3-only
    run), where cvc5 decided the very same texts under the same budget and version.

    cvc5 stops at a resource budget, so its verdict on the same bytes is the same
    (``tests/test_proofs_cvc5.py`` re-runs it): only z3 is re-decided. True if copied;
    otherwise the entry stays "not run".
    """
    if not old or "cvc5" not in old:
        return False
    new_entry, old_entry = record["cvc5"], old["cvc5"]
    same = (old.get("smt2_sha256") == record["smt2_sha256"]
            and all(old_entry.get(k) == new_entry.get(k)
                    for k in ("version", "rlimit_per", "smt2", "smt2_sha256", "formulation"))
            and old_entry.get("verdict") not in (None, "not run"))
    if same:
        new_entry.update({k: old_entry.get(k) for k in CVC5_CARRIED})
    return same


def stored(record: dict[str, Any]) -> dict[str, Any]:
    """The record as written: without the run's ``seconds`` (timings vary run to run).

    Nor the text of the cvc5 formulation, which :func:`write` puts in its own file.
    """
    return {k: v for k, v in record.items() if k not in RUN_ONLY}


def record_text(record: dict[str, Any]) -> str:
    """The JSON text of a record as written (no timing: reproducible byte for byte)."""
    return json.dumps(stored(record), indent=2, sort_keys=False) + "\n"


def write(record: dict[str, Any], text: str, out: Path) -> None:
    """Write ``NAME.smt2`` and ``NAME.json`` into the existing directory ``out``, atomically.

    With a cvc5 formulation, ``NAME.cvc5.smt2`` too. The files are one set
    (:func:`voxline.files.write_set`: every file complete, then a journal, then
    the renames): a failed write leaves the old files intact, an interrupted one
    is finished by the next write into ``out``.
    """
    from voxline.files import write_set
    texts = {record["smt2"]: text}
    if record.get("cvc5_text") is not None:
        texts[record["cvc5"]["smt2"]] = record["cvc5_text"]
    texts[f"{record['lemma']}.json"] = record_text(record)
    write_set(out, texts)  # a lemma's files as one set: never a record of another query
