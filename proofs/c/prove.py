"""``make prove-c``: Frama-C/WP (with the RTE plug-in) on voxline's C kernels.

The annotated sources are the sources: ``fast/_kernels.h`` and
``fast/_kernel_defs.h`` carry the ACSL contracts, and ``proofs/c/kernels.c``
compiles their baseline variant as ``fast/_native.c`` does. One WP run decides
the ACSL lemmas, one the listed functions (runtime-error goals included,
``-warn-signed-downcast`` too). Each function and the lemma set get a record in
``proofs/c/records/NAME.json``: its goals and verdicts, the provers and their
versions, the Frama-C version, the sha256 of the sources, and the wall time, the
one field that changes from run to run. Exit status 1 when a goal is not proved.

``python proofs/c/prove.py --fast-dir DIR`` proves a copy of the kernels from DIR
(the mutation test, ``proofs/c/plants.py``); then no record is written.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HERE = ROOT / "proofs" / "c"
RECORDS = HERE / "records"
SOURCES = ("fast/_kernels.h", "fast/_kernel_defs.h", "fast/_clip.h", "proofs/c/kernels.c")

#: The functions proved (baseline variant), each with what its contract states.
FUNCTIONS = {
    "fill_run": "runtime errors; row[lo..hi) = value, nothing else written",
    "fill_iota": "runtime errors; row[t] = a + s*t for t in 0..n",
    "dda_init": "runtime errors; the state of invariant (I) at step 0",
    "dda_step": "runtime errors; one step of the state, row[j] written",
    "tie_up_step": "runtime errors; Kaufman's tie rule as a logic function",
    "kernel_floor": "runtime errors; writes the (D, n + 1) block only (not a line)",
    "clip_tie_up": "runtime errors; the clip's tie rule as a logic function",
    "clip_first_reaching": "runtime errors; the exact first step whose frame value is >= u",
}
#: The functions of fast/_clip.h: one copy, no instruction-set variants (no _baseline).
PLAIN = ("clip_tie_up", "clip_first_reaching")
#: Annotated but not yet proved (no record): `--only NAME` runs WP on them.
PENDING = {
    "kernel_kaufman": "runtime errors; every coordinate is the spec's (every policy)",
}
LEMMAS = ("frame_up", "frame_down", "frame_is_spec_up", "frame_is_spec_down",
          "tie_moves_is_spec", "clip_beyond")
PROVERS = "z3,cvc5"
#: cvc5 for Why3 1.5 (Debian's), which detects z3 but not cvc5 1.0: cvc5 reads the
#: SMT-LIB of Why3's cvc4 1.6 driver. Added to a Why3 configuration of our own.
CVC5_PROVER = """
[prover]
command = "cvc5 --tlimit-per=%t000 --lang=smt2 %f"
command_steps = "cvc5 --rlimit=%S --lang=smt2 %f"
driver = "cvc4_16"
editor = ""
in_place = false
interactive = false
name = "CVC5"
shortcut = "cvc5"
version = "{version}"
"""
WHY3_CONF = ROOT / "build" / "why3.conf"
TIMEOUT = 60
OPTIONS = ("-wp", "-wp-rte", "-warn-signed-downcast", "-wp-prover", PROVERS,
           "-wp-timeout", str(TIMEOUT), "-wp-par", "2")
#: A WP goal line: "[wp] [Z3 4.8.12] Goal NAME : Valid (...)" when a prover (or Qed)
#: proved it, "[wp] [Failed] Goal NAME" (also Timeout, Unknown, ...) when none did.
GOAL = re.compile(r"^\[wp\] \[(?P<prover>[^\]]+)\] Goal (?P<goal>\S+)(?: : (?P<verdict>\w+))?")


def version(command: list[str]) -> str:
    """The first line a tool prints for its version."""
    out = subprocess.run(command, capture_output=True, text=True, check=False)
    return (out.stdout or out.stderr).strip().splitlines()[0]


def why3_config() -> Path:
    """build/why3.conf: `why3 config detect` (z3) plus cvc5; made once."""
    if not WHY3_CONF.exists():
        WHY3_CONF.parent.mkdir(exist_ok=True)
        env = {**os.environ, "WHY3CONFIG": str(WHY3_CONF)}
        subprocess.run(["why3", "config", "detect"], env=env, check=True,
                       capture_output=True)
        cvc5 = version(["cvc5", "--version"]).split()[-1]
        with WHY3_CONF.open("a") as conf:
            conf.write(CVC5_PROVER.format(version=cvc5))
    return WHY3_CONF


def frama_c(fast_dir: Path, selection: list[str]) -> tuple[list[dict[str, str]], float, str]:
    """Run WP on kernels.c with the kernels of ``fast_dir``; the goals, wall time, log."""
    command = ["frama-c", "-cpp-extra-args=-U__GNUC__ -U__clang__ -I" + str(fast_dir),
               str(HERE / "kernels.c"), *OPTIONS, *selection]
    start = time.monotonic()
    env = {**os.environ, "WHY3CONFIG": str(why3_config())}
    out = subprocess.run(command, capture_output=True, text=True, check=False, cwd=HERE,
                         env=env)
    elapsed = time.monotonic() - start
    return goals_of(out.stdout), elapsed, out.stdout + out.stderr


def goals_of(log: str) -> list[dict[str, str]]:
    """Every goal of a WP log, sorted by name: its verdict and the prover that gave it."""
    goals = []
    for line in log.splitlines():
        match = GOAL.match(line)
        if match:
            prover = match["prover"].split()[0]
            verdict = match["verdict"] or prover  # no verdict: the bracket holds it
            goals.append({"goal": match["goal"], "prover": prover if match["verdict"] else "-",
                          "verdict": verdict})
    return sorted(goals, key=lambda g: g["goal"])


def wp_name(name: str) -> str:
    """The C name WP proves: the baseline variant of a kernel, a clip function as it is."""
    return name if name in PLAIN else f"{name}_baseline"


def owner(goal: str) -> str:
    """The function (or "lemmas") a WP goal name belongs to."""
    if goal.startswith("typed_lemma_"):
        return "lemmas"
    for name in sorted({**FUNCTIONS, **PENDING}, key=len, reverse=True):
        if goal.startswith(f"typed_{wp_name(name)}_"):
            return name
    return "other"


def record(name: str, goals: list[dict[str, str]], elapsed: float, tools: dict[str, str],
           what: str) -> dict[str, object]:
    """The record of one function (or of the lemmas)."""
    digests = {s: hashlib.sha256((ROOT / s).read_bytes()).hexdigest() for s in SOURCES}
    return {
        "name": name,
        "establishes": what,
        "frama_c": tools["frama-c"],
        "provers": {"z3": tools["z3"], "cvc5": tools["cvc5"]},
        "options": list(OPTIONS),
        "sources": digests,
        "goals": len(goals),
        "rte_goals": sum("_rte_" in g["goal"] for g in goals),
        "proved": sum(g["verdict"] == "Valid" for g in goals),
        "verdicts": goals,
        "wall_time_s": round(elapsed, 1),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fast-dir", type=Path, default=ROOT / "fast",
                        help="prove the kernels in this directory (no records written)")
    parser.add_argument("--only", nargs="*", default=None,
                        help="these functions only (no lemmas); their records are rewritten")
    args = parser.parse_args(argv)
    names = [n for n in (args.only if args.only is not None else FUNCTIONS) if n != "lemmas"]
    tools = {"frama-c": version(["frama-c", "-version"]), "z3": version(["z3", "--version"]),
             "cvc5": version(["cvc5", "--version"])}
    runs = []
    if args.only is None or "lemmas" in args.only:
        runs.append(("lemmas", ["-wp-prop", ",".join(LEMMAS)]))
    if names:
        runs.append(("functions", ["-wp-fct", ",".join(wp_name(n) for n in names),
                                   "-wp-prop=-@lemma"]))
    failed = 0
    for label, selection in runs:
        goals, elapsed, log = frama_c(args.fast_dir, selection)
        if not goals:
            print(log, file=sys.stderr)
            print(f"prove-c: no WP goals in the {label} run", file=sys.stderr)
            return 1
        groups: dict[str, list[dict[str, str]]] = {}
        for goal in goals:
            groups.setdefault(owner(goal["goal"]), []).append(goal)
        for name, group in sorted(groups.items()):
            bad = [g for g in group if g["verdict"] != "Valid"]
            failed += len(bad)
            print(f"{name}: {len(group) - len(bad)}/{len(group)} goals proved"
                  f" ({label} run {elapsed:.0f} s)")
            for g in bad:
                print(f"  NOT PROVED {g['goal']}: {g['verdict']} ({g['prover']})")
            if args.fast_dir == ROOT / "fast" and name in (*FUNCTIONS, "lemmas"):
                what = FUNCTIONS.get(name, "the ACSL lemmas of fast/_kernel_defs.h")
                text = json.dumps(record(name, group, elapsed, tools, what), indent=2)
                (RECORDS / f"{name}.json").write_text(text + "\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
