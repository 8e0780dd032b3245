"""A second solver: cvc5 decides the very ``.smt2`` text that z3 decided.

cvc5 (the Python package ``cvc5``, pinned in the ``proofs`` extra) parses the
file as it is, ``(set-logic ...)`` included, and answers ``sat``, ``unsat`` or
``unknown``. Its budget is a *resource* limit (``rlimit-per``), not a time
limit, so the verdict is the same on a fast and on a loaded machine and the
record it goes into stays reproducible. cvc5 is optional: without it the
verdict is ``not run`` and the reason says so.

cvc5's Python binding keeps the interpreter lock while it solves, so a solve
in the main process would leave ``voxline prove`` deaf to SIGTERM and Ctrl-C
until it returned (up to :data:`TLIMIT_MS`). :func:`run` therefore decides
each file in a child process and only waits for it; a stop signal ends the
wait at once and the child is killed. The child also carries the CPU-time
safety net (``RLIMIT_CPU``), so a loaded machine does not cut a verdict short.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import resource
import signal
import sys
from importlib import metadata
from multiprocessing.connection import Connection
from typing import Any

#: cvc5's resource budget per file (``rlimit-per``, counted in cvc5's resource
#: units, the same on every machine): what decides ``unknown``. The group 1-2
#: lemmas need at most about 150 000 (``symmetry``'s candidate form); a file
#: that needs more comes back ``unknown`` with the reason ``RESOURCEOUT``.
#: cvc5 spends 10 000 to 150 000 units a second, so an ``unknown`` costs 2 to 25 s.
RLIMIT = 250_000
#: the safety nets beside it, far above what the budget takes: CPU seconds of
#: the child process (what a loaded machine does not stretch), and wall-clock
#: milliseconds (cvc5's ``tlimit-per``) as the last resort. A file that hits
#: one is reported ``unknown`` with the reason ``CPULIMIT`` or ``TIMEOUT``,
#: which ``voxline prove`` flags: that verdict depends on the machine.
CPU_LIMIT_S = 120
TLIMIT_MS = 900_000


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


def _die_with(parent: int) -> None:
    """Make the kernel kill this child when ``parent`` ends (Linux ``PR_SET_PDEATHSIG``),
    however it ends: a parent that exits without running its ``finally`` (a stop
    signal's hard exit) must not leave a cvc5 run behind in its session."""
    if sys.platform != "linux":
        return
    import ctypes

    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL, 0, 0, 0)  # 1: PDEATHSIG
    if os.getppid() != parent:  # the parent ended before the request was made
        os._exit(1)


def _decide_into(conn: Connection, text: str, rlimit: int, parent: int) -> None:
    _die_with(parent)
    resource.setrlimit(resource.RLIMIT_CPU, (CPU_LIMIT_S, CPU_LIMIT_S + 5))
    conn.send(decide(text, rlimit))
    conn.close()


def decide_in_child(text: str, rlimit: int = RLIMIT) -> tuple[str, str]:
    """:func:`decide` in a child process, so this one stays responsive to signals.

    The child is killed whenever the wait ends early (a signal, an exception),
    and by the kernel when this process ends in any other way (:func:`_die_with`);
    a child that dies without answering gives ``("error", reason)``.
    """
    context = multiprocessing.get_context("fork" if sys.platform == "linux" else "spawn")
    receive, send = context.Pipe(duplex=False)
    child = context.Process(target=_decide_into, args=(send, text, rlimit, os.getpid()),
                            daemon=True)
    try:
        child.start()
        send.close()
        answer: tuple[str, str] = receive.recv()
    except EOFError:
        child.join()
        if child.exitcode == -signal.SIGXCPU:
            answer = ("unknown", "CPULIMIT")
        else:
            answer = ("error", f"the cvc5 process ended without an answer "
                      f"(exit {child.exitcode})")
    finally:
        receive.close()
        if child.pid is not None:  # started
            if child.is_alive():
                child.kill()
            child.join()
    return answer


def run(text: str, rlimit: int = RLIMIT) -> dict[str, Any]:
    """The record's ``cvc5`` entry for ``text``: version, budget, verdict."""
    installed = version()
    if installed is None:
        return {"version": None, "rlimit_per": rlimit, "verdict": "not run",
                "reason": "cvc5 is not installed (pip install 'voxline[proofs]')"}
    verdict, reason = decide_in_child(text, rlimit)
    if verdict == "unknown":
        reason = _UNKNOWN.get(reason, reason).format(rlimit=rlimit, tlimit=TLIMIT_MS,
                                                     cpu=CPU_LIMIT_S)
    return {"version": installed, "rlimit_per": rlimit, "verdict": verdict,
            "reason": reason or None}


#: cvc5's reasons for ``unknown``, as the records say them.
_UNKNOWN = {
    "RESOURCEOUT": "RESOURCEOUT: the resource budget (rlimit-per {rlimit}) ran out; "
    "reproducible",
    "CPULIMIT": "CPULIMIT: the CPU-time safety net ({cpu} s) fired before the resource "
    "budget; depends on the machine's speed",
    "TIMEOUT": "TIMEOUT: the wall-clock safety net (tlimit-per {tlimit} ms) fired before "
    "the resource budget; depends on the machine",
    "INCOMPLETE": "INCOMPLETE: cvc5's nonlinear arithmetic gave up within the budget",
}

