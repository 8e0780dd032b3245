"""Test vectors for float endpoints (issue 20): ``spec/vectors/real_test.json``.

Every endpoint coordinate is a float64. A test gives it three ways: ``p`` the
exact decimal value of the float (``0.1`` is
``0.1000000000000000055511151231257827021181583404541015625``), ``pHex`` its
``float.hex()`` form, ``pRepr`` the shortest decimal that round-trips
(``repr``); the same for ``q``. The voxels are the spec's: ``spec.real.line``
(one group per tie policy), ``spec.real_walk.walk`` (symmetric corners) and
``spec.real_supercover.supercover``, in exact arithmetic.

Where the segments come from (all fixed; the search is deterministic):

- hand-picked: endpoints on faces, edges and vertices, a segment lying in a face
  plane, an axis as steep as the driving one with ties at every plane, the
  ``even`` counterexample, an end voxel sharing its plane;
- near ties: a tie crossing, and the same segment with one endpoint coordinate
  moved by one and two ulps either way;
- float traps, found by :func:`float_traps`: decimal endpoints (tenths) where
  the float64 crossing ``p_k + (m - p_a) * (d_k / d_a)`` rounds to another
  voxel than the exact value -- the usual float line code is wrong there;
- large magnitudes (near 2**31, 2**52, 2**62 and 1e300) and tiny ones
  (subnormals, 2**-1074), which the exact reading handles like any other.
"""

from __future__ import annotations

import math
from decimal import Decimal
from fractions import Fraction
from itertools import product
from typing import Any

from voxline.spec import real, real_supercover, real_walk
from voxline.spec.inputs import TIES

FILE = "real_test.json"
SCHEMA = "real_test_schema.json"
FORMAT_VERSION = "1.0"

Segment = tuple[tuple[float, ...], tuple[float, ...], str]

NOTES = {
    "OnFace": "an endpoint has a coordinate half way between two integers",
    "OnEdge": "an endpoint has two such coordinates",
    "OnVertex": "an endpoint has three such coordinates",
    "StillOnFace": "an axis with d_k = 0 lies on a face plane for the whole segment",
    "TieCrossing": "a plane of the driving axis is crossed at a point half way on a minor axis",
    "NearTie": "a tie segment with one endpoint coordinate moved by one or two ulps",
    "SteepTies": "a minor axis as steep as the driving one, with ties at every plane",
    "FloatTrap": "float64 arithmetic (p_k + (m - p_a) * (d_k / d_a), then floor(x + 1/2)) "
    "puts a voxel elsewhere than the exact value",
    "Large": "a coordinate of magnitude 2**31 or more",
    "Subnormal": "a coordinate is a subnormal float64 (or the smallest normal)",
    "Decimal": "a coordinate written in decimal tenths, not exactly representable",
}


def _ulps(x: float, n: int) -> float:
    for _ in range(abs(n)):
        x = math.nextafter(x, math.inf if n > 0 else -math.inf)
    return x


HAND: tuple[Segment, ...] = (
    ((0.5, 0.25), (3.75, 2.0), "p on a face: the end voxel shares the plane x = 1"),
    ((0.5, 0.5), (-1.5, 2.5), "both ends on edges, the segment leaving and arriving"),
    ((0.5, 0.0), (0.5, 3.0), "lies in the face plane x = 1/2"),
    ((0.25, 0.5), (-0.25, 0.5), "still axis on a face through the middle"),
    ((0.0, 0.5), (3.0, 3.5), "steep minor axis with a tie at every plane"),
    ((0.0, 0.5), (5.0, 5.5), "the even policy jumps two voxels here"),
    ((0.7, 0.4), (5.7, 5.4), "the end voxel is on the first crossed plane"),
    ((2.5, 1.0), (0.0, 0.0), "p on a face moving down"),
    ((0.5, 0.5, 0.5), (3.5, -1.5, 2.5), "both ends on vertices"),
    ((0.5, 0.0, 0.0), (-0.5, -1.0, 1.0), "all three axes equally steep, one plane"),
    ((0.0, 0.0, 0.0), (4.0, 1.0, 3.0), "integer endpoints: spec.line's voxels"),
    ((-0.0, 0.0), (2.0, 1.0), "minus zero is zero"),
)


