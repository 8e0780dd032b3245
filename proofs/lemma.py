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
    """The assertions of one check and the terms a counterexample shows."""

    assertions: Sequence[z3.BoolRef]
    #: label -> term, evaluated in the model of a ``sat`` answer
    shown: dict[str, z3.ExprRef] = field(default_factory=dict)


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
    ties_to: str = "model: voxline.proofs.model.spec_y (tested against voxline.spec)"

    def __post_init__(self) -> None:
        if self.expected not in ("unsat", "sat"):
            raise ValueError(f"expected must be 'unsat' or 'sat', got {self.expected!r}")


def negate(claim: z3.BoolRef) -> z3.BoolRef:
    """The assertion that looks for a counterexample to ``claim``."""
    return z3.Not(claim)
