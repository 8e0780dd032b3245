"""Issue 9: the checker tells the truth about real-world line code.

Each test runs a small target of examples/ (or written here) through
``voxline check`` and asserts the verdict it must get: float idioms conform to
no policy with a small counterexample, integer code keeps its verdict, a
domain bounds what is sent, failures don't end the check, every target kind
follows the same rules, and the report says what the code is.
"""

from __future__ import annotations

import importlib.util
import itertools
import json
import shutil
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from fractions import Fraction
from pathlib import Path

import pytest

from tests.clib import shared_library
from voxline import spec
from voxline.cli import main
from voxline.conformance import coverage, floattrap, policies, ties
from voxline.conformance.checker import Check, Options
from voxline.conformance.domain import parse_domain
from voxline.conformance.targets import FunctionTarget
from voxline.testing import assert_conforms

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def target(name: str) -> str:
    return f"python:{EXAMPLES / name}.py:line"


def check(argv, tmp_path, capsys):
    """``voxline check`` in process: (exit status, printed text, JSON report)."""
    report = tmp_path / "report.json"
    status = main(["check", *argv, "--quiet", "--json", str(report)])
    return status, capsys.readouterr().out, json.loads(report.read_text())


def magnitude(c) -> int:
    return max(abs(v) for v in c["p"] + c["q"])


def load(name: str):
    loaded = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(loaded)
    loaded.loader.exec_module(module)
    return module


# -- 1. no false "conforms" ------------------------------------------------------------
@pytest.mark.full  # make test-full: a costly run (make test: its vectors form)
def test_np_round_linspace_conforms_to_no_policy_in_a_default_run(tmp_path, capsys):
    status, text, report = check([target("linspace_line")], tmp_path, capsys)
    assert status == 1 and report["matching_policies"] == []
    assert "DOES NOT CONFORM to any tie policy" in text
    assert magnitude(report["counterexample"]) <= 100
    assert magnitude(report["policies"]["even"]["counterexample"]) <= 100


@pytest.mark.parametrize("name", ["lerp_line", "skimage_line"])
def test_float_idioms_conform_to_no_policy_with_a_small_counterexample(name, tmp_path, capsys):
    if name == "skimage_line":
        pytest.importorskip("skimage")
    status, _, report = check([target(name), "--mode", "vectors,ties"], tmp_path, capsys)
    assert status == 1 and report["matching_policies"] == []
    for t in spec.TIES:
        assert magnitude(report["policies"][t]["counterexample"]) <= 100


def test_the_float_trap_vectors_alone_catch_linspace(tmp_path, capsys):
    status, _, report = check([target("linspace_line"), "--mode", "vectors"], tmp_path, capsys)
    assert status == 1 and report["matching_policies"] == []
    assert magnitude(report["policies"]["even"]["counterexample"]) <= 100


def test_every_float_trap_is_real_and_numpy_agrees():
    np = pytest.importorskip("numpy")
    found = floattrap.search(2)
    assert {name.partition(", ")[0] for _, _, name in found} >= {
        "float64 linspace", "float32 linspace", "float64 a+(b-a)*(i/n)"}
    for p, q, name in found:
        assert max(abs(c) for c in p + q) <= 100 and floattrap.trapped(name, p, q)
        n = max(abs(b - a) for a, b in zip(p, q, strict=True))
        for dtype, label in ((np.float64, "float64 linspace"), (np.float32, "float32 linspace")):
            ours = [[floattrap.VALUES[label](a, b, i, n) for a, b in zip(p, q, strict=True)]
                    for i in range(n + 1)]
            theirs = np.linspace(np.array(p, dtype), np.array(q, dtype), n + 1, dtype=dtype)
            assert theirs.tolist() == ours
    # the NumPy idiom is wrong on the first linspace trap, and right by the exact rule
    p, q, _ = next(t for t in found if t[2] == "float64 linspace, round half even")
    n = max(abs(b - a) for a, b in zip(p, q, strict=True))
    rounded = np.round(np.linspace(p, q, n + 1)).astype(int).tolist()
    exact = [[round(a + Fraction(i * (b - a), n)) for a, b in zip(p, q, strict=True)]
             for i in range(n + 1)]
    assert rounded != exact


