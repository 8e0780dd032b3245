"""``voxline vectors [--out DIR]``: regenerate the test vectors from the spec."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

NAME = "vectors"
HELP = "regenerate the conformance test vectors (JSON, Wycheproof-style) from the spec"


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--out", type=Path, default=None, metavar="DIR",
        help="directory to write the vector files into (default: the installed "
        "voxline.spec vectors folder, spec/vectors/ in a source checkout)",
    )


def run(args: argparse.Namespace) -> int:
    from importlib import resources

    from voxline.conformance import vectors

    out = args.out or Path(str(resources.files("voxline.spec").joinpath("vectors")))
    print(f"voxline vectors: generating into {out} ...", file=sys.stderr)
    for path in vectors.generate(out):
        print(path)
    return 0
