"""Group 8r: the line and the walk between real endpoints, on the spec's own functions, unbounded.

The queries evaluate :func:`voxline.spec.real.plane_coordinate` (with
:func:`~voxline.spec.real.tie_goes_down`, :func:`voxline.spec.line.nearest`),
:func:`voxline.spec.real.end_coordinate` and
:func:`voxline.spec.real_walk.axis_crossings` on z3 terms, and for the
integer-endpoint agreement :func:`voxline.spec.line.coordinate` beside them.
Nothing of the real spec is restated; Python's division is
:mod:`voxline.proofs.symbolic`'s (a symbolic divisor: Euclidean definition).

Coordinates are the scaled integers of ``spec.real``: ``pk = L*p_k``,
``dk = L*d_k``, ``pa = L*p_a``, ``da = L*d_a``, the scale ``L >= 1``, any
signs; a rational endpoint is every such tuple, so "for all integers" here is
"for all rational endpoints".

- ``real-is-spec-<policy>``: for integer endpoints (``L = 1``) the voxel on the
  plane ``m = p_a + sign(d_a)*i``, ``0 < i < n = |d_a|``, is
  ``spec.line.coordinate(p_k, q_k, i, n)``; ``real-ends-are-spec``: the end
  voxels of integer endpoints are ``p`` and ``q`` (every policy). With the
  planes being the steps ``0 < i < n`` (``spec.real._planes``, argued: ``range``
  from ``p_a + 1`` to ``q_a - 1``) this is ``spec.real.line == spec.line``.
- ``real-within-half-<policy>``: every plane voxel is within 1/2 of the
  crossing point ``S_k(t_m)`` (``|2*(V*den - num)| <= den``).
- ``real-connected-<policy>``: two consecutive planes give coordinates at
  most 1 apart when ``|d_k| <= |d_a|`` (every policy but ``even``);
  ``real-connected-even``: refuted (``sat``); ``real-connected-integer-rule``:
  the integer ``symmetric`` rule without the steep-axis exception is refuted
  too (``sat``): the exception is needed.
- ``real-connected-start-<policy>``: the start voxel and the voxel on the first
  plane are at most 1 apart on every minor axis, and the driving coordinate
  steps by 0 or 1; ``real-connected-end-<policy>``: the same for the last plane
  and the end voxel.
- ``real-reversal-<policy>``: the reversed segment gives the same plane voxel
  (``symmetric``, ``floor``, ``ceil``, ``even``; ``end`` reversed is ``start``),
  and its start voxel is the forward end voxel.
- ``real-walk-axis``: ``axis_crossings``: the start voxel holds ``p_k``; the
  crossings are strictly inside ``(0, 1)``; after ``count`` moves the voxel
  holds ``q_k``: the walk's count and containment of its ends.
"""

from __future__ import annotations

import z3
from voxline.spec import real as spec_real
from voxline.spec import real_walk as spec_walk
from voxline.spec.inputs import TIES

from .lemma import Lemma, Query
from .model import spec_line
from .symbolic import Candidate, Free, evaluate

GROUP = "8r real endpoints"
SPEC = ("the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with "
        "tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated "
        "on z3 terms")
WORLD = ("Scaled coordinates: every rational endpoint is an integer tuple over one "
         "scale L >= 1, so all integers here are all rational endpoints; each coordinate "
         "of a plane voxel is plane_coordinate on its own, with the same m.")
UNORIENTED = ("symmetric", "floor", "ceil", "even")
#: the spec's tie rule, kept before :func:`connected` swaps in :func:`integer_rule`
SPEC_TIE_RULE = spec_real.tie_goes_down


def _abs(x):
    return z3.If(x < 0, -x, x)


def _plane(ties: str, pk, dk, pa, da, m, scale, tag: str):
    """``plane_coordinate`` on terms, its one symbolic division free; with the pair."""
    v, run = evaluate(spec_real.plane_coordinate, ties, pk, dk, pa, da, m, scale,
                      plan=[Free(f"lower{tag}", f"rem{tag}")])
    _, _, lower, rem = run.done[0]
    return v, run.hypotheses, lower, rem


