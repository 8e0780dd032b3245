"""Real (dyadic) endpoints as fixed-point integers, and the line and walk on them in Python.

A float64, a float32 and every ``Fraction`` whose denominator is a power of two is a
*dyadic* rational ``x = X / 2**F``. A segment whose ``2D`` coordinates are all dyadic
is given exactly by integers ``P, Q`` and one shift ``F >= 1`` (the least that makes
every coordinate an integer multiple of ``2**-F``): the *fixed-point form* of the
segment. ``S = 2**F`` is one voxel, ``H = S/2`` half a voxel; the voxel of a point
is ``floor(X/S + 1/2) = (X + H) >> F`` (a point on a face goes to the upper voxel).

This module is the pure-Python twin of ``fast/_real.c``: the same two algorithms
on Python integers (any size, any ``F``), so it is the exact path for segments
outside the C kernel's domain and the whole path without the extension.

Line (grid intersection on the driving axis's integer planes). ``a`` is the axis of
largest ``|Q_k - P_k|`` (lowest index on ties). Between the end voxels ``V0`` and
``VN`` there is one voxel per integer ``m`` strictly between ``V0[a]`` and
``VN[a]``: ``x_a = m``, and on every other axis the nearest integer to the segment's
coordinate at ``t = (m*S - P_a) / (Q_a - P_a)``. With ``A = |Q_a - P_a|`` and
``u = |m*S - P_a|`` that coordinate is ``(P_k*A + u*(Q_k - P_k)) / (S*A)``: one
integer division, remainder compared with ``S*A/2`` for the tie.

Walk (the exact Amanatides-Woo). From ``V0`` the walk makes ``|VN_k - V0_k|`` face
moves on every axis ``k``; the ``j``-th crosses the plane half a voxel beyond the
current voxel at ``t = (B_k + (j - 1)*S) / |Q_k - P_k|``, ``B_k`` the distance from
``P_k`` to the first plane in the direction of motion. Moves are made in time order,
several at one time in the order of the corner policy.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from fractions import Fraction
from typing import NamedTuple

from voxline.spec.corners import order_at

#: A coordinate as its exact value: an int or a Fraction (floats are converted first).
Rational = int | Fraction


class Fixed(NamedTuple):
    """A segment in fixed point: ``p = P / S``, ``q = Q / S``, ``S`` even (``2**F`` for
    dyadic coordinates: the C kernel's form; any even common denominator here)."""

    P: tuple[int, ...]
    Q: tuple[int, ...]
    S: int


def shift_of(x: Rational) -> int | None:
    """The least ``F >= 0`` with ``x * 2**F`` an integer; ``None`` if ``x`` is not dyadic."""
    den = Fraction(x).denominator
    if den & (den - 1):
        return None
    return den.bit_length() - 1


def fixed(p: Sequence[Rational], q: Sequence[Rational]) -> Fixed:
    """The fixed-point form of the segment ``p``-``q``: ``S = 2**F`` (``F >= 1`` the least
    that makes every coordinate an integer) when all are dyadic, else twice the least
    common denominator."""
    shifts = [shift_of(x) for x in (*p, *q)]
    if all(f is not None for f in shifts):
        scale = 1 << max(1, *(f for f in shifts if f is not None))
    else:
        scale = 2 * math.lcm(*(Fraction(x).denominator for x in (*p, *q)))
    return Fixed(tuple(int(x * scale) for x in p), tuple(int(x * scale) for x in q), scale)


def voxel_of(X: Sequence[int], S: int) -> tuple[int, ...]:
    """The voxel holding the point ``X / S``: ``floor(x + 1/2)`` on every axis."""
    return tuple((c + S // 2) // S for c in X)


def tie_goes_down(ties: str, twice_u: int, A: int, lower: int, S: int, Pk: int,
                  Qk: int) -> bool:
    """Whether a tie between ``lower`` and ``lower + 1`` at ``t = u/A`` goes to ``lower``.

    The rational reading of :func:`voxline.spec.line.tie_goes_down`: "toward ``p_k``"
    is down exactly when ``p_k`` is below the tie point ``lower + 1/2``; ``symmetric``
    looks toward ``p`` before ``t = 1/2``, toward ``q`` after, and down at ``t = 1/2``.
    """
    tie_point = lower * S + S // 2
    if ties == "symmetric":
        if twice_u == A:
            return True
        return (Pk if twice_u < A else Qk) < tie_point
    if ties == "start":
        return Pk < tie_point
    if ties == "end":
        return Qk < tie_point
    if ties == "floor":
        return True
    if ties == "ceil":
        return False
    return lower % 2 == 0  # "even"


def driving_axis(P: Sequence[int], Q: Sequence[int]) -> int:
    """The axis of largest ``|Q_k - P_k|``, the lowest index among equals."""
    sizes = [abs(b - a) for a, b in zip(P, Q, strict=True)]
    return sizes.index(max(sizes))


def _plane_voxel(g: Fixed, a: int, m: int, ties: str) -> tuple[int, ...]:
    """The line's voxel on the plane ``x_a = m`` (``m`` strictly between the end voxels)."""
    S = g.S
    A = abs(g.Q[a] - g.P[a])
    u = abs(m * S - g.P[a])
    out = []
    for k, (pk, qk) in enumerate(zip(g.P, g.Q, strict=True)):
        if k == a:
            out.append(m)
            continue
        lower, rem = divmod(pk * A + u * (qk - pk), S * A)
        if 2 * rem == S * A:
            down = tie_goes_down(ties, 2 * u, A, lower, S, pk, qk)
            out.append(lower if down else lower + 1)
        else:
            out.append(lower + (2 * rem > S * A))
    return tuple(out)


def iter_line(g: Fixed, ties: str) -> Iterator[tuple[int, ...]]:
    """The nearest-voxel line of a fixed-point segment: ``V0``, one voxel per integer
    plane of the driving axis strictly between the end voxels, ``VN`` (once, when it is
    ``V0``)."""
    v0, vn = voxel_of(g.P, g.S), voxel_of(g.Q, g.S)
    yield v0
    if g.P == g.Q:
        return
    a = driving_axis(g.P, g.Q)
    step = 1 if vn[a] > v0[a] else -1
    for m in range(v0[a] + step, vn[a], step):
        yield _plane_voxel(g, a, m, ties)
    if vn != v0:
        yield vn


def _crossings(g: Fixed) -> list[tuple[int, int, int, int]]:
    """Per axis ``(moves, B, A, sign)``: the walk's moves on it, the first crossing's
    numerator, the denominator ``|Q_k - P_k|`` and the direction."""
    S, H = g.S, g.S // 2
    v0, vn = voxel_of(g.P, g.S), voxel_of(g.Q, g.S)
    axes = []
    for pk, qk, a0, an in zip(g.P, g.Q, v0, vn, strict=True):
        sign = 1 if qk >= pk else -1
        first_plane = a0 * S + sign * H
        axes.append((abs(an - a0), sign * (first_plane - pk), abs(qk - pk), sign))
    return axes


def iter_walk(g: Fixed, corners: str) -> Iterator[tuple[int, ...]]:
    """The 6-connected walk of a fixed-point segment from ``voxel(p)`` to ``voxel(q)``."""
    S = g.S
    axes = _crossings(g)
    forward = g.P <= g.Q
    done = [0] * len(axes)
    v = list(voxel_of(g.P, g.S))
    yield tuple(v)
    while True:
        live = [k for k, (moves, _, _, _) in enumerate(axes) if done[k] < moves]
        if not live:
            return
        num = {k: axes[k][1] + done[k] * S for k in live}
        first = live[0]
        for k in live[1:]:
            if num[k] * axes[first][2] < num[first] * axes[k][2]:
                first = k
        t_num, t_den = num[first], axes[first][2]
        at = {k for k in live if num[k] * t_den == t_num * axes[k][2]}
        for k in order_at(corners, len(axes), t_num, t_den, forward):
            if k in at:
                done[k] += 1
                v[k] += axes[k][3]
                yield tuple(v)
