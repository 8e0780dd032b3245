"""Bad input: a clear error naming the argument, never a wrong line (spec and reference;
the point-type rules in every layer, fast included)."""

from __future__ import annotations

import array
import collections
from fractions import Fraction

import numpy as np
import pytest
from voxline.fast import pure as fast_pure

from voxline import fast, reference, spec

LINES = {
    "spec.line": spec.line,
    "spec.iter_line": spec.iter_line,
    "reference.line": reference.line,
    "reference.iter_line": reference.iter_line,
}
line_functions = pytest.mark.parametrize("line", LINES.values(), ids=LINES.keys())
ALL_LINES = {**LINES, "fast.line": fast.line, "fast.indices": lambda p, q: list(
    zip(*fast.indices(p, q), strict=True)), "fast.pure.line": fast_pure.line}
all_line_functions = pytest.mark.parametrize("line", ALL_LINES.values(), ids=ALL_LINES.keys())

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


NOT_POINTS = [5, None, "123", b"12", 1.0, {1, 2}.__iter__(),
              {0: 0, 1: 0, 2: 0}, {0, 1, 2}, frozenset({0, 1, 2}), bytearray(b"\x00\x00\x00"),
              {0: 0, 1: 0, 2: 0}.keys(), {0: 0, 1: 0, 2: 0}.values(), (c for c in (0, 0, 0))]


@all_line_functions
@pytest.mark.parametrize("bad", NOT_POINTS, ids=lambda v: type(v).__name__)
def test_a_point_that_is_not_a_sequence_or_an_array_is_a_type_error(line, bad):
    with pytest.raises(TypeError, match=r"^p must be a sequence \(tuple, list\) or 1-D array "
                                        r"of integers, got " + type(bad).__name__ + "$"):
        line(bad, (1, 2, 3))
    with pytest.raises(TypeError, match=r"^q must be a sequence"):
        line((1, 2, 3), bad)


@all_line_functions
@pytest.mark.parametrize("point", [
    [0, 0, 0], (0, 0, 0), range(3, 0, -1), array.array("q", [0, 0, 0]),
    collections.deque([0, 0, 0]),
    memoryview(array.array("i", [0, 0, 0])), np.array([0, 0, 0], dtype=np.int64),
], ids=lambda v: type(v).__name__)
def test_sequences_and_arrays_are_points(line, point):
    assert [tuple(v) for v in line(point, (9, 4, 2))] == spec.line(tuple(point), (9, 4, 2))


@pytest.mark.parametrize("bad", NOT_POINTS[6:], ids=lambda v: type(v).__name__)
def test_a_batch_row_that_is_not_a_point_is_a_type_error_naming_the_row(bad):
    with pytest.raises(TypeError, match=r"^starts\[1\] must be a sequence \(tuple, list\) or "):
        fast.lines([(0, 0, 0), bad], [(1, 1, 1), (2, 2, 2)])
    with pytest.raises(TypeError, match=r"^ends must be an \(m, D\) integer array or a "
                                        r"sequence of points"):
        fast.lines([(0, 0, 0)], bad)


def test_a_coordinate_too_long_to_print_is_named_without_echoing_it():
    huge = 10**5000
    with pytest.raises(OverflowError, match=r"^p\[0\] = <more than \d+ digits> is outside"):
        fast.line((huge, 0), (0, 0))
    with pytest.raises(TypeError, match=r"^q\[0\] must be an integer, got Fraction <more than"):
        spec.line((0,), (Fraction(huge, 3),))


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
