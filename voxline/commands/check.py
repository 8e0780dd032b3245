"""``voxline check TARGET``: does an implementation compute the spec's line, under which policy?

Exit status: 0 when the target conforms to the requested policy (with
``--ties auto``: to at least one) on every request sent inside the domain;
1 when it does not, including when any request inside the domain failed
(crash, exception, hang, garbage, decline); 2 for a usage error, or a target
that cannot be started or never answers. The status does not depend on
stdout: a closed pipe does not turn a verdict into success, and ``--json`` /
``--junit`` are written first. 128 + N when stopped by signal N (130 for
Ctrl-C), after every process the target started is gone.

``voxline check --own`` prints one table for the project's own
implementations; its exit status is 1 if one that claims to conform does not
(the paper's printed algorithm claims nothing and never fails the run).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import signal
import sys
import threading
from collections.abc import Iterator
from typing import Any

from voxline.commands import Terminated, UsageError
from voxline.spec import TIES

NAME = "check"
HELP = ("check an implementation against the spec (vectors, bands, ties, fuzzing, "
        "exhaustive): "
        "TARGET is python:MODULE:FUNCTION, cmd:'PROGRAM ARGS', lib:PATH.so:SYMBOL or a "
        "project implementation (spec, reference, fast, fast-pure, paper)")
EXIT = {"conforms": 0, "nonconforming": 1, "error": 2}
#: the largest --max-length accepted, and the default of --own
MAX_LENGTH = 2**20
OWN_LENGTH = 64
#: the exhaustive cube of --own (kept small so the table takes seconds; --cube widens it)
OWN_CUBE = {2: 2, 3: 1}


class _Once(argparse.Action):
    """Store the value; giving the option twice is an error, not a silent override."""

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values: Any, option_string: str | None = None) -> None:
        seen = getattr(namespace, "_given", set())
        if self.dest in seen:
            parser.error(f"{option_string} given twice (use one {option_string} with a "
                         "comma-separated list)" if self.dest == "mode" else
                         f"{option_string} given twice")  # not a silent override
        seen.add(self.dest)
        namespace._given = seen
        setattr(namespace, self.dest, values)


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("target", nargs="?", metavar="TARGET",
                        help="the implementation under test (see above)")
    parser.add_argument("--own", action="store_true",
                        help="check every project implementation importable here; one table")
    parser.add_argument("--ties", default="auto", action=_Once, metavar="POLICY|auto",
                        help=f"the policy to check: {', '.join(TIES)}; POLICY@smaller or "
                        "POLICY@driving (that policy drawn from the smaller endpoint / the "
                        "lower end of the driving axis); or auto (default): find every "
                        "policy the target matches")
    parser.add_argument("--dim", default="3", metavar="2|3",
                        help="dimension of the segments (default 3)")
    parser.add_argument("--mode", default="all", action=_Once, metavar="MODE[,MODE...]",
                        help="vectors, bands, ties, fuzz, exhaustive, or a comma-separated list "
                        "of them, or all (default: all, in that order)")
    parser.add_argument("--domain", default="int64", metavar="DOMAIN",
                        help="the requests sent: int32, int53, int64 (default), any, an "
                        "integer or 2**K: the largest |coordinate| and |difference| of any "
                        "request, in every mode; the verdict holds for this domain only")
    parser.add_argument("--max-coord", default="2**64", metavar="INT",
                        help="largest |coordinate| the fuzzer draws, within the domain "
                        "(an integer or 2**K; default 2**64)")
    parser.add_argument("--max-length", default=None, metavar="N",
                        help="the longest line asked for (n, the number of steps), by the "
                        "band and fuzz modes, within the domain (an integer or 2**K, at most "
                        "2**20; default 2**13, with --own 64); the report states it")
    parser.add_argument("--examples", default="200", metavar="N",
                        help="fuzz examples per round before shrinking (default 200)")
    parser.add_argument("--timeout", default="5", metavar="SECONDS",
                        help="per-request timeout for child-process targets (default 5)")
    parser.add_argument("--budget", default="30", metavar="SECONDS",
                        help="seconds lost to failing requests (hangs, restarts) after "
                        "which the check stops asking (default 30)")
    parser.add_argument("--cube", default=None, metavar="R",
                        help="exhaustive mode checks every segment in [-R, R]^D "
                        "(default R = 2 in 3D, 4 in 2D; with --own 1 and 2)")
    parser.add_argument("--json", default=None, metavar="FILE",
                        help="also write the report as JSON to FILE (atomically)")
    parser.add_argument("--junit", default=None, metavar="FILE",
                        help="also write a JUnit XML report to FILE: one test case per "
                        "policy and per property")
    parser.add_argument("--quiet", action="store_true",
                        help="no progress lines on stderr")
    parser.add_argument("--family", default="line",
                        choices=("line", "walk", "supercover", "auto"),
                        help="the line family the target draws: line (default: the "
                        "nearest-voxel line), walk (the 6-connected traversal), supercover "
                        "(every voxel the segment meets), or auto (told by the length of a "
                        "few answers); see docs/traversal.md")
    parser.add_argument("--corners", default="auto", metavar="POLICY|auto",
                        help="with --family walk: the corner policy to check (symmetric, "
                        "xyz, ... as voxline.spec.CORNERS), or auto (default): find every "
                        "policy the target follows")
    parser.add_argument("--endpoints", default="int", choices=("int", "float64"),
                        help="what the target receives: int (default: integer endpoints) "
                        "or float64 (float endpoints, judged by the exact spec for real "
                        "endpoints; docs/conformance.md, 'Float endpoints')")
    parser.add_argument("--float-format", default="repr", choices=("repr", "hex"),
                        help="with --endpoints float64, how cmd: requests write a float: "
                        "repr (default: the shortest round-trip decimal) or hex (C99 %%a)")


def _integer(text: str, option: str, low: int, high: int | None = None) -> int:
    match = re.fullmatch(r"\s*(\d{1,30})\s*(?:\*\*\s*(\d{1,5})\s*)?", text)
    if match is None or (match[2] is not None and int(match[2]) > 4096):
        shown = text if len(text) <= 40 else text[:40] + "..."
        raise UsageError(f"{option} must be an integer (or 2**K, K <= 4096), got {shown!r}")
    value = int(match[1]) ** int(match[2]) if match[2] is not None else int(match[1])
    if value < low:
        raise UsageError(f"{option} must be at least {low}, got {value}")
    if high is not None and value > high:
        raise UsageError(f"{option} must be at most {high}, got {text.strip()!r}")
    return value


def _seconds(text: str, option: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not 0 < value <= 3600:
        raise UsageError(f"{option} must be a number of seconds in (0, 3600], got {text!r}")
    return value


def _modes(text: str) -> tuple[str, ...]:
    from voxline.conformance.checker import MODES

    if text.strip() == "all":
        return MODES
    names = [m.strip() for m in text.split(",")]
    bad = [m for m in names if m not in MODES]
    if bad or not names:
        raise UsageError(f"--mode must be all or a comma-separated list of {', '.join(MODES)}, "
                         f"got {text!r}")
    if len(set(names)) != len(names):
        raise UsageError(f"--mode names a mode twice: {text!r}")
    return tuple(m for m in MODES if m in names)


#: bytes the checker keeps per segment of the cube, per unit of its radius (answers and
#: outcomes are kept per request): 61 MB for the 15625 segments of --cube 2 in 3D
#: (max RSS 100 MB against 38 MB for --cube 1; 2026-12-17, load ~19)
CUBE_BYTES_PER_SEGMENT_AND_RADIUS = 2048


def _cube_fits(radius: int, dim: int) -> None:
    """Refuse a cube whose kept answers cannot fit in the memory there is (exit 2)."""
    from voxline import resources

    segments = (2 * radius + 1) ** (2 * dim)
    needed = segments * CUBE_BYTES_PER_SEGMENT_AND_RADIUS * max(1, radius)
    resources.require(needed, f"--cube {radius} ({segments} segments in {dim}D)",
                      "give a smaller --cube, or use --mode fuzz for large coordinates")


def options_from(args: argparse.Namespace) -> Any:
    """The checker's :class:`~voxline.conformance.checker.Options` from the arguments."""
    from voxline.conformance import policies
    from voxline.conformance import ties as tie_search
    from voxline.conformance.checker import MAX_CUBE, Options
    from voxline.conformance.domain import parse_domain

    ties = args.ties
    if ties != "auto":
        try:
            ties = policies.parse(ties)
        except ValueError as exc:
            raise UsageError(str(exc)) from None
    if args.dim not in ("2", "3"):
        raise UsageError(f"--dim must be 2 or 3, got {args.dim!r}")
    try:
        domain = parse_domain(args.domain)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    if args.cube is not None:
        _cube_fits(_integer(args.cube, "--cube", 0, MAX_CUBE), int(args.dim))
    return Options(
        ties=ties, dim=int(args.dim), modes=_modes(args.mode),
        max_coord=_integer(args.max_coord, "--max-coord", 1),
        examples=_integer(args.examples, "--examples", 1),
        max_length=_integer(args.max_length, "--max-length", 1, MAX_LENGTH) if (
            args.max_length is not None) else (OWN_LENGTH if args.own else 2**13),
        timeout=_seconds(args.timeout, "--timeout"),
        budget=_seconds(args.budget, "--budget"),
        cube=_integer(args.cube, "--cube", 0, MAX_CUBE) if args.cube is not None else (
            OWN_CUBE[int(args.dim)] if args.own else None),
        progress=not args.quiet,
        domain=domain,
        tie_sizes=tie_search.OWN_SIZES if args.own else tie_search.DEFAULT_SIZES,
    )


