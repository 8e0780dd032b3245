"""The line and the walk between real endpoints, stepped in exact scaled integers.

The endpoints are read exactly (``voxline.spec.inputs.as_real_points``) and
scaled by their common denominator ``L`` (a power of two for floats):
``P = L*p``, ``Q = L*q``, ``D = Q - P``. From there on only integers: no
``Fraction``, no float, no division inside the loops.

**Line** (Bresenham's way, one decision pair per minor axis). On the driving
axis ``a`` (largest ``|D_k|``, lowest index on ties, ``s = sign(D_a)``) the
planes ``x_a = m`` strictly inside the segment are visited one after another.
For a minor axis ``k`` the crossing point is ``S_k = num_k / den`` with
``den = L*|D_a|``; the loop keeps ``num_k = den*lower_k + rem_k``,
``0 <= rem_k < den``, and each plane adds ``L*D_k`` to ``rem_k`` (``|L*D_k| <=
den``, so one carry at most). The time keeps ``tn = (m*L - P_a)*s`` over
``|D_a|`` and adds ``L`` per plane. ``2*rem_k`` against ``den`` is the rounding;
a tie goes by the policy table of ``docs/real-endpoints.md``, restated here.

**Walk** (Amanatides & Woo, as :mod:`voxline.reference.amanatides_woo`): on axis
``k`` ``tMax_k = m_k / (2|D_k|)``, ``m_k`` starting at the first plane's
numerator and growing by ``2L`` (``tDelta = L/|D_k|``); the axis with the
least ``tMax`` steps, ties by the corner policy.

**Supercover** (:func:`supercover`): the same events; at each one the voxels
around the face, edge or vertex passed, then the next voxel
(:func:`_supercover`).

Standard library only. Tested equal to ``voxline.spec.real``,
``voxline.spec.real_walk`` and ``voxline.spec.real_supercover``
(``tests/test_real_spec_reference.py``).
"""

from __future__ import annotations

from collections.abc import Iterator

from voxline.spec.corners import as_corners
from voxline.spec.inputs import Point, PointLike, as_policy, as_real_points

from .amanatides_woo import _next_axis

__all__ = ["iter_line", "iter_supercover", "iter_walk", "line", "supercover", "walk"]


def _tie_down(ties: str, k_moves: int, steep: bool, twice_t: int, tden: int, lower: int) -> bool:
    """The policy table: whether a tie between ``lower`` and ``lower + 1`` goes down.

    ``k_moves`` is the sign of ``D_k``; ``twice_t`` against ``tden`` compares
    ``2t`` with 1; ``steep`` is ``|D_k| == |D_a|``.
    """
    toward_p_down, toward_q_down = k_moves > 0, k_moves < 0
    if ties == "symmetric":
        if twice_t == tden:
            return k_moves != 0
        early = twice_t < tden
        if steep:
            early = not early
        return toward_p_down if early else toward_q_down
    table = {"start": toward_p_down, "end": toward_q_down, "floor": True, "ceil": False}
    return table[ties] if ties in table else lower % 2 == 0


def _end_voxel(ties: str, c: Point, big_d: Point, scale: int, at_q: bool) -> Point:
    """The end voxel: nearest integers; on a face the segment's side, or the policy when still."""
    voxel = []
    for ck, dk in zip(c, big_d, strict=True):
        twice, two_l = 2 * ck + scale, 2 * scale
        up = twice // two_l
        if twice % two_l == 0:
            if dk == 0:
                down = _tie_down(ties, 0, False, 0, 1, up - 1)
            else:
                down = (dk > 0) if at_q else (dk < 0)
            up -= down
        voxel.append(up)
    return tuple(voxel)


