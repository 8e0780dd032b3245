"""The span decomposition of a 3D line, in the notation of the paper's Table 1.

A line from ``p`` to ``q`` is read in its *normalized frame*: the driving axis
(``|d_k| == n``) first, then the first minor axis (the larger remaining
``|d_k|``), then the second minor axis, each oriented from ``p`` toward ``q``.
There the line runs from ``(0, 0, 0)`` to ``(u, v, t)`` with
``u >= v >= t >= 0``, and every move is one of (the paper's codes):

- ``0``: the driving axis only;
- ``1``: the driving axis and the first minor axis;
- a ``2`` after the code: the same move also changes the second minor axis
  (``12`` is a move along all three axes; the paper writes ``0012`` for the
  span ``0, 0, 12``). A ``2`` always follows the move it belongs to, so the
  concatenated codes can be split back unambiguously.

A *span* is a run of moves ending with the first move that changes the first
minor axis. With ``m = u // v`` the paper's square span ``S`` is ``0^m 1`` and
its diagonal span ``D`` is ``0^(m-1) 1``; a span of any other shape (the short
first span or the tail after the last ``1`` of a nearest-voxel line) is a
*partial* span, marked ``-``.

:func:`spec_trace` decomposes the nearest-voxel line of :mod:`voxline.spec`;
:func:`voxline.reference.paper.trace` builds the same :class:`Trace` from the
paper's own span algorithm. Standard library only.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from voxline.spec.inputs import Point, PointLike, as_points, as_policy

from voxline import spec

#: The normalized axes, in order.
ROLES = ("driving", "first minor", "second minor")
AXIS_NAMES = ("x", "y", "z")


@dataclass(frozen=True)
class Frame:
    """The normalized frame of the segment ``p``-``q``: ``(u, v, t)`` and the way back.

    ``axes[r]`` is the world axis playing role ``r`` (see :data:`ROLES`) and
    ``signs[r]`` its direction (+1 or -1). Guarantee:
    ``world((u, v, t)) == q`` and ``world((0, 0, 0)) == p``.
    """

    p: Point
    q: Point
    axes: tuple[int, int, int]
    signs: tuple[int, int, int]
    u: int
    v: int
    t: int

    @property
    def m(self) -> int | None:
        """The paper's ``m = u / v`` (integer division); None when ``v == 0``."""
        return self.u // self.v if self.v else None

    def world(self, local: Sequence[int]) -> Point:
        """The world voxel at normalized coordinates ``local`` (driving, first, second)."""
        out = list(self.p)
        for role, axis in enumerate(self.axes):
            out[axis] = self.p[axis] + self.signs[role] * local[role]
        return tuple(out)

    def local(self, voxel: Sequence[int]) -> tuple[int, int, int]:
        """The inverse of :meth:`world`."""
        a, b, c = (self.signs[r] * (voxel[k] - self.p[k]) for r, k in enumerate(self.axes))
        return a, b, c


def frame_of(p: PointLike, q: PointLike) -> Frame:
    """The normalized frame of a 3D segment; ``ValueError`` if ``p``, ``q`` are not 3D.

    Ties between equal ``|d_k|`` go to the lower world axis: the driving axis is
    the first axis with ``|d_k| == n``, and so on.
    """
    p_, q_ = as_points(p, q)
    if len(p_) != 3:
        raise ValueError(
            f"the span trace is three-dimensional: p and q must have 3 coordinates, "
            f"got {len(p_)}"
        )
    delta = [b - a for a, b in zip(p_, q_, strict=True)]
    order = sorted(range(3), key=lambda k: (-abs(delta[k]), k))
    axes = (order[0], order[1], order[2])
    signs = tuple(-1 if delta[k] < 0 else 1 for k in axes)
    u, v, t = (abs(delta[k]) for k in axes)
    return Frame(p_, q_, axes, (signs[0], signs[1], signs[2]), u, v, t)