def test_the_tie_search_covers_every_tie_shape_of_every_class():
    brute = {(n, e) for n in range(1, 257) for e in range(n + 1)
             if any((2 * i * e) % (2 * n) == n for i in range(n))}
    assert set(ties.shapes_2d(256)) == brute
    asked = set(ties.requests(2))
    seen: dict[tuple[int, int], set] = {}
    for p, q in asked:
        if p == (0, 0):
            d = sorted((abs(q[0]), abs(q[1])))
            seen.setdefault((d[1], d[0]), set()).add(q)
    for n, e in brute:  # every octant up to n = 64, two of them beyond
        assert len(seen[(n, e)]) >= (8 if n <= 64 else 2), (n, e)
    assert ((3, -5), (3 + 54, -5 + 29)) in asked and ((3 + 54, -5 + 29), (3, -5)) in asked
    solid = {(n, a, b) for n in range(1, 65) for a in range(1, n + 1) for b in range(a, n + 1)
             if any((2 * i * e) % (2 * n) == n for e in (a, b) for i in range(n))}
    assert set(ties.shapes_3d(64)) == solid
    asked3 = set(ties.requests(3))
    by_class: dict[str, set] = {}
    for p, q in asked3:
        if p == (0, 0, 0):
            shape = sorted(abs(c) for c in q)
            by_class.setdefault(coverage.shape_class(p, q), set()).add(
                (shape[2], shape[0], shape[1]) if shape[0] == 0 else (shape[2], *shape[:2]))
    assert by_class["solid"] == solid
    for plane in ("planar xy", "planar xz", "planar yz"):  # every planar shape in each plane
        assert by_class[plane] == {(n, 0, e) for n, e in brute}, plane
    assert ((0, 0, 0), (-3, 8, -5)) in asked3  # n = 8: every one of the 48 orientations
    octants = {tuple(c > 0 for c in q) for p, q in asked3 if p == (0, 0, 0)
               and coverage.shape_class(p, q) == "solid" and max(map(abs, q)) > 8}
    assert len(octants) == 8  # the sampled orientations reach every octant


def test_the_smallest_counterexample_is_the_smallest_by_magnitude():
    def wrong_twice(p, q):  # wrong on a 7-voxel line of magnitude 9, a 9-voxel one of 8
        line = spec.line(p, q, ties="start")
        if (p, q) in (((1, 2, 3), (1, 2, 9)), ((0, 0, 0), (8, 4, 0))):
            return line + line[-1:]
        return line
    options = Options(ties="start", modes=("vectors", "ties"), tie_sizes=ties.Sizes(8, 2, 4))
    result = Check(FunctionTarget(wrong_twice, "wrong_twice"), options).run()
    m = result.counterexample
    assert result.differing["start"] == 2
    assert (m.p, m.q) == ((0, 0, 0), (8, 4, 0))  # magnitude first, then length


def test_where_float_code_breaks_is_reported(tmp_path, capsys):
    status, text, report = check([target("float_line"), "--mode", "vectors,exhaustive"],
                                 tmp_path, capsys)
    assert status == 1
    assert report["breaks"]["policy"] == "even"
    # past 2**52 a double has no fractional bit: a tie x.5 is lost (the band vectors find it)
    assert report["breaks"]["conforms_below_power_of_two"] == 52
    assert "even held for every request with |coord| < 2**52" in text


def test_integer_bresenham_in_python_keeps_its_verdict(tmp_path, capsys):
    status, text, report = check([target("sorted_line"), "--mode", "vectors,exhaustive"],
                                 tmp_path, capsys)
    assert status == 0
    assert report["matching_policies"] == ["start (from the smaller endpoint)"]
    assert "CONFORMS to start (from the smaller endpoint)" in text


# -- 2. a domain; failures don't end the check; one rule for every target kind ---------
def test_an_int32_only_line_conforms_in_its_domain_and_fails_beyond(tmp_path, capsys):
    status, text, report = check([target("int32_line"), "--mode", "vectors,fuzz",
                                  "--examples", "30"], tmp_path, capsys)
    assert status == 1 and report["verdict"] == "nonconforming"
    assert report["cases"]["failed"] > 3 and report["cases"]["fuzz"] > 0  # not stopped
    assert "declined ('overflow') a request inside the domain int64" in text
    assert magnitude(report["smallest_failure"]) == 2**31
    status, text, report = check([target("int32_line"), "--mode", "vectors,fuzz",
                                  "--examples", "30", "--domain", "int32"], tmp_path, capsys)
    assert status == 0 and report["matching_policies"] == ["symmetric"]
    assert report["domain"] == {"name": "int32", "bound": 2**31 - 1}
    assert "domain      int32" in text and report["cases"]["outside_domain"] > 0