def _near_ties() -> list[Segment]:
    found: list[Segment] = []
    for p, q, what in (((0.0, 0.0), (4.0, 1.0), "x = 2 crosses at y = 1/2"),
                       ((0.25, 0.0, 1.0), (6.25, 3.0, -2.0), "ties on y and z at x = 2.25")):
        found.append((p, q, f"tie: {what}"))
        for n in (-2, -1, 1, 2):
            moved = (*q[:-2], _ulps(q[-2], n), q[-1])
            found.append((p, moved, f"tie moved {n:+d} ulp on q's second-to-last axis"))
    return found


def _float_voxel(p: tuple[float, ...], q: tuple[float, ...], a: int, m: int) -> tuple[int, ...]:
    """The voxel at the plane ``x_a = m`` as float64 line code computes it."""
    return tuple(m if k == a else math.floor(p[k] + (m - p[a]) * ((q[k] - p[k]) / (q[a] - p[a]))
                                             + 0.5) for k in range(len(p)))


def _exact_voxel(p: tuple[float, ...], q: tuple[float, ...], a: int, m: int) -> tuple[int, ...]:
    """The nearest voxel to the exact crossing, halves up (the float code's own rule)."""
    fp, fq = [Fraction(c) for c in p], [Fraction(c) for c in q]
    t = (m - fp[a]) / (fq[a] - fp[a])
    return tuple(m if k == a else math.floor(fp[k] + t * (fq[k] - fp[k]) + Fraction(1, 2))
                 for k in range(len(p)))


def float_traps(limit: int = 6) -> list[Segment]:
    """The first ``limit`` 2-D segments with tenths coordinates where float64 misplaces a voxel.

    Order: ``q_x`` from 1 to 9 (tenths of 10), then ``p_y``, ``q_y``, ``p_x``
    over tenths in ``[0, 3]``; every plane of the driving axis x is compared.
    """
    found: list[Segment] = []
    tenths = [n / 10 for n in range(31)]
    for qx10, py, qy, px in product(range(10, 100), tenths, tenths, tenths[:10]):
        p, q = (px, py), (qx10 / 10, qy)
        if abs(q[1] - p[1]) > abs(q[0] - p[0]):
            continue
        for m in range(math.floor(p[0]) + 1, math.ceil(q[0])):
            if _float_voxel(p, q, 0, m) != _exact_voxel(p, q, 0, m):
                found.append((p, q, f"float64 misplaces the voxel on the plane x = {m}"))
                break
        if len(found) == limit:
            return found
    return found


LARGE: tuple[Segment, ...] = (
    ((2.0**31 + 0.5, 0.25), (2.0**31 + 6.0, 2.75), "near 2**31, p on a face"),
    ((2.0**52 + 1.0, -3.0), (2.0**52 + 9.0, 0.5), "near 2**52 (ulp 1)"),
    ((-(2.0**62), 0.5), (-(2.0**62), 4.5), "2**62 on a still axis"),
    ((1e300, 0.5, -1e300), (1e300, 3.0, -1e300), "1e300: two still axes"),
)

TINY: tuple[Segment, ...] = (
    ((5e-324, 0.5), (3.0, -5e-324), "subnormal offsets, p on a face"),
    ((0.5 - 2.0**-53, 0.0), (2.5, 2.2250738585072014e-308), "just below a face; smallest normal"),
    ((-5e-324, -5e-324), (4.0, 2.0), "subnormal below the voxel centre"),
    ((0.0, 0.5 + 2.0**-52), (3.0, 2.0), "one ulp above a face"),
)


def segments() -> list[Segment]:
    """Every segment of the file, in order."""
    return [*HAND, *_near_ties(), *float_traps(), *LARGE, *TINY]


def _is_half(x: float) -> bool:
    f = Fraction(x)
    return (2 * f).denominator == 1 and (2 * f).numerator % 2 != 0


