"""A stand-in command run through ``voxline.cli.main``, for what the command line guarantees.

``python fake_command.py MODE STATUS`` runs the command ``fake``, which does
MODE and then returns STATUS:

- ``print``: prints 1 MB with ``print`` (a closed pipe stops it halfway);
- ``report``: prints 1 MB with ``voxline.stdout.report`` (a verdict's report);
- ``small``: prints one short line, left in the buffer until the end;
- ``block``: stays inside one C call that releases the GIL and does not return
  for minutes (z3 factoring a product of four primes, with z3's own Ctrl-C
  handling off, as ``voxline prove`` runs it), so only the watchdog can stop it;
- ``memory``: raises ``MemoryError``.
"""

from __future__ import annotations

import argparse
import sys
import types

from voxline import cli, stdout

MEGABYTE = "x" * 1023 + "\n"


def run(args: argparse.Namespace) -> int:
    if args.mode == "print":
        for _ in range(1024):
            print(MEGABYTE, end="")
    elif args.mode == "report":
        stdout.report(MEGABYTE * 1024)
    elif args.mode == "small":
        print("a short line")
    elif args.mode == "block":
        block_in_solver()
    elif args.mode == "memory":
        raise MemoryError
    return args.status


def block_in_solver() -> None:
    import z3

    z3.set_param("ctrl_c", False)
    x, y = z3.Ints("x y")
    solver = z3.Solver()
    product = 1000000007 * 998244353 * 1000000009 * 999999937
    solver.add(x * y == product, x > 1, y > 1, x < y, x * x > 10**15)
    print("blocking", file=sys.stderr, flush=True)
    solver.check()


def register(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("mode", choices=("print", "report", "small", "block", "memory"))
    parser.add_argument("status", type=int)


FAKE = types.SimpleNamespace(NAME="fake", HELP="a stand-in command", register=register, run=run)

if __name__ == "__main__":
    cli._command_modules = lambda: [FAKE]  # the one command of this command line
    raise SystemExit(cli.main(["fake", *sys.argv[1:]]))
