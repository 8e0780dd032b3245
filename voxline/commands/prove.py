"""``voxline prove [NAME ...]``: check the z3 lemmas, print a table, write the artifacts.

Each lemma is checked on the exact SMT-LIB2 text it writes; the run writes
``NAME.smt2`` and ``NAME.json`` (the record) per lemma into ``--out``
(checked before any solving, each file written atomically), and
``NAME.cvc5.smt2`` for a lemma with a cvc5 formulation. cvc5 decides every
file too when it is installed (within a resource budget: ``unknown`` is
recorded, and is a failure only for the lemmas that require cvc5).
``--verify DIR`` writes nothing: it re-checks committed records (hashes, the
text regenerated, both solvers' verdicts, the vacuity witnesses); cvc5 re-runs
only where it decided, unless ``--cvc5-unknown``. Exit status 1 when a verdict
differs from the expected one (``unknown`` included), 2 for bad input.
"""

from __future__ import annotations

import argparse
import io
import json
import math
import sys
from pathlib import Path
from typing import Any

from voxline.commands import UsageError
from voxline.files import writable_directory, writable_target, write_atomic
from voxline.terminal import progress_wanted

NAME = "prove"
HELP = ("check the z3 proofs of the lemmas the implementations rely on; print lemma, "
        "bound, verdict, expected, seconds; write .smt2 and .json records")

DEFAULT_OUT = "build/proofs"


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("names", nargs="*", metavar="NAME",
                        help="lemmas to check (default: all; see --list)")
    parser.add_argument("--bound", type=int, metavar="N",
                        help="check every lemma for u <= N only (default: each lemma's own "
                        "bound; most are unbounded)")
    parser.add_argument("--out", default=DEFAULT_OUT, metavar="DIR",
                        help=f"where to write NAME.smt2 and NAME.json (default: {DEFAULT_OUT}; "
                        "`make prove` writes proofs/artifacts)")
    parser.add_argument("--quick", "--fast", action="store_true", dest="quick",
                        help="only the quick subset (one or two lemmas per group, seconds)")
    parser.add_argument("--rlimit", type=int, metavar="UNITS",
                        help="z3's budget per query in its resource units (rlimit: the same "
                        "on every machine; default: each lemma's own)")
    parser.add_argument("--timeout", type=float, metavar="SECONDS",
                        help="z3's wall-clock safety net per query, beside the budget "
                        "(default: 3600; a verdict it cuts depends on the machine)")
    parser.add_argument("--list", action="store_true",
                        help="list the lemmas with their claims and exit")
    parser.add_argument("--verify", metavar="DIR", nargs="?", const="proofs/artifacts",
                        help="re-check the committed records in DIR (default proofs/artifacts) "
                        "without writing: hashes, regenerated text, verdicts, witnesses")
    parser.add_argument("--transcript", metavar="FILE",
                        help="with --verify: also write its lines to FILE (no timings: "
                        "proofs/verify-transcript.txt is the committed one to diff against)")
    parser.add_argument("--no-cvc5", action="store_true",
                        help="decide with z3 only (cvc5 is used when installed)")
    parser.add_argument("--keep-cvc5", action="store_true",
                        help="decide with z3 only and keep cvc5's verdicts from the records "
                        "in --out where the files hash the same (cvc5's budget is a resource "
                        "count, so they would be the same again)")
    parser.add_argument("--cvc5-unknown", action="store_true",
                        help="with --verify: re-run cvc5 on the files it recorded as unknown "
                        "too (each costs its whole resource budget, seconds)")


def _load() -> Any:
    try:
        import z3

        from voxline.proofs import registry, runner
    except ImportError as exc:
        raise UsageError(f"voxline prove needs z3-solver ({exc}); install the proofs extra: "
                         "pip install 'voxline[proofs]'") from None
    # Ctrl-C is the command line's (exit 130, voxline.signals): z3 would otherwise
    # take it to cancel the query at hand, and the run would go on to the next lemma.
    z3.set_param("ctrl_c", False)
    return registry, runner


