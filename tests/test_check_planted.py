"""Planted defects: the exact symmetric line broken on one class of requests is caught.

Two levels. By construction: the requests a default run sends without
adapting (vectors, bands, tie search, cube: everything but the fuzzer) hold,
for every planted defect at several sizes, shapes and bands, a request on which
the defect changes the answer, and a small one. End to end: a default run
(``Options()``: every mode, ``--ties auto``) of a planted target is not
certified, and its counterexample for ``symmetric`` is a request the defect
changed, small, and real. A default run takes minutes on a loaded 2-core
machine, so the end-to-end default runs (every plant, the exact line, the
float midpoint under ``--domain 2**28``) run only with ``VOXLINE_PLANTED=all``
(``make test-planted``); the default suite runs the construction tests and
end-to-end runs restricted to the modes that matter (and smaller lines).

The same for traversals (``--family walk``): a corner passed in another order
on one signed delta just past the corner search's old 3D bound (12) is asked by
the default search, never by the old one, and caught by a default family run.
"""

from __future__ import annotations

import itertools
import os

import pytest

from tests import planted
from voxline import spec
from voxline.conformance import bands, corner_search, coverage, ties, vectors
from voxline.conformance.checker import DEFAULT_CUBE, MAX_LENGTH, Check, Options, magnitude
from voxline.conformance.domain import DEFAULT, parse_domain
from voxline.conformance.family import FamilyCheck
from voxline.conformance.targets import FunctionTarget
from voxline.conformance.traversal_oracle import corner_kinds

ALL = os.environ.get("VOXLINE_PLANTED") == "all"

#: (dimension, plant, the largest n of a "small" counterexample)
PLANTS = [
    (2, planted.tie_on_one_shape("2D", (130, 1)), 130),
    (2, planted.tie_on_one_shape("2D", (194, 65)), 194),
    (2, planted.tie_on_one_shape("2D", (256, 127)), 256),
    (3, planted.tie_on_one_shape("planar xz", (130, 0, 3)), 130),
    (3, planted.tie_on_one_shape("planar yz", (250, 0, 25)), 250),
    (3, planted.tie_on_one_shape("planar xy", (256, 0, 1)), 256),
    (3, planted.wrong_voxel_solid(9), 9),
    (3, planted.wrong_voxel_solid(23), 23),
    (3, planted.wrong_voxel_solid(64), 64),
    (3, planted.first_tie_solid(10), 10),
    (3, planted.first_tie_solid(34), 34),
    (3, planted.first_tie_solid(64), 64),
    (3, planted.tie_on_one_shape("solid", (62, 17, 40)), 62),
    (3, planted.ties_in_plane("planar xz", 8), 16),
    (3, planted.ties_in_plane("planar yz", 8), 16),
    (3, planted.ties_in_plane("planar xz", 100), 108),
    (2, planted.one_band(34), 64),
    (3, planted.one_band(43), 64),
    (3, planted.one_band(50), 64),
    (3, planted.one_band(61), 64),
    (2, planted.one_band(17), 64),
]
slow = pytest.mark.skipif(not ALL, reason="a whole default run: VOXLINE_PLANTED=all")


def _cube(dim):
    side = range(-DEFAULT_CUBE[dim], DEFAULT_CUBE[dim] + 1)
    points = list(itertools.product(side, repeat=dim))
    return [(p, q) for p in points for q in points]


@pytest.fixture(scope="module")
def default_requests():
    """{dim: every request a default run sends without adapting (not the fuzzer)}."""
    found = {}
    for dim in (2, 3):
        asked = [(tuple(t["p"]), tuple(t["q"])) for _, t in vectors.valid_tests(dim)]
        asked += list(bands.requests(dim, DEFAULT, MAX_LENGTH))
        asked += list(ties.requests(dim, ties.DEFAULT_SIZES))
        asked += _cube(dim)
        found[dim] = [s for s in dict.fromkeys(asked) if DEFAULT.contains(*s)]
    return found


@pytest.mark.parametrize(("dim", "plant", "small"), PLANTS, ids=[p.name for _, p, _ in PLANTS])
def test_a_default_run_asks_a_request_that_each_planted_defect_changes(
        default_requests, dim, plant, small):
    hits = [s for s in default_requests[dim] if plant.hit(*s)]
    hits.sort(key=lambda s: (planted.steps(*s), magnitude(*s)))
    changed = next((s for s in hits if plant.differs(*s)), None)
    assert changed is not None, f"no request of a default run meets {plant.name}"
    assert planted.steps(*changed) <= small


def test_every_cell_of_the_default_requests_is_covered_by_construction(default_requests):
    for dim, asked in default_requests.items():
        table = coverage.Coverage(dim, coverage.top_band(DEFAULT), MAX_LENGTH)
        for p, q in asked:
            n = planted.steps(p, q)
            tie = any(ties.has_tie(abs(b - a), n) for a, b in zip(p, q, strict=True))
            table.count(p, q, answered=True, tie=tie, failed=False)
        assert table.uncovered() == [] and table.uncovered_lengths() == []
        assert table.top == 63 and len(list(table.rows())) == (64 if dim == 2 else 64 + 3 * 63)


