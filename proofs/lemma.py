"""What a lemma is: a claim in words, a query whose verdict decides it, the verdict expected.

A theorem is checked by asserting its hypotheses and the *negation* of its
conclusion: ``unsat`` means no counterexample exists, so the claim holds. A
refutation asserts the claim's negation the same way and expects ``sat``: the
model is the counterexample.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import z3

#: The verdicts a query can have, as z3 prints them.
VERDICTS = ("unsat", "sat", "unknown")


@dataclass(frozen=True)
class Query:
    """One check: hypotheses, the claim, and the terms a counterexample shows.

    The solver is given ``hypotheses`` and ``(not claim)`` as the last
    assertion (:attr:`assertions`): the one source of the negated goal, which
    the record also renders and the tests compare with the ``.smt2`` text.
    """

    hypotheses: Sequence[z3.BoolRef]
    claim: z3.BoolRef
    #: label -> term, evaluated in the model of a ``sat`` answer
    shown: dict[str, z3.ExprRef] = field(default_factory=dict)

    @property
    def assertions(self) -> list[z3.BoolRef]:
        """What the solver is given: the hypotheses, then the negated claim."""
        return [*self.hypotheses, negate(self.claim)]


#: How a cvc5 formulation is the same claim as the original query.
REFORMULATIONS = {
    "named": "the original query with auxiliary variables, each defined by one equality "
    "(m == term); substituting the definitions back gives the original assertions "
    "(tests/test_proofs_cvc5.py checks it term by term)",
    "candidate": "the original query with a division supplied as a candidate quotient "
    "whose definition is part of the claim; Euclidean division is unique (divmod-unique), "
    "so the candidate is the quotient the original query leaves free",
    "restricted": "a refutation: the original assertions plus extra hypotheses, so a model "
    "of it (cvc5's counterexample) is a model of the original query",
    "relogic": "the original assertions unchanged; only the declared logic differs (ALL "
    "instead of QF_NIA), which changes cvc5's configuration, not the claim",
}


@dataclass(frozen=True)
class Reformulation:
    """A query for cvc5 that states the same claim as a lemma's original query.

    ``kind`` is one of :data:`REFORMULATIONS` (what makes it the same claim);
    ``note`` says what was changed and why cvc5 needed it; ``logic``, when
    set, is the logic the file declares instead of the lemma's (any kind may
    set it: a logic that contains the lemma's changes no claim).
    """

    build: Callable[[int | None], Query]
    kind: str
    note: str
    logic: str | None = None

    def __post_init__(self) -> None:
        if self.kind not in REFORMULATIONS:
            raise ValueError(f"kind must be one of {', '.join(REFORMULATIONS)}, "
                             f"got {self.kind!r}")


@dataclass(frozen=True)
class Lemma:
    """One machine-checked claim and everything its record must say about it."""

    name: str
    group: str
    #: the claim in words (what ``unsat`` establishes, or what ``sat`` refutes)
    statement: str
    #: the claim in mathematical notation
    formula: str
    policy: str
    expected: str
    #: ``build(bound)`` -> the query; ``bound`` adds ``u <= bound`` when not None
    build: Callable[[int | None], Query]
    #: the bound of the committed artifact; None = unbounded (all integers)
    bound: int | None = None
    #: z3's resource budget (``rlimit``) for this lemma's files (None: ``runner.Z3_RLIMIT``)
    z3_rlimit: int | None = None
    #: how the claim about world coordinates follows from this one
    world: str = ""
    #: where the query's functions come from: the model, or the code itself
    ties_to: str = ""
    #: the SMT-LIB logic the file declares
    logic: str = "QF_NIA"
    #: cvc5's part (it decides every file): "run" (verdict recorded, may be
    #: ``unknown``) or "required" (must give the expected verdict; ``make test``
    #: checks it)
    cvc5: str = "run"
    #: a second formulation of the same claim for cvc5, when the original is out
    #: of its reach (written beside it as ``NAME.cvc5.smt2``; z3 decides it too)
    cvc5_form: Reformulation | None = None
    #: cvc5's resource budget for this lemma's files (None: ``cvc5_check.RLIMIT``)
    cvc5_rlimit: int | None = None
    #: the z3 tactic that decides the text (None: z3's default solver for the logic)
    tactic: str | None = None

    def __post_init__(self) -> None:
        if not self.ties_to:
            raise ValueError(f"lemma {self.name}: ties_to must name what the query evaluates")
        if self.cvc5 not in ("run", "required"):
            raise ValueError(f"cvc5 must be 'run' or 'required', got {self.cvc5!r}")
        if self.expected not in ("unsat", "sat"):
            raise ValueError(f"expected must be 'unsat' or 'sat', got {self.expected!r}")
        if self.cvc5_form is not None and self.cvc5_form.kind == "restricted" \
                and self.expected != "sat":
            # extra hypotheses narrow the search: sound for finding a counterexample,
            # but an unsat on the narrowed query would be a bounded claim
            raise ValueError(f"lemma {self.name}: a 'restricted' cvc5 form can only back a "
                             f"refutation (expected 'sat'), got expected {self.expected!r}")


def negate(claim: z3.BoolRef) -> z3.BoolRef:
    """The assertion that looks for a counterexample to ``claim``."""
    return z3.Not(claim)
