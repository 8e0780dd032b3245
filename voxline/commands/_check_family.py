"""``voxline check --family walk|supercover TARGET``: the traversal part of ``check``.

Not a command of its own (the leading underscore keeps it out of the command
list): :func:`run_family` is what ``check`` runs for a traversal family. The
exit status is ``check``'s: 0 when the target conforms (with ``--corners
auto``: to at least one corner policy), 1 when it does not or a request
inside the domain failed, 2 for a usage error or a target that cannot be run.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
from collections.abc import Callable
from typing import Any

from voxline.commands import UsageError

EXIT = {"conforms": 0, "nonconforming": 1, "error": 2}


def run_family(args: argparse.Namespace, options: Any, outputs: dict[str, Any],
               show: Callable[[str], None],
               run_line: Callable[[argparse.Namespace, Any], int]) -> int:
    """Check ``args.target`` as a traversal of ``args.family``; print the report.

    ``--family auto`` (also the default, ``None``) first tells the family
    (:func:`choose_family`); a line is checked with ``run_line``, ``check``'s
    own, on the process that answered the probes."""
    from voxline.conformance import family_report
    from voxline.conformance.family import FamilyCheck, traversal_target
    from voxline.conformance.targets import TargetUnavailable
    from voxline.files import write_atomic

    if args.family in (None, "auto"):
        args.family, started = choose_family(args, options)
        if args.family == "line":
            return run_line(args, started)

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


#: the target kinds whose family is told from their answers (the others are the
#: project's own lines, by name)
PROBED_KINDS = ("python", "cmd", "lib")


def choose_family(args: argparse.Namespace, options: Any) -> tuple[str, Any]:
    """``(family, target)`` for ``--family auto``: the family of ``args.target`` and, for a
    line, the target already started to tell it (``None`` when nothing was started).

    ``--ties POLICY`` names a line and ``--corners POLICY`` a walk, and a project
    implementation's name is a line: no probe then. Otherwise the target is asked
    :func:`~voxline.conformance.family_detect.detect`'s probes through the line's
    worker (:mod:`voxline.conformance.worker`, room for a line; the probes are so
    short that a traversal's answer fits), and the family named is said on stderr
    (unless ``--quiet``). A line target goes on on that process; a traversal target
    is closed, to be started again in the traversal worker by :func:`run_family`.
    A target that cannot start is left to the line check, which reports it once
    (the target does not try to start again)."""
    from voxline.conformance.family_detect import detect
    from voxline.conformance.targets import TargetUnavailable, parse_target

    if args.ties != "auto":
        return "line", None
    if args.corners != "auto":
        return "walk", None
    if args.target.partition(":")[0] not in PROBED_KINDS:
        return "line", None
    try:
        target = parse_target(args.target, dim=options.dim, timeout=options.timeout)
    except TargetUnavailable as exc:
        raise UsageError(str(exc)) from None
    try:
        family, why = detect(target, options.dim)
    except TargetUnavailable:
        return "line", target
    except BaseException:
        target.close()  # a stop signal while probing leaves no process behind
        raise
    if options.progress:
        with contextlib.suppress(BrokenPipeError, OSError, ValueError):
            print(f"voxline check: --family auto: {family} ({why})", file=sys.stderr,
                  flush=True)
    if family == "line":
        return family, target
    target.close()
    return family, None


#: the project's traversal implementations: name -> (module, function) of ``f(p, q, corners=)``
OWN_WALKS = {"spec": ("voxline.spec", "walk"), "reference": ("voxline.reference", "walk"),
             "fast": ("voxline", "walk")}
OWN_SUPERCOVERS = {"spec": ("voxline.spec", "supercover"), "fast": ("voxline", "supercover")}


def _own_function(module: str, name: str, corners: str | None) -> Callable[..., Any]:
    import importlib

    func = getattr(importlib.import_module(module), name)
    if corners is None:
        return func  # type: ignore[no-any-return]
    return lambda p, q: func(p, q, corners=corners)


def run_own_family(args: argparse.Namespace, options: Any, show: Callable[[str], None]) -> int:
    """``voxline check --own --family walk|supercover``: every project traversal under
    every corner policy it claims (all of them), one table; exit 1 if one does not conform."""
    from voxline.conformance import corner_search
    from voxline.conformance.family import FamilyCheck
    from voxline.conformance.family_report import counterexample_lines, policy_name
    from voxline.conformance.targets import FunctionTarget
    from voxline.conformance.traversal_oracle import policies_for

    own = OWN_WALKS if args.family == "walk" else OWN_SUPERCOVERS
    policies = policies_for(options.dim) if args.family == "walk" else ("supercover",)
    sizes = corner_search.Sizes(16, 4, 4, max_planar=4)
    lines = [f"Conformance of the project's {args.family} implementations (dimension "
             f"{options.dim}, {' + '.join(options.modes)})",
             f"  {'implementation':<15}{'verdict':<15}{'conforming policies'}"]
    broken: list[str] = []
    details: list[str] = []
    for name, (module, function) in own.items():
        good = []
        for c in policies:
            corners = None if args.family == "supercover" else c
            target = FunctionTarget(_own_function(module, function, corners), name)
            r = FamilyCheck(target, options, args.family, "auto" if corners is None else c,
                            sizes).run()
            if r.verdict == "conforms":
                good.append(c)
            elif r.counterexample is not None:
                details.append(f"{name}: {policy_name(r, c)}:")
                details.extend(counterexample_lines(r.counterexample, indent="  "))
        verdict = "conforms" if len(good) == len(policies) else "nonconforming"
        if verdict != "conforms":
            broken.append(name)
        lines.append(f"  {name:<15}{verdict:<15}{' '.join(good) or '-'}")
    show("\n".join(lines + details))
    return 1 if broken else 0
