"""Mutations of the real-endpoint spec: bugs planted in the functions group 8r evaluates.

The same kind of table as :mod:`.plants` (issue 18's suite), for
``spec/real.py`` and ``spec/real_walk.py``: a *bug* must turn its named lemma
``unsat`` into ``sat`` when the lemma is built from the planted code, and must
change a real-endpoint line or walk (:attr:`~.plants.Plant.wrong_on`); a
*meaning-preserving* edit must change no traversal on a dyadic grid and leave
every lemma whose text it changes with its expected verdict. Applied with
:func:`.plants.planted`; compared by :func:`changes_a_traversal`.
"""

from __future__ import annotations

import importlib
import itertools
from collections.abc import Iterator
from fractions import Fraction

from voxline.spec import CORNERS, TIES

from .plants import Plant, _run, mutant

REAL = "voxline.spec.real"
REAL_WALK = "voxline.spec.real_walk"

PLANTS = (
    Plant("real_walk crossing_time: the planes L apart in the numerator, not 2L", REAL_WALK,
          "return first + 2 * scale * done, size", "return first + scale * done, size",
          "real-walk-meets-segment", ("walk", ((0, 0), (3, 1)))),
    Plant("real_walk axis_crossings: a still axis starts at floor(p_k)", REAL_WALK,
          "still = (2 * pk + scale) // (2 * scale)", "still = (2 * pk) // (2 * scale)",
          "real-walk-meets-segment", ("walk", ((0, 0.75), (3, 0.75)))),
    Plant("real_walk axis_crossings: the first crossing one plane late going down", REAL_WALK,
          "select(down, 2 * pk - (2 * j1 + 1) * scale, 2 * scale))",
          "select(down, 2 * pk - (2 * j1 - 1) * scale, 2 * scale))",
          "real-walk-reversal-axis", ("walk", ((3, 1), (0, 0)))),
    Plant("real tie_goes_down symmetric: toward p after the middle too", REAL,
          "second = select(equal, dk > 0, dk < 0)", "second = select(equal, dk > 0, dk > 0)",
          "real-symmetry-symmetric", ("line", ((0, 0), (4, 2)))),
    Plant("real end_coordinate: at q a face rounds as at p", REAL,
          "moving_down = select(at_q, dk > 0, dk < 0)", "moving_down = dk < 0",
          "real-symmetry-ends", ("line", ((0, 0), (2.5, 1)))),
    # meaning-preserving: an axis with dk == 0 never reads moving_down
    Plant("real end_coordinate: dk > 0 written dk >= 0 at q", REAL,
          "moving_down = select(at_q, dk > 0, dk < 0)",
          "moving_down = select(at_q, dk >= 0, dk < 0)", None),
)

BY_NAME = {plant.name: plant for plant in PLANTS}
BUGS = tuple(plant for plant in PLANTS if plant.lemma is not None)
NEUTRAL = tuple(plant for plant in PLANTS if plant.lemma is None)


def _grid(step: Fraction, reach: int) -> Iterator[tuple[Fraction, Fraction]]:
    values = [step * j for j in range(-reach, reach + 1)]
    return itertools.product(values, repeat=2)


def calls(plant: Plant, reach: int = 4) -> Iterator[tuple[str, tuple, dict]]:
    """The plant's own case, then every 2-D segment from a quarter grid point near 0 to a
    half grid point within ``reach/2``: the line under every policy, the walk under every
    corner policy."""
    if plant.wrong_on is not None:
        function, arguments = plant.wrong_on
        yield function, arguments, {}
    starts = list(_grid(Fraction(1, 4), 2))
    for p, q in itertools.product(starts, _grid(Fraction(1, 2), reach)):
        for ties in TIES:
            yield "line", (p, q), {"ties": ties}
        for corners in CORNERS[:3]:
            yield "walk", (p, q), {"corners": corners}


def changes_a_traversal(plant: Plant, reach: int = 4) -> bool:
    """Whether the planted module answers another traversal than the module on :func:`calls`."""
    module = importlib.import_module(plant.module)
    copy = mutant(plant)
    for function, arguments, keywords in calls(plant, reach):
        if function not in vars(copy):
            continue
        if _run(copy, function, arguments, keywords) != _run(module, function, arguments,
                                                             keywords):
            return True
    return False
