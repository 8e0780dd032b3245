"""Group 2: reversing a line (walking q -> p) gives the same voxels, for four policies.

Claim, world coordinates of one axis: ``V(p, q, i) == V(q, p, n - i)`` for
``symmetric``, ``floor``, ``ceil`` and ``even``, and ``V_start(q, p, n - i) ==
V_end(p, q, i)``. In the frame of the forward walk the value is
``p_k + s*Y(i)``; the reverse walk starts at ``q_k = p_k + s*v`` with the
opposite sign, so its value is ``p_k + s*(v - Y'(u - i))`` where ``Y'`` is
taken on :func:`~voxline.proofs.model.reversed_axis`. The query states
``Y(i) + Y'(u - i) == v``.

One axis suffices: the spec rounds every coordinate on its own from
``(p_k, q_k, i, n)``, the reversal maps ``(p, q, i)`` to ``(q, p, n - i)`` for all
of them with the same ``n``, and ``0 <= v <= u`` covers the driving axis
(``v = u``) and constant axes (``v = 0``) too.
"""

from __future__ import annotations

import z3

from .lemma import Lemma, Query, Reformulation
from .model import (
    FRAME,
    axis,
    frame,
    frame_division,
    frame_round,
    frame_y,
    mirror_yup,
    reversed_axis,
)

WORLD = (
    "Per axis the forward value is p_k + s*Y(i) and the reverse value at n-i is "
    "q_k - s*Y'(n-i) = p_k + s*(v - Y'(n-i)); equal iff Y(i) + Y'(n-i) == v. Every "
    "coordinate is rounded on its own with the same n, so the voxels are equal."
)


def reversal(forward: str, backward: str, bound: int | None) -> Query:
    """Counterexamples to ``Y_forward(i) + Y'_backward(u - i) == v``."""
    ax = axis()
    back = reversed_axis(ax)
    i = z3.Int("i")
    y_f, def_f = frame_y("forward", forward, i, ax)
    y_b, def_b = frame_y("backward", backward, ax.u - i, back)
    facts = [*frame(ax, bound), i >= 0, i <= ax.u, *def_f, *def_b]
    return Query(
        [*facts], y_f + y_b == ax.v,
        {"u": ax.u, "v": ax.v, "i": i, "reflected": ax.reflected, "p_odd": ax.p_odd,
         "Y(i)": y_f, "Y'(u-i)": y_b},
    )


def reversal_candidate(forward: str, backward: str, bound: int | None) -> Query:
    """:func:`reversal` with the reverse walk's quotient a candidate proved in the claim.

    Both walks divide by ``2u``; the reverse one at ``u - i``, so its quotient
    is :func:`~voxline.proofs.model.mirror_yup` of the forward one. The claim is
    the candidate's division inequalities and ``Y(i) + Y'(u - i) == v``; the
    division is unique (``divmod-unique``), so the claim is :func:`reversal`'s.
    """
    ax = axis()
    back = reversed_axis(ax)
    i = z3.Int("i")
    y_f, def_f = frame_y("forward", forward, i, ax)
    yup_b = z3.Int("yup_backward")
    named = yup_b == mirror_yup(z3.Int("yup_forward"), i, ax)
    y_b = frame_round(backward, ax.u - i, back, yup_b)
    facts = [*frame(ax, bound), i >= 0, i <= ax.u, *def_f, named]
    claim = z3.And(*frame_division(yup_b, ax.u - i, back), y_f + y_b == ax.v)
    return Query(
        [*facts], claim,
        {"u": ax.u, "v": ax.v, "i": i, "reflected": ax.reflected, "p_odd": ax.p_odd,
         "Y(i)": y_f, "Y'(u-i)": y_b},
    )


#: why the even lemmas' cvc5 files declare the logic ALL
EVEN_LOGIC = ("; the file declares the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its "
              "budget even on the parity fact (v - y) mod 2 of the tie rule, which it proves "
              "at once under ALL")


def _lemma(forward: str, backward: str) -> Lemma:
    same = forward == backward
    name = f"reversal-{forward}" if same else f"reversal-{backward}-is-{forward}"
    said = (f"{forward} policy: the line from q to p is the line from p to q reversed"
            if same else
            f"the {backward} line from q to p is the {forward} line from p to q reversed")
    return Lemma(
        name=name,
        group="2 reversal",
        statement=said,
        formula=f"forall u, v, i, reflected, p_odd: Y_{forward}(i) + Y'_{backward}(u-i) = v "
        "(Y' on the reversed axis: reflected' = not reflected, p_odd' = p_odd xor v odd)",
        policy=forward if same else f"{backward} reversed = {forward}",
        expected="unsat",
        build=lambda bound: reversal(forward, backward, bound),
        world=WORLD, ties_to=FRAME,
        cvc5="required",
        cvc5_form=Reformulation(
            lambda bound: reversal_candidate(forward, backward, bound), "candidate",
            "yup_backward is given as mirror_yup(yup_forward) = (tie ? v + 1 - yup_forward : "
            "v - yup_forward) and its division inequalities move into the claim (cvc5 "
            "answers unknown on the original, with both quotients free)"
            + (EVEN_LOGIC if forward == "even" else ""),
            logic="ALL" if forward == "even" else None),
    )


LEMMAS = (
    *(_lemma(p, p) for p in ("symmetric", "floor", "ceil", "even")),
    _lemma("end", "start"),
)
