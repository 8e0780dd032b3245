"""The implementation under test, by the TARGET string of ``voxline check``.

- ``python:MODULE:FUNCTION`` (or ``python:FILE.py:FUNCTION``): ``f(p, q)``;
- ``cmd:'PROGRAM ARGS'``: a program speaking the line protocol (:mod:`.protocol`);
- ``lib:PATH.so:SYMBOL``: a C function with the ABI of :mod:`.worker`;
- a name from :mod:`voxline.implementations` (``spec``, ``reference``, ...).

``python:`` and ``lib:`` targets run in a worker process, so every untrusted
target is a child process: its crash, hang or garbage is an error reported
with the request that caused it, never the checker's own crash.
"""

from __future__ import annotations

import operator
import re
import shlex
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from voxline.conformance.escape import one_line
from voxline.conformance.process import Child, ChildError
from voxline.conformance.protocol import (
    DECLINED,
    INT64_DIGITS,
    Declined,
    ProtocolError,
    parse_answer,
    request_line,
)
from voxline.conformance.truth import voxel_array
from voxline.spec import TIES
from voxline.spec.inputs import SHOWN, shown

Point = tuple[int, ...]
Answer = list[Point] | Declined
Array = np.ndarray
KINDS = "python:MODULE:FUNCTION, cmd:'PROGRAM ARGS', lib:PATH.so:SYMBOL"


#: an answer of integers of at most 18 digits (int64 holds them) and nothing else
_SMALL = re.compile(rb"[ \t\r]*(?:-?[0-9]{1,18}(?:[ \t\r]+|\Z))+")


class TargetError(Exception):
    """The target failed on one request (crash, hang, garbage, exception).

    ``answered`` is True when the target did answer, badly (garbage, an
    exception, a malformed line), False when it gave no answer at all (a
    crash, a hang, a flood without a line end).
    """

    def __init__(self, message: str, *, answered: bool = False) -> None:
        super().__init__(message)
        self.answered = answered


class TargetUnavailable(Exception):
    """The target cannot be run at all (bad name, missing file, failed start)."""


class Target:
    """An implementation under test: :meth:`line` answers one request."""

    #: the name shown in reports
    label: str = ""
    #: the policies it can be checked under
    policies: tuple[str, ...] = TIES
    #: True when the answer depends on the policy asked for (the project's own)
    policy_aware: bool = False
    #: True when requests outside int64 are never sent (declined for it)
    int64_only: bool = False

    def line(self, p: Point, q: Point, ties: str, *, arrays: bool = False) -> Answer | Array:
        """The target's line from ``p`` to ``q`` (``ties`` only for policy-aware targets).

        With ``arrays``, an answer that is plainly integers of the request's
        dimension may come back as an ``(m, D)`` int64 NumPy array instead
        (:func:`.truth.voxel_array`); anything else comes back as without it.
        """
        raise NotImplementedError

    def lines(self, requests: Sequence[tuple[Point, Point]], ties: str, *,
              arrays: bool = False) -> list[Answer | Array | TargetError]:
        """The answers to the first requests, in order (at least one; a target may stop
        early after a failure); a failed one is its :class:`TargetError`. ``arrays``:
        see :meth:`line`."""
        answers: list[Answer | Array | TargetError] = []
        for p, q in requests:
            try:
                answers.append(self.line(p, q, ties, arrays=arrays))
            except TargetError as exc:
                answers.append(exc)
        return answers

    def close(self) -> None:
        """Release whatever the target holds (child processes)."""


