"""Type stub of ``voxline.fast._real`` (lines, walks and supercovers between real
endpoints, ``_real.c``).

Arguments shared by ``lengths`` and ``fill``: ``family`` 0 (line), 1 (walk) or 2
(supercover);
``P`` / ``Q`` C-contiguous int64 buffers of ``m * dim`` items, the endpoints in fixed
point (``x = X / 2**F``; ``dim`` 2 or 3), ``F`` ``m`` int64 shifts; ``policy`` the
index of the tie policy in ``voxline.spec.TIES`` (line) or of the corner policy in
``voxline.spec.CORNERS`` (walk), or for the supercover 0 (``endpoint=True``) or 1
(``endpoint=False``: the voxels whose cube holds ``q`` left out); ``threads`` how many
threads may share the rows (the result does not depend on it). A row outside the
domain (``1 <= F <= 61``, every ``|X| < 2**62``: :data:`voxline.fast.real.DOMAIN`) has
length -1 and is not written.
"""

from typing import Any

def lengths(family: int, P: Any, Q: Any, F: Any, m: int, dim: int, policy: int,
            out: Any, threads: int = 1) -> None:
    """The number of voxels of every row into ``out`` (``m`` int64), -1 outside the domain."""

def fill(family: int, P: Any, Q: Any, F: Any, m: int, dim: int, policy: int, offsets: Any,
         out: Any, threads: int = 1) -> None:
    """Row ``j`` into columns ``offsets[j]..offsets[j + 1]`` of ``out``, a C-contiguous
    ``(dim, offsets[m])`` int64 buffer (rows outside the domain are skipped);
    ``ValueError`` when the offsets do not match the rows' lengths."""

def float_lines(family: int, starts: Any, ends: Any, m: int, dim: int, offsets: Any,
                out: Any) -> None:
    """The float baselines of the benchmark (never a result): ``family`` 0 the float DDA
    line, 1 the float Amanatides-Woo, on float64 ``starts`` / ``ends``; ``offsets``
    ``None``: each row's count into ``out`` (``m`` int64), else its voxels into the
    ``(dim, offsets[m])`` int64 ``out``."""

def build_info() -> dict[str, Any]:
    """``compiler``, ``cflags``, ``max_shift`` and ``coord_limit`` of this build."""