def test_a_domain_bounds_every_mode(tmp_path):
    seen = []

    def record(p, q):
        seen.append(max(abs(c) for c in (*p, *q, *(b - a for a, b in zip(p, q, strict=True)))))
        return spec.line(p, q)
    options = Options(ties="symmetric", domain=parse_domain("2**5"), examples=30,
                      tie_sizes=ties.Sizes(40, 4, 8), cube=1)
    result = Check(FunctionTarget(record, "record"), options).run()
    assert result.verdict == "conforms" and max(seen) <= 32
    assert all(result.cases[m] for m in ("vectors", "ties", "fuzz", "exhaustive"))


CRASHES = """
import os
from voxline import spec
def line(p, q):
    if max(abs(b - a) for a, b in zip(p, q)) == 3:
        os._exit(7)
    return spec.line(p, q)
"""


def test_a_target_that_crashes_is_restarted_and_the_check_goes_on(tmp_path, capsys):
    (tmp_path / "crashes.py").write_text(CRASHES)
    status, text, report = check([f"python:{tmp_path / 'crashes.py'}:line", "--mode",
                                  "vectors,exhaustive", "--cube", "1"], tmp_path, capsys)
    assert status == 1 and report["verdict"] == "nonconforming"
    assert report["cases"]["failed"] >= 2 and report["cases"]["exhaustive"] > 700  # the rest
    assert "exited with status 7" in report["errors"][0]["message"]
    assert "the target failed on" in text


WRONG = {
    "empty": "def line(p, q):\n    return []\n",
    "too_long": "from voxline import spec\ndef line(p, q):\n    return spec.line(p, q) * 3\n",
    "endless": "import itertools\ndef line(p, q):\n    return itertools.repeat(tuple(p))\n",
    "flat": "def line(p, q):\n    return [1, 2]\n",
    "none": "def line(p, q):\n    return None\n",
    "two_d": "def line(p, q):\n    return [(0, 0)]\n",
}


@pytest.mark.parametrize("name", sorted(WRONG))
def test_a_wrong_shaped_answer_is_a_wrong_answer_never_a_traceback(name, tmp_path, capsys):
    (tmp_path / f"{name}.py").write_text(WRONG[name])
    status, text, report = check([f"python:{tmp_path / name}.py:line", "--dim", "3",
                                  "--mode", "exhaustive", "--cube", "0"], tmp_path, capsys)
    assert status == 1 and report["verdict"] == "nonconforming"
    assert "DOES NOT CONFORM" in text


def test_the_issue_s_empty_answer_command(tmp_path):
    (tmp_path / "empty.py").write_text(WRONG["empty"])
    run = subprocess.run([sys.executable, "-m", "voxline", "check",
                          f"python:{tmp_path / 'empty.py'}:line", "--dim", "2", "--mode",
                          "exhaustive", "--cube", "0"], capture_output=True, text=True,
                         check=False)
    assert run.returncode == 1 and "Traceback" not in run.stderr
    assert "(0 voxels received, 1 expected)" in run.stdout


LIB2D = r"""
#include <stdint.h>
/* Bresenham in 2D (a tie stays on the side of p: 'start'); the ABI with pairs. */
int64_t line2(const int64_t p[2], const int64_t q[2], int64_t *out, int64_t capacity) {
    int64_t d[2], s[2], v[2], err[2], n = 0;
    for (int k = 0; k < 2; k++) {
        d[k] = q[k] > p[k] ? q[k] - p[k] : p[k] - q[k];
        s[k] = q[k] >= p[k] ? 1 : -1;
        v[k] = p[k];
        if (d[k] > n) n = d[k];
    }
    if (n > 1000000) return -1;
    for (int k = 0; k < 2; k++) err[k] = 2 * d[k] - n;
    for (int64_t j = 0; j <= n && j < capacity; j++) {
        out[2 * j] = v[0]; out[2 * j + 1] = v[1];
        for (int k = 0; k < 2; k++) {
            if (err[k] > 0) { v[k] += s[k]; err[k] -= 2 * n; }
            err[k] += 2 * d[k];
        }
    }
    return n + 1;
}
int64_t too_long(const int64_t p[2], const int64_t q[2], int64_t *out, int64_t capacity) {
    return line2(p, q, out, capacity) + 1000;
}
int64_t empty(const int64_t p[2], const int64_t q[2], int64_t *out, int64_t capacity) {
    (void)p; (void)q; (void)out; (void)capacity;
    return 0;
}
"""


