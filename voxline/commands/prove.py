"""``voxline prove [NAME ...]``: check the z3 lemmas, print a table, write the artifacts.

Each lemma is checked on the exact SMT-LIB2 text it writes; the run writes
``NAME.smt2`` and ``NAME.json`` (the record) per lemma into ``--out``. Exit
status 1 when a verdict differs from the lemma's expected one (``unknown``
included), 2 for bad input.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from voxline.commands import UsageError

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
    parser.add_argument("--timeout", type=float, metavar="SECONDS",
                        help="per-lemma solver timeout (default: each lemma's own)")
    parser.add_argument("--list", action="store_true",
                        help="list the lemmas with their claims and exit")


def _load() -> Any:
    try:
        from voxline.proofs import registry, runner
    except ImportError as exc:
        raise UsageError(f"voxline prove needs z3-solver ({exc}); install the proofs extra: "
                         "pip install 'voxline[proofs]'") from None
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
    if args.timeout is not None and args.timeout <= 0:
        raise UsageError(f"--timeout must be a positive number of seconds, got {args.timeout}")


def run(args: argparse.Namespace) -> int:
    _check_options(args)
    registry, runner = _load()
    lemmas = select_lemmas(registry, args.names, args.quick)
    if args.list:
        for lemma in lemmas:
            print(f"{lemma.name:<30} {runner.bound_text(lemma.bound):<10} "
                  f"{lemma.expected:<6} {lemma.statement}")
        return 0
    out = Path(args.out)
    print(f"{'lemma':<30}{'bound':<12}{'verdict':<9}{'expected':<10}{'seconds':>8}")
    differ = 0
    for n, lemma in enumerate(lemmas, 1):
        bound = lemma.bound if args.bound is None else args.bound
        print(f"[{n}/{len(lemmas)}] {lemma.name} ({runner.bound_text(bound)})",
              file=sys.stderr, flush=True)
        record, text = runner.check(lemma, bound, args.timeout)
        runner.write(record, text, out)
        differ += not record["agrees"]
        mark = "" if record["agrees"] else "  DIFFERS"
        print(f"{lemma.name:<30}{record['bounds']:<12}{record['verdict']:<9}"
              f"{lemma.expected:<10}{record['seconds']:>8.2f}{mark}", flush=True)
    print(f"{len(lemmas)} lemmas, " + ("every verdict as expected" if not differ
          else f"{differ} verdicts DIFFER from the expected ones")
          + f"; records in {out}/")
    return 1 if differ else 0
