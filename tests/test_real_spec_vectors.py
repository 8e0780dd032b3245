"""``spec/vectors/real_test.json``: regenerated, valid, and right by the independent models.

Every coordinate's three spellings (exact decimal, hex, shortest repr) must be
one float; the voxels must be the Fraction models' (``tests/real_model.py``)
and the reference's; every ``FloatTrap`` test must really be one (float64
arithmetic misplaces a voxel), and every flag of the notes must occur.
"""

from __future__ import annotations

import json
import math
from decimal import Decimal
from fractions import Fraction
from importlib import resources

import jsonschema
import pytest
from voxline.reference import real as ref

from tests.real_model import model_line, model_supercover, model_walk
from voxline.conformance import real_vectors


@pytest.fixture(scope="module")
def doc():
    path = resources.files("voxline.spec") / "vectors" / real_vectors.FILE
    return json.loads(path.read_text(encoding="utf-8"))


def _points(test):
    p = tuple(float.fromhex(h) for h in test["pHex"])
    q = tuple(float.fromhex(h) for h in test["qHex"])
    return p, q


def test_the_committed_file_is_a_fresh_regeneration():
    path = resources.files("voxline.spec") / "vectors" / real_vectors.FILE
    assert path.read_text(encoding="utf-8") == real_vectors.texts()[real_vectors.FILE], (
        "spec/vectors/real_test.json differs from a regeneration: run `voxline vectors`")


def test_the_file_validates_against_its_schema(doc):
    schema = json.loads((resources.files("voxline.spec") / "vectors"
                         / real_vectors.SCHEMA).read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    jsonschema.Draft202012Validator(schema).validate(doc)
    broken = json.loads(json.dumps(doc))
    broken["testGroups"][0]["tests"][0]["pHex"] = ["0.5"]
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(broken, schema)


def test_the_three_spellings_are_one_float(doc):
    for group in doc["testGroups"]:
        for test in group["tests"]:
            for name in ("p", "q"):
                for exact, hexa, short in zip(test[name], test[name + "Hex"],
                                              test[name + "Repr"], strict=True):
                    x = float.fromhex(hexa)
                    assert float(short) == x and Decimal(exact) == Decimal(x), test["tcId"]


def test_the_voxels_are_the_models(doc):
    for group in doc["testGroups"]:
        for test in group["tests"]:
            p, q = _points(test)
            want = [tuple(v) for v in test["voxels"]]
            if group["family"] == "line":
                assert want == list(model_line(p, q, group["ties"])), test["tcId"]
                assert want == ref.line(p, q, ties=group["ties"]), test["tcId"]
            elif group["family"] == "walk":
                assert want == model_walk(p, q, group["corners"]), test["tcId"]
                assert want == ref.walk(p, q, corners=group["corners"]), test["tcId"]
            else:
                assert want == ref.supercover(p, q), test["tcId"]
                if max(abs(Fraction(a) - Fraction(b)) for a, b in zip(p, q, strict=True)) < 16:
                    assert want == model_supercover(p, q), test["tcId"]


def test_float_traps_are_misplaced_by_float64_arithmetic(doc):
    traps = 0
    for test in doc["testGroups"][0]["tests"]:
        if "FloatTrap" not in test["flags"]:
            continue
        p, q = _points(test)
        planes = range(math.floor(p[0]) + 1, math.ceil(q[0]))
        naive = [math.floor(p[1] + (m - p[0]) * ((q[1] - p[1]) / (q[0] - p[0])) + 0.5)
                 for m in planes]
        fp, fq = [Fraction(c) for c in p], [Fraction(c) for c in q]
        exact = [math.floor(fp[1] + (m - fp[0]) / (fq[0] - fp[0]) * (fq[1] - fp[1])
                            + Fraction(1, 2)) for m in planes]
        assert naive != exact, test["tcId"]
        traps += 1
    assert traps >= 3


def test_every_flag_of_the_notes_occurs(doc):
    seen = {f for g in doc["testGroups"] for t in g["tests"] for f in t["flags"]}
    assert seen == set(doc["notes"])
    assert doc["numberOfTests"] == sum(len(g["tests"]) for g in doc["testGroups"])
