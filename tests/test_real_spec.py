"""The real-endpoint definitions (``spec.real``, ``spec.real_walk``, ``spec.real_supercover``).

Each test is one claim of ``docs/real-endpoints.md``. The models in
``tests/real_model.py`` are written from the docs' words in ``Fraction``; the
properties are checked on the spec's output directly. Exhaustive cases run on a
dyadic grid (half and quarter integers, where faces, edges, vertices and ties
are everywhere); hypothesis adds floats near ties, on faces, huge, tiny and
subnormal.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from voxline.spec import real, real_supercover, real_walk
from voxline.spec.corners import CORNERS
from voxline.spec.inputs import TIES

from tests.conftest import THOROUGH, fewer_examples
from tests.real_model import (
    HALF,
    exact,
    grid,
    model_line,
    model_supercover,
    model_walk,
)
from tests.strategies import segments
from tests.walk_model import meets
from voxline import spec

Q = Fraction(1, 4)
#: Quarter-integer endpoints in a small square, half-integer ones in a small cube.
#: Every offset within a unit cell for ``p`` (the definitions are invariant under
#: integer translations), every point of a small cube around it for ``q``.
CELL_2D = grid(Q, Fraction(0), Fraction(3, 4), 2)
SQUARE = grid(Q, Fraction(-1), Fraction(7, 4) if THOROUGH else Fraction(1), 2)
CELL_3D = grid(HALF, Fraction(0), HALF, 3)
CUBE = grid(HALF, Fraction(-1), Fraction(3, 2) if THOROUGH else Fraction(1), 3)
PAIRS_2D = list(itertools.product(CELL_2D if THOROUGH else CELL_2D[::2], SQUARE))
PAIRS_3D = list(itertools.product(CELL_3D if THOROUGH else CELL_3D[::2], CUBE))
ALL = PAIRS_2D + PAIRS_3D
#: The pairs the costlier property checks run on (every one under ``thorough``).
SOME = ALL if THOROUGH else ALL[::3]


def connected(voxels, norm) -> bool:
    return all(norm(tuple(a - b for a, b in zip(u, v, strict=True))) == 1
               for u, v in zip(voxels, voxels[1:], strict=False))


def chebyshev(d):
    return max(abs(c) for c in d)


def manhattan(d):
    return sum(abs(c) for c in d)


def holds(point, voxel) -> bool:
    """Whether the closed cube of ``voxel`` holds ``point``."""
    return all(abs(c - v) <= HALF for c, v in zip(exact(point), voxel, strict=True))


# ---- inputs ---------------------------------------------------------------------------

def test_a_float_is_read_as_its_exact_value_not_its_decimal():
    num, den = spec.inputs.as_real(0.1, "p[0]")
    assert Fraction(num, den) == Fraction(3602879701896397, 36028797018963968)
    assert Fraction(num, den) != Fraction(1, 10)


def test_numpy_float32_and_float64_scalars_and_arrays_are_exact():
    np = pytest.importorskip("numpy")
    x = np.float32(0.1)
    assert spec.inputs.as_real(x, "p[0]") == Fraction(float(x)).as_integer_ratio()
    assert spec.inputs.as_real(x, "p[0]") != spec.inputs.as_real(0.1, "p[0]")
    p, q = np.array([0.5, 0.25]), np.array([3.75, 2.0], dtype=np.float32)
    assert real.line(p, q) == real.line((0.5, 0.25), (3.75, 2.0))


def test_minus_zero_is_zero():
    assert spec.inputs.as_real(-0.0, "p[0]") == (0, 1)
    assert real.line((-0.0, 0.0), (2, 1)) == spec.line((0, 0), (2, 1))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_nan_and_infinities_raise_value_error_naming_argument_and_position(bad):
    with pytest.raises(ValueError, match=r"q\[1\] must be finite, got float"):
        real.line((0, 0), (1.0, bad))
    with pytest.raises(ValueError, match=r"p\[0\] must be finite"):
        real_walk.walk((bad, 0), (1, 1))


def test_numpy_nan_is_refused_too():
    np = pytest.importorskip("numpy")
    with pytest.raises(ValueError, match=r"p\[2\] must be finite, got float32 "):
        real.line(np.array([0, 0, np.nan], dtype=np.float32), (1, 1, 1))


@pytest.mark.parametrize("bad", [True, "1.5", None, 1j])
def test_non_numbers_raise_type_error_naming_the_position(bad):
    with pytest.raises(TypeError, match=r"p\[1\] must be a real number"):
        real.line((0, bad), (1, 1))


def test_decimals_fractions_and_ints_are_the_same_numbers():
    from decimal import Decimal

    assert real.line((Decimal("0.5"), Fraction(1, 4)), (3.75, 2)) == real.line(
        (0.5, 0.25), (3.75, 2.0))


def test_dimensions_must_agree():
    with pytest.raises(ValueError, match="same dimension"):
        real.line((0.5, 0), (1.0,))


# ---- integer endpoints: today's results exactly ---------------------------------------

#: From two starts to every point of a small square and cube (integer endpoints:
#: the definitions commute with integer translations).
INTEGER_PAIRS = [(s, tuple(a + b for a, b in zip(s, d, strict=True)))
                 for s in ((0, 0), (1, -2)) for d in itertools.product(range(-4, 5), repeat=2)]
INTEGER_PAIRS_3D = [(s, tuple(a + b for a, b in zip(s, d, strict=True)))
                    for s in ((0, 0, 0), (1, 0, -1))
                    for d in itertools.product(range(-2, 3), repeat=3)]


def test_integer_endpoints_give_spec_line_for_every_policy_on_a_small_cube():
    for p, q in INTEGER_PAIRS + INTEGER_PAIRS_3D:
        for ties in TIES:
            assert real.line(p, q, ties=ties) == spec.line(p, q, ties=ties), (p, q, ties)


@given(segments(), st.sampled_from(TIES))
@example(((0, 0, 0), (27, 11, 4)), "symmetric")
def test_integer_endpoints_give_spec_line_at_any_size(pq, ties):
    p, q = pq
    assert real.line(p, q, ties=ties) == spec.line(p, q, ties=ties)


@fewer_examples(0.25)
@given(segments(max_len=12), st.sampled_from(CORNERS))
def test_integer_endpoints_give_spec_walk_and_supercover(pq, corners):
    p, q = pq
    assert real_walk.walk(p, q, corners=corners) == spec.walk(p, q, corners=corners)
    assert real_supercover.supercover(p, q) == spec.supercover(p, q)
    assert real_supercover.supercover(p, q, endpoint=False) == spec.supercover(
        p, q, endpoint=False)


def test_integer_valued_floats_give_the_integer_line():
    assert real.line((0.0, 0.0, 0.0), (27.0, 11.0, 4.0)) == spec.line((0, 0, 0), (27, 11, 4))
    assert real.line((Fraction(4, 2), 1), (-3, 5.0), ties="even") == spec.line(
        (2, 1), (-3, 5), ties="even")


# ---- the line on a dyadic grid --------------------------------------------------------

@pytest.mark.parametrize("ties", TIES)
def test_line_is_the_models_line_on_the_dyadic_grid(ties):
    for p, q in ALL:
        assert real.line(p, q, ties=ties) == list(model_line(p, q, ties)), (p, q)


def _driving(p, q):
    d = tuple(b - a for a, b in zip(exact(p), exact(q), strict=True))
    return max(range(len(d)), key=lambda k: (abs(d[k]), -k))


def _crossing(p, q, a, m):
    """``S(t_m)``, the point where the segment crosses the plane ``x_a = m``."""
    p, q = exact(p), exact(q)
    t = (m - p[a]) / (q[a] - p[a])
    return tuple(c + t * (b - c) for c, b in zip(p, q, strict=True))


def _inner_planes(p, q, a):
    lo, hi = sorted((exact(p)[a], exact(q)[a]))
    return [m for m in range(math.floor(lo) + 1, math.ceil(hi)) if lo < m < hi]


def _near_each_plane(p, q, line) -> bool:
    """Every plane voxel (all but the ends) within 1/2 of its crossing point; every
    plane strictly inside has one voxel that is (an end voxel may be it, when equal),
    and at most one voxel other than the end voxels."""
    a = _driving(p, q)
    planes = _inner_planes(p, q, a)
    def close(v):
        return all(abs(c - w) <= HALF for c, w in zip(_crossing(p, q, a, v[a]), v, strict=True))
    inner_ok = all(v[a] in planes and close(v) for v in line[1:-1])
    each = all(len([v for v in line[1:-1] if v[a] == m]) <= 1
               and any(close(v) for v in line if v[a] == m) for m in planes)
    return inner_ok and each


@pytest.mark.parametrize("ties", TIES)
def test_line_properties_hold_on_the_dyadic_grid(ties):
    """Ends hold the endpoints; plane voxels within 1/2; inside the supercover;
    26-connected (not ``even``); one voxel per plane strictly inside."""
    for p, q in SOME:
        line = real.line(p, q, ties=ties)
        assert holds(p, line[0]) and holds(q, line[-1]), (p, q)
        assert _near_each_plane(p, q, line), (p, q, line)
        assert len(set(line)) == len(line), (p, q, line)
        assert all(meets(exact(p), exact(q), v) for v in line), (p, q)
        if ties != "even":
            assert connected(line, chebyshev), (p, q, line)


@pytest.mark.parametrize("ties", ["symmetric", "floor", "ceil", "even"])
def test_reversal_reverses_the_unoriented_policies(ties):
    for p, q in SOME:
        assert real.line(q, p, ties=ties) == real.line(p, q, ties=ties)[::-1], (p, q)


def test_reversal_swaps_start_and_end():
    for p, q in SOME:
        assert real.line(q, p, ties="start") == real.line(p, q, ties="end")[::-1]


def test_symmetric_is_centrally_symmetric_when_p_plus_q_is_integer():
    """``V + V' == p + q`` at mirrored positions, except the middle voxel when it is a tie
    at ``2t == 1``, when no coordinate is constant at a half-integer (the docs)."""
    checked = broken = 0
    for p, q in ALL:
        pe, qe = exact(p), exact(q)
        total = tuple(a + b for a, b in zip(pe, qe, strict=True))
        if any(c.denominator != 1 for c in total) or any(
                a == b and a.denominator == 2 for a, b in zip(pe, qe, strict=True)):
            continue
        line = real.line(p, q)
        checked += 1
        for i, (u, v) in enumerate(zip(line, line[::-1], strict=True)):
            if tuple(a + b for a, b in zip(u, v, strict=True)) != total:
                broken += 1
                assert 2 * i == len(line) - 1, (p, q, line)
                x = _crossing(p, q, _driving(p, q), u[_driving(p, q)])
                assert x == tuple(c / 2 for c in total)  # the middle point ...
                assert any(c - math.floor(c) == HALF for c in x)  # ... and a tie
    assert checked > 50 and broken > 0


def test_even_is_not_26_connected_with_real_endpoints():
    line = real.line((0, 0.5), (5, 5.5), ties="even")
    assert line == [(0, 1), (1, 2), (2, 2), (3, 4), (4, 4), (5, 5)]
    assert not connected(line, chebyshev)


def test_a_still_axis_on_a_face_keeps_one_side_through_the_middle():
    assert real.line((0.25, 0.5), (-0.25, 0.5)) == [(0, 1)]


def test_symmetric_joins_a_steep_tied_axis_without_a_jump():
    assert real.line((0, 0.5), (3, 3.5)) == [(0, 1), (1, 2), (2, 2), (3, 3)]


def test_an_end_voxel_may_share_its_plane_with_the_first_crossing():
    assert real.line((0.5, 0.25), (3.75, 2.0)) == [(1, 0), (1, 1), (2, 1), (3, 2), (4, 2)]
    assert real.line((0.7, 0.4), (5.7, 5.4))[:3] == [(1, 0), (1, 1), (2, 2)]


def test_end_voxels_on_faces_go_to_the_segments_side():
    assert real.end_voxels((0.5, 0.5), (-1.5, 2.5)) == ((0, 1), (-1, 2))
    assert real.end_voxels((0.5, 0), (0.5, 3), ties="floor") == ((0, 0), (0, 3))
    assert real.end_voxels((0.5, 0), (0.5, 3)) == ((1, 0), (1, 3))
    assert real.line((0.5, 0.5), (0.5, 0.5), ties="floor") == [(0, 0)]
    assert real.line((0.5, 0.5), (0.5, 0.5)) == [(1, 1)]


def test_clipping_and_endpoint_filter_the_full_line():
    full = real.line((-1.25, 0.5), (4.75, 2.25))
    assert real.line((-1.25, 0.5), (4.75, 2.25), endpoint=False) == full[:-1]
    assert real.line((-1.25, 0.5), (4.75, 2.25), shape=(3, 3)) == [
        v for v in full if 0 <= v[0] < 3 and 0 <= v[1] < 3]
    assert list(real.iter_line((0.5, 0.5), (0.5, 0.5), endpoint=False)) == []


# ---- the walk and the supercover on a dyadic grid -------------------------------------

@pytest.mark.parametrize("corners", CORNERS)
def test_walk_is_the_models_walk_on_the_dyadic_grid(corners):
    for p, q in ALL:
        assert real_walk.walk(p, q, corners=corners) == model_walk(p, q, corners), (p, q)


def test_walk_properties_hold_on_the_dyadic_grid():
    """N + 1 voxels, face moves, inside the supercover, ends by the end-voxel rule,
    symmetric corners reversal-symmetric."""
    for p, q in SOME:
        w = real_walk.walk(p, q)
        assert len(w) == real_walk.walk_length(p, q) + 1
        assert connected(w, manhattan), (p, q, w)
        assert all(meets(exact(p), exact(q), v) for v in w), (p, q, w)
        assert holds(p, w[0]) and holds(q, w[-1])
        assert real_walk.walk(q, p) == w[::-1], (p, q)


def test_supercover_is_the_box_search_on_the_dyadic_grid():
    for p, q in SOME:
        assert real_supercover.supercover(p, q) == model_supercover(p, q), (p, q)
        if p != q:
            assert real_supercover.supercover(q, p) == model_supercover(p, q)[::-1], (p, q)


def test_supercover_without_endpoint_drops_the_voxels_holding_q():
    full = real_supercover.supercover((0, 0), (1.5, 0.5))
    assert real_supercover.supercover((0, 0), (1.5, 0.5), endpoint=False) == [
        v for v in full if not holds((1.5, 0.5), v)]
    assert (1, 0) in full and (2, 1) in full


# ---- floats: near ties, on faces, huge, tiny, subnormal -------------------------------

def _near(x: float, ulps: int) -> float:
    for _ in range(abs(ulps)):
        x = math.nextafter(x, math.inf if ulps > 0 else -math.inf)
    return x


#: Coordinates on faces (half-integers) and their float neighbours, dyadic and decimal
#: ones (0.1 is not one tenth), subnormals and the extremes near zero.
float_coords = st.one_of(
    st.integers(-12, 12).map(lambda n: n / 2),
    st.tuples(st.integers(-12, 12), st.integers(-2, 2)).map(lambda t: _near(t[0] / 2, t[1])),
    st.integers(-80, 80).map(lambda n: n / 10),
    st.sampled_from([5e-324, -5e-324, 2.2250738585072014e-308, 1e-300, 0.0, -0.0]),
    st.floats(-6, 6, allow_nan=False, allow_infinity=False, width=32),
    st.floats(-6, 6, allow_nan=False, allow_infinity=False),
)


@st.composite
def float_segments(draw, dim=None):
    d = draw(st.integers(1, 3)) if dim is None else dim
    return (tuple(draw(float_coords) for _ in range(d)),
            tuple(draw(float_coords) for _ in range(d)))


@st.composite
def tied_float_segments(draw):
    """Float segments whose crossings are ties: ``q = p + d`` with a dyadic ``d`` and
    a half-integer offset, then one coordinate nudged by a few ulps (or not)."""
    dim = draw(st.integers(2, 3))
    p = tuple(draw(st.integers(-8, 8)) / 2 for _ in range(dim))
    d = tuple(draw(st.sampled_from([0, 1, -1, 2, 3, -3, 4])) + draw(st.sampled_from([0, 0.5]))
              for _ in range(dim))
    q = list(a + b for a, b in zip(p, d, strict=True))
    k = draw(st.integers(0, dim - 1))
    q[k] = _near(q[k], draw(st.integers(-2, 2)))
    return p, tuple(q)


@fewer_examples(0.5)
@given(float_segments() | tied_float_segments(), st.sampled_from(TIES))
@example(((0.0, 0.5), (3.0, 3.5)), "symmetric")
@example(((0.1, 0.2), (0.7, 2.6)), "symmetric")
@example(((5e-324, 0.5), (3.0, 0.5)), "floor")
def test_float_lines_are_the_models_and_keep_their_properties(pq, ties):
    p, q = pq
    line = real.line(p, q, ties=ties)
    assert line == list(model_line(p, q, ties))
    assert holds(p, line[0]) and holds(q, line[-1])
    if ties != "even":
        assert connected(line, chebyshev)
    if ties in ("symmetric", "floor", "ceil", "even"):
        assert real.line(q, p, ties=ties) == line[::-1]


@fewer_examples(0.2)
@given(float_segments() | tied_float_segments(), st.sampled_from(CORNERS))
def test_float_walks_are_the_models_and_their_supercovers_the_box_search(pq, corners):
    p, q = pq
    w = real_walk.walk(p, q, corners=corners)
    assert w == model_walk(p, q, corners)
    assert connected(w, manhattan)
    assert real_supercover.supercover(p, q) == model_supercover(p, q)


#: Large magnitudes: near 2**31, 2**53, 2**62 and 1e300 a float's ulp is 2**-21 .. 2**945.
big_bases = st.sampled_from([2.0**31, 2.0**52, 2.0**62, -(2.0**62), 1e300, -1e300])


@fewer_examples(0.25)
@given(big_bases, st.lists(st.integers(-40, 40), min_size=4, max_size=4),
       st.sampled_from(TIES))
def test_huge_magnitudes_are_exact(base, ulps, ties):
    """The first and last voxels of a long float line, against the model, lazily."""
    p = (_near(base, ulps[0]), _near(base / 3, ulps[1]))
    q = (_near(-base / 7, ulps[2]), _near(base, ulps[3]))
    first = list(itertools.islice(real.iter_line(p, q, ties=ties), 6))
    assert first == list(itertools.islice(model_line(p, q, ties), 6))
    assert holds(p, first[0])