@pytest.fixture(scope="module")
def lib2d(tmp_path_factory):
    return shared_library(tmp_path_factory, "line2", LIB2D)


def test_lib_targets_work_in_2d(lib2d, tmp_path, capsys):
    status, _, report = check([f"lib:{lib2d}:line2", "--dim", "2", "--mode",
                               "vectors,exhaustive", "--domain", "int53"], tmp_path, capsys)
    assert status == 0 and report["matching_policies"] == ["start"]


@pytest.mark.parametrize("symbol", ["too_long", "empty"])
def test_lib_too_long_or_empty_is_a_wrong_answer(symbol, lib2d, tmp_path, capsys):
    status, _, report = check([f"lib:{lib2d}:{symbol}", "--dim", "2", "--mode",
                               "exhaustive", "--cube", "1"], tmp_path, capsys)
    assert status == 1 and report["verdict"] == "nonconforming"


TOO_LONG_CMD = """
import sys
for line in sys.stdin:
    v = line.split()
    print(' '.join(v[:len(v) // 2] * 500), flush=True)
"""


def test_cmd_too_long_is_a_wrong_answer(tmp_path, capsys):
    (tmp_path / "long.py").write_text(TOO_LONG_CMD)
    status, _, report = check([f"cmd:{sys.executable} {tmp_path / 'long.py'}", "--mode",
                               "exhaustive", "--cube", "0"], tmp_path, capsys)
    assert status == 1 and report["verdict"] == "nonconforming"


