"""voxline's own kernel ``lanes`` (fast/_kernels.h), and ``auto``, which uses it per axis.

``lanes`` computes each row of a line LANES steps at a time (4, 8 or 16 per
instruction set), so its edge cases are where the blocks fall: the partial last
block (every size from 1 to LANES - 1), the block that holds the middle step
(the symmetric rule's ``2j == n``), odd and even ``n`` (ties only for even),
both directions on every axis and both parities of the start (``even``).
The oracle is :mod:`tests.fast_closed_form` (checked against ``spec`` in
test_fast_exhaustive). Every test runs on every instruction set the CPU has.
"""

from __future__ import annotations

import os

import numpy as np
import pytest
from voxline.spec import TIES

from tests.conftest import THOROUGH
from tests.fast_closed_form import ClosedForm, closed_form
from tests.fast_paths import every_isa, native_module
from voxline import spec

KERNELS = ("lanes", "auto")
#: the cube of lines from the origin (the sanitizer run shrinks it)
RADIUS = int(os.environ.get("VOXLINE_EXHAUSTIVE_R", "40" if THOROUGH else "24"))
#: every length up to three blocks of the widest variant, and a little more
LONGEST = 3 * 16 + 3


@pytest.fixture(scope="module")
def native():
    return native_module()


def fill_many(native, kernel, starts, ends, offsets, ties):
    out = np.full((starts.shape[1], int(offsets[-1])), -9, np.int32)
    native.fill_many(kernel, starts, ends, offsets, ties, out, 1)
    return out.T


def every_slope(dim: int) -> tuple[np.ndarray, np.ndarray]:
    """Every line of 1..LONGEST steps with every minor move count and sign, from two bases of
    opposite parity, each also reversed."""
    deltas = []
    for n in range(1, LONGEST + 1):
        for e in range(-n, n + 1):
            deltas.append((n, e, (e * 5) // 7) if dim == 3 else (n, e))
            deltas.append((e, -n, n // 3) if dim == 3 else (e, -n))
    d = np.array(deltas, dtype=np.int64)
    bases = np.array([[7, -3, 12][:dim], [-2**31 + 60, 2**31 - 61, 0][:dim]], np.int64)
    starts = np.concatenate([np.tile(b, (len(d), 1)) for b in bases])
    ends = starts + np.tile(d, (len(bases), 1))
    return np.concatenate([starts, ends]), np.concatenate([ends, starts])


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("ties", TIES)
def test_every_slope_of_every_length_up_to_three_blocks(native, dim, ties):
    starts, ends = every_slope(dim)
    want, offsets = closed_form(starts, ends, ties)
    for isa in every_isa(native):
        for kernel in KERNELS:
            got = fill_many(native, kernel, starts, ends, offsets, ties)
            assert np.array_equal(got, want), (isa, kernel)


@pytest.mark.parametrize("ties", TIES)
def test_every_line_of_a_cube_from_the_origin(native, ties):
    axis = np.arange(-RADIUS, RADIUS + 1, dtype=np.int64)
    ends = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    starts = np.zeros_like(ends)
    form = ClosedForm(starts, ends)
    want = form.voxels(ties)
    for isa in every_isa(native):
        for kernel in KERNELS:
            got = fill_many(native, kernel, starts, ends, form.offsets, ties)
            assert np.array_equal(got, want), (isa, kernel)


@pytest.mark.parametrize("kernel", KERNELS)
def test_nothing_is_written_outside_the_block(native, kernel):
    """Guard cells on both sides of the (D, n + 1) block stay untouched, for every tail size."""
    for _ in every_isa(native):
        for m in range(LONGEST + 1):
            for d in ((m, m // 3, -(m // 2)), (-m, (2 * m) // 3), (m // 2, -m, m % 2)):
                dim, n = len(d), max(abs(c) for c in d)
                p = (5, -9, 2)[:dim]
                q = tuple(a + c for a, c in zip(p, d, strict=True))
                buf = np.full(dim * (n + 1) + 64, -5, np.int32)
                block = buf[32:32 + dim * (n + 1)]
                native.fill(kernel, p, q, "symmetric", block)
                assert (buf[:32] == -5).all() and (buf[-32:] == -5).all(), (n, q)
                assert [tuple(v) for v in block.reshape(dim, n + 1).T.tolist()] == \
                    spec.line(p, q)


@pytest.mark.parametrize("ties", TIES)
def test_auto_mixes_span_and_lane_axes_exactly(native, ties):
    """Long lines whose axes take different kernels under auto (long runs: spans; short: lanes)."""
    lines = [((0, 0, 0), (1000, 3, 700)), ((9, 9, 9), (9 - 777, 9 + 20, 9 - 400)),
             ((-4, 1), (-4 + 4096, 1 + 127)), ((1, 2, 3), (1 + 64, 2 + 2, 3 - 63)),
             ((0, 0, 0), (300, 150, 9))]
    for p, q in lines:
        want = spec.line(p, q, ties=ties)
        n = len(want) - 1
        for isa in every_isa(native):
            for kernel in KERNELS:
                out = np.full((len(p), n + 1), -7, np.int32)
                native.fill(kernel, p, q, ties, out)
                assert [tuple(v) for v in out.T.tolist()] == want, (isa, kernel, p, q)
