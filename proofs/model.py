"""The spec's minor coordinate ``Y(i)`` as z3 terms, in the normalized frame.

Normalized frame of one axis. A line of ``u = n >= 1`` steps moves one axis by
``v = |q_k - p_k|`` (``0 <= v <= u``). With ``s = sign(q_k - p_k)`` the spec's
world coordinate at step ``i`` is ``p_k + s * Y(i)``, where ``Y(i)`` is
``i * v / u`` rounded to the nearest integer. Reflection (``s = -1``) preserves
distances, so it only changes which way a tie goes: the world's "lower" is the
frame's "up". Two facts about the world are therefore kept as free Booleans:

- ``reflected``: ``s = -1`` (the axis runs downward);
- ``p_odd``: ``p_k`` is odd (so the world value at frame value ``y`` is odd
  exactly when ``p_odd xor (y odd)``; only the ``even`` policy reads it).

The driving axis (``v = u``) and a constant axis (``v = 0``) are the two ends of
the same frame, so a claim proved for every ``0 <= v <= u`` covers every
coordinate of a voxel. Permuting axes changes nothing: the spec rounds each
coordinate on its own.

``Y(i)`` is defined by its division inequalities, never by a table::

    2*u*Yup <= 2*i*v + u < 2*u*Yup + 2*u      # Yup = floor(i*v/u + 1/2)
    tie    <=> 2*u*Yup == 2*i*v + u           # i*v/u == Yup - 1/2
    Y      == Yup - 1  if tie and the policy sends the tie down, else Yup

The products ``u*Yup`` and ``i*v`` make the queries nonlinear (QF_NIA).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import z3
from voxline.spec import TIES

#: ``rule(policy, i, lower, axis)``: whether a tie between ``lower`` and
#: ``lower + 1`` at step ``i`` goes to ``lower`` (a z3 Boolean).
TieRule = Callable[[str, z3.ArithRef, z3.ArithRef, "Axis"], z3.BoolRef]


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


def spec_y(
    tag: str, policy: str, i: z3.ArithRef, ax: Axis, rule: TieRule = tie_down
) -> tuple[z3.ArithRef, list[z3.BoolRef]]:
    """``(Y(i), definition)``: the spec's value at step ``i`` and the facts defining it.

    Introduces the integer ``yup_<tag>``; ``tag`` keeps names distinct and
    deterministic. ``rule`` exists so a test can break the tie rule on purpose.
    """
    yup = z3.Int(f"yup_{tag}")
    numerator = 2 * i * ax.v + ax.u
    definition = [2 * ax.u * yup <= numerator, numerator < 2 * ax.u * yup + 2 * ax.u]
    tie = 2 * ax.u * yup == numerator
    y = z3.If(z3.And(tie, rule(policy, i, yup - 1, ax)), yup - 1, yup)
    return y, definition
