"""Bad input to ``voxline.fast``: the spec's errors exactly, plus int64, length and batch errors.

Through ``line``, ``indices`` and ``lines`` on both paths, through the command
line (``voxline line --impl fast``), and the environment switches.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.fast_paths import fast  # noqa: F401 - the fixture
from voxline import spec
from voxline.cli import main

# floats and Fractions are real endpoints for voxline.fast (issue 20, tests/test_real_fast.py)
SPEC_REJECTS = [
    ((True, 0), (1, 0), {}),
    ((0, 0), (1, np.bool_(True)), {}),
    ((0, "1"), (1, 0), {}),
    ((0, None), (1, 0), {}),
    ((0, 0), (1, 0, 0), {}),
    ((), (), {}),
    (5, (1, 2), {}),
    ("ab", "cd", {}),
    (np.zeros((2, 2), dtype=int), (1, 2), {}),
    ((0, 0), (3, 1), {"ties": "round"}),
    ((0, 0), (3, 1), {"ties": None}),
    ((0, 0), (3, 1), {"ties": "Symmetric"}),
]


@pytest.mark.parametrize(("p", "q", "kwargs"), SPEC_REJECTS)
def test_line_and_indices_reject_what_spec_rejects_with_its_message(fast, p, q, kwargs):  # noqa: F811
    with pytest.raises((TypeError, ValueError)) as want:
        spec.line(p, q, **kwargs)
    for func in (fast.line, fast.indices):
        with pytest.raises(want.type) as got:
            func(p, q, **kwargs)
        assert str(got.value) == str(want.value)


def test_line_keeps_the_face_and_the_calls_of_its_python_function():
    """``voxline.line`` takes ``line(p, q)`` and ``line(p, q, ties=...)`` in C
    (``_native.entry``); its name, doc, signature and pickling, and every other call
    form, are those of the Python function, as on the pure path."""
    import inspect
    import pickle

    import voxline.fast
    from voxline.fast import native, pure

    import voxline

    if not voxline.fast.NATIVE:
        pytest.skip("the C kernel is not in use")
    line = voxline.line
    assert line is native.line and line.__name__ == "line" and line.__module__ == native.__name__
    assert line.__doc__ == line.__wrapped__.__doc__ and "nearest-voxel line" in line.__doc__
    assert inspect.signature(line) == inspect.signature(pure.line)
    assert pickle.loads(pickle.dumps(line)) is line
    assert line(p=(0, 0), q=(3, 1)).tolist() == [list(v) for v in spec.line((0, 0), (3, 1))]
    assert line((0, 0), (4, 1), ties="start").tolist() == [
        list(v) for v in spec.line((0, 0), (4, 1), ties="start")]
    calls = [((0, 0), (3, 1), "start"), {"shape": "symmetric"}, {"box": "even"},
             {"ties": "even", "endpoint": "symmetric"}, {"bogus": 1}]
    for call in calls:  # another keyword whose value names a policy is not read as ties
        args, kwargs = (call, {}) if isinstance(call, tuple) else (((0, 0), (3, 1)), call)
        with pytest.raises(TypeError) as want:
            pure.line(*args, **kwargs)
        with pytest.raises(TypeError) as got:
            line(*args, **kwargs)
        assert str(got.value) == str(want.value)


@pytest.mark.parametrize(("kind", "out", "threads", "error", "message"), [
    ("array", np.zeros((2, 5), np.int32), 1, ValueError, r"\(D, total\) = \(2, 4\)"),
    ("array", np.zeros((4, 2), np.int32), 1, ValueError, r"\(D, total\) = \(2, 4\)"),  # C order
    ("array", np.zeros((2, 4), np.int16), 1, TypeError, "must have dtype int32 or int64"),
    ("array", np.ma.zeros((2, 4), np.int32), 1, TypeError, "exactly"),
    ("array", None, 0, ValueError, r"in 1\.\.256, got 0"),
    ("array", None, True, TypeError, "got bool True"),
    ("readonly", np.zeros((2, 4), np.int32), 1, ValueError, "out must be writable"),
])
def test_arrays_the_c_path_declines_get_the_python_errors(fast, kind, out, threads, error,  # noqa: F811
                                                          message):
    """An int64 batch the C entry would take, with an ``out=``/``threads=`` it declines:
    the Python checks raise, with their messages."""
    if kind == "readonly":
        out.flags.writeable = False
    starts, ends = np.array([[0, 0]], np.int64), np.array([[3, 1]], np.int64)
    with pytest.raises(error, match=message):
        fast.lines(starts, ends, out=out, threads=threads)


@pytest.mark.parametrize(
    ("p", "q", "name"),
    [((0, 0), (2**63, 0), "q[0]"), ((-(2**63) - 1, 0), (0, 0), "p[0]"),
     ((0, 0, 0), (1, 2, 10**30), "q[2]")],
)
def test_coordinates_beyond_int64_raise_overflow_naming_the_exact_paths(fast, p, q, name):  # noqa: F811
    with pytest.raises(OverflowError, match=r"voxline\.spec\.line or voxline\.reference") as exc:
        fast.line(p, q)
    assert str(exc.value).startswith(name)
    with pytest.raises(OverflowError, match="int64"):
        fast.lines(np.array([p], dtype=object), np.array([q], dtype=object))


def test_a_line_longer_than_the_limit_is_refused_naming_its_length(fast):  # noqa: F811
    with pytest.raises(ValueError, match="has 1099511627777 voxels of 3 coordinates"):
        fast.line((0, 0, 0), (2**40, 3, 1))
    with pytest.raises(ValueError, match="has 18446744073709551616 voxels"):
        fast.line((-(2**63), 0), (2**63 - 1, 0))
    with pytest.raises(ValueError, match="batch of 3 lines has"):
        starts = np.zeros((3, 2), np.int64)
        fast.lines(starts, np.array([[2**27, 0], [2**27, 0], [1, 1]]))


def test_the_output_bound_is_on_voxels_times_d(fast):  # noqa: F811
    """2**27 - 1 voxels of 10 coordinates once meant a 5 GiB allocation (MemoryError)."""
    with pytest.raises(ValueError, match=r"of 10 coordinates = 1342177270 values, more than "
                                         r"voxline\.fast\.MAX_VALUES = 402653184 \(the output "
                                         r"bound is voxels x D\)"):
        fast.line((0,) * 10, (2**27 - 2,) + (0,) * 9)
    with pytest.raises(ValueError, match="of 4 coordinates"):
        fast.lines(np.zeros((1, 4), np.int64), np.array([[2**27, 0, 0, 0]]))
    assert len(fast.line((0, 0), (2**16, 1))) == 2**16 + 1  # well inside: computed


BAD_OUT = [
    (np.zeros((3, 5), np.int32), ValueError, r"shape \(D, total\) = \(2, 5\)"),
    (np.zeros((2, 5), np.int16), TypeError, "dtype int32 or int64, got int16"),
    (np.zeros((2, 10), np.int32)[:, ::2], ValueError, "C-contiguous"),
    ([[0] * 5] * 2, TypeError, "numpy.ndarray"),
]


@pytest.mark.parametrize(("out", "error", "message"), BAD_OUT)
def test_lines_reject_a_bad_out_naming_it(fast, out, error, message):  # noqa: F811
    with pytest.raises(error, match=message):
        fast.lines([[0, 0], [1, 1]], [[3, 1], [1, 1]], out=out)


def test_out_must_be_int64_when_a_coordinate_is_outside_int32(fast):  # noqa: F811
    with pytest.raises(TypeError, match="must have dtype int64: a coordinate lies outside"):
        fast.lines([[2**31, 0]], [[2**31 + 2, 1]], out=np.zeros((2, 3), np.int32))
    with pytest.raises(TypeError, match="must have dtype int64"):
        fast.line((2**31, 0), (2**31 + 2, 1), out=np.zeros((3, 2), np.int32))
    with pytest.raises(ValueError, match=r"out must have shape \(3, 2\)"):
        fast.line((0, 0), (2, 1), out=np.zeros((2, 3), np.int32))
    frozen = np.zeros((2, 3), np.int64)
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match="out must be writable"):
        fast.indices((0, 0), (2, 1), out=frozen)


@pytest.mark.parametrize(("threads", "error", "message"), [
    (0, ValueError, r"threads must be None or an integer in 1\.\.256, got 0"),
    (10**6, ValueError, "in 1..256"),
    (True, TypeError, "got bool True"),
    (2.0, TypeError, "got float 2.0"),
])
def test_lines_reject_bad_threads(fast, threads, error, message):  # noqa: F811
    with pytest.raises(error, match=message):
        fast.lines([[0, 0]], [[3, 1]], threads=threads)


BAD_BATCHES = [
    (np.zeros(3, np.int64), np.zeros(3, np.int64), ValueError, r"starts must have shape \(m, D\)"),
    (np.zeros((2, 3), np.int64), np.zeros((2, 3, 1), np.int64), ValueError,
     r"ends must have shape \(m, D\)"),
    (np.zeros((2, 0), np.int64), np.zeros((2, 0), np.int64), ValueError,
     "starts must have at least one coordinate"),
    (np.zeros((2, 3), np.int64), np.zeros((2, 3), bool), TypeError,
     "ends must be an array of integers, got dtype bool"),
    (np.zeros((2, 3), np.int64), np.zeros((2, 3), complex), TypeError, "got dtype complex128"),
    (np.array([["a", "b"]]), np.zeros((1, 2), np.int64), TypeError, "got dtype <U1"),
    (np.zeros((2, 3), np.int64), np.zeros((3, 3), np.int64), ValueError,
     r"starts and ends must have the same shape, got \(2, 3\) and \(3, 3\)"),
    (np.zeros((2, 3), np.int64), np.zeros((2, 2), np.int64), ValueError, "same shape"),
    (np.zeros((1, 2), np.int64), np.array([[0, True]], dtype=object), TypeError,
     r"ends\[0\]\[1\] must be an integer, got bool True"),
    (np.zeros((1, 2), np.uint64), np.array([[0, 2**64 - 1]], dtype=np.uint64), OverflowError,
     r"ends\[0\]\[0\] = 18446744073709551615 is outside the int64 range"),
    ([[0, 0], [1]], [[1, 1], [2, 2]], ValueError, r"starts must have shape \(m, D\)"),
    ([[0, 0]], [[1, 1]], None, None),  # nested lists are fine
]


@pytest.mark.parametrize(("starts", "ends", "error", "message"), BAD_BATCHES)
def test_lines_reject_bad_batches_naming_the_argument(fast, starts, ends, error, message):  # noqa: F811
    if error is None:
        voxels, offsets = fast.lines(starts, ends)
        assert voxels.tolist() == [[0, 0], [1, 1]] and offsets.tolist() == [0, 2]
        return
    with pytest.raises(error, match=message):
        fast.lines(starts, ends)


def test_lines_reject_an_unknown_policy(fast):  # noqa: F811
    with pytest.raises(ValueError, match="ties must be one of 'symmetric'"):
        fast.lines(np.zeros((1, 3), np.int64), np.ones((1, 3), np.int64), ties="nearest")


def test_the_cli_draws_the_fast_line(capsys):
    assert main(["line", "--impl", "fast", "0", "0", "0", "27", "11", "4"]) == 0
    rows = capsys.readouterr().out.split("\n")
    want = spec.line((0, 0, 0), (27, 11, 4))
    assert [tuple(map(int, r.split())) for r in rows if r] == want


@pytest.mark.parametrize("impl", ["fast", "fast-pure"])
@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["0", "0", "1.5", "2"], "coordinate 3 must be an integer, got '1.5'"),
        (["0", "0", "1"], "even number of integers"),
        (["0", "0", "3", "1", "--ties", "round"], "ties must be one of"),
        (["0", "0", str(2**64), "1"], "outside the int64 range"),
    ],
)
def test_the_cli_reports_bad_input_to_fast_in_one_line(capsys, impl, args, message):
    assert main(["line", "--impl", impl, *args]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err


def run_python(code: str, **env: str) -> subprocess.CompletedProcess[str]:
    clean = {k: v for k, v in os.environ.items() if not k.startswith("VOXLINE_")}
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={**clean, **env}, check=False, timeout=60)


BLOCK_NATIVE = "import sys; sys.modules['voxline.fast._native'] = None; "


def test_voxline_purepython_forces_the_pure_path():
    done = run_python("import voxline.fast as f; print(f.NATIVE, f.line.__module__)",
                      VOXLINE_PUREPYTHON="1")
    assert done.stdout.split() == ["False", "voxline.fast.pure"], done.stderr


def test_without_the_kernel_fast_falls_back_to_pure_unless_native_is_required():
    done = run_python(BLOCK_NATIVE + "import voxline.fast as f; print(f.NATIVE, "
                      "f.line((0, 0), (4, 2)).tolist())")
    assert done.stdout.strip() == "False [[0, 0], [1, 0], [2, 1], [3, 2], [4, 2]]", done.stderr
    assert "NativeUnavailableWarning" in done.stderr and "pure-Python path" in done.stderr
    for value in ("1", "yes", "TRUE", "on"):
        done = run_python(BLOCK_NATIVE + "import voxline.fast", VOXLINE_REQUIRE_NATIVE=value)
        assert done.returncode != 0
        assert "VOXLINE_REQUIRE_NATIVE is set but the C kernel" in done.stderr
    done = run_python(BLOCK_NATIVE + "import voxline.fast", VOXLINE_REQUIRE_NATIVE="maybe")
    assert "VOXLINE_REQUIRE_NATIVE must be one of 1, yes, true, on" in done.stderr


def test_the_fallback_is_named_by_build_info():
    done = run_python(BLOCK_NATIVE + "import warnings; warnings.simplefilter('ignore'); "
                      "import voxline.fast as f; i = f.build_info(); "
                      "print(f.NATIVE, i['native'], 'not built' in i['reason'])")
    assert done.stdout.split() == ["False", "False", "True"], done.stderr
    done = run_python("import voxline.fast as f; print(f.build_info()['reason'])",
                      VOXLINE_PUREPYTHON="yes")
    assert done.stdout.strip() == "VOXLINE_PUREPYTHON is set" and not done.stderr


def test_setup_py_reads_the_switch_as_the_import_does():
    """One reading (fast/_env.py) for both: `yes` is on at install and at run time."""
    from voxline.fast import _env

    assert _env.flag("X", {"X": " Yes "}) and not _env.flag("X", {"X": "off"})
    assert not _env.flag("X", {})
    setup_py = (Path(__file__).parent.parent / "setup.py").read_text()
    assert '_env_flag("VOXLINE_REQUIRE_NATIVE")' in setup_py
    assert 'environ.get("VOXLINE_REQUIRE_NATIVE")' not in setup_py


def test_a_required_kernel_that_is_missing_is_named_not_a_circular_import():
    """Without ``_raster`` (a build without a compiler) ``VOXLINE_REQUIRE_NATIVE`` used to
    report Python's "partially initialized module ... circular import"."""
    for kernel in ("_raster", "_native"):
        block = f"import sys; sys.modules['voxline.fast.{kernel}'] = None; "
        done = run_python(block + "import voxline.fast", VOXLINE_REQUIRE_NATIVE="1")
        assert done.returncode != 0
        assert f"the C kernel voxline.fast.{kernel} is not built" in done.stderr, done.stderr
        assert "circular" not in done.stderr
