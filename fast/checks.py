"""What ``voxline.fast`` accepts beyond the spec's input rules: int64 range, length, batches.

Points and policies are validated by :mod:`voxline.spec.inputs` (same errors as
the spec). On top of that, ``fast`` works in int64 and allocates its output:

- a coordinate outside int64 raises ``OverflowError`` naming ``voxline.spec``
  and ``voxline.reference``, which take integers of any size;
- a call whose output would hold more than :data:`MAX_VALUES` coordinates
  (voxels x D: the bound is on memory, so a line in 10 dimensions may have
  fewer voxels than one in 3) raises ``ValueError`` naming its size, before
  anything is allocated;
- ``lines`` takes ``starts`` / ``ends`` of shape ``(m, D)`` with an integer
  dtype; errors name the argument.

The output dtype is int32 when every coordinate of ``p`` and ``q`` fits int32
(then so does every voxel, which lies between them), int64 otherwise.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from voxline.spec.inputs import (
    ACCEPTED_POINTS,
    Point,
    PointLike,
    as_integer,
    as_points,
    as_policy,
    check_point_type,
    is_array,
    shown,
)

INT32_MIN, INT32_MAX = -(2**31), 2**31 - 1
INT64_MIN, INT64_MAX = -(2**63), 2**63 - 1

#: The most coordinates (voxels x D) one call may return, a line or a whole batch:
#: 3 * 2**27 values, 1.5 GiB of int32 (3 GiB of int64) output; 2**27 voxels in 3D.
#: Longer lines: ``voxline.spec.iter_line``.
MAX_VALUES = 3 * 2**27
#: The most voxels of a 3D call (``MAX_VALUES // 3``); ``MAX_VALUES // D`` in D dimensions.
MAX_VOXELS = MAX_VALUES // 3


def check_int64(point: Point, name: str) -> None:
    """Raise ``OverflowError`` if a coordinate of ``point`` is outside int64."""
    for k, c in enumerate(point):
        if not INT64_MIN <= c <= INT64_MAX:
            raise OverflowError(
                f"{name}[{k}] = {shown(c)} is outside the int64 range voxline.fast works in; "
                "use voxline.spec.line or voxline.reference.line for integers of any size"
            )


def check_length(voxels: int, dim: int, what: str = "the line from p to q") -> None:
    """Raise ``ValueError`` if ``voxels`` voxels of ``dim`` coordinates are more than
    :data:`MAX_VALUES` values (the bound is on the output's size, voxels x D)."""
    if voxels * dim > MAX_VALUES:
        raise ValueError(
            f"{what} has {voxels} voxels of {dim} coordinates = {voxels * dim} values, more "
            f"than voxline.fast.MAX_VALUES = {MAX_VALUES} (the output bound is voxels x D); "
            "walk a line that long lazily with voxline.spec.iter_line"
        )


def line_args(p: PointLike, q: PointLike, ties: object) -> tuple[Point, Point, str, int]:
    """Validate one line's arguments; return ``(p, q, ties, n)``."""
    p_, q_ = as_points(p, q)
    policy = as_policy(ties)
    check_int64(p_, "p")
    check_int64(q_, "q")
    n = max(abs(b - a) for a, b in zip(p_, q_, strict=True))
    check_length(n + 1, len(p_))
    return p_, q_, policy, n


def fits_int32(*points: Point) -> bool:
    """Whether every coordinate of ``points`` fits int32."""
    return all(INT32_MIN <= c <= INT32_MAX for point in points for c in point)


def output_dtype(*points: Point) -> type[np.integer[Any]]:
    """``np.int32`` when every coordinate fits int32, else ``np.int64``."""
    return np.int32 if fits_int32(*points) else np.int64


def _object_points(array: np.ndarray, name: str) -> np.ndarray:
    """An object array of coordinates, each checked like the spec checks one, as int64."""
    values = [
        [as_integer(c, f"{name}[{j}][{k}]") for k, c in enumerate(row)]
        for j, row in enumerate(array)
    ]
    for j, row in enumerate(values):
        check_int64(tuple(row), f"{name}[{j}]")
    return np.array(values, dtype=np.int64).reshape(array.shape)


def _check_rows_type(value: object, name: str) -> None:
    """``starts`` / ``ends`` is an array, or a sequence of points (spec's point rules)."""
    if is_array(value):
        return
    if isinstance(value, (str, bytes, bytearray)) or not isinstance(value, Sequence):
        raise TypeError(f"{name} must be an (m, D) integer array or a sequence of points, "
                        f"each {ACCEPTED_POINTS}; got {type(value).__name__}")
    for j, row in enumerate(value):
        check_point_type(row, f"{name}[{j}]")


def as_point_array(value: object, name: str) -> np.ndarray:
    """``starts`` or ``ends`` as a C-contiguous int64 array of shape ``(m, D)``.

    Accepted: an integer array of shape ``(m, D)``, or a sequence of ``m``
    points each accepted by the spec (no dicts, sets, bytearrays, iterators).
    """
    _check_rows_type(value, name)
    try:
        array = np.asarray(value)
    except ValueError as exc:  # ragged nested sequences
        raise ValueError(f"{name} must have shape (m, D) (m points of D coordinates): "
                         f"{exc}") from None
    if array.ndim != 2:
        raise ValueError(f"{name} must have shape (m, D) (m points of D coordinates), "
                         f"got shape {array.shape}")
    if array.shape[1] == 0:
        raise ValueError(f"{name} must have at least one coordinate per point, got none")
    kind = array.dtype.kind
    if kind == "O":
        return _object_points(array, name)
    if kind not in "iu":
        raise TypeError(f"{name} must be an array of integers, got dtype {array.dtype}")
    if kind == "u" and array.size and int(array.max()) > INT64_MAX:
        j, k = np.unravel_index(int(np.argmax(array)), array.shape)
        check_int64((int(array[j, k]),), f"{name}[{j}]")
    # a private copy, always: every later check and the kernels read the values as copied,
    # whatever another thread does to the caller's array meanwhile
    return np.array(array, dtype=np.int64, order="C", copy=True)


def batch_args(starts: object, ends: object, ties: object) -> tuple[np.ndarray, np.ndarray, str]:
    """Validate a batch; return int64 ``(starts, ends)`` of one shape ``(m, D)`` and ``ties``."""
    starts_ = as_point_array(starts, "starts")
    ends_ = as_point_array(ends, "ends")
    if starts_.shape != ends_.shape:
        raise ValueError(
            f"starts and ends must have the same shape, got {starts_.shape} and {ends_.shape}"
        )
    return starts_, ends_, as_policy(ties)


def arrays_fit_int32(*arrays: np.ndarray) -> bool:
    """Whether every entry of ``arrays`` fits int32."""
    return all(a.size == 0 or (int(a.min()) >= INT32_MIN and int(a.max()) <= INT32_MAX)
               for a in arrays)


def _row_max(d: np.ndarray) -> np.ndarray:
    """``d.max(axis=1)`` for a few columns, column by column (several times faster)."""
    n = d[:, 0].copy()
    for k in range(1, d.shape[1]):
        np.maximum(n, d[:, k], out=n)
    return n


def batch_lengths(starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """``n + 1`` for every line as int64, computed without overflow; total length checked."""
    if arrays_fit_int32(starts, ends):
        n = _row_max(np.abs(ends - starts))
    else:  # differences may overflow int64: exact Python integers
        n = np.array([max(abs(int(b) - int(a)) for a, b in zip(s, t, strict=True))
                      for s, t in zip(starts, ends, strict=True)], dtype=object)
    total = int(n.sum()) + len(n)
    check_length(total, starts.shape[1], f"the batch of {len(n)} lines")
    return (n + 1).astype(np.int64)
