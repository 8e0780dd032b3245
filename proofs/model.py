"""The spec's own rounding on z3 terms, read in the normalized frame of one axis.

Every ``Y(i)`` of a query is computed by :mod:`voxline.spec.line` itself:
:func:`~voxline.spec.line.numerator`, :func:`~voxline.spec.line.rounded` (and
through it :func:`~voxline.spec.line.nearest` and
:func:`~voxline.spec.line.tie_goes_down`) run on z3 terms. What cannot be
shared is restated here, and only that:

- the division: the spec takes ``lower, rem = divmod(numerator, n)``; a query
  introduces ``lower`` and ``rem`` with their definition
  ``numerator == n*lower + rem, 0 <= rem < n`` (the Euclidean quotient, which is
  Python's for ``n >= 1``; unique, see the lemma ``divmod-unique``);
- the frame. One axis of a line of ``u = n >= 1`` steps runs from
  ``a = p_k`` to ``b = a + s*v`` (``0 <= v <= u``, ``s = -1`` when
  ``reflected``), and ``Y(i) = s*(V_k(i) - a)``. The start is
  ``a = 1`` when ``p_odd`` and ``a = 0`` otherwise; every other start follows
  by the translation lemmas (``translation-*``: shifting ``p_k`` and ``q_k``
  by ``t``, even ``t`` for ``even``, shifts ``V_k`` by ``t``), and the
  world-coordinate lemmas (:mod:`.world`) take ``a`` and ``b`` free.

The driving axis (``v = u``) and a constant axis (``v = 0``) are the two ends of
the same frame, so a claim proved for every ``0 <= v <= u`` covers every
coordinate of a voxel; the spec rounds each coordinate on its own.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import NamedTuple

import z3
from voxline.spec import TIES

#: ``voxline.spec.line`` the module (the package ``voxline.spec`` exports a function
#: of the same name).
spec_line = importlib.import_module("voxline.spec.line")

SPEC = ("spec: voxline.spec.line.numerator and rounded (with nearest and tie_goes_down) "
        "evaluated on z3 terms; divmod restated by its definition")
FRAME = ("spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's "
         "own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>")


class Axis(NamedTuple):
    """One axis in the normalized frame: ``u`` steps, ``v`` moves, two world facts."""

    u: z3.ArithRef
    v: z3.ArithRef
    reflected: z3.BoolRef
    p_odd: z3.BoolRef


def axis() -> Axis:
    """The free axis of a query: constants ``u``, ``v``, ``reflected``, ``p_odd``."""
    return Axis(z3.Int("u"), z3.Int("v"), z3.Bool("reflected"), z3.Bool("p_odd"))


def reversed_axis(ax: Axis) -> Axis:
    """The same axis walked from ``q`` to ``p``: reflection flips, the start is ``q_k``.

    ``q_k = p_k + s*v``, so ``q_k`` is odd exactly when ``p_odd xor (v odd)``.
    """
    return Axis(ax.u, ax.v, z3.Not(ax.reflected), z3.Xor(ax.p_odd, ax.v % 2 == 1))


def frame(ax: Axis, bound: int | None) -> list[z3.BoolRef]:
    """``1 <= u``, ``0 <= v <= u``, and ``u <= bound`` when a bound is given."""
    facts = [ax.u >= 1, ax.v >= 0, ax.v <= ax.u]
    if bound is not None:
        facts.append(ax.u <= bound)
    return facts


def division(tag: str, numerator: z3.ArithRef, n: z3.ArithRef
             ) -> tuple[z3.ArithRef, z3.ArithRef, list[z3.BoolRef]]:
    """``(lower, rem, definition)``: ``divmod(numerator, n)`` for ``n >= 1``, as facts."""
    lower, rem = z3.Int(f"lower_{tag}"), z3.Int(f"rem_{tag}")
    return lower, rem, [numerator == n * lower + rem, 0 <= rem, rem < n]


def coordinate(tag: str, a: z3.ArithRef, b: z3.ArithRef, i: z3.ArithRef, n: z3.ArithRef,
               ties: str) -> tuple[z3.ArithRef, list[z3.BoolRef]]:
    """``(V_k(i), definition)``: ``spec.line.coordinate(a, b, i, n, ties)`` on z3 terms."""
    lower, rem, definition = division(tag, spec_line.numerator(a, b, i, n), n)
    return spec_line.rounded(lower, rem, a, b, i, n, ties), definition


def start(ax: Axis, policy: str) -> z3.ArithRef:
    """``p_k`` of the frame: for ``even``, 1 if ``p_odd`` else 0; 0 for the others.

    Only ``even`` reads the parity of ``p_k``; for the other policies the
    lemmas ``translation-*`` shift ``p_k`` to any integer.
    """
    if policy != "even":
        return z3.IntVal(0)
    return z3.If(ax.p_odd, z3.IntVal(1), z3.IntVal(0))


def spec_y(tag: str, policy: str, i: z3.ArithRef, ax: Axis
           ) -> tuple[z3.ArithRef, list[z3.BoolRef]]:
    """``(Y(i), definition)``: the spec's value at step ``i`` read in the frame.

    ``Y(i) = s*(V_k(i) - a)`` with ``V_k`` computed by the spec's functions on
    the axis from ``a = start(ax)`` to ``b = a + s*v``; ``s*x`` is written as
    ``If(reflected, -x, x)`` (z3 decides products with a sign term far slower).
    ``tag`` keeps the names of the introduced ``lower_<tag>``, ``rem_<tag>``
    distinct and deterministic.
    """
    a, b = _ends(ax, policy)
    value, definition = coordinate(tag, a, b, i, ax.u, policy)
    return z3.If(ax.reflected, a - value, value - a), [ends_definition(ax, policy), *definition]


def _ends(ax: Axis, policy: str) -> tuple[z3.ArithRef, z3.ArithRef]:
    """``(a, b)``: the axis runs from ``a = start(ax, policy)`` to ``b = a + s*v``."""
    a = start(ax, policy)
    return a, z3.Int("q_k")


def ends_definition(ax: Axis, policy: str) -> z3.BoolRef:
    """``q_k == a + s*v``: the name ``q_k`` keeps the products of the numerator plain."""
    a = start(ax, policy)
    return z3.Int("q_k") == z3.If(ax.reflected, a - ax.v, a + ax.v)


#: ``rule(policy, i, lower, axis)``: whether a tie between ``lower`` and
#: ``lower + 1`` at step ``i`` goes to ``lower`` (a z3 Boolean).
TieRule = Callable[[str, z3.ArithRef, z3.ArithRef, Axis], z3.BoolRef]


def tie_down(policy: str, i: z3.ArithRef, lower: z3.ArithRef, ax: Axis) -> z3.BoolRef:
    """The spec's tie rule in the frame: does a tie at step ``i`` go to ``lower``?

    Transcribed from the spec's table: "toward p_k" is the frame's down,
    "toward q_k" its up, "the lower integer" is down unless ``reflected``.
    """
    world_lower = z3.Not(ax.reflected)
    if policy == "symmetric":
        return z3.If(2 * i < ax.u, True, z3.If(2 * i > ax.u, False, world_lower))
    if policy == "start":
        return z3.BoolVal(True)
    if policy == "end":
        return z3.BoolVal(False)
    if policy == "floor":
        return world_lower
    if policy == "ceil":
        return ax.reflected
    if policy == "even":
        lower_world_odd = z3.Xor(ax.p_odd, lower % 2 == 1)
        return z3.Not(lower_world_odd)
    raise ValueError(f"policy must be one of {', '.join(TIES)}, got {policy!r}")


def frame_y(
    tag: str, policy: str, i: z3.ArithRef, ax: Axis, rule: TieRule = tie_down
) -> tuple[z3.ArithRef, list[z3.BoolRef]]:
    """``(Y(i), definition)``: the frame transcription of the spec's value at step ``i``.

    One division, ``Yup = floor((2iv + u) / 2u)``, stated by its inequalities
    (:func:`frame_division`), then the tie rule :func:`tie_down`
    (:func:`frame_round`). The lemmas ``frame-is-spec-*`` prove it equal to
    :func:`spec_y` (the spec's own functions) for every policy. Introduces the
    integer ``yup_<tag>``; ``rule`` exists so a test can break the tie rule on
    purpose.
    """
    yup = z3.Int(f"yup_{tag}")
    definition = frame_division(yup, i, ax)
    return frame_round(policy, i, ax, yup, rule), definition


def frame_division(yup: z3.ArithRef, i: z3.ArithRef, ax: Axis) -> list[z3.BoolRef]:
    """``yup == floor((2iv + u) / 2u)``, as its two inequalities."""
    numerator = 2 * i * ax.v + ax.u
    return [2 * ax.u * yup <= numerator, numerator < 2 * ax.u * yup + 2 * ax.u]


def frame_round(policy: str, i: z3.ArithRef, ax: Axis, yup: z3.ArithRef,
                rule: TieRule = tie_down) -> z3.ArithRef:
    """``Y(i)`` from ``yup``: ``yup - 1`` at a tie the policy sends down, else ``yup``."""
    tie = 2 * ax.u * yup == 2 * i * ax.v + ax.u
    return z3.If(z3.And(tie, rule(policy, i, yup - 1, ax)), yup - 1, yup)


def mirror_yup(yup: z3.ArithRef, i: z3.ArithRef, ax: Axis) -> z3.ArithRef:
    """The candidate ``floor((2(u-i)v + u) / 2u)`` from ``yup = floor((2iv + u) / 2u)``.

    The two numerators add up to ``2u(v + 1)``: with ``2iv + u = 2u*yup + r``
    (``0 <= r < 2u``) the mirror's quotient is ``v + 1 - yup`` when ``r == 0``
    and ``v - yup`` otherwise. A query that uses it proves its
    :func:`frame_division` in the claim.
    """
    tie = 2 * ax.u * yup == 2 * i * ax.v + ax.u
    return z3.If(tie, ax.v + 1 - yup, ax.v - yup)
