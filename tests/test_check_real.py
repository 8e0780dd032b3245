"""``voxline check --endpoints float64``: the float protocol, the requests, the verdicts.

Reduced runs (a few modes, small sizes) keep this file's CPU low; the full default
runs of the examples and their times are in docs/conformance.md ("Float endpoints").
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from voxline.spec import TIES, real

from voxline import spec
from voxline.cli import main
from voxline.conformance import real_oracle, real_protocol, real_requests
from voxline.conformance.checker import Options
from voxline.conformance.real_check import RealCheck, has_half, real_target, simpler, size

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
PLANTED = Path(__file__).resolve().parent / "real_planted.py"


def _run(target: str, *, dim: int = 3, modes=("vectors", "exhaustive"), family="line",
         policy="auto", fmt="repr", exact_oracle=False, cube=0):
    options = Options(dim=dim, modes=modes, examples=30, max_length=64, timeout=30.0,
                      cube=cube)
    made = real_target(target, dim=dim, timeout=30.0, float_format=fmt)
    return RealCheck(made, options, family, policy, exact_oracle=exact_oracle).run()


# -- the protocol ------------------------------------------------------------------
SPECIAL = (0.1, -0.0, 5e-324, 2.2250738585072014e-308, 1e300, -2.5, 2.0**53 + 2, 0.5)


@pytest.mark.parametrize("fmt", real_protocol.FORMATS)
def test_a_request_reads_back_as_the_very_same_floats(fmt):
    p, q = SPECIAL[:3], SPECIAL[3:6]
    line = real_protocol.request_line(p, q, fmt)
    back = real_protocol.parse_request(line)
    assert back == (p, q)
    assert all(math.copysign(1, c) == 1 for c in back[0][1:2])  # -0.0 is sent as 0
    assert b"-0" not in line.split()[1]


def test_the_two_formats_are_repr_and_c99_hex():
    assert real_protocol.request_line((0.1, 2.0), (1e300, 5e-324)) == b"0.1 2.0 1e+300 5e-324\n"
    assert real_protocol.request_line((0.1,), (2.0,), "hex") == (
        b"0x1.999999999999ap-4 0x1.0000000000000p+1\n")


def test_a_nan_or_infinity_is_never_sent_nor_read():
    with pytest.raises(ValueError, match="finite"):
        real_protocol.request_line((math.nan,), (0.0,))
    with pytest.raises(ValueError, match="finite"):
        real_protocol.parse_request(b"inf 0")
    with pytest.raises(ValueError, match="--float-format must be one of repr, hex"):
        real_protocol.as_format("decimal")


def test_room_holds_every_family_answer():
    for p, q in list(real_requests.vectors(2)) + list(real_requests.vectors(3)):
        if real_requests.steps(p, q) > 64:
            continue
        n = real_protocol.room(p, q)
        assert len(real.line(p, q)) <= n
        assert len(spec.real_walk.walk(p, q)) <= n
        assert len(spec.real_supercover.supercover(p, q)) <= n


# -- the requests ------------------------------------------------------------------
def test_every_request_is_finite_floats_without_negative_zero():
    for dim in (2, 3):
        for s in (*real_requests.bands(dim, 2**13), *real_requests.fuzz(dim, 2**13, 20)):
            for c in (*s[0], *s[1]):
                assert type(c) is float and math.isfinite(c)
                assert not (c == 0 and math.copysign(1, c) < 0)
            assert real_requests.steps(*s) <= 2**13


def test_the_bands_reach_every_magnitude_group_and_class_that_exists():
    for dim in (2, 3):
        cells = {(real_requests.group_of(*s), real_requests.shape_class(*s))
                 for s in real_requests.bands(dim, 2**13)}
        from voxline.conformance.coverage import CLASSES

        wanted = {(g, c) for g, _lo, _hi in real_requests.GROUPS[1:] for c in CLASSES[dim]
                  if real_requests.buildable(g, c, dim, 2**13)}
        assert wanted <= cells, sorted(wanted - cells)
        assert any(real_requests.group_of(*s) == "subnormal" for s in real_requests.bands(dim, 64))


def test_the_batch_oracle_is_the_spec_on_every_request_kind():
    """voxline.lines on float arrays (the checker's default) against spec.real*, exactly."""
    import random

    rng = random.Random(5)
    kinds = [list(real_requests.vectors(3)), list(real_requests.bands(3, 64)),
             list(real_requests.ties(3, 64)), list(real_requests.fuzz(3, 64, 10))]
    sample = [s for kind in kinds for s in rng.sample(kind, min(60, len(kind)))]
    for family in ("line", "walk"):
        scope = real_oracle.scope_of(family, 3)
        assert (real_oracle.expected(family, scope, sample)
                == real_oracle.expected(family, scope, sample, exact=True))


def test_integer_valued_requests_are_judged_by_the_integer_line():
    """spec.real on integer-valued floats is spec.line: the verdicts on them are today's."""
    cube = list(dict.fromkeys(s for s in real_requests.exhaustive(2, 1)
                              if real_requests.integer_valued(*s)))
    assert len(cube) == 9**2
    for (p, q), want in zip(cube, real_oracle.expected("line", TIES, cube), strict=True):
        ip, iq = tuple(map(int, p)), tuple(map(int, q))
        assert want == {t: spec.line(ip, iq, ties=t) for t in TIES}


def test_the_shrinker_only_proposes_exact_simpler_floats():
    p, q = (17.3, -6.25, 0.1), (19.9, -1.0, 5.5)
    for a, b in simpler(p, q):
        assert all(type(c) is float for c in (*a, *b))
    assert min(size(*s) for s in simpler(p, q)) < size(p, q)


# -- verdicts ----------------------------------------------------------------------
def test_the_exact_example_conforms_to_symmetric_only():
    r = _run(f"python:{EXAMPLES / 'real_exact.py'}:line", modes=("vectors", "bands", "ties",
                                                                    "exhaustive"))
    assert r.verdict == "conforms" and r.matching == ["symmetric"], r.counterexample
    assert r.failed == 0 and r.cases["bands"] > 300 and r.rechecked
    assert not r.uncovered()
    assert r.integer_compared and r.integer_matching == ["symmetric"]
    assert r.mismatches["floor"] is not None  # the others are told apart


def test_the_exact_example_conforms_in_hex_through_cmd_too(capsys):
    target = f"cmd:{sys.executable} {EXAMPLES / 'real_exact.py'}"
    status = main(["check", target, "--endpoints", "float64", "--float-format", "hex",
                   "--mode", "vectors,exhaustive", "--cube", "0", "--ties", "symmetric",
                   "--quiet"])
    out = capsys.readouterr().out
    assert status == 0, out
    assert "CONFORMS to symmetric (float64 endpoints" in out
    assert "requests as hex" in out


def test_the_walk_and_supercover_of_the_exact_example_conform():
    r = _run(f"python:{EXAMPLES / 'real_exact.py'}:walk", family="walk", policy="symmetric")
    assert r.verdict == "conforms", r.counterexample
    r = _run(f"python:{EXAMPLES / 'real_exact.py'}:supercover", family="supercover", dim=2)
    assert r.verdict == "conforms", r.counterexample


def test_a_float_amanatides_woo_does_not_conform_with_a_small_counterexample(capsys,
                                                                             tmp_path):
    report = tmp_path / "aw.json"
    status = main(["check", f"python:{EXAMPLES / 'aw_real.py'}:walk", "--endpoints",
                   "float64", "--family", "walk", "--mode", "ties", "--quiet",
                   "--json", str(report)])
    out = capsys.readouterr().out
    assert status == 1, out
    assert "DOES NOT CONFORM to any corner policy" in out
    data = json.loads(report.read_text())

    def floats(found, key):
        return tuple(float.fromhex(c) for c in found[key])

    m = data["counterexample"]
    p, q = floats(m, "pHex"), floats(m, "qHex")
    assert max(abs(c) for c in (*p, *q)) <= 1
    want = spec.real_walk.walk(p, q, corners=m["policy"])
    assert [tuple(v) for v in m["expected"]] == want != [tuple(v) for v in m["received"]]
    off = data["policies"]["xyz"]["off_face_counterexample"]  # at a near-tie, off the faces
    p, q = floats(off, "pHex"), floats(off, "qHex")
    assert not has_half(p, q)
    want = spec.real_walk.walk(p, q, corners="xyz")
    assert [tuple(v) for v in off["expected"]] == want != [tuple(v) for v in off["received"]]


def test_skimage_line_nd_on_floats_does_not_conform():
    pytest.importorskip("skimage", reason="scikit-image is the optional 'bench' extra")
    r = _run(f"python:{EXAMPLES / 'skimage_line.py'}:line", modes=("vectors", "ties"))
    assert r.verdict == "nonconforming" and not r.matching
    m = r.counterexample
    assert m is not None and max(abs(c) for c in (*m.p, *m.q)) <= 1
    assert m.expected == real.line(m.p, m.q, ties=m.policy) != m.received


def test_a_float_formula_line_fails_and_is_shrunk_to_small_coordinates():
    r = _run(f"python:{PLANTED}:float_line", modes=("vectors", "fuzz"), policy="symmetric")
    assert r.verdict == "nonconforming"
    m = r.mismatches["symmetric"]
    assert m is not None and m.expected == real.line(m.p, m.q) != m.received
    assert r.cases["shrink"] and max(abs(c) for c in (*m.p, *m.q)) <= 64


def test_code_for_integers_matches_on_the_integer_valued_requests_only():
    r = _run(f"python:{PLANTED}:integer_only", modes=("exhaustive",), cube=2, dim=2)
    assert r.verdict == "nonconforming"
    assert r.integer_compared == 25**2 and r.integer_matching == ["symmetric"]


def test_the_near_ties_find_a_defect_the_dyadic_cube_cannot():
    plant = f"python:{PLANTED}:fine_bits"
    assert _run(plant, modes=("exhaustive",), cube=1, dim=2).verdict == "conforms"
    r = _run(plant, modes=("ties",), dim=2)
    assert r.verdict == "nonconforming" and r.mismatches["symmetric"] is not None


def test_a_nondeterministic_target_gets_no_verdict_of_conformance():
    r = _run(f"python:{PLANTED}:flaky", modes=("vectors", "exhaustive"), cube=1, dim=2)
    assert r.nondeterministic is not None and r.verdict == "nonconforming"


def test_the_json_and_junit_reports_carry_the_verdict_and_the_coverage(tmp_path, capsys):
    from xml.etree import ElementTree

    out, xml = tmp_path / "real.json", tmp_path / "real.xml"
    status = main(["check", f"python:{PLANTED}:float_line", "--endpoints", "float64",
                   "--dim", "2", "--mode", "vectors", "--json", str(out), "--junit", str(xml),
                   "--quiet"])
    suite = ElementTree.parse(xml).getroot().find("testsuite")
    assert suite is not None and suite.get("failures") == "1"  # the verdict only (auto)
    assert suite.find("testcase[@name='verdict']/failure") is not None
    assert suite.find("testcase[@name='symmetric']/skipped") is not None
    data = json.loads(out.read_text())
    assert status == 1 and data["verdict"] == "nonconforming"
    assert data["endpoints"] == "float64" and data["family"] == "line"
    found = data["counterexample"]
    p = tuple(float.fromhex(c) for c in found["pHex"])
    assert p == tuple(float(c) for c in found["p"])
    assert data["coverage"]["cells"] and data["cases"]["vectors"] > 0
    capsys.readouterr()


@pytest.mark.parametrize("extra", [["--own"], ["--domain", "int32"],
                                   ["--ties", "start@smaller"], ["--family", "walk", "--ties",
                                                                 "even"]])
def test_usage_errors_are_one_line_exit_2(extra, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    args = ["check", "--endpoints", "float64", *extra]
    if "--own" not in extra:
        args.insert(1, f"python:{EXAMPLES / 'real_exact.py'}:line")
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err


def test_a_lib_target_gets_doubles(tmp_path):
    """The double ABI: a C nearest-voxel line in floats (``examples/libfloatline.c``)."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    source = EXAMPLES / "libfloatline.c"
    build = tmp_path / "libfloatline.so"
    subprocess.run([cc, "-O1", "-shared", "-fPIC", "-o", str(build), str(source), "-lm"],
                   check=True)
    r = _run(f"lib:{build}:float_line_3d", dim=3, modes=("vectors", "bands"))
    assert r.failed == 0 and r.answered
    assert not r.uncovered() and r.int64_voxels  # the groups past int64 are not sent
    assert any("were not sent" in note for note in r.notes)
    assert r.verdict == "nonconforming"
    m = r.counterexample
    assert m is not None and m.expected == real.line(m.p, m.q, ties=m.policy)


def test_assert_conforms_takes_float_endpoints():
    import voxline
    from voxline.testing import assert_conforms

    assert_conforms(voxline.line, endpoints="float64", dim=2, examples=10)
    sys.path.insert(0, str(PLANTED.parent))
    try:
        import real_planted
    finally:
        sys.path.remove(str(PLANTED.parent))
    with pytest.raises(AssertionError, match="smallest counterexample found for symmetric"):
        assert_conforms(real_planted.integer_only, endpoints="float64", dim=2, examples=10)
    with pytest.raises(ValueError, match="endpoints must be 'int' or 'float64'"):
        assert_conforms(real_planted.exact, endpoints="float32")


def test_a_target_that_raises_fails_those_requests_and_the_check_goes_on():
    r = _run(f"python:{PLANTED}:raises_left", dim=2, modes=("exhaustive",), cube=1)
    assert r.failed and r.verdict == "nonconforming"
    assert all(f.p[0] < 0 for f in r.errors)
    assert "raised ValueError: no negative x, please" in r.errors[0].message
    assert r.answered == sum(r.cases.values()) + r.rechecked  # every request was answered
    assert r.smallest_failure is not None and r.smallest_failure.p[0] < 0


def test_family_auto_tells_a_walk_from_float_answers(capsys):
    status = main(["check", f"python:{EXAMPLES / 'real_exact.py'}:walk", "--endpoints",
                   "float64", "--family", "auto", "--dim", "2", "--mode", "vectors", "--quiet"])
    captured = capsys.readouterr()
    assert "--family auto: walk" in captured.err
    assert status == 0 and "CONFORMS to corners=symmetric" in captured.out
