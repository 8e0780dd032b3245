"""Every line from the origin to every point of a cube, every policy, compared in bulk.

The oracle is :mod:`tests.fast_closed_form` (the definition in integer NumPy),
itself checked against ``spec`` first. The native path covers ``[-40, 40]^3``
(531441 lines) in one ``lines`` call per policy; the pure path, which loops
over lines in Python, a smaller cube. ``HYPOTHESIS_PROFILE=thorough`` widens
both. ``VOXLINE_EXHAUSTIVE_R`` overrides the native radius (the sanitizer run
uses a smaller one).
"""

from __future__ import annotations

import functools
import itertools
import os

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from voxline.spec import TIES

from tests.conftest import THOROUGH, fewer_examples
from tests.fast_closed_form import ClosedForm, closed_form
from tests.fast_paths import fast  # noqa: F401 - the fixture
from voxline import spec

RADIUS = {"native": int(os.environ.get("VOXLINE_EXHAUSTIVE_R", "60" if THOROUGH else "40")),
          "pure": 16 if THOROUGH else 7}


def cube(radius: int, dim: int = 3) -> np.ndarray:
    """Every integer point of ``[-radius, radius]^dim``, one per row."""
    axis = np.arange(-radius, radius + 1, dtype=np.int64)
    return np.stack(np.meshgrid(*[axis] * dim, indexing="ij"), axis=-1).reshape(-1, dim)


@fewer_examples(0.25)
@given(
    st.lists(
        st.tuples(
            st.lists(st.integers(-(2**31) + 200, 2**31 - 200), min_size=3, max_size=3),
            st.lists(st.integers(-150, 150), min_size=3, max_size=3),
        ),
        min_size=1,
        max_size=6,
    ),
    st.sampled_from(TIES),
)
def test_the_closed_form_equals_spec(segments, ties):
    starts = np.array([p for p, _ in segments], dtype=np.int64)
    ends = starts + np.array([d for _, d in segments], dtype=np.int64)
    voxels, offsets = closed_form(starts, ends, ties)
    for j, (p, q) in enumerate(zip(starts.tolist(), ends.tolist(), strict=True)):
        got = [tuple(v) for v in voxels[offsets[j]:offsets[j + 1]].tolist()]
        assert got == spec.line(p, q, ties=ties)


@pytest.mark.parametrize("ties", TIES)
def test_the_closed_form_equals_spec_on_a_small_cube(ties):
    ends = cube(4)
    voxels, offsets = closed_form(np.zeros_like(ends), ends, ties)
    for j, q in enumerate(ends.tolist()):
        got = [tuple(v) for v in voxels[offsets[j]:offsets[j + 1]].tolist()]
        assert got == spec.line((0, 0, 0), q, ties=ties)


@functools.cache
def cube_from_origin(radius: int) -> tuple[np.ndarray, np.ndarray, ClosedForm]:
    """Starts, ends and the closed form of every line from 0 into the cube (computed once)."""
    ends = cube(radius)
    starts = np.zeros_like(ends)
    return starts, ends, ClosedForm(starts, ends)


@pytest.mark.parametrize("ties", TIES)
def test_every_line_of_the_cube_equals_the_closed_form(fast, ties):  # noqa: F811
    starts, ends, form = cube_from_origin(RADIUS[fast.__name__.rsplit(".", 1)[-1]])
    voxels, offsets = fast.lines(starts, ends, ties=ties)
    assert np.array_equal(offsets, form.offsets)
    assert voxels.dtype == np.int32
    assert np.array_equal(voxels, form.voxels(ties))


@pytest.mark.parametrize("ties", TIES)
def test_every_2d_line_of_a_square_off_the_origin_equals_the_closed_form(fast, ties):  # noqa: F811
    path = fast.__name__.rsplit(".", 1)[-1]
    radius = 2 * RADIUS[path]
    ends = cube(radius, dim=2) + np.array([1001, -77])
    starts = np.tile(np.array([[1001, -77]]), (len(ends), 1))
    # also every line back toward the base point: the reflected octants from odd corners
    starts, ends = np.concatenate([starts, ends]), np.concatenate([ends, starts])
    voxels, offsets = fast.lines(starts, ends, ties=ties)
    want_voxels, want_offsets = closed_form(starts, ends, ties)
    assert np.array_equal(offsets, want_offsets)
    assert np.array_equal(voxels, want_voxels)


def test_the_cube_holds_every_octant():
    signs = {tuple(np.sign(v)) for v in cube(1).tolist()}
    assert signs == set(itertools.product((-1, 0, 1), repeat=3))
