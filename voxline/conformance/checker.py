"""Judge a target against the spec: vectors, bands, ties, fuzz, cube, and the verdict.

A :class:`Check` asks the target for lines (each request once: answers are
cached, so the modes and the policies share them), compares every answer with
the line of every policy in scope (the spec's six and, for a target that is
not policy-aware, each of them after ordering the endpoints: see
:mod:`.policies`), and keeps for each policy the smallest counterexample seen,
ranked by magnitude first (largest ``|coordinate|``, then fewest voxels). It
also records what the answers show (every voxel of every answer judged for
nearness, endpoints, 26-connected, reversal-invariant, centrally symmetric,
their lengths), every failure of the target (crash, exception, hang,
garbage) with the request that caused it, and what was covered: every
request counted in its shape class x magnitude band cell (:mod:`.coverage`).
At the end a sample of the requests, and every counterexample, is asked again
in another order: a target that changes an answer is nondeterministic and
gets no verdict of conformance.

Only requests inside the domain (:mod:`.domain`) are sent. A failure is a
failing case, never the end of the check: it is counted, the smallest is kept,
a dead child is restarted and the check goes on. Only time lost to failures
(hangs, restarts) is budgeted, per mode: past its share of ``Options.budget``
seconds (:data:`BUDGET_SHARE`) a mode stops asking and says so, and the next
mode starts with its own share.
"""

from __future__ import annotations

import itertools
import sys
import time
from collections import Counter
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from voxline.conformance import coverage, geometry, oracle, policies, truth
from voxline.conformance import ties as tie_search
from voxline.conformance.domain import DEFAULT, Domain
from voxline.conformance.protocol import ANY_DIGITS, DECLINED
from voxline.conformance.targets import Answer, Target, TargetError, TargetUnavailable
from voxline.spec import TIES

Point = tuple[int, ...]
Line = list[Point]
MODES = ("vectors", "bands", "ties", "fuzz", "exhaustive")
#: each mode's share of the failure budget (``Options.budget``), in MODES order
BUDGET_SHARE = {"vectors": 0.2, "bands": 0.2, "ties": 0.3, "fuzz": 0.15, "exhaustive": 0.15}
#: requests asked a second time, in another order, to see a nondeterministic target
RECHECKED = 256
#: the longest line a default run asks for (``--max-length``)
MAX_LENGTH = 2**13
#: "held below 2**K" is not said for a first failure below 2**MIN_BREAK_BITS
MIN_BREAK_BITS = 10
#: the half-width of the exhaustive cube [-R, R]^D, by dimension
DEFAULT_CUBE = {2: 4, 3: 2}
#: the largest --cube accepted (the cube is built lazily; this only bounds the numbers)
MAX_CUBE = 2**20
#: failures kept with their message (the smallest one is kept as well)
KEPT_FAILURES = 5
#: requests asked at once (child targets compute them while the checker judges)
BATCH = 256
ERROR = "error"  # the cached answer of a request that failed


class Stopped(Exception):  # noqa: N818 - a request to stop, not an error
    """The check was asked to stop (a signal): raised from inside any mode."""


#: the signal that asked the running checks to stop (0: none)
_STOP = {"signum": 0}


def request_stop(signum: int) -> None:
    """Ask every running check to stop at its next request (from a signal handler)."""
    _STOP["signum"] = signum


def stop_requested() -> int:
    """The signal that asked the checks to stop, or 0."""
    return _STOP["signum"]


def clear_stop() -> None:
    """Forget a stop request (before a new run)."""
    _STOP["signum"] = 0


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
    max_length: int = MAX_LENGTH
    progress: bool = False
    domain: Domain = DEFAULT
    #: seconds lost to failing requests (hangs, restarts) before the check stops asking,
    #: split between the modes in scope by BUDGET_SHARE
    budget: float = 30.0
    #: how far the tie search goes
    tie_sizes: tie_search.Sizes = tie_search.DEFAULT_SIZES
    #: judge int32 requests in batches with voxline's C kernel (:mod:`.truth`); False:
    #: every answer by the exact oracle, one at a time (the same verdict, slower)
    batch_truth: bool = True


def magnitude(p: Point, q: Point) -> int:
    """The largest ``|coordinate|`` of the request."""
    return max(abs(c) for c in (*p, *q))


def _size(p: Point, q: Point) -> tuple[Any, ...]:
    """Smaller is simpler: smaller magnitude, then fewer voxels, then smaller values."""
    coords = [abs(c) for c in (*p, *q)]
    return max(coords), geometry.steps(p, q), sum(coords), p, q


