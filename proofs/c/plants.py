"""The C proofs' mutation test (``make test-plants-c``): planted bugs make WP fail.

Each plant is a textual edit of one kernel source, made in a copy of ``fast/``;
``proofs/c/prove.py --fast-dir COPY --only FUNCTION`` must then leave a goal
unproved (exit status 1); a meaning-preserving edit (``breaks=False``) must leave
every goal proved. The committed sources are never touched.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import NamedTuple

ROOT = Path(__file__).resolve().parents[2]


class Plant(NamedTuple):
    name: str
    file: str  # in fast/
    old: str
    new: str
    function: str  # the function whose goals must catch it
    breaks: bool  # False: a meaning-preserving edit, every goal still proved


PLANTS = (
    Plant("write one past the row", "_kernels.h",
          "    for (int64_t j = 1; j <= n; j++) {\n        v += step;",
          "    for (int64_t j = 1; j <= n + 1; j++) {\n        v += step;", "fill_iota", True),
    Plant("run one short", "_kernels.h",
          "    for (int64_t j = lo; j < hi; j++)\n        row[j] = (int32_t)value;",
          "    for (int64_t j = lo + 1; j < hi; j++)\n        row[j] = (int32_t)value;",
          "fill_run", True),
    Plant("kaufman: first error off by one", "_kernels.h",
          "dda_t m = {row, a, b >= a ? 1 : -1, 2 * e - n, 2 * e, 2 * e - 2 * n, b < a};",
          "dda_t m = {row, a, b >= a ? 1 : -1, 2 * e - n + 1, 2 * e, 2 * e - 2 * n, b < a};",
          "dda_init", True),
    Plant("kaufman step: the tie rule consulted off ties", "_kernels.h",
          "(m->err == 0 && ISA(tie_up_step)(policy, j, n, m->reflected, m->v))",
          "(m->err == 0 || ISA(tie_up_step)(policy, j, n, m->reflected, m->v))",
          "dda_step", True),
    Plant("floor: the iota's int32 clamp dropped", "_kernels.h",
          "    if (s > 0 && a > INT32_MAX - n)\n        a = INT32_MAX - n;\n", "",
          "kernel_floor", True),
    Plant("kaufman tie rule: ceil's branch inverted", "_kernels.h",
          "    case CEIL: return !reflected;\n    default: return v % 2 != 0;",
          "    case CEIL: return reflected;\n    default: return v % 2 != 0;",
          "tie_up_step", True),
    Plant("floor: the clamp's test as a + n > INT32_MAX (same meaning)", "_kernels.h",
          "    if (s > 0 && a > INT32_MAX - n)", "    if (s > 0 && a + n > INT32_MAX)",
          "kernel_floor", False),
    Plant("clip: a tie's first step off by one", "_clip.h",
          "s, 2 * b - n) ? b : b + 1; /* a tie at step b */",
          "s, 2 * b - n) ? b + 1 : b; /* a tie at step b */",
          "clip_first_reaching", True),
)


def planted(plant: Plant, into: Path) -> Path:
    """A copy of fast/*.h with the plant's edit; the directory."""
    for header in (ROOT / "fast").glob("*.h"):
        shutil.copy(header, into / header.name)
    target = into / plant.file
    text = target.read_text()
    if text.count(plant.old) != 1:
        raise SystemExit(f"plant {plant.name!r}: its text is not in fast/{plant.file} once")
    target.write_text(text.replace(plant.old, plant.new))
    return into


def run(plant: Plant) -> bool:
    """Whether WP's verdict on the planted copy is the expected one."""
    with tempfile.TemporaryDirectory() as tmp:
        fast = planted(plant, Path(tmp))
        out = subprocess.run([sys.executable, str(ROOT / "proofs" / "c" / "prove.py"),
                              "--fast-dir", str(fast), "--only", plant.function],
                             capture_output=True, text=True, check=False)
    caught = out.returncode == 1
    verdict = "caught" if caught else "every goal proved"
    print(f"{plant.name} ({plant.function}): {verdict}")
    if out.returncode not in (0, 1):
        print(out.stdout + out.stderr)
        return False
    return caught == plant.breaks


def main(argv: list[str]) -> int:
    chosen = [p for p in PLANTS if not argv or p.name in argv]
    bad = [p.name for p in chosen if not run(p)]
    for name in bad:
        print(f"UNEXPECTED: {name}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
