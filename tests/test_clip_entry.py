"""``voxline.line(p, q, shape=s)`` and ``box=b`` taken in C (issue 23, item 5): the kept
steps only, by the lane kernel from its exact state at the first kept step.

The call with plain tuples of ints in int32 never enters Python (checked by making
the Python clipping path raise); its result is the spec's clipped line on every
instruction-set variant the CPU runs, for random segments and boxes (boxes that graze
faces at ties included), lines entirely outside or inside, empty boxes, one-voxel
lines, and lines of up to 2**29 - 1 steps cut near their far end. Past 2**29 - 1 steps
(where the lanes' int32 comparisons stop) the call declines to the Python path, which
is exact too.
"""

from __future__ import annotations

import contextlib

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from voxline.fast import clip

from tests.clip_cases import boxes, oracle_range, tie_bounds
from tests.conftest import fewer_examples
from tests.strategies import policies
from voxline import spec

native = pytest.importorskip("voxline.fast._native")

import voxline  # noqa: E402 - after the skip: the C entry is what is tested

ISAS = native.supported_isas()
LANES_MAX_STEPS = 2**29 - 1


@pytest.fixture(params=ISAS, scope="module")
def isa(request):
    before = native.isa()
    native.set_isa(request.param)
    yield request.param
    native.set_isa(before)


@contextlib.contextmanager
def c_only():
    """The Python clipping path raises inside: a call that passes took the C entry."""
    def refuse(*args, **kwargs):
        raise AssertionError("the clipped call went through Python (fast.clip.block)")
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(clip, "block", refuse)
        yield


def expected(p, q, ties, region):
    """The spec's clipped line, from its own voxel function over the oracle's kept steps
    (the filter itself, for short lines)."""
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    if n <= 200:
        return [tuple(v) for v in spec.line(p, q, ties=ties, box=region)]
    return [spec.voxel(p, q, i, ties=ties) for i in oracle_range(p, q, region, ties)]


def as_list(array: np.ndarray) -> list[tuple[int, ...]]:
    assert array.dtype == np.int32 and array.ndim == 2
    return [tuple(v) for v in array.tolist()]


@st.composite
def clipped_calls(draw):
    dim = draw(st.integers(2, 3))
    p = tuple(draw(st.integers(-30, 30)) for _ in range(dim))
    q = tuple(draw(st.integers(-30, 30)) for _ in range(dim))
    return p, q, draw(boxes(p, q))


@fewer_examples(0.5)
@given(clipped_calls(), policies, st.booleans())
@example(((-256, 2, 3), (767, 3, 4), ((0, 0, 0), (512, 512, 512))), "symmetric", True)
@example(((0, 0), (6, 3), ((0, 2), (7, 3))), "symmetric", False)
@example(((6, 3), (0, 0), ((0, 1), (7, 2))), "even", False)
def test_the_c_entry_clips_like_the_spec(isa, call, ties, as_shape):
    p, q, (lo, hi) = call
    with c_only():
        if as_shape:  # shape= is the box from the origin
            hi = tuple(max(h, 0) for h in hi)
            got = voxline.line(p, q, shape=hi, ties=ties)
            lo = (0,) * len(p)
        else:
            got = voxline.line(p, q, box=(lo, hi), ties=ties)
    assert as_list(got) == expected(p, q, ties, (lo, hi))
    assert got.shape == (len(got), len(p))


#: Lines with ties on several axes (even n, odd moves), both directions on each axis.
TIED_LINES = [((0, 0, 0), (4, 1, 3)), ((3, -2, 1), (-5, 1, 0)), ((0, 0, 0), (6, -3, 1)),
              ((-1, 2, 0), (1, 1, -1)), ((0, 0, 0), (10, 3, -5)), ((7, 7, 7), (-3, 0, 2)),
              ((2, 0), (-6, 3)), ((0, 0), (8, -5))]


