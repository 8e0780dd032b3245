"""Debian's solvers on the committed files, beside the pinned ones.

The records in ``artifacts/`` hold the verdicts of the pinned solvers
(``z3-solver==5.4.1.0``, ``cvc5==1.4.2``). A reviewer who re-checks with a
distribution's packages gets older solvers: Debian 12 ships z3 4.8.12 and
cvc5 1.0.3. This module runs those *binaries* on every committed ``.smt2``
(each lemma's file and each ``.cvc5.smt2`` formulation) and writes one
record, ``distro-verdicts.json``, a row per file with the expected verdict,
the pinned verdicts and the distribution's.

Budgets, chosen so that a verdict does not depend on the machine's load:
z3 gets :data:`Z3_RLIMIT` of its resource units (``z3 rlimit=N FILE``: a count of
solver operations, the same on every machine for the same binary and file; a file
that uses them is ``unknown``), cvc5 the pinned budget ``--rlimit-per``
:data:`voxline.proofs.cvc5_check.RLIMIT` (its resource units; cvc5 1.0.3
counts them as 1.4.2 does not necessarily). Each has a CPU-time net far above
what its budget takes (``ulimit -t``; a run it stops is ``timeout (N s CPU)``,
which depends on the machine). The
wall-clock time of each run is recorded too (it depends on the load, which
the record states), so the record is not byte-reproducible as the lemma
records are; the verdicts are.

Run: ``python -m voxline.proofs.distro --z3 PATH --cvc5 PATH`` (with the
binaries' libraries on ``LD_LIBRARY_PATH`` if they were unpacked by hand).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

from .cvc5_check import RLIMIT

HERE = Path(__file__).resolve().parent
ARTIFACTS = HERE / "artifacts"
RECORD = HERE / "distro-verdicts.json"
#: z3's resource budget per file (``rlimit=``): "decides it in seconds" or not. At
#: about 3 million units per CPU second (world-symmetry.smt2: 30 million in 9.8 s
#: under z3 4.8.12 on the project's machine), it is about 15 s of CPU.
Z3_RLIMIT = 50_000_000
#: the CPU-time net of a z3 run, above what the resource budget takes.
Z3_CPU_S = 120
#: the CPU-time net of a cvc5 run, above what the resource budget takes (2 to 25 s).
CVC5_CPU_S = 60
#: the wall-clock net beside the CPU budget (a stopped or starved process); a run it
#: stops is machine-dependent: it is not cached, so a resumed run tries it again.
WALL_S = 3600


def smt2_files() -> list[Path]:
    """Every committed SMT-LIB file, lemma files and cvc5 formulations, by name."""
    return sorted(ARTIFACTS.glob("*.smt2"))


def _answer(out: str) -> str:
    """The first verdict word in a solver's output, or ``error: ...``."""
    for line in out.splitlines():
        word = line.strip()
        if word in ("sat", "unsat", "unknown", "timeout"):
            return word
    return "error: " + (out.strip().splitlines() or ["no output"])[0][:200]


