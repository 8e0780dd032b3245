"""Group 5d: the loops of ``fast.spans.change_points``, by induction on ``y``.

``change_points`` runs a double-step loop, then a single-step loop, then (odd
``e``) places the middle increment. Both loops keep one invariant at their
head, H(y), stated at a free index ``k`` of the list ``c`` (``0 <= k < e`` or
not)::

    0 <= y <= half,  S(y) for (q, rem)                       # half = e // 2
    k written  <=>  0 <= k < y  or  e - y <= k < e
    k written  =>  c[k] was written once, with the spec's change point c_k
    otherwise  =>  c[k] was never written

The queries run the code's own loop pieces on z3 terms:
:func:`~voxline.fast.spans.double_pass`, :func:`~voxline.fast.spans.single_pass`,
:func:`~voxline.fast.spans.place_middle` and the guards
:func:`~voxline.fast.spans.doubles_left`, :func:`~voxline.fast.spans.singles_left`,
:func:`~voxline.fast.spans.has_middle` (and through them ``place``, ``up``,
``tie_up``, ``change_point``, ``mirror``, ``double_step``, ``span_step``). The
list is seen at the index ``k`` only: each ``write(index, value)`` of the code
becomes "if ``index == k``, the cell at ``k`` holds ``value`` and its count
goes up by one" (:class:`Cell`). A claim proved for a free ``k`` holds for
every index, because the cell at ``k`` depends only on the writes to ``k``.

- ``fast-loop-start-<policy>``: ``first_state`` with nothing written gives
  H(0); H(y) and not ``doubles_left`` => ``y >= half - 1`` (the hand-over: the
  single-step loop starts from H(y), the same predicate, and runs at most once);
- ``fast-loop-double-<policy>``: under ``doubles_left``, ``double_pass`` from
  S(y) leaves the state and the cell of two ``single_pass`` turns, both under
  ``singles_left``: so H(y) => H(y + 2) by ``fast-loop-single`` twice. (Stated
  directly, "H(y) => H(y + 2) after ``double_pass``" was also ``unsat`` for the
  five policies tried, in 2-17 s each under load: too slow for every ``make test``.)
- ``fast-loop-single-<policy>``: H(y) and ``singles_left`` => H(y + 1) after
  ``single_pass`` (with ``double=False`` this loop starts from H(0) above);
- ``fast-loop-exit-<policy>``: H(y) and not ``singles_left`` => ``y == half``,
  and after the middle (``place_middle`` when ``has_middle``) every index
  ``0 <= k < e`` was written exactly once, with ``c_k``, and no other index
  was written;
- ``fast-count-<policy>``: the spec's change point ``c_y`` is ``<= j`` exactly
  when ``y < Y(j)``, so ``#{y : c_y <= j} = Y(j)``: the value ``pure.axis_row``
  repeats over the runs.

- ``fast-loop-control``: the control flow, ``spans.next_action``, evaluated on
  z3 terms: which piece runs after which, under which guard, and that a variant
  falls at every turn (so ``fill``'s loop stops). With it the four lemmas above
  cover every turn ``fill`` can take: a double pass (``fast-loop-double``, then
  ``fast-loop-single`` twice), a single pass, the middle or the stop
  (``fast-loop-exit``'s two branches).

The bodies are read from ``spans.ACTIONS``, the table ``fill`` dispatches on,
and the guards and the order from ``spans.next_action``, so the lemmas are about
the code's pairing and order. What is left to the reader is the induction
principle itself (a property kept by each turn of a loop holds at its exit) and
``fill``'s four statements (start from ``first_state``, ``while action !=
DONE``, the dispatch ``ACTIONS[action](...)``, the next ``next_action``),
covered by ``tests/test_fast_spans.py`` and the differential tests.
"""

from __future__ import annotations

from collections.abc import Callable

import z3
from voxline.fast import spans
from voxline.spec import TIES

from . import fast
from .lemma import Lemma, Query
from .model import FRAME, Axis, axis, frame, frame_y
from .symbolic import evaluate

GROUP = "5d fast loop"
CODE = ("code: voxline.fast.spans double_pass, single_pass, place_middle and the guards "
        "doubles_left, singles_left, has_middle evaluated on z3 terms, against " + FRAME)
