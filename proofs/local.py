"""Group 3: every voxel is nearest to the exact point, and consecutive voxels touch.

Claims, normalized frame, every policy: ``|Y(i) - i*v/u| <= 1/2`` (stated as
``|2u*Y(i) - 2i*v| <= u``) and ``Y(i+1) - Y(i)`` is 0 or 1.
"""

from __future__ import annotations

import z3
from voxline.spec import TIES

from .lemma import Lemma, Query
from .model import FRAME, axis, frame, frame_y


def nearest(policy: str, bound: int | None) -> Query:
    """Counterexamples to ``|2u*Y(i) - 2i*v| <= u``."""
    ax = axis()
    i = z3.Int("i")
    y, definition = frame_y("i", policy, i, ax)
    gap = 2 * ax.u * y - 2 * i * ax.v
    facts = [*frame(ax, bound), i >= 0, i <= ax.u, *definition]
    return Query(
        [*facts], z3.And(-ax.u <= gap, gap <= ax.u),
        {"u": ax.u, "v": ax.v, "i": i, "Y(i)": y},
    )


def connected(policy: str, bound: int | None) -> Query:
    """Counterexamples to ``Y(i+1) - Y(i) in {0, 1}``."""
    ax = axis()
    i = z3.Int("i")
    y0, def0 = frame_y("i", policy, i, ax)
    y1, def1 = frame_y("next", policy, i + 1, ax)
    facts = [*frame(ax, bound), i >= 0, i < ax.u, *def0, *def1]
    return Query(
        [*facts], z3.Or(y1 - y0 == 0, y1 - y0 == 1),
        {"u": ax.u, "v": ax.v, "i": i, "Y(i)": y0, "Y(i+1)": y1},
    )


WORLD = ("The world coordinate is p_k + s*Y(i) and the exact one p_k + s*i*v/u, so their "
         "distance is |Y(i) - i*v/u| and a world step is |Y(i+1) - Y(i)|, on every axis: "
         "each voxel is within 1/2 of the exact point per coordinate and the line is "
         "26-connected (the driving axis moves by exactly 1).")


def _lemmas(policy: str) -> tuple[Lemma, Lemma]:
    return (
        Lemma(
            name=f"nearest-{policy}",
            group="3 nearest and connected",
            statement=f"{policy} policy: Y(i) is within 1/2 of i*v/u",
            formula="forall 0 <= i <= u: |2u*Y(i) - 2i*v| <= u",
            policy=policy, expected="unsat",
            build=lambda bound: nearest(policy, bound), world=WORLD, ties_to=FRAME,
        ),
        Lemma(
            name=f"connected-{policy}",
            group="3 nearest and connected",
            statement=f"{policy} policy: Y(i+1) - Y(i) is 0 or 1",
            formula="forall 0 <= i < u: Y(i+1) - Y(i) in {0, 1}",
            policy=policy, expected="unsat",
            build=lambda bound: connected(policy, bound), world=WORLD, ties_to=FRAME,
        ),
    )


LEMMAS = tuple(lemma for policy in TIES for lemma in _lemmas(policy))
