"""The C kernels one by one: each line kernel equals spec, ``floor`` writes the floor, ``workload``.

These tests need the extension: they skip without it, or fail when
``VOXLINE_REQUIRE_NATIVE=1`` (``make test``).
"""

from __future__ import annotations

import array
import os
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from voxline.spec import TIES

from tests.fast_paths import REQUIRE_NATIVE, every_isa, native_module
from voxline import spec

LINE_KERNELS = ("kaufman", "spans", "spans2", "lanes", "auto")


@pytest.fixture(scope="module")
def native():
    return native_module()


def every_kernel_line(native, p, q, ties):
    """``{(isa, kernel): voxels}`` for every line kernel on every variant the CPU supports."""
    return {(isa, k): kernel_line(native, k, p, q, ties) for isa in every_isa(native)
            for k in LINE_KERNELS}


def assert_all_equal(got: dict, want: list) -> None:
    wrong = [key for key, voxels in got.items() if voxels != want]
    assert not wrong, f"differ from spec: {wrong}"
INT32_MIN, INT32_MAX = -(2**31), 2**31 - 1


def kernel_line(mod, kernel, p, q, ties):
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    out = np.full((len(p), n + 1), -7, dtype=np.int32)
    mod.fill(kernel, tuple(p), tuple(q), ties, out)
    return [tuple(v) for v in out.T.tolist()]


@st.composite
def int32_segments(draw, max_len=80):
    """Segments with D = 2 or 3 whose coordinates stay in int32, some at its very edges."""
    dim = draw(st.integers(2, 3))
    edge = st.sampled_from([0, INT32_MIN, INT32_MAX]) | st.integers(INT32_MIN, INT32_MAX)
    p = [draw(edge) for _ in range(dim)]
    q = [draw(st.integers(max(INT32_MIN, a - max_len), min(INT32_MAX, a + max_len)))
         for a in p]
    if draw(st.booleans()):
        q[1] = p[1] + (q[0] - p[0]) * draw(st.sampled_from([1, -1]))  # a second driving axis
        q[1] = max(INT32_MIN, min(INT32_MAX, q[1]))
    return tuple(p), tuple(q)


def test_the_kernels_are_the_contract(native):
    assert native.KERNELS == ("kaufman", "spans", "spans2", "floor", "auto", "lanes")
    assert native.TIES == TIES


@given(int32_segments(), st.sampled_from(TIES))
@example(((0, 0, 0), (27, 11, 4)), "symmetric")
@example(((0, 0, 0), (6, 3, 1)), "symmetric")
@example(((INT32_MAX, INT32_MIN, 0), (INT32_MAX - 6, INT32_MIN + 3, -1)), "even")
@example(((INT32_MIN, INT32_MAX), (INT32_MIN + 10, INT32_MAX - 5)), "floor")
def test_every_line_kernel_equals_spec(native, segment, ties):
    """Every kernel on every instruction-set variant, against one spec line."""
    p, q = segment
    assert_all_equal(every_kernel_line(native, p, q, ties), spec.line(p, q, ties=ties))


@pytest.mark.parametrize("ties", TIES)
def test_every_line_kernel_equals_spec_on_long_lines(native, ties):
    for p, q in [((0, 0, 0), (3001, -1500, 999)), ((5, -5), (-2000, 1000)),
                 ((0, 0, 0), (2048, 1024, 512)), ((1, 2, 3), (1, 2 + 4000, 3 - 2000)),
                 ((0, 0, 0), (12, 5, -9)), ((0, 0, 0), (13, 6, 11)), ((0, 0), (11, 4))]:
        assert_all_equal(every_kernel_line(native, p, q, ties), spec.line(p, q, ties=ties))


def fast_line(mod, p, q, ties="symmetric", max_values=3 * 2**27, kernel="spans2"):
    """``_native.line``, the fast path of ``voxline.fast.native.line``."""
    return mod.line(kernel, p, q, ties, max_values)


@given(int32_segments(), st.sampled_from(TIES), st.booleans(), st.sampled_from(LINE_KERNELS))
def test_the_fast_line_entry_allocates_the_spec_line(native, segment, ties, as_list, kernel):
    p, q = segment
    if as_list:
        p, q = list(p), list(q)
    want = spec.line(p, q, ties=ties)
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    for isa in every_isa(native):
        out = fast_line(native, p, q, ties, kernel=kernel)
        assert out.dtype == np.int32 and out.shape == (len(p), n + 1)
        assert [tuple(v) for v in out.T.tolist()] == want, isa


