"""Judge a target against the spec: the vectors, fuzz and exhaustive drivers, and the verdict.

A :class:`Check` asks the target for lines (each request once: answers are
cached, so the modes and the policies share them), compares every answer with
the spec's line under every policy in scope, and keeps for each policy the
smallest counterexample seen (fewest bits in its largest coordinate, then
fewest voxels). It also records what the answers show (nearest-voxel,
endpoints, 26-connected, reversal-invariant, centrally symmetric) and every
target failure with the request that caused it. It stops asking after :data:`MAX_ERRORS` failures.
"""

from __future__ import annotations

import itertools
import sys
import time
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

from voxline.conformance import geometry, oracle, vectors
from voxline.conformance.flags import in_int64
from voxline.conformance.protocol import DECLINED
from voxline.conformance.targets import Answer, Target, TargetError, TargetUnavailable

Point = tuple[int, ...]
Line = list[Point]
MODES = ("vectors", "fuzz", "exhaustive")
#: the half-width of the exhaustive cube [-R, R]^D, by dimension
DEFAULT_CUBE = {2: 4, 3: 2}
MAX_ERRORS = 3
ERROR = "error"  # the cached answer of a request that failed


@dataclass(frozen=True)
class Options:
    """What to check: the settings of ``voxline check``."""

    ties: str = "auto"
    dim: int = 3
    modes: tuple[str, ...] = MODES
    max_coord: int = 2**64
    examples: int = 200
    timeout: float = 5.0
    cube: int | None = None
    max_length: int = 100
    progress: bool = False


@dataclass(frozen=True)
class Mismatch:
    """A request where the target's line is not the spec's line under ``ties``."""

    ties: str
    p: Point
    q: Point
    expected: Line
    received: Line
    index: int

    def size(self) -> tuple[Any, ...]:
        """Smaller is simpler: fewer voxels, then smaller coordinates."""
        return _size(self.p, self.q)


def _size(p: Point, q: Point) -> tuple[Any, ...]:
    """Smaller is simpler: coordinates of fewer bits, then fewer voxels, then smaller values."""
    coords = [abs(c) for c in (*p, *q)]
    return max(coords).bit_length(), geometry.steps(p, q), max(coords), sum(coords), p, q


@dataclass(frozen=True)
class Violation:
    """An answer that breaks a property, first at voxel ``index``."""

    p: Point
    q: Point
    index: int
    received: Line
    ties: str | None = None


@dataclass
class Property:
    """How many answers a property was checked on, and the simplest one that broke it."""

    checked: int = 0
    violation: Violation | None = None

    def see(self, index: int | None, make: Any) -> None:
        self.checked += 1
        if index is None:
            return
        found = make(index)
        if self.violation is None or _size(found.p, found.q) < _size(
                self.violation.p, self.violation.q):
            self.violation = found

    @property
    def holds(self) -> bool | None:
        return None if not self.checked else self.violation is None


@dataclass(frozen=True)
class Failure:
    """The target failed on this request (crash, hang, garbage, exception)."""

    p: Point
    q: Point
    message: str


PROPERTIES = ("endpoints included", "26-connected", "reversal-invariant", "centrally symmetric")


