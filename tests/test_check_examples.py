"""``voxline check`` on the examples: one target of each kind, with the verdict each deserves.

The C examples are compiled once per session with the system compiler. A whole
default run is the costly part, so each target's run is done once (a fixture)
and shared by the tests that read it; those tests are one xdist group, so
``make test``'s workers do not each repeat the run. ``make test`` runs a reduced
form of each (every mode, smaller sizes: :data:`REDUCED`); the whole default run
is its ``full`` form (``make test-full``), which also checks the request counts.
"""

from __future__ import annotations

import contextlib
import io
import json
import shutil
import subprocess
from pathlib import Path

import pytest

from voxline import spec
from voxline.cli import main
from voxline.conformance import ties

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
FLOAT = f"python:{EXAMPLES / 'float_line.py'}:line"


@pytest.fixture(scope="session")
def built(tmp_path_factory):
    """{name: path} of the compiled C examples."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler on this machine")
    out = tmp_path_factory.mktemp("examples")
    flags = ["-O2", "-std=c99", "-Wall", "-Wextra", "-Werror"]
    programs = {
        "bresenham3d": [cc, *flags, "-o", str(out / "bresenham3d"),
                        str(EXAMPLES / "bresenham3d.c")],
        "libnearest.so": [cc, *flags, "-shared", "-fPIC", "-o", str(out / "libnearest.so"),
                          str(EXAMPLES / "libnearest.c")],
    }
    for command in programs.values():
        subprocess.run(command, check=True)
    return {name: out / name for name in programs}


def check(argv, tmp_path, capsys=None):
    """Run ``voxline check`` in process: (exit status, printed text, JSON report)."""
    report = tmp_path / "report.json"
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        status = main(["check", *argv, "--json", str(report), "--quiet"])
    return status, out.getvalue(), json.loads(report.read_text())


#: make test's form of a default run: every mode, on the cube of radius 1, lines of up
#: to 64 steps, and the tie search up to n = 64 in 2D and 16 in 3D (a tie needs n >= 2:
#: the smallest counterexamples are all inside).
REDUCED = ("--cube", "1", "--max-length", "64")
REDUCED_TIES = ties.Sizes(64, 16, 16)
#: which run the fixtures below make: the reduced one, or the default one (make test-full)
FORMS = ["reduced", pytest.param("default", marks=pytest.mark.full)]


def run_form(form, argv, tmp_path):
    """``check(argv)`` as the default run or in its reduced form."""
    if form == "default":
        return check(argv, tmp_path)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(ties, "DEFAULT_SIZES", REDUCED_TIES)
        return check([*argv, *REDUCED], tmp_path)


@pytest.fixture(scope="session", params=FORMS)
def bresenham_default(request, built, tmp_path_factory):
    """One run of the C Bresenham (``--examples 40``), shared: (form, check's result)."""
    return request.param, run_form(request.param, [f"cmd:{built['bresenham3d']}",
                                                   "--examples", "40"],
                                   tmp_path_factory.mktemp("bresenham"))


@pytest.fixture(scope="session", params=FORMS)
def libnearest_default(request, built, tmp_path_factory):
    """One run of the C library (``--examples 40 --cube 1``), shared: (form, result)."""
    return request.param, run_form(request.param, [
        f"lib:{built['libnearest.so']}:voxline_line", "--examples", "40", "--cube", "1"],
        tmp_path_factory.mktemp("libnearest"))


SHARED_BRESENHAM = pytest.mark.xdist_group("check-bresenham-default")


@SHARED_BRESENHAM
def test_classic_bresenham_is_found_to_follow_the_start_policy(bresenham_default):
    form, (status, text, report) = bresenham_default
    assert status == 0 and report["verdict"] == "conforms"
    assert report["matching_policies"] == ["start"]
    assert "CONFORMS to start" in text
    assert report["nearest"]["holds"] is True
    assert report["properties"]["26-connected"]["holds"] is True
    if form == "default":
        assert report["cases"]["exhaustive"] > 15000 and report["cases"]["ties"] > 35000
    else:  # the cube of radius 1: 27**2 segments; planar and 3D ties up to n = 64 / 16
        assert report["cases"]["exhaustive"] > 600 and report["cases"]["ties"] > 5000
    assert report["cases"]["outside_domain"] > 0  # the vectors beyond int64: not sent


@SHARED_BRESENHAM
def test_classic_bresenham_fails_symmetric_with_a_minimal_real_difference(
        built, bresenham_default):
    _, (_, text, report) = bresenham_default  # (the same run: symmetric is one in scope)
    assert report["policies"]["symmetric"]["conforms"] is False
    c = report["policies"]["symmetric"]["counterexample"]
    p, q = tuple(c["p"]), tuple(c["q"])
    assert max(abs(b - a) for a, b in zip(p, q, strict=True)) == 2  # ties need an even n >= 2
    assert [list(v) for v in spec.line(p, q)] == c["expected"]
    program = subprocess.run([str(built["bresenham3d"])], input=f"{' '.join(map(str, p + q))}\n",
                             capture_output=True, text=True, check=True)
    numbers = [int(t) for t in program.stdout.split()]
    assert [numbers[i:i + 3] for i in range(0, len(numbers), 3)] == c["received"]
    assert c["expected"][c["index"]] != c["received"][c["index"]]
    assert "first differing index" in text


def test_the_protocol_works_in_two_dimensions(built, tmp_path, capsys):
    status, _, report = check([f"cmd:{built['bresenham3d']}", "--dim", "2", "--mode",
                               "exhaustive", "--cube", "3"], tmp_path, capsys)
    assert status == 0 and report["matching_policies"] == ["start"]
    assert report["dimension"] == 2 and report["cases"]["exhaustive"] == 49**2


def test_bresenham_drawn_from_the_lower_end_is_start_from_that_end(built, tmp_path, capsys):
    status, _, report = check([f"cmd:{built['bresenham3d']} --sorted", "--mode", "vectors"],
                              tmp_path, capsys)
    assert status == 0
    assert report["matching_policies"] == ["start (from the lower end of the driving axis)"]
    assert report["nearest"]["holds"] is True
    assert report["properties"]["reversal-invariant"]["holds"] is True


def test_c_shared_library_conforms_to_symmetric(built, libnearest_default, tmp_path, capsys):
    lib = f"lib:{built['libnearest.so']}:voxline_line"
    _, (status, text, report) = libnearest_default
    assert status == 0 and report["matching_policies"] == ["symmetric"]
    assert "CONFORMS to symmetric" in text
    assert report["cases"]["outside_domain"] > 0  # BeyondInt64 vectors: never sent to the ABI
    status, _, report = check([lib, "--ties", "floor", "--mode", "vectors"], tmp_path, capsys)
    assert status == 1 and report["counterexample"]["ties"] == "floor"


def test_float_line_breaks_past_2_to_the_53(tmp_path, capsys):
    status, text, report = check([FLOAT, "--mode", "vectors"], tmp_path, capsys)
    assert status == 1 and report["matching_policies"] == []
    assert report["nearest"]["holds"] is False
    assert "DOES NOT CONFORM to any tie policy" in text
    worst = report["policies"]["even"]["counterexample"]
    # past 2**52 a double keeps no fractional bit, so a tie's .5 is lost there already
    assert max(abs(c) for c in worst["p"] + worst["q"]) > 2**52


def test_float_line_shrinks_to_a_minimal_large_coordinate_counterexample(tmp_path, capsys):
    status, _, report = check([FLOAT, "--ties", "even", "--mode", "fuzz", "--examples", "200"],
                              tmp_path, capsys)
    assert status == 1
    c = report["counterexample"]  # the smallest by magnitude: where a double has no .5
    assert 2**52 <= max(abs(v) for v in c["p"] + c["q"]) <= 2**53 + 8


def test_float_line_conforms_to_even_while_coordinates_stay_small(tmp_path, capsys):
    status, _, report = check([FLOAT, "--ties", "even", "--mode", "fuzz", "--examples", "150",
                               "--max-coord", "2**40"], tmp_path, capsys)
    assert status == 0 and report["verdict"] == "conforms"


def test_the_python_form_module_colon_function_works(capsys, tmp_path):
    status, _, report = check(["python:voxline.reference:line", "--mode", "vectors"],
                              tmp_path, capsys)
    assert status == 0 and report["matching_policies"] == ["symmetric"]
