"""The flags of the test vectors: what makes a segment hard, decided from ``(p, q)`` alone.

Every flag but ``Octant`` and ``FloatTrap`` is computed here from the
endpoints, so a vector's flags are true by construction; ``Octant`` marks the
systematic sweep over every sign and axis order, ``FloatTrap`` the segments
found by :mod:`.floattrap`. :data:`NOTES` is what the vector files say each flag means.
"""

from __future__ import annotations

from math import gcd

Point = tuple[int, ...]

INT64_MIN, INT64_MAX = -(2**63), 2**63 - 1
#: how close to a limit a coordinate must be to be "near" it
NEAR = 2**8

NOTES: dict[str, str] = {
    "Degenerate": "p == q: the line is the single voxel p",
    "AxisAligned": "exactly one coordinate changes",
    "Diagonal": "every coordinate changes by the same nonzero amount",
    "EqualDrivingDeltas": "two or more coordinates have the largest |q_k - p_k| (n)",
    "Octant": "part of the sweep over every sign of q - p and every order of the axes",
    "OddLength": "n is odd: no voxel sits at the middle of the segment",
    "MidpointTie": "n is even and some coordinate is exactly half-way between two "
    "integers at the middle step i = n/2 (where 'symmetric' rounds down)",
    "InteriorTie": "some coordinate is exactly half-way between two integers at a step "
    "i with 2i != n",
    "NoTie": "no coordinate is ever half-way: every tie policy gives this line",
    "LongLine": "n >= 1000 voxels",
    "NearInt32": f"some coordinate within {NEAR} of -2**31 or 2**31 (32-bit overflow)",
    "NearFloat53": f"some coordinate within {NEAR} of -2**53 or 2**53, where doubles "
    "stop representing every integer",
    "NearInt64": f"some coordinate within {NEAR} of -2**63 or 2**63 (64-bit overflow)",
    "BeyondInt64": "some coordinate outside the signed 64-bit range: an implementation "
    "limited to int64 may decline these (see voxline check)",
    "Negative": "every coordinate of p and q is negative",
    "FloatTrap": "|coordinate| <= 100, and a usual float formulation of the line (linspace, "
    "a+(b-a)*(i/n), in float64 or float32, rounded half to even or as floor(x+0.5)) rounds "
    "some tie to the other side than the exact value does (found by search: "
    "voxline.conformance.floattrap)",
}


def _ties(e: int, n: int) -> tuple[bool, bool]:
    """(midpoint tie, interior tie) for one coordinate with ``|d_k| = e`` over ``n`` steps.

    ``c_k(i)`` is half-way iff ``i * e = n/2 (mod n)``; that has solutions iff
    ``n`` is even and ``g = gcd(e, n)`` divides ``n/2``, then ``g`` of them in
    ``0 <= i < n``, spaced ``n/g`` apart. ``i = n/2`` is one iff ``e`` is odd.
    """
    if n == 0 or n % 2 or e in (0, n):
        return False, False
    g = gcd(e, n)
    if (n // 2) % g:
        return False, False
    midpoint = e % 2 == 1
    return midpoint, (not midpoint) or g >= 3


def _near(value: int, limit: int) -> bool:
    return abs(abs(value) - limit) <= NEAR


def segment_flags(p: Point, q: Point) -> list[str]:
    """The computed flags of the segment from ``p`` to ``q``, in :data:`NOTES` order."""
    d = [abs(b - a) for a, b in zip(p, q, strict=True)]
    n = max(d)
    ties = [_ties(e, n) for e in d]
    coords = p + q
    found = {
        "Degenerate": n == 0,
        "AxisAligned": sum(e > 0 for e in d) == 1,
        "Diagonal": n > 0 and all(e == n for e in d),
        "EqualDrivingDeltas": n > 0 and sum(e == n for e in d) >= 2,
        "OddLength": n % 2 == 1,
        "MidpointTie": any(m for m, _ in ties),
        "InteriorTie": any(t for _, t in ties),
        "NoTie": n > 0 and not any(m or t for m, t in ties),
        "LongLine": n >= 1000,
        "NearInt32": any(_near(c, 2**31) for c in coords),
        "NearFloat53": any(_near(c, 2**53) for c in coords),
        "NearInt64": any(_near(c, 2**63) for c in coords),
        "BeyondInt64": not all(INT64_MIN <= c <= INT64_MAX for c in coords),
        "Negative": all(c < 0 for c in coords),
    }
    return [name for name in NOTES if found.get(name)]


def in_int64(p: Point, q: Point) -> bool:
    """Whether every coordinate of ``p`` and ``q`` and every ``q_k - p_k`` fits in int64."""
    values = [*p, *q, *(b - a for a, b in zip(p, q, strict=True))]
    return all(INT64_MIN <= v <= INT64_MAX for v in values)