@dataclass
class Result:
    """Everything a check found; :mod:`.report` turns it into text or JSON."""

    target: str
    options: Options
    scope: tuple[str, ...]
    mismatches: dict[str, Mismatch | None]
    #: True when the target computes one line per policy (the project's own)
    policy_aware: bool = False
    compared: Counter[str] = field(default_factory=Counter)
    differing: Counter[str] = field(default_factory=Counter)
    nearest: Property = field(default_factory=Property)
    properties: dict[str, Property] = field(
        default_factory=lambda: {name: Property() for name in PROPERTIES})
    errors: list[Failure] = field(default_factory=list)
    declined: int = 0
    cases: Counter[str] = field(default_factory=Counter)
    notes: list[str] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def matching(self) -> list[str]:
        """The policies in scope that every compared answer matched."""
        return [t for t in self.scope if self.mismatches[t] is None and self.compared[t]]

    @property
    def verdict(self) -> str:
        """``error``, ``conforms`` or ``nonconforming``, as the issue defines them."""
        if self.errors:
            return "error"
        if self.options.ties == "auto":
            return "conforms" if self.matching else "nonconforming"
        return "conforms" if self.options.ties in self.matching else "nonconforming"

    @property
    def counterexample(self) -> Mismatch | None:
        """For the requested policy; with ``auto``, the smallest over all policies."""
        if self.options.ties != "auto":
            return self.mismatches.get(self.options.ties)
        if self.matching:
            return None
        found = [m for m in self.mismatches.values() if m is not None]
        return min(found, key=Mismatch.size) if found else None


