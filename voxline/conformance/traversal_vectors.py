"""The traversal test vectors of ``spec/vectors/``: walks and supercovers, from the spec.

Format: the line vectors' (Project Wycheproof's, :mod:`.vectors`), schema
``traversal_test_schema.json``. ``walk_2d_test.json`` and ``walk_3d_test.json``
hold one group per corner policy (``family: walk``, ``corners``: every name of
``voxline.spec.CORNERS``, in 2D too, where three names share one order);
``supercover_test.json`` one group per dimension (``family: supercover``). A
test has ``tcId``, ``comment``, ``flags``, ``p``, ``q``, ``voxels`` and
``result`` (``valid``: the voxels are the expected traversal).

Guarantee: :func:`documents` is deterministic (the same bytes on every run)
and every test's ``voxels`` is ``voxline.spec.walk(p, q, corners=group
corners)`` or ``voxline.spec.supercover(p, q)``: the walk's are computed
through :func:`~.traversal_oracle.walks_of` and the test suite holds each to
the spec and to ``voxline.reference.walk``.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from typing import Any

from voxline import spec
from voxline.conformance import traversal_floattrap
from voxline.conformance import vectors as line_vectors
from voxline.conformance.flags import segment_flags
from voxline.conformance.traversal_oracle import corner_kinds, walks_of

Point = tuple[int, ...]
Segment = tuple[Point, Point, str, list[str]]

SCHEMA = "traversal_test_schema.json"
WALK_FILES = {2: "walk_2d_test.json", 3: "walk_3d_test.json"}
SUPERCOVER_FILE = "supercover_test.json"
FILES = (*WALK_FILES.values(), SUPERCOVER_FILE)

NOTES: dict[str, str] = {
    "Degenerate": "p == q: the traversal is the single voxel p",
    "AxisAligned": "exactly one coordinate changes",
    "Diagonal": "every coordinate changes by the same nonzero amount: every crossing is a "
    "corner",
    "Octant": "part of the sweep over every sign of q - p and every order of the axes",
    "EdgePassage": "the segment passes exactly through an edge of the grid: two axes cross "
    "a half-integer plane at the same t (a corner chain of two face moves)",
    "VertexPassage": "the segment passes exactly through a vertex of the grid: three axes "
    "cross at the same t",
    "MidpointCorner": "a corner at t = 1/2 (two or more odd |d_k|): the chain holding the "
    "midpoint, where the symmetric walk cannot be centrally symmetric",
    "NoCorner": "no corner: every corner policy gives this walk, and the supercover is the walk",
    "LongLine": "1 + sum |d_k| >= 1000 voxels",
    "NearInt32": "some coordinate within 256 of -2**31 or 2**31 (32-bit overflow)",
    "NearFloat53": "some coordinate within 256 of -2**53 or 2**53, where doubles stop "
    "representing every integer",
    "NearInt64": "some coordinate within 256 of -2**63 or 2**63 (64-bit overflow)",
    "BeyondInt64": "some coordinate outside the signed 64-bit range: an implementation "
    "limited to int64 may decline these",
    "Negative": "every coordinate of p and q is negative",
    "FloatTrap": "Amanatides & Woo's loop in float64 (tMax = (boundary - origin) / d, "
    "tMax += 1/|d|, with < or with <=) walks a corner of this segment in another order "
    "than the exact walk of the policy its comparison means (zyx for <, xyz for <=); found "
    "by search: voxline.conformance.traversal_floattrap",
}
#: octant sweep deltas: no corner; an edge at t = 1/2; a vertex at 1/2 with edges at 1/6, 5/6
OCTANT_DELTAS = ((4, 1, 2), (5, 3, 2), (3, 9, 1))
#: corner shapes: chains at t = 1/2 (two or three odd |d_k|), edges and vertices elsewhere
CORNER_DELTAS = ((1, 1, 1), (1, 1, 0), (3, 1, 0), (3, 3, 3), (1, 3, 5), (2, 2, 0),
                 (2, 2, 2), (6, 2, 0), (6, 10, 2), (9, 3, 6), (15, 5, 3), (3, 9, 0),
                 (4, 12, 8), (7, 7, 1), (5, 1, 1))
#: one delta with corners per shape class (solid, planes xy, xz, yz; 2D: the first two)
BAND_DELTAS = ((6, 2, 3), (-5, 3, 0), (4, 0, -4), (0, -3, 9))
#: the largest bit length of |coordinate| with a band segment (just past 2**64)
TOP_BAND = 66
LONG = (((0, 0, 0), (999, 333, 111)),
        ((-500, 301, 7), (499, -300, 340)),
        ((2**40, -(2**33), 2**20), (2**40 + 512, -(2**33) + 256, 2**20 - 128)))


def _add(p: Point, d: tuple[int, ...]) -> Point:
    return tuple(a + b for a, b in zip(p, d, strict=True))


def _templates(dim: int) -> Iterator[Segment]:
    """The designed segments of dimension ``dim``, before reversal and deduplication."""
    origin, offset = (0,) * dim, (1, 2, 3)[:dim]
    for p in (origin, (5, -3, 7)[:dim], (-(2**31),) * dim, (2**53 + 1, -(2**53) - 1, 1)[:dim]):
        yield p, p, "degenerate", []
    for k, sign in itertools.product(range(dim), (1, -1)):
        yield offset, _add(offset, tuple(sign * 5 * (j == k) for j in range(dim))), (
            f"axis {'xyz'[k]}, {'+' if sign > 0 else '-'}5"), []
    for d in OCTANT_DELTAS:
        for order in itertools.permutations(range(dim)):
            for signs in itertools.product((1, -1), repeat=dim):
                delta = tuple(d[k] * s for k, s in zip(order, signs, strict=True))
                yield origin, delta, f"octant {signs}, axes {order}", ["Octant"]
    for d, p in itertools.product(CORNER_DELTAS, (origin, offset)):
        yield p, _add(p, d[:dim]), "corner passages", []
    for base, note in line_vectors.LIMIT_BASES:
        p = tuple(base + k for k in range(dim))
        for d in ((3, 1, 1), (5, -3, 2), (-2, 2, -2)):
            yield p, _add(p, d[:dim]), note, []
    for b in range(1, TOP_BAND + 1):
        low = 2 ** (b - 1)
        base = low + (b * 0x9E3779B97F4A7C15) % max(1, low // 2)
        for sign, d in zip((1, -1, 1, -1), BAND_DELTAS[: 2 if dim == 2 else 4], strict=False):
            p = tuple(sign * c for c in (base, -(base // 3), base // 5)[:dim])
            yield p, _add(p, d[:dim]), f"|coordinate| of bit length {b}", []
    for p, d in (((-10, -20, -30), (7, -5, 3)), ((-30, -8, -20), (-6, -6, -2))):
        yield p[:dim], _add(p[:dim], d[:dim]), "negative everywhere", []


def segments(dim: int) -> list[Segment]:
    """Every segment of dimension ``dim``, in file order: the designed ones each followed
    by its reversal, then the long lines (not reversed). Duplicates are dropped."""
    seen: set[tuple[Point, Point]] = set()
    found: list[Segment] = []

    def add(p: Point, q: Point, comment: str, extra: list[str]) -> None:
        if (p, q) not in seen:
            seen.add((p, q))
            found.append((p, q, comment, extra))

    for p, q, comment, extra in _templates(dim):
        add(p, q, comment, extra)
        add(q, p, f"{comment}, reversed", extra)
    for p, q, formulation in traversal_floattrap.search(dim):
        add(p, q, f"float trap for {formulation}", ["FloatTrap"])
        add(q, p, f"float trap for {formulation}, reversed", ["FloatTrap"])
    for p, q in LONG:
        add(p[:dim], q[:dim], "long line", [])
    return found


KEPT_LINE_FLAGS = ("Degenerate", "AxisAligned", "Diagonal", "NearInt32", "NearFloat53",
                   "NearInt64", "BeyondInt64", "Negative")


def flags(p: Point, q: Point, extra: list[str]) -> list[str]:
    """The flags of a traversal vector, in :data:`NOTES` order (all computed but Octant)."""
    found = {f for f in segment_flags(p, q) if f in KEPT_LINE_FLAGS} | set(extra)
    kinds = corner_kinds(p, q)
    found |= {name for kind, name in (("Edge", "EdgePassage"), ("Vertex", "VertexPassage"),
                                      ("Midpoint", "MidpointCorner")) if kind in kinds}
    if p != q and not kinds:
        found.add("NoCorner")
    if 1 + sum(abs(b - a) for a, b in zip(p, q, strict=True)) >= 1000:
        found.add("LongLine")
    return [name for name in NOTES if name in found]


def _test(tc: int, p: Point, q: Point, comment: str, extra: list[str],
          voxels: list[Point]) -> dict[str, Any]:
    return {"tcId": tc, "comment": comment, "flags": flags(p, q, extra), "p": list(p),
            "q": list(q), "voxels": [list(v) for v in voxels], "result": "valid"}


def _walk_groups(dim: int) -> list[dict[str, Any]]:
    segs = segments(dim)
    walks = [walks_of(p, q, spec.CORNERS) for p, q, _, _ in segs]
    groups, tc = [], 1
    for c in spec.CORNERS:
        tests = []
        for (p, q, comment, extra), w in zip(segs, walks, strict=True):
            tests.append(_test(tc, p, q, comment, extra, w[c]))
            tc += 1
        groups.append({"type": "WalkTest", "family": "walk", "dimension": dim, "corners": c,
                       "tests": tests})
    return groups


def _supercover_groups() -> list[dict[str, Any]]:
    groups, tc = [], 1
    for dim in (2, 3):
        tests = []
        for p, q, comment, extra in segments(dim):
            tests.append(_test(tc, p, q, comment, extra, spec.supercover(p, q)))
            tc += 1
        groups.append({"type": "SupercoverTest", "family": "supercover", "dimension": dim,
                       "tests": tests})
    return groups


HEADER = [
    "Traversals of the segment between two integer points (voxel centres): the voxels "
    "whose closed cube [v - 1/2, v + 1/2]^D the segment meets. 'walk': the 6-connected "
    "walk, 1 + sum |q_k - p_k| voxels, one face move per half-integer plane crossed, "
    "corner chains ordered by the group's 'corners' policy (voxline.spec.walk); "
    "'supercover': every voxel the segment meets, ordered by first touch "
    "(voxline.spec.supercover).",
    "Generated by `voxline vectors` (voxline/conformance/traversal_vectors.py) from "
    "voxline.spec in exact integer arithmetic; regenerate, do not edit by hand.",
]


def _document(algorithm: str, groups: list[dict[str, Any]], note: str) -> dict[str, Any]:
    return {"algorithm": algorithm, "schema": SCHEMA, "version": line_vectors.FORMAT_VERSION,
            "numberOfTests": sum(len(g["tests"]) for g in groups),
            "header": [*HEADER, note], "notes": NOTES, "testGroups": groups}


def documents() -> dict[str, dict[str, Any]]:
    """Every traversal vector file's content, by file name."""
    files = {WALK_FILES[dim]: _document(
        "6-connected walk (voxline.spec.walk)", _walk_groups(dim),
        f"Dimension {dim}; one group per corner policy of voxline.spec.CORNERS.")
        for dim in (2, 3)}
    files[SUPERCOVER_FILE] = _document(
        "supercover (voxline.spec.supercover)", _supercover_groups(),
        "One group per dimension (2 and 3); the supercover has no policy.")
    return files


def texts() -> dict[str, str]:
    """Every traversal vector file's text (the line vectors' layout: one test a line)."""
    return {name: line_vectors.dumps(doc) for name, doc in documents().items()}


def expected_by_segment(family: str, dim: int) -> dict[tuple[Point, Point], dict[str, list[Point]]]:
    """``{(p, q): {policy or "supercover": voxels}}`` from the shipped files."""
    name = WALK_FILES[dim] if family == "walk" else SUPERCOVER_FILE
    found: dict[tuple[Point, Point], dict[str, list[Point]]] = {}
    for group in line_vectors.load(name)["testGroups"]:
        if group["dimension"] != dim:
            continue
        key = group.get("corners", "supercover")
        for t in group["tests"]:
            found.setdefault((tuple(t["p"]), tuple(t["q"])), {})[key] = [
                tuple(v) for v in t["voxels"]]
    return found
