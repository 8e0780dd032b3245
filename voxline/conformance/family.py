"""Judge a traversal target (``voxline check --family walk|supercover``) against the spec.

The same protocol as the line's checker (:mod:`.checker`), for the second line
family: the target answers ``(p, q)`` with the voxels the segment passes
through. Every answer is compared with ``spec.walk(p, q, corners=c)`` for every
corner policy ``c`` in scope (``--corners auto``: the distinct orders of the
dimension, :func:`~.traversal_oracle.policies_for`), or with
``spec.supercover(p, q)``; for each policy the smallest counterexample seen is
kept (smallest magnitude, then fewest voxels), with its defect named
(:mod:`.traversal_defects`). The verdict names the policies every answer
matched: ``CONFORMS to walk corners=xyz``, like the line's tie detection.

Modes, in order: ``vectors`` (the shipped traversal vectors,
:mod:`.traversal_vectors`), ``bands`` (every magnitude band and line length of
the domain: the line checker's band requests plus built corner passages in
every band, :mod:`.corner_search`), ``ties`` (for a traversal: the corner
search, every corner shape up to a size in every orientation), ``fuzz``
(hypothesis, shrunk) and ``exhaustive`` (every segment of a cube). Then a
sample of the answers, and every counterexample, is asked again in reverse
order: a changed answer is NONDETERMINISTIC and no verdict of conformance.

A failure (crash, hang, exception, garbage, a decline inside the domain) is a
failing request, never the checker's end; the time lost to failures is
budgeted (``Options.budget``), and past it a mode stops asking and says so.
"""

from __future__ import annotations

import itertools
import sys
import time
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from voxline.conformance import checker, coverage, geometry
from voxline.conformance import corner_search as corners_
from voxline.conformance.checker import Options
from voxline.conformance.domain import Domain
from voxline.conformance.protocol import DECLINED
from voxline.conformance.targets import Answer, Target, TargetError
from voxline.conformance.traversal_defects import (
    first_difference,
    supercover_defect,
    walk_defect,
)
from voxline.conformance.traversal_oracle import (
    SAME_IN_2D,
    as_family,
    corner_kinds,
    expected,
    policies_for,
)
from voxline.spec.corners import CORNERS

Point = tuple[int, ...]
Line = list[Point]
Segment = tuple[Point, Point]
#: requests asked at once
BATCH = 256
#: requests asked a second time, in another order
RECHECKED = 256
#: a request left unasked once a mode's failure budget is spent
NOT_ASKED = "not asked"
#: the tie policy sent with every request (only policy-aware line targets read it)
ASKED_TIES = "symmetric"
#: the exhaustive cube's half-width by dimension
DEFAULT_CUBE = {2: 4, 3: 2}
PROPERTIES = ("endpoints included", "face-connected", "1 + sum |d_k| voxels",
              "every voxel meets the segment", "reversal-invariant")
#: the properties a walk of the spec has by its definition (checked on other answers only)
WALK_PROPERTIES = ("face-connected", "1 + sum |d_k| voxels", "every voxel meets the segment")


def magnitude(p: Point, q: Point) -> int:
    return max(abs(c) for c in (*p, *q))


def voxel_count(p: Point, q: Point) -> int:
    """``N + 1 = 1 + sum_k |d_k|``: the voxels of a walk."""
    return 1 + sum(abs(b - a) for a, b in zip(p, q, strict=True))


def size(p: Point, q: Point) -> tuple[Any, ...]:
    """Smaller is simpler: magnitude, then voxels, then the coordinates' sum, then values."""
    return magnitude(p, q), voxel_count(p, q), sum(abs(c) for c in (*p, *q)), p, q


@dataclass(frozen=True)
class Counterexample:
    """A request where the answer is not the expected traversal of ``policy``."""

    policy: str
    p: Point
    q: Point
    expected: Line
    received: Line
    index: int
    defect: str