class Check:
    """One run of the checker on one target; :meth:`run` returns the :class:`Result`."""

    def __init__(self, target: Target, options: Options) -> None:
        self.target = target
        self.options = options
        if options.ties == "auto":
            scope = target.policies
        elif options.ties in target.policies:
            scope = (options.ties,)
        else:
            raise ValueError(f"{target.label} does not support ties={options.ties!r}; "
                             f"it supports {', '.join(target.policies)}")
        self.result = Result(target.label, options, scope, dict.fromkeys(scope),
                             policy_aware=target.policy_aware)
        self._answers: dict[tuple[Point, Point, str | None], Answer | str] = {}
        self._outcomes: dict[tuple[Point, Point], dict[str, bool | None]] = {}
        self._stopped = False

    # -- asking the target -------------------------------------------------------------
    def _fail(self, p: Point, q: Point, message: str) -> None:
        self.result.errors.append(Failure(p, q, message))
        if len(self.result.errors) >= MAX_ERRORS:
            self._stopped = True

    def _ask(self, p: Point, q: Point, ties: str) -> Answer | str:
        if self._stopped:
            return ERROR
        if self.target.int64_only and not in_int64(p, q):
            self.result.declined += 1
            return DECLINED
        try:
            answer = self.target.line(p, q, ties)
        except TargetError as exc:
            self._fail(p, q, str(exc))
            return ERROR
        except TargetUnavailable as exc:
            self._fail(p, q, f"the target cannot be run: {exc}")
            self._stopped = True
            return ERROR
        if answer is DECLINED:
            if in_int64(p, q):
                self._fail(p, q, "declined ('overflow') a request inside the int64 range")
                return ERROR
            self.result.declined += 1
        return answer

    def answer(self, p: Point, q: Point, ties: str, expected: dict[str, Line]) -> Answer | str:
        """The target's (cached) answer; what it shows is recorded on first sight."""
        key = (p, q, ties if self.target.policy_aware else None)
        if key not in self._answers:
            self._answers[key] = got = self._ask(p, q, ties)
            if isinstance(got, list):
                self._inspect(p, q, key[2], got, expected)
        return self._answers[key]

    def _inspect(self, p: Point, q: Point, ties: str | None, got: Line,
                 expected: dict[str, Line]) -> None:
        """Record whether ``got`` is nearest and, for the properties, what it shows.

        A line equal to the spec's under some policy is nearest by the
        definition, so only the others are measured. The properties of a
        policy-aware target are those of its lines under the first policy in scope.
        """
        r = self.result

        def at(index: int, line: Line = got) -> Violation:
            return Violation(p, q, index, line, ties)

        if any(got == line for line in expected.values()):
            r.nearest.see(None, at)
        else:
            r.nearest.see(geometry.far_from_segment(p, q, got), at)
        if ties is not None and ties != r.scope[0]:
            return
        r.properties["endpoints included"].see(geometry.missing_endpoint(p, q, got), at)
        r.properties["26-connected"].see(geometry.not_26_connected(got), at)
        r.properties["centrally symmetric"].see(geometry.not_centrally_symmetric(p, q, got), at)
        back = self._answers.get((q, p, ties))
        if isinstance(back, list) and p != q:
            r.properties["reversal-invariant"].see(geometry.not_reversal_of(got, back), at)

    # -- judging one segment -----------------------------------------------------------
    def evaluate(self, p: Point, q: Point, mode: str,
                 expected: dict[str, Line] | None = None) -> dict[str, bool | None]:
        """Per policy in scope: True (matches), False (differs), None (no answer)."""
        if (p, q) in self._outcomes:
            return self._outcomes[(p, q)]
        scope = self.result.scope
        want = expected if expected is not None else oracle.expected_lines(p, q, scope)
        outcome: dict[str, bool | None] = {}
        for t in scope:
            got = self.answer(p, q, t, want)
            if not isinstance(got, list):
                outcome[t] = None
                continue
            self.result.compared[t] += 1
            index = geometry.first_difference(want[t], got)
            outcome[t] = index is None
            if index is not None:
                self.result.differing[t] += 1
                self._keep(Mismatch(t, p, q, want[t], got, index))
        self._outcomes[(p, q)] = outcome
        self.result.cases[mode] += 1
        return outcome

    def _keep(self, found: Mismatch) -> None:
        best = self.result.mismatches[found.ties]
        if best is None or found.size() < best.size():
            self.result.mismatches[found.ties] = found

    # -- the modes ---------------------------------------------------------------------
    def _say(self, text: str) -> None:
        if self.options.progress:
            print(f"voxline check: {self.target.label}: {text}", file=sys.stderr, flush=True)

    def run_vectors(self) -> None:
        """Every valid vector of the dimension, each segment asked once."""
        grouped: dict[tuple[Point, Point], dict[str, Line]] = {}
        for ties, test in vectors.valid_tests(self.options.dim):
            key = (tuple(test["p"]), tuple(test["q"]))
            grouped.setdefault(key, {})[ties] = [tuple(v) for v in test["voxels"]]
        self._say(f"vectors: {len(grouped)} segments")
        for (p, q), expected in grouped.items():
            self.evaluate(p, q, "vectors", expected)

    def run_fuzz(self) -> None:
        """Hypothesis search per policy; a failure is shrunk to a minimal segment."""
        try:
            from voxline import testing
        except ImportError:
            self.result.notes.append(
                "fuzz skipped: it needs hypothesis (pip install 'voxline[test]')")
            return
        o = self.options
        self._say(f"fuzz: up to {o.examples} segments for each of "
                  f"{len(self.result.scope)} policies")
        for t in self.result.scope:
            if self._stopped:
                break
            testing.minimal_failure(
                lambda s, t=t: self.evaluate(s[0], s[1], "fuzz").get(t) is False,
                dim=o.dim, max_coord=o.max_coord, max_length=o.max_length,
                examples=o.examples,
            )

    def run_exhaustive(self) -> None:
        """Every segment with both endpoints in the cube ``[-R, R]^D``."""
        radius = self.options.cube if self.options.cube is not None else (
            DEFAULT_CUBE.get(self.options.dim, 1))
        points = list(itertools.product(range(-radius, radius + 1), repeat=self.options.dim))
        self._say(f"exhaustive: {len(points) ** 2} segments in [-{radius}, {radius}]^"
                  f"{self.options.dim}")
        for p in points:
            for q in points:
                if self._stopped:
                    return
                self.evaluate(p, q, "exhaustive")

    def run(self) -> Result:
        """Run the modes in order (vectors, fuzz, exhaustive), then release the target."""
        start = time.perf_counter()
        try:
            for mode in MODES:
                if mode in self.options.modes and not self._stopped:
                    getattr(self, f"run_{mode}")()
        finally:
            self.target.close()
            self.result.seconds = time.perf_counter() - start
        if self._stopped:
            self.result.notes.append(f"stopped asking after {len(self.result.errors)} "
                                     "target failures")
        return self.result
