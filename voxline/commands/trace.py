"""``voxline trace X0 Y0 Z0 X1 Y1 Z1``: the span decomposition of a line (the paper's Table 1).

Without ``--paper`` the spec line (nearest voxel, ``--ties``) is cut into
spans; with ``--paper`` the spans are those placed by the paper's Figure 1
(``voxline.reference.paper``), and the trace says where that line departs
from the spec line.
"""

from __future__ import annotations

import argparse
from fractions import Fraction

from voxline import spec
from voxline.commands import UsageError
from voxline.commands.line import parse_coordinates
from voxline.reference.trace import AXIS_NAMES, Trace, spec_trace
from voxline.spec import TIES
from voxline.spec.inputs import shown

NAME = "trace"
HELP = "print the spans (S, D, moves 0/1/2) of the line from p to q, as in the paper's Table 1"

#: Every voxel is printed: longer lines need an explicit --limit.
DEFAULT_LIMIT = 100_000

#: The largest --limit: a trace holds every voxel and span in memory (about 2 KB
#: per voxel), so 10**6 moves take about 2 GB.
MAX_LIMIT = 1_000_000


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "coords", nargs="+", metavar="INT", help="six integers: x0 y0 z0 x1 y1 z1"
    )
    parser.add_argument(
        "--ties", default=None, metavar="POLICY",
        help=f"tie policy of the spec line, one of: {', '.join(TIES)} (default: symmetric)",
    )
    parser.add_argument(
        "--paper", action="store_true",
        help="trace the paper's printed algorithm (Figure 1, typos corrected) instead",
    )
    parser.add_argument(
        "--table", action="store_true",
        help="also print the spans in the two-row layout of the paper's Table 1",
    )
    parser.add_argument(
        "--limit", type=int, default=DEFAULT_LIMIT, metavar="N",
        help=f"refuse lines of more than N moves (default {DEFAULT_LIMIT}, at most {MAX_LIMIT})",
    )


def parse_six(tokens: list[str]) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """``p`` and ``q`` from exactly six integer tokens; ``UsageError`` otherwise."""
    if len(tokens) != 6:
        raise UsageError(f"expected six integers (x0 y0 z0 x1 y1 z1), got {len(tokens)}")
    p, q = parse_coordinates(tokens)
    return tuple(p), tuple(q)


def header(trace: Trace) -> list[str]:
    """The frame: driving axis, ``(u, v, t)``, ``m`` and the two spans it defines."""
    f = trace.frame
    roles = ", ".join(
        f"{role} axis {'-' if s < 0 else '+'}{AXIS_NAMES[a]}"
        for role, a, s in zip(("driving", "first minor", "second minor"), f.axes, f.signs,
                              strict=True)
    )
    if f.m is None:
        shapes = "m undefined (v = 0): no spans in the paper's sense"
    else:
        shapes = f"m = {f.m}: S = {'0' * f.m}1, D = {'0' * (f.m - 1)}1"
    return [
        f"{trace.source}: {f.p} -> {f.q}, {len(trace.voxels)} "
        + ("voxel" if len(trace.voxels) == 1 else "voxels"),
        roles,
        f"u = {f.u}, v = {f.v}, t = {f.t}, {shapes}",
        "moves: 0 = driving axis only, 1 = also the first minor axis, "
        "2 after a move = it also changes the second minor axis",
    ]


def span_rows(trace: Trace) -> list[str]:
    """One row per span: index, label, length, moves, (who placed it), voxels reached."""
    placed = any(s.placed for s in trace.spans)
    width = max([5, *(len(s.codes) for s in trace.spans)])
    title = f"{'i':>4}  {'span':<5}{'len':>4}  {'moves':<{width}}  "
    rows = [title + ("placed     " if placed else "") + "voxels"]
    for s in trace.spans:
        who = f"{s.placed:<11}" if placed else ""
        voxels = " ".join(str(v) for v in s.voxels)
        rows.append(
            f"{s.index:>4}  {s.label:<5}{len(s.moves):>4}  {s.codes:<{width}}  {who}{voxels}"
        )
    return rows


def table_rows(trace: Trace) -> list[str]:
    """The paper's Table 1 layout: rows ``i``, ``span``, ``moves``, in two halves.

    For an odd number of spans the middle span ends the first half and starts
    the second, as in the printed table (span 6 of 11).
    """
    spans = trace.spans
    half = (len(spans) + 1) // 2
    second = half - 1 if len(spans) % 2 else half
    lines = []
    for part in (spans[:half], spans[second:]):
        cells = [(str(s.index), s.label, s.codes) for s in part]
        widths = [max(len(c) for c in cell) for cell in cells]
        for r, name in enumerate(("i", "span", "moves")):
            lines.append((f"  {name:<6}" + "  ".join(
                f"{c[r]:<{w}}" for c, w in zip(cells, widths, strict=True))).rstrip())
    return lines


def departure(trace: Trace) -> list[str]:
    """How the paper's line compares with the spec line (symmetric ties)."""
    f = trace.frame
    n = f.u
    if len(trace.voxels) != n + 1 or trace.voxels[-1] != f.q:
        return [f"not a line from p to q: {len(trace.voxels)} voxels (expected {n + 1}), "
                f"last {trace.voxels[-1]}"]
    if n == 0:
        return []
    want = spec.line(f.p, f.q)
    differ = sum(a != b for a, b in zip(trace.voxels, want, strict=True))
    distance, i, k = max(
        (abs(v[k] - (f.p[k] + Fraction(i * (f.q[k] - f.p[k]), n))), i, k)
        for i, v in enumerate(trace.voxels) for k in range(3)
    )
    return [
        f"differs from the spec line (ties=symmetric) at {differ} of {n + 1} voxels",
        f"farthest coordinate from the segment: {AXIS_NAMES[k]} of voxel {i}, "
        f"{distance} = {float(distance):.3f} (a nearest-voxel line stays within 1/2)",
    ]


def run(args: argparse.Namespace) -> int:
    if not 0 <= args.limit <= MAX_LIMIT:
        raise UsageError(f"--limit must be an integer in 0..{MAX_LIMIT} (a trace holds every "
                         f"voxel in memory), got {args.limit}")
    p, q = parse_six(args.coords)
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    if n > args.limit:
        raise UsageError(f"the line has {shown(n)} moves, more than --limit {args.limit}; "
                         "raise --limit to trace it (every voxel is printed)")
    if args.paper:
        if args.ties is not None:
            raise UsageError("--ties does not apply to --paper: the paper's algorithm "
                             "has no tie policy")
        from voxline.reference import paper

        trace = paper.trace(p, q)
    else:
        try:
            trace = spec_trace(p, q, ties="symmetric" if args.ties is None else args.ties)
        except ValueError as exc:
            raise UsageError(str(exc)) from None
    lines = [*header(trace), "", *span_rows(trace), "",
             f"spans: {trace.labels or '(none)'}", f"moves: {trace.codes or '(none)'}"]
    if args.table and trace.spans:
        lines += ["", "Table 1 layout:", *table_rows(trace)]
    if args.paper and trace.frame.u:
        lines += ["", *departure(trace)]
    lines += [f"note: {note}" for note in trace.notes]
    print("\n".join(lines))
    return 0
