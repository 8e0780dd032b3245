"""``voxline line X0 Y0 Z0 X1 Y1 Z1``: print the voxels of a line."""

from __future__ import annotations

import argparse
import json
import sys

from voxline.commands import UsageError
from voxline.implementations import available
from voxline.spec import TIES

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


def format_line(voxels: list[tuple[int, ...]], fmt: str) -> str:
    """The voxels as text (``x y z`` per line), JSON or CSV."""
    if fmt == "json":
        return json.dumps([list(v) for v in voxels])
    rows = [" ".join(map(str, v)) if fmt == "text" else ",".join(map(str, v)) for v in voxels]
    if fmt == "csv":
        rows.insert(0, ",".join(_axis_names(len(voxels[0]))))
    return "\n".join(rows)


def run(args: argparse.Namespace) -> int:
    p, q = parse_coordinates(args.coords)
    impls = available()
    if args.impl not in impls:
        names = ", ".join(impls)
        raise UsageError(f"--impl must be one of {names}, got {args.impl!r}")
    impl = impls[args.impl]
    try:
        voxels = impl.line(p, q, ties=args.ties)
    except (TypeError, ValueError, IndexError, OverflowError, MemoryError) as exc:
        raise UsageError(str(exc)) from None
    sys.stdout.write(format_line(voxels, args.format) + "\n")
    return 0