HEAD = ("H(y): 0 <= y <= half, S(y), and c[k] written once with c_k iff k < y or k >= v - y, "
        "else never written")


class Cell:
    """What the writes of ``change_points`` leave at one free index ``k`` of ``c``."""

    def __init__(self, k: z3.ArithRef, value: z3.ArithRef, count: z3.ArithRef,
                 tag: str = "") -> None:
        self.k, self.value, self.count, self.tag = k, value, count, tag
        #: ``w<i> == value`` for the i-th write: the values are named, so the cell's
        #: choice of value is over constants (z3 decides that far faster)
        self.names: list[z3.BoolRef] = []

    def write(self, index: z3.ArithRef, value: z3.ArithRef) -> None:
        """``c[index] = value``, as seen at ``k``: the code's ``write``."""
        name = z3.Int(f"w{self.tag}{len(self.names)}")
        self.names.append(name == value)
        hit = index == self.k
        self.value = z3.If(hit, name, self.value)
        self.count = z3.If(hit, self.count + 1, self.count)

    def when(self, condition: z3.BoolRef, body: Callable[[Cell], None]) -> None:
        """``if condition: body(write)``: the cell after ``body`` if it ran, else unchanged."""
        value, count = self.value, self.count
        body(self)
        self.value = z3.If(condition, self.value, value)
        self.count = z3.If(condition, self.count, count)


def span_axis(policy: str, ax: Axis) -> tuple[spans.SpanAxis, list[z3.BoolRef]]:
    """``spans.span_axis(u, v, policy, reflected, p_k % 2)`` evaluated on z3 terms, and the
    definitions of its divisions (``increments``'; ``half = v // 2`` is SMT-LIB ``div`` by 2).
    """
    parity = z3.If(ax.p_odd, z3.IntVal(1), z3.IntVal(0))
    axis_terms, run = evaluate(spans.span_axis, ax.u, ax.v, policy, ax.reflected, parity,
                               plan=fast.INCREMENTS)
    return axis_terms, run.hypotheses


def written(k: z3.ArithRef, y: z3.ArithRef, v: z3.ArithRef) -> z3.BoolRef:
    """Whether H(y) has index ``k`` written: ``k < y`` or ``k >= v - y`` (within ``0 .. v-1``)."""
    return z3.Or(z3.And(0 <= k, k < y), z3.And(v - y <= k, k < v))


def spec_cell(tag: str, policy: str, cell: Cell, ax: Axis, holds: z3.BoolRef
              ) -> tuple[z3.BoolRef, list[z3.BoolRef]]:
    """``(claim, definitions)``: written once with ``c_k`` when ``holds``, else never written.

    The cell's value is named ``c_<tag>`` (defined equal to it), so the spec's
    rounding multiplies a constant, not the nested choice of the writes.
    """
    value = z3.Int(f"c_{tag}")
    point, definitions = fast.is_change_point(tag, policy, value, cell.k, ax)
    claim = z3.If(holds, z3.And(cell.count == 1, point), cell.count == 0)
    return claim, [value == cell.value, *definitions]


def head(tag: str, policy: str, sa: spans.SpanAxis, ax: Axis, y: z3.ArithRef,
         q: z3.ArithRef, rem: z3.ArithRef, cell: Cell) -> tuple[z3.BoolRef, list[z3.BoolRef]]:
    """``(H(y), definitions)``: the loop-head invariant at the cell's index."""
    cells, definitions = spec_cell(tag, policy, cell, ax, written(cell.k, y, ax.v))
    return z3.And(0 <= y, y <= sa.half, fast.invariant(q, rem, y, ax), cells), definitions


def _setting(policy: str, bound: int | None):
    ax = axis()
    sa, facts = span_axis(policy, ax)
    k, y, q, rem = z3.Int("k"), z3.Int("y"), z3.Int("q"), z3.Int("rem")
    cell = Cell(k, z3.Int("value"), z3.Int("count"))
    before, definitions = head("old", policy, sa, ax, y, q, rem, cell)
    hypotheses = [*frame(ax, bound), ax.v >= 1, ax.v <= ax.u - 1, *facts, *definitions, before]
    shown = {"u": ax.u, "v": ax.v, "half": sa.half, "k": k, "y": y, "q": q, "rem": rem,
             "reflected": ax.reflected, "p_odd": ax.p_odd}
    return ax, sa, (k, y, q, rem), cell, hypotheses, shown


