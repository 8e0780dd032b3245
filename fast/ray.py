"""``voxline.ray``: the walk of a ray ``origin + t*direction`` through a grid, exact.

Meaning. With ``t_max`` given: the 6-connected walk
(:func:`voxline.spec.real_walk.walk`) of the segment from ``origin`` to
``origin + t_max*direction``, clipped to the grid ``0 <= v_k < shape_k`` when
``shape`` is given (by filtering, as ``walk(..., shape=shape)``). With
``t_max=None``: the walk of the whole ray ``t >= 0`` clipped to the grid, that
is the clipped walk of the segment to ``origin + T*direction`` for any ``T``
past twice the time ``t_exit`` the ray leaves the grid's closed box
``[-1/2, shape_k - 1/2]``: every such ``T`` gives the same voxels (after ``t_exit``
every voxel the walk enters lies outside the grid, and every corner before it lies
in the segment's first half, where ``corners="symmetric"`` orders it as a ray's
corners are ordered: ascending axes; a ``T`` between ``t_exit`` and ``2*t_exit`` could
put a corner in the second half and flip it), so the corner at the exit, where the
ray leaves through an edge or a vertex, is walked as the ray walks it. ``shape`` is then
required; a ray that never reaches the grid gives no voxels, a ray with
``direction == 0`` the voxel of ``origin`` (if it is in the grid).

Exact: ``T`` is the least power of two past ``2*t_exit`` (an exact rational),
so a float ray's far point is dyadic and, in the kernel's domain, the walk runs
in ``fast/_real.c``.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from voxline.spec.box import as_box
from voxline.spec.inputs import as_real, as_real_point

from . import real


def _exit_time(origin: tuple[Fraction, ...], direction: tuple[Fraction, ...],
               shape: tuple[int, ...]) -> Fraction | None:
    """When the ray leaves the closed box ``[-1/2, shape_k - 1/2]``: the earliest far-face
    time over the moving axes (``None`` if no axis moves)."""
    times = []
    for o, d, s in zip(origin, direction, shape, strict=True):
        if d:
            face = Fraction(2 * s - 1, 2) if d > 0 else Fraction(-1, 2)
            times.append((face - o) / d)
    return min(times) if times else None


def _past(t: Fraction) -> Fraction:
    """The least power of two strictly greater than ``t > 0``."""
    power = Fraction(2) ** (t.numerator.bit_length() - t.denominator.bit_length() - 1)
    while power <= t:
        power *= 2
    return power


def ray(origin: object, direction: object, *, t_max: object = None, shape: object = None,
        corners: str = "symmetric") -> np.ndarray:
    """The voxels the ray ``origin + t*direction`` (``0 <= t <= t_max``) passes through,
    clipped to the grid of ``shape``, as a ``(count, D)`` int64 array in walk order.

    Guarantee: ``ray(o, d, t_max=t, shape=s, corners=c)`` equals
    ``voxline.spec.real_walk.walk(o, o + t*d, corners=c, shape=s)`` exactly; with
    ``t_max=None`` the same for every ``t`` past twice the ray's exit time from the
    grid (module doc). ``origin``, ``direction``, ``t_max``: ints, floats, Fractions.

    >>> ray((0.5, 0.25), (1.0, 0.5), shape=(3, 3)).tolist()
    [[1, 0], [1, 1], [2, 1]]
    """
    o = tuple(Fraction(*c) for c in as_real_point(origin, "origin"))
    d = tuple(Fraction(*c) for c in as_real_point(direction, "direction"))
    if len(o) != len(d):
        raise ValueError(f"origin and direction must have the same dimension, got {len(o)} "
                         f"and {len(d)}")
    if t_max is None:
        region = as_box(None, shape, len(o)) if shape is not None else None
        if region is None:
            raise ValueError("ray with t_max=None walks until the ray leaves the grid: give "
                             "shape=(the grid's shape), or give t_max")
        exit_time = _exit_time(o, d, tuple(region[1]))
        if exit_time is not None and exit_time < 0:
            return np.empty((0, len(o)), dtype=np.int64)
        t = Fraction(0) if exit_time is None else _past(max(2 * exit_time, Fraction(1, 2**64)))
    else:
        t = Fraction(*as_real(t_max, "t_max"))
        if t < 0:
            raise ValueError(f"t_max must be None or >= 0, got {t_max!r}")
    end = tuple(a + t * b for a, b in zip(o, d, strict=True))
    return real.walk(o, end, corners=corners, shape=shape)
