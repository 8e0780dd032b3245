"""The mutation suite (voxline.proofs.plants): every planted bug turns a LEMMA sat.

A bug planted in a function the proofs evaluate must make its named lemma
``sat`` when the lemma is built from the planted code, and must change some
line (so the lemma is right to fail); an edit that keeps the meaning must
leave every lemma whose query text it changes with its expected verdict.

``make test`` runs the four plants of issue 18, two walk plants, one in
``change_points``' control flow and one meaning-preserving edit;
``VOXLINE_PLANTS=all`` (``make test-plants``) runs the whole table, and the
meaning-preserving edits against every lemma.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from tests.proofs_extra import need

need("z3")

from voxline.proofs import plants, registry, verify  # noqa: E402

ALL = os.environ.get("VOXLINE_PLANTS") == "all"
ARTIFACTS = Path(plants.__file__).parent / "artifacts"
#: the plants of issue 18, run by every make test
ISSUE = ("coordinate divides numerator + 1",
         "rounded_voxel: coordinate 2 of 3D lines rounded with floor",
         "kaufman set-up: n_odd is n % 2 == 0",
         "first_state: (n - 1) % (2e)")
#: two walk plants (issue 19), one in the spec's corner rule, one in the reference's loop
WALK = ("corners increasing: the midpoint moves low axes first",
        "amanatides_woo advance: tMax steps by 2 tDelta")
#: one plant in change_points' control flow (issue 18: evaluated since session 6)
CONTROL = ("change_points' control flow: a double pass under the single-step guard",)
BUGS = [p.name for p in plants.BUGS] if ALL else [*ISSUE, *WALK, *CONTROL]
NEUTRAL = ([p.name for p in plants.NEUTRAL] if ALL
           else ["kaufman direction: b > a written b >= a (only moving axes read it)"])


def test_the_table_has_the_issues_plants_ten_more_and_a_neutral_edit():
    assert set(ISSUE) | set(WALK) | set(CONTROL) <= set(plants.BY_NAME)
    walk_modules = {"voxline.spec.crossings", "voxline.spec.corners",
                    "voxline.reference.amanatides_woo"}
    assert {p.module for p in plants.BUGS} >= walk_modules
    assert len(plants.BUGS) >= len(ISSUE) + 10
    assert "numerator: a * n written n * a" in plants.BY_NAME
    assert all(p.lemma in registry.BY_NAME for p in plants.BUGS)


@pytest.mark.parametrize("name", BUGS)
def test_a_planted_bug_turns_its_lemma_sat(name):
    plant = plants.BY_NAME[name]
    record = json.loads((ARTIFACTS / f"{plant.lemma}.json").read_text(encoding="utf-8"))
    assert record["verdict"] == registry.BY_NAME[plant.lemma].expected == "unsat"
    with plants.planted(plant):
        verdict = verify.redecide(registry.BY_NAME[plant.lemma], None)
    assert verdict == "sat", f"{name}: {plant.lemma} is {verdict} on the planted code"


@pytest.mark.parametrize("name", BUGS)
def test_a_planted_bug_changes_a_line(name):
    assert plants.wrong_somewhere(plants.BY_NAME[name]), f"{name} changes no line it is run on"


@pytest.mark.parametrize("name", NEUTRAL)
def test_a_meaning_preserving_edit_keeps_every_verdict(name):
    plant = plants.BY_NAME[name]
    assert not plants.wrong_somewhere(plant)
    lemmas = registry.LEMMAS if ALL else tuple(
        registry.BY_NAME[n] for n in ("kaufman-split", "kaufman-induction-symmetric",
                                      "kaufman-loop-symmetric"))
    found = plants.verdicts(plant, lemmas)
    assert found, f"{name} changes no lemma's text: it tests nothing"
    wrong = {lemma: v for lemma, v in found.items() if v != registry.BY_NAME[lemma].expected}
    assert not wrong, f"{name} changed these verdicts: {wrong}"


def test_a_plant_is_undone_after_its_block():
    plant = plants.BY_NAME["kaufman set-up: n_odd is n % 2 == 0"]
    from voxline.reference import kaufman

    original = kaufman.schedule
    with plants.planted(plant):
        assert kaufman.schedule is not original and kaufman.schedule(4) == (2, True)
    assert kaufman.schedule is original and kaufman.schedule(4) == (2, False)


def test_proofs_readme_has_the_plant_table():
    readme = (Path(plants.__file__).parent / "README.md").read_text(encoding="utf-8")
    for plant in plants.PLANTS:
        row = next((line for line in readme.splitlines() if line.startswith(f"| {plant.name} (")),
                   None)
        assert row is not None, f"proofs/README.md has no row for {plant.name!r}"
        assert (f"`{plant.lemma}`" if plant.lemma else "meaning-preserving") in row
