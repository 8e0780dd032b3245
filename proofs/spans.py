"""Group 4: the lengths of the runs of constant ``Y`` (the paper's spans).

For ``v >= 1`` the value ``Y`` climbs from 0 to ``v`` in unit steps (group 3),
so it has ``v`` change points ``c_1 < ... < c_v``, ``c_k`` the first step with
``Y = k``. The run of value ``k`` is ``[c_k, c_{k+1} - 1]``; the first run has
length ``c_1``, the last ``u + 1 - c_v``. A query fixes a change point by
``Y(c - 1) == k - 1`` and ``Y(c) == k``, which by connectivity is exactly the
first step with value ``k``.

With ``f = floor(u/v)`` and ``g = ceil(u/v)``:

- ``start``/``end``/``floor``/``ceil``: every interior run has length f or g;
- ``symmetric``: that naive statement is false (the tie direction flips at the
  middle). Corrected: an interior run of another length only occurs when
  ``v`` divides ``u``, has length ``u/v - 1``, and holds a step within 1 of
  ``u/2``; there is at most one;
- ``even``: the naive statement is false too. Corrected: other lengths only
  when ``v`` divides ``u``, and then ``u/v - 1`` or ``u/v + 1``;
- every policy: the first and the last run have a length ``F`` with
  ``u <= 2v*F <= u + 2v`` (``F`` is ``ceil(u/(2v))`` or, at a tie, one more).
"""

from __future__ import annotations

from collections.abc import Callable

import z3
from voxline.spec import TIES

from .lemma import Lemma, Query
from .model import FRAME, Axis, axis, frame, frame_y

GROUP = "4 span structure"
WORLD = ("Runs are counted along the driving axis; in world coordinates the run of "
         "value k on axis k' is the run of value p + s*k, with the same lengths: the "
         "reflection s = -1 renames values and keeps lengths.")


def change_point(tag: str, policy: str, c: z3.ArithRef, k: z3.ArithRef, ax: Axis
                 ) -> list[z3.BoolRef]:
    """Facts saying ``c`` is the change point ``c_k``: ``Y(c-1) = k-1``, ``Y(c) = k``."""
    before, def_before = frame_y(f"{tag}_before", policy, c - 1, ax)
    at, def_at = frame_y(f"{tag}_at", policy, c, ax)
    return [c >= 1, c <= ax.u, *def_before, *def_at, before == k - 1, at == k]


def _quotients(ax: Axis) -> tuple[z3.ArithRef, z3.ArithRef, list[z3.BoolRef]]:
    f, g = z3.Int("f"), z3.Int("g")
    facts = [ax.v * f <= ax.u, ax.u < ax.v * f + ax.v,  # f = floor(u/v)
             ax.u <= ax.v * g, ax.v * g - ax.v < ax.u]  # g = ceil(u/v)
    return f, g, facts


Claim = Callable[[z3.ArithRef, z3.ArithRef, z3.ArithRef, z3.ArithRef, z3.ArithRef, Axis],
                 z3.BoolRef]


def interior(policy: str, claim: Claim, bound: int | None) -> Query:
    """Counterexamples to ``claim(L, f, g, c_k, c_{k+1}, axis)`` for an interior run.

    The run of value ``k`` (``1 <= k <= v-1``) starts at ``c_k`` and has length
    ``L = c_{k+1} - c_k``.
    """
    ax = axis()
    k, c1, c2 = z3.Int("k"), z3.Int("c_k"), z3.Int("c_next")
    f, g, quotients = _quotients(ax)
    facts = [*frame(ax, bound), ax.v >= 1, k >= 1, k <= ax.v - 1, c1 < c2, *quotients,
             *change_point("k", policy, c1, k, ax),
             *change_point("next", policy, c2, k + 1, ax)]
    length = c2 - c1
    return Query(
        [*facts], claim(length, f, g, c1, c2, ax),
        {"u": ax.u, "v": ax.v, "reflected": ax.reflected, "p_odd": ax.p_odd, "k": k,
         "c_k": c1, "c_(k+1)": c2, "run length": length, "floor(u/v)": f, "ceil(u/v)": g},
    )


def naive(length: z3.ArithRef, f: z3.ArithRef, g: z3.ArithRef, *_: object) -> z3.BoolRef:
    """The naive statement: the run length is ``floor(u/v)`` or ``ceil(u/v)``."""
    return z3.Or(length == f, length == g)


def symmetric_claim(length: z3.ArithRef, f: z3.ArithRef, g: z3.ArithRef,
                    c1: z3.ArithRef, c2: z3.ArithRef, ax: Axis) -> z3.BoolRef:
    """Corrected for ``symmetric``: or ``v | u``, length ``u/v - 1``, a step within 1 of u/2."""
    short_at_middle = z3.And(ax.v * f == ax.u, length == f - 1,
                             2 * c1 <= ax.u + 2, 2 * (c2 - 1) >= ax.u - 2)
    return z3.Or(naive(length, f, g), short_at_middle)


