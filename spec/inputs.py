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

import operator
from typing import Any

#: A point as callers may pass it: a sequence of integers (tuple, list) or a
#: 1-D NumPy integer array. Checked at run time by :func:`as_point`.
PointLike = Any
Point = tuple[int, ...]

#: The tie policies, in the order of the definition's table.
TIES: tuple[str, ...] = ("symmetric", "start", "end", "floor", "ceil", "even")


def _describe(value: object) -> str:
    """``float 1.5``, ``str 'a'``, ``NoneType None``: the type, then the value."""
    return f"{type(value).__name__} {value!r}"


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


def as_point(value: PointLike, name: str) -> Point:
    """Return ``value`` as a tuple of ``int``; ``name`` ("p" or "q") is used in errors."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise TypeError(
            f"{name} must be a sequence of integers, got {type(value).__name__}"
        )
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


def chebyshev_length(p: Point, q: Point) -> int:
    """``n = max_k |q_k - p_k|``: the line has ``n + 1`` voxels."""
    return max(abs(b - a) for a, b in zip(p, q, strict=True))
