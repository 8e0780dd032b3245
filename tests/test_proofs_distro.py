"""Debian's solvers on the committed files (proofs/distro-verdicts.json, voxline.proofs.distro).

The record must cover every committed ``.smt2``, its pinned columns must be what the
lemma records say now (so a re-decided lemma makes it stale), its summary must be the
count of its rows, and the numbers proofs/README.md quotes must be the record's. The
solver runner is checked on stand-in solvers: a verdict is read from the output, and a
run stopped by the CPU budget is a timeout, not a verdict.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import pytest
from voxline.proofs import distro

RECORD = json.loads(distro.RECORD.read_text(encoding="utf-8"))
README = (Path(distro.__file__).parent / "README.md").read_text(encoding="utf-8")


def test_every_committed_file_has_a_row():
    assert [r["file"] for r in RECORD["files"]] == [p.name for p in distro.smt2_files()]


@pytest.mark.parametrize("row", RECORD["files"], ids=lambda r: r["file"])
def test_the_pinned_columns_are_the_lemma_records(row):
    assert {k: row[k] for k in distro.pinned(Path(row["file"]))} == distro.pinned(
        distro.ARTIFACTS / row["file"])


def test_the_summary_is_the_count_of_the_rows():
    assert RECORD["summary"] == distro.summary(RECORD["files"])


def test_the_readme_quotes_the_records_counts():
    rows = RECORD["files"]
    for kind, label in (("original", "original"), ("cvc5", "formulation")):
        mine = [r for r in rows if r["formulation"] == kind]
        z3_ok = sum(r["z3_distro"] == r["expected"] for r in mine)
        quoted = re.search(rf"z3 {re.escape(RECORD['z3']['version'].split()[2])} decides "
                           rf"(\d+) of the (\d+) {label} files", README)
        assert quoted, f"proofs/README.md does not quote Debian z3 on the {label} files"
        assert (int(quoted[1]), int(quoted[2])) == (z3_ok, len(mine))
        asked = [r for r in mine if not r["cvc5_distro"].startswith("not run")]
        cvc5_ok = sum(r["cvc5_distro"] == r["expected"] for r in asked)
        quoted = re.search(rf"cvc5 {re.escape(RECORD['cvc5']['version'].split()[-1])} decides "
                           rf"(\d+) of the (\d+) {label} files", README)
        assert quoted, f"proofs/README.md does not quote Debian cvc5 on the {label} files"
        assert (int(quoted[1]), int(quoted[2])) == (cvc5_ok, len(asked))


def _stand_in(tmp_path: Path, body: str) -> list[str]:
    script = tmp_path / "solver.py"
    script.write_text(body, encoding="utf-8")
    return [sys.executable, str(script)]


def test_a_verdict_is_read_from_the_solvers_output(tmp_path):
    command = _stand_in(tmp_path, "print('; comment')\nprint('unsat')\n")
    assert distro.run_solver(command, 5)[0] == "unsat"


def test_a_run_the_cpu_budget_stops_is_a_timeout(tmp_path):
    command = _stand_in(tmp_path, "while True:\n    pass\n")
    verdict, seconds = distro.run_solver(command, 1)
    assert verdict == "timeout (1 s CPU)" and seconds >= 0.5


def test_a_solver_that_says_nothing_is_an_error(tmp_path):
    assert distro.run_solver(_stand_in(tmp_path, ""), 5)[0].startswith("error")


def test_each_row_names_the_budget_of_its_verdicts():
    budgets = {RECORD["z3"]["budget"], RECORD["cvc5"]["budget"], SESSION_5_Z3_BUDGET}
    for row in RECORD["files"]:
        assert row["z3_budget"] in budgets and row["cvc5_budget"] in budgets, row["file"]


#: the z3 budget of session 5's run, before z3 ran under its rlimit (kept for its rows)
SESSION_5_Z3_BUDGET = "10 s CPU (ulimit -t)"


def test_an_earlier_record_fills_only_runs_on_the_same_text():
    path = distro.smt2_files()[0]
    row = {"file": path.name, "z3_distro": "unsat", "z3_cpu_seconds": 1.0,
           "cvc5_distro": distro.NOT_REACHED, "cvc5_cpu_seconds": 0.0}
    previous = {"z3": {"budget": "old z3 budget"}, "cvc5": {"budget": "old cvc5 budget"},
                "files": [row]}
    assert distro.earlier(previous) == {(path.name, "z3_distro"): (
        "unsat", 1.0, "old z3 budget")}  # a run not reached is not a verdict
    row["sha256"] = distro.file_sha256(path)
    row["z3_budget"] = "its own budget"
    assert distro.earlier(previous)[(path.name, "z3_distro")][2] == "its own budget"
    row["sha256"] = "0" * 64  # another text: its verdict is not this file's
    assert distro.earlier(previous) == {}