@dataclass(frozen=True)
class Mismatch:
    """A request where the target's line is not the line of policy ``ties``."""

    ties: str
    p: Point
    q: Point
    expected: Line
    received: Line
    index: int

    def size(self) -> tuple[Any, ...]:
        """Smaller is simpler (see :func:`_size`)."""
        return _size(self.p, self.q)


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
class Nondeterminism:
    """A request the target answered differently when asked again."""

    p: Point
    q: Point
    first: Any
    second: Any


@dataclass(frozen=True)
class Same:
    """A stored answer that was the spec's line under ``ties`` (rebuilt when read)."""

    ties: str


@dataclass(frozen=True)
class Failure:
    """The target failed on this request (crash, hang, garbage, exception, decline)."""

    p: Point
    q: Point
    message: str


PROPERTIES = ("endpoints included", "26-connected", "reversal-invariant", "centrally symmetric")


@dataclass
class Result:
    """Everything a check found; :mod:`.report` turns it into text, JSON or JUnit."""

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
    #: the first failures, then the smallest one (at most KEPT_FAILURES + 1)
    errors: list[Failure] = field(default_factory=list)
    failed: int = 0
    smallest_failure: Failure | None = None
    #: requests that got an answer line (a valid one or not), and lines received
    answered: int = 0
    received: int = 0
    #: answers whose length is not n + 1, and those among them that are 6-connected walks
    wrong_length: int = 0
    axis_steps: int = 0
    outside: int = 0
    cases: Counter[str] = field(default_factory=Counter)
    notes: list[str] = field(default_factory=list)
    stopped: str = ""
    unavailable: str = ""
    seconds: float = 0.0
    coverage: coverage.Coverage | None = None
    #: requests asked twice (in another order), and the first that changed its answer
    rechecked: int = 0
    nondeterministic: Nondeterminism | None = None
    #: declined requests inside the domain: how many, and the smallest magnitude declined
    declined: int = 0
    smallest_declined: int | None = None
    #: the largest magnitude of a request that got a valid answer
    largest_answered: int = 0

    @property
    def matching(self) -> list[str]:
        """The policies in scope that every compared answer matched (none if one failed).

        A variant (``start (from the smaller endpoint)``) is listed only when
        its plain policy does not match as well.
        """
        if self.failed or self.unavailable or self.nondeterministic:
            return []
        return _without_redundant(self.answers_match)

    @property
    def answers_match(self) -> list[str]:
        """The policies every answer matched, failures aside."""
        return [t for t in self.scope if self.mismatches[t] is None and self.compared[t]]

    @property
    def verdict(self) -> str:
        """``error`` (the target could not be run or never answered), ``conforms`` or
        ``nonconforming``."""
        if self.unavailable or (self.failed and not self.answered):
            return "error"
        if self.failed or self.nondeterministic:
            return "nonconforming"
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

    @property
    def different_object(self) -> str | None:
        """What the answers are when most have the wrong length (not lines at all)."""
        lines = self.received
        if lines <= 0 or 2 * self.wrong_length <= lines:
            return None
        counted = f"lengths differ on {self.wrong_length} of {lines} requests"
        walk = "4-connected" if self.options.dim == 2 else "6-connected"
        share = (f"{self.axis_steps} of those {self.wrong_length} "
                 f"({100 * self.axis_steps / self.wrong_length:.1f}%) are {walk} walks")
        if self.axis_steps == self.wrong_length:
            lines = "8-connected" if self.options.dim == 2 else "26-connected"
            return f"answers are {walk} traversals, not {lines} lines: {counted}; {share}"
        return f"answers are not nearest-voxel lines of n + 1 voxels: {counted}; {share}"

    def breaks(self) -> tuple[str, int, int] | None:
        """(policy, K, magnitude): the policy that held longest held for every request
        with ``|coordinate| < 2**K``; its first failure was at ``magnitude``.

        ``K`` is claimed only over covered bands (every shape class had answered,
        tied requests in every band up to K: :mod:`.coverage`), and nothing is
        claimed when the first failure is below ``2**MIN_BREAK_BITS`` (that is a
        wrong line, not a size limit).
        """
        failure = magnitude(self.smallest_failure.p, self.smallest_failure.q) if (
            self.smallest_failure) else None
        best: tuple[str, int, int] | None = None
        for t in self.scope:
            m = self.mismatches[t]
            first = [v for v in (failure, m and magnitude(m.p, m.q)) if v is not None]
            if not first or not self.compared[t]:
                continue
            low = min(first)
            if low >= 2**MIN_BREAK_BITS and (best is None or low > best[2]):
                best = (t, low.bit_length() - 1, low)
        if best is None:
            return None
        covered = self.coverage.covered_below() - 1 if self.coverage else best[1]
        k = min(best[1], covered)
        return (best[0], k, best[2]) if k >= MIN_BREAK_BITS else None


