"""Planted bugs in the loops of fast/spans.py and reference/kaufman.py turn a RECORDED lemma sat.

Each mutant is a textual edit of the module's source, executed as a copy of
the module; its functions replace the module's for the duration of the test,
so the lemmas (which evaluate ``voxline.fast.spans``' and
``voxline.reference.kaufman``'s functions on z3 terms) run on the mutant. Each
mutant must make its named lemma ``sat`` (a counterexample to the recorded
``unsat``), and must really be wrong: the mutated module gives a wrong line
on some small segment. The proof's model of the list ``c`` (one free index)
is checked against Python's list writes.
"""

from __future__ import annotations

import json
import types
from pathlib import Path

import pytest

from tests.proofs_extra import need

need("z3")

import z3  # noqa: E402
from voxline.fast import spans  # noqa: E402
from voxline.proofs import registry, runner, spans_loop  # noqa: E402
from voxline.reference import kaufman  # noqa: E402

from voxline import spec  # noqa: E402

ARTIFACTS = Path(registry.__file__).parent / "artifacts"

#: name -> (module, the text replaced, its replacement, the lemma that must turn sat)
MUTANTS = {
    "double-step hand-over one turn late": (
        spans, "    return y + 1 < axis.half", "    return y < axis.half",
        "fast-loop-double-end"),
    "double pass hands over the state in between": (
        spans, "    return y + 2, q2, rem2", "    return y + 2, q1, rem1",
        "fast-loop-double-end"),
    "mirror written one index off": (
        spans, "    write(axis.e - 1 - y, mirror(", "    write(axis.e - y, mirror(",
        "fast-loop-single-end"),
    "odd middle skipped": (
        spans, "    return axis.e % 2 == 1", "    return axis.e < 0",
        "fast-loop-exit-symmetric"),
    "odd middle placed from the next state": (
        spans, "    write(axis.half, change_point(q, rem,",
        "    q, rem = span_step(q, rem, axis.inc.a, axis.inc.b, axis.inc.two_e)\n"
        "    write(axis.half, change_point(q, rem,",
        "fast-loop-exit-symmetric"),
    "wrong initial err": (
        kaufman, "    return two_e - n\n", "    return two_e - n + 1\n",
        "kaufman-induction-floor"),
    "even reads the parity of y, not of the coordinate": (
        kaufman, "coordinate % 2 == 1)", "y % 2 == 1)", "kaufman-induction-even"),
}


def mutated(name: str) -> types.ModuleType:
    module, old, new, _ = MUTANTS[name]
    source = Path(module.__file__).read_text(encoding="utf-8")
    assert source.count(old) == 1, f"mutant {name!r} no longer applies to {module.__name__}"
    copy = types.ModuleType(f"{module.__name__}_mutant")
    copy.__package__ = module.__package__
    exec(compile(source.replace(old, new), f"{module.__file__} (mutated)", "exec"), copy.__dict__)
    return copy


def recorded(name: str) -> str:
    return json.loads((ARTIFACTS / f"{name}.json").read_text(encoding="utf-8"))["verdict"]


@pytest.mark.parametrize("mutant", list(MUTANTS))
def test_a_planted_loop_bug_turns_its_recorded_lemma_sat(mutant, monkeypatch):
    module, _, _, lemma = MUTANTS[mutant]
    copy = mutated(mutant)
    for name, value in vars(copy).items():  # functions, and tables such as spans.ACTIONS
        if not name.startswith("__") and hasattr(module, name):
            monkeypatch.setattr(module, name, value)
    assert recorded(lemma) == "unsat"
    record, _ = runner.check(registry.BY_NAME[lemma], None)
    assert record["verdict"] == "sat", f"{mutant}: {lemma} is {record['verdict']}"


