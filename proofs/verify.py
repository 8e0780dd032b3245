"""Re-check a committed record without rewriting it (``voxline prove --verify``).

For one lemma and a directory of records: the ``.smt2`` hashes to the record's
``smt2_sha256``; regenerating it from the code gives the same bytes (so the
statement, the goal and the query come from the code as it is now); the file
sets its logic and ends with the negated goal; z3 (and cvc5 where the record
has its verdict and it is installed) gives the recorded verdict; an ``unsat``
record's vacuity witness satisfies the hypotheses. A lemma's cvc5 formulation
(``NAME.cvc5.smt2``) is checked the same way, plus the rule of its kind that
makes it the same claim (:func:`.reformulate.problem`) and z3's verdict on it.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import z3

from . import reformulate, runner
from .lemma import Lemma


def hypotheses_and_goal(text: str) -> tuple[list[z3.BoolRef], z3.BoolRef]:
    """The assertions of ``text`` but the last, and the last one (the negated goal)."""
    solver = z3.Solver()
    solver.from_string(text)
    assertions = list(solver.assertions())
    return assertions[:-1], assertions[-1]


def witness_holds(text: str, witness: dict[str, Any]) -> bool:
    """Whether the values of ``witness`` satisfy every hypothesis of ``text``."""
    hypotheses, _ = hypotheses_and_goal(text)
    solver = z3.Solver()
    solver.add(*hypotheses)
    for name, value in witness.items():
        const = z3.Bool(name) if isinstance(value, bool) else z3.Int(name)
        solver.add(const == value)
    return solver.check() == z3.sat


def counterexample_holds(lemma: Lemma, bound: int | None, text: str,
                         counterexample: dict[str, Any]) -> bool:
    """Whether the recorded values of the shown terms extend to a model of ``text``.

    ``text`` is the lemma's file (hypotheses and the negated claim), so ``True``
    means the record's counterexample is a real one. z3's default solver for
    nonlinear integer problems switches strategy on a timer, so on a loaded
    machine a fresh run may find another counterexample; this check does not
    depend on which one it finds.
    """
    with runner.fresh_context():
        shown = lemma.build(bound).shown
        if set(shown) != set(counterexample):
            return False
        solver = z3.Solver()
        solver.from_string(text)
        for label, term in shown.items():
            value = counterexample[label]
            solver.add(term == (z3.BoolVal(value) if isinstance(value, bool) else value))
        return solver.check() == z3.sat


def _text_problems(lemma: Lemma, record: dict[str, Any], text: str) -> list[str]:
    problems = []
    if runner.sha256(text) != record.get("smt2_sha256"):
        problems.append("the .smt2 does not hash to the record's smt2_sha256")
    with runner.fresh_context():
        query = lemma.build(record.get("bound"))
        fresh = runner.render(lemma, record.get("bound"), query)
        goal = runner.goal_text(query)
    if fresh != text:
        problems.append("regenerating the .smt2 from the code gives other text")
    if record.get("goal") != goal:
        problems.append("the record's goal is not the query's claim")
    if f"(set-logic {lemma.logic})" not in text:
        problems.append(f"the file does not set its logic {lemma.logic}")
    with runner.fresh_context():
        _, last = hypotheses_and_goal(text)
        negated = z3.Not(runner_goal(lemma, record.get("bound")))
        if not last.eq(negated) and z3.simplify(last).sexpr() != z3.simplify(negated).sexpr():
            problems.append("the last assertion is not the negated goal")
    return problems


def runner_goal(lemma: Lemma, bound: int | None) -> z3.BoolRef:
    """The lemma's claim, built in the current z3 context."""
    return lemma.build(bound).claim


def problems(lemma: Lemma, directory: Path, use_cvc5: bool = True,
             cvc5_unknown: bool = False) -> list[str]:
    """Everything wrong with the committed record of ``lemma`` in ``directory`` (empty: ok).

    cvc5 re-decides the files whose recorded cvc5 verdict is ``sat`` or
    ``unsat``; ``cvc5_unknown`` also re-decides the ``unknown`` ones (each costs
    its whole resource budget) and expects ``unknown`` again.
    """
    record_path, smt2_path = directory / f"{lemma.name}.json", directory / f"{lemma.name}.smt2"
    if not record_path.is_file() or not smt2_path.is_file():
        return [f"missing {record_path.name} or {smt2_path.name}"]
    record = json.loads(record_path.read_text(encoding="utf-8"))
    text = smt2_path.read_text(encoding="utf-8")
    found = _text_problems(lemma, record, text)
    if record.get("verdict") != lemma.expected:
        found.append(f"recorded z3 verdict {record.get('verdict')}, expected {lemma.expected}")
    with runner.fresh_context():
        verdict, _, _ = runner.decide(text, {}, record_rlimit(lemma, record), lemma.tactic)
    if verdict != record.get("verdict"):
        found.append(f"z3 now answers {verdict}, the record says {record.get('verdict')}")
    if lemma.expected == "unsat":
        witness = record.get("vacuity_witness")
        with runner.fresh_context():
            if not witness or not witness_holds(text, witness):
                found.append("no vacuity witness, or it does not satisfy the hypotheses")
    found += _formulation_problems(lemma, record, directory)
    if use_cvc5:
        found += _cvc5_rerun_problems(lemma, record, directory, cvc5_unknown)
    cvc5 = record.get("cvc5") or {}
    if lemma.cvc5 == "required" and cvc5.get("verdict") != lemma.expected:
        found.append(f"cvc5 verdict {cvc5.get('verdict')!r} recorded, expected {lemma.expected}")
    return found


