"""Instruction counts of the C kernels under ``valgrind --tool=callgrind``.

Wall-clock time on a shared two-core machine is noisy; the number of
instructions a kernel executes is not. For each kernel, a fresh Python process
builds the pyramid workload and makes one ``workload`` call on it under
callgrind with ``--toggle-collect='*workload*'``: only instructions executed
inside the C module's ``workload`` functions (and what they call: the kernel,
the copy and range checks of the batch) are counted, timed the paper's way (no
checksum: ``checksum=False``), so Python's start-up, the imports
and the workload construction are left out, and two runs give the same count.
Counts are of instructions executed (``Ir``), not cycles: they ignore cache
misses and instruction-level parallelism, so they explain time ratios rather
than predict them. valgrind does not run AVX-512 (its CPU hides it), so the
kernels counted are the best variant it does run (avx2 on this machine); the
record names it.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from voxline.bench.native import KERNELS
from voxline.bench.timing import Progress
from voxline.bench.workloads import pyramid_voxels

#: C functions whose instructions are counted (glob, callgrind's --toggle-collect).
COLLECT = "*workload*"

SCRIPT = """\
import sys
from voxline.bench.workloads import pyramid_chunks
from voxline.fast import _native
x, kernel, ties = int(sys.argv[1]), sys.argv[2], sys.argv[3]
for chunk in pyramid_chunks(x, 1 << 24):
    _native.workload(kernel, chunk.starts, chunk.ends, ties, checksum=False)
print(_native.isa())
"""


class CallgrindUnavailable(RuntimeError):
    """valgrind is not installed, or callgrind failed."""


def _total(out_file: Path) -> int:
    for line in out_file.read_text().splitlines():
        if line.startswith(("summary:", "totals:")):
            return int(line.split()[1])
    raise CallgrindUnavailable(f"no instruction total in {out_file}")


def count(x: int, kernel: str, ties: str) -> tuple[int, str]:
    """Instructions executed inside ``workload`` for one pass of ``kernel`` over x, and the
    instruction set the kernel ran on under valgrind."""
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        raise CallgrindUnavailable("--callgrind needs valgrind on PATH")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        cmd = [valgrind, "--tool=callgrind", f"--toggle-collect={COLLECT}",
               f"--callgrind-out-file={out}",
               sys.executable, "-c", SCRIPT, str(x), kernel, ties]
        env = {**os.environ, "PYTHONHASHSEED": "0"}
        done = subprocess.run(cmd, env=env, capture_output=True, text=True, check=False)
        if done.returncode != 0:
            tail = done.stderr.strip().splitlines()[-3:]
            raise CallgrindUnavailable(f"callgrind failed for {kernel}: {' / '.join(tail)}")
        total = _total(out)
    isa = (done.stdout.strip().splitlines() or ["unknown"])[-1]
    if total == 0:
        raise CallgrindUnavailable(
            f"callgrind counted no instructions in a C function matching {COLLECT!r}: "
            "has voxline.fast._native renamed its workload function?")
    return total, isa


def per_kernel(x: int, ties: str, progress: Progress) -> dict[str, Any]:
    """Instructions of one pass over the pyramid for ``x``, per kernel, and per voxel."""
    voxels = pyramid_voxels(x)
    counts, isas = {}, set()
    for kernel in KERNELS:
        progress.note(f"callgrind x={x}: {kernel}")
        total, isa = count(x, kernel, ties)
        isas.add(isa)
        counts[kernel] = {"instructions": total, "per_voxel": total / voxels}
    base, floor = counts["kaufman"]["instructions"], counts["floor"]["instructions"]
    for row in counts.values():
        row["kaufman_over_this"] = base / row["instructions"]
        row["this_over_floor"] = row["instructions"] / floor
    return {"x": x, "voxels": voxels, "ties": ties, "isa": "/".join(sorted(isas)),
            "tool": f"valgrind --tool=callgrind --toggle-collect={COLLECT} (Ir)",
            "kernels": counts}


def table(result: dict[str, Any]) -> str:
    """The instruction counts as text."""
    lines = [f"Instructions (callgrind Ir, one pass over pyramid x={result['x']}, "
             f"{result['voxels']:,} voxels, isa={result.get('isa', 'unknown')}: valgrind "
             "does not run avx512)",
             f"  {'kernel':<9}{'instructions':>16}{'per voxel':>11}{'kaufman/this':>14}"
             f"{'this/floor':>12}"]
    for kernel, row in result["kernels"].items():
        lines.append(f"  {kernel:<9}{row['instructions']:>16,}{row['per_voxel']:>11.2f}"
                     f"{row['kaufman_over_this']:>14.2f}{row['this_over_floor']:>12.2f}")
    return "\n".join(lines)
