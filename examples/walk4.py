"""A 4-connected 2D line in the style of OpenCV's ``LINE_4``: one integer error term.

From pixel ``(x, y)`` the next pixel is ``(x + sx, y)`` or ``(x, y + sy)``:
whichever the line passes into first. With ``dx = |x1 - x0|``, ``dy = |y1 - y0|``
and ``i``, ``j`` the moves made so far, the line leaves the pixel through its x
side first iff ``(2i + 1) * dy < (2j + 1) * dx``, so one integer
``err = (2j + 1) * dx - (2i + 1) * dy`` decides each step: ``err > 0`` moves x
(then ``err -= 2 * dy``), ``err < 0`` moves y (``err += 2 * dx``), and
``err == 0``, the line through a pixel corner, moves x. ``dx + dy + 1`` pixels.

Exact integers; ``voxline check --family walk --dim 2`` says which corner
order it follows (x first: ``xyz``).
"""


def line(p, q):
    """The 4-connected pixels from ``p`` to ``q`` (2D only)."""
    if len(p) != 2 or len(q) != 2:
        raise ValueError(f"walk4 is 2D only: got {len(p)}D points")
    (x, y), (x1, y1) = p, q
    dx, dy = abs(x1 - x), abs(y1 - y)
    sx, sy = (1 if x1 > x else -1), (1 if y1 > y else -1)
    err = dx - dy
    out = [(x, y)]
    for _ in range(dx + dy):
        if err >= 0 and dx:  # a corner (err == 0) moves x first
            x += sx
            err -= 2 * dy
        else:
            y += sy
            err += 2 * dx
        out.append((x, y))
    return out
