"""Real endpoints for ``voxline.line / lines / indices / walk / supercover / rasterize``.

A call whose endpoints hold a float (Python ``float``, NumPy float16/32/64 scalars or
arrays) or a ``fractions.Fraction`` comes here from the integer functions; integer
calls never do (their path and speed are unchanged). Every coordinate is read as its
exact rational value (a float is ``X * 2**e`` exactly; float32 converts exactly);
NaN and infinities raise ``ValueError`` naming the argument and position. No float
arithmetic is done on the way to the answer.

Paths. A segment in the C domain (:func:`domain`: D = 2 or 3, every coordinate a
multiple of ``2**-F`` for some ``1 <= F <= 61`` with every ``|x| * 2**F < 2**62``)
runs ``fast/_real.c`` in fixed point (the line, the walk and the supercover); any other
segment (D = 1 or D >= 4, tiny magnitudes next to large ones, subnormals, Fractions like
1/3, the extension not built) runs the definition itself (:mod:`voxline.spec.real`,
:mod:`voxline.spec.real_walk`, :mod:`voxline.spec.real_supercover`) in exact
arithmetic: the caller sees one result either way.

Output: int64 voxel arrays (``(count, D)`` from ``line``/``walk``/``supercover``,
``(voxels, offsets)`` from ``lines``). ``box=``/``shape=``/``endpoint=`` keep the
voxels the definitions keep; the kernel clips the line, the walk and the supercover
from their first kept voxel (O(D) plus the kept voxels).
``threads=`` shares a batch's kernel rows over threads, the same result for any count.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from types import ModuleType
from typing import Any

import numpy as np
from voxline.spec import real as spec_real
from voxline.spec import real_supercover, real_walk
from voxline.spec.box import as_box, as_endpoint
from voxline.spec.corners import CORNERS, as_corners
from voxline.spec.inputs import TIES, as_policy, as_real, as_real_point, is_array

from . import batch, checks
from ._env import flag

_KERNEL: ModuleType | None = None
if not flag("VOXLINE_PUREPYTHON"):
    try:
        from . import _real as _KERNEL
    except ImportError:  # no compiler at install: the spec's exact path
        if flag("VOXLINE_REQUIRE_NATIVE"):
            raise

#: The C kernel's domain: shifts 1..MAX_SHIFT, fixed-point coordinates below COORD_LIMIT.
MAX_SHIFT = 61
COORD_LIMIT = 2**62
#: Where the C path applies (``voxline.fast.build_info()["real"]``; docs/real-fast.md).
DOMAIN = ("D = 2 or 3, and a shift 1 <= F <= 61 with every coordinate of the segment a "
          "multiple of 2**-F and every |x| * 2**F < 2**62 (float64 rays with every "
          "|x| in [0.5, 2**9) or 0 qualify, and more); the line and the walk; anything "
          "else runs the exact Python path")

Rational = int | Fraction
_FAMILY_CODE = {"line": 0, "walk": 1, "supercover": 2}


def _holds_real(value: object) -> bool:
    """Whether one point or batch holds a float or a Fraction (see :func:`takes`)."""
    kind = type(value)
    if kind is tuple or kind is list:
        for c in value:  # type: ignore[attr-defined]
            ck = type(c)
            if ck is int:
                continue
            if ck is float or ck is Fraction or isinstance(c, np.floating):
                return True
            if (ck is tuple or ck is list or is_array(c)) and _holds_real(c):
                return True
        return False
    if is_array(value):
        dtype = getattr(value, "dtype", None)
        if getattr(dtype, "kind", "") == "f":
            return True
        if getattr(dtype, "kind", "") == "O":
            return any(type(c) is float or type(c) is Fraction or isinstance(c, np.floating)
                       for c in np.asarray(value).ravel()[:4096])
    return False


def takes(*points: object) -> bool:
    """Whether a point (or a batch) holds a real, non-integer-typed coordinate: the
    calls this module serves. Never raises; integers and bad input answer False."""
    for value in points:
        if _holds_real(value):
            return True
    return False


def _fraction(pair: tuple[int, int]) -> Rational:
    num, den = pair
    return num if den == 1 else Fraction(num, den)


def as_real_batch(values: object, name: str) -> np.ndarray:
    """An ``(m, D)`` batch as float64 (float arrays and integers below 2**53: exact) or as
    an object array of exact rationals (each read by :func:`voxline.spec.inputs.as_real`)."""
    array = np.asarray(values)
    if array.ndim != 2:
        raise ValueError(f"{name} must have shape (m, D), got shape {array.shape}")
    if array.shape[1] < 1:
        raise ValueError(f"{name} must have at least one coordinate per point, got none")
    if array.dtype.kind == "f" and array.dtype.itemsize <= 8 or (
            array.dtype.kind in "iu" and (array.size == 0 or
                                         int(np.abs(array).max()) < 2**53)):
        floats = array.astype(np.float64)
        bad = ~np.isfinite(floats)
        if bad.any():
            j, k = (int(i) for i in np.argwhere(bad)[0])
            as_real(float(floats[j, k]), f"{name}[{j}][{k}]")  # raises the spec's ValueError
        return floats
    out = np.empty(array.shape, dtype=object)
    for j, row in enumerate(array):
        out[j, :] = [_fraction(as_real(c, f"{name}[{j}][{k}]")) for k, c in enumerate(row)]
    return out


def _shift_bits(x: np.ndarray) -> np.ndarray:
    """Per float64 entry, the least ``F`` with ``x * 2**F`` an integer (0 for integers)."""
    mant, exp = np.frexp(x)
    ints = np.ldexp(mant, 53).astype(np.int64)  # exact, |ints| < 2**53
    low = ints & -ints  # the lowest set bit, a power of two (0 for x == 0)
    tz = np.frexp(low.astype(np.float64))[1] - 1
    return np.where(x == 0, 0, np.maximum(53 - exp - tz, 0)).astype(np.int64)


def domain(starts: np.ndarray, ends: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                          np.ndarray]:
    """``(P, Q, F, inside)``: the batch of float64 segments in fixed point, and which rows
    the C kernel takes (rows outside hold zeros and ``F = 0``)."""
    both = np.concatenate([starts, ends], axis=1)
    shifts = np.maximum(_shift_bits(both).max(axis=1, initial=0), 1) if both.size else (
        np.ones(len(both), dtype=np.int64))
    inside = shifts <= MAX_SHIFT
    scaled = np.ldexp(both, np.where(inside, shifts, 0)[:, None])  # exact: powers of two
    inside &= (np.abs(scaled) < COORD_LIMIT).all(axis=1)
    fixed = np.where(inside[:, None], scaled, 0).astype(np.int64)
    dim = starts.shape[1]
    return (np.ascontiguousarray(fixed[:, :dim]), np.ascontiguousarray(fixed[:, dim:]),
            np.where(inside, shifts, 0).astype(np.int64), inside)


def _exact_block(family: str, p: Sequence[Rational], q: Sequence[Rational],
                 policy: str, endpoint: bool = True, region: Any = None) -> np.ndarray:
    """One segment's kept voxels as a ``(D, count)`` int64 block, by the definition itself."""
    if family == "line":
        voxels = spec_real.line(p, q, ties=policy, box=region, endpoint=endpoint)
    elif family == "walk":
        voxels = real_walk.walk(p, q, corners=policy, box=region, endpoint=endpoint)
    else:
        voxels = real_supercover.supercover(p, q, box=region, endpoint=endpoint)
    block = np.empty((len(p), len(voxels)), dtype=np.int64)
    try:
        for i, v in enumerate(voxels):
            block[:, i] = v
    except OverflowError:
        raise OverflowError(_beyond_int64(family, p, q)) from None
    return block


