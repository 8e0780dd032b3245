"""The real-endpoint lemmas of ``proofs/real_walk.py`` and ``proofs/real_symmetry.py``
against the spec itself: each refutation's recorded counterexample is a segment on which
``spec.real`` / ``spec.real_walk`` really break the refuted claim, and each proved claim
holds on the same segments and on a dyadic grid (the lemma's statement is the spec's
behaviour, not only a formula). The verdicts themselves are re-decided by
``tests/test_proofs.py`` (every lemma of the registry), the plants by
``tests/test_real_spec_plants.py``.
"""

from __future__ import annotations

import itertools
import json
from fractions import Fraction
from pathlib import Path

import pytest
from voxline.spec import real as spec_real
from voxline.spec import real_supercover, real_walk

ARTIFACTS = Path(__file__).resolve().parent.parent / "proofs" / "artifacts"
Q = Fraction


def record(name: str) -> dict:
    return json.loads((ARTIFACTS / f"{name}.json").read_text(encoding="utf-8"))


def corner_segment(cex: dict) -> tuple[tuple[Q, Q], tuple[Q, Q]]:
    scale = cex["scale"]
    return ((Q(cex["p0"], scale), Q(cex["p1"], scale)),
            (Q(cex["q0"], scale), Q(cex["q1"], scale)))


def plane_segment(cex: dict) -> tuple[tuple[Q, Q], tuple[Q, Q]]:
    """The 2-D segment of a plane lemma's model: axis 0 drives (``|dk| <= |da|``)."""
    scale = cex["scale"]
    p = (Q(cex["pa"], scale), Q(cex["pk"], scale))
    return p, (p[0] + Q(cex["da"], scale), p[1] + Q(cex["dk"], scale))


def asymmetric(p: tuple, q: tuple) -> list[tuple[int, int]]:
    """``(i, k)`` for every voxel ``i`` of the line and axis ``k`` on which the voxel and its
    mirror (``line[-1 - i]``) do not add up to ``p_k + q_k``."""
    line = spec_real.line(p, q)
    return [(i, k) for i, (v, w) in enumerate(zip(line, reversed(line), strict=True))
            for k in range(len(p)) if v[k] + w[k] != p[k] + q[k]]


@pytest.mark.parametrize("policy", ["xyz", "yxz"])
def test_an_axis_order_walk_reversed_is_not_the_reversed_walk(policy):
    cex = record(f"real-walk-reversal-corner-{policy}")["counterexample"]
    p, q = corner_segment(cex)
    assert p[0].denominator == 4  # the search asked for a non-integer endpoint
    forward = real_walk.walk(p, q, corners=policy)
    backward = real_walk.walk(q, p, corners=policy)
    assert backward[::-1] != forward
    middle = (cex["middle x"], cex["middle y"])
    middle_back = (cex["reversed middle x"], cex["reversed middle y"])
    assert middle in forward and middle not in backward
    assert middle_back in backward and middle_back not in forward
    # the same segment with the symmetric corner policy: reversal holds (the proved claim)
    assert real_walk.walk(q, p)[::-1] == real_walk.walk(p, q)


def test_the_symmetric_walk_reverses_and_lies_in_the_supercover_on_a_dyadic_grid():
    points = [Q(j, 4) for j in range(-3, 6, 2)] + [Q(j, 2) for j in (-1, 0, 1, 3)]
    for p in itertools.product(points[:5], repeat=2):
        for q in itertools.product(points, repeat=2):
            walk = real_walk.walk(p, q)
            assert real_walk.walk(q, p)[::-1] == walk
            assert set(walk) <= set(real_supercover.supercover(p, q))


@pytest.mark.parametrize("name", ["real-symmetry-middle", "real-symmetry-still-face"])
def test_each_exception_of_central_symmetry_is_needed(name):
    cex = record(name)["counterexample"]
    p, q = plane_segment(cex)
    assert all((a + b).denominator == 1 for a, b in zip(p, q, strict=True))  # p + q integral
    line = spec_real.line(p, q)
    broken = asymmetric(p, q)
    assert broken, (p, q, line)
    if name == "real-symmetry-middle":  # only the voxel in the middle, on a tie
        assert cex["m"] == cex["sa"] - cex["m"]
        assert {i for i, _ in broken} == {len(line) // 2} and len(line) % 2 == 1
    else:  # only the still axis on a face
        assert {k for _, k in broken} == {1}
        assert p[1] == q[1] and p[1].denominator == 2


def test_central_symmetry_holds_with_integral_p_plus_q_outside_its_exceptions():
    """The proved rule, on the whole line: mirrored voxels add up to ``p + q``."""
    quarters = [Q(j, 4) for j in range(-6, 7)]
    checked = 0
    for p in itertools.product(quarters[4:9], repeat=2):
        for s in itertools.product(range(-2, 4), repeat=2):
            q = (s[0] - p[0], s[1] - p[1])
            still_face = [k for k in range(2) if p[k] == q[k] and p[k].denominator == 2]
            line = spec_real.line(p, q)
            for i, k in asymmetric(p, q):
                middle = line[i] == line[-1 - i]  # a tie at t = 1/2 may hold it
                assert middle or k in still_face, (p, q, line)
            checked += 1
    assert checked == 25 * 36
