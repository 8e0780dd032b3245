"""The span DDA of one minor axis: change points computed for half the line, then mirrored.

Frame (the same as :mod:`voxline.reference.kaufman`). On one axis ``k`` of a line
of ``n`` steps, ``e = |d_k|`` with ``0 < e < n``; ``y`` counts the unit moves
made from ``p_k`` toward ``q_k`` (world value ``p_k + s*y``, ``s = sign(d_k)``).
The spec's ``Y(j)`` (``0 <= j <= n``) is nondecreasing, ``Y(0) = 0``,
``Y(n) = e``, with steps of 0 or 1 because ``e < n``.

Change points (paper section 5, "spans"). The ``y``-th increment of ``Y`` (from
``y`` to ``y + 1``, ``0 <= y < e``) sits at the crossing
``x_y = (2y + 1) * n / (2e)``, where ``j * e / n`` passes ``y + 1/2``. Its change
point ``c_y`` is the first step whose voxel has the new value::

    c_y = floor(x_y) + 1        if x_y is not an integer, or a tie that stays down
    c_y = x_y                   at a tie (x_y an integer) that moves up

A span is the run of voxels between two change points: ``c_0``, ``c_1 - c_0``,
..., ``n + 1 - c_{e-1}``. Ties need ``(2y + 1) * n`` divisible by ``2e``, so
they only occur for even ``n``.

State of the DDA (invariant S, after ``y`` spans)::

    q   == floor((2y + 1) * n / (2e))
    rem == (2y + 1) * n - 2e * q           # 0 <= rem < 2e; rem == 0 <=> a tie at x_y

Moving from ``y`` to ``y + 1`` adds ``2n = a * 2e + b`` to the numerator, with
``a = n // e`` and ``b = 2 * (n % e) < 2e``: ``q += a``, ``rem += b``, and one
carry when ``rem`` reaches ``2e`` (Bresenham's run-length slice, paper section
4). Additions and comparisons only: constant work per span.

Half and mirror (the symmetry lemma, paper section 5). The exact points obey
``(n - j) * e / n == e - j * e / n``, so away from ties
``Y(n - j) == e - Y(j)`` and increment ``y`` mirrors to increment ``e - 1 - y``
with ``c_{e-1-y} = n + 1 - c_y``. At a tie the mirror is also a tie, and that
formula holds exactly when the two ties go opposite ways (always so for
``symmetric``); :func:`mirror` adds the exact correction otherwise, so every
policy can be mirrored. Only increments ``y < e // 2`` are computed; for odd
``e`` the middle increment ``y = (e - 1) // 2`` (crossing ``x = n / 2``, its
own mirror) is computed directly.

Double step (Rokne, paper section 5). :func:`double_step` advances the state
two spans with one addition and one decision on the loop-carried state
(constants ``a2 = 2n // e``, ``b2 = 4n mod 2e``); the change
point of the span in between comes from the same state, off the critical path.

Every function below uses only integer arithmetic, comparisons and
:func:`voxline.spec._select.select`, so the proofs can evaluate it on z3 terms.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

from voxline.spec._select import select


class Increments(NamedTuple):
    """The constants of the span DDA of one axis (``0 < e < n``)."""

    two_e: int  # 2e, the denominator of the crossings
    a: int  # n // e: whole part of the span length
    b: int  # 2 * (n % e): what one span adds to rem
    a2: int  # 2n // e: whole part of two span lengths
    b2: int  # 4n mod 2e: what two spans add to rem


def increments(n: int, e: int) -> Increments:
    """The constants for an axis with ``e`` moves over ``n`` steps (``0 < e < n``)."""
    return Increments(2 * e, n // e, 2 * (n % e), (2 * n) // e, (4 * n) % (2 * e))


def first_state(n: Any, e: Any) -> tuple[Any, Any]:
    """``(q, rem)`` satisfying invariant S for ``y = 0``: ``n = q * 2e + rem``."""
    return n // (2 * e), n % (2 * e)


def span_step(q: Any, rem: Any, a: Any, b: Any, two_e: Any) -> tuple[Any, Any]:
    """Advance invariant S by one span: ``(q_y, rem_y) -> (q_{y+1}, rem_{y+1})``.

    Requires ``0 <= rem < two_e`` and ``0 <= b < two_e``, so one carry at most.
    """
    rem = rem + b
    carry = rem >= two_e
    return select(carry, q + a + 1, q + a), select(carry, rem - two_e, rem)


def double_step(
    q: Any, rem: Any, inc: Increments | tuple[Any, Any, Any, Any, Any]
) -> tuple[Any, Any, Any, Any]:
    """Rokne's double step: from state ``y`` return states ``y + 1`` and ``y + 2``.

    Returns ``(q_{y+1}, rem_{y+1}, q_{y+2}, rem_{y+2})``. State ``y + 2`` is
    reached from state ``y`` in one step with ``(a2, b2)`` (``4n = a2 * 2e + b2``),
    so the loop carries one decision per two spans; state ``y + 1`` is a side
    result of the same ``(q, rem)``.
    """
    two_e, a, b, a2, b2 = inc
    q1, rem1 = span_step(q, rem, a, b, two_e)
    q2, rem2 = span_step(q, rem, a2, b2, two_e)
    return q1, rem1, q2, rem2


def change_point(q: Any, rem: Any, up_at_tie: Any) -> Any:
    """``c_y`` from state ``y``: ``q + 1``, or ``q`` when ``x_y = q`` is a tie that moves up."""
    return select(rem == 0, select(up_at_tie, q, q + 1), q + 1)


def mirror(c: Any, n: Any, tie: Any, up_here: Any, up_there: Any) -> Any:
    """``c_{e-1-y}`` from ``c_y`` (the symmetry lemma).

    ``tie``: whether ``x_y`` is a tie (then so is its mirror ``n - x_y``);
    ``up_here`` / ``up_there``: the tie's direction at ``y`` and at ``e - 1 - y``.
    Without a tie, or with opposite directions, ``c' = n + 1 - c``; two ties
    that both stay down put ``c'`` one later, two that both move up one earlier.
    """
    t_here = select(up_here, 1, 0)
    t_there = select(up_there, 1, 0)
    return select(tie, n + 1 - c + 1 - t_here - t_there, n + 1 - c)


def tie_up(ties: str, y: Any, e: Any, reflected: Any, start_parity: Any) -> Any:
    """Whether a tie at increment ``y`` moves up (toward ``q_k``), per policy.

    The tie lies at step ``j = x_y``, and ``2j < n`` exactly when ``2y + 1 < e``.
    ``reflected``: the axis runs downward in world coordinates (``s = -1``), so
    the world's "lower" is the frame's "up". ``start_parity``: ``p_k % 2``; the
    world value at ``y`` is odd exactly when ``(start_parity + y) % 2 == 1``.
    """
    if ties == "symmetric":
        # before the middle: toward p (stay); after: toward q (up); at j == n/2: lower
        return select(2 * y + 1 < e, False, select(2 * y + 1 > e, True, reflected))
    if ties == "start":
        return False
    if ties == "end":
        return True
    if ties == "floor":
        return reflected
    if ties == "ceil":
        return select(reflected, False, True)
    return (start_parity + y) % 2 == 1  # "even": leave an odd value, keep an even one


class SpanAxis(NamedTuple):
    """One minor axis as :func:`change_points` walks it: frame, policy, step constants."""

    n: Any
    e: Any
    ties: str
    reflected: Any
    start_parity: Any
    inc: Increments
    half: Any  # e // 2: increments 0 .. half - 1 are computed, the rest mirrored


def span_axis(n: int, e: int, ties: str, reflected: bool, start_parity: int) -> SpanAxis:
    """The axis of ``e`` moves over ``n`` steps (``0 < e < n``) with its constants."""
    return SpanAxis(n, e, ties, reflected, start_parity, increments(n, e), e // 2)


#: ``write(index, value)``: ``c[index] = value`` (the proofs track one index instead)
Write = Callable[[Any, Any], None]


def up(axis: SpanAxis, y: Any, tie: Any) -> Any:
    """Whether increment ``y`` moves up at ``x_y``: its tie direction, False without a tie."""
    if tie is False:  # plain ints without a tie (most increments): skip the policy
        return False
    return select(tie, tie_up(axis.ties, y, axis.e, axis.reflected, axis.start_parity), False)


def place(axis: SpanAxis, y: Any, q: Any, rem: Any, write: Write) -> None:
    """Write ``c_y`` from state ``y`` (``y < half``) and its mirror ``c_{e-1-y}``."""
    tie = rem == 0
    here, there = up(axis, y, tie), up(axis, axis.e - 1 - y, tie)
    c_y = change_point(q, rem, here)
    write(y, c_y)
    write(axis.e - 1 - y, mirror(c_y, axis.n, tie, here, there))


def doubles_left(axis: SpanAxis, y: Any) -> Any:
    """The double-step loop's guard: increments ``y`` and ``y + 1`` are both below ``half``."""
    return y + 1 < axis.half