@pytest.mark.parametrize(
    ("p", "q"),
    [
        (np.array([0, 0, 0]), np.array([9, -4, 1])),
        (np.array([0, 0], dtype=np.int32), (5, -3)),
        (array.array("q", [1, 2]), [7, 9]),
        (np.array([3, 2, 1, 0, -1, -2])[::-2], (8, 8, 8)),  # strided view: (-2, 0, 2)
        (memoryview(np.array([INT32_MAX, INT32_MIN])), (INT32_MAX - 9, INT32_MIN + 4)),
    ],
)
def test_the_fast_line_entry_reads_integer_arrays(native, p, q):
    assert fast_line(native, p, q).T.tolist() == [list(v) for v in spec.line(p, q)]


@pytest.mark.parametrize(
    ("p", "q", "ties"),
    [
        ((0, True), (5, 1), "symmetric"),  # bool is not an exact int
        (np.array([0, 1], dtype=np.uint64), (5, 1), "symmetric"),  # arrays: signed ints only
        (np.array([True, False]), (5, 1), "symmetric"),
        (np.array([0.0, 1.0]), (5, 1), "symmetric"),
        (np.array([[0, 1]]), (5, 1), "symmetric"),
        (np.array([0, 2**40]), (5, 1), "symmetric"),
        (np.array([0, 1], dtype=np.int16), (5, 1), "symmetric"),
        (np.ma.array([0, 1], mask=[False, True]), (5, 1), "symmetric"),  # a subclass
        (b"ab", (5, 1), "symmetric"),
        ((0, np.int64(1)), (5, 1), "symmetric"),  # NumPy scalars: validated the slow way
        ((0, 1.0), (5, 1), "symmetric"),
        ((0,), (5,), "symmetric"),  # D = 1 and D = 4: the pure path
        ((0, 0, 0, 0), (5, 1, 2, 3), "symmetric"),
        ((0, 0), (5, 1, 2), "symmetric"),  # mismatched dimensions
        ((0, 2**31), (5, 1), "symmetric"),  # outside int32
        ((0, 0), (-(2**31) - 1, 1), "symmetric"),
        ((0, 0), (5, 1), "round"),  # unknown policy
        ((0, 0), (5, 1), None),
        ((0, 0), (6, 1), "symmetric"),  # 7 voxels x 2, more than max_values = 12
    ],
)
def test_the_fast_line_entry_declines_what_it_does_not_take(native, p, q, ties):
    assert fast_line(native, p, q, ties, max_values=12) is None


def test_the_fast_line_entry_takes_the_longest_allowed_line(native):
    assert fast_line(native, (0, 0), (5, 1), max_values=12).tolist() == [[0, 1, 2, 3, 4, 5],
                                                                        [0, 0, 0, 1, 1, 1]]


def test_the_floor_kernel_writes_an_iota_and_constants(native):
    for n in (9, 40):
        out = np.zeros((3, n + 1), dtype=np.int32)
        for _ in every_isa(native):
            native.fill("floor", (5, 6, 7), (5 - n, 0, 7), "symmetric", out)
            assert out.tolist() == [list(range(5, 4 - n, -1)), [6] * (n + 1), [7] * (n + 1)]



@pytest.mark.parametrize(("p", "q"), [((INT32_MAX, 0), (INT32_MAX, 5)),
                                      ((INT32_MAX - 2, 0, 0), (INT32_MAX, -7, 3)),
                                      ((INT32_MIN + 2, 9), (INT32_MIN + 1, 0))])
def test_the_floor_kernel_keeps_its_iota_inside_int32(native, p, q):
    # Axis 0 is not the driving axis: p[0] +- n leaves int32 (the int32 iota overflowed,
    # undefined behaviour: `make test-sanitize` stopped on it). The iota now ends at the
    # int32 bound, step toward q[0]; the other rows are p[k].
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    step = 1 if q[0] >= p[0] else -1
    last = max(INT32_MIN, min(INT32_MAX, p[0] + step * n))
    out = np.zeros((len(p), n + 1), dtype=np.int32)
    for isa in every_isa(native):
        native.fill("floor", p, q, "symmetric", out)
        assert out[0].tolist() == [last - step * (n - t) for t in range(n + 1)], isa
        assert all(out[k].tolist() == [p[k]] * (n + 1) for k in range(1, len(p))), isa