def _outputs(args: argparse.Namespace) -> dict[str, Any]:
    """The report files, checked before any work (one line, exit 2, if not writable)."""
    from voxline.files import writable_target

    found = {}
    for option, value in (("--json", args.json), ("--junit", args.junit)):
        if value is not None:
            found[option] = writable_target(value, option=option)
    return found


def _write(outputs: dict[str, Any], json_data: Any, junit_text: Any) -> None:
    from voxline.files import write_atomic

    if "--json" in outputs:
        write_atomic(outputs["--json"], json.dumps(json_data, indent=1) + "\n")
    if "--junit" in outputs:
        write_atomic(outputs["--junit"], junit_text())


def _print(text: str) -> None:
    """Print the report; a closed stdout loses the text, never the exit status."""
    try:
        print(text, flush=True)
    except BrokenPipeError:
        with contextlib.suppress(OSError):  # so the interpreter's final flush is silent
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())


def run_one(args: argparse.Namespace) -> int:
    if args.endpoints == "float64":
        from voxline.commands._check_real import run_real

        return run_real(args, options_from(args), _outputs(args), _print)
    if args.family != "line":
        from voxline.commands._check_family import run_family

        return run_family(args, options_from(args), _outputs(args), _print, run_one)
    from voxline.conformance import junit, report
    from voxline.conformance.checker import Check
    from voxline.conformance.targets import TargetUnavailable, parse_target

    options = options_from(args)
    outputs = _outputs(args)
    try:
        target = parse_target(args.target, dim=options.dim, timeout=options.timeout)
        check = Check(target, options)
    except (TargetUnavailable, ValueError) as exc:
        raise UsageError(str(exc)) from None
    result = check.run()
    _write(outputs, report.as_json(result), lambda: junit.document([result]))
    _print(report.text(result) + (TRAVERSAL_HINT if result.different_object else ""))
    return EXIT[result.verdict]


