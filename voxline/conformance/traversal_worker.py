"""The checker's worker for traversal targets: :mod:`.worker` with room for longer answers.

:mod:`.worker` reads at most ``n + 1`` voxels (plus slack) of a ``python:``
answer and gives a ``lib:`` function room for ``n + 1``, ``n = max |d_k|``: a
line's length. A walk has ``1 + sum |d_k|`` voxels and a supercover up to
``1 + (2**D - 1) * n`` (:func:`voxline.conformance.family.room`). This entry
point runs the same worker with that room; ``voxline check --family`` starts
it instead of :mod:`.worker` (same arguments, same protocol).
"""

from __future__ import annotations

import sys

from voxline.conformance import worker

Point = tuple[int, ...]


def traversal_steps(p: Point, q: Point) -> int:
    """The room of a traversal answer, less one (the worker adds the first voxel)."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    return (2 ** len(p) - 1) * n


def main(argv: list[str]) -> int:
    """Run :func:`voxline.conformance.worker.main` with the traversal room."""
    worker._steps = traversal_steps  # noqa: SLF001 - the worker's one length rule
    return worker.main(argv)


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
