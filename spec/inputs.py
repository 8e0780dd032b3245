"""What every ``line`` function of voxline accepts, and the error for what it does not.

This module is part of the specification: ``spec``, ``reference`` and ``fast``
all validate their arguments here, so they accept exactly the same inputs and
reject the rest with the same messages.

Accepted coordinates are Python ``int`` and NumPy integer scalars (anything
with ``__index__`` that is not a boolean). ``bool``, ``float`` (even ``2.0``),
``Fraction``, ``str`` and ``None`` are rejected with a ``TypeError`` that
names the argument and the position, e.g. ``q[0] must be an integer, got
float 1.5``.
"""

from __future__ import annotations

import math
import operator
import re
import sys
from collections.abc import Sequence
from typing import Any

from ._select import select

#: A point as callers may pass it: a sequence of integers (tuple, list, range,
#: array.array, memoryview) or a 1-D NumPy integer array; never a dict, a set,
#: a str, bytes, a bytearray or an iterator. Checked at run time by :func:`as_point`.
PointLike = Any
Point = tuple[int, ...]

#: The tie policies, in the order of the definition's table.
TIES: tuple[str, ...] = ("symmetric", "start", "end", "floor", "ceil", "even")


#: The most decimal digits an integer given as text may have, when the
#: interpreter sets no limit of its own (``sys.get_int_max_str_digits``).
MAX_DIGITS = 4300

#: The longest value an error message shows; longer ones are cut with ``...``.
SHOWN = 40


def digit_limit() -> int:
    """The most digits :func:`integer_from_text` reads: the interpreter's limit, else
    :data:`MAX_DIGITS`."""
    return getattr(sys, "get_int_max_str_digits", lambda: 0)() or MAX_DIGITS


def shown(value: object) -> str:
    """``repr(value)`` cut to :data:`SHOWN` characters; never raises (even for an
    integer too long to print)."""
    try:
        text = repr(value)
    except ValueError:  # an int past the interpreter's digit limit
        return f"<more than {digit_limit()} digits>"
    return text if len(text) <= SHOWN else text[:SHOWN - 3] + "..."


def _describe(value: object) -> str:
    """``float 1.5``, ``str 'a'``, ``NoneType None``: the type, then the value."""
    return f"{type(value).__name__} {shown(value)}"


_DECIMAL = re.compile(r"[+-]?[0-9]+", re.ASCII)


def integer_from_text(text: str, name: str) -> int:
    """The integer written in decimal in ``text`` (an optional sign, then ASCII digits).

    Raises ``ValueError`` naming ``name`` for anything else, and for more
    digits than :func:`digit_limit`, without echoing a long ``text``.
    """
    if _DECIMAL.fullmatch(text) is None:
        raise ValueError(f"{name} must be an integer, got {shown(text)}")
    digits = len(text.lstrip("+-"))
    if digits > digit_limit():
        raise ValueError(
            f"{name} has {digits} digits, more than the limit of {digit_limit()} digits"
        )
    return int(text, 10)


def _is_boolean(value: object) -> bool:
    """True for ``bool`` and NumPy's ``bool_`` (checked by name: no NumPy import)."""
    return isinstance(value, bool) or type(value).__name__ in ("bool_", "bool")


def as_integer(value: object, name: str) -> int:
    """Return ``value`` as a Python ``int``; raise ``TypeError`` naming ``name`` otherwise."""
    if isinstance(value, int) and not isinstance(value, bool):
        return int(value)
    if not _is_boolean(value):
        try:
            return operator.index(value)  # type: ignore[arg-type]
        except TypeError:
            pass
    raise TypeError(f"{name} must be an integer, got {_describe(value)}")


#: What a point may be, for error messages.
ACCEPTED_POINTS = "a sequence (tuple, list) or 1-D array of integers"


def is_array(value: object) -> bool:
    """Whether ``value`` is an array object (NumPy's protocol: ``ndim`` and ``__array__``)."""
    return hasattr(value, "ndim") and (
        hasattr(value, "__array__") or hasattr(value, "__array_interface__"))


def check_point_type(value: object, name: str) -> None:
    """Raise ``TypeError`` naming ``name`` unless ``value`` is a sequence or an array.

    A sequence is an instance of ``collections.abc.Sequence`` other than
    ``str``, ``bytes`` and ``bytearray``; dicts, sets, iterators and other
    iterables are not points (their order, or their items, are not coordinates).
    """
    if type(value) in (tuple, list) or is_array(value):
        return
    if isinstance(value, (str, bytes, bytearray)) or not isinstance(value, Sequence):
        raise TypeError(f"{name} must be {ACCEPTED_POINTS}, got {type(value).__name__}")


def as_point(value: PointLike, name: str) -> Point:
    """Return ``value`` as a tuple of ``int``; ``name`` ("p" or "q") is used in errors."""
    check_point_type(value, name)
    if getattr(value, "ndim", 1) != 1:
        raise TypeError(
            f"{name} must be a one-dimensional sequence of integers, "
            f"got an array of shape {getattr(value, 'shape', '?')}"
        )
    point = tuple(as_integer(c, f"{name}[{k}]") for k, c in enumerate(value))
    if not point:
        raise ValueError(f"{name} must have at least one coordinate, got none")
    return point


def as_points(p: PointLike, q: PointLike) -> tuple[Point, Point]:
    """Validate both endpoints: integers, same dimension ``D >= 1``."""
    p_, q_ = as_point(p, "p"), as_point(q, "q")
    if len(p_) != len(q_):
        raise ValueError(
            f"p and q must have the same dimension, got {len(p_)} and {len(q_)}"
        )
    return p_, q_


