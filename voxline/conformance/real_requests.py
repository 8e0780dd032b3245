"""The requests ``voxline check --endpoints float64`` sends, mode by mode.

Every request is a pair of tuples of Python ``float`` (never NaN, an infinity
or ``-0.0``), deterministic (seeded generators), small lines (at most
``max_length`` steps along any axis):

- ``vectors``: the float vectors (``spec/vectors/real_test.json``, from
  :mod:`.real_vectors`) of the dimension: near-ties moved by ulps, endpoints on
  faces, edges and vertices, float traps, large and tiny magnitudes, subnormals;
- ``bands``: for every magnitude group of the largest ``|coordinate|``
  (:data:`GROUPS`: subnormals up to 2**1024) and every shape class, requests
  built at a magnitude drawn in that group, half of them on a coarse dyadic
  grid where ties and faces are common;
- ``ties``: random dyadic grids (steps 1/2 to 1/64) where ties and faces are
  common, each also moved by one and two ulps (near-ties, where float
  arithmetic rounds to the other side), then the integer checker's tie shapes
  up to n = 16 as integer-valued floats;
- ``fuzz``: decimal tenths (floats that are not the decimal: the float-trap
  kind), uniform floats, and coordinates of random exponents;
- ``exhaustive``: every segment of the integer cube ``[-R, R]^D`` as floats
  (integer-valued: the answers must be the integer lines), then every segment
  of the half-integer grid ``{-1/2, 0, 1/2, 1}^D`` (every face and vertex case).
"""

from __future__ import annotations

import itertools
import math
import random
from collections.abc import Iterator
from fractions import Fraction

from voxline.conformance import coverage

Point = tuple[float, ...]
Segment = tuple[Point, Point]
SEED = 20261218
#: the magnitude groups of the largest |coordinate|: (label, low exponent, high
#: exponent), ``2**low <= m < 2**high``; "0" is the origin alone
GROUPS: tuple[tuple[str, int, int], ...] = (
    ("0", 0, 0),
    ("subnormal", -1074, -1022),
    ("2**-1022..2**-64", -1022, -64),
    ("2**-64..2**-8", -64, -8),
    ("2**-8..1", -8, 0),
    *((f"2**{k}..2**{k + 8}" if k else "1..2**8", k, k + 8) for k in range(0, 64, 8)),
    ("2**64..2**128", 64, 128),
    ("2**128..2**1024", 128, 1024),
)
#: band requests per (group, shape class)
PER_CELL = 6
#: dyadic-grid requests per grid step in the tie mode
PER_GRID = 150
#: the half-widths of the integer cube by dimension
INTEGER_CUBE = {2: 2, 3: 1}
HALF_GRID = (-0.5, 0.0, 0.5, 1.0)


def group_of(p: Point, q: Point) -> str:
    """The magnitude group of a request (by its largest ``|coordinate|``)."""
    m = max(abs(c) for c in (*p, *q))
    if m == 0:
        return "0"
    exponent = math.frexp(m)[1]  # 2**(exponent - 1) <= m < 2**exponent
    return next(label for label, _low, high in GROUPS[1:] if exponent <= high)


def shape_class(p: Point, q: Point) -> str:
    """The integer checker's shape class (:func:`.coverage.shape_class`) of a request."""
    return coverage.shape_class(p, q)  # type: ignore[arg-type]


def steps(p: Point, q: Point) -> Fraction:
    """``max_k |q_k - p_k|``, exactly."""
    return max(abs(Fraction(b) - Fraction(a)) for a, b in zip(p, q, strict=True))


def _clean(point: Point) -> Point:
    return tuple(float(c) + 0.0 for c in point)


# -- vectors ---------------------------------------------------------------------
def vectors(dim: int) -> Iterator[Segment]:
    """The float vectors of dimension ``dim``."""
    from voxline.conformance import real_vectors

    for p, q, _comment in real_vectors.segments():
        if len(p) == dim:
            yield _clean(p), _clean(q)


