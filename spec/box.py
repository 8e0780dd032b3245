"""The region a clipped line is kept in: ``box=(lo, hi)`` or ``shape``, validated.

Part of the specification, like :mod:`voxline.spec.inputs`: every layer that
clips (``spec``, ``fast``, ``rasterize``) validates its region here, so they
accept the same regions and reject the rest with the same messages.

- ``shape=(s_0, ..., s_{D-1})``: keep the voxels with ``0 <= v_k < s_k``, the
  NumPy convention for indexing an array of that shape (each ``s_k >= 0``);
- ``box=(lo, hi)``: keep ``lo_k <= v_k < hi_k`` (half-open, like a slice;
  ``lo_k <= hi_k``, an empty box is allowed).

Giving both is an error; giving neither means no clipping (``None``).
"""

from __future__ import annotations

from collections.abc import Iterator

from .inputs import Point, as_integer

#: A validated region: the half-open box ``lo_k <= v_k < hi_k``.
Box = tuple[Point, Point]


def _coordinates(value: object, name: str, dim: int) -> Point:
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise TypeError(f"{name} must be a sequence of {dim} integers, "
                        f"got {type(value).__name__}")
    if getattr(value, "ndim", 1) != 1 or len(value) != dim:
        raise ValueError(f"{name} must have {dim} integers (one per coordinate of p), "
                         f"got {len(value) if getattr(value, 'ndim', 1) == 1 else value!r}")
    return tuple(as_integer(c, f"{name}[{k}]") for k, c in enumerate(value))


def as_box(box: object, shape: object, dim: int) -> Box | None:
    """``(lo, hi)`` for ``box`` or ``shape`` in dimension ``dim``; ``None`` for neither.

    Raises ``ValueError`` for both, a wrong length, a negative ``shape``
    entry or ``hi_k < lo_k``; ``TypeError`` for a coordinate that is not an integer.
    """
    if box is not None and shape is not None:
        raise ValueError("give box or shape, not both")
    if (type(shape) is tuple and len(shape) == dim
            and all(type(s) is int and s >= 0 for s in shape)):
        return (0,) * dim, shape  # the common call, already valid
    if shape is not None:
        hi = _coordinates(shape, "shape", dim)
        for k, s in enumerate(hi):
            if s < 0:
                raise ValueError(f"shape[{k}] must be >= 0, got {s}")
        return (0,) * dim, hi
    if box is None:
        return None
    if isinstance(box, (str, bytes)) or not hasattr(box, "__len__") or len(box) != 2:
        raise TypeError("box must be a pair (lo, hi) of points (lo_k <= v_k < hi_k)")
    lo = _coordinates(box[0], "box lo", dim)
    hi = _coordinates(box[1], "box hi", dim)
    for k, (a, b) in enumerate(zip(lo, hi, strict=True)):
        if b < a:
            raise ValueError(f"box hi[{k}] must be >= lo[{k}], got lo {a} and hi {b}")
    return lo, hi


def inside(v: Point, region: Box) -> bool:
    """Whether voxel ``v`` lies in the half-open box ``region``."""
    lo, hi = region
    return all(a <= c < b for a, c, b in zip(lo, v, hi, strict=True))


def kept(voxels: Iterator[Point], region: Box | None) -> Iterator[Point]:
    """The voxels of ``voxels`` that lie in ``region``, in their order (all for ``None``).

    The clipping of every spec traversal (``box``/``shape``): a filter over the
    full traversal, never a re-drawing between clipped endpoints.
    """
    return voxels if region is None else (v for v in voxels if inside(v, region))


def all_but_last(voxels: Iterator[Point]) -> Iterator[Point]:
    """Every voxel of ``voxels`` but the last, lazily: ``endpoint=False`` of a traversal
    whose length is not known before it ends."""
    previous = None
    for v in voxels:
        if previous is not None:
            yield previous
        previous = v


def as_endpoint(endpoint: object) -> bool:
    """``endpoint`` if it is a ``bool`` (NumPy's included); ``TypeError`` otherwise."""
    if isinstance(endpoint, bool) or type(endpoint).__name__ in ("bool_", "bool"):
        return bool(endpoint)
    raise TypeError(f"endpoint must be True or False, got {type(endpoint).__name__} "
                    f"{endpoint!r}")