def even_claim(length: z3.ArithRef, f: z3.ArithRef, g: z3.ArithRef,
               c1: z3.ArithRef, c2: z3.ArithRef, ax: Axis) -> z3.BoolRef:
    """Corrected for ``even``: or ``v | u`` and length ``u/v - 1`` or ``u/v + 1``."""
    off_by_one = z3.And(ax.v * f == ax.u, z3.Or(length == f - 1, length == f + 1))
    return z3.Or(naive(length, f, g), off_by_one)


def one_short_run(bound: int | None) -> Query:
    """Counterexamples to "``symmetric`` has at most one interior run of length u/v - 1"."""
    ax = axis()
    f, _, quotients = _quotients(ax)
    facts = [*frame(ax, bound), ax.v >= 1, ax.v * f == ax.u, *quotients]
    starts = []
    for run in ("a", "b"):
        k, c1, c2 = z3.Int(f"k_{run}"), z3.Int(f"c_{run}"), z3.Int(f"c_{run}_next")
        facts += [k >= 1, k <= ax.v - 1, c2 - c1 == f - 1,
                  *change_point(run, "symmetric", c1, k, ax),
                  *change_point(f"{run}_next", "symmetric", c2, k + 1, ax)]
        starts.append((k, c1))
    (ka, ca), (kb, cb) = starts
    return Query([*facts], ka == kb,
                 {"u": ax.u, "v": ax.v, "k_a": ka, "c_a": ca, "k_b": kb, "c_b": cb})


def end_runs(policy: str, bound: int | None) -> Query:
    """Counterexamples to ``u <= 2v*F <= u + 2v`` for the first and the last run."""
    ax = axis()
    first, last = z3.Int("c_1"), z3.Int("c_v")
    facts = [*frame(ax, bound), ax.v >= 1,
             *change_point("first", policy, first, z3.IntVal(1), ax),
             *change_point("last", policy, last, ax.v, ax)]

    def bounded(length: z3.ArithRef) -> z3.BoolRef:
        return z3.And(ax.u <= 2 * ax.v * length, 2 * ax.v * length <= ax.u + 2 * ax.v)

    first_len, last_len = first, ax.u + 1 - last
    return Query(
        [*facts], z3.And(bounded(first_len), bounded(last_len)),
        {"u": ax.u, "v": ax.v, "reflected": ax.reflected, "p_odd": ax.p_odd,
         "first run": first_len, "last run": last_len},
    )


def _interior_lemma(policy: str, name: str, claim: Claim, expected: str,
                    statement: str, formula: str) -> Lemma:
    return Lemma(name=name, group=GROUP, statement=statement, formula=formula,
                 policy=policy, expected=expected,
                 build=lambda bound: interior(policy, claim, bound), world=WORLD, ties_to=FRAME)


NAIVE = "interior run length L = c_(k+1) - c_k in {floor(u/v), ceil(u/v)}"

LEMMAS = (
    *(_interior_lemma(p, f"spans-interior-{p}", naive, "unsat",
                      f"{p} policy: every interior run has length floor(u/v) or ceil(u/v)",
                      f"forall 1 <= k <= v-1: {NAIVE}")
      for p in ("start", "end", "floor", "ceil")),
    _interior_lemma("symmetric", "spans-naive-symmetric", naive, "sat",
                    "REFUTED (kept as a record): symmetric policy: every interior run has "
                    "length floor(u/v) or ceil(u/v)",
                    f"exists u, v, k: not ({NAIVE})"),
    _interior_lemma("symmetric", "spans-interior-symmetric", symmetric_claim, "unsat",
                    "symmetric policy (corrected): every interior run has length floor(u/v) "
                    "or ceil(u/v), except when v divides u a run of length u/v - 1 that "
                    "holds a step i with |2i - u| <= 2",
                    f"{NAIVE} or (v | u and L = u/v - 1 and 2c_k <= u + 2 and "
                    "2(c_(k+1) - 1) >= u - 2)"),
    Lemma(name="spans-symmetric-one-short", group=GROUP,
          statement="symmetric policy: at most one interior run has length u/v - 1 "
          "(when v divides u)",
          formula="v | u and runs k_a, k_b both of length u/v - 1 => k_a = k_b",
          policy="symmetric", expected="unsat", build=one_short_run, world=WORLD, ties_to=FRAME),
    _interior_lemma("even", "spans-naive-even", naive, "sat",
                    "REFUTED (kept as a record): even policy: every interior run has "
                    "length floor(u/v) or ceil(u/v)",
                    f"exists u, v, k, p_odd: not ({NAIVE})"),
    _interior_lemma("even", "spans-interior-even", even_claim, "unsat",
                    "even policy (corrected): every interior run has length floor(u/v) or "
                    "ceil(u/v), or, when v divides u, u/v - 1 or u/v + 1",
                    f"{NAIVE} or (v | u and L in {{u/v - 1, u/v + 1}})"),
    *(Lemma(name=f"spans-ends-{p}", group=GROUP,
            statement=f"{p} policy: the first and the last run have a length F with "
            "u <= 2v*F <= u + 2v",
            formula="F in {c_1, u + 1 - c_v}: u/(2v) <= F <= u/(2v) + 1",
            policy=p, expected="unsat",
            build=lambda bound, p=p: end_runs(p, bound), world=WORLD, ties_to=FRAME)
      for p in TIES),
)
