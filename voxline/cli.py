"""The ``voxline`` command line: finds the subcommands in :mod:`voxline.commands`.

Exit status: 0 on success, 1 when a check the command ran did not hold, 2 for
bad input (one line on stderr, never a traceback), 130 on Ctrl-C, 128 + N
on SIGTERM/SIGHUP (N = 15 / 1).
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import signal
import sys
from collections.abc import Sequence
from types import ModuleType
from typing import NoReturn

from voxline import commands
from voxline.commands import Terminated, UsageError
from voxline.files import OutputError

#: The order ``voxline --help`` lists the commands in; others follow by name.
ORDER = ("line", "trace", "demo", "check", "vectors", "prove", "bench")


class _Parser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose errors are one line on stderr and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _command_modules() -> list[ModuleType]:
    names = [m.name for m in pkgutil.iter_modules(commands.__path__) if not m.name.startswith("_")]
    names.sort(key=lambda n: (ORDER.index(n) if n in ORDER else len(ORDER), n))
    return [importlib.import_module(f"voxline.commands.{n}") for n in names]


def build_parser() -> argparse.ArgumentParser:
    """The full parser, one subparser per command module."""
    parser = _Parser(
        prog="voxline",
        description="The nearest-voxel discrete line between two integer points: "
        "an exact spec, Kaufman's DDA, the Boyer-Bourdin span algorithm, proofs "
        "and a conformance checker.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for module in _command_modules():
        cmd = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.register(cmd)
        cmd.set_defaults(run=module.run)
    return parser


#: The signals that end a command promptly with exit status 128 + signum.
STOP_SIGNALS = (signal.SIGTERM, signal.SIGHUP)


def _raise_terminated(signum: int, frame: object) -> NoReturn:
    raise Terminated(signum)


def _install_stop_handlers() -> None:
    for signum in STOP_SIGNALS:
        signal.signal(signum, _raise_terminated)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line on ``argv`` (default ``sys.argv[1:]``); return the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "run", None) is None:
        parser.print_help()
        return 2
    _install_stop_handlers()
    try:
        return int(args.run(args))
    except (UsageError, OutputError) as exc:
        print(f"voxline {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"voxline {args.command}: interrupted", file=sys.stderr)
        return 130
    except Terminated as exc:
        name = signal.Signals(exc.signum).name
        print(f"voxline {args.command}: terminated by {name}", file=sys.stderr)
        return 128 + exc.signum
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    raise SystemExit(main())
