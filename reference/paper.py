"""The algorithm of Boyer and Bourdin's Figure 1, as printed, with its typos corrected.

This is the record of what was published, not a conforming implementation: its
line is not the nearest-voxel line of :mod:`voxline.spec` (see
``docs/paper.md``). ``voxline.reference.line`` stays Kaufman's DDA.

What the paper prints (section 5). In the normalized frame (driving axis
first, oriented so that the segment runs from ``(0, 0, 0)`` to ``(u, v, t)``
with ``u >= v >= t``), let ``m = u / v``; the square span is ``S = 0^m 1``, the
diagonal span ``D = 0^(m-1) 1``; ``0`` is a move along the driving axis, ``1`` a
move that also changes the first minor axis, and a ``2`` after a span gives its
last move a change of the second minor axis. Figure 1 is called with
``i = v`` (spans), ``j = v - u % v`` (diagonal spans), ``k = t`` (vertical
moves), ``H = S`` and ``O = D``. It places span 1 (``S``) and span ``v``
(``D2``), then, ``(i - 1) / 2`` times, one span from the front (``PutSpan``)
and its mirror from the back (``PutReverseSpan``), choosing ``D`` or ``S`` by
the sign of ``d`` and adding a ``2`` by the sign of ``dz``. For odd ``v`` the
last round writes the middle span from both sides: that is why the printed
Table 1 shows span 6 in both of its rows.

Typos of the printed Figure 1 and of the worked example, and the corrections
made here (each one forced by Table 1 or by the declarations):

1. ``dz = 2*z-i``: there is no ``z``; read ``dz = 2*k-i``, the same
   initialization as ``d = 2*j-i`` with ``k`` vertical moves among ``i`` spans.
2. ``delta`` is never declared; the declared decision variable is ``d``
   (``int d, dz``; ``d = 2*j-i``): every ``delta`` of the span choice is ``d``.
3. In the vertical branch both updates are printed on ``delta``
   (``delta+=k`` when ``dz>=0``, ``delta+=iv`` otherwise): they update ``dz``,
   and the increments are swapped. ``iv = k-i`` is negative and belongs to the
   branch that placed a vertical move (as ``io = j-i`` belongs to the branch
   that placed ``D``); read ``dz+=iv`` when ``dz>=0`` and ``dz+=k`` otherwise.
   As printed, ``dz`` would never change (a vertical move on every span or
   on none) and the vertical decision would disturb ``d``.
4. Missing braces: the ``else`` block of the span choice is not closed before
   ``if (dz>=0)``, and the ``while`` body has no opening brace. Both decisions
   run once per round: ``while (i--) { if (d>=0) {...} else {...}
   if (dz>=0) {...} else ...; }``.
5. ``delta+=iv:`` ends with a colon; a semicolon.
6. ``int H [], int O []`` (printed with boxes) are the two spans, and
   ``PutSpan(0)``, ``PutReverseSpan(0)`` name ``O`` (the letter, the diagonal
   span), not the digit 0.
7. Where the vertical move of a back span goes. The prologue calls
   ``PutReverseSpan(2)`` *before* ``PutReverseSpan(O)`` and Table 1 shows the
   result, ``D2`` = ``012``: the vertical move belongs to the span placed with
   it. The loop prints ``PutReverseSpan(2)`` *after* the back span instead;
   read with a back cursor that moves at each call, that would give the
   vertical move to the next span toward the middle (spans 8 and 5 instead
   of 9 and 6 in the worked example: five vertical moves for ``t = 4``, and
   the line would end at height 5). Table 1 gives span 9, the mirror of span
   3, its ``2``: the vertical move of each round goes to the two spans placed
   in that round.
8. The worked example "the line ((0,0,0) (21,11,4))" has ``u = 27``, as the
   next line and Table 1 say (27 moves: five ``S`` of 3 and six ``D`` of 2).

Not a typo: the increments ``io = j-i``, ``ih = j``, ``iv = k-i`` are not
doubled although ``d`` starts at ``2*j-i``. Together they make span ``s`` (from
2 on) a ``D`` exactly when ``floor(s*j/i)`` grows, and give it a ``2`` exactly
when ``floor(s*k/i)`` grows. Doubled increments also reproduce Table 1 but
miss ``q`` for many reduced slopes.

What the paper does not say, and what this module does there:

- The paper assumes "reduced slopes", ``gcd(u, v) == gcd(v, t) == 1``, and
  the prologue always places one vertical move, so it also needs ``t >= 1``.
  On that domain (:func:`in_domain`) the corrected algorithm draws the line
  ``(x, floor(x*v/u), floor(floor(x*v/u)*t/v))`` and ends at ``q``. Outside
  it the algorithm is still run as printed, with no gcd reduction (the paper
  says it abandoned the gcd in 3D), and its line may miss ``q``: e.g. every
  line with ``t == 0`` gets one vertical move. That is the record.
- ``v == 1``: the prologue writes span 1 from both sides; the back write
  (``D2``) comes last and stays.
- ``v == 0`` (a line along one axis) would divide by zero in ``m = u / v``;
  here the line is the run of ``u`` driving moves, the only line there is.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from math import gcd

from voxline.reference.trace import Frame, Span, Trace, frame_of
from voxline.spec.inputs import Point, PointLike


@dataclass
class _Slot:
    """One span of the line being written: its kind, its vertical move, who wrote it."""

    kind: str = ""
    vertical: bool = False
    writers: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class PlacedSpan:
    """A span as Figure 1 places it: ``S`` or ``D``, with or without its ``2``."""

    kind: str
    vertical: bool
    #: ``front`` (PutSpan), ``back`` (PutReverseSpan) or ``both``
    placed: str


def symmetric_compute(i: int, j: int, k: int) -> list[PlacedSpan]:
    """Figure 1 (``SymetricCompute``) with the corrections of the module docstring.

    ``i >= 1`` spans, ``j`` of them diagonal, ``k`` vertical moves. Returns
    the ``i`` spans in line order. Guarantee: exactly the decisions of the
    corrected Figure 1; on the paper's domain (:func:`in_domain`) they are
    the spans of the line ``floor``-composed as in the module docstring.
    """
    if i < 1:
        raise ValueError(f"i (the number of spans, v) must be at least 1, got {i}")
    slots = [_Slot() for _ in range(i)]
    front, back = 0, i - 1

    def put(where: int, kind: str, writer: str) -> None:
        slots[where].kind = kind
        slots[where].writers.append(writer)

    io, ih, iv = j - i, j, k - i
    d, dz = 2 * j - i, 2 * k - i
    put(front, "S", "front")  # PutSpan(H)
    slots[back].vertical = True  # PutReverseSpan(2)
    put(back, "D", "back")  # PutReverseSpan(O)
    front, back = front + 1, back - 1
    for _ in range((i - 1) // 2):
        if d >= 0:
            put(front, "D", "front")  # PutSpan(O)
            put(back, "D", "back")  # PutReverseSpan(O)
            d += io
        else:
            put(front, "S", "front")  # PutSpan(H)
            put(back, "S", "back")  # PutReverseSpan(H)
            d += ih
        if dz >= 0:
            slots[front].vertical = True  # PutSpan(2)
            slots[back].vertical = True  # PutReverseSpan(2), typo 7
            dz += iv
        else:
            dz += k
        front, back = front + 1, back - 1
    return [PlacedSpan(s.kind, s.vertical, _placed(s.writers)) for s in slots]


def _placed(writers: list[str]) -> str:
    return writers[0] if len(set(writers)) == 1 else "both"


def span_moves(span: PlacedSpan, m: int) -> tuple[str, ...]:
    """The moves of one span: ``S = 0^m 1``, ``D = 0^(m-1) 1``, ``2`` on the last move."""
    zeros = m if span.kind == "S" else m - 1
    return ("0",) * zeros + ("12" if span.vertical else "1",)


def in_domain(p: PointLike, q: PointLike) -> bool:
    """Whether the segment meets the paper's assumptions: reduced slopes and ``t >= 1``.

    Reduced slopes: ``gcd(u, v) == gcd(v, t) == 1`` in the normalized frame.
    There (tested exhaustively for small ``u``) :func:`line` is the line
    ``(x, floor(x*v/u), floor(floor(x*v/u)*t/v))`` of the normalized frame
    and ends at ``q``.
    """
    f = frame_of(p, q)
    return f.t >= 1 and gcd(f.u, f.v) == 1 and gcd(f.v, f.t) == 1


def _walk(frame: Frame, spans: list[tuple[str, ...]]) -> list[list[Point]]:
    """The world voxels reached by each span's moves, from ``p``."""
    x = y = z = 0
    out = []
    for moves in spans:
        reached = []
        for move in moves:
            x, y, z = x + 1, y + ("1" in move), z + ("2" in move)
            reached.append(frame.world((x, y, z)))
        out.append(reached)
    return out