def _without_redundant(names: list[str]) -> list[str]:
    plain = {n for n in names if n not in policies.VARIANTS}
    return [n for n in names if n in plain or policies.VARIANTS[n][0] not in plain]


#: rounds of :meth:`Check.shrink` (each at least halves a counterexample's length)
SHRINK_ROUNDS = 24


def pieces(p: Point, q: Point) -> list[tuple[Point, Point]]:
    """The pieces of ``(p, q)`` :meth:`Check.shrink` asks: from ``p`` to the lattice point
    nearest ``p + (q - p) * m / n`` and from ``q`` back toward ``p`` the same way, for
    ``m = 1, 2, 4, ... < n`` (``n`` the steps), and the pieces one step shorter."""
    n = geometry.steps(p, q)

    def toward(a: Point, b: Point, m: int) -> Point:
        return tuple(x + (2 * (y - x) * m + n) // (2 * n) for x, y in zip(a, b, strict=True))

    cuts = [m for m in itertools.takewhile(lambda m: m < n, (2**j for j in range(64)))]
    cuts += [n - 1] if n > 1 else []
    return [s for m in cuts for s in ((p, toward(p, q, m)), (toward(q, p, m), q))]


class Asking:
    """Asking a target under the failure budget: what :class:`Check` and the family
    checker (:class:`~.family.FamilyCheck`) share.

    A subclass sets ``target``, ``options``, ``domain``, ``result`` (with
    ``failed``, ``answered``, ``unavailable``, ``stopped``, ``outside``,
    ``notes``, ``seconds``), ``_mode``, ``_lost``, ``_stopped`` and ``_ended``,
    judges each answer in ``_judge`` (a failure through ``_fail``), and has a
    ``run_MODE`` method per mode and :meth:`recheck`; :attr:`UNASKED` is what a
    request left unasked becomes.
    """

    UNASKED: Any = ERROR
    target: Target
    options: Options
    domain: Domain
    result: Any
    _mode: str
    _lost: float
    _stopped: bool
    _ended: bool

    def _fail(self, p: Point, q: Point, message: str) -> None:
        raise NotImplementedError

    def _judge(self, p: Point, q: Point, answer: Any) -> Any:
        raise NotImplementedError

    def recheck(self) -> None:
        """Ask a sample of the answers again, in another order (after the modes)."""
        raise NotImplementedError

    def shrink(self) -> None:
        """Make the counterexamples found smaller, after the modes (none here)."""

    def _fetch(self, requests: Sequence[tuple[Point, Point]], ties: str, *,
               arrays: bool = False) -> list[Any]:
        """The target's answers to ``requests`` under ``ties``, failures judged
        (``arrays``: see :meth:`.Target.line`).

        After a failure the time lost is counted against the budget before
        the next request; past it, the rest are not asked (and not counted:
        :attr:`UNASKED`).
        """
        judged: list[Any] = []
        while len(judged) < len(requests):
            if stop_requested():
                raise Stopped(stop_requested())
            if self._stopped:
                return judged + [self.UNASKED] * (len(requests) - len(judged))
            rest = requests[len(judged):]
            start, failed = time.monotonic(), self.result.failed
            try:
                raw = self.target.lines(rest, ties, arrays=arrays)
            except TargetUnavailable as exc:
                if not self.result.answered:
                    self.result.unavailable = str(exc)
                p, q = rest[0]
                self._fail(p, q, f"the target cannot be run: {exc}")
                self._stop("the target could not be (re)started", everything=True)
                continue
            judged.extend(self._judge(p, q, a) for (p, q), a in zip(rest, raw, strict=False))
            if self.result.failed > failed:
                self._lost += time.monotonic() - start
                allowed = self._mode_budget()
                if self._lost > allowed:
                    self._stop(f"{self._mode or 'check'}: {self._lost:.0f} s lost to failing "
                               f"requests (hangs, restarts) passed its share of the budget, "
                               f"{allowed:.1f} of {self.options.budget:g} s (--budget)")
        return judged

    def _mode_budget(self) -> float:
        """This mode's share of the failure budget (BUDGET_SHARE, over the modes in
        scope); the recheck, not a mode, has the whole budget."""
        shares = {m: BUDGET_SHARE[m] for m in MODES if m in self.options.modes}
        if self._mode not in shares:
            return self.options.budget
        return self.options.budget * shares[self._mode] / sum(shares.values())

    def _stop(self, why: str, *, everything: bool = False) -> None:
        """Stop asking in this mode (or, ``everything``, in the whole check), saying why."""
        if not self._stopped:
            self._stopped = True
            self.result.stopped = "; ".join(filter(None, (self.result.stopped, why)))
        self._ended = self._ended or everything

    def _begin(self, mode: str) -> None:
        """A mode starts with its own share of the failure budget."""
        self._mode = mode
        self._lost = 0.0
        self._stopped = False

    def _run_all(self) -> None:
        """Run the modes in scope in order (``run_vectors``, ... ``run_exhaustive``), each
        with its share of the failure budget, then ``recheck``; release the target.

        Raises :class:`Stopped` when a signal asked the check to stop (after
        the target's processes are gone)."""
        start = time.perf_counter()
        try:
            for mode in MODES:
                if mode in self.options.modes and not self._ended:
                    self._begin(mode)
                    getattr(self, f"run_{mode}")()
            if not self._ended:
                self._begin("shrink")
                self.shrink()
            if not self._ended:
                self._begin("recheck")
                self.recheck()
        except BaseException:
            if stop_requested():
                raise Stopped(stop_requested()) from None
            raise
        finally:
            self.target.close()
            self.result.seconds = time.perf_counter() - start
        if stop_requested():
            raise Stopped(stop_requested())
        if self.result.outside:
            self.result.notes.append(f"{self.result.outside} requests outside the domain "
                                     f"{self.domain.name} were not sent")


class Check(Asking):
    """One run of the checker on one target; :meth:`run` returns the :class:`Result`."""

    def __init__(self, target: Target, options: Options) -> None:
        self.target = target
        self.options = options
        if options.ties == "auto":
            scope = target.policies + (() if target.policy_aware else policies.all_variants())
        elif options.ties in target.policies or (
                options.ties in policies.VARIANTS and not target.policy_aware):
            scope = (options.ties,)
        else:
            raise ValueError(f"{target.label} does not support ties={options.ties!r}; "
                             f"it supports {', '.join(target.policies)}")
        self.domain = options.domain
        if target.int64_only and (self.domain.bound is None or self.domain.bound > 2**63 - 1):
            self.domain = Domain("int64", 2**63 - 1)
        if hasattr(target, "max_digits") and options.domain.bound is None:
            target.max_digits = ANY_DIGITS
        self.result = Result(target.label, options, scope, dict.fromkeys(scope),
                             policy_aware=target.policy_aware)
        if self.domain is not options.domain:
            self.result.notes.append("lib: targets take int64 coordinates: domain int64")
        self.max_length = self.domain.clip(options.max_length)
        self.result.coverage = coverage.Coverage(options.dim, coverage.top_band(self.domain),
                                                 self.max_length)
        self._answers: dict[tuple[Point, Point, str | None], Answer | Same | str] = {}
        self._batch_truth = options.batch_truth and not target.policy_aware and (
            truth.available())
        self._outcomes: dict[tuple[Point, Point], dict[str, bool | None]] = {}
        #: the size of each policy's smallest counterexample so far
        self._best: dict[str, tuple[Any, ...]] = {}
        self._lost = 0.0
        self._mode = ""
        self._mute = False
        #: the current mode stopped asking (its budget is spent) / the whole check did
        self._stopped = False
        self._ended = False
        self._last_progress = time.monotonic()

    # -- asking the target -------------------------------------------------------------
    def _fail(self, p: Point, q: Point, message: str) -> None:
        r = self.result
        found = Failure(p, q, message)
        r.failed += 1
        if r.smallest_failure is None or _size(p, q) < _size(r.smallest_failure.p,
                                                              r.smallest_failure.q):
            r.smallest_failure = found
        if len(r.errors) < KEPT_FAILURES:
            r.errors.append(found)

    def _judge(self, p: Point, q: Point, answer: Answer | TargetError) -> Answer | str:
        if isinstance(answer, TargetError):
            self.result.answered += answer.answered
            self._fail(p, q, str(answer))
            return ERROR
        self.result.answered += 1
        if answer is DECLINED:
            r = self.result
            r.declined += 1
            size = magnitude(p, q)
            if r.smallest_declined is None or size < r.smallest_declined:
                r.smallest_declined = size
            self._fail(p, q, "declined ('overflow') a request inside the domain "
                       f"{self.domain.name}")
            return ERROR
        self.result.largest_answered = max(self.result.largest_answered, magnitude(p, q))
        return answer

    def answer(self, p: Point, q: Point, ties: str, expected: dict[str, Line]) -> Answer | str:
        """The target's (cached) answer; what it shows is recorded on first sight."""
        key = (p, q, ties if self.target.policy_aware else None)
        if key not in self._answers:
            self._store(key, self._fetch([(p, q)], ties)[0], expected)
        return self._answers[key]

    def _store(self, key: tuple[Point, Point, str | None], got: Answer | str,
               expected: dict[str, Line]) -> None:
        self._answers[key] = got
        if isinstance(got, list):
            self._inspect(key[0], key[1], key[2], got, expected)

    def _stored(self, key: tuple[Point, Point, str | None]) -> Line | None:
        """The stored answer line of ``key`` (rebuilt by the oracle if :class:`Same`)."""
        got = self._answers.get(key)
        if isinstance(got, Same):
            return oracle.lines_of(key[0], key[1], (got.ties,))[got.ties]
        return got if isinstance(got, list) else None

    def _inspect(self, p: Point, q: Point, ties: str | None, got: Line,
                 expected: dict[str, Line]) -> None:
        """Record whether ``got`` is nearest and, for the properties, what it shows.

        A line equal to the line of some policy is nearest by the definition,
        so only the others are measured. The properties of a policy-aware
        target are those of its lines under the first policy in scope.
        """
        r = self.result

        def at(index: int, line: Line = got) -> Violation:
            return Violation(p, q, index, line, ties)

        r.received += 1
        if len(got) != geometry.steps(p, q) + 1:
            r.wrong_length += 1
            r.axis_steps += geometry.not_6_connected(got) is None
        if any(got == line for line in {id(v): v for v in expected.values()}.values()):
            r.nearest.see(None, at)
        else:
            r.nearest.see(geometry.far_from_segment(p, q, got), at)
        self._properties(p, q, ties, got)

    def _properties(self, p: Point, q: Point, ties: str | None, got: Line) -> None:
        """Measure the properties on ``got`` (not in the tie search: it is too large)."""
        r = self.result
        if (ties is not None and ties != r.scope[0]) or self._mode == "ties":
            return

        def at(index: int, line: Line = got) -> Violation:
            return Violation(p, q, index, line, ties)

        r.properties["endpoints included"].see(geometry.missing_endpoint(p, q, got), at)
        r.properties["26-connected"].see(geometry.not_26_connected(got), at)
        r.properties["centrally symmetric"].see(geometry.not_centrally_symmetric(p, q, got), at)
        back = self._stored((q, p, ties))
        if back is not None and p != q:
            r.properties["reversal-invariant"].see(geometry.not_reversal_of(got, back), at)

    # -- judging segments --------------------------------------------------------------
    def _wanted(self, p: Point, q: Point) -> bool:
        if (p, q) in self._outcomes:
            return False
        if not self.domain.contains(p, q):
            self.result.outside += 1
            return False
        return True

    def evaluate(self, p: Point, q: Point, mode: str,
                 expected: dict[str, Line] | None = None) -> dict[str, bool | None]:
        """Per policy in scope: True (matches), False (differs), None (no answer)."""
        if (p, q) in self._outcomes:
            return self._outcomes[(p, q)]
        if not self._wanted(p, q):
            return {}
        self._mode = mode
        return self._judge_segment(p, q, mode, expected)

    def evaluate_many(self, segments: Iterable[tuple[Point, Point]], mode: str,
                      given: dict[tuple[Point, Point], dict[str, Line]] | None = None) -> None:
        """:meth:`evaluate` every segment, asking the target in batches."""
        self._mode = mode
        batch: dict[tuple[Point, Point], None] = {}
        for segment in segments:
            if self._stopped:
                return
            if segment not in batch and self._wanted(*segment):
                batch[segment] = None
            if len(batch) >= BATCH:
                self._evaluate_batch(list(batch), mode, given)
                batch = {}
        if batch:
            self._evaluate_batch(list(batch), mode, given)

    def _evaluate_batch(self, batch: list[tuple[Point, Point]], mode: str,
                        given: dict[tuple[Point, Point], dict[str, Line]] | None) -> None:
        if self._batch_truth and given is None:
            batch = self._evaluate_matching(batch, mode)
        names = (None,) if not self.target.policy_aware else self.result.scope
        wants = {s: self._expected(*s, given) for s in batch}
        for ties_ in names:
            todo = [s for s in batch if (*s, ties_) not in self._answers]
            if not todo:
                continue
            answers = self._fetch(todo, ties_ or self.result.scope[0])
            for (p, q), got in zip(todo, answers, strict=True):
                self._store((p, q, ties_), got, wants[(p, q)])
        for p, q in batch:
            self._judge_segment(p, q, mode, wants[(p, q)])
        self._progress(mode)

    def _evaluate_matching(self, batch: list[tuple[Point, Point]], mode: str
                           ) -> list[tuple[Point, Point]]:
        """Ask the int32 requests of ``batch`` and judge at once (:mod:`.truth`) every
        answer that is the spec's line under some policy; return the other requests,
        their answers stored, for the exact path (the oracle, one at a time)."""
        todo = [s for s in batch if (*s, None) not in self._answers and truth.eligible(*s)]
        if not todo:
            return batch
        got = self._fetch(todo, self.result.scope[0], arrays=True)
        arrays = [(s, a) for s, a in zip(todo, got, strict=True) if isinstance(a, np.ndarray)]
        asked = [s for s, _ in arrays]
        found = truth.matches(asked, [a for _, a in arrays])
        rows = dict(zip(asked, zip(found.tolist(), truth.tied(asked), strict=True),
                        strict=True)) if asked else {}
        done: set[tuple[Point, Point]] = set()
        for (p, q), a in zip(todo, got, strict=True):  # stored in request order
            row, tie = rows.get((p, q), ((), False))
            if isinstance(a, np.ndarray) and any(row):
                self._judge_matching(p, q, a, dict(zip(TIES, row, strict=True)), mode, tie)
                done.add((p, q))
                continue
            line = [tuple(v) for v in a.tolist()] if isinstance(a, np.ndarray) else a
            self._store((p, q, None), line, policies.expected(p, q, self.result.scope))
        return [s for s in batch if s not in done]

    def _judge_matching(self, p: Point, q: Point, got: np.ndarray, same: dict[str, bool],
                        mode: str, tie: bool) -> None:
        """Record an answer equal to the spec's line under some policy (``same[t]``: under
        policy ``t``; ``tie``: the line has a tie step), as :meth:`_inspect` and
        :meth:`_judge_segment` would."""
        r = self.result
        self._answers[(p, q, None)] = Same(next(t for t in TIES if same[t]))
        r.received += 1
        r.nearest.see(None, lambda index: None)  # a policy's line is nearest by definition
        line: Line | None = None
        if mode != "ties":
            line = [tuple(v) for v in got.tolist()]
            self._properties(p, q, None, line)
        outcome = {name: same[base] for name, base in zip(
            r.scope, policies.bases(p, q, r.scope), strict=True)}
        r.compared.update(outcome.keys())
        differing = [name for name, matches in outcome.items() if not matches]
        r.differing.update(differing)
        size = _size(p, q) if differing else None
        for name in differing:
            if name not in self._best or size < self._best[name]:
                line = line or [tuple(v) for v in got.tolist()]
                want = policies.expected(p, q, (name,))[name]
                if want == line:
                    raise RuntimeError(f"voxline.lines and the spec disagree on {p} -> {q} "
                                       f"under {name}: the checker cannot judge here")
                self._best[name] = size
                index = geometry.first_difference(want, line)
                r.mismatches[name] = Mismatch(name, p, q, want, line, index or 0)
        self._outcomes[(p, q)] = outcome
        r.cases[mode] += 1
        self._count(p, q, outcome, tie)

    def _expected(self, p: Point, q: Point,
                  given: dict[tuple[Point, Point], dict[str, Line]] | None) -> dict[str, Line]:
        known = given.get((p, q)) if given else None
        if known is not None and all(t in known for t in self.result.scope):
            return known
        return policies.expected(p, q, self.result.scope)

    def _judge_segment(self, p: Point, q: Point, mode: str,
                       expected: dict[str, Line] | None) -> dict[str, bool | None]:
        r = self.result
        want = expected if expected is not None and all(t in expected for t in r.scope) else (
            policies.expected(p, q, r.scope))
        outcome: dict[str, bool | None] = {}
        size = None
        shared = None if self.target.policy_aware else self.answer(p, q, r.scope[0], want)
        same: dict[tuple[int, int], bool] = {}  # policies share line objects: compare once
        for t in r.scope:
            got = shared if shared is not None else self.answer(p, q, t, want)
            if not isinstance(got, list):
                outcome[t] = None
                continue
            r.compared[t] += 1
            key = (id(got), id(want[t]))
            if key not in same:
                same[key] = got == want[t]
            outcome[t] = matches = same[key]
            if matches:
                continue
            r.differing[t] += 1
            size = size or _size(p, q)
            if t not in self._best or size < self._best[t]:
                self._best[t] = size
                index = geometry.first_difference(want[t], got)
                r.mismatches[t] = Mismatch(t, p, q, want[t], got, index or 0)
        self._outcomes[(p, q)] = outcome
        r.cases[mode] += 1
        self._count(p, q, outcome)
        return outcome

    def _count(self, p: Point, q: Point, outcome: dict[str, bool | None],
               tie: bool | None = None) -> None:
        """Count the request in its coverage cell (:mod:`.coverage`); ``tie``: whether the
        line has a tie step, if known."""
        answered = any(v is not None for v in outcome.values())
        if self.options.ties == "auto":
            failed = not any(outcome.values())
        else:
            failed = outcome.get(self.options.ties) is not True
        if tie is None:
            n = geometry.steps(p, q)
            tie = any(tie_search.has_tie(abs(b - a), n) for a, b in zip(p, q, strict=True))
        assert self.result.coverage is not None
        self.result.coverage.count(p, q, answered=answered, tie=tie, failed=failed)

    # -- the modes ---------------------------------------------------------------------
    def _say(self, text: str) -> None:
        """A progress line on stderr; a closed stderr ends the progress, not the check."""
        if self.options.progress and not self._mute:
            try:
                print(f"voxline check: {self.target.label}: {text}", file=sys.stderr,
                      flush=True)
            except (BrokenPipeError, ValueError, OSError):
                self._mute = True

    def _progress(self, mode: str) -> None:
        now = time.monotonic()
        if now - self._last_progress >= 5.0:
            self._last_progress = now
            self._say(f"{mode}: {self.result.cases[mode]} segments so far, "
                      f"{self.result.failed} failed requests")

    def run_vectors(self) -> None:
        """Every valid vector of the dimension inside the domain, each segment asked once."""
        from voxline.conformance import vectors

        grouped: dict[tuple[Point, Point], dict[str, Line]] = {}
        for ties_, test in vectors.valid_tests(self.options.dim):
            key = (tuple(test["p"]), tuple(test["q"]))
            grouped.setdefault(key, {})[ties_] = [tuple(v) for v in test["voxels"]]
        self._say(f"vectors: {len(grouped)} segments")
        self.evaluate_many(grouped, "vectors", grouped)

    def run_bands(self) -> None:
        """Requests built in every magnitude band and length band (:mod:`.bands`)."""
        from voxline.conformance import bands

        top = coverage.top_band(self.domain)
        self._say(f"bands: every |coordinate| bit length 0-{top} and every length bit length "
                  f"0-{coverage.band(self.max_length)}, every shape class and octant")
        self.evaluate_many(bands.requests(self.options.dim, self.domain, self.max_length),
                           "bands")

    def run_ties(self) -> None:
        """Every line shape with a tie up to a size, in every octant (:mod:`.ties`)."""
        z = self.options.tie_sizes
        top = z.max_2d if self.options.dim == 2 else z.max_3d
        self._say(f"ties: every tie shape up to n = {top}"
                  f"{f' (planar up to {z.max_2d})' if self.options.dim == 3 else ''}, every "
                  f"octant, from the origin (and 3 offsets up to n = {z.max_offset_n})")
        self.evaluate_many(self._tie_requests(), "ties")

    def _tie_requests(self) -> Iterator[tuple[Point, Point]]:
        """The tie search, ended early once it cannot find anything smaller.

        Requests come in increasing ``n`` and their magnitude is at least
        ``n - SMALL_OFFSET``, so once every policy in scope has a counterexample
        and ``n`` passes the largest of their magnitudes by that much, no later
        request can be a smaller counterexample (nor move where it breaks).
        """
        r = self.result
        for p, q in tie_search.requests(self.options.dim, self.options.tie_sizes):
            if all(r.mismatches[t] for t in r.scope):
                worst = max(magnitude(m.p, m.q) for m in r.mismatches.values() if m)
                if geometry.steps(p, q) > worst + tie_search.SMALL_OFFSET:
                    r.notes.append(f"ties: ended at n = {geometry.steps(p, q)}: every policy "
                                   "already had a smaller counterexample")
                    return
            yield p, q

    def _unrefuted(self) -> list[str]:
        return [t for t in self.result.scope if self.result.mismatches[t] is None]

    def run_fuzz(self) -> None:
        """Hypothesis search for a segment that refutes a policy still standing.

        One search per round, until every policy in scope is refuted or a
        search of ``examples`` segments finds nothing; each hit is shrunk.
        """
        try:
            from voxline.conformance import fuzz
        except ImportError:
            self.result.notes.append(
                "fuzz skipped: it needs hypothesis (pip install 'voxline[test]')")
            return
        o = self.options
        max_coord = self.domain.clip(o.max_coord)
        length = min(self.max_length, max_coord)
        self._say(f"fuzz: up to {o.examples} segments per round, |coordinate| <= {max_coord}")
        rounds = 0
        while self._unrefuted() and not self._stopped and rounds < len(self.result.scope):
            standing = self._unrefuted()
            rounds += 1

            def refutes(s: tuple[Point, Point], standing: list[str] = standing) -> bool:
                outcome = self.evaluate(s[0], s[1], "fuzz")
                return any(outcome.get(t) is False for t in standing)

            if fuzz.minimal_failure(refutes, dim=o.dim, max_coord=max_coord,
                                    max_length=length, examples=o.examples) is None:
                break

    def _cube(self) -> tuple[int, Iterator[tuple[Point, Point]]]:
        radius = self.options.cube if self.options.cube is not None else (
            DEFAULT_CUBE.get(self.options.dim, 1))
        side = range(-radius, radius + 1)
        dim = self.options.dim

        def pairs() -> Iterator[tuple[Point, Point]]:
            for p in itertools.product(side, repeat=dim):
                for q in itertools.product(side, repeat=dim):
                    yield p, q
        return radius, pairs()

    def run_exhaustive(self) -> None:
        """Every segment with both endpoints in the cube ``[-R, R]^D`` (built lazily)."""
        radius, pairs = self._cube()
        count = (2 * radius + 1) ** (2 * self.options.dim)
        self._say(f"exhaustive: {count} segments in [-{radius}, {radius}]^{self.options.dim}")
        self.evaluate_many(pairs, "exhaustive")

    def shrink(self) -> None:
        """Ask pieces of every policy's counterexample, until none of them fails.

        A piece runs from one end of the counterexample to a lattice point
        near 1/2, 1/4, ... of the way to the other end, so it lies in the
        bounding box of the segment: its magnitude is no larger and it has
        fewer voxels. One that fails is a smaller counterexample (the ranking
        keeps it); a counterexample the modes found on a long line (the band
        mode's requests come in every length) is so cut down to a short one.
        """
        for _ in range(SHRINK_ROUNDS):
            found = {(m.p, m.q) for m in self.result.mismatches.values() if m is not None}
            self.evaluate_many([s for p, q in sorted(found) for s in pieces(p, q)], "shrink")
            if found == {(m.p, m.q) for m in self.result.mismatches.values() if m is not None}:
                return

    def recheck(self) -> None:
        """Ask a sample of the answered requests again, in reverse order, and every
        counterexample: a changed answer makes the target nondeterministic (no verdict
        of conformance), reported with the request and both answers."""
        r = self.result
        answered = [key for key, got in self._answers.items() if isinstance(got, list | Same)]
        step = max(1, len(answered) // RECHECKED)
        chosen = dict.fromkeys(answered[::step][:RECHECKED])
        wrong = {(m.p, m.q) for m in r.mismatches.values() if m is not None}
        chosen.update(dict.fromkeys(k for k in self._answers if k[:2] in wrong))
        keys = list(chosen)[::-1]
        for ties_ in dict.fromkeys(k[2] for k in keys):
            group = [k for k in keys if k[2] == ties_]
            again = self._fetch([k[:2] for k in group], ties_ or r.scope[0])
            for key, got in zip(group, again, strict=True):
                r.rechecked += 1
                first = self._stored(key) or self._answers[key]
                if isinstance(got, list) and got != first and r.nondeterministic is None:
                    r.nondeterministic = Nondeterminism(key[0], key[1], first, got)

    def run(self) -> Result:
        """Run the modes in order (vectors, bands, ties, fuzz, exhaustive), each with its
        share of the failure budget, then :meth:`recheck`, then release the target.

        Raises :class:`Stopped` when a signal asked the check to stop (after
        the target's processes are gone).
        """
        self._run_all()
        return self.result

