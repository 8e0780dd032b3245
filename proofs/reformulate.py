"""Second formulations for cvc5 that are the same claim by construction, and their checks.

cvc5's nonlinear integer arithmetic gives up on some queries that z3 decides.
Each reformulation here changes the *form* of a query, never its claim, in one
of the ways :data:`voxline.proofs.lemma.REFORMULATIONS` lists:

- :func:`named`: every product of two non-constant terms becomes a fresh
  integer ``m<k>`` with the hypothesis ``m<k> == x*y``; :func:`unname` substitutes
  the definitions back and must give the original assertions, term for term;
- :func:`restricted`: a refutation with extra hypotheses; its assertions
  contain the original ones, so its model is a counterexample to the original
  claim (:func:`contains` checks the inclusion).

The ``candidate`` kind (a supplied quotient checked in the claim) is built by the
lemma modules themselves, since the candidate is specific to each claim.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import z3

from .lemma import Query


def is_product(term: z3.ExprRef) -> bool:
    """Whether ``term`` is ``x*y`` with neither factor a numeral (a nonlinear product)."""
    return (z3.is_mul(term) and term.num_args() == 2
            and not any(z3.is_int_value(a) for a in term.children()))


def is_remainder(term: z3.ExprRef) -> bool:
    """Whether ``term`` is ``x mod k`` (SMT-LIB ``mod``, z3's ``%`` on integers)."""
    return z3.is_mod(term)


def named(query: Query, prefix: str = "m", what: Callable[[z3.ExprRef], bool] = is_product
          ) -> Query:
    """``query`` with each subterm ``what`` selects named ``<prefix><k>``, ``<prefix><k> == term``.

    By default the nonlinear products ``x*y``; :func:`is_remainder` names the
    ``x mod k`` terms instead.

    Products are named innermost first, in the order a depth-first walk of the
    assertions meets them, so the text is deterministic; a product met twice
    gets one name. The definitions come first among the hypotheses; the claim
    keeps its place as the last assertion (negated).
    """
    names: dict[int, z3.ArithRef] = {}
    definitions: list[z3.BoolRef] = []
    done: dict[int, z3.ExprRef] = {}

    def walk(term: z3.ExprRef) -> z3.ExprRef:
        key = term.get_id()
        if key in done:
            return done[key]
        children = [walk(c) for c in term.children()]
        rebuilt = term.decl()(*children) if children else term
        if what(rebuilt):
            product_key = rebuilt.get_id()
            if product_key not in names:
                fresh = z3.Int(f"{prefix}{len(names) + 1}")
                names[product_key] = fresh
                definitions.append(fresh == rebuilt)
            rebuilt = names[product_key]
        done[key] = rebuilt
        return rebuilt

    hypotheses = [walk(h) for h in query.hypotheses]
    claim = walk(query.claim)
    return Query([*definitions, *hypotheses], claim, query.shown)


def definitions_of(query: Query, prefix: str = "m") -> list[tuple[z3.ArithRef, z3.ExprRef]]:
    """The ``(name, term)`` pairs of the leading ``name == term`` hypotheses of a named query."""
    pairs = []
    for fact in query.hypotheses:
        if not (z3.is_eq(fact) and z3.is_const(fact.arg(0))
                and str(fact.arg(0)).startswith(prefix)):
            break
        pairs.append((fact.arg(0), fact.arg(1)))
    return pairs


def unname(query: Query, prefix: str = "m") -> list[z3.BoolRef]:
    """The assertions of a :func:`named` query with every definition substituted back.

    Each name is replaced by its term fully expanded (a later definition may use
    earlier names), and the definition hypotheses are dropped.
    """
    pairs = definitions_of(query, prefix)
    rest = query.assertions[len(pairs):]
    expanded = _closed(pairs)
    return [z3.substitute(a, *expanded) for a in rest] if expanded else rest


def _closed(pairs: Sequence[tuple[z3.ArithRef, z3.ExprRef]]
            ) -> list[tuple[z3.ArithRef, z3.ExprRef]]:
    """Each name with its term fully expanded (no other name left inside it)."""
    expanded: list[tuple[z3.ArithRef, z3.ExprRef]] = []
    for name, term in pairs:
        expanded.append((name, z3.substitute(term, *expanded) if expanded else term))
    return expanded


def same_assertions(left: Sequence[z3.BoolRef], right: Sequence[z3.BoolRef]) -> bool:
    """Whether two assertion lists are the same terms, one for one, in order."""
    return len(left) == len(right) and all(a.eq(b) for a, b in zip(left, right, strict=True))


def restricted(query: Query, extra: Sequence[z3.BoolRef]) -> Query:
    """``query`` with the hypotheses ``extra`` added (for a refutation: a narrower search)."""
    return Query([*query.hypotheses, *extra], query.claim, query.shown)


def contains(original: Query, narrower: Query) -> bool:
    """Whether every assertion of ``original`` is one of ``narrower``'s, the negated claim last."""
    wide, narrow = original.assertions, narrower.assertions
    return (narrow[-1].eq(wide[-1])
            and all(any(a.eq(b) for b in narrow[:-1]) for a in wide[:-1]))


def problem(kind: str, original: Query, form: Query) -> str | None:
    """Why ``form`` is not the same claim as ``original`` by its kind's rule (None: it is).

    ``named``: substituting the definitions back gives the original assertions;
    ``restricted``: every original assertion is in ``form``, the negated claim
    last; ``relogic``: the same assertions. ``candidate`` has no syntactic
    check: it rests on ``divmod-unique``.
    """
    if kind == "named" and not same_assertions(unname(form), original.assertions):
        return "substituting the named definitions back does not give the original query"
    if kind == "restricted" and not contains(original, form):
        return "the restricted query does not contain every original assertion"
    if kind == "relogic" and not same_assertions(form.assertions, original.assertions):
        return "the assertions differ from the original query's"
    return None