def is_spec(ties: str, bound: int | None) -> Query:
    """Counterexamples to: integer endpoints, plane ``p_a + s*i``: the spec's ``coordinate``."""
    a, b, pa, n, i, s = z3.Ints("a b pa n i s")
    facts = [n >= 2, 0 < i, i < n, _abs(b - a) <= n, z3.Or(s == 1, s == -1)]
    if bound is not None:
        facts.append(n <= bound)
    v_real, hyps, lower, rem = _plane(ties, a, b - a, pa, s * n, pa + s * i, 1, "")
    v_spec, run = evaluate(spec_line.coordinate, a, b, i, n, ties, plan=[Candidate(lower, rem)])
    claim = z3.And(*run.obligations, v_real == v_spec)
    return Query([*facts, *hyps], claim,
                 {"a": a, "b": b, "pa": pa, "n": n, "i": i, "s": s,
                  "real": v_real, "spec": v_spec})


def ends_are_spec(bound: int | None) -> Query:
    """Counterexamples to: integer endpoints give end voxels ``p`` and ``q``, every policy."""
    a, b, d = z3.Ints("a b d")
    facts = [d == b - a] + ([] if bound is None else [_abs(d) <= bound])
    goals = []
    for ties in TIES:
        at_p, _ = evaluate(spec_real.end_coordinate, ties, a, d, 1, False)
        at_q, _ = evaluate(spec_real.end_coordinate, ties, b, d, 1, True)
        goals += [at_p == a, at_q == b]
    return Query(facts, z3.And(*goals), {"a": a, "b": b, "d": d})


def _general(bound: int | None):
    pk, dk, pa, da, m, scale = z3.Ints("pk dk pa da m scale")
    facts = [scale >= 1, da != 0, _abs(dk) <= _abs(da)]
    if bound is not None:
        facts.append(scale <= bound)
    return (pk, dk, pa, da, m, scale), facts


def within_half(ties: str, bound: int | None) -> Query:
    """Counterexamples to ``|V - S_k(t_m)| <= 1/2`` at any plane ``m``."""
    (pk, dk, pa, da, m, scale), facts = _general(bound)
    v, hyps, _, _ = _plane(ties, pk, dk, pa, da, m, scale, "")
    sign = z3.If(da < 0, -1, 1)
    num, den = (pk * da + (m * scale - pa) * dk) * sign, scale * da * sign
    claim = _abs(2 * (v * den - num)) <= den
    return Query([*facts, *hyps], claim, {"pk": pk, "dk": dk, "pa": pa, "da": da, "m": m,
                                          "scale": scale, "V": v})


def connected(ties: str, bound: int | None, rule=None) -> Query:
    """Counterexamples to ``|V(m + s) - V(m)| <= 1``, ``s = sign(d_a)``, ``|d_k| <= |d_a|``."""
    (pk, dk, pa, da, m, scale), facts = _general(bound)
    s = z3.If(da < 0, -1, 1)
    # the rule plane_coordinate reads: its own module's (a planted copy has a module of its own)
    scope = spec_real.plane_coordinate.__globals__
    if rule is not None:
        saved, scope["tie_goes_down"] = scope["tie_goes_down"], rule
    try:
        v0, h0, _, _ = _plane(ties, pk, dk, pa, da, m, scale, "_0")
        v1, h1, _, _ = _plane(ties, pk, dk, pa, da, m + s, scale, "_1")
    finally:
        if rule is not None:
            scope["tie_goes_down"] = saved
    inside = [(m * scale - pa) * s > 0, ((m + s) * scale - pa - da) * s < 0]
    return Query([*facts, *inside, *h0, *h1], _abs(v1 - v0) <= 1,
                 {"pk": pk, "dk": dk, "pa": pa, "da": da, "m": m, "scale": scale,
                  "V(m)": v0, "V(m+s)": v1})


def integer_rule(ties, tnum, tden, dk, equal, lower):
    """The integer ``symmetric`` rule read for real endpoints, without the steep exception."""
    return SPEC_TIE_RULE(ties, tnum, tden, dk, False, lower)


def connected_start(ties: str, bound: int | None) -> Query:
    """Counterexamples to: the start voxel and the first plane's voxel are neighbours."""
    (pk, dk, pa, da, m, scale), facts = _general(bound)
    s = z3.If(da < 0, -1, 1)
    first = z3.Int("first")  # the first plane strictly past p_a: p_a < first <= p_a + 1
    facts += [(first * scale - pa) * s > 0, ((first - s) * scale - pa) * s <= 0,
              ((first * scale) - pa - da) * s < 0]
    start_k, run_k = evaluate(spec_real.end_coordinate, ties, pk, dk, scale, False,
                              plan=[Free("up_k", "r_k")])
    start_a, run_a = evaluate(spec_real.end_coordinate, ties, pa, da, scale, False,
                              plan=[Free("up_a", "r_a")])
    v, hyps, _, _ = _plane(ties, pk, dk, pa, da, first, scale, "")
    step = (first - start_a) * s
    claim = z3.And(_abs(v - start_k) <= 1, step >= 0, step <= 1)
    return Query([*facts, *run_k.hypotheses, *run_a.hypotheses, *hyps], claim,
                 {"pk": pk, "dk": dk, "pa": pa, "da": da, "scale": scale, "first": first,
                  "start_k": start_k, "start_a": start_a, "V(first)": v})