def test_band_requests_reach_every_band_of_a_power_of_two_domain():
    domain = parse_domain("2**28")
    asked = list(bands.requests(3, domain, MAX_LENGTH))
    assert all(domain.contains(p, q) for p, q in asked)
    seen = {coverage.band(magnitude(p, q)) for p, q in asked}
    assert seen == set(range(29))
    top = [s for s in asked if 2**27 <= magnitude(*s) < 2**28]
    assert len(top) >= 40 and {coverage.shape_class(*s) for s in top} == set(
        coverage.CLASSES[3])


def _run(dim, target, **options):
    return Check(FunctionTarget(target, getattr(target, "name", "planted")),
                 Options(dim=dim, progress=False, **options)).run()


def _end_to_end(dim, plant, small, **options):
    r = _run(dim, plant, **options)
    assert r.verdict == "nonconforming" and "symmetric" not in r.matching
    m = r.mismatches["symmetric"]
    assert m is not None and plant.differs(m.p, m.q)
    assert m.expected == planted.exact(m.p, m.q) and m.received == plant(m.p, m.q)
    assert planted.steps(m.p, m.q) <= small
    return r


@slow
@pytest.mark.parametrize(("dim", "plant", "small"), PLANTS, ids=[p.name for _, p, _ in PLANTS])
def test_a_default_run_catches_the_planted_defect_with_a_small_counterexample(
        dim, plant, small):
    r = _end_to_end(dim, plant, small)
    if "wrong voxel" in plant.name:
        assert r.nearest.holds is False  # the moved voxel is farther than 1/2


def test_the_tie_search_reports_a_planted_solid_tie_with_its_small_counterexample():
    plant = planted.first_tie_solid(10)
    r = _end_to_end(3, plant, 10, modes=("ties",), tie_sizes=ties.Sizes(8, 10, 4))
    assert r.nearest.holds is True  # a flipped tie is still a nearest line


def test_the_band_mode_reports_a_planted_band_defect_with_a_small_counterexample():
    plant = planted.one_band(43)
    r = _end_to_end(2, plant, 64, modes=("bands",), max_length=64)
    assert coverage.band(magnitude(r.mismatches["symmetric"].p,
                                   r.mismatches["symmetric"].q)) == 43


@pytest.mark.parametrize("modes", [("vectors", "bands"), pytest.param(None, marks=slow)])
def test_the_exact_line_itself_is_certified_with_every_cell_covered(modes):
    r = _run(2, planted.exact, **({"modes": modes} if modes else {}))
    assert r.verdict == "conforms" and r.matching == ["symmetric"]
    assert r.coverage.uncovered() == [] and r.rechecked >= 200
    assert r.nondeterministic is None


def test_a_nondeterministic_target_gets_no_verdict_of_conformance():
    flaky = planted.Flaky()
    r = _run(2, flaky, modes=("vectors",))
    assert r.nondeterministic is not None and r.verdict == "nonconforming"
    assert r.matching == [] and r.rechecked >= 200
    found = r.nondeterministic
    assert found.first != found.second
    assert planted.exact(found.p, found.q) in (found.first, found.second)


@pytest.mark.parametrize("options", [{"modes": ("bands",), "max_length": 64},
                                     pytest.param({}, marks=slow)])
def test_a_float_midpoint_line_is_caught_under_domain_2_to_the_28(options):
    r = _run(3, planted.float_midpoint, domain=parse_domain("2**28"), **options)
    assert r.verdict == "nonconforming" and r.matching == []
    m = r.mismatches["symmetric"]
    assert m is not None and 2**26 <= magnitude(m.p, m.q) < 2**28
    assert planted.float_midpoint(m.p, m.q) == m.received != planted.exact(m.p, m.q)
    assert r.coverage.uncovered() == []
    policy, k, first = r.breaks()
    assert policy == "symmetric" and k >= 26 and first == magnitude(m.p, m.q)


# -- traversals: the corner search of ``voxline check --family walk`` -------------------
#: walk plants just past the old 3D bound of 12 (both classes were asked up to 12):
#: (plant, its class); each flips one corner on one signed delta, one orientation only
WALK_PLANTS = [
    (planted.WalkPlant((5, -13, 3)), "every axis moving, n = 13"),
    (planted.WalkPlant((-16, 9, 3)), "every axis moving, n = 16"),
    (planted.WalkPlant((0, -21, 11)), "planar yz, n = 21"),
    (planted.WalkPlant((40, 0, -24)), "planar xz, n = 40"),
    (planted.WalkPlant((9, 15, 27), every_orientation=True),
     "every axis moving, n = 27, any orientation"),
]
OLD_CORNER_SIZES = corner_search.Sizes(48, 12, 8, max_planar=12)


