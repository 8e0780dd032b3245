"""The domain of a check: which requests may be sent to the target at all.

A domain bounds the largest ``|coordinate|`` *and* the largest ``|q_k - p_k|``
of a request. Named domains: ``int32`` (``2**31 - 1``), ``int53`` (``2**53``,
every integer exact in a double), ``int64`` (``2**63 - 1``, the default) and
``any`` (no bound); or an integer / ``2**K``. Every mode (vectors, ties, fuzz,
cube) sends only requests inside it, and a verdict holds for that domain only.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

NAMED = {"int32": 2**31 - 1, "int53": 2**53, "int64": 2**63 - 1}
#: the largest exponent accepted in ``2**K``
MAX_EXPONENT = 4096


@dataclass(frozen=True)
class Domain:
    """Requests whose coordinates and differences are at most ``bound`` in absolute value."""

    name: str
    bound: int | None  # None: no bound (``any``)

    def contains(self, p: tuple[int, ...], q: tuple[int, ...]) -> bool:
        """Whether the request from ``p`` to ``q`` lies inside the domain."""
        if self.bound is None:
            return True
        b = self.bound
        return all(-b <= a <= b and -b <= c <= b and -b <= c - a <= b
                   for a, c in zip(p, q, strict=True))

    def clip(self, value: int) -> int:
        """``value`` bounded by the domain (for the fuzzer's largest coordinate)."""
        return value if self.bound is None else min(value, self.bound)

    def describe(self) -> str:
        """``int64 (|coordinate|, |difference| <= 9223372036854775807)`` or ``any``."""
        if self.bound is None:
            return "any (no bound)"
        return f"{self.name} (|coordinate|, |difference| <= {self.bound})"


DEFAULT = Domain("int64", NAMED["int64"])


def parse_domain(text: str) -> Domain:
    """The :class:`Domain` named by ``text``; ``ValueError`` naming the accepted values."""
    name = text.strip()
    if name == "any":
        return Domain("any", None)
    if name in NAMED:
        return Domain(name, NAMED[name])
    match = re.fullmatch(r"(\d{1,30})(?:\s*\*\*\s*(\d{1,4}))?", name)
    if match is not None and (match[2] is None or int(match[2]) <= MAX_EXPONENT):
        value = int(match[1]) ** int(match[2]) if match[2] else int(match[1])
        if value >= 1:
            return Domain(name.replace(" ", ""), value)
    shown = text if len(text) <= 40 else text[:40] + "..."
    raise ValueError("--domain must be int32, int53, int64, any, a positive integer or "
                     f"2**K (K <= {MAX_EXPONENT}), got {shown!r}")
