"""Concurrent callers (issue 10 items 1-2): ``line``/``lines`` from many threads and processes.

- Inputs changed by another thread during ``lines``: the race script
  (tests/race/mutate_inputs.py) runs in a subprocess, so a crash fails this
  test instead of killing the run; it must exit 0 (every call returned the
  lines of one state of the inputs, or raised; no guard cell written) within
  its timeout (a stale huge length once meant minutes of work).
- Many threads calling ``line``/``lines`` on shared inputs at once, with 1 or
  several kernel threads each, get what one caller gets alone.
- Worker processes started with ``multiprocessing``'s spawn method (a fresh
  interpreter each, which imports voxline anew) get the same lines.
"""

from __future__ import annotations

import multiprocessing
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import voxline
from voxline import spec

RACE = Path(__file__).parent / "race" / "mutate_inputs.py"


def shared_batch(count: int = 400, seed: int = 5) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    starts = rng.integers(-2**31, 2**31 - 200, size=(count, 3)).astype(np.int64)
    ends = starts + rng.integers(-150, 151, size=(count, 3))
    return starts, ends


def spec_lines(starts: np.ndarray, ends: np.ndarray) -> list[list[tuple[int, ...]]]:
    return [spec.line(tuple(s), tuple(e)) for s, e in zip(starts.tolist(), ends.tolist(),
                                                          strict=True)]


def split(voxels: np.ndarray, offsets: np.ndarray) -> list[list[tuple[int, ...]]]:
    rows = [tuple(v) for v in voxels.tolist()]
    return [rows[a:b] for a, b in zip(offsets[:-1].tolist(), offsets[1:].tolist(), strict=True)]


def test_lines_survive_a_thread_changing_the_inputs():
    done = subprocess.run([sys.executable, str(RACE), "240"], capture_output=True, text=True,
                          timeout=120, env={**os.environ, "PYTHONFAULTHANDLER": "1"},
                          check=False)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.startswith("ok 240 ")
    calls, raised = map(int, done.stdout.split()[1:])
    assert 0 < raised < calls  # both outcomes happened: the race was really run


@pytest.mark.parametrize("kernel_threads", [1, 3])
def test_many_threads_on_shared_inputs_get_the_spec_lines(kernel_threads):
    starts, ends = shared_batch()
    want = spec_lines(starts, ends)

    def batch_call(_: int) -> list[list[tuple[int, ...]]]:
        return split(*voxline.lines(starts, ends, threads=kernel_threads))

    def line_calls(i: int) -> list[list[tuple[int, ...]]]:
        return [[tuple(v) for v in voxline.line(tuple(s), tuple(e)).tolist()]
                for s, e in zip(starts[i::8].tolist(), ends[i::8].tolist(), strict=True)]

    with ThreadPoolExecutor(max_workers=8) as pool:
        batches = list(pool.map(batch_call, range(8)))
        singles = list(pool.map(line_calls, range(8)))
    assert all(b == want for b in batches)
    for i, got in enumerate(singles):
        assert got == want[i::8]


def _worker_lines(args: tuple[np.ndarray, np.ndarray]) -> list[list[tuple[int, ...]]]:
    return split(*voxline.lines(*args, threads=2))


def test_spawned_processes_get_the_spec_lines():
    starts, ends = shared_batch(count=120)
    parts = [(starts[i::3], ends[i::3]) for i in range(3)]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        got = pool.map(_worker_lines, parts)
    for (s, e), lines in zip(parts, got, strict=True):
        assert lines == spec_lines(s, e)
