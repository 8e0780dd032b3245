"""Group 6: the paper's printed algorithm (Figure 1) does not draw the nearest-voxel line.

What the query models of :mod:`voxline.reference.paper`. Figure 1's prologue
places span 1 unconditionally as the square span ``S = 0^m 1`` with
``m = u // v`` (``PutSpan(H)``; the loop writes spans 2 .. v-1 and the
prologue's back write is span ``v``, a different slot when ``v >= 2``). So the
paper's line keeps ``y = 0`` for its first ``m + 1`` voxels: its voxel ``m``
has ``y = 0``. The paper's domain is ``u >= v >= t >= 1`` with reduced slopes,
``gcd(u, v) == gcd(v, t) == 1``, stated here by Bezout identities.

Claim refuted: "the paper's voxel ``m`` is within 1/2 of the exact point", which
every nearest-voxel line satisfies (group 3), whatever its tie policy. ``sat``:
the model is a segment of the paper's own domain where it is not. The tests
run ``reference.paper.line`` and ``spec.line`` on the committed model.
"""

from __future__ import annotations

import z3

from .lemma import Lemma, Query
from .model import FRAME, Axis, frame, frame_y


def not_nearest(bound: int | None) -> Query:
    """A segment ``(0,0,0)-(u,v,t)`` of the paper's domain whose voxel ``m`` is not nearest."""
    u, v, t = z3.Int("u"), z3.Int("v"), z3.Int("t")
    ax = Axis(u, v, z3.BoolVal(False), z3.BoolVal(False))
    a, b, c, d = z3.Ints("bezout_a bezout_b bezout_c bezout_d")
    m = u / v  # SMT-LIB div: floor for v >= 1
    domain = [*frame(ax, bound), v >= 2, t >= 1, t <= v,
              a * u + b * v == 1, c * v + d * t == 1]
    paper_y = z3.IntVal(0)  # span 1 is S = 0^m 1: voxels 0..m keep y = 0
    spec_value, definition = frame_y("m", "symmetric", m, ax)
    within_half = z3.And(-u <= 2 * u * paper_y - 2 * m * v, 2 * u * paper_y - 2 * m * v <= u)
    return Query(
        [*domain, *definition], within_half,
        {"u": u, "v": v, "t": t, "m": m, "paper y at step m": paper_y,
         "spec Y(m), symmetric": spec_value},
    )


LEMMAS = (
    Lemma(
        name="paper-not-nearest",
        group="6 paper's algorithm",
        statement="REFUTED (kept as a record): the paper's printed Figure 1 draws the "
        "nearest-voxel line; its voxel m = u // v (still y = 0, the first span is "
        "S = 0^m 1) is within 1/2 of the exact point, on its own domain",
        formula="exists u >= v >= 2, v >= t >= 1, gcd(u,v) = gcd(v,t) = 1: |0 - m*v/u| > 1/2, "
        "m = floor(u/v)",
        policy="any (every nearest-voxel line is within 1/2)",
        expected="sat",
        build=not_nearest,
        world="The segment (0,0,0)-(u,v,t) is already in the normalized frame (driving "
        "axis x, u >= v >= t >= 0), so the model is a world counterexample as it stands.",
        ties_to="model of reference.paper's prologue (span 1 = S), against the " + FRAME
        + "; the tests run "
        "reference.paper.line and spec.line on the model",
    ),
)