class FunctionTarget(Target):
    """An in-process callable: ``func(p, q)``, or ``func(p, q, ties)`` if policy-aware."""

    def __init__(self, func: Callable[..., Any], label: str, *,
                 policies: tuple[str, ...] = (), normalized: bool = False) -> None:
        self._func = func
        self.label = label
        self.policy_aware = bool(policies)
        self.policies = policies or TIES
        #: True when ``func`` already returns a list of tuples of ``int``
        self._normalized = normalized

    def line(self, p: Point, q: Point, ties: str, *, arrays: bool = False) -> Answer | Array:
        try:
            result = self._func(p, q, ties) if self.policy_aware else self._func(p, q)
            if self._normalized:
                return result  # type: ignore[no-any-return]
            fast = voxel_array(result, len(p)) if arrays else None
            return fast if fast is not None else as_voxels(result)
        except TargetError as exc:
            raise TargetError(str(exc), answered=True) from None
        except OverflowError:
            return DECLINED
        except MemoryError:
            raise  # the checker's own process is out of memory: exit 2, never a verdict
        except Exception as exc:  # the implementation's failure, reported with the request
            raise TargetError(f"raised {type(exc).__name__}: {exc}", answered=True) from None


def as_voxels(result: Any, limit: int | None = None) -> list[Point]:
    """A returned line as a list of integer tuples (NumPy arrays included).

    Floats are refused, even integral ones: a line of floats is not a line of
    voxels. At most ``limit`` voxels are read: a longer (or endless) answer is
    cut there, so it reaches the checker as the wrong answer it is.
    """
    if hasattr(result, "tolist"):
        result = result.tolist()
    try:
        items = iter(result)
    except TypeError:
        raise TargetError(f"returned {type(result).__name__}, not an iterable of voxels") from None
    voxels: list[Point] = []
    for i, voxel in enumerate(items):
        if limit is not None and i >= limit:
            break
        try:
            voxels.append(tuple(operator.index(c) for c in voxel))
        except TypeError:
            raise TargetError(f"voxel {i} is not a sequence of integers: {voxel!r:.60}") from None
    return voxels


class ChildTarget(Target):
    """A program speaking the line protocol, restarted after each failure.

    :meth:`lines` sends up to :data:`WINDOW` requests (at most
    :data:`WINDOW_BYTES` bytes of them) before reading their answers (the
    program answers them in order, one line each), so the program computes
    while the checker judges; a failure is blamed on the first unanswered
    request.
    """

    #: requests in flight at once
    WINDOW = 256
    #: their bytes: below a pipe's buffer (64 KiB on Linux), so sending a window never
    #: waits for the program, which may be blocked writing answers nobody reads yet
    WINDOW_BYTES = 32768

    def __init__(self, argv: Sequence[str], label: str, dim: int, timeout: float, *,
                 handshake: bool = False) -> None:
        self.label = label
        self._argv = list(argv)
        self._dim = dim
        self._timeout = timeout
        self._handshake = handshake
        self._child: Child | None = None
        #: the most digits an answer token may have (see :mod:`.protocol`)
        self.max_digits = INT64_DIGITS
        #: how many times the program was started
        self.starts = 0

    def _started(self) -> Child:
        if self._child is None:
            try:
                child = Child(self._argv)
                hello = child.exchange(b"", max(self._timeout, 30.0), 1 << 16) if (
                    self._handshake) else b"ready"
            except ChildError as exc:
                raise TargetUnavailable(str(exc)) from None
            if hello != b"ready":
                child.close(grace=0.0)
                raise TargetUnavailable(hello.decode("ascii", "replace").removeprefix(
                    "error ") or "the worker did not start")
            self._child = child
            self.starts += 1
        return self._child

    def _limit(self, p: Point, q: Point) -> int:
        n = max(abs(b - a) for a, b in zip(p, q, strict=True))
        width = max(len(str(c)) for c in (*p, *q)) + 2
        return 4 * (n + 1) * self._dim * width + 16384  # room for one overlong token

    def _parse(self, raw: bytes) -> Answer:
        try:
            return parse_answer(raw, self._dim, self.max_digits)
        except ProtocolError as exc:
            raise TargetError(str(exc), answered=True) from None

    def _array(self, raw: bytes) -> Array | None:
        """A well-formed answer of small integers as an ``(m, D)`` int64 array, else None."""
        if not raw or not _SMALL.fullmatch(raw):
            return None
        values = np.fromstring(raw, dtype=np.int64, sep=" ")
        if not values.size or values.size % self._dim:
            return None
        return values.reshape(-1, self._dim)

    def _request(self, p: Point, q: Point) -> bytes:
        """The request line for ``(p, q)`` (float endpoints: :mod:`.real_protocol`)."""
        return request_line(p, q)

    def line(self, p: Point, q: Point, ties: str, *, arrays: bool = False) -> Answer | Array:
        try:
            raw = self._started().exchange(self._request(p, q), self._timeout, self._limit(p, q))
        except ChildError as exc:
            self._child = None
            raise TargetError(str(exc)) from None
        fast = self._array(raw) if arrays else None
        return fast if fast is not None else self._parse(raw)

    def _window(self, requests: Sequence[tuple[Point, Point]]) -> list[bytes]:
        """The request lines of the next window (at least one)."""
        out: list[bytes] = []
        size = 0
        for p, q in requests[: self.WINDOW]:
            line = self._request(p, q)
            size += len(line)
            if out and size > self.WINDOW_BYTES:
                break
            out.append(line)
        return out

    def lines(self, requests: Sequence[tuple[Point, Point]], ties: str, *,
              arrays: bool = False) -> list[Answer | Array | TargetError]:
        answers: list[Answer | Array | TargetError] = []
        while len(answers) < len(requests):
            sent = self._window(requests[len(answers):])
            window = requests[len(answers): len(answers) + len(sent)]
            try:
                child = self._started()
                child.send_all(sent, self._timeout)
            except ChildError as exc:
                self._child = None
                answers.append(TargetError(str(exc)))
                return answers
            for p, q in window:
                try:
                    raw = child.receive(self._timeout, self._limit(p, q))
                except ChildError as exc:
                    self._child = None
                    answers.append(TargetError(str(exc)))
                    return answers  # the caller decides whether to go on (its budget)
                fast = self._array(raw) if arrays else None
                if fast is not None:
                    answers.append(fast)
                    continue
                try:
                    answers.append(self._parse(raw))
                except TargetError as exc:
                    answers.append(exc)
        return answers

    def close(self) -> None:
        if self._child is not None:
            self._child.close()
            self._child = None


