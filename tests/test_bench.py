"""``voxline bench``: its workloads, its exact NumPy peer, its bookkeeping, end to end.

Speed is never asserted here. These tests check that the benchmark measures
what it says: the pyramid has the lines section 6 of the paper describes, the
closed-form peer is the spec, rounds are interleaved, a kernel whose checksum
differs is caught, Ctrl-C keeps what finished, and the JSON record has every
field of its schema.
"""

from __future__ import annotations

import json
import os
import types
from fractions import Fraction
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from voxline import spec
from voxline.bench import closed_form, native, python_table, table2, timing, workloads
from voxline.bench.schema import SCHEMA
from voxline.cli import main


def brute_pyramid(x: int) -> list[tuple[int, int, int]]:
    """Integer points of the pyramid ((0,0,0),(x,0,0),(x,x/2,0),(x,x/2,x/2),(x,0,x/2))."""
    return [(a, b, c) for a in range(x + 1) for b in range(x + 1) for c in range(x + 1)
            if b <= Fraction(a, 2) and c <= Fraction(a, 2)]


@pytest.mark.parametrize("x", [0, 1, 2, 3, 7, 10, 13])
def test_pyramid_counts_are_the_integer_points_of_the_paper_pyramid(x: int) -> None:
    points = brute_pyramid(x)
    assert workloads.pyramid_lines(x) == len(points)
    assert workloads.pyramid_voxels(x) == sum(len(spec.line((0, 0, 0), e)) for e in points)


@pytest.mark.parametrize(("x", "max_lines"), [(9, 1), (9, 7), (12, 40), (12, 10**6)])
def test_pyramid_chunks_hold_every_line_once_in_order(x: int, max_lines: int) -> None:
    chunks = list(workloads.pyramid_chunks(x, max_lines))
    ends = np.concatenate([c.ends for c in chunks])
    assert [tuple(e) for e in ends.tolist()] == brute_pyramid(x)
    for c in chunks:
        assert c.starts.shape == c.ends.shape and not c.starts.any()
        assert c.ends.dtype == np.int64 and c.ends.flags.c_contiguous
        assert len(c.ends) <= max_lines or c.a_first == c.a_last
        assert c.voxels == workloads.total_voxels(c.starts, c.ends)


def test_pyramid_sample_is_seeded_and_inside_the_pyramid() -> None:
    starts, ends = workloads.pyramid_sample(40, 500, seed=7)
    inside = set(brute_pyramid(40))
    assert all(tuple(e) in inside for e in ends.tolist())
    assert not starts.any()
    again = workloads.pyramid_sample(40, 500, seed=7)[1]
    assert np.array_equal(ends, again)
    assert len({tuple(e) for e in ends.tolist()}) > 300  # not one line repeated


def test_random_lines_reach_every_octant_and_respect_the_length() -> None:
    starts, ends = workloads.random_lines(4000, 30, seed=3)
    d = ends - starts
    n = np.abs(d).max(axis=1)
    assert n.min() >= 1 and n.max() == 30
    octants = {tuple(s) for s in np.sign(d).tolist() if 0 not in s}
    assert len(octants) == 8
    driving = {int(k) for k in np.abs(d).argmax(axis=1)}
    assert driving == {0, 1, 2}
    assert np.array_equal(ends, workloads.random_lines(4000, 30, seed=3)[1])


small = st.integers(-300, 300)
points3 = st.tuples(small, small, small)
steps3 = st.tuples(*[st.integers(-40, 40)] * 3)


@given(p=st.lists(small, min_size=1, max_size=4), data=st.data(),
       ties=st.sampled_from(spec.TIES))
def test_closed_form_line_is_the_spec(p: list[int], data: st.DataObject, ties: str) -> None:
    q = [data.draw(st.integers(c - 40, c + 40)) for c in p]
    want = [list(v) for v in spec.line(p, q, ties=ties)]
    assert closed_form.line(tuple(p), tuple(q), ties).tolist() == want


@given(moves=st.lists(st.tuples(points3, steps3), max_size=12),
       ties=st.sampled_from(spec.TIES))
def test_closed_form_batch_is_the_spec_line_by_line(moves: list, ties: str) -> None:
    pairs = [(p, tuple(a + b for a, b in zip(p, d, strict=True))) for p, d in moves]
    starts = np.array([p for p, _ in pairs], dtype=np.int64).reshape(-1, 3)
    ends = np.array([q for _, q in pairs], dtype=np.int64).reshape(-1, 3)
    voxels, offsets = closed_form.lines(starts, ends, ties)
    assert offsets[-1] == len(voxels)
    for j, (p, q) in enumerate(pairs):
        got = voxels[offsets[j]:offsets[j + 1]].tolist()
        assert got == [list(v) for v in spec.line(p, q, ties=ties)]