def reference_checksum(voxels: np.ndarray, offsets: np.ndarray) -> int:
    """The checksum formula of ``_native.pyi``, in NumPy over ``lines`` output."""
    total = 0
    for j in range(len(offsets) - 1):
        block = voxels[offsets[j]:offsets[j + 1]].astype(np.int64) % 2**32  # (n + 1, D)
        mask = (np.arange(len(block), dtype=np.uint64) * 0x9E3779B1) % 2**32
        sums = (block.astype(np.uint64) ^ mask[:, None]).sum(axis=0, dtype=np.uint64) % 2**32
        h = sum((2 * k + 1) * int(s) for k, s in enumerate(sums))
        total = (total + (2 * j + 1) * h) % 2**64
    return total


@pytest.mark.parametrize("dim", [2, 3])
def test_workload_checksums_agree_with_the_formula_and_across_kernels(native, dim):
    rng = np.random.default_rng(3)
    starts = rng.integers(-(2**31) + 200, 2**31 - 200, size=(300, dim)).astype(np.int64)
    ends = starts + rng.integers(-150, 150, size=(300, dim))
    ends[::7] = starts[::7]  # some empty lines
    from voxline.fast import native as fast_native

    for ties in TIES:
        want = reference_checksum(*fast_native.lines(starts, ends, ties=ties))
        for isa in every_isa(native):
            for kernel in LINE_KERNELS:
                assert native.workload(kernel, starts, ends, ties) == want, (isa, kernel, ties)
    floor = native.workload("floor", starts, ends)
    assert floor != native.workload("spans", starts, ends)


def test_workload_of_an_empty_batch_is_zero(native):
    empty = np.empty((0, 3), dtype=np.int64)
    assert native.workload("kaufman", empty, empty) == 0


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("fast", np.zeros((2, 3), np.int64), np.ones((2, 3), np.int64)), "kernel must be one of"),
        (("spans", np.zeros((2, 3), np.int64), np.ones((2, 3), np.int64), "round"),
         "ties must be one of"),
        (("spans", np.zeros((2, 3), np.int64), np.ones((3, 3), np.int64)), "same shape"),
        (("spans", np.zeros((2, 4), np.int64), np.ones((2, 4), np.int64)), "D = 2 or 3"),
        (("spans", np.zeros(6, np.int64), np.ones(6, np.int64)), "same shape"),
        (("spans", np.zeros((2, 3), np.int32), np.ones((2, 3), np.int32)), "int64"),
        (("spans", np.zeros((2, 3)), np.ones((2, 3))), "int64"),
        (("spans", np.zeros((2, 3), np.int64), np.full((2, 3), 2**31, np.int64)), "int32"),
        (("spans", np.zeros((4, 6), np.int64)[:, ::2], np.ones((4, 3), np.int64)),
         "C-contiguous"),
    ],
)
def test_workload_rejects_bad_input(native, args, message):
    with pytest.raises(ValueError, match=message):
        native.workload(*args)


def test_fill_rejects_a_buffer_of_the_wrong_size_or_type(native):
    with pytest.raises(ValueError, match="D \\* \\(n \\+ 1\\)"):
        native.fill("spans", (0, 0), (3, 1), "symmetric", np.zeros((2, 3), np.int32))
    with pytest.raises(ValueError, match="int32"):
        native.fill("spans", (0, 0), (3, 1), "symmetric", np.zeros((2, 4), np.int64))
    with pytest.raises(ValueError, match="int32"):
        native.fill("spans", (0, 2**31), (3, 1), "symmetric", np.zeros((2, 4), np.int32))


def test_fill_many_checks_the_offsets(native):
    starts, ends = np.zeros((2, 2), np.int64), np.array([[3, 1], [2, 2]], np.int64)
    out = np.zeros((2, 7), np.int32)
    with pytest.raises(ValueError, match="offsets"):
        native.fill_many("spans", starts, ends, np.array([0, 4, 8], np.int64), "symmetric", out)
    native.fill_many("spans", starts, ends, np.array([0, 4, 7], np.int64), "symmetric", out)
    assert out.T.tolist() == [[0, 0], [1, 0], [2, 1], [3, 1], [0, 0], [1, 1], [2, 2]]


def random_batch(seed: int, count: int, dim: int, max_len: int) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(seed)
    starts = rng.integers(-50, 50, size=(count, dim)).astype(np.int64)
    ends = starts + rng.integers(-max_len, max_len + 1, size=(count, dim))
    lengths = np.abs(ends - starts).max(axis=1) + 1
    offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64)
    return starts, ends, offsets


