"""voxline.testing: check your own line function against the spec, from your test suite.

Needs the ``test`` extra (``pip install 'voxline[test]'``: hypothesis).

- :func:`points`, :func:`segments`: hypothesis strategies for integer
  endpoints, biased toward what breaks line code: ties, midpoints, near-axis
  and diagonal directions, coordinates near 2**31, 2**53, 2**63 and beyond;
- :func:`assert_conforms`: run the shipped vectors, the tie search and a
  hypothesis search on ``func(p, q)`` and raise an ``AssertionError`` whose
  message is the smallest counterexample found (``p``, ``q``, expected and
  received line, first differing index).

>>> from voxline import spec
>>> assert_conforms(spec.line, ties="symmetric", examples=20, tie_search=16)
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from voxline.conformance import policies
from voxline.conformance import ties as tie_sizes
from voxline.conformance.checker import Check, Options
from voxline.conformance.domain import parse_domain
from voxline.conformance.fuzz import minimal_failure, points, segments
from voxline.conformance.report import describe_failure
from voxline.conformance.targets import FunctionTarget

__all__ = ["assert_conforms", "minimal_failure", "points", "segments"]


def assert_conforms(func: Callable[[Any, Any], Any], *, ties: str = "symmetric", dim: int = 3,
                    examples: int = 200, max_coord: int = 2**64,
                    domain: str = "int64", tie_search: int = tie_sizes.MAX_2D,
                    family: str = "line", corners: str = "symmetric",
                    endpoints: str = "int") -> None:
    """Assert that ``func(p, q)`` is the line of policy ``ties`` on every case tried.

    ``ties``: a spec policy (``voxline.spec.TIES``), a variant ``POLICY@smaller``
    or ``POLICY@driving`` (that policy drawn from the smaller endpoint / the
    lower end of the driving axis, then returned in request order), or
    ``auto`` (any one of them). ``domain``: as ``voxline check --domain``
    (``int32``, ``int53``, ``int64``, ``any``, an integer or ``2**K``); only
    requests inside it are tried, and there raising ``OverflowError`` is a
    failure. Cases: the shipped vectors of dimension ``dim`` (2 or 3), the tie
    search (every planar tie shape up to ``n = tie_search``: the default is
    the full search of ``voxline check``, tens of thousands of lines; a smaller
    one is quicker and finds less), then up to ``examples`` hypothesis
    segments. ``func`` may return a list of tuples or lists, or an array of
    shape ``(n + 1, dim)``. On failure
    the ``AssertionError`` message is the smallest counterexample found.

    ``family="walk"`` or ``"supercover"`` checks a traversal instead
    (:mod:`voxline.conformance.family`): ``corners`` is the walk's corner
    policy (``voxline.spec.CORNERS``, or ``auto``: any one of them), ``ties``
    is not used, and ``tie_search`` bounds the corner search (every corner
    shape up to that size in 2D, an eighth of it in 3D, at most the search of
    ``voxline check --family``: 48 and 12).

    ``endpoints="float64"`` calls ``func`` with tuples of ``float`` instead
    (:mod:`voxline.conformance.real_testing`): the float vectors, dyadic grids
    with near-ties, and ``examples`` fuzzed requests of each kind, judged by
    the exact spec for real endpoints (``voxline.spec.real*``) under ``ties``
    (a line) or ``corners`` (a walk); ``max_coord``, ``domain`` and
    ``tie_search`` do not apply.
    """
    if dim not in (2, 3):
        raise ValueError(f"dim must be 2 or 3, got {dim!r}")
    if endpoints not in ("int", "float64"):
        raise ValueError(f"endpoints must be 'int' or 'float64', got {endpoints!r}")
    if endpoints == "float64":
        from voxline.conformance.real_testing import assert_real

        assert_real(func, family=family, policy=ties if family == "line" else corners,
                    dim=dim, examples=examples)
        return
    if family != "line":
        from voxline.conformance.family_testing import assert_traversal

        assert_traversal(func, family=family, corners=corners, dim=dim, examples=examples,
                         max_coord=max_coord, domain=domain, corner_search=tie_search)
        return
    if ties != "auto":
        try:
            ties = policies.parse(ties)
        except ValueError:
            raise ValueError(f"ties must be auto, one of the spec's policies or "
                             f"POLICY@smaller / POLICY@driving, got {ties!r}") from None
    if tie_search < 2:
        raise ValueError(f"tie_search must be at least 2, got {tie_search!r}")
    sizes = tie_sizes.Sizes(tie_search, max(2, min(tie_search // 8, tie_sizes.MAX_3D)),
                            min(tie_search // 2, tie_sizes.MAX_OFFSET_N))
    options = Options(ties=ties, dim=dim, modes=("vectors", "ties", "fuzz"), max_length=100,
                      examples=examples, max_coord=max_coord, domain=parse_domain(domain),
                      tie_sizes=sizes)
    name = getattr(func, "__qualname__", repr(func))
    result = Check(FunctionTarget(func, name), options).run()
    if result.verdict != "conforms":
        raise AssertionError(describe_failure(result))