def double_pass(axis: SpanAxis, y: Any, q: Any, rem: Any, write: Write) -> tuple[Any, Any, Any]:
    """One turn of the double-step loop: place ``y`` and ``y + 1``, return state ``y + 2``."""
    q1, rem1, q2, rem2 = double_step(q, rem, axis.inc)
    place(axis, y, q, rem, write)
    place(axis, y + 1, q1, rem1, write)
    return y + 2, q2, rem2


def singles_left(axis: SpanAxis, y: Any) -> Any:
    """The single-step loop's guard: increment ``y`` is below ``half``."""
    return y < axis.half


def single_pass(axis: SpanAxis, y: Any, q: Any, rem: Any, write: Write) -> tuple[Any, Any, Any]:
    """One turn of the single-step loop: place ``y``, return state ``y + 1``."""
    place(axis, y, q, rem, write)
    q, rem = span_step(q, rem, axis.inc.a, axis.inc.b, axis.inc.two_e)
    return y + 1, q, rem


def has_middle(axis: SpanAxis) -> Any:
    """Odd ``e``: the middle increment ``half`` (crossing ``x = n / 2``) is its own mirror."""
    return axis.e % 2 == 1


def place_middle(axis: SpanAxis, q: Any, rem: Any, write: Write) -> None:
    """Write ``c_half`` from state ``half`` (odd ``e`` only; it is not mirrored)."""
    write(axis.half, change_point(q, rem, up(axis, axis.half, rem == 0)))


