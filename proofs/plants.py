"""The mutation suite: bugs planted in the code the proofs cover, and the lemma each breaks.

A plant is a textual edit of one module (``spec/line.py``, ``spec/inputs.py``,
``reference/kaufman.py``, ``fast/spans.py``, and for the walk ``spec/crossings.py``,
``spec/corners.py``, ``reference/amanatides_woo.py``). :func:`planted` executes the
edited text as a copy of the module and puts the copy's functions in place of
the module's, so every lemma (which evaluates those modules' functions on z3
terms) is built from the planted code. A *bug* must turn its named lemma's
``unsat`` into ``sat`` (a counterexample, not only a failing test), and must
really change a line (:attr:`Plant.wrong_on`: a segment where the planted module
and the unplanted one differ). A *meaning-preserving* edit (``wrong_on`` is
None) must leave every lemma with its expected verdict: the lemmas whose text
it changes are re-decided (:func:`verdicts`), the others are untouched.

The table is proofs/README.md's "Mutations" table.
"""

from __future__ import annotations

import importlib
import itertools
import types
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from voxline.spec import CORNERS, TIES

from .lemma import Lemma

#: the modules a plant may edit
MODULES = ("voxline.spec.line", "voxline.spec.inputs", "voxline.reference.kaufman",
           "voxline.fast.spans", "voxline.spec.crossings", "voxline.spec.corners",
           "voxline.reference.amanatides_woo")
#: modules whose functions ``spec.walk`` imports by name: a plant there is seen in a walk
#: through a fresh copy of ``spec.walk`` executed while the plant is in place
WALK_USERS = ("voxline.spec.crossings", "voxline.spec.corners")


@dataclass(frozen=True)
class Plant:
    """One edit: where, the text replaced and its replacement, what must catch it."""

    name: str
    module: str
    old: str
    new: str
    #: the lemma that must turn ``sat`` (None: a meaning-preserving edit)
    lemma: str | None
    #: ``(function, arguments)``: a call the edit changes (None: meaning-preserving)
    wrong_on: tuple | None = None


