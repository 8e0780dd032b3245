"""``select(cond, a, b)``: the one branching primitive of the step functions.

The step functions of ``reference`` and ``fast`` are written in plain integer
arithmetic plus :func:`select`, so the proof scripts in ``proofs/`` can run the
very same functions on z3 terms: on Python values ``select`` is ``a if cond
else b``; on a z3 Boolean term it is ``z3.If(cond, a, b)``. z3 is imported only
in that second case, so nothing here needs it at run time.
"""

from __future__ import annotations

from typing import Any, TypeVar

T = TypeVar("T")


def select(cond: Any, a: T, b: T) -> T:
    """``a if cond else b`` for Python conditions, ``z3.If(cond, a, b)`` for z3 terms."""
    if not type(cond).__module__.startswith("z3"):
        return a if cond else b
    import z3  # noqa: PLC0415 - symbolic use only (proofs)

    return z3.If(cond, a, b)  # type: ignore[no-any-return]