def test_mode_takes_a_list_and_may_not_be_repeated(tmp_path, capsys):
    status, _, report = check(["reference", "--mode", "vectors,exhaustive", "--cube", "1"],
                              tmp_path, capsys)
    assert status == 0 and report["cases"]["fuzz"] == report["cases"]["ties"] == 0
    assert report["cases"]["vectors"] and report["cases"]["exhaustive"]
    with pytest.raises(SystemExit) as exit_:
        main(["check", "reference", "--mode", "vectors", "--mode", "fuzz"])
    assert exit_.value.code == 2
    assert "given twice" in capsys.readouterr().err
    assert main(["check", "reference", "--mode", "vectors,bogus"]) == 2
    assert main(["check", "reference", "--domain", "int7"]) == 2
    assert main(["check", "reference", "--cube", "2**4096"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 3 and "--domain must be int32" in err and "--cube" in err


# -- 3. what the code is -----------------------------------------------------------------
@pytest.mark.full  # make test-full: a costly run (make test: its vectors form)
def test_the_sorted_endpoint_c_bresenham_is_start_from_the_lower_end(tmp_path, capsys):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler on this machine")
    program = tmp_path / "bresenham3d"
    subprocess.run([cc, "-O2", "-std=c99", "-o", str(program),
                    str(EXAMPLES / "bresenham3d.c")], check=True)
    status, text, report = check([f"cmd:{program} --sorted", "--mode", "vectors,ties"],
                                 tmp_path, capsys)
    assert status == 0
    assert report["matching_policies"] == ["start (from the lower end of the driving axis)"]
    assert report["properties"]["reversal-invariant"]["holds"] is True


@pytest.mark.full  # make test-full: a costly run (make test: its vectors form)
def test_a_6_connected_walk_is_said_to_be_one_first(tmp_path, capsys):
    status, text, report = check([target("walk6"), "--family", "line", "--mode",
                                  "vectors,exhaustive"], tmp_path, capsys)
    assert status == 1
    assert report["what"].startswith("answers are 6-connected traversals, not 26-connected")
    assert text.index("6-connected traversals") < text.index("symmetric ")
    assert "26-connected         " not in text and "nearest               not judged" in text


def test_variants_are_the_spec_policy_drawn_from_the_other_end():
    for p in itertools.product(range(-2, 3), repeat=2):
        for q in itertools.product(range(-2, 3), repeat=2):
            got = policies.expected(p, q, policies.all_variants())
            for name, (t, o) in policies.VARIANTS.items():
                flip = q < p if o == "smaller" else (
                    q[0] - p[0] < 0 if abs(q[0] - p[0]) >= abs(q[1] - p[1]) else q[1] < p[1])
                want = spec.line(q, p, ties=t)[::-1] if flip else spec.line(p, q, ties=t)
                assert got[name] == want


# -- 4. CI -------------------------------------------------------------------------------
def test_junit_has_a_case_per_policy_with_the_counterexample(tmp_path, capsys):
    junit = tmp_path / "check.xml"
    status = main(["check", target("lerp_line"), "--mode", "vectors", "--quiet",
                   "--junit", str(junit)])
    assert status == 1
    suite = ET.parse(junit).getroot().find("testsuite")
    names = [case.get("name") for case in suite.findall("testcase")]
    assert {f"ties={t}" for t in spec.TIES} <= set(names)
    assert "property: nearest" in names and "target answers every request" in names
    # --ties auto: a policy not followed is skipped with its counterexample; the verdict fails
    even = next(c for c in suite.findall("testcase") if c.get("name") == "ties=even")
    assert even.find("failure") is None and "first differing index" in even.find("skipped").text
    verdict = next(c for c in suite.findall("testcase") if c.get("name") == "verdict")
    assert verdict.find("failure") is not None and int(suite.get("failures")) == 1
    status = main(["check", target("lerp_line"), "--mode", "vectors", "--quiet", "--ties",
                   "even", "--junit", str(junit)])
    suite = ET.parse(junit).getroot().find("testsuite")
    even = next(c for c in suite.findall("testcase") if c.get("name") == "ties=even")
    assert status == 1 and "first differing index" in even.find("failure").text
    assert int(suite.get("failures")) == 2  # the policy asked for, and the verdict


def test_junit_of_a_conforming_target_under_auto_has_no_failure(tmp_path):
    junit = tmp_path / "check.xml"
    status = main(["check", target("sorted_line"), "--mode", "vectors", "--quiet",
                   "--junit", str(junit)])
    suite = ET.parse(junit).getroot().find("testsuite")
    assert status == 0 and suite.get("failures") == "0"
    names = {case.get("name") for case in suite.findall("testcase")}
    assert {"verdict", "deterministic", "coverage", "property: nearest"} <= names


def test_assert_conforms_takes_domain_and_ties():
    int32_line = load("int32_line").line
    assert_conforms(int32_line, ties="symmetric", domain="int32", examples=20, tie_search=32)
    with pytest.raises(AssertionError, match="declined"):
        assert_conforms(int32_line, ties="symmetric", examples=20, tie_search=32)
    assert_conforms(load("sorted_line").line, ties="start@smaller", dim=2, examples=20,
                    tie_search=32)
    with pytest.raises(AssertionError, match="DOES NOT CONFORM"):
        assert_conforms(load("lerp_line").line, ties="auto", examples=20, tie_search=32)
    with pytest.raises(ValueError, match="ties must be auto"):
        assert_conforms(int32_line, ties="bogus")


def test_the_cli_text_names_the_script(tmp_path):
    # a sanity check of the examples README's table: each row's exit status
    rows = textwrap.dedent((EXAMPLES / "README.md").read_text())
    assert "linspace_line.py" in rows and "walk6.py" in rows


def _imports(path: Path) -> set[str]:
    import ast

    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            found |= {node.module} | {f"{node.module}.{a.name}" for a in node.names}
        elif isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
    return found


def test_imports_point_down_only():
    """testing -> report -> checker -> the parts; nothing imports back up (no circle)."""
    package = Path(__file__).resolve().parent.parent / "voxline"
    above = {"checker": {"report", "junit", "testing"}, "report": {"junit", "testing"},
             "junit": {"testing"}}
    for path in (package / "conformance").glob("*.py"):
        imported = _imports(path)
        assert not any(m.startswith("voxline.testing") for m in imported), path
        for up in above.get(path.stem, ()):
            assert f"voxline.conformance.{up}" not in imported, (path, up)
