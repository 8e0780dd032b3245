"""``voxline vectors [--out DIR]``: regenerate the test vectors from the spec.

``DIR`` is checked (created when missing) before any work; a path that cannot
be a directory of files (an existing file, a path under a file, ``/proc/x``) is
one line and exit status 2. Every file is written atomically
(:mod:`voxline.files`): on failure the old one is intact.
"""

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

    from voxline.conformance import real_vectors, traversal_vectors, vectors
    from voxline.files import writable_directory, write_set

    out = args.out or Path(str(resources.files("voxline.spec").joinpath("vectors")))
    out = writable_directory(out, option="--out")
    print(f"voxline vectors: generating into {out} ...", file=sys.stderr)
    for path in vectors.generate(out):
        print(path)
    for path in write_set(out, traversal_vectors.texts()):  # walk and supercover (issue 19)
        print(path)
    for path in write_set(out, real_vectors.texts()):  # float endpoints (issue 20)
        print(path)
    return 0