@pytest.fixture(scope="module")
def corner_requests():
    """The default corner search's 3D requests."""
    return list(corner_search.requests(3))


def _signed(top: int, dim: int):
    """Every delta with every component in ``[-top, top] - {0}``, with a corner."""
    side = [c for c in range(-top, top + 1) if c]
    return [d for d in itertools.product(side, repeat=dim) if corner_kinds((0,) * dim, d)]


def test_the_default_corner_search_asks_every_corner_shape_in_every_orientation(
        corner_requests):
    z = corner_search.DEFAULT_SIZES
    sent = {q for p, q in corner_requests if p == (0, 0, 0)}
    solid = _signed(z.max_3d, 3)
    assert set(solid) <= sent
    for still in range(3):  # each plane, both axis orders, every sign
        for a, b in _signed(z.planar + 1, 2):
            d = [a, b]
            d.insert(still, 0)
            assert (tuple(d) in sent) == (max(abs(a), abs(b)) <= z.planar), d
    assert z.max_3d >= 16 and z.planar >= 48


def test_beyond_it_every_3d_shape_is_asked_in_one_orientation_taken_in_turn(
        corner_requests):
    z = corner_search.DEFAULT_SIZES
    beyond = [q for p, q in corner_requests if p == (0, 0, 0) and 0 not in q
              and max(map(abs, q)) > z.max_3d]
    shapes = [tuple(sorted(map(abs, q))) for q in beyond]
    assert len(shapes) == len(set(shapes))  # one orientation each
    assert set(shapes) == {(a, b, c) for c in range(z.max_3d + 1, z.max_3d_one + 1)
                           for a in range(1, c + 1) for b in range(a, c + 1)
                           if corner_kinds((0, 0, 0), (a, b, c))}
    orientations = {(tuple(sorted(range(3), key=lambda k: (abs(q[k]), k))),
                     tuple(c > 0 for c in q)) for q in beyond}
    assert len(orientations) == 48 and z.max_3d_one >= 32


@pytest.mark.parametrize(("plant", "cls"), WALK_PLANTS, ids=[c for _, c in WALK_PLANTS])
def test_a_default_corner_search_asks_a_walk_plant_past_the_old_bound(
        corner_requests, plant, cls):
    asked = [s for s in corner_requests if plant.hit(*s)]
    assert any(plant.differs(*s) for s in asked), plant.name
    assert not any(plant.hit(*s) for s in corner_search.requests(3, OLD_CORNER_SIZES))


def _walk_run(plant, **options):
    target = FunctionTarget(plant, getattr(plant, "name", "exact walk"))
    return FamilyCheck(target, Options(dim=3, progress=False, **options), "walk", "auto").run()


@pytest.mark.parametrize(("plant", "cls"), WALK_PLANTS, ids=[c for _, c in WALK_PLANTS])
def test_the_corner_search_requests_that_meet_a_walk_plant_refute_it(
        corner_requests, plant, cls):
    check = FamilyCheck(FunctionTarget(plant, plant.name), Options(dim=3, modes=("ties",)),
                        "walk", "auto")
    check.evaluate_many([s for s in corner_requests if plant.hit(*s)], "ties")
    r = check.result
    m = r.mismatches["xyz"]
    assert m is not None and plant.hit(m.p, m.q) and m.received == plant(m.p, m.q)
    assert m.expected == spec.walk(m.p, m.q, corners="xyz") != m.received
    assert "order at voxel" in m.defect


@slow
@pytest.mark.parametrize(("plant", "cls"), WALK_PLANTS, ids=[c for _, c in WALK_PLANTS])
def test_a_default_family_run_catches_a_walk_plant_past_the_old_bound(plant, cls):
    r = _walk_run(plant)
    assert r.verdict == "nonconforming" and r.matching == []
    m = r.mismatches["xyz"]
    assert m is not None and plant.hit(m.p, m.q) and m.received == plant(m.p, m.q)
    assert m.expected == spec.walk(m.p, m.q, corners="xyz")
    assert r.cases["ties"] > 40000 and r.corner_search.startswith("every corner shape")


@slow
def test_a_default_family_run_of_the_exact_walk_conforms():
    r = _walk_run(planted.exact_walk)
    assert r.verdict == "conforms" and r.matching == ["xyz"]


def test_a_counterexample_found_on_a_long_line_is_shrunk_along_its_segment():
    plant = planted.one_band(17)  # the band mode meets it first on a line of n = 967
    r = _end_to_end(2, plant, 64, modes=("bands",))
    assert r.cases["shrink"] > 0
    m = r.mismatches["symmetric"]
    assert coverage.band(magnitude(m.p, m.q)) == 17 and planted.steps(m.p, m.q) == 2
