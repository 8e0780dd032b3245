"""The checker's worker for float64 endpoints: a ``python:`` or ``lib:`` target
behind the float line protocol (:mod:`.real_protocol`).

``python -m voxline.conformance.real_worker python MODULE:FUNCTION`` calls
``f(p, q)`` with two tuples of Python ``float``; ``... lib PATH.so SYMBOL 2|3``
calls ``int64_t SYMBOL(const double p[D], const double q[D], int64_t *out,
int64_t capacity)``, the integer ABI of :mod:`.worker` with ``double``
endpoints: it writes at most ``capacity`` voxels into ``out`` and returns how
many the answer has (negative: it declines). The capacity is
:func:`~.real_protocol.room`, for every family; the memory after it is
guarded as in :mod:`.worker`. Otherwise the same process rules: ``ready``
first, one answer line per request, the target's own prints to stderr.
"""

from __future__ import annotations

import ctypes
import os
import sys
from collections.abc import Callable
from typing import Any, BinaryIO

from voxline.conformance.protocol import answer_line
from voxline.conformance.real_protocol import parse_request, room
from voxline.conformance.targets import TargetError, as_voxels
from voxline.conformance.worker import SLACK, TargetFault, _load_function

Point = tuple[float, ...]
Answer = Callable[[Point, Point], bytes]


def python_answerer(spec: str) -> Answer:
    """Answers from ``f(p, q)`` (tuples of ``float``) -> voxels."""
    func = _load_function(spec)

    def answer(p: Point, q: Point) -> bytes:
        try:
            voxels = as_voxels(func(p, q), room(p, q) + SLACK)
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
    """Answers from the ``double`` ABI above in the shared library ``path``."""
    try:
        func: Any = getattr(ctypes.CDLL(path), symbol)
    except (OSError, AttributeError) as exc:
        raise TargetFault(f"cannot load {symbol} from {path}: {exc}") from None
    double_p = ctypes.POINTER(ctypes.c_double)
    int64_p = ctypes.POINTER(ctypes.c_int64)
    func.argtypes = [double_p, double_p, int64_p, ctypes.c_int64]
    func.restype = ctypes.c_int64
    word = ctypes.sizeof(ctypes.c_int64)
    guard = b"\x5a" * (word * dim * SLACK)

    def call(p: Point, q: Point, capacity: int) -> tuple[int, list[int]]:
        out = (ctypes.c_int64 * (dim * (capacity + SLACK)))()
        end = ctypes.addressof(out) + word * dim * capacity
        ctypes.memmove(end, guard, len(guard))
        count = func((ctypes.c_double * dim)(*p), (ctypes.c_double * dim)(*q), out, capacity)
        if ctypes.string_at(end, len(guard)) != guard:
            raise TargetFault(f"wrote past the capacity of {capacity} voxels it was given")
        return count, out[: dim * min(max(count, 0), capacity)]

    def answer(p: Point, q: Point) -> bytes:
        if len(p) != dim:
            raise TargetFault(f"the lib: ABI here is {dim}D, got a {len(p)}D request")
        capacity = room(p, q)
        count, values = call(p, q, capacity)
        if count < 0:
            return b"overflow\n"
        if count > capacity:
            count, values = call(p, q, min(count, capacity + SLACK))
        return (" ".join(map(str, values)) + "\n").encode("ascii")

    return answer


def serve(answer: Answer, requests: BinaryIO, answers: BinaryIO) -> None:
    """Answer every request line from ``requests`` on ``answers``, flushing each."""
    for line in requests:
        try:
            try:
                p, q = parse_request(line)
            except (ValueError, UnicodeDecodeError) as exc:
                raise TargetFault(f"bad request: {exc}") from None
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
            raise TargetFault("usage: real_worker python MODULE:FUNCTION | lib PATH SYMBOL 2|3")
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
