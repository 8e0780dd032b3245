"""A volume read along a line: its values, the first hit, visibility, the sum, exactly.

Definitions, each a few lines over a family of lines (:mod:`voxline.spec.line`,
:mod:`voxline.spec.walk`, :mod:`voxline.spec.supercover`): the *kept steps* of
the family's sequence ``V(0), V(1), ...`` from ``p`` to ``q`` in a volume of
shape ``s`` are the pairs ``(i, V(i))`` whose voxel lies in the volume
(``0 <= V_k(i) < s_k``: ``spec.line(p, q, shape=s)``, ``spec.walk(p, q,
shape=s)``, ``spec.supercover(p, q, shape=s)``), in order, ``i`` being the
position in the family's full sequence.

- ``values_along``: the volume's values at the kept steps, in order;
- ``first_hit``: the first kept step whose value is *occupied* (nonzero, or
  ``> threshold`` when one is given), as ``(i, V(i))``; ``(-1, None)`` if none;
- ``visible``: no occupied voxel at a kept step strictly between the ends
  (every kept voxel but ``p`` and ``q``: for the line the steps ``0 < i < n``);
  with ``include_ends=True`` the ends count too;
- ``project``: ``weight`` times the sum of the values at the kept steps, exact.

A volume is anything indexed ``volume[v_0][v_1]...`` whose shape is its
``.shape`` (a NumPy array) or the lengths of its nested sequences (lists of
lists: rectangular, with no empty axis). Values are compared and added as
exact numbers (NumPy scalars by their ``.item()``; floats as the rationals they
are, by Python's exact comparisons and :class:`fractions.Fraction`), so the
definitions are exact for every dtype. A ``nan`` value is occupied when
``threshold`` is ``None`` (it is nonzero) and never above a threshold; a
non-finite value makes ``project`` follow IEEE 754 (``nan`` with ``nan`` or
both infinities, else the infinity).

Families: ``family="line"`` (the nearest-voxel line, policy ``ties``; its kept
steps found without the outside part by :mod:`voxline.spec.clip`),
``"walk"`` (the 6-connected walk, policy ``corners``; ``i`` is the number of
face moves made) and ``"supercover"`` (every voxel the closed segment touches,
no policy; ``i`` its position in the supercover's order). A family is one
entry of :data:`FAMILIES`: a function giving the kept ``(i, voxel)`` steps. The
walk's and the supercover's are enumerations of the whole sequence, filtered:
the definition, not written for speed.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from fractions import Fraction
from typing import Any

from .box import Box, as_box, inside
from .clip import index_range
from .corners import as_corners
from .inputs import Point, PointLike, as_points, as_policy
from .line import voxel
from .supercover import iter_supercover
from .walk import iter_walk

Steps = Iterator[tuple[int, Point]]


def line_steps(p: Point, q: Point, ties: str, region: Box, endpoint: bool) -> Steps:
    """The kept steps ``(i, V(i))`` of ``spec.line(p, q)`` in ``region``, in order.

    By :func:`voxline.spec.clip.index_range` (the same steps as filtering
    ``iter_line`` by ``inside``, tested in test_clip_spec.py), so a ray from far
    outside costs its kept steps only.
    """
    steps = index_range(p, q, ties=ties, box=region, endpoint=endpoint)
    return ((i, voxel(p, q, i, ties=ties)) for i in steps)


def _kept(voxels: Iterator[Point], region: Box) -> Steps:
    return ((i, v) for i, v in enumerate(voxels) if inside(v, region))


def walk_steps(p: Point, q: Point, corners: str, region: Box, endpoint: bool) -> Steps:
    """The kept steps ``(i, V(i))`` of ``spec.walk(p, q, corners=corners)`` in ``region``."""
    return _kept(iter_walk(p, q, corners=corners, endpoint=endpoint), region)


def supercover_steps(p: Point, q: Point, _policy: str, region: Box, endpoint: bool) -> Steps:
    """The kept steps ``(i, V(i))`` of ``spec.supercover(p, q)`` in ``region``."""
    return _kept(iter_supercover(p, q, endpoint=endpoint), region)


Family = Callable[[Point, Point, str, Box, bool], Steps]
#: The families by name: a function ``(p, q, policy, region, endpoint) -> kept steps``.
FAMILIES: dict[str, Family] = {"line": line_steps, "walk": walk_steps,
                               "supercover": supercover_steps}


def as_family(family: object) -> Family:
    """The steps function of ``family``; ``ValueError`` naming the accepted values."""
    if isinstance(family, str) and family in FAMILIES:
        return FAMILIES[family]
    raise ValueError(f"family must be one of {', '.join(map(repr, FAMILIES))}, got "
                     f"{type(family).__name__} {family!r}")


def family_policy(family: object, ties: object, corners: object) -> str:
    """The policy the family reads: ``ties`` for the line, ``corners`` for the walk,
    none for the supercover (``""``); both are checked whatever the family."""
    tie_policy, corner_policy = as_policy(ties), as_corners(corners)
    as_family(family)
    return {"line": tie_policy, "walk": corner_policy}.get(str(family), "")


def shape_of(volume: Any, dim: int) -> Point:
    """The volume's shape: ``.shape``, or the lengths of the first nested sequences."""
    if hasattr(volume, "shape"):
        shape = tuple(int(s) for s in volume.shape)
    else:
        lengths, level = [], volume
        while hasattr(level, "__len__") and not isinstance(level, (str, bytes)):
            lengths.append(len(level))
            if not lengths[-1]:
                break
            level = level[0]
        shape = tuple(lengths)
    if len(shape) != dim:
        raise ValueError(f"volume must have D = {dim} axes (one per coordinate of p), got "
                         f"{len(shape)}")
    return shape


