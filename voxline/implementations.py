"""The project's own implementations of the line, by name, for the CLI and the checkers.

Each entry turns its implementation into one shape, ``line(p, q, ties) ->
list of tuples``, so ``voxline line --impl NAME``, ``voxline demo`` and
``voxline check NAME`` treat them alike. An implementation whose module is not
present yet, or cannot be imported (``fast`` without NumPy), is left out of
:func:`available`.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from voxline.spec import TIES

Line = list[tuple[int, ...]]


@dataclass(frozen=True)
class Implementation:
    """One named implementation and what it claims."""

    name: str
    summary: str
    module: str
    function: str
    #: the tie policies it claims to compute exactly (empty: it claims none)
    policies: tuple[str, ...]
    #: False for the paper's printed algorithm, kept as a record only
    conforming: bool = True

    def load(self) -> Callable[..., Any]:
        """Import and return the underlying function (``ImportError`` if absent)."""
        module = importlib.import_module(self.module)
        try:
            return getattr(module, self.function)  # type: ignore[no-any-return]
        except AttributeError as exc:
            raise ImportError(f"{self.module} has no {self.function}") from exc

    def line(self, p: Sequence[int], q: Sequence[int], ties: str = "symmetric") -> Line:
        """The implementation's line as a list of integer tuples."""
        func = self.load()
        result = func(p, q) if not self.policies else func(p, q, ties=ties)
        if hasattr(result, "tolist"):
            result = result.tolist()
        return [tuple(int(c) for c in v) for v in result]


REGISTRY: tuple[Implementation, ...] = (
    Implementation("spec", "the definition, exact Fractions", "voxline.spec", "line", TIES),
    Implementation("reference", "Kaufman's DDA", "voxline.reference", "line", TIES),
    Implementation("fast", "span algorithm, C kernel when built", "voxline.fast", "line", TIES),
    Implementation(
        "fast-pure", "span algorithm, pure Python", "voxline.fast.pure", "line", TIES
    ),
    Implementation(
        "paper",
        "the paper's Figure 1 as printed (a record, not nearest-voxel)",
        "voxline.reference.paper",
        "line",
        (),
        conforming=False,
    ),
)


def available() -> dict[str, Implementation]:
    """The registered implementations that can be imported here, by name."""
    found = {}
    for impl in REGISTRY:
        try:
            impl.load()
        except ImportError:
            continue
        found[impl.name] = impl
    return found
