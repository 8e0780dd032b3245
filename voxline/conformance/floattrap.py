"""Float traps: small lines where the usual float formulations round differently.

Line code written with floats computes ``c(i) = a + i * (b - a) / n`` in one
of a few ways and rounds it. At a tie the exact value is ``k + 1/2``; the
float one is often a hair off (``np.linspace(0, 29, 55)[27]`` is
``14.500000000000002``), so it rounds the other way than the exact value under
the same rounding rule. :func:`search` finds such lines, deterministically,
for every formulation of :data:`FORMULATIONS`:

- values: ``linspace`` (``a + i * ((b - a) / n)``, NumPy's order of
  operations, the same as ``a + i * step``), the lerp ``a + (b - a) * (i /
  n)``, and ``a + (i * (b - a)) / n`` (the product first), each in float64 and
  in float32 (every operation rounded to float32);
- rounding: half to even (Python ``round``, ``np.round``, ``np.rint``) and
  ``floor(x + 0.5)`` (the addition in the same float type);

a line is a trap for a formulation when some coordinate at some step rounds,
in floats, to another integer than the exact ``c(i)`` under the same rule.
The product-first formulation has no trap with ``|coordinate| <= 100`` (its
quotient is correctly rounded and ``k + 1/2`` is representable); the search
says so by finding none.
Standard library only (float32 through :mod:`struct`).
"""

from __future__ import annotations

import itertools
import math
import struct
from collections.abc import Callable, Iterator
from fractions import Fraction

Point = tuple[int, ...]

_F32 = struct.Struct("f")


def f32(x: float) -> float:
    """``x`` rounded to float32 (exact for one +, -, *, / of float32 operands)."""
    return _F32.unpack(_F32.pack(x))[0]  # type: ignore[no-any-return]


def _linspace64(a: int, b: int, i: int, n: int) -> float:
    return i * ((b - a) / n) + a if i < n else float(b)


def _lerp64(a: int, b: int, i: int, n: int) -> float:
    return a + (b - a) * (i / n)


def _product64(a: int, b: int, i: int, n: int) -> float:
    return a + (i * (b - a)) / n


def _linspace32(a: int, b: int, i: int, n: int) -> float:
    if i == n:
        return f32(b)
    return f32(f32(i * f32(f32(f32(b) - f32(a)) / n)) + f32(a))


def _lerp32(a: int, b: int, i: int, n: int) -> float:
    return f32(f32(a) + f32(f32(f32(b) - f32(a)) * f32(i / n)))


def _product32(a: int, b: int, i: int, n: int) -> float:
    return f32(f32(a) + f32(f32(i * f32(f32(b) - f32(a))) / n))


VALUES: dict[str, Callable[[int, int, int, int], float]] = {
    "float64 linspace": _linspace64,
    "float64 a+(b-a)*(i/n)": _lerp64,
    "float64 a+(i*(b-a))/n": _product64,
    "float32 linspace": _linspace32,
    "float32 a+(b-a)*(i/n)": _lerp32,
    "float32 a+(i*(b-a))/n": _product32,
}


def _round_even(x: float, single: bool) -> int:
    return round(x)


def _floor_half(x: float, single: bool) -> int:
    return math.floor(f32(x + 0.5) if single else x + 0.5)


def _exact_even(c: Fraction) -> int:
    return round(c)


def _exact_floor_half(c: Fraction) -> int:
    return math.floor(c + Fraction(1, 2))


ROUNDINGS = {
    "round half even": (_round_even, _exact_even),
    "floor(x+0.5)": (_floor_half, _exact_floor_half),
}
#: every (values, rounding) pair, by name ``"float64 linspace, round half even"``
FORMULATIONS = tuple(f"{v}, {r}" for v, r in itertools.product(VALUES, ROUNDINGS))
#: the traps kept per formulation, and the largest |coordinate| of a trap
PER_FORMULATION = 3
MAX_COORD = 100


def trapped(name: str, p: Point, q: Point) -> bool:
    """Whether the formulation ``name`` rounds some ``c_k(i)`` of ``p -> q`` wrongly.

    Only tie steps are tried: with ``|coordinate| <= MAX_COORD`` an exact value
    that is not ``k + 1/2`` is at least ``1/n`` from one, far more than any
    float error here (float32 spacing at 100 is ``2**-17``), so only a tie can
    round the other way.
    """
    values, _, rounding = name.partition(", ")
    value, (float_round, exact_round) = VALUES[values], ROUNDINGS[rounding]
    single = values.startswith("float32")
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    for a, b in zip(p, q, strict=True):
        for i in range(1, n):
            if (2 * i * (b - a)) % (2 * n) == n and float_round(
                    value(a, b, i, n), single) != exact_round(a + Fraction(i * (b - a), n)):
                return True
    return False


def _candidates(dim: int) -> Iterator[tuple[Point, Point]]:
    """Small lines with a tie, by increasing ``n``, from a few small origins."""
    origins = ((0, 0, 0), (1, -3, 2), (-7, 5, -1), (13, -11, 4))
    for n in range(2, MAX_COORD - 13, 2):
        for e in range(1, n):
            if (e & -e) >= (n & -n):  # no tie (see voxline.conformance.ties)
                continue
            for origin in origins:
                p = origin[:dim]
                d = (n, e, n // 3)[:dim]
                yield p, tuple(a + c for a, c in zip(p, d, strict=True))


def search(dim: int) -> list[tuple[Point, Point, str]]:
    """``(p, q, formulation)``: the first :data:`PER_FORMULATION` traps of each one.

    Deterministic: candidates in a fixed order (increasing ``n``, then ``e``,
    then origin), every coordinate within :data:`MAX_COORD`.
    """
    found: list[tuple[Point, Point, str]] = []
    counts = dict.fromkeys(FORMULATIONS, 0)
    for p, q in _candidates(dim):
        for name in FORMULATIONS:
            if counts[name] < PER_FORMULATION and trapped(name, p, q):
                counts[name] += 1
                found.append((p, q, name))
        if all(c >= PER_FORMULATION for c in counts.values()):
            break
    return found