def _formulation_problems(lemma: Lemma, record: dict[str, Any], directory: Path) -> list[str]:
    """The cvc5 formulation: present iff the lemma has one, hashed, regenerated, same claim."""
    cvc5 = record.get("cvc5") or {}
    bound = record.get("bound")
    if lemma.cvc5_form is None:
        if cvc5.get("formulation") != "original" or cvc5.get("smt2") != f"{lemma.name}.smt2":
            return ["the record names a cvc5 formulation the lemma does not have"]
        return []
    if cvc5.get("formulation") != lemma.cvc5_form.kind:
        return [f"the record's cvc5 formulation is {cvc5.get('formulation')!r}, the lemma's "
                f"is {lemma.cvc5_form.kind!r}"]
    path = directory / f"{lemma.name}.cvc5.smt2"
    if cvc5.get("smt2") != path.name or not path.is_file():
        return [f"missing {path.name}, the lemma's cvc5 formulation"]
    text = path.read_text(encoding="utf-8")
    found = []
    if runner.sha256(text) != cvc5.get("smt2_sha256"):
        found.append(f"{path.name} does not hash to the record's cvc5 smt2_sha256")
    if runner.cvc5_smt2_text(lemma, bound) != text:
        found.append(f"regenerating {path.name} from the code gives other text")
    with runner.fresh_context():
        same = reformulate.problem(lemma.cvc5_form.kind, lemma.build(bound),
                                   lemma.cvc5_form.build(bound))
        verdict, _, _ = runner.decide(text, {}, record_rlimit(lemma, record), lemma.tactic)
    if same:
        found.append(f"{path.name}: {same}")
    if not verdict == cvc5.get("z3_verdict") == lemma.expected:
        found.append(f"z3 answers {verdict} on {path.name}, the record says "
                     f"{cvc5.get('z3_verdict')}, expected {lemma.expected}")
    return found


def _cvc5_rerun_problems(lemma: Lemma, record: dict[str, Any], directory: Path,
                         cvc5_unknown: bool) -> list[str]:
    """cvc5 again on each file whose recorded verdict it can re-check (if installed)."""
    from . import cvc5_check

    cvc5 = record.get("cvc5") or {}
    if cvc5_check.version() is None:
        return []
    files = [(cvc5.get("smt2"), cvc5.get("verdict"))]
    if cvc5.get("formulation") != "original":
        files.append((f"{lemma.name}.smt2", cvc5.get("original_verdict")))
    found = []
    for name, recorded in files:
        if recorded not in ("sat", "unsat") and not (cvc5_unknown and recorded == "unknown"):
            continue
        path = directory / str(name)
        if not path.is_file():
            continue  # reported by the text checks
        again = cvc5_check.run(path.read_text(encoding="utf-8"),
                               cvc5.get("rlimit_per") or cvc5_check.RLIMIT)
        if again["verdict"] != recorded:
            found.append(f"cvc5 now answers {again['verdict']} on {name}, the record says "
                         f"{recorded}")
    return found


#: the problems a change of the code's text causes by itself (the committed file is then
#: another query than the code's; the code's query is re-decided to tell what it means)
TEXT_CHANGED = ("regenerating the .smt2 from the code gives other text",
                "the record's goal is not the query's claim",
                "the last assertion is not the negated goal",
                ".cvc5.smt2 from the code gives other text")

#: what :func:`classify` can say about one lemma
STATUSES = ("ok", "re-decided", "broken", "failed")


def _text_change(problem: str) -> bool:
    return any(problem.endswith(known) for known in TEXT_CHANGED)


def record_rlimit(lemma: Lemma, record: dict[str, Any]) -> int:
    """The z3 budget a record was decided under (an older record, which names a wall
    clock ``timeout_seconds`` instead, is re-checked under the lemma's budget)."""
    return record.get("z3_rlimit") or runner.rlimit_of(lemma)


def redecide(lemma: Lemma, bound: int | None, rlimit: int | None = None) -> str:
    """z3's verdict on the query the code builds now (not the committed file), under
    ``rlimit`` resource units (default: the lemma's budget)."""
    text = runner.smt2_text(lemma, bound)
    with runner.fresh_context():
        verdict, _, _ = runner.decide(text, {}, rlimit or runner.rlimit_of(lemma),
                                      lemma.tactic)
    return str(verdict)


def classify(lemma: Lemma, directory: Path, use_cvc5: bool = True,
             cvc5_unknown: bool = False) -> tuple[str, list[str]]:
    """``(status, messages)`` for the committed record of ``lemma`` against the code as it is.

    - ``ok``: every check of :func:`problems` passes;
    - ``re-decided``: the only problems are that the code now builds another text (a
      refactor, ``a * n`` written ``n * a``, ...): z3 decides the code's new query
      with the expected verdict, so the claim still holds and the record is stale
      (``make prove`` refreshes it);
    - ``broken``: the code's new query gets another verdict from z3: a claim broke;
    - ``failed``: the committed record itself is wrong (hash, verdict, witness, cvc5...).
    """
    found = problems(lemma, directory, use_cvc5, cvc5_unknown)
    if not found:
        return "ok", []
    if not all(_text_change(problem) for problem in found):
        return "failed", found
    record = json.loads((directory / f"{lemma.name}.json").read_text(encoding="utf-8"))
    verdict = redecide(lemma, record.get("bound"), record_rlimit(lemma, record))
    if verdict == lemma.expected:
        return "re-decided", [f"the code's query text changed; z3 re-decides it: {verdict}, "
                              f"as expected (the claim holds; the record is stale)"]
    return "broken", [f"the code's query text changed and z3 now answers {verdict}, "
                      f"expected {lemma.expected}: the claim no longer holds for the code"]