def value_at(volume: Any, v: Point) -> Any:
    """``volume[v_0][v_1]...`` as an exact Python number (a NumPy scalar by ``.item()``)."""
    for c in v:
        volume = volume[c]
    return volume.item() if hasattr(volume, "item") else volume


def _steps(volume: Any, p: PointLike, q: PointLike, ties: object, corners: object,
           family: object, endpoint: bool) -> tuple[Steps, Point, Point]:
    steps = as_family(family)
    policy = family_policy(family, ties, corners)
    p_, q_ = as_points(p, q)
    region = as_box(None, shape_of(volume, len(p_)), len(p_))
    assert region is not None
    return steps(p_, q_, policy, region, endpoint), p_, q_


def occupied(value: Any, threshold: Any = None) -> bool:
    """Nonzero, or ``value > threshold`` (exact: Python compares int, float, Fraction)."""
    return bool(value != 0) if threshold is None else bool(value > threshold)


def values_along(volume: Any, p: PointLike, q: PointLike, *, ties: str = "symmetric",
                 family: object = "line", corners: str = "symmetric",
                 endpoint: bool = True) -> list[Any]:
    """The volume's values along the line ``p -> q``, in order, outside voxels skipped.

    >>> values_along([[1, 2], [3, 4]], (0, 0), (1, 1))
    [1, 4]
    """
    steps, _, _ = _steps(volume, p, q, ties, corners, family, endpoint)
    return [value_at(volume, v) for _, v in steps]


def first_hit(volume: Any, p: PointLike, q: PointLike, *, ties: str = "symmetric",
              family: object = "line", corners: str = "symmetric", threshold: Any = None,
              endpoint: bool = True) -> tuple[int, Point | None]:
    """``(i, V(i))`` for the first kept step whose value is occupied; ``(-1, None)`` if none.

    >>> first_hit([[0, 0, 5], [0, 0, 0], [7, 0, 0]], (0, 0), (2, 2))
    (-1, None)
    >>> first_hit([[0, 0, 5], [0, 0, 0], [7, 0, 0]], (0, 2), (2, 0))
    (0, (0, 2))
    >>> first_hit([[0, 0, 5], [0, 0, 0], [7, 0, 0]], (1, 0), (0, 2), family="walk")
    (3, (0, 2))
    """
    steps, _, _ = _steps(volume, p, q, ties, corners, family, endpoint)
    return next(((i, v) for i, v in steps if occupied(value_at(volume, v), threshold)),
                (-1, None))


def visible(volume: Any, p: PointLike, q: PointLike, *, ties: str = "symmetric",
            family: object = "line", corners: str = "symmetric", threshold: Any = None,
            include_ends: bool = False) -> bool:
    """No occupied voxel strictly between the ends (every kept voxel but ``p`` and ``q``;
    all of them with ``include_ends``).

    >>> visible([[0, 0, 0], [0, 9, 0], [0, 0, 0]], (0, 0), (2, 2))
    False
    >>> visible([[0, 9], [0, 0]], (0, 0), (1, 1), family="walk", corners="yxz")
    False
    >>> visible([[0, 9], [0, 0]], (0, 0), (1, 1), family="walk", corners="xyz")
    True
    """
    steps, p_, q_ = _steps(volume, p, q, ties, corners, family, True)
    return not any(occupied(value_at(volume, v), threshold) for _, v in steps
                   if include_ends or v not in (p_, q_))


def exact_sum(values: list[Any]) -> Any:
    """The exact sum (an int, or a Fraction once a float is added); IEEE 754's rule for
    non-finite floats."""
    odd = [x for x in values if isinstance(x, float) and not math.isfinite(x)]
    if odd:
        if any(math.isnan(x) for x in odd) or len(set(odd)) > 1:
            return math.nan
        return odd[0]
    return sum((Fraction(x) if isinstance(x, float) else x for x in values), 0)


def project(volume: Any, p: PointLike, q: PointLike, *, ties: str = "symmetric",
            family: object = "line", corners: str = "symmetric", weight: Any = 1,
            endpoint: bool = True) -> Any:
    """``weight`` times the exact sum of the values along the line (the forward projector).

    >>> project([[1, 2], [3, 4]], (0, 0), (1, 1), weight=3)
    15
    """
    steps, _, _ = _steps(volume, p, q, ties, corners, family, endpoint)
    total = exact_sum([value_at(volume, v) for _, v in steps])
    w = Fraction(weight) if isinstance(weight, float) and math.isfinite(weight) else weight
    return w * total
