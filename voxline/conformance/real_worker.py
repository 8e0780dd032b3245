"""The checker's worker for float64 endpoints: a ``python:`` or ``lib:`` target
behind the float line protocol (:mod:`.real_protocol`).

``python -m voxline.conformance.real_worker python MODULE:FUNCTION`` calls
``f(p, q)`` with two tuples of Python ``float``; ``... lib PATH.so SYMBOL 2|3``
calls ``int64_t SYMBOL(const double p[D], const double q[D], int64_t *out,
int64_t capacity)``, the integer ABI of :mod:`.worker` with ``double``
endpoints: it writes at most ``capacity`` voxels into ``out`` and returns how
many the answer has (negative: it declines). The capacity is
:func:`~.real_protocol.room`, for every family; the memory after it is
guarded as in :mod:`.worker`. It is :mod:`.worker` itself (the same process
rules: ``ready`` first, one answer line per request, the target's own prints to
stderr) with the float request, that room and the double ABI put in, as
:mod:`.traversal_worker` puts in its own room.
"""

from __future__ import annotations

import ctypes
import sys
from collections.abc import Callable
from typing import Any

from voxline.conformance import worker
from voxline.conformance.real_protocol import parse_request, room
from voxline.conformance.worker import SLACK, TargetFault

Point = tuple[float, ...]
Answer = Callable[[Point, Point], bytes]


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


def _steps(p: Point, q: Point) -> int:
    """The room of an answer, less one (the worker adds the first voxel)."""
    return room(p, q) - 1


def _parse_request(line: bytes) -> tuple[Point, Point]:
    try:
        return parse_request(line)
    except (ValueError, UnicodeDecodeError) as exc:
        raise TargetFault(f"bad request: {exc}") from None


def main(argv: list[str]) -> int:
    """Run :func:`voxline.conformance.worker.main` with float requests, the float room
    and the double ABI."""
    worker._steps = _steps  # type: ignore[assignment]  # noqa: SLF001 - its length rule
    worker._parse_request = _parse_request  # type: ignore[assignment]  # noqa: SLF001
    worker.lib_answerer = lib_answerer  # type: ignore[assignment]
    return worker.main(argv)


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
