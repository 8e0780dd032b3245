"""Planted bugs in spec/line.py make a RECORDED lemma fail, not only a test.

Each mutant is a textual edit of ``spec/line.py`` itself, executed as a copy of
the module; its functions replace the spec's for the duration of the test, so
the registry's lemmas (which evaluate ``voxline.spec.line``'s functions on z3
terms) run on the mutated spec. Every mutant must turn at least one named,
committed lemma from its recorded verdict to another one, and the unmutated
spec must give the recorded verdicts.
"""

from __future__ import annotations

import json
import types
from pathlib import Path

import pytest

from tests.proofs_extra import need

need("z3")

from voxline.proofs import model, registry, runner  # noqa: E402

SOURCE = Path(model.spec_line.__file__).read_text(encoding="utf-8")
ARTIFACTS = Path(registry.__file__).parent / "artifacts"
SHARED = ("tie_goes_down", "numerator", "nearest", "rounded")

#: name -> (the text replaced, its replacement, lemmas that must change verdict)
MUTANTS = {
    "halves swapped": (
        "toward = select(2 * i < n, start, end)",
        "toward = select(2 * i < n, end, start)",
        ["frame-is-spec-symmetric"],
    ),
    "middle up": (
        "return select(2 * i == n, True, toward <= lower)",
        "return select(2 * i == n, False, toward <= lower)",
        ["world-middle", "frame-is-spec-symmetric"],
    ),
    "a tie flipped only for n >= 10": (
        "    at_tie = select(goes_down, lower, lower + 1)",
        "    at_tie = select(goes_down, lower, lower + 1)\n"
        "    at_tie = select(n >= 10, select(goes_down, lower + 1, lower), at_tie)",
        ["world-middle", "frame-is-spec-floor"],
    ),
    "even wrong only for |lower| >= 2**40": (
        'return lower % 2 == 0  # "even"',
        'return select(lower < 2**40, select(lower > -(2**40), lower % 2 == 0, '
        'lower % 2 == 1), lower % 2 == 1)',
        ["translation-even"],
    ),
}


def mutated(name: str) -> types.ModuleType:
    old, new, _ = MUTANTS[name]
    assert SOURCE.count(old) == 1, f"mutant {name!r} no longer applies to spec/line.py"
    module = types.ModuleType("voxline.spec._mutant")
    module.__package__ = "voxline.spec"
    exec(compile(SOURCE.replace(old, new), "spec/line.py (mutated)", "exec"), module.__dict__)
    return module


def verdict(name: str) -> str:
    return runner.check(registry.BY_NAME[name], None)[0]["verdict"]


def recorded(name: str) -> str:
    return json.loads((ARTIFACTS / f"{name}.json").read_text(encoding="utf-8"))["verdict"]


@pytest.mark.parametrize("mutant", list(MUTANTS))
def test_a_planted_spec_bug_makes_a_recorded_lemma_fail(mutant, monkeypatch):
    module = mutated(mutant)
    for function in SHARED:
        monkeypatch.setattr(model.spec_line, function, getattr(module, function))
    lemmas = MUTANTS[mutant][2]
    changed = [name for name in lemmas if verdict(name) != recorded(name)]
    assert changed == lemmas, f"{mutant}: {set(lemmas) - set(changed)} kept their verdict"


def test_the_unmutated_spec_keeps_the_recorded_verdicts():
    for name in sorted({n for *_, names in MUTANTS.values() for n in names}):
        assert verdict(name) == recorded(name) == registry.BY_NAME[name].expected


def test_the_mutants_are_wrong_on_concrete_lines_too():
    """Sanity: each mutant really changes the spec somewhere (so the lemma is right to fail)."""
    cases = {
        "halves swapped": ((0, 0), (6, 3), "symmetric"),
        "middle up": ((0, 0), (2, 1), "symmetric"),
        "a tie flipped only for n >= 10": ((0, 0), (10, 5), "symmetric"),
        "even wrong only for |lower| >= 2**40": ((0, 2**41), (4, 2**41 + 2), "even"),
    }
    for mutant, (p, q, ties) in cases.items():
        module = mutated(mutant)
        assert module.line(p, q, ties=ties) != model.spec_line.line(p, q, ties=ties), mutant