def middle_pass(axis: SpanAxis, y: Any, q: Any, rem: Any, write: Write) -> tuple[Any, Any, Any]:
    """The odd middle as a turn: write ``c_half`` from state ``half``; the state stays."""
    place_middle(axis, q, rem, write)
    return y, q, rem


#: the pieces of ``change_points``' control flow, by number: what runs next (an *action*)
#: and, once it ran, the *stage* the next decision starts from. ``DONE`` ends it.
DOUBLE, SINGLE, MIDDLE, DONE = 0, 1, 2, 3

#: the body of each action, ``ACTIONS[action](axis, y, q, rem, write) -> (y, q, rem)``:
#: the one dispatch ``fill`` makes per turn (the lemmas ``fast-loop-*`` read it from here)
ACTIONS = (double_pass, single_pass, middle_pass)


def first_stage(double: Any) -> Any:
    """The stage ``change_points`` starts from: the double-step loop, or (``double=False``)
    the single-step loop."""
    return select(double, DOUBLE, SINGLE)


def next_action(axis: SpanAxis, stage: Any, y: Any) -> Any:
    """The action after ``stage`` with ``y`` increments placed: the whole control flow.

    In the double-step stage: another double pass while ``doubles_left``; then (and
    in the single-step stage) single passes while ``singles_left``; then the middle
    if ``has_middle``; after the middle: ``DONE``. Integers, comparisons and
    :func:`select` only, so the lemma ``fast-loop-control`` evaluates it on z3 terms.
    """
    after_loops = select(has_middle(axis), MIDDLE, DONE)
    singles = select(singles_left(axis, y), SINGLE, after_loops)
    return select(stage == DOUBLE, select(doubles_left(axis, y), DOUBLE, singles),
                  select(stage == SINGLE, singles, DONE))


def fill(axis: SpanAxis, double: bool, write: Write) -> None:
    """Write every change point of ``axis`` through ``write``: ``change_points``' loop.

    The only statements the lemmas do not evaluate are these: start from
    ``first_state``, ask :func:`next_action`, run ``ACTIONS[action]``, until ``DONE``.
    """
    y, (q, rem) = 0, first_state(axis.n, axis.e)
    action = next_action(axis, first_stage(double), y)
    while action != DONE:
        y, q, rem = ACTIONS[action](axis, y, q, rem, write)
        action = next_action(axis, action, y)


def change_points(
    n: int, e: int, ties: str, reflected: bool, start_parity: int, *, double: bool = True
) -> list[int]:
    """All ``e`` change points ``c_0 < ... < c_{e-1}`` of one axis (``0 < e < n``).

    Guarantee: ``Y(j) = #{y : c_y <= j}`` is the spec's value on this axis, for
    every policy in the spec. Work: ``e // 2`` spans computed (``e // 4``
    decisions with ``double``), the rest mirrored. Both loops keep one
    invariant at their head (state S(y), and exactly the indices below ``y``
    and from ``e - y`` on written, with the spec's change points), and the
    control flow (:func:`next_action`) only runs a piece under its guard and
    stops: the lemmas ``fast-loop-*`` of ``voxline.proofs`` run these functions.
    """
    axis = span_axis(n, e, ties, reflected, start_parity)
    c = [0] * e
    fill(axis, double, c.__setitem__)
    return c


def run_lengths(n: int, c: list[int]) -> list[int]:
    """The spans: ``[c_0, c_1 - c_0, ..., n + 1 - c_{e-1}]`` (they sum to ``n + 1``)."""
    bounds = [0, *c, n + 1]
    return [hi - lo for lo, hi in zip(bounds[:-1], bounds[1:], strict=True)]
