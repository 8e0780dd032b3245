"""The checker's worker: runs a ``python:`` or ``lib:`` target behind the line protocol.

``python -m voxline.conformance.worker python MODULE:FUNCTION`` (or
``path/to/file.py:FUNCTION``) and ``... lib PATH.so SYMBOL 2|3`` load the target,
print ``ready`` and then answer one request per line (see :mod:`.protocol`).
The checker talks to this process like to any ``cmd:`` target, so a target
that crashes (a segfault in a shared library), hangs or prints to stdout takes
down only the worker: the real stdout is kept for answers and the target's own
prints go to stderr.
"""

from __future__ import annotations

import ctypes
import importlib
import importlib.util
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any, BinaryIO

from voxline.conformance.flags import in_int64
from voxline.conformance.protocol import answer_line
from voxline.conformance.targets import TargetError, as_voxels

Point = tuple[int, ...]
Answer = Callable[[Point, Point], bytes]
#: how many voxels past ``n + 1`` a target may return before the worker stops reading
SLACK = 16
#: the value written past the capacity given to a ``lib:`` function, to see overruns
SENTINEL = 0x5A5A5A5A5A5A5A5A


class TargetFault(Exception):
    """What the target did wrong, as one line for an ``error`` answer."""


def _steps(p: Point, q: Point) -> int:
    return max(abs(b - a) for a, b in zip(p, q, strict=True))


def _load_function(spec: str) -> Callable[..., Any]:
    where, _, name = spec.rpartition(":")
    if not where or not name:
        raise TargetFault(f"expected MODULE:FUNCTION or FILE.py:FUNCTION, got {spec!r}")
    if where.endswith(".py"):
        sys.path.insert(0, str(Path(where).resolve().parent))  # so its own imports work
        module_spec = importlib.util.spec_from_file_location(Path(where).stem, where)
        if module_spec is None or module_spec.loader is None:
            raise TargetFault(f"cannot load {where}")
        module = importlib.util.module_from_spec(module_spec)
        sys.modules.setdefault(module_spec.name, module)  # dataclasses, pickling look here
        module_spec.loader.exec_module(module)
    else:
        module = importlib.import_module(where)
    func = getattr(module, name, None)
    if not callable(func):
        raise TargetFault(f"{where} has no function {name!r}")
    return func  # type: ignore[no-any-return]


def python_answerer(spec: str) -> Answer:
    """Answers from the Python function named by ``spec``: ``f(p, q)`` -> voxels."""
    func = _load_function(spec)

    def answer(p: Point, q: Point) -> bytes:
        try:
            result = func(p, q)
            voxels = as_voxels(result, _steps(p, q) + 1 + SLACK)
        except OverflowError:
            return b"overflow\n"
        except TargetError as exc:
            raise TargetFault(str(exc)) from None
        except Exception as exc:  # the target's own failure, reported, not ours
            raise TargetFault(f"raised {type(exc).__name__}: {exc}") from None
        for i, voxel in enumerate(voxels):
            if len(voxel) != len(p):
                raise TargetFault(f"voxel {i} has {len(voxel)} coordinates, expected {len(p)}")
        try:
            return answer_line(voxels)
        except ValueError:  # an integer beyond Python's str() digit limit
            raise TargetFault("returned an integer of more than 4300 digits") from None

    return answer


def lib_answerer(path: str, symbol: str, dim: int = 3) -> Answer:
    """Answers from ``int64_t SYMBOL(const int64_t p[D], const int64_t q[D], int64_t *out,
    int64_t capacity)`` in the shared library ``path`` (``D = dim``, 2 or 3).

    The function writes at most ``capacity`` voxels of ``D`` coordinates into
    ``out`` and returns how many the line has (negative: it declines). An
    answer of more than ``capacity`` voxels is read again with the room it
    asked for, up to :data:`SLACK` more; beyond that it is cut there (a wrong
    answer, judged by the checker)."""
    try:
        library = ctypes.CDLL(path)
        func = getattr(library, symbol)
    except (OSError, AttributeError) as exc:
        raise TargetFault(f"cannot load {symbol} from {path}: {exc}") from None
    int64_p = ctypes.POINTER(ctypes.c_int64)
    func.argtypes = [int64_p, int64_p, int64_p, ctypes.c_int64]
    func.restype = ctypes.c_int64

    word = ctypes.sizeof(ctypes.c_int64)
    guard = b"\x5a" * (word * dim * SLACK)  # SLACK voxels of SENTINEL, byte by byte

    def call(p: Point, q: Point, capacity: int) -> tuple[int, list[int]]:
        out = (ctypes.c_int64 * (dim * (capacity + SLACK)))()
        end = ctypes.addressof(out) + word * dim * capacity
        ctypes.memmove(end, guard, len(guard))
        count = func((ctypes.c_int64 * dim)(*p), (ctypes.c_int64 * dim)(*q), out, capacity)
        if ctypes.string_at(end, len(guard)) != guard:
            raise TargetFault(f"wrote past the capacity of {capacity} voxels it was given")
        return count, out[: dim * min(max(count, 0), capacity)]

    def answer(p: Point, q: Point) -> bytes:
        if len(p) != dim:
            raise TargetFault(f"the lib: ABI here is {dim}D, got a {len(p)}D request")
        if not in_int64(p, q):
            return b"overflow\n"
        capacity = _steps(p, q) + 1
        count, values = call(p, q, capacity)
        if count < 0:
            return b"overflow\n"
        if count > capacity:
            count, values = call(p, q, min(count, capacity + SLACK))
        return (" ".join(map(str, values)) + "\n").encode("ascii")

    return answer


def _parse_request(line: bytes) -> tuple[Point, Point]:
    values = [int(t) for t in line.split()]
    if not values or len(values) % 2:
        raise TargetFault(f"bad request {line!r:.60}")
    half = len(values) // 2
    return tuple(values[:half]), tuple(values[half:])


def serve(answer: Answer, requests: BinaryIO, answers: BinaryIO) -> None:
    """Answer every request line from ``requests`` on ``answers``, flushing each."""
    for line in requests:
        try:
            p, q = _parse_request(line)
            reply = answer(p, q)
        except TargetFault as exc:
            reply = ("error " + " ".join(str(exc).split()) + "\n").encode("ascii", "replace")
        answers.write(reply)
        answers.flush()


def main(argv: list[str]) -> int:
    """Run the worker; the first argument is ``python`` or ``lib``."""
    answers = os.fdopen(os.dup(1), "wb", buffering=0)
    os.dup2(2, 1)  # what the target prints goes to stderr, not into the answers
    try:
        if argv[:1] == ["python"] and len(argv) == 2:
            answer = python_answerer(argv[1])
        elif argv[:1] == ["lib"] and len(argv) == 4 and argv[3] in ("2", "3"):
            answer = lib_answerer(argv[1], argv[2], int(argv[3]))
        else:
            raise TargetFault("usage: worker python MODULE:FUNCTION | lib PATH SYMBOL 2|3")
    except TargetFault as exc:
        answers.write(f"error {exc}\n".encode("ascii", "replace"))
        return 2
    except Exception as exc:  # import errors and the like, inside the target's module
        answers.write(f"error cannot load the target: {type(exc).__name__}: {exc}\n"
                      .encode("ascii", "replace"))
        return 2
    answers.write(b"ready\n")
    serve(answer, sys.stdin.buffer, answers)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
