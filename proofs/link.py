"""Group 0: the frame transcription is the spec: ``frame_y == spec_y`` for every policy.

The lemmas of groups 3-5 read ``Y(i)`` through :func:`~voxline.proofs.model.frame_y`,
one division ``floor((2iv + u) / 2u)`` and the tie table in frame terms, which z3
decides quickly in the multi-step queries. These lemmas prove, unbounded, that
it equals :func:`~voxline.proofs.model.spec_y`, the spec's own
``numerator``/``rounded`` evaluated on the frame's axis (``p_k`` in {0, 1} for
``even``, 0 otherwise; reflected or not). With the lemmas ``translation-*``
(any ``p_k``) this carries every frame lemma to the spec's lines.
"""

from __future__ import annotations

import z3
from voxline.spec import TIES

from .lemma import Lemma, Query
from .model import SPEC, axis, frame, frame_y, spec_y


def link(policy: str, bound: int | None) -> Query:
    """Counterexamples to ``frame_y(i) == spec_y(i)``."""
    ax = axis()
    i = z3.Int("i")
    y_spec, def_spec = spec_y("spec", policy, i, ax)
    y_frame, def_frame = frame_y("frame", policy, i, ax)
    facts = [*frame(ax, bound), i >= 0, i <= ax.u, *def_spec, *def_frame]
    return Query(facts, y_spec == y_frame,
                 {"u": ax.u, "v": ax.v, "i": i, "reflected": ax.reflected, "p_odd": ax.p_odd,
                  "spec Y(i)": y_spec, "frame Y(i)": y_frame})


LEMMAS = tuple(
    Lemma(
        name=f"frame-is-spec-{p}", group="0 frame is spec",
        statement=f"{p} policy: the frame transcription frame_y(i) equals the spec's own "
        "functions read in the frame, s*(coordinate(a, a + s*v, i, u) - a), for every i",
        formula="forall u >= 1, 0 <= v <= u, 0 <= i <= u, reflected, p_odd: "
        "frame_y(i) = spec_y(i)",
        policy=p, expected="unsat", build=lambda bound, p=p: link(p, bound),
        world="spec_y reads the world coordinate of the axis from a to a + s*v; "
        "translation-* moves a anywhere.",
        ties_to=SPEC + "; against the frame transcription voxline.proofs.model.frame_y",
    )
    for p in TIES
)