def tie_face_boxes(p, q):
    """Every box whose one face lies where the line ties on that axis (the other faces
    wide): the policy alone decides whether the voxel of the tie is kept."""
    wide_lo = tuple(min(a, b) - 1 for a, b in zip(p, q, strict=True))
    wide_hi = tuple(max(a, b) + 2 for a, b in zip(p, q, strict=True))
    for k in range(len(p)):
        for t in tie_bounds(p, q, k):
            yield wide_lo[:k] + (t,) + wide_lo[k + 1:], wide_hi
            yield wide_lo, wide_hi[:k] + (t,) + wide_hi[k + 1:]


@pytest.mark.parametrize("ties", spec.TIES)
def test_a_face_at_every_tie_keeps_the_voxel_the_policy_chooses(isa, ties):
    """Deterministic, for each policy: the random boxes above put a face at a tie only
    sometimes, and a wrong tie rule in one policy of fast/_clip.h went unseen there."""
    checked = 0
    for p, q in TIED_LINES:
        for region in tie_face_boxes(p, q):
            with c_only():
                got = voxline.line(p, q, box=region, ties=ties)
            assert as_list(got) == expected(p, q, ties, region), (p, q, region)
            checked += 1
    assert checked == 48  # every line above ties on its axes: 48 tie faces in all


@pytest.mark.parametrize("ties", spec.TIES)
def test_lines_outside_inside_and_in_empty_boxes(isa, ties):
    cases = [((5, 5, 5), (9, 2, 7), ((0, 0, 0), (3, 3, 3))),        # entirely outside
             ((1, 1, 1), (9, 2, 7), ((0, 0, 0), (10, 10, 10))),     # entirely inside
             ((1, 1, 1), (9, 2, 7), ((4, 0, 0), (4, 10, 10))),      # an empty box
             ((2, 2, 2), (2, 2, 2), ((0, 0, 0), (3, 3, 3))),        # one voxel, kept
             ((2, 2, 2), (2, 2, 2), ((3, 0, 0), (4, 3, 3))),        # one voxel, cut
             ((3, 2, 2), (3, 2, 2), ((0, 0, 0), (3, 3, 3))),        # one voxel on hi: cut
             ((3, 2, 2), (3, 2, 2), ((3, 2, 0), (4, 3, 3))),        # one voxel on lo: kept
             ((-7, 0), (7, 0), ((-2**31, -1), (2**31 - 1, 1))),     # faces at the int32 ends
             ((0, 0, 0), (-40, 13, -5), ((-30, 0, -4), (-10, 9, 0)))]
    for p, q, region in cases:
        with c_only():
            got = voxline.line(p, q, box=region, ties=ties)
        assert as_list(got) == expected(p, q, ties, region), (p, q, region)
    with c_only():
        assert voxline.line((1, 2, 3), (9, 9, 9), shape=(0, 5, 5), ties=ties).shape == (0, 3)


@pytest.mark.parametrize("ties", ["symmetric", "even", "start"])
def test_a_long_line_cut_near_its_far_end_starts_from_the_exact_state(isa, ties):
    # first kept step near 2**29: N = 2*first*e + n is far beyond int32 there
    p, q = (0, 0, 0), (LANES_MAX_STEPS, 2**28 + 3, -(2**27) - 1)
    region = ((LANES_MAX_STEPS - 100, 0, -(2**28)), (LANES_MAX_STEPS + 1, 2**29, 0))
    with c_only():
        got = as_list(voxline.line(p, q, box=region, ties=ties))
    assert len(got) == 101 and got == expected(p, q, ties, region)


def test_past_the_lanes_limit_the_call_declines_to_the_exact_python_path():
    p, q = (-(2**30), 0), (2**30, 7)  # 2**31 steps: more than the lanes take
    region = ((-3, 0), (40, 8))
    got = voxline.line(p, q, box=region)
    assert as_list(got) == expected(p, q, "symmetric", region)


def test_bad_regions_still_raise_the_spec_errors():
    with pytest.raises(ValueError, match="shape"):
        voxline.line((0, 0, 0), (5, 5, 5), shape=(4, -1, 4))
    with pytest.raises(ValueError):
        voxline.line((0, 0, 0), (5, 5, 5), box=((3, 0, 0), (2, 5, 5)))
    with pytest.raises(ValueError, match="not both"):
        voxline.line((0, 0, 0), (5, 5, 5), box=((0, 0, 0), (2, 5, 5)), shape=(4, 4, 4))