_DEFINITION = {"line": "voxline.spec.real.line", "walk": "voxline.spec.real_walk.walk",
               "supercover": "voxline.spec.real_supercover.supercover"}


def _beyond_int64(family: str, p: Sequence[Rational], q: Sequence[Rational]) -> str:
    """The error for a segment whose voxels do not fit int64: the endpoint coordinate of
    largest magnitude named, and the definition that takes any size."""
    name, k, value = max(((name, k, c) for name, point in (("p", p), ("q", q))
                          for k, c in enumerate(point)), key=lambda t: abs(t[2]))
    try:  # the float the user passed, when the value is one
        shown = float(value) if Fraction(float(value)) == value else value
    except OverflowError:
        shown = value
    return (f"{name}[{k}] = {shown!r}: the voxels of this segment lie outside the int64 range "
            f"voxline.fast works in; use {_DEFINITION[family]} for coordinates of any size")


def _policy_code(family: str, policy: str, endpoint: bool) -> int:
    """The kernel's ``policy``: the ties, the corners, or the supercover's ``endpoint``."""
    if family == "supercover":
        return 0 if endpoint else 1
    return TIES.index(policy) if family == "line" else CORNERS.index(policy)


def _box_args(region: Any, dim: int) -> tuple[Any, Any]:
    """The kernel's ``lo``, ``hi``: int64 arrays (a face beyond int64 moved to its end, which
    keeps the same voxels: every kernel voxel lies inside int64), or ``None, None``."""
    if region is None:
        return None, None
    lo, hi = (np.array([min(max(c, -2**63), 2**63 - 1) for c in face], dtype=np.int64)
              for face in region)
    return lo, hi


