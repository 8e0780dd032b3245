"""The z3 lemmas: every verdict as expected, and the committed artifacts re-check.

``make test`` reruns every lemma at its committed bound (all are unbounded;
most take well under a second), checks that each committed ``.smt2`` hashes
to its record and that regenerating it gives the same text, that its last
assertion is the negated goal, that each ``unsat`` record's vacuity witness
satisfies the hypotheses. cvc5's verdicts are tests/test_proofs_cvc5.py's.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.proofs_extra import need

need("z3")

import z3  # noqa: E402
from voxline.proofs import registry, runner, verify  # noqa: E402

from voxline import spec  # noqa: E402

ARTIFACTS = Path(registry.__file__).parent / "artifacts"
NAMES = [lemma.name for lemma in registry.LEMMAS]
GROUPS = ("0", "1w", "2w", "1", "2", "3", "4", "5a", "5b", "5c", "6")


def committed(name: str) -> dict:
    return json.loads((ARTIFACTS / f"{name}.json").read_text(encoding="utf-8"))


def _redecided() -> list[object]:
    """make test re-decides registry.QUICK and the first lemma of every group QUICK
    misses; every other lemma's re-decision is a ``full`` case (make test-full)."""
    chosen = set(registry.QUICK)
    for group in {lemma.group for lemma in registry.LEMMAS}:
        if not chosen & {lemma.name for lemma in registry.LEMMAS if lemma.group == group}:
            chosen.add(next(lm.name for lm in registry.LEMMAS if lm.group == group))
    return [n if n in chosen else pytest.param(n, marks=pytest.mark.full) for n in NAMES]


@pytest.mark.parametrize("name", _redecided())
def test_lemma_reproduces_its_committed_verdict(name):
    lemma = registry.BY_NAME[name]
    old = committed(name)
    record, _ = runner.check(lemma, old["bound"])
    assert old["verdict"] == old["expected"] == lemma.expected
    assert record["verdict"] == old["verdict"]
    if old["counterexample"] is None:
        assert record["counterexample"] is None
    else:  # the recorded one is a real counterexample (a fresh run may find another)
        text = (ARTIFACTS / old["smt2"]).read_text(encoding="utf-8")
        assert verify.counterexample_holds(lemma, old["bound"], text, old["counterexample"])


def test_every_record_names_the_z3_budget_it_was_decided_under():
    """A resource count (``z3_rlimit``), the lemma's own, beside the wall-clock net."""
    older = [name for name in NAMES if "z3_rlimit" not in committed(name)]
    assert not older, older
    for name in NAMES:
        record = committed(name)
        assert record["z3_rlimit"] == runner.rlimit_of(registry.BY_NAME[name]), name
        assert record["z3_wall_clock_net_s"] == runner.WALL_NET_S, name
        assert "timeout_seconds" not in record, name


def test_a_spent_budget_is_unknown_and_not_the_wall_clock():
    text = (ARTIFACTS / "world-symmetry.smt2").read_text(encoding="utf-8")
    with runner.fresh_context():
        verdict, _, reason = runner.decide(text, {}, 1000)
    assert verdict == "unknown" and not runner.cut_by_net(reason)
    with runner.fresh_context():
        verdict, _, reason = runner.decide(text, {}, runner.Z3_RLIMIT, wall_s=0.001)
    assert verdict == "unknown" and runner.cut_by_net(reason)


def test_keep_cvc5_copies_cvc5s_verdicts_only_for_the_same_texts():
    old = committed("world-symmetry")
    record, _ = runner.check(registry.BY_NAME["world-symmetry"], None)  # z3 only
    assert record["cvc5"]["verdict"] == "not run"
    assert runner.carry_cvc5(record, old)
    assert {k: record["cvc5"][k] for k in runner.CVC5_CARRIED} == {
        k: old["cvc5"][k] for k in runner.CVC5_CARRIED}
    fresh, _ = runner.check(registry.BY_NAME["world-symmetry"], None)
    assert not runner.carry_cvc5(fresh, dict(old, smt2_sha256="0" * 64))
    assert fresh["cvc5"]["verdict"] == "not run"


def test_a_wrong_counterexample_is_caught():
    lemma = registry.BY_NAME["world-symmetry-start"]
    old = committed(lemma.name)
    text = (ARTIFACTS / old["smt2"]).read_text(encoding="utf-8")
    assert verify.counterexample_holds(lemma, None, text, old["counterexample"])
    wrong = dict(old["counterexample"], **{"V(i)": old["counterexample"]["V(i)"] + 1})
    assert not verify.counterexample_holds(lemma, None, text, wrong)


@pytest.mark.parametrize("name", NAMES)
def test_committed_smt2_is_what_the_record_hashes_and_what_regenerates(name):
    old = committed(name)
    text = (ARTIFACTS / old["smt2"]).read_text(encoding="utf-8")
    assert runner.sha256(text) == old["smt2_sha256"]
    assert runner.smt2_text(registry.BY_NAME[name], old["bound"]) == text
    assert verify._text_problems(registry.BY_NAME[name], old, text) == []