PLANTS = (
    # the four plants of issue 18
    Plant("coordinate divides numerator + 1", "voxline.spec.line",
          "lower, rem = divmod(numerator(a, b, i, n), n)",
          "lower, rem = divmod(numerator(a, b, i, n) + 1, n)",
          "world-symmetry", ("line", ((0, 0, 0), (4, 2, 1)))),
    Plant("rounded_voxel: coordinate 2 of 3D lines rounded with floor", "voxline.spec.line",
          "return tuple(coordinate(a, b, i, n, ties) for a, b in zip(p, q, strict=True))",
          "return tuple(coordinate(a, b, i, n, 'floor' if k == 2 and len(p) == 3 else ties)\n"
          "                 for k, (a, b) in enumerate(zip(p, q, strict=True)))",
          "voxel-symmetry-3d", ("line", ((0, 0, 0), (4, 3, 2)))),
    Plant("kaufman set-up: n_odd is n % 2 == 0", "voxline.reference.kaufman",
          "return n // 2, n % 2 == 1", "return n // 2, n % 2 == 0",
          "kaufman-induction-symmetric", ("line", ((0, 0), (-4, -1)))),
    Plant("first_state: (n - 1) % (2e)", "voxline.fast.spans",
          "return n // (2 * e), n % (2 * e)", "return n // (2 * e), (n - 1) % (2 * e)",
          "fast-loop-start-symmetric", ("change_points", (7, 2, "symmetric", False, 0))),
    # more bugs, one per function the proofs evaluate
    Plant("numerator off by one for n > 10**6 only", "voxline.spec.line",
          "return a * n + i * (b - a)", "return a * n + i * (b - a) + select(n > 10**6, 1, 0)",
          "world-symmetry", ("voxel", ((0, 0), (2 * 10**6 + 2, 1), 10**6 + 1))),
    Plant("nearest: a remainder just below the half rounds as a tie", "voxline.spec.line",
          "return select(twice < n, lower,", "return select(twice + 1 < n, lower,",
          "world-symmetry-direct", ("line", ((0, 0), (3, 1)))),
    Plant("tie_goes_down: ceil goes down", "voxline.spec.line",
          "    if ties == \"ceil\":\n        return False",
          "    if ties == \"ceil\":\n        return True",
          "frame-is-spec-ceil", ("line", ((0, 0), (2, 1)), "ceil")),
    Plant("_voxel: the last voxel computed at step 0", "voxline.spec.line",
          "return rounded_voxel(p, q, i, select(n == 0, 1, n), ties)",
          "return rounded_voxel(p, q, select(i == n, 0, i), select(n == 0, 1, n), ties)",
          "voxel-line-1d", ("line", ((0,), (3,)))),
    Plant("chebyshev_length: the last axis's distance", "voxline.spec.inputs",
          "n = select(n < d, d, n)", "n = d",
          "voxel-line-2d", ("chebyshev_length", ((0, 0), (3, 1)))),
    Plant("distance: |b - a| as a - b", "voxline.spec.inputs",
          "return select(b < a, a - b, b - a)", "return select(b < a, a - b, a - b)",
          "voxel-line-1d", ("chebyshev_length", ((0,), (3,)))),
    Plant("kaufman axis_kind: |d| = n - 1 counts as driving", "voxline.reference.kaufman",
          "return select(e == n, DRIVING,", "return select(e >= n - 1, DRIVING,",
          "kaufman-split", ("line", ((0, 0), (3, 2)))),
    Plant("kaufman minor_axis: 2e - 2n + 2", "voxline.reference.kaufman",
          "return Minor(direction(a, b), 2 * e, 2 * e - 2 * n)",
          "return Minor(direction(a, b), 2 * e, 2 * e - 2 * n + 2)",
          "kaufman-induction-start", ("line", ((0, 0), (5, 2)))),
    Plant("kaufman tie_up symmetric: j >= half moves up", "voxline.reference.kaufman",
          "return select(j > half, True, select(j == half, middle, False))",
          "return select(j >= half, True, select(j == half, middle, False))",
          "kaufman-induction-symmetric", ("line", ((0, 0), (2, 1)))),
    Plant("spans increments: a2 = (2n + 1) // e", "voxline.fast.spans",
          "(2 * n) // e, (4 * n) % (2 * e))", "(2 * n + 1) // e, (4 * n) % (2 * e))",
          "fast-double-step", ("change_points", (7, 6, "symmetric", False, 0))),
    Plant("spans span_axis: half = (e + 1) // 2", "voxline.fast.spans",
          "increments(n, e), e // 2)", "increments(n, e), (e + 1) // 2)",
          "fast-loop-exit-symmetric", ("change_points", (9, 3, "symmetric", False, 0))),
    Plant("spans change_point: a tie's direction swapped", "voxline.fast.spans",
          "select(rem == 0, select(up_at_tie, q, q + 1), q + 1)",
          "select(rem == 0, select(up_at_tie, q + 1, q), q + 1)",
          "fast-span-step-symmetric", ("change_points", (6, 2, "symmetric", False, 0))),
    Plant("spans tie_up even: stays on odd values", "voxline.fast.spans",
          "return (start_parity + y) % 2 == 1", "return (start_parity + y) % 2 == 0",
          "fast-span-step-even", ("change_points", (6, 2, "even", False, 0))),
    Plant("change_points' control flow: a double pass under the single-step guard",
          "voxline.fast.spans",
          "select(doubles_left(axis, y), DOUBLE, singles)",
          "select(singles_left(axis, y), DOUBLE, singles)",
          "fast-loop-control", ("change_points", (9, 3, "symmetric", False, 0))),
    Plant("change_points' control flow: the single-step loop under the double-step guard",
          "voxline.fast.spans",
          "singles = select(singles_left(axis, y), SINGLE, after_loops)",
          "singles = select(doubles_left(axis, y), SINGLE, after_loops)",
          "fast-loop-control", ("change_points", (9, 3, "symmetric", False, 0))),
    Plant("change_points' control flow: the middle placed for even e, skipped for odd",
          "voxline.fast.spans",
          "after_loops = select(has_middle(axis), MIDDLE, DONE)",
          "after_loops = select(has_middle(axis), DONE, MIDDLE)",
          "fast-loop-control", ("change_points", (9, 3, "symmetric", False, 0))),
    Plant("change_points' dispatch: the single-step action runs a double pass",
          "voxline.fast.spans",
          "ACTIONS = (double_pass, single_pass, middle_pass)",
          "ACTIONS = (double_pass, double_pass, middle_pass)",
          "fast-loop-single-symmetric", ("change_points", (9, 3, "symmetric", False, 0))),
    # the walk (issue 19): spec/crossings.py, spec/corners.py, reference/amanatides_woo.py
    Plant("crossings crossing_time: the j-th crossing at (2j + 1)/(2a)", "voxline.spec.crossings",
          "return 2 * j - 1, 2 * a", "return 2 * j + 1, 2 * a",
          "walk-crossings", ("walk", ((0, 0), (3, 1)))),
    Plant("crossings count_ratio: top one too big", "voxline.spec.crossings",
          "return 2 * a * num + den, 2 * den", "return 2 * a * num + den + 1, 2 * den",
          "walk-crossings", ("walk_voxel", ((0, 0), (1, 1), 1))),
    Plant("crossings same_time: the numerators compared, not the times",
          "voxline.spec.crossings",
          "return t[0] * u[1] == u[0] * t[1]", "return t[0] == u[0]",
          "aw-next-crossing", ("walk", ((0, 0), (3, 1)))),
    Plant("corners increasing: the midpoint moves low axes first", "voxline.spec.corners",
          "return select(twice < den, True, select(twice > den, False, forward))",
          "return select(twice <= den, True, select(twice > den, False, forward))",
          "aw-symmetric-corner", ("walk", ((1, 1), (0, 0)))),
    Plant("corners moves_first: symmetric always moves low axes first", "voxline.spec.corners",
          "return select(increasing(num, den, forward), k < m, k > m)",
          "return select(increasing(num, den, forward), k < m, k < m)",
          "walk-symmetry-symmetric", ("walk", ((0, 0), (3, 3)))),
    Plant("amanatides_woo sooner: a tie counts as sooner", "voxline.reference.amanatides_woo",
          "return m_k * a_j < m_j * a_k", "return m_k * a_j <= m_j * a_k",
          "aw-next-crossing", ("walk", ((0, 0), (2, 2)), "xyz")),
    Plant("amanatides_woo advance: tMax steps by 2 tDelta", "voxline.reference.amanatides_woo",
          "return m + 2, left - 1", "return m + 4, left - 1",
          "aw-induction", ("walk", ((0, 0), (3, 2)))),
    Plant("amanatides_woo low_axes_first: the midpoint moves low axes first",
          "voxline.reference.amanatides_woo",
          "return select(m < a, True, select(m > a, False, forward))",
          "return select(m <= a, True, select(m > a, False, forward))",
          "aw-symmetric-corner", ("walk", ((1, 1), (0, 0)))),
    # edits that keep the meaning: every lemma must keep its verdict
    Plant("numerator: a * n written n * a", "voxline.spec.line",
          "return a * n + i * (b - a)", "return n * a + i * (b - a)", None),
    Plant("tie_goes_down: start < end written start <= end (ties need start != end)",
          "voxline.spec.line", "        return start < end", "        return start <= end",
          None),
    Plant("kaufman direction: b > a written b >= a (only moving axes read it)",
          "voxline.reference.kaufman", "return select(b > a, 1, -1)",
          "return select(b >= a, 1, -1)", None),
    Plant("crossings earlier: the products written in the other order", "voxline.spec.crossings",
          "return t[0] * u[1] < u[0] * t[1]", "return u[1] * t[0] < t[1] * u[0]", None),
)