def _wrong_somewhere(copy: types.ModuleType, module: types.ModuleType) -> bool:
    for n in range(2, 13):
        for e in range(1, n + 1):
            for start, s in ((0, 1), (1, 1), (0, -1), (1, -1)):
                p, q = (0, start), (n, start + s * e)
                for ties in spec.TIES:
                    want = [v[1] - start for v in spec.line(p, q, ties=ties)]
                    if module is kaufman:
                        got = [v[1] - start for v in copy.line(p, q, ties=ties)]
                    elif e == n:
                        continue
                    else:
                        try:
                            c = copy.change_points(n, e, ties, s < 0, start % 2)
                        except IndexError:
                            return True
                        got = [s * sum(1 for cy in c if cy <= j) for j in range(n + 1)]
                    if got != want:
                        return True
    return False


@pytest.mark.parametrize("mutant", list(MUTANTS))
def test_each_loop_mutant_is_wrong_on_a_small_line(mutant):
    module = MUTANTS[mutant][0]
    assert _wrong_somewhere(mutated(mutant), module), f"{mutant} changes no small line"


def test_the_proofs_cell_is_the_codes_list_at_every_index():
    """The lemmas see ``c`` at one index: last write wins, and writes are counted."""
    for n, e, ties in ((9, 5, "symmetric"), (12, 7, "even"), (10, 4, "start"), (8, 1, "end")):
        for k in range(-1, e + 1):
            c, counts = [0] * e, [0] * e
            cell = spans_loop.Cell(z3.IntVal(k), z3.IntVal(0), z3.IntVal(0))

            def write(index, value, c=c, counts=counts, cell=cell):
                c[index] = value
                counts[index] += 1
                cell.write(z3.IntVal(index), z3.IntVal(value))

            _run_change_points(n, e, ties, write)
            named = [(a, b) if z3.is_const(a) and not z3.is_int_value(a) else (b, a)
                     for a, b in (eq.children() for eq in cell.names)]  # w_i == the value
            value, count = (z3.simplify(z3.substitute(t, *named)).as_long()
                            for t in (cell.value, cell.count))
            want = (c[k], counts[k]) if 0 <= k < e else (0, 0)
            assert (value, count) == want, (n, e, ties, k)
            if 0 <= k < e:
                assert counts[k] == 1 and c == spans.change_points(n, e, ties, False, 0)


def test_the_proofs_cell_counts_a_second_write_and_keeps_the_last_value():
    cell = spans_loop.Cell(z3.IntVal(3), z3.IntVal(0), z3.IntVal(0))
    for index, value in ((3, 7), (2, 8), (3, 9)):
        cell.write(z3.IntVal(index), z3.IntVal(value))
    solver = z3.Solver()
    solver.add(*cell.names, z3.Not(z3.And(cell.value == 9, cell.count == 2)))
    assert solver.check() == z3.unsat


def _run_change_points(n: int, e: int, ties: str, write) -> None:
    """change_points' own control flow (``spans.fill``), with ``write`` for ``c.__setitem__``."""
    spans.fill(spans.span_axis(n, e, ties, False, 0), True, write)


def test_the_proofs_span_axis_is_the_codes():
    ax_terms, facts = spans_loop.span_axis("even", spans_loop.axis())
    for n, e in ((2, 1), (7, 3), (10, 4), (10**12 + 7, 10**9 + 3)):
        code = spans.span_axis(n, e, "even", True, 1)
        divisions = {"a": divmod(n, e), "a2": divmod(2 * n, e), "a4": divmod(4 * n, 2 * e)}
        pairs = [(ax_terms.n, z3.IntVal(n)), (ax_terms.e, z3.IntVal(e))]
        for quotient, remainder in (("a", "r"), ("a2", "r2"), ("a4", "r4")):
            pairs += [(z3.Int(quotient), z3.IntVal(divisions[quotient][0])),
                      (z3.Int(remainder), z3.IntVal(divisions[quotient][1]))]
        assert all(z3.is_true(z3.simplify(z3.substitute(f, *pairs))) for f in facts), (n, e)
        value = z3.simplify(z3.substitute(ax_terms.half, *pairs)).as_long()
        assert value == code.half == e // 2
        assert [z3.simplify(z3.substitute(t, *pairs)).as_long() for t in ax_terms.inc] \
            == list(code.inc)
