"""Targets that are the exact ``symmetric`` line except for one planted defect.

Each :class:`Plant` wraps the project's exact line (``voxline.line``; Kaufman's
DDA of ``voxline.reference`` past int64) and breaks it only on the requests its
``hit`` predicate names: a class of requests (a shape class, a line length, a
magnitude band), so a test can plant the same kind of defect at several sizes,
shapes and bands and see that the checker catches the kind, not one instance.
``float_midpoint`` is a float line of the kind real code ships (the 2D midpoint
decision in doubles, on absolute coordinates, per minor axis).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import voxline
from voxline import reference
from voxline.conformance import coverage

Point = tuple[int, ...]
Line = list[Point]


def exact(p: Point, q: Point) -> Line:
    """The spec's symmetric line, from an implementation the checker does not use."""
    if all(-(2**62) < c < 2**62 for c in (*p, *q)):
        return [tuple(v) for v in voxline.line(p, q).tolist()]
    return [tuple(v) for v in reference.line(p, q)]


def steps(p: Point, q: Point) -> int:
    return max(abs(b - a) for a, b in zip(p, q, strict=True))


def tie_steps(p: Point, q: Point) -> list[tuple[int, int]]:
    """Every (step, axis) where the exact point is half-way between two integers."""
    n = steps(p, q)
    return [(i, k) for i in range(1, n) for k, (a, b) in enumerate(zip(p, q, strict=True))
            if (2 * (n * a + i * (b - a))) % (2 * n) == n]


def flip_first_tie(p: Point, q: Point) -> Line:
    """The exact line with its first tie rounded to the other side (still nearest)."""
    line = exact(p, q)
    found = tie_steps(p, q)
    if not found:
        return line
    i, k = found[0]
    n = steps(p, q)
    voxel = list(line[i])
    twice = 2 * (n * p[k] + i * (q[k] - p[k]))  # 2n * c_k(i), an odd multiple of n
    voxel[k] = (twice + n) // (2 * n) if voxel[k] * 2 * n < twice else (twice - n) // (2 * n)
    line[i] = tuple(voxel)
    return line


def move_middle_voxel(p: Point, q: Point) -> Line:
    """The exact line with its middle voxel moved by one in a minor axis (not nearest)."""
    line = exact(p, q)
    n = steps(p, q)
    i = n // 2
    d = [b - a for a, b in zip(p, q, strict=True)]
    k = min((k for k in range(len(p)) if abs(d[k]) < n), default=0, key=lambda k: -abs(d[k]))
    voxel = list(line[i])
    exact_twice = 2 * (n * p[k] + i * d[k])
    voxel[k] += 1 if 2 * n * voxel[k] >= exact_twice else -1
    line[i] = tuple(voxel)
    return line


@dataclass(frozen=True)
class Plant:
    """A defect: ``wrong(p, q)`` is the answer where ``hit(p, q)``, else the exact line."""

    name: str
    hit: Callable[[Point, Point], bool]
    wrong: Callable[[Point, Point], Line]

    def __call__(self, p: Point, q: Point) -> Line:
        p, q = tuple(p), tuple(q)
        return self.wrong(p, q) if self.hit(p, q) else exact(p, q)

    def differs(self, p: Point, q: Point) -> bool:
        """Whether the planted defect changes the answer to this request."""
        return self.hit(p, q) and self.wrong(p, q) != exact(p, q)


def _shape(p: Point, q: Point) -> tuple[int, ...]:
    """(n, sorted minor deltas): the shape without its orientation."""
    d = sorted(abs(b - a) for a, b in zip(p, q, strict=True))
    return (d[-1], *d[:-1])


def tie_on_one_shape(cls: str, shape: tuple[int, ...]) -> Plant:
    """The first tie flipped on one tied shape of one class, in every orientation."""
    return Plant(f"tie flipped on {cls} shape {shape}",
                 lambda p, q: coverage.shape_class(p, q) == cls and _shape(p, q) == shape,
                 flip_first_tie)


def wrong_voxel_solid(n: int) -> Plant:
    """A voxel off the segment on every 3D line of ``n`` steps whose minor axes both move."""
    return Plant(f"wrong voxel on solid lines with n = {n}",
                 lambda p, q: coverage.shape_class(p, q) == "solid" and steps(p, q) == n,
                 move_middle_voxel)


def first_tie_solid(n: int) -> Plant:
    """The first tie flipped on every 3D line of ``n`` steps whose minor axes both move."""
    return Plant(f"first tie flipped on solid lines with n = {n}",
                 lambda p, q: coverage.shape_class(p, q) == "solid" and steps(p, q) == n,
                 flip_first_tie)


def ties_in_plane(cls: str, longer_than: int) -> Plant:
    """The first tie flipped on every line of one plane longer than ``longer_than``."""
    return Plant(f"ties wrong in {cls} with n > {longer_than}",
                 lambda p, q: coverage.shape_class(p, q) == cls and steps(p, q) > longer_than,
                 flip_first_tie)