def select_lemmas(registry: Any, names: list[str], quick: bool) -> list[Any]:
    """The lemmas named (in registry order if none), or the quick subset."""
    if quick and names:
        raise UsageError("give lemma names or --quick, not both")
    chosen = list(registry.QUICK) if quick else names
    if not chosen:
        return list(registry.LEMMAS)
    unknown = [n for n in chosen if n not in registry.BY_NAME]
    if unknown:
        raise UsageError(f"unknown lemma {unknown[0]!r}; `voxline prove --list` names all "
                         f"{len(registry.LEMMAS)}")
    return [registry.BY_NAME[n] for n in chosen]


def _check_options(args: argparse.Namespace) -> None:
    if args.bound is not None and args.bound < 1:
        raise UsageError(f"--bound must be a positive integer, got {args.bound}")
    if args.keep_cvc5 and (args.no_cvc5 or args.verify is not None):
        raise UsageError("--keep-cvc5 goes without --no-cvc5 and --verify")
    if args.cvc5_unknown and args.verify is None:
        raise UsageError("--cvc5-unknown goes with --verify")
    if args.transcript is not None and args.verify is None:
        raise UsageError("--transcript goes with --verify")
    if args.rlimit is not None and args.rlimit < 1:
        raise UsageError(f"--rlimit must be a positive integer (z3 resource units), "
                         f"got {args.rlimit}")
    if args.timeout is not None and not (math.isfinite(args.timeout) and args.timeout > 0):
        raise UsageError("--timeout must be a positive, finite number of seconds, "
                         f"got {args.timeout}")


def run(args: argparse.Namespace) -> int:
    _check_options(args)
    registry, runner = _load()
    lemmas = select_lemmas(registry, args.names, args.quick)
    if args.list:
        for lemma in lemmas:
            print(f"{lemma.name:<30} {runner.bound_text(lemma.bound):<10} "
                  f"{lemma.expected:<6} {lemma.statement}")
        return 0
    if args.verify is not None:
        if args.transcript is None:
            return _verify(lemmas, Path(args.verify), not args.no_cvc5, args.cvc5_unknown)
        target = writable_target(args.transcript, option="--transcript")  # before solving
        transcript = io.StringIO()
        status = _verify(lemmas, Path(args.verify), not args.no_cvc5, args.cvc5_unknown,
                         transcript)
        write_atomic(target, transcript.getvalue())
        return status
    out = writable_directory(args.out, option="--out")  # before any solving
    solvers = ("z3",) if args.no_cvc5 or args.keep_cvc5 else ("z3", "cvc5")
    print(f"{'lemma':<30}{'bound':<12}{'z3':<9}{'cvc5':<9}{'expected':<10}{'seconds':>8}")
    differ, unknown = 0, 0
    progress = progress_wanted(sys.stderr)
    for n, lemma in enumerate(lemmas, 1):
        bound = lemma.bound if args.bound is None else args.bound
        if progress:
            print(f"[{n}/{len(lemmas)}] {lemma.name} ({runner.bound_text(bound)})",
                  file=sys.stderr, flush=True)
        record, text = runner.check(lemma, bound, args.rlimit, solvers, timeout_s=args.timeout)
        kept = args.keep_cvc5 and runner.carry_cvc5(record, _previous(out, lemma.name))
        if args.keep_cvc5 and not kept:
            print(f"{lemma.name}: cvc5's verdict not kept (no record with the same texts)",
                  file=sys.stderr)
        runner.write(record, text, out)
        bad = _differs(record, lemma, "cvc5" in solvers or kept)
        differ += bad
        unknown += record["cvc5"]["verdict"] == "unknown"
        mark = "  DIFFERS" if bad else ""
        if runner.cut_by_net(record["reason_unknown"]):
            mark += "  (z3 cut by the wall-clock net, not its rlimit: not reproducible)"
        if not _reproducible(record):
            mark += "  (cvc5 cut by a safety net, not its budget: not reproducible)"
        print(f"{lemma.name:<30}{record['bounds']:<12}{record['verdict']:<9}"
              f"{record['cvc5']['verdict']:<9}{lemma.expected:<10}{record['seconds']:>8.2f}"
              f"{mark}", flush=True)
    print(f"{len(lemmas)} lemmas, " + ("every verdict as expected" if not differ
          else f"{differ} verdicts DIFFER from the expected ones")
          + f"; records in {out}/")
    if unknown:
        print(f"cvc5 'unknown' ({unknown}): cvc5 stops at a fixed resource budget, so its "
              "verdicts are reproducible, and these lemmas need more; the z3 column is the "
              f"verdict, and each record in {out}/ names cvc5's reason")
    return 1 if differ else 0