@dataclass
class Property:
    """How many answers a property was checked on, and the simplest that broke it."""

    checked: int = 0
    broken: tuple[Point, Point, str] | None = None

    def see(self, p: Point, q: Point, why: str | None) -> None:
        self.checked += 1
        if why is not None and (self.broken is None or size(p, q) < size(*self.broken[:2])):
            self.broken = (p, q, why)

    @property
    def holds(self) -> bool | None:
        return None if not self.checked else self.broken is None


@dataclass
class FamilyResult:
    """Everything a family check found; :mod:`.family_report` prints it."""

    target: str
    family: str
    options: Options
    corners: str
    scope: tuple[str, ...]
    mismatches: dict[str, Counterexample | None]
    compared: Counter[str] = field(default_factory=Counter)
    differing: Counter[str] = field(default_factory=Counter)
    properties: dict[str, Property] = field(
        default_factory=lambda: {name: Property() for name in PROPERTIES})
    failed: int = 0
    errors: list[checker.Failure] = field(default_factory=list)
    smallest_failure: checker.Failure | None = None
    answered: int = 0
    cases: Counter[str] = field(default_factory=Counter)
    corner_requests: Counter[str] = field(default_factory=Counter)
    #: the corner search's bound in words ("" when the ties mode did not run)
    corner_search: str = ""
    coverage: coverage.Coverage | None = None
    rechecked: int = 0
    nondeterministic: checker.Nondeterminism | None = None
    outside: int = 0
    notes: list[str] = field(default_factory=list)
    stopped: str = ""
    unavailable: str = ""
    seconds: float = 0.0

    @property
    def matching(self) -> list[str]:
        """The policies every answer matched (none after a failure or nondeterminism)."""
        if self.failed or self.unavailable or self.nondeterministic:
            return []
        return [c for c in self.scope if self.mismatches[c] is None and self.compared[c]]

    @property
    def verdict(self) -> str:
        if self.unavailable or (self.failed and not self.answered):
            return "error"
        if self.failed or self.nondeterministic:
            return "nonconforming"
        if self.corners == "auto":
            return "conforms" if self.matching else "nonconforming"
        return "conforms" if self.corners in self.matching else "nonconforming"

    @property
    def counterexample(self) -> Counterexample | None:
        """For the policy asked for; with ``auto`` the smallest over the policies."""
        if self.corners != "auto":
            return self.mismatches.get(self.corners)
        if self.matching:
            return None
        found = [m for m in self.mismatches.values() if m is not None]
        return min(found, key=lambda m: size(m.p, m.q)) if found else None


def scope_of(family: str, dim: int, corners: str) -> tuple[str, ...]:
    """The names the answers are compared with."""
    if family == "supercover":
        return ("supercover",)
    if corners == "auto":
        return policies_for(dim)
    if corners not in CORNERS:
        raise ValueError(f"--corners must be auto or one of {', '.join(CORNERS)}, "
                         f"got {corners!r}")
    if dim == 2:  # the 2D names of one order are one policy: check the canonical one
        for name, others in SAME_IN_2D.items():
            if corners in others:
                return (name,)
    return (corners,)


def room(p: Point, q: Point) -> int:
    """The most voxels a traversal answer may have: ``1 + (2**D - 1) * n``, the
    supercover's bound (a corner of ``A`` axes adds ``2**|A| - 1`` voxels for ``|A|``
    crossings), above the walk's ``1 + sum |d_k|``."""
    return 1 + (2 ** len(p) - 1) * geometry.steps(p, q)