def as_policy(ties: object) -> str:
    """Return ``ties`` if it names a tie policy; raise ``ValueError`` listing them otherwise."""
    if isinstance(ties, str) and ties in TIES:
        return ties
    names = ", ".join(repr(t) for t in TIES)
    raise ValueError(f"ties must be one of {names}, got {ties!r}")


def as_step(i: object, n: int) -> int:
    """Return the step index ``i`` if ``0 <= i <= n``; ``IndexError`` otherwise."""
    step = as_integer(i, "i")
    if not 0 <= step <= n:
        raise IndexError(f"i must be in 0..{n} for this line, got {step}")
    return step


def distance(a: Any, b: Any) -> Any:
    """``|b - a|``, by a comparison and :func:`~voxline.spec._select.select` only."""
    return select(b < a, a - b, b - a)


def chebyshev_length(p: Point, q: Point) -> int:
    """``n = max_k |q_k - p_k|``: the line has ``n + 1`` voxels.

    Comparisons and :func:`~voxline.spec._select.select` only, so the proofs
    evaluate this very function on symbolic points (lemmas ``voxel-*``).
    """
    n: Any = 0
    for a, b in zip(p, q, strict=True):
        d = distance(a, b)
        n = select(n < d, d, n)
    return n  # type: ignore[no-any-return]


#: What a real coordinate may be, for error messages.
ACCEPTED_REALS = "a real number (int, float, fractions.Fraction, NumPy integer or float)"


def _exact_ratio(value: object, name: str) -> tuple[int, int] | None:
    """``(numerator, denominator)`` of a float-like ``value``, exactly; ``None`` if it has none.

    Python and NumPy floats (``float``, ``float64``, ``float32``, ``float16``,
    ``longdouble``) and ``decimal.Decimal`` give their exact value through
    ``as_integer_ratio``: no float arithmetic. NaN and the infinities have no
    ratio and raise ``ValueError`` naming ``name``.
    """
    ratio = getattr(value, "as_integer_ratio", None)
    if ratio is None or isinstance(value, (int, str, bytes)):
        return None
    try:
        num, den = ratio()
    except (ValueError, OverflowError):
        raise ValueError(f"{name} must be finite, got {_describe(value)}") from None
    return operator.index(num), operator.index(den)


def as_real(value: object, name: str) -> tuple[int, int]:
    """``value`` as the exact reduced pair ``(numerator, denominator)``, ``denominator > 0``.

    Accepts what :func:`as_integer` accepts (``(v, 1)``), ``fractions.Fraction``
    and anything with an exact ``as_integer_ratio`` (:func:`_exact_ratio`);
    ``-0.0`` is ``(0, 1)``. ``bool``, ``str``, ``complex`` and ``None`` raise
    ``TypeError`` naming ``name``; NaN and infinities raise ``ValueError``.
    """
    if _is_boolean(value):
        raise TypeError(f"{name} must be {ACCEPTED_REALS}, got {_describe(value)}")
    try:
        return as_integer(value, name), 1
    except TypeError:
        pass
    num = getattr(value, "numerator", None)
    den = getattr(value, "denominator", None)
    if type(num) is int and type(den) is int and den > 0:  # fractions.Fraction
        return num, den
    ratio = _exact_ratio(value, name)
    if ratio is None:
        raise TypeError(f"{name} must be {ACCEPTED_REALS}, got {_describe(value)}")
    return ratio


def as_real_point(value: PointLike, name: str) -> tuple[tuple[int, int], ...]:
    """``value`` as a tuple of exact ``(numerator, denominator)`` pairs; ``name`` in errors.

    The same containers as :func:`as_point` (sequences, 1-D arrays of any
    real dtype), each coordinate read by :func:`as_real`.
    """
    check_point_type(value, name)
    if getattr(value, "ndim", 1) != 1:
        raise TypeError(
            f"{name} must be a one-dimensional sequence of numbers, "
            f"got an array of shape {getattr(value, 'shape', '?')}"
        )
    point = tuple(as_real(c, f"{name}[{k}]") for k, c in enumerate(value))
    if not point:
        raise ValueError(f"{name} must have at least one coordinate, got none")
    return point


def common_scale(*points: tuple[tuple[int, int], ...]) -> tuple[tuple[Point, ...], int]:
    """The points as integer points over one common denominator: ``((P, Q, ...), L)``.

    ``L`` is the least common multiple of every coordinate's denominator
    (a power of two when every coordinate is a float), so coordinate ``k``
    of the ``j``-th point is exactly ``points[j][k] == scaled[j][k] / L``.
    """
    scale = 1
    for point in points:
        for _, den in point:
            scale = scale * den // math.gcd(scale, den)
    scaled = tuple(tuple(num * (scale // den) for num, den in point) for point in points)
    return scaled, scale


def as_real_points(p: PointLike, q: PointLike) -> tuple[Point, Point, int]:
    """Validate both real endpoints; return them scaled: ``(P, Q, L)``, ``p == P/L``, ``q == Q/L``.

    Same dimension ``D >= 1``; :func:`as_real_point` for each; :func:`common_scale`.
    For integer endpoints ``L == 1`` and ``(P, Q) == as_points(p, q)``.
    """
    p_, q_ = as_real_point(p, "p"), as_real_point(q, "q")
    if len(p_) != len(q_):
        raise ValueError(
            f"p and q must have the same dimension, got {len(p_)} and {len(q_)}"
        )
    (big_p, big_q), scale = common_scale(p_, q_)
    return big_p, big_q, scale