#: said under a line check whose answers are not lines of n + 1 voxels (issue 19)
TRAVERSAL_HINT = ("\nhint: if the target draws every voxel the segment passes through, check "
                  "it as a traversal: --family walk (6-connected) or --family supercover")


def run_own(args: argparse.Namespace) -> int:
    if args.endpoints == "float64":
        raise UsageError("--endpoints float64 checks one TARGET, not --own")
    if args.family != "line":
        from voxline.commands._check_family import run_own_family

        return run_own_family(args, options_from(args), _print)
    from voxline.conformance import junit, report
    from voxline.conformance.checker import Check
    from voxline.conformance.targets import own_target
    from voxline.implementations import available

    options = options_from(args)
    outputs = _outputs(args)
    impls = available()
    results = [Check(own_target(name), options).run() for name in impls]
    _write(outputs, [report.as_json(r) for r in results], lambda: junit.document(results))
    _print(report.table(results))
    broken = [r.target for r in results
              if impls[r.target].conforming and r.matching != list(impls[r.target].policies)]
    if broken:
        with contextlib.suppress(BrokenPipeError):
            print(f"DIFFER from the spec: {', '.join(broken)}", file=sys.stderr)
    return 1 if broken else 0


STOP_SIGNALS = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)


@contextlib.contextmanager
def _stop_on_signals() -> Iterator[None]:
    """While checking, a stop signal asks the checks to stop (and raises
    :class:`~voxline.conformance.checker.Stopped`, an ``Exception``, so a
    hypothesis search unwinds without wrapping it); once the targets are
    closed it becomes ``Terminated`` or ``KeyboardInterrupt``."""
    from voxline.conformance import checker

    def handler(signum: int, frame: object) -> None:
        first = not checker.stop_requested()
        checker.request_stop(signum)
        if first:
            raise checker.Stopped(signum)

    def unraisable(info: Any) -> None:
        # A signal that lands in a callback Python cannot raise from (a gc
        # callback, a __del__) is already recorded by request_stop and acted on
        # at the next request; it must not print "Exception ignored ...".
        if not isinstance(info.exc_value, checker.Stopped):
            previous_hook(info)

    checker.clear_stop()
    previous_hook = sys.unraisablehook
    sys.unraisablehook = unraisable
    previous = {s: signal.signal(s, handler) for s in STOP_SIGNALS}
    try:
        yield
    except BaseException:
        signum = checker.stop_requested()
        if not signum:
            raise
        if signum == signal.SIGINT:
            raise KeyboardInterrupt from None
        raise Terminated(signum) from None
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
        sys.unraisablehook = previous_hook
        checker.clear_stop()


def run(args: argparse.Namespace) -> int:
    if args.own == (args.target is not None):
        raise UsageError("give exactly one of TARGET or --own")
    if args.own and args.family == "auto":
        raise UsageError("--own needs --family line, walk or supercover, not auto")
    if threading.current_thread() is not threading.main_thread():  # no signals there
        return run_own(args) if args.own else run_one(args)
    with _stop_on_signals():
        return run_own(args) if args.own else run_one(args)
