"""Group 1: central symmetry of the ``symmetric`` policy (the paper's symmetry lemma).

Claim, normalized frame: ``Y(i) + Y(u - i) == v`` for every ``0 <= i <= u``
with ``2i != u``; at ``2i == u`` the value is ``floor(v/2)`` on an axis the
normalization did not reflect and ``ceil(v/2)`` on one it did (the world's
lower integer). Both queries are unbounded: no limit on ``u``.
"""

from __future__ import annotations

import z3

from .lemma import Lemma, Query, Reformulation
from .model import (
    FRAME,
    TieRule,
    axis,
    frame,
    frame_division,
    frame_round,
    frame_y,
    mirror_yup,
    tie_down,
)
from .reformulate import named

WORLD = (
    "World voxel i is p + s*Y(i) per coordinate, s = sign(q - p); Y(i) + Y(n-i) == v "
    "gives V_k(i) + V_k(n-i) == p_k + q_k, i.e. V(n-i) = p + q - V(i) on every axis "
    "(v = 0 and v = n included), which is the central symmetry of the whole line."
)


def halves(bound: int | None, rule: TieRule = tie_down) -> Query:
    """Counterexamples to ``Y(i) + Y(u-i) == v`` with ``2i != u``."""
    ax = axis()
    i = z3.Int("i")
    y_i, def_i = frame_y("i", "symmetric", i, ax, rule)
    y_m, def_m = frame_y("mirror", "symmetric", ax.u - i, ax, rule)
    facts = [*frame(ax, bound), i >= 0, i <= ax.u, 2 * i != ax.u, *def_i, *def_m]
    return Query(
        [*facts], y_i + y_m == ax.v,
        {"u": ax.u, "v": ax.v, "i": i, "reflected": ax.reflected,
         "Y(i)": y_i, "Y(u-i)": y_m},
    )


def halves_candidate(bound: int | None, rule: TieRule = tie_down) -> Query:
    """:func:`halves` with the mirror's quotient given as a candidate proved in the claim.

    ``yup_mirror`` is defined as :func:`~voxline.proofs.model.mirror_yup` of
    ``yup_i`` (a hypothesis that names it); the claim is its division
    inequalities and ``Y(i) + Y(u-i) == v``. By the uniqueness of Euclidean
    division (``divmod-unique`` with divisor ``2u``) the candidate is the
    quotient :func:`halves` leaves free, so the claim is the same.
    """
    ax = axis()
    i = z3.Int("i")
    y_i, def_i = frame_y("i", "symmetric", i, ax, rule)
    yup_m = z3.Int("yup_mirror")
    named = yup_m == mirror_yup(z3.Int("yup_i"), i, ax)
    y_m = frame_round("symmetric", ax.u - i, ax, yup_m, rule)
    facts = [*frame(ax, bound), i >= 0, i <= ax.u, 2 * i != ax.u, *def_i, named]
    claim = z3.And(*frame_division(yup_m, ax.u - i, ax), y_i + y_m == ax.v)
    return Query(
        [*facts], claim,
        {"u": ax.u, "v": ax.v, "i": i, "reflected": ax.reflected,
         "Y(i)": y_i, "Y(u-i)": y_m},
    )


def middle(bound: int | None, rule: TieRule = tie_down) -> Query:
    """Counterexamples to ``Y(u/2) == (ceil if reflected else floor)(v/2)``."""
    ax = axis()
    i = z3.Int("i")
    y_i, def_i = frame_y("i", "symmetric", i, ax, rule)
    world_lower = z3.If(ax.reflected, (ax.v + 1) / 2, ax.v / 2)
    facts = [*frame(ax, bound), 2 * i == ax.u, *def_i]
    return Query(
        [*facts], y_i == world_lower,
        {"u": ax.u, "v": ax.v, "i": i, "reflected": ax.reflected, "Y(i)": y_i},
    )


LEMMAS = (
    Lemma(
        name="symmetry",
        group="1 central symmetry",
        statement="symmetric policy: Y(i) + Y(u-i) == v for every 0 <= i <= u with 2i != u",
        formula="forall u >= 1, 0 <= v <= u, 0 <= i <= u, 2i != u: Y(i) + Y(u-i) = v",
        policy="symmetric",
        expected="unsat",
        build=halves,
        world=WORLD, ties_to=FRAME,
        cvc5="required",
        cvc5_form=Reformulation(
            halves_candidate, "candidate",
            "yup_mirror is given as mirror_yup(yup_i) = (tie ? v + 1 - yup_i : v - yup_i) and "
            "its division inequalities move into the claim (cvc5 answers unknown on the "
            "original, with both quotients free)"),
    ),
    Lemma(
        name="symmetry-middle",
        group="1 central symmetry",
        statement="symmetric policy: at 2i == u, Y(i) is floor(v/2) on an unreflected axis "
        "and ceil(v/2) on a reflected one (the world's lower integer)",
        formula="forall u = 2i >= 1, 0 <= v <= u: Y(i) = (reflected ? ceil(v/2) : floor(v/2))",
        policy="symmetric",
        expected="unsat",
        build=middle,
        world="Reflected means s = -1: world value p - Y, so ceil(v/2) in the frame is the "
        "lower world integer, as the spec's rule for 2i == n demands.",
        ties_to=FRAME,
        cvc5="required",
        cvc5_form=Reformulation(
            lambda bound: named(middle(bound)), "named",
            "each product of two variables (i*v, u*yup_i, ...) is a fresh m<k> == x*y (cvc5 "
            "runs out of its budget on the original)"),
    ),
)
