"""The world-coordinate refutations are real: each counterexample, run through spec.line.

For every policy but ``symmetric`` the committed ``sat`` record of
``world-symmetry-<policy>`` (and ``world-reversal-start`` / ``-end``) holds
``n, a, b, i``; on the 2-D line from ``(0, a)`` to ``(n, b)`` (x drives, so the
length is ``n``) the spec itself must break the claim there. The Coq file is
checked by ``make test-coq``; here only that it states both theorems.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from voxline import spec

ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS = ROOT / "proofs" / "artifacts"
OTHERS = [p for p in spec.TIES if p != "symmetric"]


def cex(name: str) -> dict:
    record = json.loads((ARTIFACTS / f"{name}.json").read_text(encoding="utf-8"))
    assert record["verdict"] == record["expected"] == "sat"
    return record["counterexample"]


@pytest.mark.parametrize("policy", OTHERS)
def test_each_other_policy_breaks_central_symmetry_on_the_spec_itself(policy):
    c = cex(f"world-symmetry-{policy}")
    n, a, b, i = c["n"], c["a"], c["b"], c["i"]
    assert abs(b - a) <= n and 2 * i != n
    voxels = spec.line((0, a), (n, b), ties=policy)
    assert (voxels[i][1], voxels[n - i][1]) == (c["V(i)"], c["V(n-i)"])
    assert voxels[i][1] + voxels[n - i][1] != a + b
    symmetric = spec.line((0, a), (n, b))
    assert symmetric[i][1] + symmetric[n - i][1] == a + b  # the default holds there


@pytest.mark.parametrize("policy", ["start", "end"])
def test_start_and_end_break_reversal_on_the_spec_itself(policy):
    c = cex(f"world-reversal-{policy}")
    n, a, b, i = c["n"], c["a"], c["b"], c["i"]
    forward = spec.line((0, a), (n, b), ties=policy)
    backward = spec.line((n, b), (0, a), ties=policy)
    assert forward[i][1] == c["forward V(i)"] and backward[n - i][1] == c["reverse V(n-i)"]
    assert forward != backward[::-1]


def test_the_coq_file_states_both_theorems_on_the_specs_definitions():
    text = (ROOT / "proofs" / "coq" / "Symmetry.v").read_text(encoding="utf-8")
    for name in ("Theorem central_symmetry", "Theorem middle_voxel",
                 "Definition numerator", "Definition nearest", "Print Assumptions"):
        assert name in text
    assert "Admitted" not in text and "Axiom" not in text
