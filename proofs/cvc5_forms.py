"""The lemmas of groups 3-6 that cvc5 decides only when their file declares the logic ALL.

cvc5 1.4.2 under ``(set-logic QF_NIA)`` runs out of its budget on these, and
decides them at once under ``(set-logic ALL)``: its QF_NIA configuration
handles ``mod`` and the integer reasoning around ties worse (it does not even
prove ``(v - y) mod 2`` parity facts there). Their cvc5 formulation is the
same query in the logic ALL (kind ``relogic``). The list comes from running
cvc5 on every group 0, 3-6 file in both logics with the same budget; the
group 1-2 lemmas set their formulations in their own modules.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable

from .lemma import Lemma, Reformulation

IN_LOGIC_ALL = frozenset({
    "nearest-symmetric", "nearest-floor", "nearest-ceil", "nearest-even",
    "connected-symmetric", "connected-start", "connected-even",
    "spans-ends-start", "spans-ends-even",
    "kaufman-loop-end", "fast-double-step",
})

NOTE = ("the same query, declared in the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its "
        "budget on it")


def with_forms(lemmas: Iterable[Lemma]) -> tuple[Lemma, ...]:
    """``lemmas``, each named in :data:`IN_LOGIC_ALL` given its ``relogic`` cvc5 formulation."""
    return tuple(
        dataclasses.replace(lemma, cvc5_form=Reformulation(lemma.build, "relogic", NOTE,
                                                           logic="ALL"))
        if lemma.name in IN_LOGIC_ALL and lemma.cvc5_form is None else lemma
        for lemma in lemmas)