def trace(p: PointLike, q: PointLike) -> Trace:
    """The spans of the paper's algorithm for the 3D segment ``p``-``q``, mapped back.

    Guarantee: ``trace.voxels`` equals :func:`line` and its spans are those of
    :func:`symmetric_compute` called with the paper's parameters.

    >>> trace((0, 0, 0), (27, 11, 4)).labels
    'S D S2 D S D2 S D S2 D D2'
    """
    frame = frame_of(p, q)
    notes: list[str] = []
    if frame.u == 0:
        return Trace(frame, "paper", (), (frame.p,), ("n = 0: the line is the voxel p",))
    if frame.v == 0:
        placed = [PlacedSpan("-", False, "extension")]
        moves = [("0",) * frame.u]
        notes.append("v = 0: Figure 1 would divide by v; drawn as the run of u driving moves")
    else:
        m = frame.u // frame.v
        placed = symmetric_compute(frame.v, frame.v - frame.u % frame.v, frame.t)
        moves = [span_moves(s, m) for s in placed]
    reached = _walk(frame, moves)
    spans = tuple(
        Span(n + 1, s.kind, mv, tuple(vx), s.placed)
        for n, (s, mv, vx) in enumerate(zip(placed, moves, reached, strict=True))
    )
    voxels = (frame.p, *(v for vx in reached for v in vx))
    if not in_domain(p, q) and frame.v:
        notes.append("outside the paper's domain (gcd(u, v) = gcd(v, t) = 1, t >= 1)")
    if voxels[-1] != frame.q:
        notes.append(f"the printed algorithm ends at {voxels[-1]}, not at q = {frame.q}")
    return Trace(frame, "paper", spans, voxels, tuple(notes))


def line(p: PointLike, q: PointLike) -> list[Point]:
    """The voxels the paper's corrected Figure 1 draws from ``p`` toward ``q`` (3D only).

    Guarantee: for segments in the paper's domain (:func:`in_domain`), ``u + 1``
    voxels from ``p`` to ``q``, 26-connected; outside it, exactly what the
    printed algorithm draws, which may have another length and miss ``q``.
    Not the nearest-voxel line: compare ``voxline.spec.line``.

    >>> line((0, 0, 0), (27, 11, 4))[:4]
    [(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 1, 0)]
    """
    return list(trace(p, q).voxels)
