"""Group 8r, the walk between real endpoints: containment and reversal, unbounded.

The queries evaluate :func:`voxline.spec.real_walk.axis_crossings`,
:func:`~voxline.spec.real_walk.crossing_time` and
:func:`voxline.spec.corners.moves_first` on z3 terms over the scaled integers
(``pk = L*p_k``, ``qk = L*q_k``, ``L >= 1``: every rational endpoint). The walk's
voxel on axis ``k`` after ``c`` moves on it is ``start + sign(d_k)*c``; the
``c``-th move is made at ``crossing_time(first, L, 2|qk - pk|, c - 1)``
(``iter_corners``).

- ``real-walk-meets-segment``: at any time ``T`` in ``[0, 1]``, a voxel whose
  count on the axis lies between the crossings made before ``T`` and those made
  by ``T`` is within 1/2 of ``S_k(T)``. A voxel of the walk is entered at the
  time ``T`` of its move (``T = 0`` for the first), and every axis then has
  such a count (the axes crossing at ``T`` are before or after their move, the
  others have none at ``T``), all at the same ``T``: the voxel's closed cube
  holds ``S(T)``, so the walk lies in the supercover.
- ``real-walk-reversal-axis``: the walk from ``q`` to ``p`` has on every axis
  the same count, starts where the forward walk ends on that axis, and makes
  its ``j``-th crossing at ``1 - t`` of the forward ``(count + 1 - j)``-th.
- ``real-walk-reversal-corner-<policy>``: at a corner of two axes of a real
  segment (the same crossing time), the reversed walk (at ``1 - t``, the
  direction flipped) passes through the same middle voxel of the corner chain
  (it moves the two axes in the reverse order). ``symmetric``: proved;
  with the axis-count lemma the reversed walk is the forward walk reversed.
  The axis orders ``xyz`` and ``yxz``: refuted (``sat``), with the segment
  (searched among those with ``p_0 = j + 1/4``: a refutation may narrow its
  search, and its segment is then one no integer lemma of group 7 gave).
"""

from __future__ import annotations

import z3
from voxline.spec import corners as spec_corners
from voxline.spec import real_walk as spec_walk

from .lemma import Lemma, Query, Reformulation
from .real import GROUP, _abs
from .symbolic import Candidate, Free, evaluate

SPEC = ("the spec's own voxline.spec.real_walk.axis_crossings and crossing_time, and "
        "voxline.spec.corners.moves_first, evaluated on z3 terms")
WORLD = ("Scaled coordinates: every rational endpoint is an integer tuple over one scale "
         "L >= 1; each axis of a walk voxel on its own, every axis at the same time.")


def _sign(pk, qk):
    return z3.If(qk > pk, 1, z3.If(qk < pk, -1, 0))


def _axis(pk, qk, scale, tag: str, plan=None):
    plan = plan or [Free(f"q{j}{tag}", f"r{j}{tag}") for j in range(3)]
    return evaluate(spec_walk.axis_crossings, pk, qk, scale, plan=plan)


def meets(bound: int | None) -> Query:
    """Counterexamples to: a count between those before and by ``T`` is within 1/2 of ``S_k(T)``."""
    pk, qk, scale, c, tn, td = z3.Ints("pk qk scale c tn td")
    facts = [scale >= 1, td >= 1, 0 <= tn, tn <= td]
    if bound is not None:
        facts += [scale <= bound, td <= bound]
    (start, count, first), run = _axis(pk, qk, scale, "")
    size = 2 * _abs(qk - pk)
    made = spec_walk.crossing_time(first, scale, size, c - 1)  # the c-th crossing
    after = spec_walk.crossing_time(first, scale, size, c)  # the (c + 1)-th
    facts += [0 <= c, c <= count,
              z3.Or(c == 0, made[0] * td <= tn * made[1]),  # c <= crossings by T
              z3.Or(c == count, after[0] * td >= tn * after[1])]  # c >= crossings before T
    voxel = start + _sign(pk, qk) * c
    claim = _abs(2 * (voxel * scale * td - (pk * td + tn * (qk - pk)))) <= scale * td
    return Query([*facts, *run.hypotheses], claim,
                 {"pk": pk, "qk": qk, "scale": scale, "tn": tn, "td": td, "c": c,
                  "start": start, "count": count, "voxel": voxel})


def reversal_axis(bound: int | None) -> Query:
    """Counterexamples to: reversed, the same count, the forward end, the mirrored times."""
    pk, qk, scale, j = z3.Ints("pk qk scale j")
    facts = [scale >= 1] + ([] if bound is None else [scale <= bound])
    (start, count, first), run = _axis(pk, qk, scale, "")
    lower, upper, _ = (done[2:] for done in run.done)
    plan = [Candidate(*lower), Candidate(*upper), Free("q2_back", "r2_back")]
    (start_b, count_b, first_b), back = _axis(qk, pk, scale, "_back", plan)
    size = 2 * _abs(qk - pk)
    at_b = spec_walk.crossing_time(first_b, scale, size, j - 1)
    at_f = spec_walk.crossing_time(first, scale, size, count - j)
    mirrored = z3.Implies(z3.And(1 <= j, j <= count),
                          z3.And(at_b[1] == at_f[1], at_b[0] == at_f[1] - at_f[0]))
    claim = z3.And(*back.obligations, count_b == count,
                   start_b == start + _sign(pk, qk) * count, mirrored)
    return Query([*facts, *run.hypotheses, *back.hypotheses], claim,
                 {"pk": pk, "qk": qk, "scale": scale, "j": j, "start": start, "count": count,
                  "start reversed": start_b, "count reversed": count_b})