def _lengths(family: str, starts: np.ndarray, ends: np.ndarray, policy: str,
             endpoint: bool, fixed: tuple[np.ndarray, ...] | None, threads: int,
             region: Any = None
             ) -> tuple[np.ndarray, dict[int, np.ndarray], tuple[Any, ...] | None]:
    """Every row's kept voxel count: ``(lengths, exact, kernel)``; ``exact`` holds the
    blocks of the rows outside the kernel (computed by the definition), ``kernel`` the
    arguments of ``_KERNEL.fill`` around ``offsets, out`` (None when no row runs in C)."""
    m, dim = starts.shape
    lengths = np.full(m, -1, dtype=np.int64)
    kernel = None
    if (_KERNEL is not None and family in _FAMILY_CODE and dim in (2, 3)
            and (fixed is not None or starts.dtype == np.float64)):
        P, Q, F = fixed if fixed is not None else domain(starts, ends)[:3]
        kernel = ((_FAMILY_CODE[family], P, Q, F, m, dim, _policy_code(family, policy, endpoint)),
                  (threads, *_box_args(region, dim), endpoint))
        _KERNEL.lengths(*kernel[0], lengths, *kernel[1])  # type: ignore[union-attr]
    exact: dict[int, np.ndarray] = {}
    for j in np.flatnonzero(lengths < 0).tolist():
        exact[j] = _exact_block(family, starts[j].tolist(), ends[j].tolist(), policy, endpoint,
                                region)
        lengths[j] = exact[j].shape[1]
    return lengths, exact, kernel


def _full_batch(family: str, starts: np.ndarray, ends: np.ndarray, policy: str,
                endpoint: bool = True, fixed: tuple[np.ndarray, ...] | None = None,
                threads: int = 1, region: Any = None) -> tuple[np.ndarray, np.ndarray]:
    """The batch's kept voxels: ``(block (D, total) int64, offsets)``; C rows, then the rest.

    ``starts``, ``ends``: float64, or object arrays of exact rationals (then ``fixed``,
    their ``(P, Q, F)`` from :func:`fixed_rows`, says which rows the kernel takes).
    ``threads``: how many threads the kernel's rows may share (the same result for any).
    ``region`` (a box ``(lo, hi)`` or None) and ``endpoint``: the definitions' clipping,
    done in the kernel from each row's first kept voxel."""
    m, dim = starts.shape
    lengths, exact, kernel = _lengths(family, starts, ends, policy, endpoint, fixed, threads,
                                      region)
    offsets = batch.offsets_of(lengths)
    total = int(offsets[-1])
    checks.check_length(total, dim, f"the batch of {m} segments" if m != 1 else
                        f"the {family} from p to q")
    block = np.empty((dim, total), dtype=np.int64)
    if kernel is not None:
        _KERNEL.fill(*kernel[0], offsets, block, *kernel[1])  # type: ignore[union-attr]
    for j, b in exact.items():
        block[:, offsets[j]:offsets[j + 1]] = b
    return block, offsets


def _batch_pair(starts: object, ends: object) -> tuple[np.ndarray, np.ndarray]:
    """Two ``(m, D)`` real batches of one shape, both float64 or both exact objects."""
    starts_, ends_ = as_real_batch(starts, "starts"), as_real_batch(ends, "ends")
    if starts_.shape != ends_.shape:
        raise ValueError(f"starts and ends must have the same shape, got {starts_.shape} "
                         f"and {ends_.shape}")
    if object in (starts_.dtype, ends_.dtype):
        starts_, ends_ = starts_.astype(object), ends_.astype(object)
    return starts_, ends_


def line_lengths(starts: object, ends: object, *, ties: object = "symmetric") -> np.ndarray:
    """``line_lengths`` for real endpoints: the voxel count (int64) of every line of
    ``lines(starts, ends, ties=ties)``, from the kernel's counts (no voxel is made) and,
    outside its domain, the definition's lines."""
    starts_, ends_ = _batch_pair(starts, ends)
    return _lengths("line", starts_, ends_, as_policy(ties), True, None, 1)[0]


def _policy(family: str, ties: object, corners: object) -> str:
    if family == "line":
        return as_policy(ties)
    as_policy(ties)
    return as_corners(corners) if family == "walk" else "symmetric"


def _as_family(family: object) -> str:
    if isinstance(family, str) and family in ("line", "walk", "supercover"):
        return family
    raise ValueError(f"family must be one of 'line', 'walk', 'supercover', got "
                     f"{type(family).__name__} {family!r}")


