"""``voxline prove``: the table, the files it writes, its exit status, and bad input."""

from __future__ import annotations

import json

import pytest

from tests.proofs_extra import need

need("z3")

import z3  # noqa: E402
from voxline.proofs import model, registry, runner, world  # noqa: E402
from voxline.proofs.lemma import Lemma  # noqa: E402

from voxline.cli import main  # noqa: E402


def test_prove_prints_a_row_per_lemma_and_writes_both_files(tmp_path, capsys):
    assert main(["prove", "symmetry", "paper-not-nearest", "--no-cvc5",
                 "--out", str(tmp_path)]) == 0
    captured = capsys.readouterr()
    rows = captured.out.splitlines()
    assert rows[0].split() == ["lemma", "bound", "z3", "cvc5", "expected", "seconds"]
    assert rows[1].split()[:5] == ["symmetry", "unbounded", "unsat", "not", "run"]
    assert rows[2].split()[:5] == ["paper-not-nearest", "unbounded", "sat", "not", "run"]
    assert "every verdict as expected" in rows[-1]
    assert "[1/2] symmetry" not in captured.err  # progress: on stderr, only on a terminal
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
    assert main(["prove", "--quick", "--no-cvc5", "--out", str(tmp_path)]) == 0
    rows = capsys.readouterr().out.splitlines()[1:-1]
    assert [r.split()[0] for r in rows] == list(registry.QUICK)
    assert sorted(p.stem for p in tmp_path.glob("*.json")) == sorted(registry.QUICK)


def _goes_up(ties, i, n, start, end, lower):
    return z3.BoolVal(False)  # wrong on purpose: every tie goes up


def test_a_verdict_that_differs_from_its_expectation_exits_1(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(model.spec_line, "tie_goes_down", _goes_up)
    mutant = Lemma(name="mutant-symmetry", group="test", statement="a wrong tie rule",
                   formula="-", policy="symmetric", expected="unsat",
                   build=lambda b: world.symmetry("symmetric", b), ties_to="spec (mutated)")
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
        (["--timeout", "-1"], "--timeout must be a positive, finite number of seconds"),
        (["--timeout", "inf"], "--timeout must be a positive, finite number of seconds, got inf"),
        (["--timeout", "nan"], "--timeout must be a positive, finite number of seconds, got nan"),
        (["--rlimit", "0"], "--rlimit must be a positive integer (z3 resource units), got 0"),
        (["--keep-cvc5", "--no-cvc5"], "--keep-cvc5 goes without --no-cvc5 and --verify"),
        (["--verify", "/nonexistent-dir"], "--verify: /nonexistent-dir is not a directory"),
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
    assert all(r.split()[1] == "unbounded" for r in rows)


@pytest.mark.parametrize("target", ["file", "file/sub", "/proc/x"])
def test_out_that_cannot_be_a_directory_is_one_line_and_exit_2_before_any_solving(
        tmp_path, capsys, monkeypatch, target):
    (tmp_path / "file").write_text("x")
    path = target if target.startswith("/") else str(tmp_path / target)
    monkeypatch.setattr(runner, "check", lambda *a, **k: pytest.fail("solved before the check"))
    assert main(["prove", "symmetry", "--out", path]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--out" in err


def test_a_failed_write_keeps_the_old_record_intact(tmp_path, capsys, monkeypatch):
    assert main(["prove", "world-middle", "--no-cvc5", "--out", str(tmp_path)]) == 0
    before = (tmp_path / "world-middle.json").read_bytes()

    def full(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("os.fsync", full)
    assert main(["prove", "world-middle", "--no-cvc5", "--out", str(tmp_path)]) == 2
    assert "No space left" in capsys.readouterr().err
    assert (tmp_path / "world-middle.json").read_bytes() == before


def test_verify_rechecks_committed_records_without_writing(tmp_path, capsys):
    assert main(["prove", "world-middle", "divmod-unique", "--out", str(tmp_path)]) == 0
    stamp = {p.name: p.stat().st_mtime_ns for p in tmp_path.iterdir()}
    assert main(["prove", "world-middle", "divmod-unique", "--verify", str(tmp_path)]) == 0
    assert "2 re-check as committed" in capsys.readouterr().out
    assert {p.name: p.stat().st_mtime_ns for p in tmp_path.iterdir()} == stamp
    smt2 = tmp_path / "world-middle.smt2"
    smt2.write_text(smt2.read_text().replace("(>= i 0)", "(>= i 1)"))
    assert main(["prove", "world-middle", "--verify", str(tmp_path)]) == 1
    assert "smt2_sha256" in capsys.readouterr().out


def test_verify_tells_a_changed_text_whose_claim_holds_from_a_broken_claim(tmp_path, capsys):
    """The code changes under a record: a meaning-preserving edit is re-decided and holds
    (exit 0); a planted bug is a broken claim (exit 1). The transcript has the same lines."""
    from voxline.proofs import plants

    assert main(["prove", "world-middle", "--out", str(tmp_path)]) == 0
    capsys.readouterr()
    with plants.planted(plants.BY_NAME["numerator: a * n written n * a"]):
        assert main(["prove", "world-middle", "--verify", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "TEXT CHANGED, CLAIM HOLDS" in out and "1 with changed text" in out
    transcript = tmp_path / "transcript.txt"
    with plants.planted(plants.BY_NAME["coordinate divides numerator + 1"]):
        assert main(["prove", "world-middle", "--verify", str(tmp_path),
                     "--transcript", str(transcript)]) == 1
    out = capsys.readouterr().out
    assert "CLAIM BROKE" in out and "z3 now answers sat" in out
    assert transcript.read_text() == out
    assert main(["prove", "world-middle", "--verify", str(tmp_path)]) == 0  # unplanted again


def test_transcript_needs_verify(capsys):
    assert main(["prove", "world-middle", "--transcript", "x.txt"]) == 2
    assert "--transcript goes with --verify" in capsys.readouterr().err


def test_verify_rechecks_a_cvc5_formulation_and_catches_a_changed_one(tmp_path, capsys):
    assert main(["prove", "reversal-start-is-end", "--out", str(tmp_path)]) == 0
    assert "reversal-start-is-end.cvc5.smt2" in {p.name for p in tmp_path.iterdir()}
    assert main(["prove", "reversal-start-is-end", "--verify", str(tmp_path)]) == 0
    capsys.readouterr()
    form = tmp_path / "reversal-start-is-end.cvc5.smt2"
    form.write_text(form.read_text().replace("(>= i 0)", "(>= i 1)"))
    assert main(["prove", "reversal-start-is-end", "--verify", str(tmp_path)]) == 1
    out = capsys.readouterr().out
    assert "reversal-start-is-end.cvc5.smt2 does not hash" in out
    assert "regenerating reversal-start-is-end.cvc5.smt2" in out


def test_cvc5_unknown_needs_verify(capsys):
    assert main(["prove", "symmetry", "--cvc5-unknown"]) == 2
    assert "--cvc5-unknown goes with --verify" in capsys.readouterr().err
