"""Type stub of ``voxline.fast._native`` (the C99 kernels in ``_native.c``).

Layout: every kernel writes a line as a ``(D, n + 1)`` int32 block, row ``k``
holding coordinate ``k`` (D = 2 or 3). Coordinates must lie in int32; other
input raises ``ValueError``.

Checksum of :func:`workload`: line ``j`` (0-based) contributes
``(2j + 1) * sum_k (2k + 1) * S_k`` modulo 2**64, where row ``k``'s sum is
``S_k = sum_i (v[k, i] mod 2**32) xor (i * 0x9E3779B1 mod 2**32)`` modulo 2**32
(``xor`` is bitwise). Changing any single voxel changes its ``S_k``.
"""

from typing import Any

#: The kernel names, in this order.
KERNELS: tuple[str, ...]  # ("kaufman", "spans", "spans2", "floor", "auto", "lanes")
#: The tie policies the kernels accept (all of voxline.spec.TIES).
TIES: tuple[str, ...]

def fill(kernel: str, p: tuple[int, ...], q: tuple[int, ...], ties: str, out: Any) -> None:
    """Write the line from ``p`` to ``q`` into ``out``, a writable ``(D, n + 1)`` int32 buffer."""

def line(kernel: str, p: Any, q: Any, ties: Any, max_values: int, voxels: bool = False) -> Any:
    """The fast path of ``voxline.fast.line`` / ``indices``: a new int32 array, or ``None``.

    When ``p`` and ``q`` are tuples or lists of 2 or 3 Python ints (exact
    ``int``, no ``bool``) or one-dimensional ``numpy.ndarray`` / ``array.array``
    / ``memoryview`` of 2 or 3 signed int32 or int64 (exact types), all in
    int32, ``ties`` is a policy name and the line has at most ``max_values``
    coordinates (D * (n + 1)): the ``(D, n + 1)`` block made in C (NumPy's C
    API) and written by the kernel, or with ``voxels`` the same memory as the
    ``(n + 1, D)`` array ``voxline.line`` returns. Otherwise returns ``None``
    and raises nothing, so the caller validates the input the spec's way and
    raises the spec's errors.
    """

def entry(function: Any, kernel: str, max_values: int) -> Any:
    """``function`` (``voxline.fast.native.line``) with its common call taken in C.

    ``f(p, q)`` and ``f(p, q, ties=t)`` first try ``line(kernel, p, q, ties,
    max_values, True)``; every other call, and every call that returns ``None``
    there, goes to ``function`` with the same arguments. Attributes set on it
    (``functools.update_wrapper``) live in its ``__dict__``; it pickles by name.
    """

def lines(kernel: str, starts: Any, ends: Any, ties: Any, out: Any, threads: int,
          max_values: int) -> tuple[Any, Any] | None:
    """The fast path of ``voxline.fast.lines``: ``(voxels, offsets)``, or ``None``.

    Taken when ``starts`` and ``ends`` are ``numpy.ndarray`` (exact type) of one
    shape ``(m, D)``, m >= 1, D = 2 or 3, native int32 or int64 in any layout,
    every coordinate in int32, at most ``max_values`` coordinates out, and
    ``out`` is None or an int32/int64 array of the batch's size (the
    ``(D, total)`` block or the ``(total, D)`` voxels of a call). The inputs are
    copied before anything is checked; the lengths and offsets are computed in
    C from the copy. Otherwise returns ``None``, nothing raised, nothing written.
    """

def fill_many(
    kernel: str, starts: Any, ends: Any, offsets: Any, ties: str, out: Any
) -> None:
    """Write line ``j`` into columns ``offsets[j]:offsets[j + 1]`` of ``out`` (D, total).

    ``starts``, ``ends``: C-contiguous int64 ``(m, D)``; ``offsets``: int64
    ``(m + 1,)`` with ``offsets[j + 1] - offsets[j] == n_j + 1``. GIL released.
    """

def workload(kernel: str, starts: Any, ends: Any, ties: str = "symmetric") -> int:
    """Compute every line into one reusable buffer; return the checksum (module doc).

    ``starts``, ``ends``: C-contiguous int64 arrays of shape ``(m, 3)`` or
    ``(m, 2)``. The loop over lines runs in C with the GIL released. Equal
    checksums mean equal output (``floor`` writes different voxels by design).
    """

def build_info() -> dict[str, str]:
    """``{"compiler", "version", "cflags"}``: how this module was compiled."""