def flags(p: tuple[float, ...], q: tuple[float, ...], comment: str) -> list[str]:
    """The flags of a segment, read from its coordinates (and, for two, its origin)."""
    out = []
    halves = max(sum(map(_is_half, p)), sum(map(_is_half, q)))
    out += [name for count, name in ((1, "OnFace"), (2, "OnEdge"), (3, "OnVertex"))
            if halves == count]
    if any(a == b and _is_half(a) for a, b in zip(p, q, strict=True)):
        out.append("StillOnFace")
    if _tie_crossing(p, q):
        out.append("TieCrossing")
    if "ulp" in comment and "tie" in comment:
        out.append("NearTie")
    if "steep" in comment or "jumps two" in comment:
        out.append("SteepTies")
    if comment.startswith("float64 misplaces"):
        out.append("FloatTrap")
    coords = [*p, *q]
    if any(abs(c) >= 2.0**31 for c in coords):
        out.append("Large")
    if any(0 < abs(c) <= 2.2250738585072014e-308 for c in coords):
        out.append("Subnormal")
    if any(Fraction(repr(c)) != Fraction(c) for c in coords):
        out.append("Decimal")
    return out


def _tie_crossing(p: tuple[float, ...], q: tuple[float, ...]) -> bool:
    fp, fq = [Fraction(c) for c in p], [Fraction(c) for c in q]
    d = [b - a for a, b in zip(fp, fq, strict=True)]
    if not any(d) or max(abs(c) for c in d) > 64:
        return False
    a = max(range(len(d)), key=lambda k: (abs(d[k]), -k))
    lo, hi = sorted((fp[a], fq[a]))
    for m in range(math.floor(lo) + 1, math.ceil(hi)):
        t = (m - fp[a]) / d[a]
        if any(k != a and d[k] != 0 and _is_half_fraction(fp[k] + t * d[k])
               for k in range(len(d))):
            return True
    return False


def _is_half_fraction(x: Fraction) -> bool:
    return (2 * x).denominator == 1 and (2 * x).numerator % 2 != 0


def _exact_decimal(x: float) -> str:
    """The exact decimal value of a float64 (``Decimal`` converts floats exactly)."""
    text = format(Decimal(x), "f")
    return "-0" if text == "-0" else text


def _endpoint(x: tuple[float, ...]) -> dict[str, Any]:
    return {"": [_exact_decimal(c) for c in x], "Hex": [c.hex() for c in x],
            "Repr": [repr(c) for c in x]}


def _test(tc_id: int, seg: Segment, voxels: list[tuple[int, ...]]) -> dict[str, Any]:
    p, q, comment = seg
    test: dict[str, Any] = {"tcId": tc_id, "comment": comment, "flags": flags(p, q, comment)}
    for name, point in (("p", p), ("q", q)):
        for suffix, value in _endpoint(point).items():
            test[name + suffix] = value
    test["voxels"] = [list(v) for v in voxels]
    test["result"] = "valid"
    return test


def _groups() -> list[dict[str, Any]]:
    segs = segments()
    groups, next_id = [], 1
    families = [("line", ties, lambda p, q, t=ties: real.line(p, q, ties=t)) for ties in TIES]
    families += [("walk", "symmetric", real_walk.walk),
                 ("supercover", None, real_supercover.supercover)]
    for family, policy, draw in families:
        tests = []
        for seg in segs:
            tests.append(_test(next_id, seg, draw(seg[0], seg[1])))
            next_id += 1
        head: dict[str, Any] = {"type": "RealEndpointTest", "family": family}
        if family == "line":
            head["ties"] = policy
        elif family == "walk":
            head["corners"] = policy
        groups.append({**head, "tests": tests})
    return groups


HEADER = [
    "Voxels of segments between float64 endpoints, exact (issue 20, docs/real-endpoints.md): "
    "the nearest-voxel line (one group per tie policy), the 6-connected walk (symmetric "
    "corners) and the supercover.",
    "p and q: the exact decimal value of each float64 coordinate; pHex/qHex: float.hex(); "
    "pRepr/qRepr: the shortest round-trip decimal. All three are the same number.",
    "Generated by `voxline vectors` (voxline/conformance/real_vectors.py) from "
    "voxline.spec.real, real_walk and real_supercover; regenerate, do not edit by hand.",
]


def document() -> dict[str, Any]:
    """The file's content."""
    groups = _groups()
    return {
        "algorithm": "voxels of segments with real endpoints (voxline.spec.real)",
        "schema": SCHEMA,
        "version": FORMAT_VERSION,
        "numberOfTests": sum(len(g["tests"]) for g in groups),
        "header": HEADER,
        "notes": NOTES,
        "testGroups": groups,
    }


def texts() -> dict[str, str]:
    """File name -> text, for :func:`voxline.files.write_set`."""
    from voxline.conformance.vectors import dumps

    return {FILE: dumps(document())}
