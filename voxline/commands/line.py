"""``voxline line X0 Y0 Z0 X1 Y1 Z1``: print the voxels of a line."""

from __future__ import annotations

import argparse
import json
import sys

from voxline.commands import UsageError
from voxline.implementations import Implementation, available
from voxline.spec import TIES, voxel
from voxline.spec.clip import index_range

NAME = "line"
HELP = "print the voxels of the line from p to q (the first half of the integers is p)"


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "coords",
        nargs="+",
        metavar="INT",
        help="2D integers: the coordinates of p, then those of q (any dimension D >= 1)",
    )
    parser.add_argument(
        "--ties", default="symmetric", metavar="POLICY",
        help=f"tie policy, one of: {', '.join(TIES)} (default: symmetric)",
    )
    parser.add_argument(
        "--impl", default="spec", metavar="NAME",
        help="implementation: spec (default), reference, fast, fast-pure, paper "
        "(those importable here; paper is the printed algorithm, not nearest-voxel)",
    )
    parser.add_argument(
        "--format", default="text", choices=("text", "json", "csv"),
        help="text: one voxel per line; json: a list of lists; csv: a header then rows",
    )
    parser.add_argument(
        "--no-endpoint", dest="endpoint", action="store_false",
        help="leave q out (a half-open segment, for joining segments without repeats)",
    )
    parser.add_argument(
        "--shape", nargs="+", type=int, metavar="S",
        help="D sizes: keep only the voxels with 0 <= v_k < S_k (a grid's shape)",
    )


def parse_coordinates(tokens: list[str]) -> tuple[list[int], list[int]]:
    """Split ``tokens`` into ``p`` and ``q``; ``UsageError`` for anything not an integer."""
    values = []
    for k, token in enumerate(tokens):
        try:
            values.append(int(token, 10))
        except ValueError:
            raise UsageError(f"coordinate {k + 1} must be an integer, got {token!r}") from None
    if len(values) % 2:
        raise UsageError(
            f"expected an even number of integers (p then q), got {len(values)}"
        )
    half = len(values) // 2
    return values[:half], values[half:]


def _axis_names(dim: int) -> list[str]:
    return list("xyz")[:dim] if dim <= 3 else [f"x{k}" for k in range(dim)]


def format_line(voxels: list[tuple[int, ...]], fmt: str, dim: int | None = None) -> str:
    """The voxels as text (``x y z`` per line), JSON or CSV (``dim`` names the CSV
    columns when there are no voxels)."""
    if fmt == "json":
        return json.dumps([list(v) for v in voxels])
    rows = [" ".join(map(str, v)) if fmt == "text" else ",".join(map(str, v)) for v in voxels]
    if fmt == "csv":
        rows.insert(0, ",".join(_axis_names(len(voxels[0]) if voxels else dim or 0)))
    return "\n".join(rows)


#: The implementations that take ``shape=`` and ``endpoint=`` (the others draw whole lines).
CLIPPING = ("spec", "fast", "fast-pure")


def _clipped(impl: Implementation, p: list[int], q: list[int], args: argparse.Namespace
             ) -> list[tuple[int, ...]]:
    """The line with ``--shape`` / ``--no-endpoint``, from an implementation that clips."""
    if impl.name not in CLIPPING:
        raise UsageError(f"--shape and --no-endpoint need --impl {', '.join(CLIPPING)}, "
                         f"got {impl.name!r}")
    if impl.name == "spec":  # the kept steps in O(D), then the definition's voxels
        kept = index_range(p, q, ties=args.ties, shape=args.shape, endpoint=args.endpoint)
        return [voxel(p, q, i, ties=args.ties) for i in kept]
    result = impl.load()(p, q, ties=args.ties, shape=args.shape, endpoint=args.endpoint)
    rows = result.tolist() if hasattr(result, "tolist") else result
    return [tuple(int(c) for c in v) for v in rows]


def run(args: argparse.Namespace) -> int:
    p, q = parse_coordinates(args.coords)
    impls = available()
    if args.impl not in impls:
        names = ", ".join(impls)
        raise UsageError(f"--impl must be one of {names}, got {args.impl!r}")
    impl = impls[args.impl]
    try:
        if args.shape is None and args.endpoint:
            voxels = impl.line(p, q, ties=args.ties)
        else:
            voxels = _clipped(impl, p, q, args)
    except (TypeError, ValueError, IndexError, OverflowError, MemoryError) as exc:
        raise UsageError(str(exc)) from None
    text = format_line(voxels, args.format, len(p))
    sys.stdout.write(text + "\n" if text else "")
    return 0