def loop_start(policy: str, bound: int | None) -> Query:
    """Counterexamples to "H(0) at the start; when ``doubles_left`` fails, ``y >= half - 1``"."""
    ax, sa, (k, y, _, _), _, hypotheses, shown = _setting(policy, bound)
    start = Cell(k, z3.IntVal(0), z3.IntVal(0))  # c = [0] * e: nothing written yet
    (q0, rem0), def_start = fast.first_state(ax)
    initial, def_initial = head("initial", policy, sa, ax, z3.IntVal(0), q0, rem0, start)
    hand_over = z3.Implies(z3.Not(spans.doubles_left(sa, y)), y >= sa.half - 1)
    return Query([*hypotheses, *def_start, *def_initial], z3.And(initial, hand_over), shown)


def double_loop(policy: str, bound: int | None) -> Query:
    """Counterexamples to "under ``doubles_left``, ``double_pass`` is two ``single_pass`` turns".

    From S(y) and any cell: the same state ``y + 2`` and the same writes at
    ``k``, and both single turns run under ``singles_left``. With
    ``fast-loop-single`` twice, ``double_pass`` takes H(y) to H(y + 2).
    """
    ax = axis()
    sa, facts = span_axis(policy, ax)
    k, y, q, rem = z3.Int("k"), z3.Int("y"), z3.Int("q"), z3.Int("rem")
    value, count = z3.Int("value"), z3.Int("count")
    double, single = Cell(k, value, count, "d"), Cell(k, value, count, "s")
    double_body, single_body = spans.ACTIONS[spans.DOUBLE], spans.ACTIONS[spans.SINGLE]
    single_guard = spans.singles_left
    guard = spans.doubles_left(sa, y)
    after_double = double_body(sa, y, q, rem, double.write)
    y1, q1, rem1 = single_body(sa, y, q, rem, single.write)
    after_two = single_body(sa, y1, q1, rem1, single.write)
    same = [a == b for a, b in zip(after_double, after_two, strict=True)]
    claim = z3.And(single_guard(sa, y), single_guard(sa, y1), *same,
                   double.value == single.value, double.count == single.count)
    hypotheses = [*frame(ax, bound), ax.v >= 1, ax.v <= ax.u - 1, *facts, 0 <= y,
                  fast.invariant(q, rem, y, ax), guard, *double.names, *single.names]
    return Query(hypotheses, claim,
                 {"u": ax.u, "v": ax.v, "half": sa.half, "k": k, "y": y, "q": q, "rem": rem,
                  "c[k] after double_pass": double.value, "after two single_pass": single.value})


def single_loop(policy: str, bound: int | None) -> Query:
    """Counterexamples to "H(y) and ``singles_left`` => H(y + 1) after ``single_pass``"."""
    ax, sa, (_, y, q, rem), cell, hypotheses, shown = _setting(policy, bound)
    guard = spans.singles_left(sa, y)
    single_body = spans.ACTIONS[spans.SINGLE]
    y1, q1, rem1 = single_body(sa, y, q, rem, cell.write)
    after, def_after = head("new", policy, sa, ax, y1, q1, rem1, cell)
    return Query([*hypotheses, guard, *cell.names, *def_after], after,
                 {**shown, "c[k] after": cell.value, "writes to k": cell.count})


def loop_exit(policy: str, bound: int | None) -> Query:
    """Counterexamples to "at the exit ``y == half``; after the middle every index once, c_k"."""
    ax, sa, (k, y, q, rem), cell, hypotheses, shown = _setting(policy, bound)
    guard = spans.singles_left(sa, y)  # the single-step loop's guard: its exit
    middle = spans.ACTIONS[spans.MIDDLE]
    cell.when(spans.has_middle(sa), lambda c: middle(sa, y, q, rem, c.write))
    done, def_done = spec_cell("final", policy, cell, ax, z3.And(0 <= k, k < ax.v))
    return Query([*hypotheses, z3.Not(guard), *cell.names, *def_done], z3.And(y == sa.half, done),
                 {**shown, "c[k] at the end": cell.value, "writes to k": cell.count})


