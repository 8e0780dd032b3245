"""The real-endpoint mutation table (``voxline.proofs.real_plants``): every planted bug in
``spec/real.py`` / ``spec/real_walk.py`` turns its lemma ``sat`` and changes a traversal;
the meaning-preserving edit changes neither.

``make test`` runs two bugs and the neutral edit; ``VOXLINE_PLANTS=all`` (``make
test-plants``) runs the whole table.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from tests.proofs_extra import need

need("z3")

from voxline.proofs import plants, real_plants, registry, verify  # noqa: E402

ALL = os.environ.get("VOXLINE_PLANTS") == "all"
ARTIFACTS = Path(plants.__file__).parent / "artifacts"
QUICK = ("real_walk axis_crossings: a still axis starts at floor(p_k)",
         "real tie_goes_down symmetric: toward p after the middle too")
BUGS = [p.name for p in real_plants.BUGS] if ALL else list(QUICK)
NEUTRAL = [p.name for p in real_plants.NEUTRAL]


def test_every_bug_names_a_recorded_unsat_lemma_of_the_real_groups():
    assert set(QUICK) <= set(real_plants.BY_NAME)
    for plant in real_plants.BUGS:
        record = json.loads((ARTIFACTS / f"{plant.lemma}.json").read_text(encoding="utf-8"))
        assert record["verdict"] == record["expected"] == "unsat"
        assert plant.lemma.startswith("real-")


@pytest.mark.parametrize("name", BUGS)
def test_a_planted_bug_turns_its_lemma_sat(name):
    plant = real_plants.BY_NAME[name]
    with plants.planted(plant):
        verdict = verify.redecide(registry.BY_NAME[plant.lemma], None)
    assert verdict == "sat", f"{name}: {plant.lemma} is {verdict} on the planted code"


@pytest.mark.parametrize("name", BUGS)
def test_a_planted_bug_changes_a_traversal(name):
    assert real_plants.changes_a_traversal(real_plants.BY_NAME[name], reach=1)


@pytest.mark.parametrize("name", NEUTRAL)
def test_a_meaning_preserving_edit_keeps_every_traversal_and_verdict(name):
    plant = real_plants.BY_NAME[name]
    assert not real_plants.changes_a_traversal(plant, reach=4 if ALL else 2)
    lemmas = tuple(lemma for lemma in registry.LEMMAS if lemma.name.startswith("real-"))
    found = plants.verdicts(plant, lemmas if ALL else tuple(
        registry.BY_NAME[n] for n in ("real-symmetry-ends", "real-reversal-symmetric")))
    assert found, f"{name} changes no lemma's text: it tests nothing"
    wrong = {lemma: v for lemma, v in found.items() if v != registry.BY_NAME[lemma].expected}
    assert not wrong, f"{name} changed these verdicts: {wrong}"