@pytest.mark.parametrize("dim", [2, 3])
def test_fill_many_gives_the_same_block_for_any_split(native, dim):
    """Shares of one voxel upward (min_share=1), 1-7 threads, int32 and int64 out: one result,
    the spec's lines."""
    starts, ends, offsets = random_batch(dim, 300, dim, 60)
    total = int(offsets[-1])
    want = np.empty((dim, total), np.int32)
    native.fill_many("spans2", starts, ends, offsets, "symmetric", want, 1)
    for j in range(0, 300, 37):
        got = [tuple(v) for v in want[:, offsets[j]:offsets[j + 1]].T.tolist()]
        assert got == spec.line(tuple(starts[j].tolist()), tuple(ends[j].tolist()))
    for isa in every_isa(native):
        for kernel in LINE_KERNELS:
            for threads in (1, 2, 3, 7):
                for dtype in (np.int32, np.int64):
                    out = np.full((dim, total), -9, dtype)
                    native.fill_many(kernel, starts, ends, offsets, "symmetric", out, threads, 1)
                    assert np.array_equal(out, want), (isa, kernel, threads, dtype)


def test_fill_many_rejects_a_bad_split_or_out(native):
    starts, ends, offsets = random_batch(1, 4, 2, 5)
    out = np.zeros((2, int(offsets[-1])), np.int32)
    with pytest.raises(ValueError, match="threads must be >= 1"):
        native.fill_many("spans", starts, ends, offsets, "symmetric", out, 0)
    with pytest.raises(ValueError, match="min_share must be >= 1"):
        native.fill_many("spans", starts, ends, offsets, "symmetric", out, 2, 0)
    with pytest.raises(ValueError, match="out must hold int32 or int64"):
        native.fill_many("spans", starts, ends, offsets, "symmetric", out.astype(np.int16))
    with pytest.raises(ValueError, match="out must hold D \\* total"):
        native.fill_many("spans", starts, ends, offsets, "symmetric", out[:, 1:].copy())


def test_workload_without_checksum_counts_the_voxels(native):
    starts, ends, offsets = random_batch(4, 50, 3, 30)
    for kernel in native.KERNELS:
        assert native.workload(kernel, starts, ends, checksum=False) == int(offsets[-1])


def test_build_info_records_the_compiler_and_flags(native):
    info = native.build_info()
    assert set(info) == {"compiler", "version", "cflags", "isa"}
    assert info["isa"] == native.isa() and native.isa() in native.supported_isas()
    assert set(native.supported_isas()) <= set(native.ISAS) and native.ISAS[0] == "baseline"
    assert "-O3" in info["cflags"].split() and "-std=c99" in info["cflags"].split()


def test_set_isa_takes_the_compiled_variants_only(native):
    with pytest.raises(ValueError, match="instruction set must be one of \\('baseline'"):
        native.set_isa("sse9")
    assert native.isa() in native.supported_isas()  # unchanged by the refusal


def test_voxline_isa_forces_a_variant_and_build_info_names_it():
    env = {k: v for k, v in os.environ.items() if not k.startswith("VOXLINE_")}
    code = "import voxline.fast as f; print(f.build_info()['isa'])"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={**env, "VOXLINE_ISA": "baseline"}, check=False, timeout=60)
    assert done.stdout.strip() == "baseline", done.stderr
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={**env, "VOXLINE_ISA": "mmx"}, check=False, timeout=60)
    assert done.returncode != 0 and "VOXLINE_ISA" in done.stderr
    assert "instruction set must be one of" in done.stderr


def test_the_public_api_uses_the_kernel_when_required():
    import voxline
    from voxline import fast

    assert voxline.line is fast.line and voxline.lines is fast.lines
    assert voxline.indices is fast.indices
    if REQUIRE_NATIVE:
        assert fast.NATIVE is True
        assert fast.line.__module__ == "voxline.fast.native"
    elif os.environ.get("VOXLINE_PUREPYTHON") == "1":
        assert fast.NATIVE is False


def test_the_kernel_under_test_is_the_expected_build(native):
    """``make test-sanitize`` names its build: the sanitized module must be the one loaded."""
    expected = os.environ.get("VOXLINE_EXPECT_NATIVE_FROM")
    if not expected:
        pytest.skip("VOXLINE_EXPECT_NATIVE_FROM is not set (only make test-sanitize sets it)")
    assert os.path.realpath(native.__file__).startswith(os.path.realpath(expected) + os.sep)
