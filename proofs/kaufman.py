"""Group 5a: one step of Kaufman's DDA keeps its invariant and emits the spec's voxel.

This runs the code itself on z3 terms: :func:`voxline.reference.kaufman.step`
and :func:`voxline.reference.kaufman.tie_up`, exactly as ``reference``'s loop
calls them for one minor axis at step ``j`` (``1 <= j <= n``).

Invariant (I) at step ``j``, normalized frame (``u = n``, ``v = e``)::

    y   == Y(j - 1)
    err == 2*j*v - (2*y + 1)*u

Claim: (I) at ``j`` => the returned ``y'`` is ``Y(j)`` (the voxel emitted) and
(I) holds at ``j + 1``. Base case, in the same query: ``(err, y) = (2v - u, 0)``
is (I) at ``j = 1`` because ``Y(0) == 0``. By induction on ``j`` the loop emits
the spec's line for every length. The queries are unbounded.
"""

from __future__ import annotations

import z3
from voxline.reference import kaufman
from voxline.spec import TIES

from .lemma import Lemma, Query
from .model import FRAME, axis, frame, frame_y


def step_query(policy: str, bound: int | None) -> Query:
    """Counterexamples to "(I) at j and one ``kaufman.step`` give Y(j) and (I) at j+1"."""
    ax = axis()
    u, v = ax.u, ax.v
    j, y, err = z3.Int("j"), z3.Int("y"), z3.Int("err")
    y_prev, def_prev = frame_y("prev", policy, j - 1, ax)
    y_now, def_now = frame_y("now", policy, j, ax)
    y_zero, def_zero = frame_y("zero", policy, z3.IntVal(0), ax)
    invariant = [y == y_prev, err == 2 * j * v - (2 * y + 1) * u]
    # reference._walk: world value p_k + s*y is odd iff p_k odd xor y odd
    odd_here = z3.Xor(ax.p_odd, y % 2 == 1)
    at_tie = kaufman.tie_up(policy, j, u / 2, u % 2 == 1, ax.reflected, odd_here)
    err_next, y_next = kaufman.step(err, y, 2 * v, 2 * v - 2 * u, at_tie)
    claim = z3.And(
        y_zero == 0,
        y_next == y_now,
        err_next == 2 * (j + 1) * v - (2 * y_next + 1) * u,
    )
    facts = [*frame(ax, bound), j >= 1, j <= u, *def_prev, *def_now, *def_zero, *invariant]
    return Query(
        [*facts], claim,
        {"u": u, "v": v, "j": j, "y": y, "err": err, "reflected": ax.reflected,
         "p_odd": ax.p_odd, "Y(j)": y_now, "emitted y": y_next, "err after": err_next},
    )


def _lemma(policy: str) -> Lemma:
    return Lemma(
        name=f"kaufman-step-{policy}",
        group="5a Kaufman step",
        statement=f"{policy} policy: one step of reference.kaufman.step (with its tie_up) "
        "from invariant (I) at j emits Y(j) and re-establishes (I) at j+1; (I) holds at j=1",
        formula="y = Y(j-1), err = 2jv - (2y+1)u, 1 <= j <= u  =>  step(...) = (err', y') "
        "with y' = Y(j), err' = 2(j+1)v - (2y'+1)u; and Y(0) = 0",
        policy=policy,
        expected="unsat",
        build=lambda bound: step_query(policy, bound),
        world="reference._walk applies this step to every minor axis in world coordinates "
        "(p_k + s*y, reflected = s < 0, odd_here from the world voxel), which is the frame "
        "argument of voxline.proofs.model.",
        ties_to="code: voxline.reference.kaufman.step and tie_up evaluated on z3 terms, "
        "against the " + FRAME,
    )


def loop_query(policy: str, bound: int | None) -> Query:
    """Counterexamples to the loop's initial state, exit and special axes (with the step lemma,
    the whole loop by induction on ``j``).

    - initial: ``first_err(2v, u)`` and ``y = 0`` satisfy (I) at ``j = 1`` (``Y(0) = 0``);
    - exit: (I) at ``j = u + 1``, i.e. after the last step, has ``y = Y(u) = v``: the walk
      ends on ``q_k``;
    - driving axis (``v = u``): ``Y(j) = j`` for every ``j``, which is why ``_walk``
      moves it at every step without a decision variable;
    - constant axis (``v = 0``): ``Y(j) = 0``, which is why ``_walk`` never moves it.
    """
    ax = axis()
    u, v = ax.u, ax.v
    j = z3.Int("j")
    y_zero, def_zero = frame_y("zero", policy, z3.IntVal(0), ax)
    y_last, def_last = frame_y("last", policy, u, ax)
    y_j, def_j = frame_y("j", policy, j, ax)
    err0 = kaufman.first_err(2 * v, u)
    initial = z3.And(y_zero == 0, err0 == 2 * 1 * v - (2 * 0 + 1) * u)
    claim = z3.And(initial, y_last == v,
                   z3.Implies(v == u, y_j == j), z3.Implies(v == 0, y_j == 0))
    facts = [*frame(ax, bound), j >= 0, j <= u, *def_zero, *def_last, *def_j]
    return Query(facts, claim, {"u": u, "v": v, "j": j, "Y(0)": y_zero, "Y(u)": y_last,
                                "Y(j)": y_j, "first err": err0})


def _loop_lemma(policy: str) -> Lemma:
    return Lemma(
        name=f"kaufman-loop-{policy}",
        group="5a Kaufman step",
        statement=f"{policy} policy: reference.kaufman.first_err gives invariant (I) at j = 1; "
        "after the last step y = Y(u) = v (the walk ends on q_k); a driving axis has "
        "Y(j) = j and a constant axis Y(j) = 0 (the axes _walk moves without a decision)",
        formula="(first_err(2v, u), 0) satisfies (I) at j = 1, Y(0) = 0; Y(u) = v; "
        "v = u => Y(j) = j; v = 0 => Y(j) = 0",
        policy=policy, expected="unsat", build=lambda bound: loop_query(policy, bound),
        world="_walk: the driving axes step by s at every j, the constant axes stay, the "
        "minor axes run step() from first_err; with kaufman-step-* this is the loop's "
        "induction on j, for every length.",
        ties_to="code: voxline.reference.kaufman.first_err on z3 terms, against the " + FRAME,
    )


LEMMAS = (*(_lemma(p) for p in TIES), *(_loop_lemma(p) for p in TIES))
