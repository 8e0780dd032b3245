"""The traversal checker (``voxline check --family walk|supercover``): its oracle, its
corner analysis, and the verdicts it gives honest and hostile targets."""

from __future__ import annotations

import itertools
import random

import pytest
from voxline.spec.crossings import iter_corners

from voxline import reference, spec
from voxline.conformance import corner_search, family_report
from voxline.conformance.checker import Options
from voxline.conformance.domain import parse_domain
from voxline.conformance.family import FamilyCheck, room
from voxline.conformance.targets import FunctionTarget
from voxline.conformance.traversal_oracle import corner_kinds, policies_for, walks_of

SMALL = corner_search.Sizes(6, 3, 3)


def _cube(radius: int, dim: int):
    side = range(-radius, radius + 1)
    return [(p, q) for p in itertools.product(side, repeat=dim)
            for q in itertools.product(side, repeat=dim)]


# --- the oracle -------------------------------------------------------------------------
@pytest.mark.parametrize("dim, radius", [(2, 2), (3, 1)])
def test_the_oracle_is_the_spec_walk_for_every_policy_on_a_cube(dim, radius):
    for p, q in _cube(radius, dim):
        got = walks_of(p, q, spec.CORNERS)
        for c in spec.CORNERS:
            assert got[c] == spec.walk(p, q, corners=c), (p, q, c)


def test_the_oracle_is_the_reference_walk_on_large_and_corner_rich_segments():
    rng = random.Random(19)
    for _ in range(60):
        dim = rng.choice((2, 3))
        p = tuple(rng.choice((1, -1)) * rng.randrange(2**rng.randrange(70)) for _ in range(dim))
        m = rng.choice((1, 3, 5, 7))
        d = tuple(m * rng.choice((1, -1)) * rng.choice((0, 1, 3, 5, 2, 6)) for _ in range(dim))
        q = tuple(a + b for a, b in zip(p, d, strict=True))
        got = walks_of(p, q, spec.CORNERS)
        for c in spec.CORNERS:
            assert got[c] == reference.walk(p, q, corners=c), (p, q, c)


def _brute_kinds(d):
    found = set()
    for (num, den), axes in iter_corners((0,) * len(d), d):
        if len(axes) == 2:
            found.add("Edge")
        if len(axes) >= 3:
            found.add("Vertex")
        if len(axes) >= 2 and 2 * num == den:
            found.add("Midpoint")
    return found


@pytest.mark.parametrize("dim, top", [(2, 24), (3, 10)])
def test_corner_kinds_in_closed_form_are_the_crossings(dim, top):
    for d in itertools.product(range(top + 1), repeat=dim):
        assert corner_kinds((0,) * dim, d) == _brute_kinds(d), d
        signed = tuple(-c for c in d)
        assert corner_kinds((5,) * dim, tuple(5 + c for c in signed)) == _brute_kinds(d), d


def test_the_answer_room_holds_the_largest_supercover():
    for dim, radius in ((2, 2), (3, 1)):
        for p, q in _cube(radius, dim):
            assert len(spec.supercover(p, q)) <= room(p, q)
    assert len(spec.supercover((0, 0, 0), (5, 5, 5))) == room((0, 0, 0), (5, 5, 5))


def test_the_corner_search_sends_every_corner_shape_in_every_orientation():
    sent = set(corner_search.requests(2, corner_search.Sizes(8, 2, 0)))
    for a, b in itertools.product(range(-8, 9), repeat=2):
        if corner_kinds((0, 0), (a, b)):
            assert ((0, 0), (a, b)) in sent, (a, b)
    assert all(corner_kinds(p, q) for p, q in sent)


def test_band_requests_have_corners_in_every_band_inside_the_domain():
    for name, top in (("int32", 31), ("int64", 63)):
        domain = parse_domain(name)
        got = list(corner_search.band_requests(3, domain))
        bands = {(max(abs(c) for c in (*p, *q))).bit_length() for p, q in got}
        assert bands == set(range(1, top + 1))
        assert all(domain.contains(p, q) and corner_kinds(p, q) for p, q in got)


