"""``voxline.testing.assert_conforms(family=...)``: a traversal function from a test suite."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from voxline.conformance import corner_search
from voxline.conformance.checker import Options
from voxline.conformance.domain import parse_domain
from voxline.conformance.family import FamilyCheck
from voxline.conformance.family_report import describe_failure
from voxline.conformance.targets import FunctionTarget
from voxline.conformance.traversal_oracle import as_family


def assert_traversal(func: Callable[[Any, Any], Any], *, family: str, corners: str, dim: int,
                     examples: int, max_coord: int, domain: str, corner_search: int) -> None:
    """Run the traversal vectors, the corner search and a hypothesis search on
    ``func(p, q)``; raise ``AssertionError`` with the smallest counterexample unless it
    is the traversal of ``family`` (under ``corners`` for the walk) on every case."""
    kind = as_family(family)
    if corner_search < 2:
        raise ValueError(f"tie_search must be at least 2, got {corner_search!r}")
    sizes = corner_search_sizes(corner_search)
    options = Options(dim=dim, modes=("vectors", "ties", "fuzz"), max_length=100,
                      examples=examples, max_coord=max_coord, domain=parse_domain(domain))
    name = getattr(func, "__qualname__", repr(func))
    check = FamilyCheck(FunctionTarget(func, name), options, kind,
                        "auto" if kind == "supercover" else corners, sizes)
    result = check.run()
    if result.verdict != "conforms":
        raise AssertionError(describe_failure(result))


def corner_search_sizes(top: int) -> corner_search.Sizes:
    """The corner search up to ``top`` in 2D and for 3D planar shapes, and ``top // 8``
    (at least 2) for 3D shapes with every axis moving, never beyond ``voxline check
    --family``'s own (:data:`~.corner_search.DEFAULT_SIZES`)."""
    full = corner_search.DEFAULT_SIZES
    return corner_search.Sizes(min(top, full.max_2d), min(max(2, top // 8), full.max_3d),
                               min(top, full.max_offset), min(top, full.planar))
