"""``voxline check --endpoints float64 TARGET``: the float-endpoint part of ``check``.

Not a command of its own: :func:`run_real` is what ``check`` runs when the
target is to receive float64 endpoints (:mod:`voxline.conformance.real_check`).
The exit status is ``check``'s: 0 when the target conforms (with ``auto``: to
at least one policy), 1 when it does not or a request failed, 2 for a usage
error or a target that cannot be run.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from typing import Any

from voxline.commands import UsageError

EXIT = {"conforms": 0, "nonconforming": 1, "error": 2}


def _policy(args: argparse.Namespace) -> str:
    if args.family == "line":
        if args.corners != "auto":
            raise UsageError("--corners applies to --family walk; for a line give --ties")
        if "@" in args.ties:
            raise UsageError(f"--ties {args.ties}: the endpoint-ordering variants are not "
                             "checked with --endpoints float64; give a policy or auto")
        return str(args.ties)
    if args.ties != "auto":
        raise UsageError("--ties is the line's tie policy; for --family walk give --corners")
    if args.family == "supercover" and args.corners != "auto":
        raise UsageError("--corners applies to --family walk; the supercover has no policy")
    return str(args.corners)


def run_real(args: argparse.Namespace, options: Any, outputs: dict[str, Any],
             show: Callable[[str], None]) -> int:
    """Check ``args.target`` on float64 endpoints; write ``--json``, print the report."""
    from voxline.conformance import real_report
    from voxline.conformance.real_check import RealCheck, real_target
    from voxline.conformance.targets import TargetUnavailable
    from voxline.files import write_atomic

    if args.own:
        raise UsageError("--endpoints float64 checks one TARGET, not --own")
    if args.domain != "int64" or args.max_coord != "2**64":
        raise UsageError("--domain and --max-coord bound integer requests; with --endpoints "
                         "float64 every request is float64 (the report lists the magnitudes)")

    def target() -> Any:
        try:
            return real_target(args.target, dim=options.dim, timeout=options.timeout,
                               float_format=args.float_format)
        except (TargetUnavailable, ValueError) as exc:
            raise UsageError(str(exc)) from None

    if args.family == "auto":
        from voxline.conformance.family_detect import detect

        args.family, why = detect(target(), options.dim)  # integer-valued float probes
        print(f"voxline check: --family auto: {args.family} ({why})", file=sys.stderr)
    try:
        check = RealCheck(target(), options, args.family, _policy(args))
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    result = check.run()
    if "--json" in outputs:
        write_atomic(outputs["--json"], json.dumps(real_report.as_json(result), indent=1) + "\n")
    if "--junit" in outputs:
        from voxline.conformance import real_junit

        write_atomic(outputs["--junit"], real_junit.document(result))
    show(real_report.text(result))
    return EXIT[result.verdict]