def test_paper_table2_seconds_give_the_ratios_the_paper_quotes() -> None:
    quoted = {100: (7.8, 1.16), 500: (10.6, 1.26), 1000: (11.1, 1.27)}
    for x, (kaufman_over_new, spans_over_new) in quoted.items():
        ratios = table2.paper_ratios(x)
        assert ratios is not None
        assert round(ratios["kaufman_over_spans2"], 1) == kaufman_over_new
        assert round(ratios["spans_over_spans2"], 2) == spans_over_new
    assert table2.paper_ratios(200) is None


def test_rounds_are_interleaved_and_summarized() -> None:
    calls: list[str] = []
    cands = {k: (lambda k=k: calls.append(k) or len(calls)) for k in "ABC"}
    rounds = timing.interleaved(cands, 3, timing.Progress(enabled=False), "t")
    assert calls == list("ABCABCABC")
    assert rounds.complete_rounds == 3
    assert rounds.unstable == {"A", "B", "C"}  # each returned a different count per round
    s = timing.Summary((3.0, 1.0, 2.0, 10.0))
    assert (s.median, s.low, s.high) == (2.5, 1.0, 10.0)


def test_mismatch_count_catches_a_path_that_is_off_by_one_voxel() -> None:
    starts, ends = workloads.pyramid_sample(20, 30, seed=1)
    expected = [spec.line(p, q) for p, q in zip(starts.tolist(), ends.tolist(), strict=True)]
    exact = python_table.Path("exact", "", line=closed_form.line)

    def shifted(p: tuple[int, ...], q: tuple[int, ...]) -> np.ndarray:
        out = closed_form.line(p, q)
        out[len(out) // 2, 1] += 1
        return out

    wrong = python_table.Path("wrong", "", line=shifted)
    assert python_table.mismatches(exact, starts, ends, expected) == 0
    assert python_table.mismatches(wrong, starts, ends, expected) == 30


def fake_native(bad_kernel: str | None = None, interrupt_after: int | None = None):
    """A stand-in C module computing lines with the closed form (checks the bookkeeping)."""
    state = {"calls": 0}

    def workload(kernel: str, starts, ends, ties: str = "symmetric", checksum=True) -> int:
        state["calls"] += 1
        if interrupt_after is not None and state["calls"] > interrupt_after:
            raise KeyboardInterrupt
        voxels, _ = closed_form.lines(starts, ends, ties)
        if not checksum:
            return len(voxels)
        if kernel == "floor":
            voxels[:, 1:] = 0
        total = int((voxels * np.arange(1, len(voxels) + 1)[:, None]).sum())
        return (total + (kernel == bad_kernel)) & native.MASK64

    def fill(kernel: str, p, q, ties: str, out) -> None:
        voxels, _ = closed_form.lines(np.array([p]), np.array([q]), ties)
        out[...] = voxels.T

    return types.SimpleNamespace(KERNELS=native.KERNELS, workload=workload, fill=fill,
                                 isa=lambda: "baseline", supported_isas=lambda: ("baseline",),
                                 set_isa=lambda name: None,
                                 build_info=lambda: {"compiler": "fake", "cflags": ""})


TINY = ["bench", "--x", "6", "9", "--repeat", "2", "--min-time", "0", "--lines", "300",
        "--len", "12", "--sample", "8", "--quiet"]


def test_a_kernel_with_a_different_checksum_is_reported(monkeypatch, capsys) -> None:
    monkeypatch.setattr(native, "load_native", lambda: fake_native(bad_kernel="spans2"))
    assert main([*TINY, "--no-python"]) == 1
    out = capsys.readouterr().out
    assert "DISAGREE" in out and " agree " not in out


def test_ctrl_c_prints_what_finished_and_writes_it(monkeypatch, capsys, tmp_path) -> None:
    # x = 6: 6 warm-up calls, 6 verification calls, 2 rounds of 6 kernels; x = 9: warm-up,
    # verification, then 2 kernels of round 1 finish before the 39th call is interrupted
    monkeypatch.setattr(native, "load_native", lambda: fake_native(interrupt_after=38))
    out_json = tmp_path / "partial.json"
    assert main([*TINY, "--json", str(out_json)]) == 130
    captured = capsys.readouterr()
    assert "pyramid x=6" in captured.out and "interrupted" in captured.err
    data = json.loads(out_json.read_text())
    jsonschema.validate(data, SCHEMA)
    assert data["interrupted"] == "native"
    assert [t["x"] for t in data["native"]] == [6, 9]
    assert data["native"][0]["rounds_completed"] == 2
    partial = data["native"][1]
    assert partial["rounds_completed"] == 0 and set(partial["kernels"]) == {"kaufman", "spans"}


@pytest.mark.parametrize(("args", "message"), [
    (["--x", "0"], "--x values must be integers in 1..5000"),
    (["--repeat", "0"], "--repeat must be an integer in 1..1000, got 0"),
    (["--ties", "up"], "--ties must be one of symmetric"),
    (["--len", "-3"], "--len must be an integer in 1..100000, got -3"),
    (["--len", "1000000000"], "--len must be an integer in 1..100000"),
    (["--lines", "1000000000"], "--lines must be an integer in 1..10000000"),
    (["--seed", "-5"], "--seed must be an integer in 0..9223372036854775807, got -5"),
    (["--sample", "100000000"], "--sample must be an integer in 1..100000"),
    (["--json", "/proc/x.json"], "--json: directory /proc is not writable"),
    (["--json", "/nonexistent-dir/x.json"], "--json: directory /nonexistent-dir does not exist"),
    (["--plot", "/"], "--plot: / is a directory"),
])
def test_bad_arguments_exit_2_with_one_line(args: list[str], message: str, capsys) -> None:
    assert main(["bench", *args]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_output_paths_are_checked_before_any_timing(monkeypatch, capsys) -> None:
    def no_timing(*args, **kwargs):
        raise AssertionError("the benchmark started before --json was checked")

    from voxline.bench import suite

    monkeypatch.setattr(suite, "run", no_timing)
    assert main([*TINY, "--json", "/nonexistent-dir/x.json"]) == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_a_failed_final_write_keeps_the_old_file_and_names_the_spare(monkeypatch, capsys,
                                                                    tmp_path) -> None:
    """The disk fills after the run: the old record stays whole, the new one goes to a
    temporary file whose name the one-line error gives."""
    import voxline.files

    monkeypatch.setattr(native, "load_native", fake_native)
    target = tmp_path / "bench.json"
    target.write_text('{"old": true}\n')
    real_write = voxline.files.write_atomic_with
    calls = []

    def full_disk(path, write):
        calls.append(path)
        if len(calls) == 1:
            def fail(handle):
                write(handle)
                raise OSError(28, "No space left on device")
            return real_write(path, fail)
        return real_write(path, write)

    monkeypatch.setattr(voxline.files, "write_atomic_with", full_disk)
    assert main([*TINY, "--no-python", "--json", str(target)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "No space left on device" in err
    assert target.read_text() == '{"old": true}\n'
    spare = Path(err.split("saved to ")[1].split(" instead")[0])
    try:
        assert json.loads(spare.read_text())["native"]
    finally:
        spare.unlink()
    assert not list(tmp_path.glob(".bench.json.*"))


def test_the_rust_peer_is_skipped_with_a_note_without_cargo(monkeypatch, capsys) -> None:
    from voxline.bench import rust_peer

    monkeypatch.setattr(native, "load_native", fake_native)
    monkeypatch.setattr(rust_peer.shutil, "which", lambda name: None)
    assert main([*TINY, "--peer", "rust"]) == 0
    out = capsys.readouterr().out
    assert "note: Rust peer skipped: cargo is not on PATH" in out
    assert "not measured (run with --peer rust" in out


def test_the_checksummed_timing_stays_visible(monkeypatch, capsys) -> None:
    monkeypatch.setattr(native, "load_native", fake_native)
    assert main([*TINY, "--no-python", "--checksummed"]) == 0
    assert "checksummed (the old method, checksum in the timed loop): kaufman" in (
        capsys.readouterr().out)


def _native_built() -> bool:
    try:
        native.load_native()
    except native.NativeUnavailable:
        return False
    return True


@pytest.fixture
def require_native() -> None:
    if not _native_built():
        if os.environ.get("VOXLINE_REQUIRE_NATIVE") == "1":
            pytest.fail("VOXLINE_REQUIRE_NATIVE=1 but voxline.fast._native is not built")
        pytest.skip("voxline.fast._native is not built")


def test_bench_runs_end_to_end_on_the_real_kernels(require_native, tmp_path, capsys) -> None:
    out_json, out_png = tmp_path / "out.json", tmp_path / "out.png"
    argv = [*TINY, "--json", str(out_json)]
    pytest.importorskip("matplotlib")
    argv += ["--plot", str(out_png)]
    assert main(argv) == 0
    text = capsys.readouterr().out
    assert "Native table: pyramid x=6: 44 lines" in text and "DISAGREE" not in text
    data = json.loads(out_json.read_text())
    jsonschema.validate(data, SCHEMA)
    assert data["interrupted"] is None
    for table in [*data["native"], data["random"]]:
        assert table["checksums_agree"] is True
        assert table["rounds_completed"] == 2
        assert all(len(k["seconds"]) == 2 for k in table["kernels"].values())
    assert [t["lines"] for t in data["native"]] == [44, 110]
    for table in data["native"]:
        assert set(table["spec_sample_differing"].values()) == {0}
        assert table["timing"].startswith("paper") and table["checksummed"] is None
    from voxline.fast import _native

    assert {f"floor {isa}" for isa in _native.supported_isas()} <= set(data["isa"]["paths"])
    from voxline.bench.suite import CALIBRATION_LENGTHS

    assert set(data["lengths"]) == {str(n) for n in CALIBRATION_LENGTHS}
    assert {"lanes", "auto"} <= set(data["lengths"]["6"]["kernels"])
    assert data["machine"]["native"]["cflags"]
    paths = data["python"]["paths"]
    assert {"spec", "reference", "voxline.line", "voxline.lines"} <= set(paths)
    exact = [k for k in paths if k != "skimage line_nd"]
    assert all(paths[k]["lines_differing_from_spec"] == 0 for k in exact)
    assert out_png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def documented_checksum(lines: list[np.ndarray]) -> int:
    """``workload``'s checksum as ``_native.pyi`` states it, over lines of shape (n+1, D)."""
    total = 0
    for j, voxels in enumerate(lines):
        rows = voxels.T.tolist()
        sums = [sum((v % 2**32) ^ (i * 0x9E3779B1 % 2**32) for i, v in enumerate(row)) % 2**32
                for row in rows]
        total += (2 * j + 1) * sum((2 * k + 1) * s for k, s in enumerate(sums))
    return total % 2**64


def test_timed_kernels_compute_the_spec_lines_by_their_checksum(require_native) -> None:
    mod = native.load_native()
    work = native.pyramid_workload(14, 1 << 24)
    rand_s, rand_e = workloads.random_lines(150, 25, seed=5)
    for starts, ends in [*work.parts, (rand_s, rand_e)]:
        voxels, offsets = closed_form.lines(starts, ends)
        spec_lines = [voxels[offsets[j]:offsets[j + 1]] for j in range(len(starts))]
        # floor: row 0 counts from p[0] toward q[0] for n + 1 voxels, the others stay at p
        floor_lines = [np.column_stack([s[0] + (1 if e[0] >= s[0] else -1) * np.arange(len(ln)),
                                        np.tile(s[1:], (len(ln), 1))])
                       for s, e, ln in zip(starts, ends, spec_lines, strict=True)]
        for kernel in native.LINE_KERNELS:
            assert mod.workload(kernel, starts, ends, "symmetric") == \
                documented_checksum(spec_lines), kernel
        assert mod.workload("floor", starts, ends, "symmetric") == \
            documented_checksum(floor_lines)


def test_targets_are_read_at_x500_or_else_at_the_largest_x(monkeypatch) -> None:
    from voxline.bench import suite, targets

    monkeypatch.setattr(native, "load_native", fake_native)
    settings = suite.Settings(xs=(6, 9), repeat=1, min_seconds=0, random_lines=50,
                              max_len=5, python=False)
    bench = suite.run(settings, timing.Progress(enabled=False), lambda *_: None)
    found = {t["name"]: t for t in targets.targets(bench)}
    rows = bench.native[-1].rows()
    best = min(targets.BEST_OF, key=lambda k: rows[k]["median"])
    assert "lanes" in targets.BEST_OF  # voxline's own kernel competes for "best"
    pyramid = found["kaufman / best line kernel, pyramid"]
    assert pyramid["where"] == f"pyramid x=9, isa=baseline, best {best}"
    assert pyramid["measured"] == rows[best]["speedup_vs_kaufman"]
    floor = found["best line kernel / write floor"]
    assert floor["met"] == (rows[best]["cost_vs_floor"] <= 4)
    assert found["voxline.lines (out=) / kernel"]["met"] is None  # no Python table
    assert found["Rust Bresenham3d / voxline.lines"]["met"] is None


def test_callgrind_totals_are_read_and_a_missing_valgrind_is_named(tmp_path,
                                                                   monkeypatch) -> None:
    from voxline.bench import instructions

    out = tmp_path / "callgrind.out"
    out.write_text("version: 1\ncmd: python\nevents: Ir\nsummary: 123456\n")
    assert instructions._total(out) == 123456
    monkeypatch.setattr(instructions.shutil, "which", lambda _: None)
    with pytest.raises(instructions.CallgrindUnavailable, match="needs valgrind"):
        instructions.count(6, "spans2", "symmetric")