BY_NAME = {plant.name: plant for plant in PLANTS}
BUGS = tuple(plant for plant in PLANTS if plant.lemma is not None)
NEUTRAL = tuple(plant for plant in PLANTS if plant.lemma is None)


def mutant(plant: Plant) -> types.ModuleType:
    """The plant's module, executed from its edited text as a separate module object."""
    module = importlib.import_module(plant.module)
    source = Path(str(module.__file__)).read_text(encoding="utf-8")
    if source.count(plant.old) != 1:
        raise ValueError(f"plant {plant.name!r} no longer applies to {plant.module}: "
                         f"its text occurs {source.count(plant.old)} times")
    copy = types.ModuleType(f"{plant.module}_planted")
    copy.__package__ = module.__package__
    exec(compile(source.replace(plant.old, plant.new), f"{module.__file__} (planted)", "exec"),
         copy.__dict__)
    return copy


@contextmanager
def planted(plant: Plant) -> Iterator[types.ModuleType]:
    """Within the block the module's names (functions, classes, tables) are the planted copy's."""
    module = importlib.import_module(plant.module)
    copy = mutant(plant)
    replaced = {name: getattr(module, name) for name in vars(copy)
                if not name.startswith("__") and hasattr(module, name)}
    try:
        for name in replaced:
            setattr(module, name, getattr(copy, name))
        yield copy
    finally:
        for name, value in replaced.items():
            setattr(module, name, value)


