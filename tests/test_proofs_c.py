"""The C proofs' records (proofs/c/records) are those of the sources as they are.

``make prove-c`` (Frama-C/WP) rewrites the records; these tests read them
without Frama-C: every listed function and the lemmas have a record, every goal
of it is proved, and it was made from the committed sources (their sha256), so
a change to the kernels or their contracts without a new proof fails here. With
``VOXLINE_PROVE_C=1`` (and frama-c, z3, cvc5 installed) the proofs are re-run and
the records must come back byte for byte except the wall time; with
``VOXLINE_PLANTS_C=1`` the mutation test runs too (minutes each).
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
RECORDS = ROOT / "proofs" / "c" / "records"


def _module(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "proofs" / "c" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


prove = _module("prove")


def _records() -> dict[str, dict]:
    return {p.stem: json.loads(p.read_text()) for p in sorted(RECORDS.glob("*.json"))}


def test_every_function_and_the_lemmas_have_a_record():
    assert set(_records()) == set(prove.FUNCTIONS) | {"lemmas"}


def test_every_goal_of_every_record_is_proved():
    for name, rec in _records().items():
        assert rec["goals"] == len(rec["verdicts"]) > 0, name
        assert rec["proved"] == rec["goals"], name
        assert all(v["verdict"] == "Valid" for v in rec["verdicts"]), name
        assert rec["rte_goals"] == sum("_rte_" in v["goal"] for v in rec["verdicts"]), name
        if name != "lemmas":
            # clip_tie_up's only arithmetic is `w % 2`: the RTE plug-in has nothing to check
            assert rec["rte_goals"] > 0 or name == "clip_tie_up", name
            assert "-wp-rte" in rec["options"], name
            assert all(v["goal"].startswith(f"typed_{prove.wp_name(name)}_")
                       for v in rec["verdicts"]), name


def test_the_records_are_of_the_committed_sources():
    for name, rec in _records().items():
        assert set(rec["sources"]) == set(prove.SOURCES), name
        for source, digest in rec["sources"].items():
            now = hashlib.sha256((ROOT / source).read_bytes()).hexdigest()
            assert now == digest, f"{name}: {source} changed since make prove-c"


def test_a_changed_source_is_seen(tmp_path):
    rec = next(iter(_records().values()))
    text = (ROOT / "fast" / "_kernels.h").read_bytes() + b"\n"
    assert hashlib.sha256(text).hexdigest() != rec["sources"]["fast/_kernels.h"]


def test_goal_owner_splits_the_wp_names():
    assert prove.owner("typed_lemma_frame_up") == "lemmas"
    assert prove.owner("typed_kernel_kaufman_baseline_ensures") == "kernel_kaufman"
    assert prove.owner("typed_fill_run_baseline_assigns") == "fill_run"
    assert prove.owner("typed_fill_iota_baseline_loop_invariant_preserved") == "fill_iota"
    assert prove.owner("typed_clip_first_reaching_ensures_2") == "clip_first_reaching"
    assert prove.owner("typed_clip_tie_up_ensures_part1") == "clip_tie_up"


def test_an_unproved_goal_is_read_as_unproved():
    # WP prints no ": verdict" for a goal no prover proved; dropping those lines once
    # made a planted bug look proved (every goal that was read was Valid).
    log = "\n".join([
        "[wp] [Failed] Goal typed_fill_run_baseline_assigns",
        "[wp] [Timeout] Goal typed_fill_run_baseline_ensures (Qed:3ms)",
        "  Z3 4.8.12: Failed Unknown error",
        "[wp] [Z3 4.8.12] Goal typed_fill_run_baseline_loop_variant : Valid (40ms)",
        "[wp] [Qed] Goal typed_fill_run_baseline_assigns_exit : Valid",
    ])
    assert [(g["goal"].split("baseline_")[1], g["verdict"], g["prover"])
            for g in prove.goals_of(log)] == [
        ("assigns", "Failed", "-"),
        ("assigns_exit", "Valid", "Qed"),
        ("ensures", "Timeout", "-"),
        ("loop_variant", "Valid", "Z3"),
    ]


def _tools() -> bool:
    return all(shutil.which(t) for t in ("frama-c", "why3", "z3", "cvc5"))


@pytest.mark.skipif(os.environ.get("VOXLINE_PROVE_C") != "1" or not _tools(),
                    reason="VOXLINE_PROVE_C=1 and Frama-C, Why3, z3, cvc5 re-run the proofs")
def test_make_prove_c_rewrites_the_records_but_their_times():
    before = _records()
    out = subprocess.run([sys.executable, str(ROOT / "proofs" / "c" / "prove.py")],
                         capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stdout + out.stderr
    after = _records()
    for rec in (*before.values(), *after.values()):
        rec.pop("wall_time_s")
    assert after == before


@pytest.mark.skipif(os.environ.get("VOXLINE_PLANTS_C") != "1" or not _tools(),
                    reason="VOXLINE_PLANTS_C=1 and Frama-C run the C mutation test")
def test_every_c_plant_is_caught():
    out = subprocess.run([sys.executable, str(ROOT / "proofs" / "c" / "plants.py")],
                         capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stdout + out.stderr
