"""The paper's Table 2, as printed, and how its columns map to our kernels.

Boyer and Bourdin, section 6: user time in seconds (the ``profile`` program's
total time, on a Silicon Graphics Elan workstation) to compute every line of
the pyramid workload for x = 100, 500 and 1000, with three algorithms:
Kaufman's DDA, the span algorithm ("by Spans") and the span algorithm with
Rokne's double step ("New"). Our kernels ``kaufman``, ``spans`` and ``spans2``
are those three; ``floor`` (writing the voxels with no line logic) has no
counterpart in the paper.

The section 7 text quotes the ratios Kaufman / New (at least 7, 11 at x = 1000)
and the double step's gain (20 %); :func:`paper_ratios` recomputes them from
the printed seconds: 7.8, 10.6, 11.1 and 1.16, 1.26, 1.27.
"""

from __future__ import annotations

#: x -> seconds per algorithm, exactly as printed (decimal commas read as points).
SECONDS: dict[int, dict[str, float]] = {
    100: {"kaufman": 2.50, "spans": 0.37, "spans2": 0.32},
    500: {"kaufman": 1621.93, "spans": 192.50, "spans2": 152.58},
    1000: {"kaufman": 26123.60, "spans": 3001.48, "spans2": 2359.23},
}

#: The paper's names for our kernels.
PAPER_NAMES: dict[str, str] = {"kaufman": "Kaufman's", "spans": "by Spans", "spans2": "New"}


def paper_ratios(x: int) -> dict[str, float] | None:
    """``kaufman/spans2`` and ``spans/spans2`` from the printed seconds, or None for other x."""
    row = SECONDS.get(x)
    if row is None:
        return None
    return {
        "kaufman_over_spans2": row["kaufman"] / row["spans2"],
        "spans_over_spans2": row["spans"] / row["spans2"],
    }
