"""Which steps of a line lie in a box: the exact index range, in O(D) operations.

:func:`voxline.spec.line` defines the clipped line by filtering every voxel
of the full line; this module finds the same voxels without visiting them, so
a fast implementation can generate only that range. Tests compare the two.

Why a range. On axis ``k`` the coordinate ``V_k(i)`` is monotone in ``i``
(nondecreasing when ``d_k > 0``, nonincreasing when ``d_k < 0``, constant when
``d_k == 0``): rounding an increasing sequence to the nearest integer keeps it
nondecreasing whichever way ties go. So ``{i : V_k(i) >= t}`` is a suffix or a
prefix of ``0..n``, and ``{i : lo_k <= V_k(i) < hi_k}`` is an interval. The
clipped line is the intersection of the ``D`` intervals (and of ``0..n - 1``
with ``endpoint=False``): one range of consecutive steps.

Where the interval ends. ``V_k(i) >= t`` holds when ``c_k(i) > t - 1/2``, fails
when ``c_k(i) < t - 1/2``, and at ``c_k(i) == t - 1/2`` (a tie) depends on the
policy. ``c_k(i) = p_k + i d_k / n`` crosses ``t - 1/2`` at step
``x = (2t - 1 - 2p_k) n / (2 d_k)``; exact floor division gives ``floor(x)``,
and the answer at the one step that can be a tie is read from the definition
itself (:func:`voxline.spec.line.voxel`), so every policy is covered by the
same code and nothing here restates the tie rules.
"""

from __future__ import annotations

from .box import as_box, as_endpoint
from .inputs import Point, PointLike, as_points, as_policy, chebyshev_length
from .line import voxel


def _count_at_least(p: Point, q: Point, n: int, k: int, t: int, ties: str) -> int:
    """``#{i in 0..n : V_k(i) >= t}``, from the crossing of ``t - 1/2`` (``n > 0``)."""
    a, d = p[k], q[k] - p[k]
    if d == 0:
        return n + 1 if a >= t else 0
    b = ((2 * t - 1 - 2 * a) * n) // (2 * d)  # floor(x), exact for any sign of d

    def holds(i: int) -> bool:
        return voxel(p, q, i, ties=ties)[k] >= t

    if d > 0:  # false before x, true after: the first true step is b or b + 1
        if b < 0:
            return n + 1
        first = b if b <= n and holds(b) else b + 1
        return max(0, n + 1 - first)
    # d < 0: true before x, false after: the last true step is b or b - 1
    if b > n:
        return n + 1
    if b < 0:
        return 0
    last = b if holds(b) else b - 1
    return last + 1


def axis_range(p: Point, q: Point, k: int, lo: int, hi: int, ties: str) -> range:
    """The steps ``i`` (a ``range``) with ``lo <= V_k(i) < hi`` on axis ``k``."""
    n = chebyshev_length(p, q)
    if n == 0:
        return range(1) if lo <= p[k] < hi else range(0)
    at_lo = _count_at_least(p, q, n, k, lo, ties)
    at_hi = _count_at_least(p, q, n, k, hi, ties)
    if q[k] >= p[k]:  # suffixes: V >= lo from n + 1 - at_lo, V >= hi from n + 1 - at_hi
        return range(n + 1 - at_lo, n + 1 - at_hi)
    return range(at_hi, at_lo)  # prefixes of lengths at_lo (V >= lo) and at_hi (V >= hi)


def index_range(
    p: PointLike,
    q: PointLike,
    *,
    ties: str = "symmetric",
    box: object = None,
    shape: object = None,
    endpoint: bool = True,
) -> range:
    """The steps ``i`` whose voxels ``line(p, q, ...)`` keeps, with the same arguments.

    Guarantee: ``[voxel(p, q, i) for i in index_range(...)]`` equals
    ``line(p, q, ...)`` with the same arguments, for every policy, box and
    size of integers; O(D) exact integer operations (no walk along the line).

    >>> index_range((0, 0, 0), (27, 11, 4), shape=(10, 10, 10))
    range(0, 10)
    >>> index_range((-2**40, 0, 0), (2**40, 5, 7), shape=(512, 512, 512))
    range(1099511627776, 1099511628288)
    """
    p_, q_ = as_points(p, q)
    policy = as_policy(ties)
    region = as_box(box, shape, len(p_))
    n = chebyshev_length(p_, q_)
    first, stop = 0, (n + 1 if as_endpoint(endpoint) else n)
    if region is not None:
        for k, (lo, hi) in enumerate(zip(*region, strict=True)):
            axis = axis_range(p_, q_, k, lo, hi, policy)
            first, stop = max(first, axis.start), min(stop, axis.stop)
    return range(first, max(first, stop))