def test_the_report_states_the_corner_search_bound_per_shape_class():
    r = _check(spec.walk, modes=("ties",))
    line = next(x for x in family_report.text(r).splitlines() if x.startswith("corners "))
    assert "max |d_k| <= 3 with all three axes moving, <= 6 planar" in line
    assert family_report.as_json(r)["corner_search"] == line.removeprefix("corners").strip()
    assert r.cases["ties"] == len(set(corner_search.requests(3, SMALL)))
    two = _check(spec.walk, modes=("ties",), dim=2)
    assert "max |d_k| <= 6," in two.corner_search
    assert _check(spec.walk, modes=("exhaustive",)).corner_search == ""


# --- verdicts ----------------------------------------------------------------------------
def _check(func, *, family="walk", corners="auto", dim=3, modes=("ties", "exhaustive"),
           cube=1, sizes=SMALL):
    options = Options(dim=dim, modes=modes, cube=cube, examples=30, max_length=64)
    return FamilyCheck(FunctionTarget(func, "target"), options, family, corners, sizes).run()


@pytest.mark.parametrize("policy", spec.CORNERS)
def test_each_policy_of_the_spec_is_named_and_only_it(policy):
    r = _check(lambda p, q: spec.walk(p, q, corners=policy))
    assert r.verdict == "conforms"
    assert r.matching == [policy]
    assert family_report.verdict_text(r).startswith(f"CONFORMS to walk corners={policy} ")


def test_in_2d_the_names_of_one_order_are_one_policy():
    r = _check(lambda p, q: spec.walk(p, q, corners="zyx"), dim=2, cube=2)
    assert r.scope == policies_for(2) and r.matching == ["yxz"]
    assert "CONFORMS to walk corners=yxz (= yzx, zyx in 2D)" in family_report.text(r)
    asked = _check(lambda p, q: spec.walk(p, q, corners="zyx"), dim=2, cube=2, corners="yzx")
    assert asked.verdict == "conforms" and asked.scope == ("yxz",)


def test_a_policy_asked_for_that_the_target_does_not_follow_is_refuted_smallest_first():
    r = _check(lambda p, q: spec.walk(p, q, corners="xyz"), corners="zyx")
    assert r.verdict == "nonconforming"
    m = r.counterexample
    assert m is not None and m.policy == "zyx"
    assert max(abs(c) for c in (*m.p, *m.q)) == 1 and sum(
        abs(b - a) for a, b in zip(m.p, m.q, strict=True)) == 2  # one edge, smallest
    assert m.expected == spec.walk(m.p, m.q, corners="zyx") and m.received != m.expected
    assert "order at voxel 1" in m.defect


def test_the_supercover_conforms_and_the_walk_does_not_cover_it():
    assert _check(spec.supercover, family="supercover").verdict == "conforms"
    r = _check(spec.walk, family="supercover")
    assert r.verdict == "nonconforming" and "misses" in r.counterexample.defect


def _skip_corner(p, q):
    """The xyz walk with the first corner voxel left out (a diagonal move)."""
    walk = spec.walk(p, q, corners="xyz")
    made = 0  # the moves before the corner
    for _, axes in iter_corners(p, q):
        if len(axes) > 1:
            return walk[: made + 1] + walk[made + 2:]
        made += 1
    return walk


def _drop_last(p, q):
    return spec.walk(p, q, corners="xyz")[:-1] or [p]


def _repeat_first(p, q):
    walk = spec.walk(p, q, corners="xyz")
    return walk[:1] + walk


def _overshoot(p, q):
    """One face move past ``q``, in the direction of the last move."""
    walk = spec.walk(p, q, corners="xyz")
    if len(walk) < 2:
        return walk
    return [*walk, tuple(2 * b - a for a, b in zip(walk[-2], walk[-1], strict=True))]


