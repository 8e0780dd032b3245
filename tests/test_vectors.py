"""The shipped test vectors: a regeneration, valid against their schema, covering every flag."""

from __future__ import annotations

import json
from importlib import resources

import jsonschema
import pytest

from voxline import reference, spec
from voxline.cli import main
from voxline.conformance import geometry, vectors
from voxline.conformance.flags import NOTES, segment_flags

FILES = [*vectors.VALID_FILES.values(), vectors.NEAR_MISS_FILE]


@pytest.fixture(scope="module")
def docs():
    return {name: vectors.load(name) for name in FILES}


@pytest.mark.full  # make test-full: regenerating every group takes 15-20 s
def test_committed_files_equal_a_fresh_regeneration(tmp_path, capsys):
    assert main(["vectors", "--out", str(tmp_path)]) == 0
    written = sorted(p for p in tmp_path.iterdir() if p.name in FILES)  # (traversal files:
    assert [p.name for p in written] == sorted(FILES)                  # test_check_family_vectors)
    assert capsys.readouterr().out.split()[: len(FILES)] == [str(tmp_path / n) for n in FILES]
    for path in written:
        shipped = vectors.load(path.name)
        assert path.read_text(encoding="utf-8") == vectors.dumps(shipped), path.name
        committed = resources.files("voxline.spec") / "vectors" / path.name
        assert committed.read_text(encoding="utf-8") == path.read_text(encoding="utf-8"), (
            f"{path.name} differs from a regeneration: run `voxline vectors`")


@pytest.mark.parametrize("name", FILES)
def test_every_file_validates_against_the_shipped_schema(docs, name):
    schema = vectors.load(vectors.SCHEMA)
    jsonschema.Draft202012Validator.check_schema(schema)
    jsonschema.Draft202012Validator(schema).validate(docs[name])
    assert docs[name]["schema"] == vectors.SCHEMA


def test_the_schema_rejects_a_valid_group_holding_an_invalid_result(docs):
    small = {**docs["line_2d_test.json"], "testGroups": [
        {**docs["line_2d_test.json"]["testGroups"][0],
         "tests": docs["line_2d_test.json"]["testGroups"][0]["tests"][:3]}]}
    schema = vectors.load(vectors.SCHEMA)
    jsonschema.validate(small, schema)
    broken = json.loads(json.dumps(small))
    broken["testGroups"][0]["tests"][0]["result"] = "invalid"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(broken, schema)


@pytest.mark.parametrize("name", FILES)
def test_counts_ids_and_notes_are_consistent(docs, name):
    doc = docs[name]
    tests = [t for g in doc["testGroups"] for t in g["tests"]]
    assert doc["numberOfTests"] == len(tests)
    assert [t["tcId"] for t in tests] == list(range(1, len(tests) + 1))
    assert {f for t in tests for f in t["flags"]} <= set(doc["notes"])


@pytest.mark.parametrize("dim", [2, 3])
def test_every_flag_appears_in_every_policy_group(docs, dim):
    groups = docs[vectors.VALID_FILES[dim]]["testGroups"]
    assert sorted(g["ties"] for g in groups) == sorted(spec.TIES)
    for group in groups:
        assert group["dimension"] == dim
        seen = {f for t in group["tests"] for f in t["flags"]}
        assert seen == set(NOTES), f"{group['ties']}: missing {set(NOTES) - seen}"


def test_every_near_miss_kind_appears_for_every_dimension_and_policy(docs):
    groups = docs[vectors.NEAR_MISS_FILE]["testGroups"]
    assert sorted((g["dimension"], g["ties"]) for g in groups) == sorted(
        (d, t) for d in (2, 3) for t in spec.TIES)
    for group in groups:
        assert {t["flags"][0] for t in group["tests"]} == set(vectors.NEAR_MISS_NOTES)


def test_valid_vectors_agree_with_kaufmans_dda(docs):
    """pyca's rule: vectors made by one implementation are verified by another."""
    for dim in (2, 3):
        for group in docs[vectors.VALID_FILES[dim]]["testGroups"]:
            for t in group["tests"]:
                got = reference.line(t["p"], t["q"], ties=group["ties"])
                assert [list(v) for v in got] == t["voxels"], t["tcId"]


def test_near_misses_differ_from_the_spec_and_are_not_nearest_lines(docs):
    for group in docs[vectors.NEAR_MISS_FILE]["testGroups"]:
        for t in group["tests"]:
            p, q = tuple(t["p"]), tuple(t["q"])
            voxels = [tuple(v) for v in t["voxels"]]
            assert voxels != spec.line(p, q, ties=group["ties"]), t["tcId"]
            assert geometry.far_from_segment(p, q, voxels) is not None, t["tcId"]


def _brute_force_ties(p, q):
    """(midpoint, interior): is some c_k(i) exactly half-way, at 2i == n / elsewhere?"""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    found = set()
    for i in range(n + 1):
        for a, b in zip(p, q, strict=True):
            if 2 * ((i * (b - a)) % n) == n:
                found.add("MidpointTie" if 2 * i == n else "InteriorTie")
    return found


def test_tie_flags_match_a_brute_force_search(docs):
    for dim in (2, 3):
        for t in docs[vectors.VALID_FILES[dim]]["testGroups"][0]["tests"]:
            if t["p"] != t["q"]:
                want = _brute_force_ties(t["p"], t["q"])
                assert {"MidpointTie", "InteriorTie"} & set(t["flags"]) == want, t["tcId"]


@pytest.mark.parametrize(("p", "q", "present", "absent"), [
    ((0, 0, 0), (6, 3, 1), {"MidpointTie", "InteriorTie"}, {"OddLength", "NoTie"}),
    ((0, 0, 0), (7, 3, 2), {"OddLength", "NoTie"}, {"MidpointTie", "InteriorTie"}),
    ((0, 0, 0), (4, 2, 0), {"InteriorTie"}, {"MidpointTie", "AxisAligned"}),
    ((1, 2, 3), (1, 2, 9), {"AxisAligned", "NoTie"}, {"Diagonal"}),
    ((0, 0, 0), (5, -5, 5), {"Diagonal", "EqualDrivingDeltas"}, {"AxisAligned"}),
    ((-1, -2, -3), (-4, -5, -1), {"Negative"}, {"NearInt32"}),
    ((2**31 - 1, 0, 0), (2**31 + 1, 0, 0), {"NearInt32"}, {"BeyondInt64"}),
    ((2**53, 0, 0), (2**53, 1, 0), {"NearFloat53"}, {"NearInt64"}),
    ((2**63 - 1, 0, 0), (2**63, 0, 0), {"NearInt64", "BeyondInt64"}, set()),
    ((5, 5), (5, 5), {"Degenerate"}, {"NoTie", "Diagonal"}),
])
def test_flags_of_hand_picked_segments(p, q, present, absent):
    flags = set(segment_flags(p, q))
    assert present <= flags
    assert not absent & flags


def test_the_vectors_hold_long_lines_and_both_directions():
    segs = vectors.segments(3)
    assert max(geometry.steps(p, q) for p, q, _, _ in segs) >= 3000
    pairs = {(p, q) for p, q, _, _ in segs}
    short = [(p, q) for p, q in pairs if geometry.steps(p, q) < 1000]
    assert all((q, p) in pairs for p, q in short)