def measure(sa: spans.SpanAxis, stage: z3.ArithRef, y: z3.ArithRef) -> z3.ArithRef:
    """The variant of ``fill``'s loop: ``2 (half - y) + 1`` in a loop stage, 0 after the middle."""
    return z3.If(stage == spans.MIDDLE, z3.IntVal(0), 2 * (sa.half - y) + 1)


def control(bound: int | None) -> Query:
    """Counterexamples to "``next_action`` runs each piece under its guard, and stops".

    ``fill``'s control flow evaluated on z3 terms: from any stage it can be in (a
    loop stage with ``0 <= y <= half``, or the middle with ``y = half``) the action
    is one of the four; a double pass only under ``doubles_left``, a single pass only
    under ``singles_left`` (the hypotheses of ``fast-loop-double``/``-single``); the
    middle and ``DONE`` only from the exit of the loops, the middle exactly when
    ``has_middle`` (``fast-loop-exit``'s two branches), or ``DONE`` after the middle;
    the body ``ACTIONS[action]`` re-establishes the stage's range of ``y`` and lowers
    :func:`measure`, which stays >= 0, so the loop stops. Both starts
    (``first_stage(True)``, ``first_stage(False)`` at ``y = 0``) are loop stages.
    The tie policy is not read (``next_action`` and the guards do not depend on it).
    """
    ax = axis()
    sa, facts = span_axis("symmetric", ax)
    stage, y, q, rem = z3.Int("stage"), z3.Int("y"), z3.Int("q"), z3.Int("rem")
    action = spans.next_action(sa, stage, y)
    loop_stage = z3.Or(stage == spans.DOUBLE, stage == spans.SINGLE)
    in_range = z3.If(loop_stage, z3.And(0 <= y, y <= sa.half),
                     z3.And(stage == spans.MIDDLE, y == sa.half))

    def after(number: int) -> z3.ArithRef:  # y after ACTIONS[number] (the writes are not read)
        return spans.ACTIONS[number](sa, y, q, rem, lambda index, value: None)[0]

    y_next = z3.If(action == spans.DOUBLE, after(spans.DOUBLE),
                   z3.If(action == spans.SINGLE, after(spans.SINGLE), after(spans.MIDDLE)))
    singles, middle = spans.singles_left(sa, y), spans.has_middle(sa)
    starts = [spans.first_stage(double) for double in (True, False)]
    claim = z3.And(
        *(z3.Or(start == spans.DOUBLE, start == spans.SINGLE) for start in starts),
        z3.Or(*(action == a for a in (spans.DOUBLE, spans.SINGLE, spans.MIDDLE, spans.DONE))),
        z3.Implies(action == spans.DOUBLE, spans.doubles_left(sa, y)),
        z3.Implies(action == spans.SINGLE, singles),
        z3.Implies(action == spans.MIDDLE, z3.And(loop_stage, z3.Not(singles), middle)),
        z3.Implies(action == spans.DONE, z3.Or(stage == spans.MIDDLE,
                                               z3.And(z3.Not(singles), z3.Not(middle)))),
        z3.Implies(action != spans.DONE, z3.And(
            z3.If(action == spans.MIDDLE, y_next == sa.half,
                  z3.And(0 <= y_next, y_next <= sa.half)),
            measure(sa, action, y_next) < measure(sa, stage, y),
            measure(sa, action, y_next) >= 0)),
    )
    hypotheses = [*frame(ax, bound), ax.v >= 1, ax.v <= ax.u - 1, *facts, in_range]
    return Query(hypotheses, claim, {"u": ax.u, "v": ax.v, "half": sa.half, "stage": stage,
                                     "y": y, "action": action, "y after": y_next})


def count(policy: str, bound: int | None) -> Query:
    """Counterexamples to "the change point ``c_y`` is at most ``j`` exactly when ``y < Y(j)``".

    Summed over ``0 <= y < v``: ``#{y : c_y <= j} = #{y : y < Y(j)} = Y(j)``.
    """
    ax = axis()
    j, y, c = z3.Int("j"), z3.Int("y"), z3.Int("c")
    y_j, def_j = frame_y("j", policy, j, ax)
    point, def_point = fast.is_change_point("c", policy, c, y, ax)
    hypotheses = [*frame(ax, bound), ax.v >= 1, 0 <= j, j <= ax.u, 0 <= y, y <= ax.v - 1,
                  *def_j, *def_point, point]
    return Query(hypotheses, (c <= j) == (y < y_j),
                 {"u": ax.u, "v": ax.v, "j": j, "Y(j)": y_j, "y": y, "c_y": c})


