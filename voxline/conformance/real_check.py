"""Judge a target on float64 endpoints (``voxline check --endpoints float64``).

The target receives float64 endpoints (:mod:`.real_protocol`; ``python:``
targets get Python floats, ``lib:`` targets ``const double p[D], q[D]``) and
answers with integer voxels as for integer endpoints. Every answer is compared
with the exact spec's answer under every policy in scope (the six tie policies
of ``spec.real.line``, the corner policies of ``spec.real_walk.walk``, or
``spec.real_supercover.supercover``; :mod:`.real_oracle`). The requests come
mode by mode from :mod:`.real_requests`; then every policy's smallest
counterexample is shrunk (:meth:`RealCheck.shrink`: smallest |coordinates|
first, then fewest voxels) by asking the target simpler requests, and a sample
of the answers, and every counterexample, is asked again in reverse order: a
changed answer is NONDETERMINISTIC and no verdict of conformance.

A failure (crash, hang, exception, garbage, a decline) is a failing request,
never the checker's end; past ``Options.budget`` seconds lost to failures a
mode stops asking and the report says so.
"""

from __future__ import annotations

import math
import sys
import time
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from voxline.conformance import checker, real_oracle, real_requests
from voxline.conformance.checker import Options, Stopped, stop_requested
from voxline.conformance.protocol import ANY_DIGITS, DECLINED
from voxline.conformance.real_protocol import as_format, request_line, room
from voxline.conformance.targets import ChildTarget, Target, TargetError, TargetUnavailable

Point = tuple[float, ...]
Segment = tuple[Point, Point]
Voxels = list[tuple[int, ...]]
BATCH = 256
RECHECKED = 256
#: requests the shrinker may ask, per policy it shrinks for
SHRINK_ASKS = 400
NOT_ASKED = "not asked"
#: the longest supercover asked for (the checker's oracle is the spec, in Python)
SUPERCOVER_LENGTH = 2**10
#: a lib: target writes int64 voxels: requests with a larger |coordinate| are not sent
INT64_VOXELS = 2**63 - 1
MODES = checker.MODES


def magnitude(p: Point, q: Point) -> Fraction:
    return max(abs(Fraction(c)) for c in (*p, *q))


def size(p: Point, q: Point, voxels: int = 0) -> tuple[Any, ...]:
    """Smaller is simpler: |coordinates| (by the power of two above the largest, every
    one below 1 counted as 1: 0.25 is as small as 1e-309), then voxels, then the
    binary digits after the point, then the sum of |coordinates|."""
    coords = [abs(Fraction(c)) for c in (*p, *q)]
    top = max(coords)
    scale = 0 if top <= 1 else (math.ceil(top) - 1).bit_length()
    bits = sum(c.denominator.bit_length() for c in coords)
    return scale, voxels, bits, sum(coords), p, q


def has_half(p: Point, q: Point) -> bool:
    """An endpoint lies on a face (some coordinate half way between two integers)."""
    return any((2 * Fraction(c)).denominator == 1 and (2 * Fraction(c)).numerator % 2
               for c in (*p, *q))


@dataclass(frozen=True)
class Counterexample:
    """A request where the answer is not ``policy``'s."""

    policy: str
    p: Point
    q: Point
    expected: Voxels
    received: Voxels

    @property
    def index(self) -> int:
        """The first index where the two differ."""
        for i, (a, b) in enumerate(zip(self.expected, self.received, strict=False)):
            if a != b:
                return i
        return min(len(self.expected), len(self.received))


@dataclass
class Cell:
    """One (magnitude group, shape class) cell of the coverage."""

    sent: int = 0
    answered: int = 0
    ties: int = 0
    failures: int = 0