def _line(big_p: Point, big_q: Point, scale: int, ties: str) -> Iterator[Point]:
    big_d = tuple(b - a for a, b in zip(big_p, big_q, strict=True))
    start = _end_voxel(ties, big_p, big_d, scale, False)
    end = _end_voxel(ties, big_q, big_d, scale, True)
    yield start
    if big_p == big_q:
        return
    a = max(range(len(big_d)), key=lambda k: (abs(big_d[k]), -k))
    s = 1 if big_d[a] > 0 else -1
    tden, den = abs(big_d[a]), scale * abs(big_d[a])
    m = big_p[a] // scale + 1 if s > 0 else -(-big_p[a] // scale) - 1
    tn = (m * scale - big_p[a]) * s
    state = [divmod((big_p[k] * big_d[a] + (m * scale - big_p[a]) * big_d[k]) * s, den)
             for k in range(len(big_d))]
    previous = start
    while (m * scale - big_q[a]) * s < 0:  # the plane m is strictly before q
        voxel = []
        for k, (lower, rem) in enumerate(state):
            if k == a:
                voxel.append(m)
            elif 2 * rem < den:
                voxel.append(lower)
            elif 2 * rem > den:
                voxel.append(lower + 1)
            else:
                steep = abs(big_d[k]) == tden
                sign_k = (big_d[k] > 0) - (big_d[k] < 0)
                voxel.append(lower + (not _tie_down(ties, sign_k, steep, 2 * tn, tden, lower)))
        here = tuple(voxel)
        if here != previous:
            yield here
        previous = here
        m, tn = m + s, tn + scale
        state = [_carry(lower, rem + scale * big_d[k], den) for k, (lower, rem) in enumerate(state)]
    if end != previous:
        yield end


def _carry(lower: int, rem: int, den: int) -> tuple[int, int]:
    """``(lower, rem)`` back to ``0 <= rem < den`` after one step of at most ``den``."""
    if rem >= den:
        return lower + 1, rem - den
    if rem < 0:
        return lower - 1, rem + den
    return lower, rem


def iter_line(p: PointLike, q: PointLike, *, ties: str = "symmetric") -> Iterator[Point]:
    """Yield the line from real ``p`` to real ``q`` plane by plane (``spec.real``'s voxels).

    >>> next(iter_line((0.5, 0.25), (3.75, 2.0)))
    (1, 0)
    """
    big_p, big_q, scale = as_real_points(p, q)
    return _line(big_p, big_q, scale, as_policy(ties))


def line(p: PointLike, q: PointLike, *, ties: str = "symmetric") -> list[Point]:
    """The nearest-voxel line between real endpoints by integer stepping; ``== spec.real.line``.

    >>> line((0.5, 0.25), (3.75, 2.0))
    [(1, 0), (1, 1), (2, 1), (3, 2), (4, 2)]
    """
    return list(iter_line(p, q, ties=ties))