def traversal_target(text: str, *, dim: int, timeout: float) -> Target:
    """The target named by ``text`` (as ``voxline check``), with room for traversal
    answers: ``python:`` and ``lib:`` run in the traversal worker
    (:mod:`.traversal_worker`), and a child's answer may be :func:`room` voxels long."""
    from voxline.conformance import targets

    target = targets.parse_target(text, dim=dim, timeout=timeout)
    if isinstance(target, targets.ChildTarget):
        argv = target._argv  # noqa: SLF001 - the same child, another worker module
        if argv[1:3] == ["-m", "voxline.conformance.worker"]:
            argv[2] = "voxline.conformance.traversal_worker"

        def limit(p: Point, q: Point) -> int:
            width = max(len(str(c)) for c in (*p, *q)) + 2
            return 2 * room(p, q) * dim * width + 16384

        target._limit = limit  # type: ignore[method-assign]  # noqa: SLF001
    return target


class FamilyCheck(checker.Asking):
    """One run of the family checker on one target; :meth:`run` returns the result
    (asking through :class:`~.checker.Asking`, the line checker's budgeted loop)."""

    UNASKED = NOT_ASKED

    def __init__(self, target: Target, options: Options, family: str,
                 corners: str = "auto", sizes: corners_.Sizes = corners_.DEFAULT_SIZES) -> None:
        self.family = as_family(family)
        self.target = target
        self.options = options
        self.sizes = sizes
        scope = scope_of(self.family, options.dim, corners)
        self.corners = "auto" if corners == "auto" or self.family == "supercover" else scope[0]
        self.domain = options.domain
        if target.int64_only and (self.domain.bound is None or self.domain.bound > 2**63 - 1):
            self.domain = Domain("int64", 2**63 - 1)  # as the line checker: lib: is int64
        self.result = FamilyResult(target.label, self.family, options, self.corners, scope,
                                   dict.fromkeys(scope))
        if self.domain is not options.domain:
            self.result.notes.append("lib: targets take int64 coordinates: domain int64")
        self.result.coverage = coverage.Coverage(options.dim, coverage.top_band(self.domain),
                                                 self.domain.clip(options.max_length))
        self._answers: dict[Segment, Answer | str] = {}
        self._best: dict[str, tuple[Any, ...]] = {}
        self._done: set[Segment] = set()
        self._lost = 0.0
        self._stopped = False
        self._ended = False
        self._mode = ""
        self._last_say = time.monotonic()

    # -- asking --------------------------------------------------------------------
    def _fail(self, p: Point, q: Point, message: str) -> None:
        r = self.result
        found = checker.Failure(p, q, message)
        r.failed += 1
        if r.smallest_failure is None or size(p, q) < size(r.smallest_failure.p,
                                                           r.smallest_failure.q):
            r.smallest_failure = found
        if len(r.errors) < checker.KEPT_FAILURES:
            r.errors.append(found)

    def _judge(self, p: Point, q: Point, answer: Answer | TargetError) -> Answer | str:
        if isinstance(answer, TargetError):
            self.result.answered += answer.answered
            self._fail(p, q, str(answer))
            return checker.ERROR
        self.result.answered += 1
        if answer is DECLINED:
            self._fail(p, q, f"declined ('overflow') a request inside the domain "
                       f"{self.domain.name}")
            return checker.ERROR
        return answer

    # -- judging -------------------------------------------------------------------
    def evaluate_many(self, segments: Iterable[Segment], mode: str,
                      given: dict[Segment, dict[str, Line]] | None = None) -> None:
        """Ask and judge every segment inside the domain not judged before, in batches."""
        self._mode = mode
        batch: list[Segment] = []
        for s in segments:
            if self._stopped:
                return
            if s in self._done or s in batch:
                continue
            if not self.domain.contains(*s):
                self.result.outside += 1
                continue
            batch.append(s)
            if len(batch) >= BATCH:
                self._batch(batch, mode, given)
                batch = []
        if batch:
            self._batch(batch, mode, given)

    def _batch(self, batch: list[Segment], mode: str,
               given: dict[Segment, dict[str, Line]] | None) -> None:
        for s, got in zip(batch, self._fetch(batch, ASKED_TIES), strict=True):
            if got is NOT_ASKED:
                continue
            self._answers[s] = got
            known = given.get(s) if given else None
            want = known if known and all(c in known for c in self.result.scope) else (
                expected(self.family, *s, self.result.scope))
            self.judge(s[0], s[1], got, want, mode)
        self._say_progress(mode)

    def judge(self, p: Point, q: Point, got: Answer | str, want: dict[str, Line],
              mode: str) -> dict[str, bool | None]:
        """Compare one answer with every expected traversal; record what it shows."""
        r = self.result
        self._done.add((p, q))
        r.cases[mode] += 1
        outcome: dict[str, bool | None] = {}
        if isinstance(got, list):
            same: dict[int, bool] = {}
            for c in r.scope:
                r.compared[c] += 1
                key = id(want[c])
                if key not in same:
                    same[key] = got == want[c]
                outcome[c] = same[key]
                if not same[key]:
                    self._mismatch(c, p, q, want[c], got)
            self._properties(p, q, got, any(outcome.values()))
        else:
            outcome = dict.fromkeys(r.scope)
        kinds = corner_kinds(p, q)
        for kind in kinds:
            r.corner_requests[kind] += 1
        failed = not any(outcome.values()) if self.corners == "auto" else (
            outcome.get(self.corners) is not True)
        assert r.coverage is not None
        r.coverage.count(p, q, answered=isinstance(got, list), tie=bool(kinds), failed=failed)
        return outcome

    def _mismatch(self, c: str, p: Point, q: Point, want: Line, got: Line) -> None:
        r = self.result
        r.differing[c] += 1
        best = self._best.get(c)
        if best is not None and magnitude(p, q) > best[0]:
            return  # larger first key: not smaller, whatever the rest (the common case)
        s = size(p, q)
        if best is not None and s >= best:
            return
        self._best[c] = s
        describe = supercover_defect if self.family == "supercover" else walk_defect
        r.mismatches[c] = Counterexample(c, p, q, want, got, first_difference(want, got) or 0,
                                         describe(p, q, want, got))

    def _properties(self, p: Point, q: Point, got: Line, matched: bool) -> None:
        props = self.result.properties
        ends = None if got and got[0] == p and got[-1] == q else "does not start at p and end at q"
        props["endpoints included"].see(p, q, ends)
        if matched:  # an expected traversal has every property of its family (proved/tested)
            shown = WALK_PROPERTIES if self.family == "walk" else ("every voxel meets the segment",)
            for name in shown:
                props[name].see(p, q, None)
        else:
            from voxline.spec.supercover import supercover

            if self.family == "walk":
                jump = geometry.not_6_connected(got)
                props["face-connected"].see(p, q, None if jump is None else f"at voxel {jump}")
                n = voxel_count(p, q)
                props["1 + sum |d_k| voxels"].see(p, q, None if len(got) == n else (
                    f"{len(got)} voxels, not {n}"))
            cover = set(supercover(p, q))
            off = next((i for i, v in enumerate(got) if v not in cover), None)
            props["every voxel meets the segment"].see(p, q, None if off is None else (
                f"voxel {off} {got[off]}"))
        back = self._answers.get((q, p))
        if isinstance(back, list) and p != q:
            props["reversal-invariant"].see(p, q, None if back[::-1] == got else "differs")

    def _say_progress(self, mode: str) -> None:
        now = time.monotonic()
        if self.options.progress and now - self._last_say >= 5.0:
            self._last_say = now
            self._say(f"{mode}: {self.result.cases[mode]} segments so far, "
                      f"{self.result.failed} failed requests")

    def _say(self, text: str) -> None:
        if self.options.progress:
            try:
                print(f"voxline check --family {self.family}: {self.target.label}: {text}",
                      file=sys.stderr, flush=True)
            except (BrokenPipeError, ValueError, OSError):
                pass

    # -- the modes -----------------------------------------------------------------
    def run_vectors(self) -> None:
        """Every shipped traversal vector of the family and dimension inside the domain."""
        from voxline.conformance import traversal_vectors

        grouped = traversal_vectors.expected_by_segment(self.family, self.options.dim)
        self._say(f"vectors: {len(grouped)} segments")
        self.evaluate_many(grouped, "vectors", grouped)

    def run_bands(self) -> None:
        """The line checker's band requests, then corner passages in every band."""
        from voxline.conformance import bands

        o = self.options
        self._say("bands: every |coordinate| bit length and line length, with corners")
        self.evaluate_many(corners_.band_requests(o.dim, self.domain), "bands")
        self.evaluate_many(bands.requests(o.dim, self.domain, self.domain.clip(o.max_length)),
                           "bands")

    def run_ties(self) -> None:
        """The corner search (:mod:`.corner_search`)."""
        z = self.sizes
        bound = f"{z.max_2d}" if self.options.dim == 2 else (
            f"{z.max_3d} with every axis moving, {z.planar} planar")
        self._say(f"corners: every corner shape up to max |d_k| = {bound}, every orientation")
        self.result.corner_search = corners_.describe(self.options.dim, z)
        self.evaluate_many(corners_.requests(self.options.dim, z), "ties")

    def run_fuzz(self) -> None:
        """Hypothesis search for a request refuting a policy still standing, shrunk."""
        try:
            from voxline.conformance import fuzz
        except ImportError:
            self.result.notes.append("fuzz skipped: it needs hypothesis")
            return
        o, r = self.options, self.result
        max_coord = self.domain.clip(o.max_coord)
        length = min(self.domain.clip(o.max_length), max_coord, 256)
        for _ in range(len(r.scope)):
            standing = [c for c in r.scope if r.mismatches[c] is None]
            if not standing or self._stopped:
                return

            def refutes(s: Segment, standing: list[str] = standing) -> bool:
                if s not in self._done:
                    self.evaluate_many([s], "fuzz")
                got = self._answers.get(s)
                if not isinstance(got, list):
                    return False
                want = expected(self.family, *s, standing)
                return any(got != want[c] for c in standing)

            if fuzz.minimal_failure(refutes, dim=o.dim, max_coord=max_coord,
                                    max_length=length, examples=o.examples) is None:
                return

    def run_exhaustive(self) -> None:
        """Every segment with both endpoints in ``[-R, R]^D``."""
        o = self.options
        radius = o.cube if o.cube is not None else DEFAULT_CUBE.get(o.dim, 1)
        side = range(-radius, radius + 1)
        self._say(f"exhaustive: every segment in [-{radius}, {radius}]^{o.dim}")
        self.evaluate_many(((p, q) for p in itertools.product(side, repeat=o.dim)
                            for q in itertools.product(side, repeat=o.dim)), "exhaustive")

    def recheck(self) -> None:
        """Ask a sample, and every counterexample, again in reverse order."""
        r = self.result
        answered = [s for s, got in self._answers.items() if isinstance(got, list)]
        step = max(1, len(answered) // RECHECKED)
        chosen = dict.fromkeys(answered[::step][:RECHECKED])
        chosen.update(dict.fromkeys((m.p, m.q) for m in r.mismatches.values() if m))
        keys = [k for k in chosen if k in self._answers][::-1]
        self._mode = "recheck"
        for s, got in zip(keys, self._fetch(keys, ASKED_TIES), strict=True):
            if got is NOT_ASKED:
                continue
            r.rechecked += 1
            if isinstance(got, list) and got != self._answers[s] and r.nondeterministic is None:
                r.nondeterministic = checker.Nondeterminism(s[0], s[1], self._answers[s], got)

    def run(self) -> FamilyResult:
        """Run the modes in order, each with its share of the failure budget, then
        :meth:`recheck`; the target is released at the end."""
        self._run_all()
        return self.result

