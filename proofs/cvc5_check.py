"""A second solver: cvc5 decides the very ``.smt2`` text that z3 decided.

cvc5 (the Python package ``cvc5``, pinned in the ``proofs`` extra) parses the
file as it is, ``(set-logic ...)`` included, and answers ``sat``, ``unsat`` or
``unknown``. Its budget is a *resource* limit (``rlimit-per``), not a time
limit, so the verdict is the same on a fast and on a loaded machine and the
record it goes into stays reproducible. cvc5 is optional: without it the
verdict is ``not run`` and the reason says so.
"""

from __future__ import annotations

from importlib import metadata
from typing import Any

#: cvc5's resource budget per file: about 5 s for a group 1-2 lemma (they need
#: well under 1 % of it); the files it cannot decide come back ``unknown``.
RLIMIT = 3_000_000
#: a wall-clock safety net beside it (ms), for the rare phase the resource
#: count does not reach; a file that hits it is reported `unknown (TIMEOUT)`.
TLIMIT_MS = 30_000


def version() -> str | None:
    """The installed cvc5 package version, or None when cvc5 is missing."""
    try:
        return metadata.version("cvc5")
    except metadata.PackageNotFoundError:
        return None


def decide(text: str, rlimit: int = RLIMIT) -> tuple[str, str]:
    """``(verdict, reason)``: cvc5's answer to the SMT-LIB text, and why if ``unknown``."""
    import cvc5

    terms = cvc5.TermManager()
    solver = cvc5.Solver(terms)
    solver.setOption("rlimit-per", str(rlimit))
    solver.setOption("tlimit-per", str(TLIMIT_MS))
    symbols = cvc5.SymbolManager(terms)
    parser = cvc5.InputParser(solver, symbols)
    parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, text, "lemma")
    answer = ""
    while True:
        command = parser.nextCommand()
        if command.isNull():
            break
        out = command.invoke(solver, symbols).strip()
        if out:
            answer = out
    verdict, _, reason = answer.partition(" ")
    if verdict not in ("sat", "unsat", "unknown"):
        return "error", answer or "no answer"
    return verdict, reason.strip("()")


def run(text: str, rlimit: int = RLIMIT) -> dict[str, Any]:
    """The record's ``cvc5`` entry for ``text``: version, budget, verdict."""
    installed = version()
    if installed is None:
        return {"version": None, "rlimit_per": rlimit, "verdict": "not run",
                "reason": "cvc5 is not installed (pip install 'voxline[proofs]')"}
    verdict, reason = decide(text, rlimit)
    if verdict == "unknown":  # RESOURCEOUT or TIMEOUT: one reason, so records reproduce
        reason = f"budget exhausted (rlimit-per {rlimit} or tlimit-per {TLIMIT_MS} ms)"
    return {"version": installed, "rlimit_per": rlimit, "verdict": verdict,
            "reason": reason or None}
