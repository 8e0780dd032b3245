"""Exhaustive: every line from the origin to every point of the cube [-R, R]^3.

R = 7 under the ``dev``/``ci`` profiles (3 375 lines per policy, all six
policies, in about half a minute), R = 14 under ``thorough``. The same lines are
checked again after a translation by seeded random offsets (even offsets for
``even``, whose parity rule is not translation invariant).
"""

from __future__ import annotations

import itertools
import random

import pytest

from tests.conftest import THOROUGH
from tests.invariants import check_line
from voxline import reference, spec

R = 14 if THOROUGH else 7
CUBE = list(itertools.product(range(-R, R + 1), repeat=3))
ORIGIN = (0, 0, 0)


@pytest.mark.parametrize("ties", spec.TIES)
def test_every_line_from_the_origin_in_the_cube(ties):
    for q in CUBE:
        expected = spec.line(ORIGIN, q, ties=ties)
        check_line(ORIGIN, q, expected)
        assert reference.line(ORIGIN, q, ties=ties) == expected, q


@pytest.mark.parametrize("ties", spec.TIES)
def test_every_line_of_the_cube_translated(ties):
    rng = random.Random(f"translate-{ties}")
    for q in CUBE:
        offset = tuple(rng.randint(-(2**40), 2**40) for _ in range(3))
        if ties == "even":
            offset = tuple(2 * c for c in offset)
        p2 = offset
        q2 = tuple(a + b for a, b in zip(q, offset, strict=True))
        moved = [tuple(a + b for a, b in zip(v, offset, strict=True))
                 for v in spec.line(ORIGIN, q, ties=ties)]
        assert spec.line(p2, q2, ties=ties) == moved, (q, offset)
        assert reference.line(p2, q2, ties=ties) == moved, (q, offset)
