"""``voxline check --family walk|supercover TARGET``: the traversal part of ``check``.

Not a command of its own (the leading underscore keeps it out of the command
list): :func:`run_family` is what ``check`` runs for a traversal family. The
exit status is ``check``'s: 0 when the target conforms (with ``--corners
auto``: to at least one corner policy), 1 when it does not or a request
inside the domain failed, 2 for a usage error or a target that cannot be run.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from typing import Any

from voxline.commands import UsageError

EXIT = {"conforms": 0, "nonconforming": 1, "error": 2}


def run_family(args: argparse.Namespace, options: Any, outputs: dict[str, Any],
               show: Callable[[str], None], run_line: Callable[[argparse.Namespace], int]) -> int:
    """Check ``args.target`` as a traversal of ``args.family``; print the report.

    ``--family auto`` first tells the family from a few answers
    (:mod:`~voxline.conformance.family_detect`), says which and why on stderr,
    then checks that family (a line with ``run_line``, ``check``'s own)."""
    from voxline.conformance import family_report
    from voxline.conformance.family import FamilyCheck, traversal_target
    from voxline.conformance.targets import TargetUnavailable
    from voxline.files import write_atomic

    if args.family == "auto":
        from voxline.conformance.family_detect import detect

        try:
            probe = traversal_target(args.target, dim=options.dim, timeout=options.timeout)
        except TargetUnavailable as exc:
            raise UsageError(str(exc)) from None
        args.family, why = detect(probe, options.dim)
        print(f"voxline check: --family auto: {args.family} ({why})", file=sys.stderr)
        if args.family == "line":
            return run_line(args)

    if args.ties != "auto":
        raise UsageError("--ties is the line's tie policy; for --family walk give --corners")
    if args.family == "supercover" and args.corners != "auto":
        raise UsageError("--corners applies to --family walk; the supercover has no policy")
    try:
        target = traversal_target(args.target, dim=options.dim, timeout=options.timeout)
        check = FamilyCheck(target, options, args.family, args.corners)
    except (TargetUnavailable, ValueError) as exc:
        raise UsageError(str(exc)) from None
    result = check.run()
    if "--json" in outputs:
        write_atomic(outputs["--json"], json.dumps(family_report.as_json(result), indent=1) + "\n")
    if "--junit" in outputs:
        from voxline.conformance import family_junit

        write_atomic(outputs["--junit"], family_junit.document(result))
    show(family_report.text(result))
    return EXIT[result.verdict]
