"""``voxline bench``: the paper's Table 2 on this machine, the Python table, JSON and plot.

Exit status: 0 when every measurement finished and the line kernels' checksums
agree, 1 when checksums disagree or the C kernels are missing (no native
table), 2 for bad arguments, 130 after Ctrl-C (the finished tables are printed
and, with ``--json``/``--plot``, written).
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from voxline.commands import UsageError
from voxline.files import OutputError, writable_target
from voxline.spec import TIES

if TYPE_CHECKING:  # the bench package imports NumPy: loaded only when the command runs
    from voxline.bench.suite import BenchRun

NAME = "bench"
HELP = ("time the C kernels on the paper's pyramid workload (Table 2, side by side "
        "with the paper) and the Python paths; --json and --plot record the run")


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--x", type=int, nargs="+", default=[100, 200], metavar="X",
                        help="pyramid sizes (default: 100 200; the paper's: 100 500 1000)")
    parser.add_argument("--repeat", type=int, default=5, metavar="N",
                        help="interleaved rounds per table (default 5, at least 1)")
    parser.add_argument("--min-time", type=float, default=2.0, dest="min_seconds",
                        metavar="SECONDS", help="native tables: add rounds (up to 100) until "
                        "the table has run this long (default 2.0)")
    parser.add_argument("--ties", default="symmetric", metavar="POLICY",
                        help=f"tie policy, one of: {', '.join(TIES)} (default: symmetric)")
    parser.add_argument("--len", type=int, default=100, dest="max_len", metavar="N",
                        help="random-lines workload: longest line, n (default 100)")
    parser.add_argument("--lines", type=int, default=100_000, dest="random_lines", metavar="M",
                        help="random-lines workload: number of lines (default 100000)")
    parser.add_argument("--sample", type=int, default=200, metavar="M",
                        help="Python table: seeded pyramid lines timed per path (default 200)")
    parser.add_argument("--seed", type=int, default=2026, help="random seed (default 2026)")
    parser.add_argument("--no-python", action="store_true",
                        help="skip the Python table (native tables only)")
    parser.add_argument("--json", type=Path, metavar="FILE",
                        help="write every raw timing, the machine and compiler flags")
    parser.add_argument("--plot", type=Path, metavar="FILE.png",
                        help="draw ns/voxel against x and speed-ups beside the paper's "
                        "(needs matplotlib: pip install 'voxline[bench]')")
    parser.add_argument("--callgrind", type=int, metavar="X", dest="callgrind_x",
                        help="also count instructions per kernel at pyramid X with valgrind "
                        "--tool=callgrind (about half a minute at X=100)")
    parser.add_argument("--checksummed", action="store_true",
                        help="also time the kernels the old way, a checksum of every voxel "
                        "inside the timed loop (beside the paper's timing)")
    parser.add_argument("--peer", choices=["rust"], action="append", default=[],
                        help="add a peer: rust = the line_drawing crate's Bresenham3d on "
                        "pyramid x=120, built with cargo (skipped with a note without it)")
    parser.add_argument("--quiet", action="store_true",
                        help="no progress on stderr (shown only on a terminal anyway)")
    parser.add_argument("--no-targets", action="store_true",
                        help="leave out the table of the project's performance targets")
    parser.add_argument("--grids", action="store_true",
                        help="instead: rays into a grid (rasterize, lines + np.add.at, "
                        "skimage line_nd) and the cost of clipping (voxline/bench/grids.py); "
                        "--plot draws rays rasterized into a slice")
    parser.add_argument("--family", choices=["line", "walk"], default="line",
                        help="walk = instead: the exact 6-connected walk in C against a float "
                        "Amanatides-Woo and the line's kernels on pyramid --x, the pure "
                        "paths, and rasterize by family on --rays/--grid "
                        "(voxline/bench/walk.py)")
    parser.add_argument("--rays", type=int, default=1_000_000, metavar="M",
                        help="--grids, --volume: random rays (default 1000000)")
    parser.add_argument("--grid", type=int, default=256, metavar="N",
                        help="--grids, --volume: the grid is N^3 (default 256)")
    parser.add_argument("--volume", action="store_true",
                        help="instead: a volume read along rays (first_hit at 1/10/50%% "
                        "occupancy, project of a phantom) against the NumPy path and "
                        "octomap's castRay (voxline/bench/volume.py)")
    parser.add_argument("--angles", type=int, default=180, metavar="A",
                        help="--volume: parallel-beam views of the projection (default 180)")
    parser.add_argument("--numpy-angles", type=int, default=4, metavar="A",
                        help="--volume: views the NumPy projector runs (default 4)")
    parser.add_argument("--check", type=int, default=100, metavar="M",
                        help="--volume: rays per workload checked against spec.volume "
                        "(default 100)")
    parser.add_argument("--endpoints", choices=["float64"], default=None,
                        help="float64 = instead: the exact real-endpoint kernel against a "
                        "float DDA, a float Amanatides-Woo and skimage line_nd on --lines "
                        "random float rays in a --grid cube, and how many rays each draws "
                        "wrong (voxline/bench/real.py)")


#: Bounds of the count options: what a run can hold in memory and finish (the random
#: workload keeps 48 bytes of endpoints per line; the Python table runs the spec
#: on every sample line).
LIMITS = (("--repeat", "repeat", 1, 1000), ("--len", "max_len", 1, 100_000),
          ("--lines", "random_lines", 1, 10_000_000), ("--sample", "sample", 1, 100_000),
          ("--seed", "seed", 0, 2**63 - 1))


def _check(args: argparse.Namespace) -> None:
    for name, attr, low, high in LIMITS:
        value = getattr(args, attr)
        if not low <= value <= high:
            raise UsageError(f"{name} must be an integer in {low}..{high}, got {value}")
    if not 0 <= args.min_seconds <= 3600:
        raise UsageError(f"--min-time must be in 0..3600 seconds, got {args.min_seconds}")
    if args.callgrind_x is not None and not 1 <= args.callgrind_x <= 1000:
        raise UsageError(f"--callgrind must be an integer in 1..1000, got {args.callgrind_x}")
    if args.callgrind_x is not None and shutil.which("valgrind") is None:
        raise UsageError("--callgrind needs valgrind on PATH")
    bad = [x for x in args.x if not 1 <= x <= 5000]
    if bad:
        raise UsageError(f"--x values must be integers in 1..5000, got {bad[0]}")
    if args.ties not in TIES:
        raise UsageError(f"--ties must be one of {', '.join(TIES)}, got {args.ties!r}")
    if args.plot is not None:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            raise UsageError("--plot needs matplotlib: pip install 'voxline[bench]'") from None
    # before any timing: a run must never be lost to an unwritable --json/--plot
    for option in ("json", "plot"):
        if getattr(args, option) is not None:
            setattr(args, option, writable_target(getattr(args, option), option=f"--{option}"))


def _emitter(repeat: int) -> Callable[[str, BenchRun], None]:
    """Print each table as soon as its section finishes."""
    from voxline.bench import instructions, report
    from voxline.bench.machine import describe

    def emit(section: str, bench: BenchRun) -> None:
        if section == "machine":
            print(f"Machine: {describe(bench.machine)}", end="\n\n")
        elif section == "native":
            print(report.native_table(bench.native[-1], repeat), end="\n\n")
        elif section == "random":
            print(report.native_table(bench.random, repeat), end="\n\n")
        elif section == "python":
            print(report.python_table(bench.python, repeat), end="\n\n")
            print(report.single_table(bench.python, repeat), end="\n\n")
        elif section == "callgrind":
            print(instructions.table(bench.instructions), end="\n\n")
        elif section == "batch":
            print(report.batch_table(bench.batch, repeat), end="\n\n")
        elif section == "isa":
            print(report.isa_table(bench.isa, repeat), end="\n\n")
        elif section == "lengths":
            print(report.length_table(bench.lengths, repeat), end="\n\n")
        elif section == "peer":
            print(report.peer_table(bench.peer, repeat), end="\n\n")
        sys.stdout.flush()
    return emit


def _print_partial(bench: BenchRun, repeat: int) -> None:
    """After Ctrl-C: the table that was running, with the rounds that finished."""
    from voxline.bench import report
    from voxline.signals import say_before_stopping

    if bench.interrupted == "native":
        current = bench.random if bench.random is not None else (
            bench.native[-1] if bench.native else None)
        if current is not None and current.summaries():
            print(report.native_table(current, repeat), end="\n\n")
    elif bench.interrupted == "python" and bench.python and bench.python.sample.summaries():
        print(report.python_table(bench.python, repeat), end="\n\n")
    sys.stdout.flush()
    say_before_stopping(f"interrupted during the {bench.interrupted} section; tables above "
                        "are what finished")


def _write_record(bench: BenchRun, path: Path) -> None:
    """The JSON record into ``path``; if that fails after all (checked up front, but the
    disk may fill), into a new file in the temporary directory, named in the error."""
    from voxline.bench import record

    try:
        record.write(bench, path)
    except OutputError as exc:
        fd, spare = tempfile.mkstemp(prefix="voxline-bench-", suffix=".json")
        os.close(fd)
        try:
            record.write(bench, Path(spare))
        except OutputError:
            raise exc from None
        raise OutputError(f"{exc}; the record was saved to {spare} instead") from None


def run(args: argparse.Namespace) -> int:
    _check(args)
    if args.grids:
        if not 1 <= args.rays <= 10**8 or not 1 <= args.grid <= 2048:
            raise UsageError(f"--rays must be in 1..10**8 and --grid in 1..2048, got "
                             f"{args.rays} and {args.grid}")
        from voxline.bench.grids import command

        return command(args)
    if args.endpoints is not None:
        if not 1 <= args.grid <= 2**20:
            raise UsageError(f"--grid must be in 1..2**20, got {args.grid}")
        from voxline.bench.real import command as real_command

        return real_command(args)
    if args.family == "walk":
        if not 1 <= args.rays <= 10**8 or not 1 <= args.grid <= 2048:
            raise UsageError(f"--rays must be in 1..10**8 and --grid in 1..2048, got "
                             f"{args.rays} and {args.grid}")
        from voxline.bench.walk import command as walk_command

        return walk_command(args)
    if args.volume:
        if not (1 <= args.rays <= 10**8 and 1 <= args.grid <= 1024 and 1 <= args.angles <= 3600
                and 1 <= args.numpy_angles <= 3600 and 0 <= args.check <= 10**5):
            raise UsageError("--volume needs --rays in 1..10**8, --grid in 1..1024, --angles "
                             "and --numpy-angles in 1..3600, --check in 0..100000")
        from voxline.bench.volume import command as volume_command

        return volume_command(args)
    from voxline.bench import report, suite, targets
    from voxline.bench.timing import Progress

    settings = suite.Settings(xs=tuple(args.x), repeat=args.repeat,
                              min_seconds=args.min_seconds, ties=args.ties,
                              seed=args.seed, random_lines=args.random_lines,
                              max_len=args.max_len, sample=args.sample,
                              python=not args.no_python, callgrind_x=args.callgrind_x,
                              checksummed=args.checksummed, peer_rust="rust" in args.peer)
    progress = Progress(enabled=not args.quiet)
    bench = suite.run(settings, progress, _emitter(args.repeat))
    if bench.interrupted:
        _print_partial(bench, args.repeat)
    for note in bench.notes:
        print(f"note: {note}")
    if not args.no_targets:
        print(report.targets_table(targets.targets(bench)))
    if args.json is not None:
        _write_record(bench, args.json)
        print(f"wrote {args.json}")
    if args.plot is not None:
        from voxline.bench.plot import plot

        plot(bench, args.plot)
        print(f"wrote {args.plot}")
    if bench.interrupted:  # the command line prints the stop line, last, and exits 130
        raise KeyboardInterrupt
    agree = all(r.checksums_agree() for r in bench.native)
    if bench.random is not None:
        agree = agree and bench.random.checksums_agree()
    return 0 if agree and bench.native else 1
