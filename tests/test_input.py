"""Bad input: a clear error naming the argument, never a wrong line (spec and reference)."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

from voxline import reference, spec

LINES = {
    "spec.line": spec.line,
    "spec.iter_line": spec.iter_line,
    "reference.line": reference.line,
    "reference.iter_line": reference.iter_line,
}
line_functions = pytest.mark.parametrize("line", LINES.values(), ids=LINES.keys())

NOT_INTEGERS = [
    (1.5, "float 1.5"),
    (2.0, "float 2.0"),
    (True, "bool True"),
    (Fraction(1, 2), "Fraction Fraction(1, 2)"),
    ("3", "str '3'"),
    (None, "NoneType None"),
    (np.float64(1.0), "float64"),
    (np.bool_(True), "bool"),
    (1 + 2j, "complex"),
]


@line_functions
@pytest.mark.parametrize(("bad", "described"), NOT_INTEGERS)
def test_a_non_integer_coordinate_is_a_type_error_naming_its_position(line, bad, described):
    with pytest.raises(TypeError, match=r"^q\[0\] must be an integer, got ") as info:
        line((0, 0, 0), (bad, 1, 2))
    assert described in str(info.value)
    with pytest.raises(TypeError, match=r"^p\[2\] must be an integer"):
        line((0, 0, bad), (0, 1, 2))


@line_functions
@pytest.mark.parametrize("bad", [5, None, "123", b"12", 1.0, {1, 2}.__iter__()])
def test_a_point_that_is_not_a_sequence_is_a_type_error(line, bad):
    with pytest.raises(TypeError, match=r"^p must be a sequence of integers, got "):
        line(bad, (1, 2, 3))


@line_functions
def test_a_two_dimensional_array_is_not_a_point(line):
    with pytest.raises(TypeError, match=r"^q must be a one-dimensional sequence"):
        line((0, 0), np.zeros((2, 2), dtype=np.int64))


@line_functions
def test_points_of_different_dimensions_are_a_value_error(line):
    with pytest.raises(ValueError, match=r"^p and q must have the same dimension, got 3 and 2$"):
        line((0, 0, 0), (1, 2))


@line_functions
def test_an_empty_point_is_a_value_error(line):
    with pytest.raises(ValueError, match=r"^p must have at least one coordinate"):
        line((), ())


@line_functions
@pytest.mark.parametrize("bad", ["nearest", "Symmetric", "", None, 1])
def test_an_unknown_policy_is_a_value_error_listing_the_policies(line, bad):
    with pytest.raises(ValueError, match=r"^ties must be one of 'symmetric', 'start', 'end', "
                                         r"'floor', 'ceil', 'even', got "):
        line((0, 0), (3, 1), ties=bad)


@line_functions
def test_numpy_integers_and_arrays_are_accepted(line):
    p = np.array([0, 0, 0], dtype=np.int16)
    q = (np.int64(27), np.uint8(11), np.int32(4))
    assert list(line(p, q)) == spec.line((0, 0, 0), (27, 11, 4))


@line_functions
def test_integers_past_two_to_the_64_are_exact(line):
    big = 10**30
    assert list(line((big, -big), (big + 4, -big - 2))) == [
        (big, -big), (big + 1, -big), (big + 2, -big - 1), (big + 3, -big - 2), (big + 4, -big - 2)
    ]


@pytest.mark.parametrize("i", [-1, 28, 10**20])
def test_voxel_outside_the_line_is_an_index_error(i):
    with pytest.raises(IndexError, match=r"^i must be in 0\.\.27 for this line, got "):
        spec.voxel((0, 0, 0), (27, 11, 4), i)


@pytest.mark.parametrize("i", [1.0, "3", None, True])
def test_voxel_index_must_be_an_integer(i):
    with pytest.raises(TypeError, match=r"^i must be an integer"):
        spec.voxel((0, 0, 0), (27, 11, 4), i)


def test_voxel_validates_its_points_and_policy():
    with pytest.raises(TypeError, match=r"^p\[1\] must be an integer"):
        spec.voxel((0, 0.5), (2, 2), 0)
    with pytest.raises(ValueError, match=r"^ties must be one of"):
        spec.voxel((0, 0), (2, 2), 0, ties="up")