def segment(family: str, p: object, q: object, *, ties: object = "symmetric",
            corners: object = "symmetric", box: object = None, shape: object = None,
            endpoint: object = True) -> np.ndarray:
    """One real segment's kept voxels as a ``(D, count)`` int64 block."""
    kind = _as_family(family)
    p_ = tuple(_fraction(c) for c in as_real_point(p, "p"))
    q_ = tuple(_fraction(c) for c in as_real_point(q, "q"))
    if len(p_) != len(q_):
        raise ValueError(f"p and q must have the same dimension, got {len(p_)} and {len(q_)}")
    policy = _policy(kind, ties, corners)
    region = as_box(box, shape, len(p_))
    keep_end = as_endpoint(endpoint)
    starts, ends = np.empty((1, len(p_)), dtype=object), np.empty((1, len(p_)), dtype=object)
    starts[0, :], ends[0, :] = p_, q_
    return _full_batch(kind, starts, ends, policy, keep_end, fixed_rows(p_, q_),
                       region=region)[0]


def fixed_rows(p: tuple[Rational, ...], q: tuple[Rational, ...]) -> tuple[np.ndarray, ...]:
    """``(P, Q, F)`` of one exact segment for the kernel: ``F = 0`` (no kernel) unless every
    coordinate is dyadic and the segment is in the :data:`DOMAIN`."""
    dens = [Fraction(c).denominator for c in (*p, *q)]
    shift = max(1, *(d.bit_length() - 1 for d in dens))
    scaled = [int(c * 2**shift) for c in (*p, *q)]
    inside = (shift <= MAX_SHIFT and all(d & (d - 1) == 0 for d in dens)
              and all(abs(x) < COORD_LIMIT for x in scaled))
    if not inside:
        scaled, shift = [0] * len(scaled), 0
    dim = len(p)
    return (np.array([scaled[:dim]], dtype=np.int64), np.array([scaled[dim:]], dtype=np.int64),
            np.array([shift], dtype=np.int64))


def lines(starts: object, ends: object, *, ties: object = "symmetric", out: object = None,
          box: object = None, shape: object = None, endpoint: object = True,
          family: object = "line", corners: object = "symmetric", threads: int = 1
          ) -> tuple[np.ndarray, np.ndarray]:
    """``lines`` for real endpoints: ``(voxels (total, D) int64, offsets)``; the kernel's
    rows shared by up to ``threads`` threads (checked by the caller), the same result."""
    kind = _as_family(family)
    starts_, ends_ = _batch_pair(starts, ends)
    policy = _policy(kind, ties, corners)
    region = as_box(box, shape, starts_.shape[1])
    keep_end = as_endpoint(endpoint)
    block, offsets = _full_batch(kind, starts_, ends_, policy, keep_end, threads=threads,
                                 region=region)
    if out is not None:
        target = batch.batch_out(out, block.shape[0], block.shape[1], True)
        batch.write_into(block, target)
        block = target
    return block.T, offsets


def line(p: object, q: object, *, ties: object = "symmetric", out: object = None,
         box: object = None, shape: object = None, endpoint: object = True) -> np.ndarray:
    """``voxline.line`` for real endpoints: ``spec.real.line`` as a ``(count, D)`` int64
    array (``out``: an int64 array of that shape to write into)."""
    block = segment("line", p, q, ties=ties, box=box, shape=shape, endpoint=endpoint)
    return _into(block, out, True)


def indices(p: object, q: object, *, ties: object = "symmetric", out: object = None,
            box: object = None, shape: object = None, endpoint: object = True,
            family: object = "line", corners: object = "symmetric") -> tuple[np.ndarray, ...]:
    """``voxline.indices`` for real endpoints: the ``D`` coordinate arrays of the family."""
    block = segment(_as_family(family), p, q, ties=ties, corners=corners, box=box,
                    shape=shape, endpoint=endpoint)
    return tuple(_into(block, out, False))


def _into(block: np.ndarray, out: object, transposed: bool) -> np.ndarray:
    """``block`` (``(D, count)``) as the result: its transpose, or written into ``out``."""
    if out is None:
        return block.T if transposed else block
    target = batch.line_out(out, block.shape[0], block.shape[1], True, transposed)
    batch.write_into(block, target.T if transposed else target)
    return target


def walk(p: object, q: object, *, corners: object = "symmetric", box: object = None,
         shape: object = None, endpoint: object = True) -> np.ndarray:
    """``voxline.walk`` for real endpoints: ``spec.real_walk.walk`` as ``(N + 1, D)`` int64."""
    return segment("walk", p, q, corners=corners, box=box, shape=shape, endpoint=endpoint).T


def supercover(p: object, q: object, *, box: object = None, shape: object = None,
               endpoint: object = True) -> np.ndarray:
    """``voxline.supercover`` for real endpoints: ``spec.real_supercover.supercover`` as
    ``(count, D)`` int64."""
    return segment("supercover", p, q, box=box, shape=shape, endpoint=endpoint).T
