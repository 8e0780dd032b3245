"""The issue's performance targets (issue 11), evaluated on a run's medians (reported, never
asserted).

Native targets are read at x = 500 when that table was measured, otherwise at
the largest x measured (the entry says which). "Best line kernel" is the
fastest of the line kernels in that table (spans, spans2, lanes, auto: the paper's and
voxline's own); the entry names it. A target whose
measurement is missing (no C kernel, no scikit-image, no cargo) is reported
with ``met = None``.
"""

from __future__ import annotations

from typing import Any

from voxline.bench.suite import RUST_ALL, RUST_REUSED, BenchRun

BEST_OF = ("spans", "spans2", "lanes", "auto")


def _target(name: str, wanted: str, value: float | None, met: bool | None,
            where: str) -> dict[str, Any]:
    return {"name": name, "target": wanted, "measured": value, "met": met, "where": where}


def _missing(name: str, wanted: str, why: str) -> dict[str, Any]:
    return _target(name, wanted, None, None, f"not measured ({why})")


def _best(rows: dict[str, dict[str, float]]) -> str:
    return min((k for k in BEST_OF if k in rows), key=lambda k: rows[k]["median"])


def _native_targets(bench: BenchRun) -> list[dict[str, Any]]:
    names = (("kaufman / best line kernel, pyramid", ">= 4 (stretch 6)"),
             ("kaufman / best line kernel, random", ">= 1.5"),
             ("best line kernel / write floor", "<= 4"),
             ("spans / spans2", "> 1, or explained"))
    done = [r for r in bench.native if {"kaufman", "spans", "spans2", "floor"} <= set(r.rows())]
    if not done:
        return [_missing(n, w, "no native table") for n, w in names]
    at = next((r for r in done if r.work.x == 500), done[-1])
    rows, where = at.rows(), f"{at.work.name}, isa={at.isa}"
    best = _best(rows)
    k_over = rows["kaufman"]["median"] / rows[best]["median"]
    vs_floor = rows[best]["median"] / rows["floor"]["median"]
    s_over = rows["spans"]["median"] / rows["spans2"]["median"]
    out = [_target(names[0][0], names[0][1], k_over, k_over >= 4, f"{where}, best {best}")]
    rnd = bench.random.rows() if bench.random is not None else {}
    if {"kaufman", *BEST_OF} <= set(rnd):
        rbest = _best(rnd)
        ratio = rnd["kaufman"]["median"] / rnd[rbest]["median"]
        out.append(_target(names[1][0], names[1][1], ratio, ratio >= 1.5,
                           f"{bench.random.work.name}, best {rbest}"))
    else:
        out.append(_missing(*names[1], "no random table"))
    out.append(_target(names[2][0], names[2][1], vs_floor, vs_floor <= 4, f"{where}, {best}"))
    out.append(_target(names[3][0], names[3][1], s_over, s_over > 1, where))
    return out


def _batch_targets(bench: BenchRun) -> list[dict[str, Any]]:
    names = (("voxline.lines (out=) / kernel", "<= 1.3"),
             ("voxline.lines threads=1 / threads=all", ">= 1.6 on 2 cores"))
    s = bench.batch.rounds.summaries() if bench.batch is not None else {}
    one, every = s.get("voxline.lines out= threads=1"), s.get("voxline.lines out= threads=all")
    kernel = s.get("kernel auto")
    if not (one and every and kernel) or bench.batch is None:
        return [_missing(n, w, "no batch table") for n, w in names]
    where = f"pyramid x={bench.batch.x}"
    cores = bench.machine.get("usable_cores")
    found = [_target(*names[0], one.median / kernel.median, one.median / kernel.median <= 1.3,
                     f"{where}, kernel in a reused buffer of one line")]
    into = s.get("auto into out= threads=1")
    if into:  # like for like: the kernel writing the same out= array
        found.append(_target("voxline.lines (out=) / kernel into out=", "<= 1.3",
                             one.median / into.median, one.median / into.median <= 1.3,
                             f"{where}, both into one out=, threads=1"))
    return [*found, _target(*names[1], one.median / every.median,
                            one.median / every.median >= 1.6, f"{where}, {cores} cores")]


def _peer_targets(bench: BenchRun) -> list[dict[str, Any]]:
    name, wanted = "Rust Bresenham3d / voxline.lines", ">= 3 (x = 120)"
    if bench.peer is None:
        return [_missing(name, wanted, "run with --peer rust (needs cargo)")]
    s = bench.peer.rounds.summaries()
    rust, ours = s.get(RUST_REUSED), s.get("voxline.lines out= threads=1")
    if not (rust and ours):
        return [_missing(name, wanted, "the peer did not finish")]
    ratio = rust.median / ours.median
    x = bench.peer.x
    found = [_target(name, wanted, ratio, ratio >= 3,
                     f"pyramid x={x}: Rust's Vec reused per line (cache) vs voxline.lines out= "
                     "threads=1 (all to memory): not like for like")]
    pairs = ((RUST_ALL, "voxline.lines out= threads=1",
              "both write every voxel to memory, one thread"),
             (RUST_ALL, "voxline.lines out= threads=all",
              "both write every voxel to memory; voxline on every core, Rust on one"),
             (RUST_REUSED, "kernel auto", "both in a reused buffer of one line, one thread"))
    for theirs, mine, how in pairs:
        if s.get(theirs) and s.get(mine):
            r = s[theirs].median / s[mine].median
            found.append(_target(f"Rust Bresenham3d / {mine}", wanted, r, r >= 3,
                                 f"pyramid x={x}, {how}"))
    return found


def _single_target(bench: BenchRun) -> dict[str, Any]:
    name, wanted = "skimage line_nd / voxline.line per call", ">= 50"
    py = bench.python
    single = py.single.summaries() if py is not None else {}
    if py is None or not {"voxline.line", "skimage line_nd"} <= set(single):
        why = ("--no-python" if not bench.settings.python else
               "the Python table did not finish" if py is None or bench.interrupted
               else "no C kernel or no scikit-image")
        return _missing(name, wanted, why)
    per = {k: single[k].median / py.single_calls[k] for k in single}
    ratio = per["skimage line_nd"] / per["voxline.line"]
    return _target(name, wanted, ratio, ratio >= 50, "one 100-voxel 3D line")


def targets(bench: BenchRun) -> list[dict[str, Any]]:
    """Every target with its measured ratio and whether it is met."""
    return [*_native_targets(bench), *_batch_targets(bench), *_peer_targets(bench),
            _single_target(bench)]