# -- bands -----------------------------------------------------------------------
def _magnitude(rng: random.Random, low: int, high: int) -> float:
    if low == -1074:  # subnormal: any nonzero 52-bit fraction of 2**-1022
        return math.ldexp(rng.randint(1, 2**52 - 1), -1074)
    e = rng.randint(low, high - 1)
    return math.ldexp(rng.randint(2**52, 2**53 - 1), e - 52)


def _small(rng: random.Random, scale: float, grid: int | None) -> float:
    """A coordinate of magnitude at most ``scale`` (on the grid ``2**-grid``, or any)."""
    x = rng.uniform(-scale, scale)
    if grid is not None and scale >= 1:
        x = round(x * 2**grid) / 2**grid
    if rng.random() < 0.1:
        x = math.ldexp(rng.randint(1, 2**52 - 1), -1074) * rng.choice((1, -1))  # subnormal
    return x


def _moving_axes(cls: str, dim: int) -> list[int]:
    if cls in ("2D", "solid"):
        return list(range(dim))
    still = {"planar xy": 2, "planar xz": 1, "planar yz": 0}[cls]
    return [k for k in range(dim) if k != still]


def _band_request(rng: random.Random, cls: str, dim: int, low: int, high: int,
                  max_length: int, grid: int | None) -> Segment | None:
    moving = _moving_axes(cls, dim)
    still = [k for k in range(dim) if k not in moving]
    m = _magnitude(rng, low, high)
    if not still and math.ulp(m) > max_length:  # every axis moves: the smallest of the group
        m = _magnitude(rng, low, low + 1)
    length = min(max_length, 2 ** rng.randint(0, 6))
    big = rng.randrange(dim)
    if big in moving and math.ulp(m) > length:  # it cannot move that little
        if still:
            big = still[0]
        elif math.ulp(m) <= max_length:
            length = int(math.ulp(m))
        else:
            return None
    scale = min(m, 64.0)
    p, q = [0.0] * dim, [0.0] * dim
    for k in range(dim):
        if k == big:
            p[k] = m * rng.choice((1, -1))
        else:
            p[k] = _small(rng, scale, grid)
            if rng.random() < 0.2 and scale >= 1:
                p[k] = math.floor(p[k]) + 0.5  # on a face
        if k not in moving:
            q[k] = p[k]
            continue
        if k == big and math.ulp(m) > 1:
            d = math.ulp(m) * rng.randint(1, max(1, int(length // math.ulp(m))))
        elif scale < 1:
            d = rng.uniform(0, scale) or scale
        else:
            d = rng.uniform(0, length)
            d = round(d * 2**grid) / 2**grid if grid is not None else d
            d = d or 2.0**-(grid or 0)
        q[k] = p[k] + d * rng.choice((1, -1))
    pp, qq = _clean(tuple(p)), _clean(tuple(q))
    if steps(pp, qq) > max_length:
        return None
    return pp, qq


def buildable(group: str, cls: str, dim: int, max_length: int) -> bool:
    """Whether a request of that group and class exists with lines of at most
    ``max_length`` steps: with every axis moving, the largest coordinate moves by at
    least its ulp, and from 2**(53 + log2(max_length)) on that is too far."""
    low = next(lo for label, lo, _hi in GROUPS if label == group)
    return group == "0" or bool([k for k in range(dim) if k not in _moving_axes(cls, dim)]) or (
        math.ulp(math.ldexp(1.0, low)) <= max_length)


def bands(dim: int, max_length: int) -> Iterator[Segment]:
    """For every magnitude group and shape class, :data:`PER_CELL` requests."""
    rng = random.Random(SEED + dim)
    for _label, low, high in GROUPS[1:]:
        for cls in coverage.CLASSES[dim]:
            for i in range(PER_CELL):
                grid = rng.randint(0, 3) if i % 2 == 0 else None
                made = _band_request(rng, cls, dim, low, high, max_length, grid)
                if made is not None:
                    yield made
    yield (0.0,) * dim, (0.0,) * dim


# -- ties ------------------------------------------------------------------------
def _ulps(x: float, n: int) -> float:
    for _ in range(abs(n)):
        x = math.nextafter(x, math.inf if n > 0 else -math.inf)
    return x + 0.0


def dyadic(dim: int, step_bits: int, count: int, rng: random.Random,
           max_length: int) -> Iterator[Segment]:
    """``count`` segments on the grid ``2**-step_bits``, |coordinate| <= 8, length <= 16."""
    scale = 2**step_bits
    length = min(16, max_length)
    for _ in range(count):
        cls = rng.choice(coverage.CLASSES[dim])
        moving = _moving_axes(cls, dim)
        p = tuple(rng.randint(-8 * scale, 8 * scale) / scale for _ in range(dim))
        q = tuple(c + (rng.randint(-length * scale, length * scale) / scale if k in moving else 0)
                  for k, c in enumerate(p))
        yield _clean(p), _clean(q)


def near(segment: Segment, rng: random.Random) -> Segment:
    """The segment with one coordinate moved by one or two ulps, either way."""
    p, q = list(segment[0]), list(segment[1])
    which = p if rng.random() < 0.5 else q
    k = rng.randrange(len(p))
    which[k] = _ulps(which[k], rng.choice((-2, -1, 1, 2)))
    return tuple(p), tuple(q)


def ties(dim: int, max_length: int) -> Iterator[Segment]:
    """Dyadic grids, each request also as a near-tie, then integer tie shapes as floats."""
    from voxline.conformance import ties as integer_ties

    rng = random.Random(SEED + 10 + dim)
    for bits in range(1, 7):
        for s in dyadic(dim, bits, PER_GRID, rng, max_length):
            yield s
            yield near(s, rng)
    for p, q in integer_ties.requests(dim, integer_ties.OWN_SIZES):
        if max(abs(b - a) for a, b in zip(p, q, strict=True)) <= max_length:
            yield _clean(p), _clean(q)


# -- fuzz ------------------------------------------------------------------------
def _any_float(rng: random.Random, top: int) -> float:
    return math.ldexp(rng.random(), rng.randint(-60, top)) * rng.choice((1, -1))


def fuzz(dim: int, max_length: int, examples: int) -> Iterator[Segment]:
    """``examples`` requests of each kind: tenths, uniform floats, random exponents."""
    rng = random.Random(SEED + 20 + dim)
    length = min(64, max_length)
    for _ in range(examples):
        p = tuple(round(rng.uniform(-20, 20), 1) for _ in range(dim))
        q = tuple(round(c + rng.uniform(-length / 4, length / 4), 1) for c in p)
        yield _clean(p), _clean(q)
        p = tuple(rng.uniform(-100, 100) for _ in range(dim))
        q = tuple(c + rng.uniform(-length, length) for c in p)
        yield _clean(p), _clean(q)
        p = tuple(_any_float(rng, 20) for _ in range(dim))
        q = tuple(c + _any_float(rng, 5) for c in p)
        if steps(_clean(p), _clean(q)) <= max_length:
            yield _clean(p), _clean(q)


# -- exhaustive ------------------------------------------------------------------
def exhaustive(dim: int, radius: int | None) -> Iterator[Segment]:
    """The integer cube as floats, then the half-integer grid."""
    r = INTEGER_CUBE.get(dim, 1) if radius is None else radius
    side = [float(c) for c in range(-r, r + 1)]
    for p in itertools.product(side, repeat=dim):
        for q in itertools.product(side, repeat=dim):
            yield _clean(p), _clean(q)
    for p in itertools.product(HALF_GRID, repeat=dim):
        for q in itertools.product(HALF_GRID, repeat=dim):
            yield p, q


def integer_valued(p: Point, q: Point) -> bool:
    """Every coordinate is an integer (the request is an integer request as floats)."""
    return all(c == math.floor(c) for c in (*p, *q))
