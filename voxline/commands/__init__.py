"""The subcommands of ``voxline``, one module each.

A command module defines ``NAME``, ``HELP`` (one line), ``register(parser)``
(adds its arguments to its ``argparse`` subparser) and ``run(args) -> int``
(the exit status). It reports bad input by raising :class:`UsageError`, which
the command line prints as one line and turns into exit status 2.
"""


class UsageError(Exception):
    """Bad input on the command line: printed as one line, exit status 2."""
