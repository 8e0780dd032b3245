"""Race ``voxline.lines`` against a thread that keeps changing its inputs (issue 10 item 1).

Run as a script (``python tests/race/mutate_inputs.py ROUNDS``) by
tests/test_fast_race.py, in a subprocess, so a crash is a failed test rather
than a dead test run. While one thread calls ``voxline.lines(S, E)`` (the
kernel releases the GIL), another sets ``E[-1, 1]`` to a value from
:data:`VALUES`: huge ones (2**62: a write far outside the output if the
kernel trusted a stale length; 2**40: minutes of work) and small ones (a
silently mixed result). Every call must either raise ``ValueError`` (or
``OverflowError``) or return exactly the lines of one state the inputs were
in: every line but the last unchanged, the last one the line to one of the
values written. With ``out=``, guard cells on both sides of the output must
stay untouched. Prints ``ok <calls> <raised>`` and exits 0, else exits 1
with the first mismatch.
"""

from __future__ import annotations

import sys
import threading

import numpy as np

import voxline

SMALL = (3, 40, 90)
VALUES = (*SMALL, 2**40, 2**62)
GUARD = 64
SENTINEL = -123456789


def batch() -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(11)
    starts = rng.integers(-1000, 1000, size=(1500, 3)).astype(np.int64)
    ends = starts + rng.integers(-90, 91, size=(1500, 3))
    ends[-1] = starts[-1] + (100, 3, 7)
    return np.ascontiguousarray(starts), np.ascontiguousarray(ends)


def expected(starts: np.ndarray, ends: np.ndarray) -> tuple[np.ndarray, dict[int, list]]:
    """The voxels of every line but the last, and the last line for each small value."""
    head, _ = voxline.lines(starts[:-1].copy(), ends[:-1].copy())
    last = {}
    for v in SMALL:
        e = ends[-1].copy()
        e[1] = v
        last[v] = voxline.spec.line(tuple(starts[-1].tolist()), tuple(e.tolist()))
    return head.copy(), last


def check(voxels: np.ndarray, offsets: np.ndarray, head: np.ndarray, last: dict) -> str | None:
    if not np.array_equal(voxels[: offsets[-2]], head):
        return "a line other than the changed one differs"
    tail = [tuple(v) for v in voxels[offsets[-2]:].tolist()]
    if tail not in last.values():
        return f"the changed line is not the line of any value written: {tail[:4]}..."
    return None


def guarded_out(total: int) -> tuple[np.ndarray, np.ndarray]:
    cells = np.full(3 * total + 2 * GUARD, SENTINEL, dtype=np.int32)
    return cells, cells[GUARD:GUARD + 3 * total].reshape(3, total)


def main(rounds: int) -> int:
    starts, ends = batch()
    head, last = expected(starts, ends)
    total = int(voxline.line_lengths(starts, ends).sum())
    stop = threading.Event()

    def mutate() -> None:
        i = 0
        while not stop.is_set():
            ends[-1, 1] = VALUES[i % len(VALUES)]
            i += 1

    sys.setswitchinterval(1e-4)  # hand the GIL over often: more interleavings per call
    thread = threading.Thread(target=mutate, daemon=True)
    thread.start()
    raised = 0
    try:
        for r in range(rounds):
            cells, out = guarded_out(total)
            kwargs = [{}, {"threads": 2}, {"out": out}][r % 3]
            try:
                voxels, offsets = voxline.lines(starts, ends, **kwargs)
            except (ValueError, OverflowError):
                raised += 1
                continue
            problem = check(voxels, offsets, head, last)
            if "out" in kwargs and (cells[:GUARD] != SENTINEL).any() or (
                    cells[-GUARD:] != SENTINEL).any():
                problem = "a guard cell around out= was written"
            if problem:
                print(f"round {r} ({kwargs and list(kwargs)[0]}): {problem}")
                return 1
    finally:
        stop.set()
        thread.join()
    print(f"ok {rounds} {raised}")
    return 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 300))
