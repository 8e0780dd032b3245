"""``voxline check TARGET``: does an implementation compute the spec's line, under which policy?

Exit status: 0 when the target conforms to the requested policy (with
``--ties auto``: to at least one), 1 when it does not, 2 for a usage error or a
target that could not be run (crash, hang, garbage). ``voxline check --own``
prints one table for the project's own implementations; its exit status is 1
if one that claims to conform does not (the paper's printed algorithm claims
nothing and never fails the run).
"""

from __future__ import annotations

import argparse
import json
import re
import signal
import sys
import threading
from pathlib import Path
from typing import Any

from voxline.commands import UsageError
from voxline.spec import TIES

NAME = "check"
HELP = ("check an implementation against the spec (vectors, fuzzing, exhaustive): "
        "TARGET is python:MODULE:FUNCTION, cmd:'PROGRAM ARGS', lib:PATH.so:SYMBOL or a "
        "project implementation (spec, reference, fast, fast-pure, paper)")
MODE_CHOICES = ("vectors", "fuzz", "exhaustive", "all")
EXIT = {"conforms": 0, "nonconforming": 1, "error": 2}
#: the exhaustive cube of --own (kept small so the table takes seconds; --cube widens it)
OWN_CUBE = {2: 2, 3: 1}


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("target", nargs="?", metavar="TARGET",
                        help="the implementation under test (see above)")
    parser.add_argument("--own", action="store_true",
                        help="check every project implementation importable here; one table")
    parser.add_argument("--ties", default="auto", metavar="POLICY|auto",
                        help=f"the policy to check: {', '.join(TIES)}, or auto (default): "
                        "find every policy the target matches")
    parser.add_argument("--dim", default="3", metavar="2|3",
                        help="dimension of the segments (default 3)")
    parser.add_argument("--mode", default="all", metavar="MODE",
                        help="vectors, fuzz, exhaustive or all (default: all, in that order)")
    parser.add_argument("--max-coord", default="2**64", metavar="INT",
                        help="largest |coordinate| the fuzzer draws (an integer or 2**K; "
                        "default 2**64)")
    parser.add_argument("--examples", default="200", metavar="N",
                        help="fuzz examples per policy before shrinking (default 200)")
    parser.add_argument("--timeout", default="5", metavar="SECONDS",
                        help="per-request timeout for child-process targets (default 5)")
    parser.add_argument("--cube", default=None, metavar="R",
                        help="exhaustive mode checks every segment in [-R, R]^D "
                        "(default R = 2 in 3D, 4 in 2D; with --own 1 and 2)")
    parser.add_argument("--json", type=Path, default=None, metavar="FILE",
                        help="also write the report as JSON to FILE")
    parser.add_argument("--quiet", action="store_true",
                        help="no progress lines on stderr")


def _integer(text: str, option: str, low: int) -> int:
    match = re.fullmatch(r"\s*(\d+)\s*(?:\*\*\s*(\d+)\s*)?", text)
    if match is None or (match[2] is not None and int(match[2]) > 4096):
        raise UsageError(f"{option} must be an integer (or 2**K), got {text!r}")
    value = int(match[1]) ** int(match[2]) if match[2] is not None else int(match[1])
    if value < low:
        raise UsageError(f"{option} must be at least {low}, got {value}")
    return value


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not 0 < value <= 3600:
        raise UsageError(f"--timeout must be a number of seconds in (0, 3600], got {text!r}")
    return value


def options_from(args: argparse.Namespace) -> Any:
    """The checker's :class:`~voxline.conformance.checker.Options` from the arguments."""
    from voxline.conformance.checker import MODES, Options

    if args.ties != "auto" and args.ties not in TIES:
        raise UsageError(f"--ties must be auto or one of {', '.join(TIES)}, got {args.ties!r}")
    if args.dim not in ("2", "3"):
        raise UsageError(f"--dim must be 2 or 3, got {args.dim!r}")
    if args.mode not in MODE_CHOICES:
        raise UsageError(f"--mode must be one of {', '.join(MODE_CHOICES)}, got {args.mode!r}")
    return Options(
        ties=args.ties, dim=int(args.dim),
        modes=MODES if args.mode == "all" else (args.mode,),
        max_coord=_integer(args.max_coord, "--max-coord", 1),
        examples=_integer(args.examples, "--examples", 1),
        timeout=_seconds(args.timeout),
        cube=_integer(args.cube, "--cube", 0) if args.cube is not None else (
            OWN_CUBE[int(args.dim)] if args.own else None),
        progress=not args.quiet,
    )


def _write_json(path: Path | None, data: Any) -> None:
    if path is None:
        return
    try:
        path.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    except OSError as exc:
        raise UsageError(f"--json: cannot write {path}: {exc.strerror}") from None


def run_one(args: argparse.Namespace) -> int:
    from voxline.conformance import report
    from voxline.conformance.checker import Check
    from voxline.conformance.targets import TargetUnavailable, parse_target

    options = options_from(args)
    try:
        target = parse_target(args.target, dim=options.dim, timeout=options.timeout)
        check = Check(target, options)
    except (TargetUnavailable, ValueError) as exc:
        raise UsageError(str(exc)) from None
    result = check.run()
    print(report.text(result))
    _write_json(args.json, report.as_json(result))
    return EXIT[result.verdict]


def run_own(args: argparse.Namespace) -> int:
    from voxline.conformance import report
    from voxline.conformance.checker import Check
    from voxline.conformance.targets import own_target
    from voxline.implementations import available

    options = options_from(args)
    impls = available()
    results = [Check(own_target(name), options).run() for name in impls]
    print(report.table(results))
    _write_json(args.json, [report.as_json(r) for r in results])
    broken = [r.target for r in results
              if impls[r.target].conforming and r.matching != list(impls[r.target].policies)]
    if broken:
        print(f"DIFFER from the spec: {', '.join(broken)}", file=sys.stderr)
    return 1 if broken else 0


def _exit_on_sigterm(signum: int, frame: object) -> None:
    raise SystemExit(128 + signum)  # unwinds, so the targets' processes are killed


def run(args: argparse.Namespace) -> int:
    if args.own == (args.target is not None):
        raise UsageError("give exactly one of TARGET or --own")
    if threading.current_thread() is not threading.main_thread():  # no signals there
        return run_own(args) if args.own else run_one(args)
    previous = signal.signal(signal.SIGTERM, _exit_on_sigterm)
    try:
        return run_own(args) if args.own else run_one(args)
    finally:
        signal.signal(signal.SIGTERM, previous)