def _previous(out: Path, name: str) -> dict[str, Any] | None:
    """The record of ``name`` in ``out`` before this run, if there is one."""
    path = out / f"{name}.json"
    return json.loads(path.read_text(encoding="utf-8")) if path.is_file() else None


def _differs(record: dict[str, Any], lemma: Any, cvc5_asked: bool) -> bool:
    """z3 disagrees (on either formulation), or cvc5 must decide the lemma and does not.

    cvc5 is required at the lemma's own bound (the committed artifact's); at
    another ``--bound`` its verdict is recorded only.
    """
    entry = record["cvc5"]
    return (not record["agrees"]
            or entry["z3_verdict"] not in (None, lemma.expected)
            or (cvc5_asked and lemma.cvc5 == "required" and record["bound"] == lemma.bound
                and entry["verdict"] not in ("not run", lemma.expected)))


def _reproducible(record: dict[str, Any]) -> bool:
    """No cvc5 verdict of the record was cut by a safety net (CPU or wall clock)."""
    entry = record["cvc5"]
    return not any(str(entry[key] or "").startswith(("TIMEOUT", "CPULIMIT"))
                   for key in ("reason", "original_reason"))


#: how ``--verify`` prints each status of ``voxline.proofs.verify.classify``
_SHOWN = {"ok": "ok", "re-decided": "TEXT CHANGED, CLAIM HOLDS", "broken": "CLAIM BROKE",
          "failed": "FAILED"}


def _verify(lemmas: list[Any], directory: Path, use_cvc5: bool, cvc5_unknown: bool,
            transcript: Any = None) -> int:
    """Re-check the records in ``directory``; print one line per lemma; write nothing.

    A record whose text the code no longer builds is re-decided on the code's
    query: "TEXT CHANGED, CLAIM HOLDS" (exit 0, the record is stale) or "CLAIM
    BROKE" (exit 1). Any other problem of a record is "FAILED" (exit 1).
    ``transcript``: a file that gets the same lines (timing-free, so a committed
    transcript can be diffed against a reviewer's run).
    """
    from voxline.proofs import verify

    if not directory.is_dir():
        raise UsageError(f"--verify: {directory} is not a directory")
    counts = dict.fromkeys(verify.STATUSES, 0)

    def say(line: str) -> None:
        print(line, flush=True)
        if transcript is not None:
            transcript.write(line + "\n")

    for lemma in lemmas:
        status, messages = verify.classify(lemma, directory, use_cvc5, cvc5_unknown)
        counts[status] += 1
        say(f"{lemma.name:<30}{_SHOWN[status]}" + (": " + "; ".join(messages) if messages
                                                    else ""))
    bad = counts["broken"] + counts["failed"]
    summary = (f"{len(lemmas)} records in {directory}/: {counts['ok']} re-check as committed, "
               f"{counts['re-decided']} with changed text whose claims still hold, "
               f"{counts['broken']} claims broke, {counts['failed']} failed")
    say(summary)
    return 1 if bad else 0