@dataclass
class RealResult:
    """Everything a float64 check found; :mod:`.real_report` prints it."""

    target: str
    family: str
    policy: str
    float_format: str
    options: Options
    scope: tuple[str, ...]
    mismatches: dict[str, Counterexample | None]
    #: per policy, the smallest counterexample with no endpoint on a face (where a
    #: float code's failure is its arithmetic, not its end-voxel rule); not shrunk
    off_face: dict[str, Counterexample | None] = field(default_factory=dict)
    compared: Counter[str] = field(default_factory=Counter)
    differing: Counter[str] = field(default_factory=Counter)
    integer_compared: int = 0
    integer_differing: Counter[str] = field(default_factory=Counter)
    failed: int = 0
    errors: list[checker.Failure] = field(default_factory=list)
    smallest_failure: checker.Failure | None = None
    answered: int = 0
    cases: Counter[str] = field(default_factory=Counter)
    cells: dict[tuple[str, str], Cell] = field(default_factory=dict)
    rechecked: int = 0
    nondeterministic: checker.Nondeterminism | None = None
    notes: list[str] = field(default_factory=list)
    stopped: str = ""
    unavailable: str = ""
    seconds: float = 0.0
    #: a lib: target: no request with a |coordinate| of 2**63 or more is sent
    int64_voxels: bool = False

    @property
    def matching(self) -> list[str]:
        """The policies every answer matched (none after a failure or nondeterminism)."""
        if self.failed or self.unavailable or self.nondeterministic:
            return []
        return [c for c in self.scope if self.mismatches[c] is None and self.compared[c]]

    @property
    def integer_matching(self) -> list[str]:
        """The policies every integer-valued request's answer matched."""
        if not self.integer_compared:
            return []
        return [c for c in self.scope if not self.integer_differing[c]]

    @property
    def verdict(self) -> str:
        if self.unavailable or (self.failed and not self.answered):
            return "error"
        if self.failed or self.nondeterministic:
            return "nonconforming"
        if self.policy == "auto":
            return "conforms" if self.matching else "nonconforming"
        return "conforms" if self.policy in self.matching else "nonconforming"

    @property
    def counterexample(self) -> Counterexample | None:
        """For the policy asked for; with ``auto`` the smallest over the policies."""
        if self.policy != "auto":
            return self.mismatches.get(self.policy)
        if self.matching:
            return None
        found = [m for m in self.mismatches.values() if m is not None]
        return min(found, key=lambda m: size(m.p, m.q, len(m.expected))) if found else None

    def uncovered(self) -> list[tuple[str, str]]:
        """The cells with no answered request (the origin's group has one class only)."""
        from voxline.conformance.coverage import CLASSES

        length = min(self.options.max_length, SUPERCOVER_LENGTH if self.family == "supercover"
                     else 2**13)
        return [(g, c) for g, low, _hi in real_requests.GROUPS[1:]
                for c in CLASSES[self.options.dim]
                if not self.cells.get((g, c), Cell()).answered
                and real_requests.buildable(g, c, self.options.dim, length)
                and not (self.int64_voxels and low >= 63)]


class RealTarget(ChildTarget):
    """A ``cmd:``, ``python:`` or ``lib:`` target sent float64 endpoints."""

    def __init__(self, argv: Sequence[str], label: str, dim: int, timeout: float,
                 float_format: str, *, handshake: bool = False) -> None:
        super().__init__(argv, label, dim, timeout, handshake=handshake)
        self.float_format = float_format
        self.max_digits = ANY_DIGITS  # a float64 of 1e300 lies in a voxel of 301 digits

    def _request(self, p: Any, q: Any) -> bytes:
        return request_line(p, q, self.float_format)

    def _limit(self, p: Any, q: Any) -> int:
        digits = len(str(math.ceil(magnitude(p, q))))  # of the largest voxel coordinate
        return 2 * (digits + 2) * room(p, q) * self._dim + 16384


def real_target(text: str, *, dim: int, timeout: float, float_format: str = "repr") -> Target:
    """The target named by ``text`` (``python:``, ``cmd:`` or ``lib:``), sent floats."""
    from voxline.conformance import targets

    float_format = as_format(float_format)
    parsed = targets.parse_target(text, dim=dim, timeout=timeout)
    if not isinstance(parsed, ChildTarget):
        raise TargetUnavailable("--endpoints float64 takes python:, cmd: or lib: targets "
                                f"(for the project's own: python:examples/real_exact.py:line), "
                                f"got {text!r}")
    argv = parsed._argv  # noqa: SLF001 - the same child, the float worker module
    if argv[1:3] == ["-m", "voxline.conformance.worker"]:
        argv[2] = "voxline.conformance.real_worker"
    made = RealTarget(argv, parsed.label, dim, timeout, float_format,
                      handshake=parsed._handshake)  # noqa: SLF001
    made.int64_only = parsed.int64_only
    return made