def _first_plane(pk: int, qk: int, scale: int) -> tuple[int, int, int]:
    """``(voxel, planes, m)``: start voxel, planes strictly inside, first ``tMax`` numerator."""
    if pk == qk:
        return (2 * pk + scale) // (2 * scale), 0, 0
    s = 1 if qk > pk else -1
    two_l = 2 * scale
    # the voxel just past p on the segment's side, then its far face j + s/2
    voxel = (2 * pk + scale) // two_l if s > 0 else -((-2 * pk + scale) // two_l)
    face = (2 * voxel + s) * scale  # 2L times the face's coordinate
    m = (face - 2 * pk) * s
    planes = 0 if (face - 2 * qk) * s >= 0 else -(-((2 * qk - face) * s) // two_l)
    return voxel, planes, m


def _walk(big_p: Point, big_q: Point, scale: int, corners: str) -> Iterator[Point]:
    axes = [_first_plane(a, b, scale) for a, b in zip(big_p, big_q, strict=True)]
    size = [abs(b - a) for a, b in zip(big_p, big_q, strict=True)]
    step = [1 if b > a else -1 for a, b in zip(big_p, big_q, strict=True)]
    voxel = [v for v, _, _ in axes]
    left = [n for _, n, _ in axes]
    m = [t for _, _, t in axes]
    forward = big_p <= big_q
    yield tuple(voxel)
    for _ in range(sum(left)):
        k = _next_axis(m, size, left, corners, forward)
        voxel[k] += step[k]
        m[k], left[k] = m[k] + 2 * scale, left[k] - 1
        yield tuple(voxel)


def iter_walk(p: PointLike, q: PointLike, *, corners: str = "symmetric") -> Iterator[Point]:
    """Yield the walk from real ``p`` to real ``q`` by exact Amanatides-Woo stepping.

    >>> next(iter_walk((0.5, 0.25), (3.75, 2.0)))
    (1, 0)
    """
    big_p, big_q, scale = as_real_points(p, q)
    return _walk(big_p, big_q, scale, as_corners(corners))


def walk(p: PointLike, q: PointLike, *, corners: str = "symmetric") -> list[Point]:
    """The walk between real endpoints by integer stepping; equal to ``spec.real_walk.walk``.

    >>> walk((0.5, 0.25), (3.75, 2.0))
    [(1, 0), (1, 1), (2, 1), (3, 1), (3, 2), (4, 2)]
    """
    return list(iter_walk(p, q, corners=corners))


def _sides(choices: list[tuple[int, ...]]) -> list[Point]:
    """Every voxel that takes, on each axis, one of that axis's choices."""
    out: list[Point] = [()]
    for options in choices:
        out = [(*v, c) for v in out for c in options]
    return out


def _supercover(big_p: Point, big_q: Point, scale: int) -> Iterator[Point]:
    """Event by event: the voxels a face, edge or vertex passage touches, then the next voxel.

    Between events the segment is in the current voxel (times the two sides
    of every axis lying in a face plane, ``D_k == 0`` with ``p_k`` half way).
    At an event each crossing axis offers the voxels on both sides of its
    face; the ones that are neither the current nor the next voxel are touched
    at that instant only, so they come first (lexicographic in the segment's
    direction), then the next voxel. At ``t = 0`` (``t = 1``) an endpoint on
    a face adds the voxel behind it (beyond it). Integers only: the next event
    is found by cross-multiplying ``tMax`` as in :func:`_walk`.
    """
    dim, forward = len(big_p), big_p <= big_q
    step = [(b > a) - (b < a) for a, b in zip(big_p, big_q, strict=True)]
    axes = [_first_plane(a, b, scale) for a, b in zip(big_p, big_q, strict=True)]
    voxel = [v for v, _, _ in axes]

    def half(c: int) -> bool:
        return (2 * c + scale) % (2 * scale) == 0

    still = [s == 0 and half(c) for s, c in zip(step, big_p, strict=True)]
    at_p = [s != 0 and half(c) for s, c in zip(step, big_p, strict=True)]
    at_q = [s != 0 and half(c) for s, c in zip(step, big_q, strict=True)]

    def around() -> set[Point]:
        return set(_sides([(c - 1, c) if still[k] else (c,) for k, c in enumerate(voxel)]))

    def passage(faces: list[bool], offset: int) -> set[Point]:
        return set(_sides([(c - 1, c) if still[k] else
                           tuple(sorted((c, c + offset * step[k]))) if faces[k] else (c,)
                           for k, c in enumerate(voxel)]))

    def ordered(voxels: set[Point]) -> list[Point]:
        return sorted(voxels, reverse=not forward)

    here = around()
    yield from ordered(passage(at_p, -1) - here)
    yield from ordered(here)
    if big_p == big_q:
        return
    size = [abs(b - a) for a, b in zip(big_p, big_q, strict=True)]
    left, m = [n for _, n, _ in axes], [t for _, _, t in axes]
    while any(left):
        live = [k for k in range(dim) if left[k]]
        first = live[0]
        for k in live[1:]:
            if m[k] * size[first] < m[first] * size[k]:
                first = k
        crossing = [k for k in live if m[k] * size[first] == m[first] * size[k]]
        touched = passage([k in crossing for k in range(dim)], 1)
        for k in crossing:
            voxel[k] += step[k]
            m[k], left[k] = m[k] + 2 * scale, left[k] - 1
        after = around()
        yield from ordered(touched - here - after)
        yield from ordered(after)
        here = after
    yield from ordered(passage(at_q, 1) - here)


def iter_supercover(p: PointLike, q: PointLike) -> Iterator[Point]:
    """Yield the supercover of the segment from real ``p`` to real ``q`` event by event.

    >>> next(iter_supercover((0.5, 0), (2, 0)))
    (0, 0)
    """
    big_p, big_q, scale = as_real_points(p, q)
    return _supercover(big_p, big_q, scale)


def supercover(p: PointLike, q: PointLike) -> list[Point]:
    """Every voxel the segment touches, by integer events; ``== spec.real_supercover.supercover``.

    >>> supercover((0.5, 0), (2, 0))
    [(0, 0), (1, 0), (2, 0)]
    """
    return list(iter_supercover(p, q))