def _segments() -> Iterator[tuple[tuple[int, ...], tuple[int, ...]]]:
    for dimension, reach in ((1, 12), (2, 6), (3, 4)):
        for q in itertools.product(range(-reach, reach + 1), repeat=dimension):
            for start in (0, 1):
                yield (start,) * dimension, tuple(start + x for x in q)


def _calls(plant: Plant) -> Iterator[tuple[str, tuple, dict]]:
    """Calls on which the planted module is compared with the module: small lines, every
    policy (``change_points``: every axis with ``n < 14``; the walk's modules: small walks,
    every corner policy), and the plant's own case."""
    walks = plant.module in WALK_USERS or plant.module == "voxline.reference.amanatides_woo"
    if plant.wrong_on is not None:
        function, arguments, *policy = plant.wrong_on
        key = "corners" if walks else "ties"
        yield function, arguments, ({key: policy[0]} if policy else {})
    if walks:
        for p, q in _segments():
            for corners in CORNERS:
                yield "walk", (p, q), {"corners": corners}
        return
    if plant.module == "voxline.fast.spans":
        for n in range(2, 14):
            for e in range(1, n):
                for ties in TIES:
                    for reflected, parity in itertools.product((False, True), (0, 1)):
                        yield "change_points", (n, e, ties, reflected, parity), {}
        return
    for p, q in _segments():
        for ties in TIES:
            yield "line", (p, q), {"ties": ties}


def wrong_somewhere(plant: Plant) -> bool:
    """Whether the planted module gives another result than the module on some call of
    :func:`_calls` (``line`` of ``spec.inputs`` is ``spec.line``'s, planted in place)."""
    module = importlib.import_module(plant.module)
    copy = mutant(plant)
    if plant.module in WALK_USERS:
        module = importlib.import_module("voxline.spec.walk")
        with planted(plant):
            copy = _fresh("voxline.spec.walk")
    for function, arguments, keywords in _calls(plant):
        if plant.module == "voxline.spec.inputs" and function == "line":
            with planted(plant):
                spec_line = importlib.import_module("voxline.spec.line")
                planted_value = _run(spec_line, "line", arguments, keywords)
            value = _run(spec_line, "line", arguments, keywords)
        else:
            planted_value = _run(copy, function, arguments, keywords)
            value = _run(module, function, arguments, keywords)
        if planted_value != value:
            return True
    return False


def _fresh(name: str) -> types.ModuleType:
    """A new copy of module ``name`` executed from its unchanged text (it imports by name
    what its imports' modules hold now)."""
    module = importlib.import_module(name)
    copy = types.ModuleType(f"{name}_fresh")
    copy.__package__ = module.__package__
    exec(compile(Path(str(module.__file__)).read_text(encoding="utf-8"), str(module.__file__),
                 "exec"), copy.__dict__)
    return copy


def _run(module: types.ModuleType, function: str, arguments: tuple, keywords: dict) -> object:
    try:
        return getattr(module, function)(*arguments, **keywords)
    except Exception as exc:  # noqa: BLE001 - a planted module may fail instead of answering
        return f"raised {type(exc).__name__}"


def texts(lemmas: tuple[Lemma, ...]) -> dict[str, str]:
    """Each lemma's query text as the code (planted or not) builds it now."""
    from . import runner

    return {lemma.name: runner.smt2_text(lemma, lemma.bound) for lemma in lemmas}


def verdicts(plant: Plant, lemmas: tuple[Lemma, ...]) -> dict[str, str]:
    """z3's verdict, under ``plant``, on each lemma whose query text the plant changes.

    The lemmas whose text stays byte for byte the same are left out: their
    verdict is the one the unplanted code gets.
    """
    from . import verify

    before = texts(lemmas)
    with planted(plant):
        after = texts(lemmas)
        return {lemma.name: verify.redecide(lemma, lemma.bound) for lemma in lemmas
                if after[lemma.name] != before[lemma.name]}
