"""voxline.testing: check your own line function against the spec, from your test suite.

Needs the ``test`` extra (``pip install 'voxline[test]'``): this is the only
voxline module that imports hypothesis.

- :func:`points`, :func:`segments`: hypothesis strategies for integer
  endpoints, biased toward what breaks line code: ties, midpoints, near-axis
  and diagonal directions, coordinates near 2**31, 2**53, 2**63 and beyond;
- :func:`assert_conforms`: run the shipped vectors and a hypothesis search on
  ``func(p, q)`` and raise an ``AssertionError`` whose message is the minimal
  counterexample (``p``, ``q``, expected and received line, first differing
  index).

>>> from voxline import spec
>>> assert_conforms(spec.line, ties="symmetric", examples=20)
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from hypothesis import HealthCheck, Phase, find, settings
from hypothesis import strategies as st
from hypothesis.errors import NoSuchExample

__all__ = ["assert_conforms", "minimal_failure", "points", "segments"]

Point = tuple[int, ...]

#: the integer sizes where line code tends to break
EDGES = (2**31, 2**53, 2**63, 2**64)


def _coordinates(max_coord: int) -> st.SearchStrategy[int]:
    edges = sorted({sign * e for e in EDGES if e <= max_coord for sign in (1, -1)}, key=abs)
    near = [st.integers(max(-max_coord, e - 4), min(max_coord, e + 4)) for e in edges]
    small = min(8, max_coord)
    return st.one_of(st.integers(-small, small), *near, st.integers(-max_coord, max_coord))


def points(dim: int = 3, max_coord: int = 2**64) -> st.SearchStrategy[Point]:
    """Integer points of dimension ``dim`` with ``|coordinate| <= max_coord``.

    Each coordinate is small, near one of ±2**31, ±2**53, ±2**63, ±2**64 (when
    within ``max_coord``), or anywhere in range; shrinking goes toward 0.
    """
    if dim < 1 or max_coord < 0:
        raise ValueError(f"dim must be >= 1 and max_coord >= 0, got {dim} and {max_coord}")
    return st.tuples(*[_coordinates(max_coord)] * dim)


def _special(n: int) -> list[int]:
    """Minor deltas that make ties likely: n/2 and its neighbours, n - 1, 1."""
    half = n // 2
    return sorted({v for v in (half, half + 1, half - 1, 1, n - 1) if 0 <= v <= n})


@st.composite
def segments(draw: st.DrawFn, dim: int = 3, max_coord: int = 2**64,
             max_length: int = 100) -> tuple[Point, Point]:
    """Pairs ``(p, q)`` with ``|coordinate| <= max_coord`` and ``n <= max_length``.

    Biased toward the hard cases: one driving axis of length ``n`` (any axis,
    either sign) and minor deltas that are often ``n/2``, ``n/2 ± 1``, ``0``,
    ``n`` (equal driving deltas) or ``1`` (near-axis), so midpoint and interior
    ties are common; ``p`` comes from :func:`points`, so huge coordinates too.
    """
    length = min(max_length, max_coord)
    p = draw(points(dim, max_coord - length))
    n = draw(st.integers(0, length))
    signs = st.sampled_from((1, -1))
    minor = st.one_of(st.integers(0, n), st.sampled_from(_special(n) or [0]), st.just(n))
    delta = [n * draw(signs)] + [draw(minor) * draw(signs) for _ in range(dim - 1)]
    turn = draw(st.integers(0, dim - 1))
    delta = delta[turn:] + delta[:turn]
    return p, tuple(a + d for a, d in zip(p, delta, strict=True))


def minimal_failure(condition: Callable[[tuple[Point, Point]], bool], *, dim: int = 3,
                    max_coord: int = 2**64, max_length: int = 100,
                    examples: int = 200) -> tuple[Point, Point] | None:
    """The simplest segment from :func:`segments` for which ``condition`` holds, or None.

    Deterministic (derandomized, no example database): the same search on every
    run. Tries up to ``examples`` segments, then shrinks the first hit.
    """
    config = settings(max_examples=examples, derandomize=True, database=None,
                      deadline=None, phases=(Phase.generate, Phase.shrink),
                      suppress_health_check=list(HealthCheck))
    try:
        return find(segments(dim, max_coord, max_length), condition, settings=config)
    except NoSuchExample:
        return None


def assert_conforms(func: Callable[[Any, Any], Any], *, ties: str = "symmetric", dim: int = 3,
                    examples: int = 200, max_coord: int = 2**64) -> None:
    """Assert that ``func(p, q)`` is ``voxline.spec.line(p, q, ties=ties)`` on every case tried.

    Cases: the shipped vectors of dimension ``dim`` (2 or 3), then up to
    ``examples`` hypothesis segments. ``func`` may return a list of tuples or
    lists, or an array of shape ``(n + 1, dim)``; raising ``OverflowError`` is
    accepted only for coordinates outside int64. On failure the
    ``AssertionError`` message is the minimal counterexample found.
    """
    from voxline.conformance.checker import Check, Options
    from voxline.conformance.report import describe_failure
    from voxline.conformance.targets import FunctionTarget
    from voxline.spec.inputs import as_policy

    options = Options(ties=as_policy(ties), dim=dim, modes=("vectors", "fuzz"),
                      examples=examples, max_coord=max_coord)
    name = getattr(func, "__qualname__", repr(func))
    result = Check(FunctionTarget(func, name), options).run()
    if result.verdict != "conforms":
        raise AssertionError(describe_failure(result))
