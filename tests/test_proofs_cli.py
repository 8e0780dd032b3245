"""``voxline prove``: the table, the files it writes, its exit status, and bad input."""

from __future__ import annotations

import json

import pytest

pytest.importorskip("z3", reason="the proofs need z3-solver (the proofs extra)")

from voxline.proofs import registry, runner, symmetry  # noqa: E402
from voxline.proofs.lemma import Lemma  # noqa: E402

from voxline.cli import main  # noqa: E402

from .test_proofs_model import ties_toward_q_in_the_first_half  # noqa: E402


def test_prove_prints_a_row_per_lemma_and_writes_both_files(tmp_path, capsys):
    assert main(["prove", "symmetry", "paper-not-nearest", "--out", str(tmp_path)]) == 0
    captured = capsys.readouterr()
    rows = captured.out.splitlines()
    assert rows[0].split() == ["lemma", "bound", "verdict", "expected", "seconds"]
    assert rows[1].split()[:4] == ["symmetry", "unbounded", "unsat", "unsat"]
    assert rows[2].split()[:4] == ["paper-not-nearest", "unbounded", "sat", "sat"]
    assert "every verdict as expected" in rows[-1]
    assert "[1/2] symmetry" in captured.err  # progress goes to stderr
    record = json.loads((tmp_path / "symmetry.json").read_text())
    text = (tmp_path / "symmetry.smt2").read_text()
    assert record["smt2_sha256"] == runner.sha256(text)
    assert "(check-sat)" in text


def test_bound_applies_to_every_lemma_run(tmp_path, capsys):
    assert main(["prove", "symmetry", "--bound", "9", "--out", str(tmp_path)]) == 0
    assert capsys.readouterr().out.splitlines()[1].split()[1:4] == ["u", "<=", "9"]
    record = json.loads((tmp_path / "symmetry.json").read_text())
    assert record["bound"] == 9 and "(<= u 9)" in (tmp_path / "symmetry.smt2").read_text()


def test_quick_runs_the_quick_subset(tmp_path, capsys):
    assert main(["prove", "--quick", "--out", str(tmp_path)]) == 0
    rows = capsys.readouterr().out.splitlines()[1:-1]
    assert [r.split()[0] for r in rows] == list(registry.QUICK)
    assert sorted(p.stem for p in tmp_path.glob("*.json")) == sorted(registry.QUICK)


def test_a_verdict_that_differs_from_its_expectation_exits_1(tmp_path, capsys, monkeypatch):
    mutant = Lemma(name="mutant-symmetry", group="test", statement="a wrong tie rule",
                   formula="-", policy="symmetric", expected="unsat",
                   build=lambda b: symmetry.halves(b, ties_toward_q_in_the_first_half))
    monkeypatch.setitem(registry.BY_NAME, mutant.name, mutant)
    assert main(["prove", "mutant-symmetry", "--out", str(tmp_path)]) == 1
    out = capsys.readouterr().out
    assert "DIFFERS" in out and "1 verdicts DIFFER" in out
    record = json.loads((tmp_path / "mutant-symmetry.json").read_text())
    assert record["verdict"] == "sat" and record["counterexample"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["no-such-lemma"], "unknown lemma 'no-such-lemma'"),
        (["--bound", "0"], "--bound must be a positive integer, got 0"),
        (["--timeout", "-1"], "--timeout must be a positive number of seconds"),
        (["--quick", "symmetry"], "give lemma names or --quick, not both"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args, message, capsys):
    assert main(["prove", *args]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err


def test_list_names_every_lemma_with_its_bound(capsys):
    assert main(["prove", "--list"]) == 0
    rows = capsys.readouterr().out.splitlines()
    assert [r.split()[0] for r in rows] == [lemma.name for lemma in registry.LEMMAS]
    assert any(r.split()[1:4] == ["u", "<=", "31"] for r in rows)
