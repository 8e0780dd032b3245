"""The subcommands of ``voxline``, one module each.

A command module defines ``NAME``, ``HELP`` (one line), ``register(parser)``
(adds its arguments to its ``argparse`` subparser) and ``run(args) -> int``
(the exit status). It reports bad input by raising :class:`UsageError`, which
the command line prints as one line and turns into exit status 2.
"""


class UsageError(Exception):
    """Bad input on the command line: printed as one line, exit status 2."""


class Terminated(BaseException):
    """The process was asked to stop by a signal (SIGTERM, SIGHUP).

    Raised by the handler :func:`voxline.cli.main` installs, so ``finally``
    blocks run (child processes are killed, temporary files removed). It is a
    ``BaseException`` so that ``except Exception`` clauses do not swallow it;
    the command line turns it into exit status ``128 + signum``.
    """

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum
