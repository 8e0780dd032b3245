"""Hypothesis strategies for endpoints, shared by the test modules.

Segments are drawn in every octant, with small offsets (where ties, diagonals
and axis-aligned lines are common) around bases that range from 0 to far past
2**64, so every implementation sees both its easy and its large-number cases.
"""

from __future__ import annotations

from hypothesis import strategies as st
from voxline.spec import TIES

Point = tuple[int, ...]

policies = st.sampled_from(TIES)

#: Where a segment sits: the origin, small, near the 32/53/63/64-bit edges, huge.
bases = st.one_of(
    st.just(0),
    st.integers(-1000, 1000),
    st.sampled_from([2**31, 2**53, 2**62, 2**63, 2**64, 10**30]).flatmap(
        lambda b: st.integers(-b - 5, -b + 5) | st.integers(b - 5, b + 5)
    ),
    st.integers(-(2**70), 2**70),
)


def deltas(dim: int, max_len: int = 60) -> st.SearchStrategy[Point]:
    """Direction vectors ``q - p``: small, with a bias toward equal and zero components."""
    component = st.integers(-max_len, max_len)
    free = st.tuples(*[component] * dim)

    def shaped(v: Point) -> st.SearchStrategy[Point]:
        # copy one component onto another (|d_x| == |d_y|), or zero some out
        return st.sampled_from(
            [
                v,
                tuple(v[0] * (1 if k % 2 else -1) if k < 2 else c for k, c in enumerate(v)),
                tuple(c if k == 0 else 0 for k, c in enumerate(v)),
                tuple(v[0] // 2 if k == 1 else c for k, c in enumerate(v)),
            ]
        )

    return free.flatmap(shaped)


@st.composite
def segments(draw: st.DrawFn, dim: int | None = None, max_len: int = 60) -> tuple[Point, Point]:
    """A pair ``(p, q)`` of integer points of dimension ``dim`` (drawn 1..4 if None)."""
    d = dim if dim is not None else draw(st.integers(1, 4))
    base = draw(bases)
    p = tuple(base + draw(st.integers(-3, 3)) for _ in range(d))
    delta = draw(deltas(d, max_len))
    return p, tuple(a + b for a, b in zip(p, delta, strict=True))
