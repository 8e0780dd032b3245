"""Coq generated from spec/line.py: the committed proofs/coq/Spec.v is the translation of the
spec as it is, a change of the spec changes it, and constructs outside the subset are refused.

``make test-coq`` compiles it, proves Spec.coordinate (symmetric) equal to Symmetry.v's
(SpecLink.v), proves the whole-line theorem voxline_symmetric_line over it (SpecLine.v)
and runs it on 10**4 inputs against Python (Compute.v).
"""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest
from voxline.proofs import coq_gen, plants

SPEC = Path(importlib.import_module("voxline.spec.line").__file__).read_text(encoding="utf-8")


def test_the_committed_coq_is_the_translation_of_the_spec():
    assert coq_gen.TARGET.read_text(encoding="utf-8") == coq_gen.translate(SPEC), \
        "proofs/coq/Spec.v is stale: run python -m voxline.proofs.coq_gen"


@pytest.mark.parametrize("name", ["coordinate divides numerator + 1",
                                  "tie_goes_down: ceil goes down",
                                  "numerator: a * n written n * a"])
def test_a_spec_change_changes_the_coq_text(name):
    plant = plants.BY_NAME[name]
    assert coq_gen.translate(SPEC.replace(plant.old, plant.new)) != coq_gen.translate(SPEC)


def test_a_construct_outside_the_subset_is_refused():
    changed = SPEC.replace("    return a * n + i * (b - a)", "    return a * n + i * (b - a) // 1")
    with pytest.raises(coq_gen.Untranslatable, match="numerator"):
        coq_gen.translate(changed)


def test_the_compute_inputs_are_in_the_spec_domain_and_cover_every_policy():
    inputs = coq_gen.compute_inputs(2000, 18)
    assert all(n >= 1 and abs(b - a) <= n and 0 <= i <= n for a, b, i, n, _ in inputs)
    assert {t for *_, t in inputs} == set(coq_gen.CONSTRUCTORS)
    assert any(n > 12 for *_, n, _ in inputs) and any(2 * i == n for _, _, i, n, _ in inputs)


def test_the_compute_file_states_pythons_hash():
    text = coq_gen.compute_file(50, 7)
    assert f"run 50 7 0 = {coq_gen.compute_hash(50, 7)}." in text


INPUTS = Path(importlib.import_module("voxline.spec.inputs").__file__).read_text(encoding="utf-8")


def test_the_whole_voxel_and_n_are_translated_for_the_line_theorem():
    text = coq_gen.translate(SPEC, INPUTS)
    assert "Definition chebyshev_length (p : list Z) (q : list Z) : Z :=\n  fold_left" in text
    assert "Definition voxel_ (p : list Z) (q : list Z) (i : Z) (n : Z) (ties : ties) : " \
           "list Z :=" in text
    assert "(map (fun '(a, b) => (coordinate a b i n ties)) (combine p q))" in text


@pytest.mark.parametrize("name", ["chebyshev_length: the last axis's distance",
                                  "distance: |b - a| as a - b"])
def test_a_change_of_n_changes_the_coq_text(name):
    plant = plants.BY_NAME[name]
    assert coq_gen.translate(SPEC, INPUTS.replace(plant.old, plant.new)) \
        != coq_gen.translate(SPEC, INPUTS)


def test_a_zip_without_strict_is_refused():
    changed = SPEC.replace("for a, b in zip(p, q, strict=True))", "for a, b in zip(p, q))")
    with pytest.raises(coq_gen.Untranslatable, match="rounded_voxel"):
        coq_gen.translate(changed, INPUTS)


def test_the_voxel_compute_inputs_cover_every_dimension_policy_and_the_one_voxel_line():
    inputs = coq_gen.voxel_inputs(2000, 18)
    assert {len(p) for p, *_ in inputs} == {1, 2, 3, 4}
    assert {t for *_, t in inputs} == set(coq_gen.CONSTRUCTORS)
    assert any(p == q for p, q, _, _ in inputs) and all(len(p) == len(q) for p, q, _, _ in inputs)


def test_the_compute_file_states_pythons_voxel_hash():
    text = coq_gen.compute_file(50, 7)
    assert f"run_voxels 50 7 0 = {coq_gen.voxel_hash(50, 7)}." in text
