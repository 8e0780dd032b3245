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
    timeout_s: float = 120.0
    #: how the claim about world coordinates follows from this one
    world: str = ""
    #: where the query's functions come from: the model, or the code itself
    ties_to: str = ""
    #: the SMT-LIB logic the file declares
    logic: str = "QF_NIA"
    #: cvc5's part: "no" (not run), "run" (verdict recorded, may be unknown) or
    #: "required" (must give the expected verdict; ``make test`` checks it)
    cvc5: str = "no"
    #: the z3 tactic that decides the text (None: z3's default solver for the logic)
    tactic: str | None = None

    def __post_init__(self) -> None:
        if not self.ties_to:
            raise ValueError(f"lemma {self.name}: ties_to must name what the query evaluates")
        if self.cvc5 not in ("no", "run", "required"):
            raise ValueError(f"cvc5 must be 'no', 'run' or 'required', got {self.cvc5!r}")
        if self.expected not in ("unsat", "sat"):
            raise ValueError(f"expected must be 'unsat' or 'sat', got {self.expected!r}")


def negate(claim: z3.BoolRef) -> z3.BoolRef:
    """The assertion that looks for a counterexample to ``claim``."""
    return z3.Not(claim)