def connected_end(ties: str, bound: int | None) -> Query:
    """Counterexamples to: the last plane's voxel and the end voxel are neighbours."""
    (pk, dk, pa, da, m, scale), facts = _general(bound)
    s = z3.If(da < 0, -1, 1)
    qk, qa = pk + dk, pa + da
    last = z3.Int("last")  # the last plane strictly before q_a: q_a - 1 <= last < q_a
    facts += [(last * scale - qa) * s < 0, ((last + s) * scale - qa) * s >= 0,
              (last * scale - pa) * s > 0]
    end_k, run_k = evaluate(spec_real.end_coordinate, ties, qk, dk, scale, True,
                            plan=[Free("up_k", "r_k")])
    end_a, run_a = evaluate(spec_real.end_coordinate, ties, qa, da, scale, True,
                            plan=[Free("up_a", "r_a")])
    v, hyps, _, _ = _plane(ties, pk, dk, pa, da, last, scale, "")
    step = (end_a - last) * s
    claim = z3.And(_abs(end_k - v) <= 1, step >= 0, step <= 1)
    return Query([*facts, *run_k.hypotheses, *run_a.hypotheses, *hyps], claim,
                 {"pk": pk, "dk": dk, "pa": pa, "da": da, "scale": scale, "last": last,
                  "end_k": end_k, "end_a": end_a, "V(last)": v})


def reversal(forward: str, backward: str, bound: int | None) -> Query:
    """Counterexamples to: reversed, the plane voxel and the start voxel are the forward ones."""
    (pk, dk, pa, da, m, scale), facts = _general(bound)
    v_f, hyps, lower, rem = _plane(forward, pk, dk, pa, da, m, scale, "")
    v_b, back = evaluate(spec_real.plane_coordinate, backward, pk + dk, -dk, pa + da, -da, m,
                         scale, plan=[Candidate(lower, rem)])
    end_f, run_e = evaluate(spec_real.end_coordinate, forward, pk + dk, dk, scale, True,
                            plan=[Free("up", "r")])
    _, _, up, r = run_e.done[0]
    start_b, run_s = evaluate(spec_real.end_coordinate, backward, pk + dk, -dk, scale, False,
                              plan=[Candidate(up, r)])
    claim = z3.And(*back.obligations, *run_s.obligations, v_f == v_b, end_f == start_b)
    return Query([*facts, *hyps, *run_e.hypotheses], claim,
                 {"pk": pk, "dk": dk, "pa": pa, "da": da, "m": m, "scale": scale,
                  "forward": v_f, "backward": v_b})


def walk_axis(bound: int | None) -> Query:
    """Counterexamples to the walk's per-axis count and containment (``axis_crossings``)."""
    pk, qk, scale = z3.Ints("pk qk scale")
    facts = [scale >= 1, pk != qk]
    if bound is not None:
        facts.append(scale <= bound)
    plan = [Free(f"q{j}", f"r{j}") for j in range(3)]
    (start, count, first), run = evaluate(spec_walk.axis_crossings, pk, qk, scale, plan=plan)
    s = z3.If(qk > pk, 1, -1)
    size = 2 * _abs(qk - pk)
    last = start + s * count
    claim = z3.And(
        _abs(2 * start * scale - 2 * pk) <= scale,  # the start voxel holds p_k
        _abs(2 * last * scale - 2 * qk) <= scale,  # count moves later it holds q_k
        z3.Implies(count > 0, z3.And(first > 0, first + 2 * scale * (count - 1) < size)),
        z3.Or(count == 0, first <= 2 * scale),
        count >= 0,
    )
    return Query([*facts, *run.hypotheses], claim,
                 {"pk": pk, "qk": qk, "scale": scale, "start": start, "count": count})


def _lemma(name, statement, formula, policy, expected, build) -> Lemma:
    return Lemma(name=name, group=GROUP, statement=statement, formula=formula, policy=policy,
                 expected=expected, build=build, world=WORLD, ties_to=SPEC)


