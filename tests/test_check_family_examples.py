"""The traversal examples of examples/ under ``voxline check --family walk``: each gets its
verdict (a reduced run here; the full default runs and their times are in docs/traversal.md)."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from xml.etree import ElementTree

import pytest

from voxline import spec
from voxline.cli import main
from voxline.conformance import corner_search
from voxline.conformance.checker import Options
from voxline.conformance.domain import parse_domain
from voxline.conformance.family import FamilyCheck, traversal_target
from voxline.conformance.traversal_oracle import corner_kinds

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
SIZES = corner_search.Sizes(8, 6, 2)


def _run(target: str, dim: int, modes=("vectors", "ties"), sizes=SIZES, cube=None):
    options = Options(dim=dim, modes=modes, examples=20, max_length=64, timeout=30.0, cube=cube)
    return FamilyCheck(traversal_target(target, dim=dim, timeout=30.0), options, "walk",
                       "auto", sizes).run()


def _example(name: str):
    sys.path.insert(0, str(EXAMPLES))
    try:
        return __import__(name)
    finally:
        sys.path.remove(str(EXAMPLES))


@pytest.mark.parametrize(("name", "dim", "policy"), [
    ("aw_int", 3, "zyx"), ("aw_int", 2, "yxz"), ("walk4", 2, "xyz")])
def test_exact_walkers_conform_to_their_corner_order(name, dim, policy):
    r = _run(f"python:{EXAMPLES / name}.py:line", dim)
    assert r.verdict == "conforms", r.counterexample
    assert r.matching == [policy]
    assert r.cases["vectors"] and r.failed == 0


def test_the_vectors_hold_walks_longer_than_the_line_workers_cut():
    """So the verdicts above show the traversal worker's room: the line worker reads at
    most n + 1 + SLACK voxels of an answer."""
    from voxline.conformance.traversal_vectors import segments
    from voxline.conformance.worker import SLACK

    for dim in (2, 3):
        assert any(sum(abs(b - a) for a, b in zip(p, q, strict=True)) > max(
            abs(b - a) for a, b in zip(p, q, strict=True)) + SLACK + 1
            for p, q, _, _ in segments(dim))


@pytest.mark.parametrize("dim", [2, 3])
def test_the_float_walker_gets_a_real_smallest_counterexample(dim):
    r = _run(f"cmd:{sys.executable} {EXAMPLES / 'aw_float.py'}", dim, modes=("ties",))
    assert r.verdict == "nonconforming" and r.failed == 0
    zyx = "yxz" if dim == 2 else "zyx"  # its strict < comparisons: the later axis first
    m = r.mismatches[zyx]
    assert m is not None
    assert m.received == _example("aw_float").line(m.p, m.q)  # what the example really does
    assert m.expected == spec.walk(m.p, m.q, corners=zyx)
    assert corner_kinds(m.p, m.q) and m.defect.startswith("order at voxel")
    assert max(abs(c) for c in (*m.p, *m.q)) <= 8


def test_the_vectors_alone_catch_the_float_walker():
    from voxline.conformance.targets import FunctionTarget

    options = Options(dim=2, modes=("vectors",))
    r = FamilyCheck(FunctionTarget(_example("aw_float").line, "aw_float"), options, "walk",
                    "yxz").run()
    assert r.verdict == "nonconforming" and r.counterexample is not None
    assert r.counterexample.defect.startswith("order at voxel")


def test_a_line_check_of_a_walker_points_at_family_walk(capsys):
    code = main(["check", f"python:{EXAMPLES / 'walk6.py'}:line", "--family", "line", "--mode",
                 "exhaustive", "--cube", "1", "--quiet"])
    out = capsys.readouterr().out
    assert code == 1
    assert "answers are 6-connected traversals" in out and "--family walk" in out


def test_the_command_line_of_a_family_check(tmp_path, capsys):
    report, xml = tmp_path / "r.json", tmp_path / "r.xml"
    code = main(["check", f"python:{EXAMPLES / 'walk4.py'}:line", "--family", "walk", "--dim",
                 "2", "--mode", "vectors", "--quiet", "--json", str(report), "--junit", str(xml)])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "CONFORMS to walk corners=xyz (= xzy, zxy in 2D)" in out
    data = json.loads(report.read_text())
    assert data["verdict"] == "conforms" and data["matching_policies"] == ["xyz"]
    suite = ElementTree.parse(xml).getroot().find("testsuite")
    assert suite.get("failures") == "0"  # the two policies not followed are skipped
    assert len(suite.findall("testcase/skipped")) >= 2
    code = main(["check", f"python:{EXAMPLES / 'walk4.py'}:line", "--family", "walk", "--dim",
                 "2", "--mode", "vectors", "--quiet", "--corners", "yxz", "--junit", str(xml)])
    assert code == 1 and "DOES NOT CONFORM to walk corners=yxz" in capsys.readouterr().out
    failed = [c.get("name") for c in ElementTree.parse(xml).getroot().iter("testcase")
              if c.find("failure") is not None]
    assert failed == ["verdict", "walk corners=yxz (= yzx, zyx in 2D)"]


@pytest.mark.parametrize("argv", [
    ["--family", "walk", "--ties", "even", "spec"],
    ["--family", "walk", "--corners", "diagonal", "spec"],
    ["--family", "supercover", "--corners", "xyz", "spec"],
    ["--family", "auto", "--own"],
])
def test_family_usage_errors_exit_2(argv, capsys):
    assert main(["check", *argv]) == 2
    assert capsys.readouterr().err.strip()


CRASHER = """
import sys
from voxline import spec
for k, request in enumerate(sys.stdin):
    v = [int(t) for t in request.split()]
    p, q = tuple(v[:len(v) // 2]), tuple(v[len(v) // 2:])
    if sum(abs(b - a) for a, b in zip(p, q)) == 3:
        sys.exit(3)  # dies on every request of 3 moves
    print(" ".join(str(c) for w in spec.walk(p, q, corners="xzy") for c in w), flush=True)
"""


@pytest.mark.parametrize("cube", [1, pytest.param(None, marks=pytest.mark.full)])
def test_a_child_that_dies_on_some_requests_fails_them_and_is_restarted(tmp_path, cube):
    script = tmp_path / "crasher.py"
    script.write_text(CRASHER)
    r = _run(f"cmd:{sys.executable} {script}", 3, modes=("exhaustive",), cube=cube)
    assert r.verdict == "nonconforming" and r.failed
    assert all(sum(abs(b - a) for a, b in zip(f.p, f.q, strict=True)) == 3 for f in r.errors)
    assert r.compared["xzy"] > r.failed and r.mismatches["xzy"] is None  # the rest: xzy


def test_a_supercover_through_the_python_worker_comes_back_whole(capsys):
    code = main(["check", "python:voxline.spec:supercover", "--family", "supercover",
                 "--mode", "vectors", "--quiet"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "CONFORMS to supercover" in out


def test_family_auto_on_the_command_line(capsys):
    code = main(["check", "--family", "auto", f"python:{EXAMPLES / 'walk4.py'}:line", "--dim",
                 "2", "--mode", "exhaustive", "--cube", "1"])
    captured = capsys.readouterr()
    assert code == 0, captured.out
    assert "--family auto: walk" in captured.err
    assert "CONFORMS to walk corners=xyz" in captured.out


HANGER = """
import sys, time
from voxline import spec
for request in sys.stdin:
    v = [int(t) for t in request.split()]
    p, q = tuple(v[:len(v) // 2]), tuple(v[len(v) // 2:])
    if p != q and sum(abs(b - a) for a, b in zip(p, q)) == 4:
        time.sleep(60)  # a ray that never stops
    print(" ".join(str(c) for w in spec.walk(p, q, corners="yxz") for c in w), flush=True)
"""


def test_a_hanging_child_fails_its_requests_until_the_budget_is_spent(tmp_path):
    script = tmp_path / "hanger.py"
    script.write_text(HANGER)
    options = Options(dim=3, modes=("exhaustive",), cube=1, timeout=0.5, budget=1.5)
    target = traversal_target(f"cmd:{sys.executable} {script}", dim=3, timeout=0.5)
    r = FamilyCheck(target, options, "walk").run()
    assert r.verdict == "nonconforming" and r.failed >= 1
    assert "did not answer within" in r.errors[0].message
    assert "budget" in r.stopped
    assert sum(r.cases.values()) < 729  # what was not asked is not counted


def _dropping_walk(p, q, corners):
    """A walk missing its last voxel, for the --own table's failing row."""
    return spec.walk(p, q, corners=corners)[:-1] or [p]


def test_own_family_table_names_each_implementation_and_fails_a_broken_one(capsys, monkeypatch):
    from voxline.commands import _check_family

    assert main(["check", "--own", "--family", "walk", "--dim", "2", "--mode", "exhaustive",
                 "--quiet"]) == 0
    out = capsys.readouterr().out
    for name in ("spec", "reference", "fast"):
        assert f"  {name:<15}conforms       symmetric xyz yxz" in out
    monkeypatch.setattr(_check_family, "OWN_WALKS", {
        "spec": ("voxline.spec", "walk"),
        "dropping": ("tests.test_check_family_examples", "_dropping_walk")})
    assert main(["check", "--own", "--family", "walk", "--dim", "2", "--mode", "exhaustive",
                 "--quiet"]) == 1
    out = capsys.readouterr().out
    assert "  dropping       nonconforming  -" in out and "stops after" in out


WALK_C = r"""
#include <stdint.h>
/* Amanatides & Woo in integers (cross-multiplied, <= on ties: x first), 3D, the lib ABI. */
int64_t walk3(const int64_t p[3], const int64_t q[3], int64_t *out, int64_t capacity) {
    int64_t a[3], s[3], m[3] = {1, 1, 1}, v[3], n = 0, count = 1;
    for (int k = 0; k < 3; k++) {
        a[k] = q[k] > p[k] ? q[k] - p[k] : p[k] - q[k];
        s[k] = q[k] > p[k] ? 1 : -1;
        v[k] = p[k];
        n += a[k];
    }
    count += n;
    if (count > capacity) return count;
    for (int k = 0; k < 3; k++) out[k] = v[k];
    for (int64_t i = 1; i <= n; i++) {
        int best = -1;
        for (int k = 0; k < 3; k++) {
            if (a[k] == 0 || m[k] > 2 * a[k]) continue;
            if (best < 0 || (__int128)m[k] * a[best] < (__int128)m[best] * a[k]) best = k;
        }
        v[best] += s[best];
        m[best] += 2;
        for (int k = 0; k < 3; k++) out[3 * i + k] = v[k];
    }
    return count;
}
"""


def test_a_lib_traversal_gets_room_for_its_walk(tmp_path_factory):
    from tests.clib import shared_library

    lib = shared_library(tmp_path_factory, "walk3", WALK_C)
    r = _run(f"lib:{lib}:walk3", 3, modes=("vectors",))
    assert r.verdict == "conforms", r.counterexample or r.errors
    assert r.matching == ["xyz"]
    options = Options(dim=3, modes=("vectors",), domain=parse_domain("any"))
    wide = FamilyCheck(traversal_target(f"lib:{lib}:walk3", dim=3, timeout=30.0), options,
                       "walk").run()
    assert wide.verdict == "conforms" and "domain int64" in " ".join(wide.notes)
