"""The span structure of the nearest-voxel line, and the span DDA's invariants.

Run lengths are read off ``spec.line`` (the truth), never off the code under
test. Facts pinned here (one minor axis, ``n`` steps, ``e`` moves, ``2 <= e < n``,
``symmetric`` policy):

- the first and the last span both have ``n // (2e) + 1`` voxels;
- every other span has ``floor(n/e)`` or ``ceil(n/e)`` voxels, except when
  ``n/e = k`` is an even integer: then exactly one middle span has ``k - 1``
  voxels: span ``e/2`` (the central one) for even ``e``; for odd ``e``, the
  span just after the midpoint voxel (``(e+1)/2``) when the axis runs up, just
  before it (``(e-1)/2``) when it runs down (the midpoint tie goes to the
  world's lower value);
- for ``e = 1`` the two spans have ``(n+1)/2`` voxels each (odd ``n``), or
  ``n/2 + 1`` then ``n/2`` (even ``n``, axis running up; reversed running down).
"""

from __future__ import annotations

import functools

import pytest
from hypothesis import given
from hypothesis import strategies as st
from voxline.fast import spans
from voxline.spec import TIES

from tests.conftest import THOROUGH
from tests.fast_paths import fast  # noqa: F401 - the fixture
from tests.invariants import runs
from voxline import spec


@functools.cache
def spec_runs(n: int, e: int, up: bool = True) -> list[int]:
    """Span lengths of the y axis of the spec line from (0, 0) to (n, +-e)."""
    return runs([v[1] for v in spec.line((0, 0), (n, e if up else -e))])


@pytest.mark.parametrize(
    ("n", "e", "up", "expected"),
    [
        (6, 3, True, [2, 2, 1, 2]),  # even n, odd e: midpoint tie; n/e = 2: one short span
        (6, 3, False, [2, 1, 2, 2]),  # the same running down: the short span moves before
        (4, 2, True, [2, 1, 2]),  # even n, even e, n/e = 2: the central span is short
        (8, 4, True, [2, 2, 1, 2, 2]),
        (10, 5, True, [2, 2, 2, 1, 2, 2]),
        (12, 3, True, [3, 4, 3, 3]),  # n/e = 4: a span of 4 - 1 = 3 after the midpoint
        (12, 4, True, [2, 3, 3, 3, 2]),  # n/e = 3 is odd: no tie at all, all regular
        (10, 3, True, [2, 4, 3, 2]),  # even n, odd e, n/e not an integer: midpoint tie, regular
        (7, 3, True, [2, 2, 2, 2]),  # odd n: no tie anywhere
        (9, 2, True, [3, 4, 3]),
        (6, 1, True, [4, 3]),
        (6, 1, False, [3, 4]),
        (7, 1, True, [4, 4]),
    ],
)
def test_pinned_span_lengths(n, e, up, expected):
    assert spec_runs(n, e, up) == expected
    c = spans.change_points(n, e, "symmetric", not up, 0)
    assert spans.run_lengths(n, c) == expected


@pytest.mark.parametrize("n", range(3, 150 if THOROUGH else 64))
def test_symmetric_span_lengths_follow_the_stated_rule(n):
    for e in range(2, n):
        k, exact = divmod(n, e)
        regular = {n // e, -(-n // e)}
        for up in (True, False):
            r = spec_runs(n, e, up)
            assert r[0] == r[-1] == n // (2 * e) + 1
            odd = [y for y in range(1, e) if r[y] not in regular]
            if exact == 0 and k % 2 == 0:
                short = e // 2 if e % 2 == 0 else (e + 1) // 2 if up else (e - 1) // 2
                assert odd == [short] and r[short] == k - 1, (n, e, up, r)
            else:
                assert odd == [], (n, e, up, r)


@pytest.mark.parametrize("n", range(2, 60))
def test_a_single_move_splits_the_line_at_the_middle(n):
    for up in (True, False):
        first = (n + 1) // 2 if n % 2 else n // 2 + (1 if up else 0)
        assert spec_runs(n, 1, up) == [first, n + 1 - first]


@pytest.mark.parametrize("ties", TIES)
@pytest.mark.parametrize("double", [True, False])
def test_change_points_give_the_spec_axis_for_every_policy(ties, double):
    for n in range(2, 41 if THOROUGH else 25):
        for e in range(1, n):
            for start, up in ((0, True), (1, True), (0, False), (-3, False)):
                s = 1 if up else -1
                want = [v[1] - start for v in spec.line((0, start), (n, start + s * e), ties=ties)]
                c = spans.change_points(n, e, ties, not up, start % 2, double=double)
                got = [sum(1 for cy in c if cy <= j) * s for j in range(n + 1)]
                assert got == want, (n, e, start, up, ties)


@given(st.integers(2, 10**12), st.data())
def test_span_step_keeps_invariant_s(n, data):
    e = data.draw(st.integers(1, n - 1))
    y = data.draw(st.integers(0, min(e - 1, 50)))
    inc = spans.increments(n, e)
    q, rem = spans.first_state(n, e)
    for _ in range(y):
        q, rem = spans.span_step(q, rem, inc.a, inc.b, inc.two_e)
    assert (q, rem) == divmod((2 * y + 1) * n, 2 * e)  # invariant S after y spans


@given(st.integers(2, 10**12), st.data())
def test_double_step_is_two_single_steps(n, data):
    e = data.draw(st.integers(1, n - 1))
    y = data.draw(st.integers(0, max(0, e - 3)))
    inc = spans.increments(n, e)
    q, rem = divmod((2 * y + 1) * n, 2 * e)
    q1, rem1 = spans.span_step(q, rem, inc.a, inc.b, inc.two_e)
    assert spans.double_step(q, rem, inc) == (q1, rem1, *spans.span_step(
        q1, rem1, inc.a, inc.b, inc.two_e))


@given(st.integers(2, 400), st.data(), st.sampled_from(TIES), st.booleans(), st.integers(0, 1))
def test_mirror_gives_the_mirrored_change_point(n, data, ties, reflected, parity):
    e = data.draw(st.integers(1, n - 1))
    y = data.draw(st.integers(0, e - 1))
    q, rem = divmod((2 * y + 1) * n, 2 * e)
    q2, rem2 = divmod((2 * (e - 1 - y) + 1) * n, 2 * e)  # computed directly, not mirrored

    def up(z: int) -> bool:
        return spans.tie_up(ties, z, e, reflected, parity)

    direct = spans.change_point(q2, rem2, up(e - 1 - y))
    here = spans.change_point(q, rem, up(y))
    assert spans.mirror(here, n, rem == 0, up(y), up(e - 1 - y)) == direct


def test_symmetric_ties_always_mirror_to_the_opposite_direction():
    for e in range(1, 60):
        for y in range(e // 2):
            for reflected in (False, True):
                assert spans.tie_up("symmetric", y, e, reflected, 0) is False
                assert spans.tie_up("symmetric", e - 1 - y, e, reflected, 0) is True


@pytest.mark.parametrize(("n", "e"), [(6, 3), (4, 2), (12, 3), (10, 3), (7, 3), (6, 1)])
@pytest.mark.parametrize("up", [True, False])
def test_fast_lines_have_the_middle_spans_of_the_spec(fast, n, e, up):  # noqa: F811
    for dim in (2, 3):
        p, q = (0,) * dim, (n, e if up else -e) + (1,) * (dim - 2)
        got = runs(fast.line(p, q)[:, 1].tolist())
        assert got == spec_runs(n, e, up)