def _beside_p(p, q):
    return [tuple(c + 1 for c in p), *spec.walk(p, q)[1:]]


HOSTILE = {
    "drops the last voxel": (_drop_last, "stops after"),
    "repeats a voxel": (_repeat_first, "repeats voxel"),
    "skips a corner voxel": (_skip_corner, "skips the corner voxel"),
    "overshoots past q": (_overshoot, "past q"),
    "starts beside p": (_beside_p, "starts at"),
}


@pytest.mark.parametrize("name", HOSTILE)
def test_hostile_walks_get_no_verdict_and_their_defect_named(name):
    func, defect = HOSTILE[name]
    r = _check(func)
    assert r.verdict == "nonconforming", name
    assert r.matching == []
    m = r.counterexample
    assert m is not None and defect in m.defect, (name, m.defect)
    assert m.received == func(m.p, m.q) and m.expected == spec.walk(m.p, m.q, corners=m.policy)


def test_a_nondeterministic_target_is_named_so():
    seen: dict = {}

    def flips(p, q):
        seen[(p, q)] = seen.get((p, q), 0) + 1
        return spec.walk(p, q, corners="xyz" if seen[(p, q)] == 1 else "zyx")

    r = _check(flips)
    assert r.nondeterministic is not None and r.verdict == "nonconforming"
    assert r.compared["xyz"] and r.mismatches["xyz"] is None  # every first answer was xyz
    assert "NONDETERMINISTIC" in family_report.verdict_text(r)


def test_a_target_that_raises_fails_the_requests_it_raises_on():
    def partial(p, q):
        if sum(abs(b - a) for a, b in zip(p, q, strict=True)) == 3:
            raise RuntimeError("no")
        return spec.walk(p, q, corners="xyz")

    r = _check(partial)
    assert r.verdict == "nonconforming" and r.failed
    assert "raised RuntimeError" in family_report.text(r)


def test_the_report_and_json_carry_the_counterexample():
    r = _check(lambda p, q: spec.walk(p, q, corners="xyz"), corners="symmetric")
    text = family_report.text(r)
    assert "DOES NOT CONFORM to walk corners=symmetric" in text and "defect" in text
    data = family_report.as_json(r)
    assert data["verdict"] == "nonconforming" and data["family"] == "walk"
    assert data["counterexample"]["policy"] == "symmetric"
    assert data["properties"]["face-connected"]["holds"] is True


def test_assert_conforms_with_family():
    from voxline.testing import assert_conforms

    assert_conforms(lambda p, q: spec.walk(p, q, corners="yzx"), family="walk", corners="yzx",
                    examples=10, tie_search=8)
    with pytest.raises(AssertionError, match="smallest counterexample found for walk"):
        assert_conforms(_skip_corner, family="walk", corners="xyz", examples=10, tie_search=8)
    with pytest.raises(ValueError, match="family must be one of"):
        assert_conforms(spec.walk, family="walks")


def test_family_auto_tells_the_family_from_the_answer_lengths():
    from voxline.conformance.family_detect import detect, probes

    for dim in (2, 3):
        assert probes(dim) and all(len(set(_lengths(p, q).values())) == 3 for p, q in probes(dim))
        for func, family in ((spec.line, "line"), (spec.walk, "walk"),
                             (spec.supercover, "supercover"),
                             (lambda p, q: spec.walk(p, q, corners="zyx")[:-1], "line")):
            assert detect(FunctionTarget(func, "t"), dim)[0] == family, (func, dim)

    def broken(p, q):
        raise RuntimeError("no")

    family, why = detect(FunctionTarget(broken, "t"), 3)
    assert family == "line" and "no answer" in why


def _lengths(p, q):
    from voxline.conformance.family_detect import lengths

    return lengths(p, q)