class RealCheck:
    """One float64 check of one target; :meth:`run` returns the :class:`RealResult`."""

    def __init__(self, target: Target, options: Options, family: str = "line",
                 policy: str = "auto", *, exact_oracle: bool = False) -> None:
        scope = real_oracle.scope_of(family, options.dim)
        if family == "supercover":
            policy = "auto"
        if policy != "auto" and policy not in scope:
            raise ValueError(f"the policy must be auto or one of {', '.join(scope)} for "
                             f"--family {family}, got {policy!r}")
        self.target = target
        self.options = options
        self.family = family
        self.exact_oracle = exact_oracle
        self.result = RealResult(target.label, family, policy,
                                 getattr(target, "float_format", "repr"), options, scope,
                                 dict.fromkeys(scope), int64_voxels=target.int64_only)
        self._answers: dict[Segment, Voxels | str] = {}
        self._best: dict[tuple[str, bool], tuple[Any, ...]] = {}
        self._lost = 0.0
        self._beyond_int64 = 0
        self._stopped = False
        self._ended = False
        self._mode = ""
        self._last_say = time.monotonic()

    # -- asking --------------------------------------------------------------------
    def _fail(self, p: Point, q: Point, message: str) -> None:
        r = self.result
        found = checker.Failure(p, q, message)  # type: ignore[arg-type]
        r.failed += 1
        if r.smallest_failure is None or size(p, q) < size(r.smallest_failure.p,  # type: ignore[arg-type]
                                                           r.smallest_failure.q):  # type: ignore[arg-type]
            r.smallest_failure = found
        if len(r.errors) < checker.KEPT_FAILURES:
            r.errors.append(found)

    def _judged(self, p: Point, q: Point, answer: Any) -> Voxels | str:
        if isinstance(answer, TargetError):
            self.result.answered += answer.answered
            self._fail(p, q, str(answer))
            return checker.ERROR
        self.result.answered += 1
        if answer is DECLINED:
            self._fail(p, q, "declined ('overflow') a float64 request")
            return checker.ERROR
        return answer  # type: ignore[no-any-return]

    def _fetch(self, requests: Sequence[Segment]) -> list[Voxels | str]:
        got: list[Voxels | str] = []
        while len(got) < len(requests):
            if stop_requested():
                raise Stopped(stop_requested())
            if self._stopped:
                return got + [NOT_ASKED] * (len(requests) - len(got))
            rest = requests[len(got):]
            start, failed = time.monotonic(), self.result.failed
            try:
                raw = self.target.lines(rest, "symmetric")  # type: ignore[arg-type]
            except TargetUnavailable as exc:
                if not self.result.answered:
                    self.result.unavailable = str(exc)
                self._fail(*rest[0], f"the target cannot be run: {exc}")
                self._stop("the target could not be (re)started", everything=True)
                continue
            got.extend(self._judged(p, q, a) for (p, q), a in zip(rest, raw, strict=False))
            if self.result.failed > failed:
                self._lost += time.monotonic() - start
                share = self._mode_budget()
                if self._lost > share:
                    self._stop(f"{self._mode}: {self._lost:.0f} s lost to failing requests "
                               f"passed its share of the budget, {share:.1f} of "
                               f"{self.options.budget:g} s (--budget)")
        return got

    def _mode_budget(self) -> float:
        shares = {m: checker.BUDGET_SHARE[m] for m in MODES if m in self.options.modes}
        if self._mode not in shares:
            return self.options.budget
        return self.options.budget * shares[self._mode] / sum(shares.values())

    def _stop(self, why: str, *, everything: bool = False) -> None:
        if not self._stopped:
            self._stopped = True
            self.result.stopped = "; ".join(filter(None, (self.result.stopped, why)))
        self._ended = self._ended or everything

    # -- judging -------------------------------------------------------------------
    def evaluate_many(self, segments: Iterable[Segment], mode: str) -> None:
        """Ask and judge every segment not judged before, in batches."""
        self._mode = mode
        batch: list[Segment] = []
        for s in segments:
            if self._stopped:
                return
            if s in self._answers or s in batch:
                continue
            if self.target.int64_only and magnitude(*s) >= INT64_VOXELS:
                self._beyond_int64 += 1
                continue
            batch.append(s)
            if len(batch) >= BATCH:
                self._batch(batch, mode)
                batch = []
        if batch and not self._stopped:
            self._batch(batch, mode)

    def _batch(self, batch: list[Segment], mode: str) -> None:
        answers = self._fetch(batch)
        asked = [(s, a) for s, a in zip(batch, answers, strict=True) if a is not NOT_ASKED]
        wants = real_oracle.expected(self.family, self.result.scope, [s for s, _ in asked],
                                     exact=self.exact_oracle)
        for (s, got), want in zip(asked, wants, strict=True):
            self._answers[s] = got
            self.judge(s[0], s[1], got, want, mode)
        self._say_progress(mode)

    def judge(self, p: Point, q: Point, got: Voxels | str, want: dict[str, Voxels],
              mode: str) -> None:
        """Compare one answer with every policy's; record what it shows."""
        r = self.result
        r.cases[mode] += 1
        cell = r.cells.setdefault((real_requests.group_of(p, q),
                                   real_requests.shape_class(p, q)), Cell())
        cell.sent += 1
        distinct = {tuple(v) for v in want.values()}
        cell.ties += len(distinct) > 1 or has_half(p, q)
        if not isinstance(got, list):
            cell.failures += 1
            return
        cell.answered += 1
        integer = real_requests.integer_valued(p, q)
        r.integer_compared += integer
        matched = []
        for c in r.scope:
            r.compared[c] += 1
            if got == want[c]:
                matched.append(c)
                continue
            r.differing[c] += 1
            if integer:
                r.integer_differing[c] += 1
            self._mismatch(c, p, q, got, want[c])
        if not matched if r.policy == "auto" else r.policy not in matched:
            cell.failures += 1

    def _mismatch(self, c: str, p: Point, q: Point, got: Voxels, batch: Voxels) -> None:
        keys = [(c, False)] + ([(c, True)] if not has_half(p, q) else [])
        estimate = size(p, q, len(batch))
        keys = [k for k in keys if k not in self._best or estimate < self._best[k]]
        if not keys:
            return
        want = real_oracle.exact_one(self.family, c, p, q)  # every kept one, exactly
        if got == want or want != batch:
            raise RuntimeError(f"the batch oracle and the spec disagree on p {p} q {q} "
                               f"({self.family} {c}): a bug in voxline, please report it")
        found = Counterexample(c, p, q, want, got)
        for key in keys:
            self._best[key] = size(p, q, len(want))
            (self.result.off_face if key[1] else self.result.mismatches)[c] = found

    def _say_progress(self, mode: str) -> None:
        now = time.monotonic()
        if self.options.progress and now - self._last_say >= 5.0:
            self._last_say = now
            self._say(f"{mode}: {self.result.cases[mode]} segments so far, "
                      f"{self.result.failed} failed requests")

    def _say(self, text: str) -> None:
        if self.options.progress:
            try:
                print(f"voxline check --endpoints float64: {self.target.label}: {text}",
                      file=sys.stderr, flush=True)
            except (BrokenPipeError, ValueError, OSError):
                pass

    # -- the modes -----------------------------------------------------------------
    def run_vectors(self) -> None:
        self.evaluate_many(real_requests.vectors(self.options.dim), "vectors")

    def run_bands(self) -> None:
        self.evaluate_many(real_requests.bands(self.options.dim, self._length()), "bands")

    def run_ties(self) -> None:
        self.evaluate_many(real_requests.ties(self.options.dim, self._length()), "ties")

    def run_fuzz(self) -> None:
        self.evaluate_many(real_requests.fuzz(self.options.dim, self._length(),
                                              self.options.examples), "fuzz")

    def run_exhaustive(self) -> None:
        self.evaluate_many(real_requests.exhaustive(self.options.dim, self.options.cube),
                           "exhaustive")

    def _length(self) -> int:
        """The longest line asked for: ``--max-length``, at most 2**13, and 2**10 for the
        supercover (its spec, the oracle, takes seconds per line of thousands of steps)."""
        return min(self.options.max_length, SUPERCOVER_LENGTH if self.family == "supercover"
                   else 2**13)

    # -- shrinking -----------------------------------------------------------------
    def shrink(self) -> None:
        """Ask simpler requests than each policy's counterexample until none is smaller."""
        for c in self.result.scope:
            asked = 0
            while asked < SHRINK_ASKS and not self._stopped:
                found = self.result.mismatches[c]
                if found is None:
                    break
                here = size(found.p, found.q, len(found.expected))
                tried = [s for s in dict.fromkeys(simpler(found.p, found.q))
                         if s not in self._answers and size(*s) < here][: SHRINK_ASKS - asked]
                if not tried:
                    break
                asked += len(tried)
                self.evaluate_many(tried, "shrink")
                if self.result.mismatches[c] is found:
                    break

    def recheck(self) -> None:
        """Ask a sample, and every counterexample, again in reverse order."""
        r = self.result
        answered = [s for s, got in self._answers.items() if isinstance(got, list)]
        step = max(1, len(answered) // RECHECKED)
        chosen = dict.fromkeys(answered[::step][:RECHECKED])
        chosen.update(dict.fromkeys((m.p, m.q) for m in r.mismatches.values() if m))
        keys = [k for k in chosen if k in self._answers][::-1]
        self._mode = "recheck"
        for s, got in zip(keys, self._fetch(keys), strict=True):
            if got is NOT_ASKED:
                continue
            r.rechecked += 1
            if isinstance(got, list) and got != self._answers[s] and r.nondeterministic is None:
                r.nondeterministic = checker.Nondeterminism(s[0], s[1],  # type: ignore[arg-type]
                                                            self._answers[s], got)

    def run(self) -> RealResult:
        """The modes in order, then :meth:`shrink` and :meth:`recheck`; the target is
        released at the end."""
        start = time.perf_counter()
        try:
            for mode in MODES:
                if mode in self.options.modes and not self._ended:
                    self._lost, self._stopped = 0.0, False
                    self._say(f"{mode}")
                    getattr(self, f"run_{mode}")()
            for step in (self.shrink, self.recheck):
                if not self._ended:
                    self._lost, self._stopped = 0.0, False
                    step()
        except BaseException:
            if stop_requested():
                raise Stopped(stop_requested()) from None
            raise
        finally:
            self.target.close()
            self.result.seconds = time.perf_counter() - start
        if self._beyond_int64:
            self.result.notes.append(f"lib: targets write int64 voxels: {self._beyond_int64} "
                                     "requests with a |coordinate| of 2**63 or more were not sent")
        return self.result


def _exact(x: Fraction) -> float | None:
    """``x`` as a float if that is exact, else None."""
    try:
        f = float(x)
    except OverflowError:
        return None
    return f + 0.0 if Fraction(f) == x else None


def _segment(p: Sequence[Fraction], q: Sequence[Fraction]) -> Segment | None:
    pf = [_exact(c) for c in p]
    qf = [_exact(c) for c in q]
    if None in pf or None in qf:
        return None
    return tuple(pf), tuple(qf)  # type: ignore[arg-type]


def simpler(p: Point, q: Point) -> list[Segment]:
    """Requests simpler than ``(p, q)`` that may still fail the same way: translated
    toward the origin by integers (even ones first: they keep every policy's answer a
    translate), rounded to coarser dyadic grids, shortened, flattened on an axis."""
    fp = [Fraction(c) for c in p]
    fq = [Fraction(c) for c in q]
    dim = len(p)
    out: list[Segment | None] = []
    for k in range(dim):
        low = min(fp[k], fq[k])
        for shift in (2 * math.floor(low / 2), math.floor(low), 2 * math.floor(low / 4) * 2):
            if shift:
                out.append(_segment([c - shift if i == k else c for i, c in enumerate(fp)],
                                    [c - shift if i == k else c for i, c in enumerate(fq)]))
        out.append(_segment(fp, [fp[k] if i == k else c for i, c in enumerate(fq)]))
        out.append(_segment([fq[k] if i == k else c for i, c in enumerate(fp)], fq))
    for k in range(dim):  # a coordinate below 1 made a simple fraction
        for which, other in ((fp, fq), (fq, fp)):
            if 0 < abs(which[k]) < 1:
                for j in range(1, 5):
                    c = Fraction(1 if which[k] > 0 else -1, 2**j)
                    changed = [c if i == k else x for i, x in enumerate(which)]
                    out.append(_segment(changed, other) if which is fp else
                               _segment(other, changed))
    for bits in range(0, 9):
        grid = Fraction(1, 2**bits)
        out.append(_segment([round(c / grid) * grid for c in fp],
                            [round(c / grid) * grid for c in fq]))
    for k in range(dim):
        for bits in range(0, 5):
            grid = Fraction(1, 2**bits)
            coarse = [(round(a / grid) * grid, round(b / grid) * grid)
                      for a, b in zip(fp, fq, strict=True)]
            out.append(_segment([coarse[i][0] if i == k else c for i, c in enumerate(fp)],
                                [coarse[i][1] if i == k else c for i, c in enumerate(fq)]))
    out.append(_segment(fp, [a + (b - a) / 2 for a, b in zip(fp, fq, strict=True)]))
    out.append(_segment([a + (b - a) / 2 for a, b in zip(fp, fq, strict=True)], fq))
    out.append(_segment(fp, [a + math.floor(b - a) if b > a else a + math.ceil(b - a)
                             for a, b in zip(fp, fq, strict=True)]))
    return [s for s in out if s is not None and s != (p, q)]