def _worker(*args: str) -> list[str]:
    return [sys.executable, "-m", "voxline.conformance.worker", *args]


def own_target(name: str) -> Target:
    """The project's implementation ``name``, in process."""
    from voxline.implementations import available

    impls = available()
    if name not in impls:
        raise TargetUnavailable(
            f"TARGET must be {KINDS} or one of {', '.join(impls)}, got {shown(name)}"
        )
    impl = impls[name]
    return FunctionTarget(impl.line, name, policies=impl.policies, normalized=True)


def parse_target(text: str, *, dim: int, timeout: float) -> Target:
    """The :class:`Target` named by ``text``; :class:`TargetUnavailable` if it cannot be."""
    kind, _, rest = text.partition(":")
    label = one_line(text, SHOWN)  # reports echo the target cut (a cmd: can be any size)
    if kind == "cmd" and rest:
        try:
            argv = shlex.split(rest)
        except ValueError as exc:
            raise TargetUnavailable(f"cmd: cannot split {shown(rest)}: {exc}") from None
        if not argv:
            raise TargetUnavailable("cmd: needs a program, e.g. cmd:'./myline --fast'")
        return ChildTarget(argv, label, dim, timeout)
    if kind == "python" and rest:
        if ":" not in rest:
            raise TargetUnavailable(f"python: needs MODULE:FUNCTION, got {shown(rest)}")
        return ChildTarget(_worker("python", rest), label, dim, timeout, handshake=True)
    if kind == "lib" and rest:
        path, _, symbol = rest.rpartition(":")
        if not path or not symbol:
            raise TargetUnavailable(f"lib: needs PATH.so:SYMBOL, got {shown(rest)}")
        if not Path(path).is_file():
            raise TargetUnavailable(f"lib: no such file {shown(path)}")
        target = ChildTarget(_worker("lib", str(Path(path).resolve()), symbol, str(dim)),
                             label, dim, timeout, handshake=True)
        target.int64_only = True
        return target
    return own_target(text)
