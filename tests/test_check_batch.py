"""The checker's batch path (:mod:`voxline.conformance.truth`) judges as the exact oracle does.

A default run judges most answers in batches with voxline's C kernel; the spec
stays the judge here: every match the batch path reports is a line the spec
draws under that policy, on the requests of a default run and on answers
with one voxel changed, and whole checks give the same result (verdict,
counts, coverage table, counterexamples) with the batch path and without it.
"""

from __future__ import annotations

import dataclasses
import itertools
import random
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests import planted
from voxline import spec
from voxline.conformance import bands, ties, truth
from voxline.conformance.checker import MAX_LENGTH, Check, Options
from voxline.conformance.domain import DEFAULT, parse_domain
from voxline.conformance.targets import FunctionTarget

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
pytestmark = pytest.mark.skipif(not truth.available(), reason="no C kernel built here")


def _sample(dim: int, count: int) -> list[tuple[tuple[int, ...], tuple[int, ...]]]:
    """Requests a default run sends (ties, bands, the cube), eligible ones, sampled."""
    asked = list(itertools.islice(ties.requests(dim, ties.Sizes(64, 16, 16)), 0, None, 7))
    asked += [s for s in itertools.islice(bands.requests(dim, DEFAULT, MAX_LENGTH), 0, None, 5)
              if truth.eligible(*s)]
    asked += [(p, q) for p in itertools.product(range(-1, 2), repeat=dim)
              for q in itertools.product(range(-2, 3), repeat=dim)]
    rng = random.Random(17)
    return rng.sample(asked, min(count, len(asked)))


def _spoiled(line: list[tuple[int, ...]], rng: random.Random) -> list[tuple[int, ...]]:
    """``line`` with one voxel moved by one in one axis."""
    i, k = rng.randrange(len(line)), rng.randrange(len(line[0]))
    voxel = list(line[i])
    voxel[k] += rng.choice((1, -1))
    return [*line[:i], tuple(voxel), *line[i + 1:]]


@pytest.mark.parametrize("dim", [2, 3])
def test_batch_matches_are_the_spec_lines_and_nothing_else(dim):
    rng = random.Random(dim)
    requests = _sample(dim, 300)
    answers, wanted = [], []
    for p, q in requests:
        t = rng.choice(spec.TIES)
        line = spec.line(p, q, ties=t)
        if rng.random() < 0.5:
            line = _spoiled(line, rng)
        if rng.random() < 0.1:
            line = line[:-1] or line + line
        answers.append(np.array(line, dtype=np.int64))
        wanted.append([line == spec.line(p, q, ties=u) for u in spec.TIES])
    found = truth.matches(requests, answers)
    assert found.tolist() == wanted
    assert found.any() and not found.all()


def test_only_int32_requests_go_to_the_batch_path():
    top = truth.LIMIT
    assert truth.eligible((top, -top, 0), (0, 0, 0))
    assert not truth.eligible((top + 1, 0, 0), (0, 0, 0))
    assert not truth.eligible((0, 0), (0, -top - 1))


def test_answers_read_as_arrays_only_when_plainly_integers():
    assert truth.voxel_array([(0, 0), (1, 1)], 2).tolist() == [[0, 0], [1, 1]]
    assert truth.voxel_array(np.array([[0, 0, 0]], dtype=np.int16), 3).dtype == np.int64
    for bad in ([(0.0, 0.0)], [(True, False)], [(0, 0), (1,)], [], [(2**70, 0)],
                np.array([[0, 0]], dtype=np.uint64), iter([(0, 0)]), "00", [(0, 0, 0)]):
        assert truth.voxel_array(bad, 2) is None


def test_tie_flags_are_the_tie_search_s():
    requests = _sample(3, 400)
    assert truth.tied(requests) == [
        any(ties.has_tie(abs(b - a), max(abs(y - x) for x, y in zip(p, q, strict=True)))
            for a, b in zip(p, q, strict=True)) for p, q in requests]


def _summary(r):
    props = {k: (v.checked, v.violation and (v.violation.p, v.violation.q, v.violation.index))
             for k, v in r.properties.items()}
    mismatches = {t: m and (m.p, m.q, m.index, m.expected, m.received)
                  for t, m in r.mismatches.items()}
    cells = {k: dataclasses.astuple(v) for k, v in r.coverage.cells.items()}
    return (r.verdict, r.matching, dict(r.compared), dict(r.differing), r.nearest.checked,
            r.nearest.holds, props, mismatches, cells, dict(r.cases), r.received, r.rechecked,
            r.nondeterministic, r.failed)


SMALL = {"modes": ("ties", "exhaustive"), "tie_sizes": ties.Sizes(12, 6, 6), "cube": 1}


@pytest.mark.parametrize(("dim", "name", "target", "options"), [
    (3, "exact", planted.exact, SMALL),
    (3, "tie on solid n = 6", planted.first_tie_solid(6), SMALL),
    (3, "moved voxel", planted.wrong_voxel_solid(4), SMALL),
    (2, "band 20", planted.one_band(20), {"modes": ("bands",), "max_length": 32}),
    (3, "float midpoint", planted.float_midpoint, {"modes": ("bands",), "max_length": 16,
                                                   "domain": parse_domain("2**28")}),
])
def test_a_check_is_the_same_with_and_without_the_batch_path(dim, name, target, options):
    runs = [Check(FunctionTarget(target, name), Options(dim=dim, progress=False,
                                                        batch_truth=batch, **options)).run()
            for batch in (False, True)]
    assert _summary(runs[0]) == _summary(runs[1])
    assert sum(runs[1].cases.values()) > 400


def test_the_float_example_declines_what_a_double_cannot_hold():
    big = 2**1100
    requests = f"{big} 0 0 {big + 2} 1 0\n0 0 0 2 1 0\n"
    done = subprocess.run([sys.executable, str(EXAMPLES / "float_line.py")], input=requests,
                          capture_output=True, text=True, timeout=60, check=True)
    assert done.stdout.splitlines() == ["overflow", "0 0 0 1 0 0 2 1 0"]
