"""The shipped traversal vectors: a regeneration, valid against their schema, every flag in
every group, and each test's voxels those of an implementation other than the generator's."""

from __future__ import annotations

import copy
import itertools
from importlib import resources

import jsonschema
import pytest
from voxline.spec.crossings import iter_corners
from voxline.spec.supercover import touch_interval

from voxline import reference, spec
from voxline.cli import main
from voxline.conformance import traversal_vectors as tv
from voxline.conformance import vectors


@pytest.fixture(scope="module")
def docs():
    return {name: vectors.load(name) for name in tv.FILES}


def test_committed_files_equal_a_fresh_regeneration():
    for name, text in tv.texts().items():
        committed = resources.files("voxline.spec") / "vectors" / name
        assert committed.read_text(encoding="utf-8") == text, (
            f"{name} differs from a regeneration: run `voxline vectors`")


def test_voxline_vectors_writes_the_traversal_files(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(vectors, "documents", dict)  # the line files: tests/test_vectors.py
    assert main(["vectors", "--out", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(tv.FILES)
    assert capsys.readouterr().out.split() == [str(tmp_path / n) for n in tv.FILES]
    for name in tv.FILES:
        assert (tmp_path / name).read_text(encoding="utf-8") == (
            resources.files("voxline.spec") / "vectors" / name).read_text(encoding="utf-8")


@pytest.mark.parametrize("name", tv.FILES)
def test_every_file_validates_against_the_schema_and_counts_hold(docs, name):
    """The schema on every group and test with its voxels cut to 3 (jsonschema on every
    voxel of the 3D walks costs ~20 s); every voxel's shape is checked here instead."""
    schema = vectors.load(tv.SCHEMA)
    jsonschema.Draft202012Validator.check_schema(schema)
    cut = {**docs[name], "testGroups": [
        {**g, "tests": [{**t, "voxels": t["voxels"][:3]} for t in g["tests"]]}
        for g in docs[name]["testGroups"]]}
    jsonschema.Draft202012Validator(schema).validate(cut)
    for g in docs[name]["testGroups"]:
        for t in g["tests"]:
            assert all(type(v) is list and len(v) == g["dimension"] and all(
                type(c) is int for c in v) for v in t["voxels"]), t["tcId"]
    tests = [t for g in docs[name]["testGroups"] for t in g["tests"]]
    assert docs[name]["numberOfTests"] == len(tests)
    assert [t["tcId"] for t in tests] == list(range(1, len(tests) + 1))
    assert {f for t in tests for f in t["flags"]} <= set(docs[name]["notes"])


def test_the_schema_rejects_a_walk_group_without_its_policy(docs):
    doc = docs[tv.WALK_FILES[2]]
    small = {**doc, "testGroups": [{**doc["testGroups"][0], "tests": doc["testGroups"][0][
        "tests"][:2]}]}
    schema = vectors.load(tv.SCHEMA)
    jsonschema.validate(small, schema)
    broken = copy.deepcopy(small)
    del broken["testGroups"][0]["corners"]
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(broken, schema)


def test_every_policy_and_every_flag_in_every_group(docs):
    for dim, name in tv.WALK_FILES.items():
        groups = docs[name]["testGroups"]
        assert [g["corners"] for g in groups] == list(spec.CORNERS)
        for g in groups:
            assert g["dimension"] == dim
            seen = {f for t in g["tests"] for f in t["flags"]}
            want = set(tv.NOTES) - ({"VertexPassage"} if dim == 2 else set())
            assert seen == want, (name, g["corners"], want - seen)
    groups = docs[tv.SUPERCOVER_FILE]["testGroups"]
    assert [g["dimension"] for g in groups] == [2, 3]


def test_the_vectors_reach_every_bit_length_every_octant_and_long_lines(docs):
    for name in tv.WALK_FILES.values():
        tests = docs[name]["testGroups"][0]["tests"]
        bits = {max(abs(c) for c in (*t["p"], *t["q"])).bit_length() for t in tests}
        assert set(range(0, tv.TOP_BAND + 1)) <= bits
        signs = {tuple((b > a) - (b < a) for a, b in zip(t["p"], t["q"], strict=True))
                 for t in tests if "Octant" in t["flags"]}
        dim = len(tests[0]["p"])
        assert len(signs) == 2**dim
        assert max(len(t["voxels"]) for t in tests) >= 1000


def _brute_flags(p, q):
    found = set()
    for (num, den), axes in iter_corners(tuple(p), tuple(q)):
        if len(axes) == 2:
            found.add("EdgePassage")
        if len(axes) >= 3:
            found.add("VertexPassage")
        if len(axes) >= 2 and 2 * num == den:
            found.add("MidpointCorner")
    return found


def test_corner_flags_match_the_crossings(docs):
    corner = {"EdgePassage", "VertexPassage", "MidpointCorner"}
    for t in docs[tv.SUPERCOVER_FILE]["testGroups"][1]["tests"]:
        assert corner & set(t["flags"]) == _brute_flags(t["p"], t["q"]), t["tcId"]
        assert ("NoCorner" in t["flags"]) == (t["p"] != t["q"] and not _brute_flags(
            t["p"], t["q"])), t["tcId"]


def test_walk_vectors_are_the_reference_walk(docs):
    """Made through the checker's oracle, verified by Amanatides & Woo in integers."""
    for name in tv.WALK_FILES.values():
        for g in docs[name]["testGroups"]:
            for t in g["tests"]:
                got = reference.walk(t["p"], t["q"], corners=g["corners"])
                assert [list(v) for v in got] == t["voxels"], (name, g["corners"], t["tcId"])


def test_supercover_vectors_are_the_voxels_the_segment_meets(docs):
    """Set equality by the closed-cube test over the bounding box (short segments), and
    the fast path's order everywhere in int64."""
    import voxline

    for g in docs[tv.SUPERCOVER_FILE]["testGroups"]:
        for t in g["tests"]:
            p, q = tuple(t["p"]), tuple(t["q"])
            voxels = [tuple(v) for v in t["voxels"]]
            if all(abs(c) < 2**62 for c in (*p, *q)):
                assert voxline.supercover(p, q).tolist() == t["voxels"], t["tcId"]
            if sum(abs(b - a) for a, b in zip(p, q, strict=True)) <= 6:
                box = [range(min(a, b) - 1, max(a, b) + 2) for a, b in zip(p, q, strict=True)]
                meets = {v for v in itertools.product(*box) if touch_interval(p, q, v)}
                assert set(voxels) == meets and len(voxels) == len(meets), t["tcId"]


def test_the_float_traps_are_where_the_float_loop_walks_a_corner_wrongly(docs):
    from voxline.conformance.traversal_floattrap import float_walk

    for name in tv.WALK_FILES.values():
        groups = {g["corners"]: g for g in docs[name]["testGroups"]}
        traps = [t for t in groups["zyx"]["tests"] if "FloatTrap" in t["flags"]]
        assert len(traps) >= 4
        for t in traps:
            strict = "strict" in t["comment"]
            policy = "zyx" if strict else "xyz"
            want = next(u for u in groups[policy]["tests"] if u["p"] == t["p"] and
                        u["q"] == t["q"])["voxels"]
            assert [list(v) for v in float_walk(tuple(t["p"]), tuple(t["q"]), strict)] != want
