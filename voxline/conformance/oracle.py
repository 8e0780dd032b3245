"""The expected lines: ``voxline.spec`` under every tie policy, computed at once.

The checker compares each received line with up to six expected lines (one per
policy). Calling ``spec.line`` six times costs six times the exact arithmetic;
here the exact point ``c(i)`` is computed once per coordinate and rounded with
the spec's own :func:`~voxline.spec.line.nearest` and
:func:`~voxline.spec.line.tie_goes_down`, so the result is, by construction and
by test, ``{t: spec.line(p, q, ties=t) for t in policies}``.
"""

from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction
from functools import lru_cache

from voxline.spec.inputs import TIES, Point, as_points, chebyshev_length
from voxline.spec.line import nearest, tie_goes_down

Line = list[Point]


def _round_all(c: Fraction, i: int, n: int, a: int, b: int, policies: tuple[str, ...]) -> list[int]:
    lower = c.numerator // c.denominator
    if 2 * (c - lower) != 1:  # no tie: every policy rounds alike
        value = nearest(c, True)
        return [value] * len(policies)
    return [nearest(c, tie_goes_down(t, i, n, a, b, lower)) for t in policies]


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
    lines: dict[str, Line] = {t: [] for t in names}
    if n == 0:
        return {t: [p_] for t in names}
    for i in range(n + 1):
        columns = [
            _round_all(a + Fraction(i * (b - a), n), i, n, a, b, names)
            for a, b in zip(p_, q_, strict=True)
        ]
        for index, t in enumerate(names):
            lines[t].append(tuple(col[index] for col in columns))
    return lines
