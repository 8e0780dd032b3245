"""The nearest-voxel discrete line, by its definition, in exact arithmetic.

Definition. For integer points ``p``, ``q`` of dimension ``D >= 1`` let
``d = q - p`` and ``n = max_k |d_k|``. The line has the ``n + 1`` voxels
``V(0), ..., V(n)``. Voxel ``V(i)`` rounds the continuous point
``c(i) = p + i * d / n`` coordinate by coordinate to the nearest integer; for
``n == 0`` the line is the single voxel ``p``. When ``c_k(i)`` is exactly half
way between two integers (a *tie*) the policy ``ties`` decides:

=============  ==============================================================
``symmetric``  toward ``p_k`` if ``2i < n``, toward ``q_k`` if ``2i > n``,
               to the lower integer if ``2i == n``
``start``      toward ``p_k``
``end``        toward ``q_k``
``floor``      to the lower integer
``ceil``       to the upper integer
``even``       to the even integer
=============  ==============================================================

Only integer arithmetic is used (``c_k(i) = numerator / n`` is kept as the
integer pair ``divmod(numerator, n)``): no floating point, no built-in rounding.
The rounding and the tie rule are written with integer operations and
:func:`~voxline.spec._select.select` only, so ``proofs/`` evaluates these very
functions on z3 terms. This module is the truth the other implementations are
judged by; nothing in it is written for speed.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from ._select import select
from .box import as_box, as_endpoint, kept
from .inputs import (
    Point,
    PointLike,
    as_points,
    as_policy,
    as_step,
    chebyshev_length,
)


def tie_goes_down(ties: str, i: Any, n: Any, start: Any, end: Any, lower: Any) -> Any:
    """Whether a tie between ``lower`` and ``lower + 1`` at step ``i`` goes to ``lower``.

    ``start`` and ``end`` are the coordinate's values at ``p`` and ``q``. A tie
    only happens strictly between them, so "toward ``start``" means "down"
    exactly when ``start <= lower`` (and "toward ``end``" when ``end <= lower``).
    Comparisons, ``%`` and :func:`select` only: the proofs evaluate this very
    function on z3 terms.
    """
    if ties == "symmetric":
        toward = select(2 * i < n, start, end)
        return select(2 * i == n, True, toward <= lower)
    if ties == "start":
        return start < end
    if ties == "end":
        return end < start
    if ties == "floor":
        return True
    if ties == "ceil":
        return False
    return lower % 2 == 0  # "even"


def numerator(a: Any, b: Any, i: Any, n: Any) -> Any:
    """``n * c_k(i)`` for a coordinate running from ``a`` (at p) to ``b`` (at q).

    ``c_k(i) = a + i*(b - a)/n = numerator / n``, so with ``lower, rem =
    divmod(numerator, n)`` the exact point is ``lower + rem/n``, ``0 <= rem < n``.
    """
    return a * n + i * (b - a)


def nearest(lower: Any, rem: Any, n: Any, goes_down: Any) -> Any:
    """The integer nearest to ``lower + rem/n`` (``0 <= rem < n``); at a tie
    (``2*rem == n``) the lower one iff ``goes_down``."""
    twice = 2 * rem
    at_tie = select(goes_down, lower, lower + 1)
    return select(twice < n, lower, select(twice > n, lower + 1, at_tie))


def rounded(lower: Any, rem: Any, a: Any, b: Any, i: Any, n: Any, ties: str) -> Any:
    """``V_k(i)`` from ``divmod(numerator(a, b, i, n), n) == (lower, rem)``.

    Integer arithmetic and :func:`select` only, so the proofs run it on z3
    terms; only the division itself (``divmod``) is restated there, by its
    definition ``numerator == n*lower + rem, 0 <= rem < n``.
    """
    return nearest(lower, rem, n, tie_goes_down(ties, i, n, a, b, lower))


def coordinate(a: int, b: int, i: int, n: int, ties: str) -> int:
    """``V_k(i)`` for one coordinate running from ``a`` (at p) to ``b`` (at q), ``n >= 1``.

    The proofs evaluate this very function on z3 terms, with ``divmod`` given
    its Euclidean definition once (``voxline.proofs.symbolic``).
    """
    lower, rem = divmod(numerator(a, b, i, n), n)
    return rounded(lower, rem, a, b, i, n, ties)


def rounded_voxel(p: Point, q: Point, i: int, n: int, ties: str) -> Point:
    """``V(i)`` for ``n >= 1``: every coordinate rounded on its own."""
    return tuple(coordinate(a, b, i, n, ties) for a, b in zip(p, q, strict=True))


def _voxel(p: Point, q: Point, i: int, n: int, ties: str) -> Point:
    """``V(i)`` for any ``n >= 0``: for ``n == 0`` the single voxel ``p``.

    The one-voxel line (``p == q``, ``i == 0``) is rounded with one step in
    place of none: ``c(0) = p`` exactly, so the value is ``p``, with no branch
    on ``n`` (the proofs evaluate this function on z3 terms, lemmas ``voxel-*``).
    """
    return rounded_voxel(p, q, i, select(n == 0, 1, n), ties)


def voxel(p: PointLike, q: PointLike, i: int, *, ties: str = "symmetric") -> Point:
    """The voxel ``V(i)`` of the line from ``p`` to ``q``, in O(D) exact operations.

    Guarantee: ``voxel(p, q, i, ties=t) == line(p, q, ties=t)[i]`` for every
    ``0 <= i <= n``; any other ``i`` raises ``IndexError``.

    >>> voxel((0, 0, 0), (27, 11, 4), 13)
    (13, 5, 2)
    """
    p_, q_ = as_points(p, q)
    ties = as_policy(ties)
    n = chebyshev_length(p_, q_)
    return _voxel(p_, q_, as_step(i, n), n, ties)


def iter_line(
    p: PointLike,
    q: PointLike,
    *,
    ties: str = "symmetric",
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> Iterator[Point]:
    """Yield the voxels ``V(0), ..., V(n)`` of the line from ``p`` to ``q`` lazily.

    Guarantee: the same voxels as :func:`line`, one at a time, in constant
    memory, so a line of 10**12 voxels can be walked. The arguments are
    validated when this function is called, not at the first ``next()``.
    With ``box`` or ``shape`` every voxel of the full line is still visited
    (this is the definition; :func:`voxline.spec.clip.index_range` finds the
    kept range in O(D)).

    >>> next(iter_line((0, 0, 0), (27, 11, 4)))
    (0, 0, 0)
    """
    p_, q_ = as_points(p, q)
    ties = as_policy(ties)
    n = chebyshev_length(p_, q_)
    region = as_box(box, shape, len(p_))
    last = n if as_endpoint(endpoint) else n - 1
    voxels = (_voxel(p_, q_, i, n, ties) for i in range(last + 1))
    return kept(voxels, region)


def line(
    p: PointLike,
    q: PointLike,
    *,
    ties: str = "symmetric",
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> list[Point]:
    """The nearest-voxel discrete line from ``p`` to ``q``, both included.

    Guarantee: ``n + 1`` voxels, ``n = max_k |q_k - p_k|``; voxel ``i`` is
    ``c(i) = p + i * (q - p) / n`` rounded to the nearest integer in every
    coordinate, ties decided by ``ties`` (one of :data:`TIES`). Exact for
    integers of any size.

    Clipping and half-open segments (the definition, by filtering):
    ``endpoint=False`` drops ``V(n)`` (for ``n == 0`` the line is then empty);
    ``shape=s`` keeps the voxels with ``0 <= v_k < s_k`` and ``box=(lo, hi)``
    those with ``lo_k <= v_k < hi_k`` (:mod:`voxline.spec.box`), in their
    order on the full line. The voxels are never re-drawn between clipped
    endpoints: the result is a sub-sequence of the full line.

    >>> line((0, 0, 0), (27, 11, 4))  # doctest: +NORMALIZE_WHITESPACE
    [(0, 0, 0), (1, 0, 0), (2, 1, 0), (3, 1, 0), (4, 2, 1), (5, 2, 1),
     (6, 2, 1), (7, 3, 1), (8, 3, 1), (9, 4, 1), (10, 4, 1), (11, 4, 2),
     (12, 5, 2), (13, 5, 2), (14, 6, 2), (15, 6, 2), (16, 7, 2), (17, 7, 3),
     (18, 7, 3), (19, 8, 3), (20, 8, 3), (21, 9, 3), (22, 9, 3), (23, 9, 3),
     (24, 10, 4), (25, 10, 4), (26, 11, 4), (27, 11, 4)]
    """
    return list(iter_line(p, q, ties=ties, box=box, shape=shape, endpoint=endpoint))
