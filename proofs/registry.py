"""Every lemma of voxline, in the order of issue 5's groups, and the quick subset.

Group 5b/5c (the fast span DDA's steps), 5d (its loops) and group 6 (the
paper's printed algorithm) live in :mod:`.fast`, :mod:`.spans_loop` and
:mod:`.paper`; the others in one module each.
"""

from __future__ import annotations

from . import (
    fast,
    kaufman,
    link,
    local,
    paper,
    real,
    real_symmetry,
    real_walk,
    reversal,
    spans,
    spans_loop,
    symmetry,
    voxel,
    world,
)
from .cvc5_forms import with_forms
from .lemma import Lemma
from .walk import LEMMAS as WALK_LEMMAS
from .walk_reference import LEMMAS as WALK_REFERENCE_LEMMAS

LEMMAS: tuple[Lemma, ...] = with_forms((
    *world.LEMMAS,
    *voxel.LEMMAS,
    *link.LEMMAS,
    *symmetry.LEMMAS,
    *reversal.LEMMAS,
    *local.LEMMAS,
    *spans.LEMMAS,
    *kaufman.LEMMAS,
    *fast.LEMMAS,
    *spans_loop.LEMMAS,
    *paper.LEMMAS,
    *WALK_LEMMAS,
    *WALK_REFERENCE_LEMMAS,
    *real.LEMMAS,
    *real_walk.LEMMAS,
    *real_symmetry.LEMMAS,
))

#: One lemma or two per group, a few seconds in all: what ``make run`` prints.
QUICK: tuple[str, ...] = (
    "world-symmetry",
    "world-middle",
    "world-reversal-symmetric",
    "frame-is-spec-symmetric",
    "symmetry",
    "symmetry-middle",
    "reversal-symmetric",
    "nearest-symmetric",
    "connected-symmetric",
    "spans-naive-symmetric",
    "spans-interior-symmetric",
    "kaufman-step-symmetric",
    "kaufman-induction-symmetric",
    "fast-span-step-symmetric",
    "fast-double-step",
    "fast-mirror-symmetric",
    "fast-loop-start-symmetric",
    "paper-not-nearest",
    "real-within-half-symmetric",
)

BY_NAME: dict[str, Lemma] = {lemma.name: lemma for lemma in LEMMAS}
if len(BY_NAME) != len(LEMMAS):
    raise RuntimeError("two lemmas share a name")
if not set(QUICK) <= set(BY_NAME):
    raise RuntimeError(f"QUICK names unknown lemmas: {sorted(set(QUICK) - set(BY_NAME))}")
