"""voxline.testing: strategies keep their bounds; assert_conforms passes and fails as it should."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from voxline import reference, spec
from voxline.testing import assert_conforms, minimal_failure, points, segments

FLOAT_LINE = Path(__file__).resolve().parent.parent / "examples" / "float_line.py"


def float_line():
    loaded = importlib.util.spec_from_file_location("float_line", FLOAT_LINE)
    module = importlib.util.module_from_spec(loaded)
    loaded.loader.exec_module(module)
    return module.line


@given(st.data(), st.integers(1, 4), st.sampled_from([3, 1000, 2**53, 2**64]))
def test_points_stay_within_max_coord(data, dim, max_coord):
    p = data.draw(points(dim, max_coord))
    assert len(p) == dim and all(isinstance(c, int) and abs(c) <= max_coord for c in p)


@given(st.data(), st.integers(1, 4), st.sampled_from([5, 2**31, 2**70]), st.integers(0, 50))
def test_segments_stay_within_their_bounds(data, dim, max_coord, max_length):
    p, q = data.draw(segments(dim, max_coord, max_length))
    assert len(p) == len(q) == dim
    assert max(abs(b - a) for a, b in zip(p, q, strict=True)) <= max_length
    assert all(abs(c) <= max_coord for c in p + q)


def test_segments_reach_midpoint_ties_and_huge_coordinates():
    def midpoint_tie(s):
        p, q = s
        n = max(abs(b - a) for a, b in zip(p, q, strict=True))
        return n % 2 == 0 and any(abs(b - a) % 2 for a, b in zip(p, q, strict=True))

    assert minimal_failure(midpoint_tie, examples=100) is not None
    assert minimal_failure(lambda s: max(map(abs, s[0])) > 2**63, examples=100) is not None


@pytest.mark.parametrize("ties", spec.TIES)
def test_a_conforming_function_passes(ties):
    assert_conforms(lambda p, q: reference.line(p, q, ties=ties), ties=ties, examples=30,
                    tie_search=16)


def test_two_dimensional_functions_can_be_checked():
    assert_conforms(spec.line, dim=2, examples=30, tie_search=16)


def test_a_wrong_policy_fails_with_the_minimal_counterexample():
    with pytest.raises(AssertionError) as failure:
        assert_conforms(lambda p, q: spec.line(p, q, ties="start"), examples=50, tie_search=16)
    message = str(failure.value)
    assert "smallest counterexample found for ties=symmetric" in message
    assert " n 2 " in message and "first differing index 1" in message


def test_the_float_line_fails_past_2_to_the_53():
    with pytest.raises(AssertionError, match="DOES NOT CONFORM to even") as failure:
        assert_conforms(float_line(), ties="even", examples=50, tie_search=16)
    assert "nearest: no" in str(failure.value)


def test_the_float_line_rounds_ties_to_even_so_it_fails_symmetric_on_small_lines():
    with pytest.raises(AssertionError) as failure:
        assert_conforms(float_line(), ties="symmetric", examples=50, max_coord=2**40,
                        tie_search=16)
    message = str(failure.value)
    counterexample = message.split("smallest counterexample found")[1]
    counterexample = counterexample.split("nearest:", maxsplit=1)[0]
    assert " n 2 " in counterexample and "9007199254" not in counterexample


def test_an_exception_in_the_function_is_an_assertion_naming_it():
    def broken(p, q):
        raise ZeroDivisionError("n is zero")

    with pytest.raises(AssertionError, match="raised ZeroDivisionError: n is zero"):
        assert_conforms(broken, examples=5, tie_search=16)


def test_a_bad_policy_is_rejected_like_the_spec_rejects_it():
    with pytest.raises(ValueError, match="ties must be auto, one of"):
        assert_conforms(spec.line, ties="nearest")


def test_only_voxline_testing_imports_hypothesis():
    code = ("import sys, voxline.conformance.checker, voxline.conformance.targets, "
            "voxline.conformance.report, voxline.commands.check; "
            "print('hypothesis' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "False"


def test_the_documented_pytest_example_runs(monkeypatch):
    text = (Path(__file__).resolve().parent.parent / "docs" / "conformance.md").read_text()
    code = text.split("<!-- pytest-example -->\n```python\n")[1].split("```")[0]
    mylib = type(sys)("mylib")
    mylib.my_line = reference.line
    monkeypatch.setitem(sys.modules, "mylib", mylib)
    namespace: dict = {}
    exec(compile(code, "docs/conformance.md", "exec"), namespace)
    namespace["test_my_line_is_the_nearest_voxel_line"]()
    namespace["test_my_line_on_32_bit_coordinates"]()


def test_the_module_docstring_example_holds():
    import doctest

    import voxline.testing

    result = doctest.testmod(voxline.testing)
    assert result.attempted > 0 and result.failed == 0


def test_a_function_returning_floats_is_refused_even_when_they_are_integral():
    with pytest.raises(AssertionError, match="voxel 0 is not a sequence of integers"):
        assert_conforms(lambda p, q: [[float(c) for c in v] for v in spec.line(p, q)],
                        examples=5, tie_search=16)


def test_numpy_arrays_are_accepted():
    np = pytest.importorskip("numpy")
    assert_conforms(lambda p, q: np.array(reference.line(p, q), dtype=object), examples=20,
                    tie_search=16)


def test_a_generator_failing_midway_is_reported_not_raised():
    def half_a_line(p, q):
        yield tuple(p)
        raise RuntimeError("lost my place")

    with pytest.raises(AssertionError, match="raised RuntimeError: lost my place"):
        assert_conforms(half_a_line, examples=5, tie_search=16)
