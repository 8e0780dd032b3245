"""``voxline line --shape ... --no-endpoint``: the clipped, half-open line on the command line."""

from __future__ import annotations

import json

import pytest

from voxline import spec
from voxline.cli import main

PAPER = ["0", "0", "0", "27", "11", "4"]


@pytest.mark.parametrize("impl", ["spec", "fast", "fast-pure"])
def test_shape_and_no_endpoint_print_the_spec_line(impl, capsys):
    assert main(["line", *PAPER, "--impl", impl, "--shape", "20", "6", "9",
                 "--no-endpoint", "--format", "json"]) == 0
    got = [tuple(v) for v in json.loads(capsys.readouterr().out)]
    assert got == spec.line((0, 0, 0), (27, 11, 4), shape=(20, 6, 9), endpoint=False)
    assert len(got) == 14  # x runs 0..13 while y stays below 6


def test_no_endpoint_of_one_point_prints_nothing(capsys):
    assert main(["line", "4", "4", "--no-endpoint"]) == 0
    assert capsys.readouterr().out == ""
    assert main(["line", "4", "4", "--no-endpoint", "--format", "csv"]) == 0
    assert capsys.readouterr().out == "x\n"


@pytest.mark.parametrize(("extra", "words"), [
    (["--impl", "reference", "--no-endpoint"], "need --impl spec, fast, fast-pure"),
    (["--shape", "4"], "shape must have 3 integers"),
    (["--shape", "4", "4", "-2"], "shape[2] must be >= 0, got -2"),
])
def test_bad_clipping_options_are_one_line_and_exit_2(extra, words, capsys):
    assert main(["line", *PAPER, *extra]) == 2
    err = capsys.readouterr().err
    assert words in err and len(err.strip().splitlines()) == 1


def test_a_far_segment_clipped_by_the_spec_prints_only_the_kept_voxels(capsys):
    far = ["-1099511627776", "0", "0", "1099511627776", "5", "7"]  # 2**41 steps
    assert main(["line", *far, "--shape", "512", "512", "512", "--format", "json"]) == 0
    got = json.loads(capsys.readouterr().out)
    assert len(got) == 512 and got[:2] == [[0, 2, 3], [1, 3, 4]]  # x = 0 is the middle step