@pytest.mark.parametrize("name", [n for n in NAMES if registry.BY_NAME[n].expected == "unsat"])
def test_each_unsat_record_holds_a_vacuity_witness_that_satisfies_its_hypotheses(name):
    old = committed(name)
    text = (ARTIFACTS / old["smt2"]).read_text(encoding="utf-8")
    assert old["vacuity_witness"], f"{name}: no witness"
    assert verify.witness_holds(text, old["vacuity_witness"])


def test_a_wrong_witness_is_caught():
    old = committed("world-symmetry")
    text = (ARTIFACTS / old["smt2"]).read_text(encoding="utf-8")
    bad = dict(old["vacuity_witness"], n=0)  # the hypotheses need n >= 1
    assert not verify.witness_holds(text, bad)


def test_regenerating_twice_in_one_process_gives_the_same_text():
    lemma = registry.BY_NAME["spans-interior-symmetric"]
    first = runner.smt2_text(lemma, None)
    registry.BY_NAME["symmetry"].build(None)  # terms built in between change z3's ids
    assert runner.smt2_text(lemma, None) == first


def test_every_committed_record_says_what_a_citation_needs():
    on_disk = {p.stem for p in ARTIFACTS.glob("*.json")}
    assert on_disk == set(NAMES), "artifacts and registry disagree: run `make prove`"
    for name in NAMES:
        record = committed(name)
        assert record["schema"] == runner.SCHEMA
        assert record["lemma"] == name and record["statement"] and record["formula"]
        assert record["bounds"] == runner.bound_text(record["bound"])
        assert record["z3_version"] == z3.get_full_version()
        assert record["agrees"] is True
        assert (record["counterexample"] is not None) == (record["expected"] == "sat")
        assert record["world"], f"{name}: no world-coordinate argument"
        assert "spec" in record["ties_to"], f"{name}: ties to no spec function"
        assert "seconds" not in record  # timings vary: the record must reproduce
        text = (ARTIFACTS / record["smt2"]).read_text(encoding="utf-8")
        assert f"(set-logic {record['logic']})" in text


def test_every_committed_record_matches_the_record_schema():
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads((ARTIFACTS.parent / "record.schema.json").read_text(encoding="utf-8"))
    for name in NAMES:
        jsonschema.validate(committed(name), schema)


def test_each_of_the_six_groups_has_an_artifact():
    groups = {committed(n)["group"].split()[0] for n in NAMES}
    assert set(GROUPS) <= groups


def test_the_symmetry_artifact_says_it_is_unbounded():
    for name in ("symmetry", "symmetry-middle", "world-symmetry", "world-middle"):
        record = committed(name)
        assert record["bound"] is None and record["bounds"] == "unbounded"
        assert record["verdict"] == "unsat"


def test_the_refuted_naive_span_statement_is_kept_with_its_counterexample():
    record = committed("spans-naive-symmetric")
    assert record["verdict"] == "sat" and "REFUTED" in record["statement"]
    cex = record["counterexample"]
    u, v = cex["u"], cex["v"]
    sign = -1 if cex["reflected"] else 1
    ys = [sign * spec.voxel((0, 0), (u, sign * v), i)[1] for i in range(u + 1)]
    run = [i for i, y in enumerate(ys) if y == cex["k"]]
    assert run == list(range(cex["c_k"], cex["c_(k+1)"]))
    assert len(run) not in (u // v, -(-u // v))


def spec_runs(u: int, v: int, policy: str, reflected: bool, p_k: int) -> list[int]:
    """The run lengths of the spec's line on one axis, read in the normalized frame."""
    s = -1 if reflected else 1
    ys = [s * (spec.voxel((0, p_k), (u, p_k + s * v), i, ties=policy)[1] - p_k)
          for i in range(u + 1)]
    changes = [i for i in range(1, u + 1) if ys[i] != ys[i - 1]]
    bounds = [0, *changes, u + 1]
    return [b - a for a, b in zip(bounds, bounds[1:], strict=False)]


def test_the_issues_example_breaks_the_naive_span_statement():
    assert spec_runs(6, 3, "symmetric", False, 0) == [2, 2, 1, 2]


@pytest.mark.parametrize("policy", spec.TIES)
def test_the_proved_span_statements_hold_on_spec_lines(policy):
    """The statements of group 4, checked on the spec itself for every u <= 30."""
    for u in range(1, 31):
        for v in range(1, u + 1):
            f, g = u // v, -(-u // v)
            for reflected in (False, True):
                for p_k in (0, 1):
                    runs = spec_runs(u, v, policy, reflected, p_k)
                    assert len(runs) == v + 1
                    for end in (runs[0], runs[-1]):
                        assert u <= 2 * v * end <= u + 2 * v
                    others = [r for r in runs[1:-1] if r not in (f, g)]
                    if policy in ("start", "end", "floor", "ceil"):
                        assert others == []
                    elif policy == "symmetric":
                        assert len(others) <= 1 and set(others) <= {f - 1}
                        assert not others or u % v == 0
                    else:
                        assert set(others) <= {f - 1, f + 1} and (not others or u % v == 0)