def _moves_first(policy: str, k: int, m: int, num, den, forward) -> z3.BoolRef:
    value = spec_corners.moves_first(policy, k, m, num, den, forward)
    return value if isinstance(value, z3.BoolRef) else z3.BoolVal(value)


def reversal_corner(policy: str, bound: int | None) -> Query:
    """Counterexamples to: at a corner of axes 0 and 1 the reversed walk has the same middle voxel.

    Forward, the chain at ``t`` starts with ``c_k - 1`` moves made on axis ``k``;
    the reversed walk meets the corner at ``1 - t`` with ``count_k - c_k`` made,
    from its start ``start_k + s_k*count_k`` (``real-walk-reversal-axis``).
    """
    p0, q0, p1, q1, scale, c0, c1 = z3.Ints("p0 q0 p1 q1 scale c0 c1")
    facts = [scale >= 1] + ([] if bound is None else [scale <= bound])
    (start0, count0, first0), run0 = _axis(p0, q0, scale, "_0")
    (start1, count1, first1), run1 = _axis(p1, q1, scale, "_1")
    num, den = spec_walk.crossing_time(first0, scale, 2 * _abs(q0 - p0), c0 - 1)
    other = spec_walk.crossing_time(first1, scale, 2 * _abs(q1 - p1), c1 - 1)
    facts += [1 <= c0, c0 <= count0, 1 <= c1, c1 <= count1,
              num * other[1] == other[0] * den]  # both axes cross at t = num/den
    if policy != "symmetric":  # a refutation: look for one with p_0 = j + 1/4, not an integer
        facts += [scale == 4, p0 % 4 == 1]
    forward = z3.Or(p0 < q0, z3.And(p0 == q0, p1 <= q1))  # p <= q lexicographically
    x_first = _moves_first(policy, 0, 1, num, den, forward)
    x_first_back = _moves_first(policy, 0, 1, den - num, den, z3.Not(forward))
    axes = ((start0, count0, c0, _sign(p0, q0), x_first, x_first_back),
            (start1, count1, c1, _sign(p1, q1), z3.Not(x_first), z3.Not(x_first_back)))
    middle, middle_back = [], []
    for start, count, c, step, moved, moved_back in axes:
        middle.append(start + step * (c - 1 + z3.If(moved, 1, 0)))
        middle_back.append(start + step * count - step * (count - c + z3.If(moved_back, 1, 0)))
    claim = z3.And(*(a == b for a, b in zip(middle, middle_back, strict=True)))
    return Query([*facts, *run0.hypotheses, *run1.hypotheses], claim,
                 {"p0": p0, "q0": q0, "p1": p1, "q1": q1, "scale": scale, "c0": c0,
                  "c1": c1, "t num": num, "t den": den, "forward": forward,
                  "middle x": middle[0], "middle y": middle[1],
                  "reversed middle x": middle_back[0], "reversed middle y": middle_back[1]})


#: the lemmas cvc5 1.4.2 decides within its budget only in the logic ALL (tried 18 Dec 2026)
IN_LOGIC_ALL = frozenset({"real-walk-reversal-axis", "real-walk-reversal-corner-symmetric"})
NOTE = ("the same query, declared in the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its "
        "budget on it")


def _lemma(name, statement, formula, policy, expected, build) -> Lemma:
    form = Reformulation(build, "relogic", NOTE, logic="ALL") if name in IN_LOGIC_ALL else None
    return Lemma(name=name, group=GROUP, statement=statement, formula=formula, policy=policy,
                 expected=expected, build=build, world=WORLD, ties_to=SPEC, cvc5_form=form)


def _corner_lemma(policy: str) -> Lemma:
    proved = policy == "symmetric"
    said = "" if proved else "REFUTED (kept as a record; the symmetric policy is needed): "
    return _lemma(
        f"real-walk-reversal-corner-{policy}",
        f"{said}{policy} corners, rational endpoints: at every corner of two axes the walk "
        "from q to p (at 1 - t, direction flipped) passes through the same middle voxel"
        + ("" if proved else " (the counterexample searched with p_0 = j + 1/4)"),
        "forall L >= 1, p, q, crossings c0, c1 at the same t: "
        "middle(p, q, t) = middle(q, p, 1 - t)",
        policy, "unsat" if proved else "sat", lambda bound: reversal_corner(policy, bound))


LEMMAS: tuple[Lemma, ...] = (
    _lemma("real-walk-meets-segment",
           "walk, rational endpoints: every voxel of the walk holds the segment's point at "
           "the time of its move (the walk lies in the supercover)",
           "forall L >= 1, pk, qk, 0 <= T <= 1, before(T) <= c <= by(T): "
           "|start + s*c - S_k(T)| <= 1/2", "all", "unsat", meets),
    _lemma("real-walk-reversal-axis",
           "walk, rational endpoints, one axis: from q to p the same count of crossings, the "
           "start is the forward walk's end, and the j-th crossing is at 1 - t of the "
           "forward (count + 1 - j)-th",
           "forall L >= 1, pk, qk: count(q, p) = count(p, q), start(q, p) = start(p, q) + "
           "s*count, t_j(q, p) = 1 - t_(count+1-j)(p, q)", "all", "unsat", reversal_axis),
    *(_corner_lemma(policy) for policy in ("symmetric", "xyz", "yxz")),
)
