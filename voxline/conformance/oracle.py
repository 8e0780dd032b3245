"""The expected lines: ``voxline.spec`` under every tie policy, computed at once.

The checker compares each received line with up to six expected lines (one per
policy). Calling ``spec.line`` six times costs six times its ``Fraction``
arithmetic; here ``c_k(i) = (n * p_k + i * d_k) / n`` is kept as an integer
numerator over ``n``, rounded once, and only a tie asks the spec's own
:func:`~voxline.spec.line.tie_goes_down` per policy. The result is
``{t: spec.line(p, q, ties=t) for t in policies}``; ``tests/test_check.py``
holds it to that on every octant, every policy and huge coordinates.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache

from voxline.spec.inputs import TIES, Point, as_points, chebyshev_length
from voxline.spec.line import tie_goes_down

Line = list[Point]


def _round_all(a: int, b: int, i: int, n: int, policies: tuple[str, ...]) -> list[int]:
    """``V_k(i)`` under each policy, for the coordinate running from ``a`` to ``b``."""
    lower, excess = divmod(n * a + i * (b - a), n)  # c = lower + excess / n, 0 <= excess < n
    if 2 * excess != n:  # no tie: every policy rounds alike
        value = lower if 2 * excess < n else lower + 1
        return [value] * len(policies)
    return [lower if tie_goes_down(t, i, n, a, b, lower) else lower + 1 for t in policies]


def expected_lines(
    p: Iterable[int], q: Iterable[int], policies: Iterable[str] = TIES
) -> dict[str, Line]:
    """``{t: voxline.spec.line(p, q, ties=t)}`` for every policy ``t`` in ``policies``.

    Guarantee: equal to calling the spec once per policy, for integers of any
    size; validates ``p`` and ``q`` with the spec's input rules. The result is
    cached and shared: do not modify it.
    """
    return _expected(tuple(p), tuple(q), tuple(policies))


@lru_cache(maxsize=1 << 16)
def _expected(p: tuple[int, ...], q: tuple[int, ...], names: tuple[str, ...]) -> dict[str, Line]:
    p_, q_ = as_points(p, q)
    n = chebyshev_length(p_, q_)
    if n == 0:
        return {t: [p_] for t in names}
    lines: dict[str, Line] = {t: [] for t in names}
    for i in range(n + 1):
        columns = [_round_all(a, b, i, n, names) for a, b in zip(p_, q_, strict=True)]
        for index, t in enumerate(names):
            lines[t].append(tuple(col[index] for col in columns))
    return lines