def run_solver(command: list[str], cpu_s: int) -> tuple[str, float]:
    """``(verdict, CPU seconds)`` of one solver run under a budget of ``cpu_s`` CPU seconds.

    The CPU time (user + system, from ``wait4``) is what the run cost whatever the
    machine's load; a run the budget stops is ``timeout (N s CPU)``.
    """
    with tempfile.TemporaryFile("w+") as out:
        limited = ["sh", "-c", f'ulimit -t {cpu_s} && exec "$@"', "sh", *command]
        child = subprocess.Popen(limited, stdout=out, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + WALL_S
        while True:
            pid, status, usage = os.wait4(child.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() > deadline:
                child.kill()
                os.wait4(child.pid, 0)
                return "timeout (wall clock)", float(WALL_S)
            time.sleep(0.05)
        child.returncode = os.waitstatus_to_exitcode(status)
        seconds = round(usage.ru_utime + usage.ru_stime, 2)
        if os.WIFSIGNALED(status):
            return f"timeout ({cpu_s} s CPU)", seconds
        out.seek(0)
        return _answer(out.read()), seconds


def file_sha256(path: Path) -> str:
    """The hex SHA-256 of the file's bytes (the lemma records hash the same text)."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def version(binary: str) -> str:
    """The first line of ``binary --version``."""
    done = subprocess.run([binary, "--version"], capture_output=True, text=True, check=True)
    return done.stdout.strip().splitlines()[0]


def pinned(path: Path) -> dict[str, Any]:
    """The lemma record's expected verdict and the pinned solvers' verdicts on ``path``."""
    formulation = path.name.endswith(".cvc5.smt2")
    lemma = path.name.removesuffix(".cvc5.smt2").removesuffix(".smt2")
    record = json.loads((ARTIFACTS / f"{lemma}.json").read_text())
    cvc5 = record.get("cvc5") or {}
    if formulation:
        z3_pinned = cvc5.get("z3_verdict") or record["verdict"]
        cvc5_pinned = cvc5.get("verdict")
    elif cvc5.get("formulation", "original") == "original":
        z3_pinned, cvc5_pinned = record["verdict"], cvc5.get("verdict")
    else:
        z3_pinned, cvc5_pinned = record["verdict"], cvc5.get("original_verdict")
    return {"file": path.name, "lemma": lemma,
            "formulation": "cvc5" if formulation else "original",
            "expected": record["expected"], "z3_pinned": z3_pinned,
            "cvc5_pinned": cvc5_pinned}


def commands(z3: str, cvc5: str) -> dict[str, tuple[list[str], int]]:
    """Each distribution solver's command line (without the file) and CPU budget."""
    return {"z3_distro": ([z3, f"rlimit={Z3_RLIMIT}"], Z3_CPU_S),
            "cvc5_distro": ([cvc5, f"--rlimit-per={RLIMIT}"], CVC5_CPU_S)}


def wanted(path: Path, solver: str) -> bool:
    """Whether ``solver`` runs on ``path``: z3 on every file; cvc5 1.0.3 on the files
    the pinned cvc5 decided as expected (the others it is not asked about: where 1.4.2
    runs out of the same budget the older one is not expected to decide, and each such
    run costs up to 25 s of CPU)."""
    if solver != "cvc5_distro":
        return True
    entry = pinned(path)
    return entry["cvc5_pinned"] == entry["expected"]


#: the verdict of a run that was not made (``--cached-only``: the run was stopped first)
NOT_REACHED = "not run (the run was stopped before this file)"


def decide_all(paths: list[Path], solvers: dict[str, tuple[list[str], int]],
               cache: Path | None, run: bool = True) -> dict[tuple[str, str], tuple[str, float]]:
    """Every ``(file, solver)`` verdict, one thread per solver (each runs its files in turn).

    ``cache``: a JSON-lines files of verdicts already obtained (read first, appended
    to as each run ends), so an interrupted run resumes where it stopped; an entry
    counts only for the same file text (sha256) and the same command (budget), so a
    re-generated file or a changed budget is run again; ``run=False``: only the
    cache, every other pair is :data:`NOT_REACHED`.
    """
    done: dict[tuple[str, str], tuple[str, float]] = {}
    sums = {path.name: file_sha256(path) for path in paths}
    if cache is not None and cache.exists():
        for line in cache.read_text().splitlines():
            item = json.loads(line)
            how = solvers.get(item["solver"])
            if how is None or item.get("sha256") != sums.get(item["file"]) \
                    or item.get("command") != how[0][1:] \
                    or item["verdict"] == "timeout (wall clock)":
                continue
            done[(item["file"], item["solver"])] = (item["verdict"], item["seconds"])
    lock = threading.Lock()

    def work(solver: str, how: tuple[list[str], int]) -> None:
        command, cpu_s = how
        for path in paths:
            if (path.name, solver) in done:
                continue
            if not wanted(path, solver):
                verdict, seconds = "not run (pinned cvc5 undecided)", 0.0
            elif not run:
                verdict, seconds = NOT_REACHED, 0.0
            else:
                verdict, seconds = run_solver([*command, str(path)], cpu_s)
            with lock:
                done[(path.name, solver)] = (verdict, seconds)
                if cache is not None and run and verdict != "timeout (wall clock)":
                    with cache.open("a") as out:
                        out.write(json.dumps({"file": path.name, "solver": solver,
                                              "sha256": sums[path.name],
                                              "command": command[1:],
                                              "verdict": verdict, "seconds": seconds}) + "\n")

    threads = [threading.Thread(target=work, args=item) for item in solvers.items()]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return done


def summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Counts per solver and formulation: decided as expected, and the rest by verdict."""
    out: dict[str, Any] = {}
    for solver in ("z3_distro", "cvc5_distro", "z3_pinned", "cvc5_pinned"):
        for kind in ("original", "cvc5"):
            mine = [r for r in rows if r["formulation"] == kind]
            counts: dict[str, int] = {}
            for r in mine:
                verdict = r[solver] or "not run"
                key = "as expected" if verdict == r["expected"] else verdict
                counts[key] = counts.get(key, 0) + 1
            out[f"{solver} {kind}"] = dict(sorted(counts.items()))
    return out


def budgets() -> dict[str, str]:
    """How a row names the budget its verdict was obtained under, per solver."""
    return {"z3_distro": f"rlimit={Z3_RLIMIT} (resource units), {Z3_CPU_S} s CPU net",
            "cvc5_distro": f"--rlimit-per={RLIMIT} (resource units), {CVC5_CPU_S} s CPU net"}


def earlier(previous: dict[str, Any] | None) -> dict[tuple[str, str], tuple[str, float, str]]:
    """``(file, solver) -> (verdict, seconds, budget)`` of an earlier record's runs.

    Its rows name their budget (``z3_budget``, ``cvc5_budget``), or the record does
    (session 5's, before the rlimit: z3 under 10 s of CPU); only runs, not
    :data:`NOT_REACHED`, and only rows whose ``sha256`` is the file's now (a row
    without one is from session 5's record, written when every file of it had its
    present text: git shows no change to them since).
    """
    found: dict[tuple[str, str], tuple[str, float, str]] = {}
    if not previous:
        return found
    for row in previous["files"]:
        path = ARTIFACTS / row["file"]
        if not path.is_file() or row.get("sha256", file_sha256(path)) != file_sha256(path):
            continue
        for solver, key in (("z3_distro", "z3"), ("cvc5_distro", "cvc5")):
            if row[solver] != NOT_REACHED:
                budget = row.get(f"{key}_budget") or previous[key]["budget"]
                seconds = row[solver.replace("_distro", "_cpu_seconds")]
                found[(row["file"], solver)] = (row[solver], seconds, budget)
    return found


def build(z3: str, cvc5: str, only: list[str] | None = None,
          cache: Path | None = None, run: bool = True,
          previous: dict[str, Any] | None = None) -> dict[str, Any]:
    """The whole record: versions, budgets, the load before and after, a row per file.

    ``previous``: an earlier record whose runs fill the pairs this one did not reach
    (each row says under which budget its verdicts were obtained).
    """
    load_before = os.getloadavg()
    paths = [p for p in smt2_files() if not only or p.name in only]
    verdicts = decide_all(paths, commands(z3, cvc5), cache, run)
    before = earlier(previous)
    rows = []
    for path in paths:
        entry = pinned(path)
        entry["sha256"] = file_sha256(path)
        for solver in ("z3_distro", "cvc5_distro"):
            verdict, seconds = verdicts[(path.name, solver)]
            budget = budgets()[solver]
            if verdict == NOT_REACHED and (path.name, solver) in before:
                verdict, seconds, budget = before[(path.name, solver)]
            entry[solver] = verdict
            entry[solver.replace("_distro", "_cpu_seconds")] = seconds
            entry[solver.replace("_distro", "_budget")] = budget
        rows.append(entry)
    return {
        "schema": "voxline-distro-verdicts/1",
        "z3": {"version": version(z3), "budget": budgets()["z3_distro"],
               "command": f"z3 rlimit={Z3_RLIMIT} FILE"},
        "cvc5": {"version": version(cvc5),
                 "budget": budgets()["cvc5_distro"],
                 "runs_on": "the files the pinned cvc5 decides as expected",
                 "command": f"cvc5 --rlimit-per={RLIMIT} FILE"},
        "load_average": {"before": [round(x, 1) for x in load_before],
                         "after": [round(x, 1) for x in os.getloadavg()]},
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "summary": summary(rows),
        "files": rows,
    }


def readme_lines(record: dict[str, Any]) -> list[str]:
    """The bullets proofs/README.md quotes: per solver and kind of file, how many are
    decided as expected, how many were not run, and every other verdict by file."""
    lines = []
    versions = {"z3_distro": "z3 " + record["z3"]["version"].split()[2],
                "cvc5_distro": "cvc5 " + record["cvc5"]["version"].split()[-1]}
    for kind, label in (("original", "original"), ("cvc5", "formulation")):
        mine = [r for r in record["files"] if r["formulation"] == kind]
        for solver in ("z3_distro", "cvc5_distro"):
            missing = [r for r in mine if r[solver] == NOT_REACHED]
            asked = mine if solver == "z3_distro" else [
                r for r in mine if not r[solver].startswith("not run")]
            ok = [r for r in asked if r[solver] == r["expected"]]
            other = [r for r in asked if r not in ok and r not in missing]
            what = "files" if solver == "z3_distro" else "files it was asked about"
            line = f"- {versions[solver]} decides {len(ok)} of the {len(asked)} {label} {what}"
            line += " as expected"
            if missing:
                line += (f"; it was not run on {len(missing)}"
                         + (" more" if solver == "cvc5_distro" else "")
                         + " (the run was stopped)")
            if other:
                line += "; not: " + ", ".join(f"`{r['file']}` ({r[solver]})" for r in other)
            lines.append(line + ".")
    for solver in ("z3_distro", "cvc5_distro"):
        run = [r for r in record["files"] if not r[solver].startswith("not run")]
        by_budget: dict[str, int] = {}
        for r in run:
            budget = r[solver.replace("_distro", "_budget")]
            by_budget[budget] = by_budget.get(budget, 0) + 1
        lines.append(f"- {versions[solver]}'s {len(run)} runs, by budget: " + "; ".join(
            f"{count} under {budget}" for budget, count in sorted(by_budget.items())) + ".")
    return lines


def main(argv: list[str] | None = None) -> int:
    """Write :data:`RECORD` from the two binaries named on the command line."""
    parser = argparse.ArgumentParser(prog="python -m voxline.proofs.distro")
    parser.add_argument("--z3", required=True, help="the distribution's z3 binary")
    parser.add_argument("--cvc5", required=True, help="the distribution's cvc5 binary")
    parser.add_argument("--out", type=Path, default=RECORD)
    parser.add_argument("--cache", type=Path, help="JSON-lines verdicts to resume from")
    parser.add_argument("--previous", type=Path,
                        help="an earlier record whose runs fill the files this run did not "
                        "reach (each row names its budget)")
    parser.add_argument("--cached-only", action="store_true",
                        help="run nothing: the record of the cached verdicts")
    parser.add_argument("files", nargs="*", help="only these .smt2 names")
    args = parser.parse_args(argv)
    previous = json.loads(args.previous.read_text()) if args.previous else None
    record = build(args.z3, args.cvc5, args.files or None, args.cache,
                   not args.cached_only, previous)
    args.out.write_text(json.dumps(record, indent=2) + "\n")
    print(json.dumps(record["summary"], indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