def one_band(bits: int) -> Plant:
    """Wrong (first tie flipped, else the middle voxel moved) only when the largest
    |coordinate| has bit length ``bits``."""
    def wrong(p: Point, q: Point) -> Line:
        return flip_first_tie(p, q) if tie_steps(p, q) else move_middle_voxel(p, q)
    return Plant(f"wrong in magnitude band {bits}",
                 lambda p, q: steps(p, q) >= 2 and
                 coverage.band(max(abs(c) for c in (*p, *q))) == bits, wrong)


class Flaky:
    """Exact, except that every 5th call with a tie flips it: the same request can get
    two answers (a nondeterministic target)."""

    def __init__(self) -> None:
        self.calls = 0

    def __call__(self, p: Point, q: Point) -> Line:
        p, q = tuple(p), tuple(q)
        if steps(p, q) > 64 or not tie_steps(p, q):
            return exact(p, q)
        self.calls += 1
        return flip_first_tie(p, q) if self.calls % 5 == 0 else exact(p, q)


def float_midpoint(p: Point, q: Point) -> Line:
    """A midpoint line in doubles: per minor axis, the sign of the implicit line
    ``F(x, y) = dy * x - dx * y + (x1 * y0 - x0 * y1)`` at the midpoint decides the
    step, with absolute coordinates. Exact while the products fit a double (about
    |coord| < 2**26); a tie (F = 0) steps away from p's side after the middle, as
    the symmetric policy does."""
    p, q = tuple(p), tuple(q)
    n = steps(p, q)
    if n == 0:
        return [p]
    k0 = max(range(len(p)), key=lambda k: abs(q[k] - p[k]))
    s0 = 1 if q[k0] >= p[k0] else -1
    columns = []
    for k in range(len(p)):
        if k == k0:
            columns.append([p[k0] + s0 * i for i in range(n + 1)])
            continue
        x0, y0, x1, y1 = float(p[k0]), float(p[k]), float(q[k0]), float(q[k])
        s = 1 if q[k] >= p[k] else -1
        y, out = p[k], [p[k]]
        for i in range(1, n + 1):
            x = float(p[k0] + s0 * i)
            mid = y + 0.5 * s
            f = ((y1 - y0) * x - (x1 - x0) * mid + (x1 * y0 - x0 * y1)) * s0 * s
            if f > 0 or (f == 0 and (2 * i > n or (2 * i == n and s < 0))):
                y += s
            out.append(y)
        columns.append(out)
    return list(zip(*columns, strict=True))


def exact_walk(p: Point, q: Point) -> Line:
    """The spec's ``xyz`` walk, from voxline's C walk (the checker's oracle is Python)."""
    return [tuple(v) for v in voxline.walk(p, q, corners="xyz").tolist()]


def flip_first_corner(p: Point, q: Point) -> Line:
    """The ``xyz`` walk with the first two moves of its first corner chain swapped:
    the corner passed in another axis order (face-connected, in the supercover, the
    float Amanatides-Woo kind of error)."""
    walk = exact_walk(p, q)
    d = [b - a for a, b in zip(p, q, strict=True)]
    for i in range(1, len(walk) - 1):
        a, b, c = walk[i - 1], walk[i], walk[i + 1]
        if _is_corner_chain(p, d, a, b, c):
            swapped = tuple(x + (z - y) for x, y, z in zip(a, b, c, strict=True))
            return walk[:i] + [swapped] + walk[i + 1:]
    return walk


def _is_corner_chain(p: Point, d: list[int], a: Point, b: Point, c: Point) -> bool:
    """Whether the moves a -> b and b -> c cross their two half-integer planes at the
    same time (axis k's plane between a_k and b_k: ``t = (2 |b_k - p_k| - 1) / (2 |d_k|)``)."""
    j = next(k for k in range(len(p)) if a[k] != b[k])
    k = next(k for k in range(len(p)) if b[k] != c[k])
    if j == k:
        return False
    tj = (2 * abs(b[j] - p[j]) - 1, 2 * abs(d[j]))
    tk = (2 * abs(c[k] - p[k]) - 1, 2 * abs(d[k]))
    return tj[0] * tk[1] == tk[0] * tj[1]


@dataclass(frozen=True)
class WalkPlant:
    """The ``xyz`` walk with its first corner flipped on one signed delta ``d`` only (one
    shape in one orientation: the corner search must ask that very request), or with
    ``every_orientation`` on each of the 48 placements of its shape."""

    d: tuple[int, ...]
    every_orientation: bool = False

    @property
    def name(self) -> str:
        where = "every orientation of" if self.every_orientation else "d ="
        return f"first corner flipped on {where} {self.d}"

    def hit(self, p: Point, q: Point) -> bool:
        d = tuple(b - a for a, b in zip(p, q, strict=True))
        if self.every_orientation:
            return sorted(map(abs, d)) == sorted(map(abs, self.d))
        return d == self.d

    def __call__(self, p: Point, q: Point) -> Line:
        p, q = tuple(p), tuple(q)
        return flip_first_corner(p, q) if self.hit(p, q) else exact_walk(p, q)

    def differs(self, p: Point, q: Point) -> bool:
        return self.hit(p, q) and flip_first_corner(p, q) != exact_walk(p, q)