@dataclass(frozen=True)
class Span:
    """One span: its moves (paper codes) and the voxels they reach, in world coordinates.

    ``kind`` is ``S``, ``D`` or ``-`` (partial); ``placed`` says which side of
    the paper's symmetric algorithm wrote it (``front``, ``back``, ``both``),
    empty for a decomposed spec line.
    """

    index: int
    kind: str
    moves: tuple[str, ...]
    voxels: tuple[Point, ...]
    placed: str = ""

    @property
    def verticals(self) -> int:
        """How many of its moves change the second minor axis."""
        return sum("2" in move for move in self.moves)

    @property
    def label(self) -> str:
        """The paper's name: ``S``, ``D``, ``S2``, ``D2`` (``-`` for a partial span)."""
        return self.kind + "2" * self.verticals

    @property
    def codes(self) -> str:
        """The moves as the paper prints them, e.g. ``0012``."""
        return "".join(self.moves)


@dataclass(frozen=True)
class Trace:
    """A line and its span decomposition. ``voxels`` is the whole line, ``p`` first."""

    frame: Frame
    source: str
    spans: tuple[Span, ...]
    voxels: tuple[Point, ...]
    notes: tuple[str, ...] = ()

    @property
    def labels(self) -> str:
        """The spans in the paper's notation, e.g. ``S D S2 D ...``."""
        return " ".join(span.label for span in self.spans)

    @property
    def codes(self) -> str:
        """The moves of every span, spans separated by spaces, e.g. ``001 01 0012 ...``."""
        return " ".join(span.codes for span in self.spans)


def move_code(step: Sequence[int]) -> str:
    """The paper's code of one normalized move ``(1, dy, dz)`` with ``dy, dz`` in {0, 1}."""
    if step[0] != 1 or step[1] not in (0, 1) or step[2] not in (0, 1):
        raise ValueError(f"not a monotone 26-connected move in the normalized frame: {step}")
    return ("1" if step[1] else "0") + ("2" if step[2] else "")


def kind_of(moves: Sequence[str], m: int | None) -> str:
    """``S`` for ``0^m 1``, ``D`` for ``0^(m-1) 1``, ``-`` for any other run of moves."""
    if m is None or not moves or "1" not in moves[-1]:
        return "-"
    if any("1" in move for move in moves[:-1]):
        return "-"
    return {m + 1: "S", m: "D"}.get(len(moves), "-")


def split_spans(frame: Frame, voxels: Sequence[Point]) -> tuple[Span, ...]:
    """Cut a monotone line (world voxels, ``p`` first) after every ``1`` move.

    Guarantee: the spans' moves, concatenated, are the line's moves, and the
    spans' voxels, concatenated after ``p``, are the line's voxels.
    """
    spans: list[Span] = []
    moves: list[str] = []
    reached: list[Point] = []
    previous = frame.local(voxels[0])
    for voxel in voxels[1:]:
        here = frame.local(voxel)
        moves.append(move_code([b - a for a, b in zip(previous, here, strict=True)]))
        reached.append(voxel)
        previous = here
        if "1" in moves[-1]:
            kind = kind_of(moves, frame.m)
            spans.append(Span(len(spans) + 1, kind, tuple(moves), tuple(reached)))
            moves, reached = [], []
    if moves:
        spans.append(Span(len(spans) + 1, "-", tuple(moves), tuple(reached)))
    return tuple(spans)


def spec_trace(p: PointLike, q: PointLike, *, ties: str = "symmetric") -> Trace:
    """The span decomposition of ``voxline.spec.line(p, q, ties=ties)`` (3D only).

    Guarantee: ``trace.voxels`` is exactly the spec line, and every span is
    classified against the paper's ``S`` and ``D`` for this ``(u, v, t)``.

    >>> spec_trace((0, 0, 0), (27, 11, 4)).labels
    'D D2 S D S2 D D S2 D S2 D -'
    """
    frame = frame_of(p, q)
    ties = as_policy(ties)
    voxels = tuple(spec.line(frame.p, frame.q, ties=ties))
    return Trace(frame, f"spec, ties={ties}", split_spans(frame, voxels), voxels)