WORLD = fast.WORLD


def _lemma(name: str, policy: str, build, statement: str, formula: str,
           ties_to: str = CODE) -> Lemma:
    return Lemma(name=f"{name}-{policy}", group=GROUP, statement=f"{policy} policy: {statement}",
                 formula=formula, policy=policy, expected="unsat",
                 build=lambda bound: build(policy, bound), world=WORLD, ties_to=ties_to)


CONTROL = ("code: voxline.fast.spans next_action (the control flow of fill, which "
           "change_points runs), first_stage, the guards doubles_left, singles_left, "
           "has_middle and the y of each ACTIONS body, evaluated on z3 terms; the spec's "
           "change points enter through the lemmas whose hypotheses it supplies "
           "(fast-loop-double, -single, -exit)")

LEMMAS = (
    Lemma(name="fast-loop-control", group=GROUP,
          statement="change_points' control flow (fill's next_action) runs a double pass only "
          "under doubles_left, a single pass only under singles_left, the middle only at the "
          "loops' exit with has_middle, stops (DONE) only after the middle or at the exit "
          "without one, keeps 0 <= y <= half (y = half after the middle) and lowers a variant "
          ">= 0 at every turn; both starts are loop stages",
          formula="stage in {DOUBLE, SINGLE} with 0 <= y <= half, or MIDDLE with y = half; "
          "a = next_action(stage, y) => a = DOUBLE -> y + 1 < half; a = SINGLE -> y < half; "
          "a = MIDDLE -> stage != MIDDLE, y >= half, v odd; a = DONE -> stage = MIDDLE or "
          "(y >= half, v even); a != DONE -> y' in range, 0 <= m(a, y') < m(stage, y), "
          "m = 2(half - y) + 1 (0 after the middle)",
          policy="any", expected="unsat", build=control, world=fast.WORLD, ties_to=CONTROL),
    *(_lemma("fast-loop-start", p, loop_start,
             "change_points' loops start from their head invariant H: first_state with "
             "nothing written gives H(0); when doubles_left fails, y >= half - 1 (the "
             "hand-over: the single-step loop starts from the same H(y) and runs at most once)",
             f"{HEAD}; H(0) for (first_state, c = [0]*v); H(y), not y + 1 < half => "
             "y >= half - 1") for p in TIES),
    *(_lemma("fast-loop-double", p, double_loop,
             "change_points' double-step loop keeps its head invariant H: under doubles_left, "
             "double_pass from S(y) gives the state and the writes (at every index) of two "
             "single_pass turns, each under singles_left; with fast-loop-single twice, "
             "double_pass takes H(y) to H(y+2)",
             "S(y), y + 1 < half => y < half, y + 1 < half, double_pass(y) = "
             "single_pass(single_pass(y)) (state and c[k] with its write count)")
      for p in TIES),
    *(_lemma("fast-loop-single", p, single_loop,
             "change_points' single-step loop keeps its head invariant H: under singles_left, "
             "single_pass takes H(y) to H(y+1)",
             f"{HEAD}; H(y), y < half => H(y+1) after single_pass") for p in TIES),
    *(_lemma("fast-loop-exit", p, loop_exit,
             "when change_points' single-step loop stops, y = v // 2, and after the odd middle "
             "(place_middle when has_middle) every index 0 <= k < v of c was written exactly "
             "once, with the spec's change point c_k, and no other index was written",
             f"{HEAD}; H(y), not y < half => y = half, and after `if has_middle: "
             "place_middle`: 0 <= k < v => c[k] written once with c_k; else never written")
      for p in TIES),
    *(_lemma("fast-count", p, count,
             "the spec's change point c_y of increment y (0 <= y < v) is at most j exactly "
             "when y < Y(j): so #{y : c_y <= j} = Y(j), the value pure.axis_row repeats "
             "over the runs of the change points",
             "Y(c_y - 1) = y, Y(c_y) = y + 1, 0 <= j <= u  =>  (c_y <= j <=> y < Y(j))",
             ties_to=FRAME) for p in TIES),
)