def _policy_lemmas(ties: str) -> tuple[Lemma, ...]:
    lemmas = [
        _lemma(f"real-is-spec-{ties}",
               f"{ties} policy, integer endpoints: the real line's voxel on the plane "
               "p_a + sign(d_a)*i (0 < i < n) is spec.line's V_k(i)",
               "forall a, b, pa, n >= 2, 0 < i < n, |b - a| <= n, s = +-1: "
               "plane_coordinate(a, b-a, pa, s*n, pa + s*i, 1) = coordinate(a, b, i, n)",
               ties, "unsat", lambda bound: is_spec(ties, bound)),
        _lemma(f"real-within-half-{ties}",
               f"{ties} policy: every plane voxel is within 1/2 of the crossing point",
               "forall L >= 1, d_a != 0, pk, dk, pa, m: |V - S_k(t_m)| <= 1/2",
               ties, "unsat", lambda bound: within_half(ties, bound)),
        _lemma(f"real-connected-{ties}",
               f"{ties} policy: consecutive planes' voxels differ by at most 1 on every axis"
               if ties != "even" else
               "REFUTED (kept as a record): even policy: consecutive planes' voxels differ "
               "by at most 1 (two ties 1 apart round to even integers 2 apart)",
               "forall L >= 1, |d_k| <= |d_a| != 0, both planes inside: "
               "|V(m + s) - V(m)| <= 1",
               ties, "sat" if ties == "even" else "unsat",
               lambda bound: connected(ties, bound)),
    ]
    if ties != "even":
        lemmas.append(_lemma(
            f"real-connected-start-{ties}",
            f"{ties} policy: the start voxel and the first plane's voxel are neighbours "
            "(minor axes within 1, the driving axis steps by 0 or 1)",
            "forall L >= 1, |d_k| <= |d_a| != 0, first plane past p_a inside the segment: "
            "|V(first) - V_start| <= 1, 0 <= (first - V_start_a)*s <= 1",
            ties, "unsat", lambda bound: connected_start(ties, bound)))
        lemmas.append(_lemma(
            f"real-connected-end-{ties}",
            f"{ties} policy: the last plane's voxel and the end voxel are neighbours "
            "(minor axes within 1, the driving axis steps by 0 or 1)",
            "forall L >= 1, |d_k| <= |d_a| != 0, last plane before q_a inside the segment: "
            "|V_end - V(last)| <= 1, 0 <= (V_end_a - last)*s <= 1",
            ties, "unsat", lambda bound: connected_end(ties, bound)))
    return tuple(lemmas)


def _reversal_lemma(forward: str, backward: str) -> Lemma:
    same = forward == backward
    name = f"real-reversal-{forward}" if same else f"real-reversal-{backward}-is-{forward}"
    said = (f"{forward} policy: the segment from q to p has the same plane voxels, and its "
            "start voxel is the forward end voxel" if same else
            f"the {backward} line from q to p is the {forward} line from p to q reversed "
            "(plane voxels and ends)")
    return _lemma(name, said,
                  f"forall L >= 1, pk, dk, pa, da != 0, m: plane_{backward}(q, -d, m) = "
                  f"plane_{forward}(p, d, m), start_{backward}(q, -d) = end_{forward}(p, d)",
                  forward if same else f"{backward} reversed = {forward}", "unsat",
                  lambda bound: reversal(forward, backward, bound))


LEMMAS: tuple[Lemma, ...] = (
    _lemma("real-ends-are-spec",
           "integer endpoints: the end voxels are p and q, every policy",
           "forall a, b, d = b - a: end_coordinate(a, d, 1, at p) = a, "
           "end_coordinate(b, d, 1, at q) = b", "all", "unsat", ends_are_spec),
    *(lemma for ties in TIES for lemma in _policy_lemmas(ties)),
    _lemma("real-connected-integer-rule",
           "REFUTED (kept as a record): symmetric policy without the steep-axis exception "
           "(spec.line's rule read for real endpoints) keeps consecutive planes' voxels "
           "within 1 (it jumps 2 at the middle: the exception is needed)",
           "forall L >= 1, |d_k| <= |d_a| != 0: |V(m + s) - V(m)| <= 1 with equal := False",
           "symmetric", "sat", lambda bound: connected("symmetric", bound, integer_rule)),
    *(_reversal_lemma(p, p) for p in UNORIENTED),
    _reversal_lemma("end", "start"),
    _lemma("real-walk-axis",
           "walk, one axis, rational endpoints: the start voxel holds p_k, every crossing "
           "is strictly inside (0, 1), and after count moves the voxel holds q_k",
           "forall L >= 1, pk != qk: |start - p_k| <= 1/2, |start + s*count - q_k| <= 1/2, "
           "0 < t_1 < ... < t_count < 1", "all", "unsat", walk_axis),
)
