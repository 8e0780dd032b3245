"""An exact integer line that only accepts 32-bit coordinates, like much C code does.

Inside int32 it is the spec's ``symmetric`` line (computed with the spec's
own rule, in integers). Outside it raises ``OverflowError``, so
``voxline check python:examples/int32_line.py:line`` (domain int64) counts
every request beyond int32 as a failure, and ``--domain int32`` checks it
where it claims to work.
"""

LIMIT = 2**31 - 1


def line(p, q):
    """The symmetric nearest-voxel line from ``p`` to ``q``, for 32-bit inputs only."""
    for c in (*p, *q, *(b - a for a, b in zip(p, q, strict=True))):
        if not -LIMIT <= c <= LIMIT:
            raise OverflowError(f"coordinate {c} does not fit in 32 bits")
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    if n == 0:
        return [tuple(p)]
    return [tuple(_round(a, b, i, n) for a, b in zip(p, q, strict=True))
            for i in range(n + 1)]


def _round(a, b, i, n):
    """Round ``a + i * (b - a) / n``; a tie goes toward the nearer endpoint (down at i = n/2)."""
    lower, excess = divmod(n * a + i * (b - a), n)
    if 2 * excess != n:
        return lower + (2 * excess > n)
    if 2 * i == n:
        return lower
    toward = a if 2 * i < n else b
    return lower if toward <= lower else lower + 1
