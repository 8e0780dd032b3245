"""Group 8r, the line between real endpoints: central symmetry of ``symmetric``, unbounded.

The queries evaluate :func:`voxline.spec.real.plane_coordinate` and
:func:`~voxline.spec.real.end_coordinate` on z3 terms over the scaled integers
(``pk = L*p_k``, ``dk = L*d_k``, ``L >= 1``). The rule of
``docs/real-endpoints.md``: when ``p + q`` is an integer point
(``dk = L*s_k - 2*pk``, ``s_k = p_k + q_k`` an integer), the voxels at mirrored positions
add up to ``p + q``, except a tie at ``2t == 1`` and an axis with ``d_k == 0``
and ``p_k`` half way (``s_k`` odd). The plane ``m`` and the plane
``s_a - m`` are crossed at ``t`` and ``1 - t``, and ``S(1 - t) = p + q - S(t)``.

- ``real-symmetry-symmetric``: plane voxels: ``V_k(m) + V_k(s_a - m) = s_k``
  (on the driving axis ``m + (s_a - m) = s_a`` by definition), steep axes
  (``|d_k| == |d_a|``) included: their exception swaps "toward ``p``" and
  "toward ``q``" at ``t`` and at ``1 - t`` alike, so it keeps the symmetry.
- ``real-symmetry-ends``: the end voxels: ``V_start + V_end = p + q``.
- ``real-symmetry-still-face``, ``real-symmetry-middle``: refuted (``sat``):
  each query drops one exception and keeps the other, so the counterexample
  shows that exception is needed.

Argued, not queried: the planes strictly inside are mirrored onto each other
(``m`` strictly between ``p_a`` and ``q_a`` iff ``s_a - m`` is), so the list of
plane voxels read backwards is the mirror image; an end voxel is dropped as a
repeat of its neighbour at one end exactly when its mirror is at the other.
"""

from __future__ import annotations

import z3
from voxline.spec import real as spec_real

from .lemma import Lemma, Query
from .real import GROUP, WORLD, _abs, _plane
from .symbolic import Candidate, Free, evaluate

SPEC = ("the spec's own voxline.spec.real.plane_coordinate and end_coordinate (with "
        "tie_goes_down, spec.line.nearest), evaluated on z3 terms")
#: the two exceptions of the rule, by name
EXCEPTIONS = ("middle", "still-face")


def _still_face(dk, sk) -> z3.BoolRef:
    """``d_k == 0`` with ``p_k`` half way: ``p_k + q_k = 2*p_k`` is odd."""
    return z3.And(dk == 0, sk % 2 == 1)


def planes(bound: int | None, excepted: tuple[str, ...] = EXCEPTIONS) -> Query:
    """Counterexamples to ``V_k(m) + V_k(s_a - m) = s_k`` outside the ``excepted`` cases.

    ``p + q`` integral is written into the coordinates: ``dk = L*s_k - 2*pk``,
    ``da = L*s_a - 2*pa`` for integers ``s_k``, ``s_a`` (every such segment).
    """
    pk, pa, sk, sa, m, scale = z3.Ints("pk pa sk sa m scale")
    dk, da = scale * sk - 2 * pk, scale * sa - 2 * pa
    s = z3.If(da < 0, -1, 1)
    facts = [scale >= 1, da != 0, _abs(dk) <= _abs(da),
             (m * scale - pa) * s > 0, (m * scale - pa - da) * s < 0]
    if bound is not None:
        facts.append(scale <= bound)
    v, hyps, lower, rem = _plane("symmetric", pk, dk, pa, da, m, scale, "")
    den = scale * _abs(da)
    # the mirrored crossing is at s_k - S_k(t_m): its quotient and remainder, as a candidate
    mirror = Candidate(z3.If(rem == 0, sk - lower, sk - lower - 1),
                       z3.If(rem == 0, 0, den - rem))
    w, run = evaluate(spec_real.plane_coordinate, "symmetric", pk, dk, pa, da, sa - m, scale,
                      plan=[mirror])
    if "middle" in excepted:
        facts.append(z3.Or(2 * m != sa, 2 * rem != den))
    if "still-face" in excepted:
        facts.append(z3.Not(_still_face(dk, sk)))
    return Query([*facts, *hyps], z3.And(*run.obligations, v + w == sk),
                 {"pk": pk, "dk": dk, "pa": pa, "da": da, "m": m, "scale": scale,
                  "sk": sk, "sa": sa, "V(m)": v, "V(sa - m)": w})


def ends(bound: int | None) -> Query:
    """Counterexamples to ``V_start,k + V_end,k = s_k`` (not a still axis on a face)."""
    pk, dk, scale, sk = z3.Ints("pk dk scale sk")
    facts = [scale >= 1, 2 * pk + dk == scale * sk, z3.Not(_still_face(dk, sk))]
    if bound is not None:
        facts.append(scale <= bound)
    at_p, run_p = evaluate(spec_real.end_coordinate, "symmetric", pk, dk, scale, False,
                           plan=[Free("up_p", "r_p")])
    at_q, run_q = evaluate(spec_real.end_coordinate, "symmetric", pk + dk, dk, scale, True,
                           plan=[Free("up_q", "r_q")])
    return Query([*facts, *run_p.hypotheses, *run_q.hypotheses], at_p + at_q == sk,
                 {"pk": pk, "dk": dk, "scale": scale, "sk": sk, "start": at_p, "end": at_q})


def _lemma(name, statement, formula, expected, build, tactic=None) -> Lemma:
    return Lemma(name=name, group=GROUP, statement=statement, formula=formula,
                 policy="symmetric", expected=expected, build=build, world=WORLD, ties_to=SPEC,
                 tactic=tactic)


def _refutation(dropped: str) -> Lemma:
    kept = tuple(e for e in EXCEPTIONS if e != dropped)
    what = {"middle": "a tie on the plane crossed at t = 1/2",
            "still-face": "an axis with d_k == 0 and p_k half way"}[dropped]
    return _lemma(
        f"real-symmetry-{dropped}",
        f"REFUTED (kept as a record): symmetric policy, p + q integral: plane voxels at "
        f"mirrored planes add up to p + q even at {what} (the exception is needed)",
        f"forall L >= 1, p + q integral, m inside, only the {kept[0]} exception: "
        "V_k(m) + V_k(s_a - m) = s_k", "sat", lambda bound: planes(bound, kept))


LEMMAS: tuple[Lemma, ...] = (
    _lemma("real-symmetry-symmetric",
           "symmetric policy, p + q integral: the plane voxels at the mirrored planes m and "
           "p_a + q_a - m add up to p + q, except a tie at 2t == 1 and an axis with "
           "d_k == 0 and p_k half way (steep axes included)",
           "forall L >= 1, |d_k| <= |d_a| != 0, dk = L*sk - 2pk, da = L*sa - 2pa, m inside, "
           "no exception: V_k(m) + V_k(sa - m) = sk", "unsat", planes,
           # z3's default solver decides this text in a second or not in 120 s, by the
           # order of the terms in its context (18 Dec 2026); the smt tactic in 0.3 s
           tactic="smt"),
    _lemma("real-symmetry-ends",
           "symmetric policy, p + q integral: the end voxels add up to p + q on every axis "
           "but one with d_k == 0 and p_k half way",
           "forall L >= 1, 2pk + dk = L*sk, not (dk = 0 and sk odd): "
           "end(p) + end(q) = sk", "unsat", ends),
    *(_refutation(dropped) for dropped in EXCEPTIONS),
)
