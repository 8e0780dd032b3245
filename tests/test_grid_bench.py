"""``voxline bench --grids``: runs small, records its rounds, checks every grid it times."""

from __future__ import annotations

import json

import pytest

from voxline.bench import grids
from voxline.cli import main


def test_a_small_grids_run_prints_both_tables_and_writes_json(tmp_path, capsys):
    record = tmp_path / "grids.json"
    assert main(["bench", "--grids", "--rays", "300", "--grid", "16", "--repeat", "1",
                 "--sample", "5", "--quiet", "--json", str(record)]) == 0
    out = capsys.readouterr().out
    assert "rasterize, 1 thread" in out and "lines + np.add.at" in out
    assert "Clipping cost" in out and "load average at start" in out
    data = json.loads(record.read_text())
    assert data["rays"]["rays"] == 300 and data["rays"]["grid"] == 16
    assert all(len(v) == 1 for v in data["rays"]["seconds"].values())
    assert data["clip"]["redrawn_differ"] > 0  # re-drawing between clipped ends is wrong


def test_the_workload_starts_in_the_grid_and_reaches_at_most_256():
    starts, ends = grids.workload(2000, 64, seed=1)
    assert starts.min() >= 0 and starts.max() < 64
    assert abs(ends - starts).max() <= 256


@pytest.mark.parametrize("extra", [["--rays", "0"], ["--grid", "5000"]])
def test_bad_sizes_are_one_line_and_exit_2(extra, capsys):
    assert main(["bench", "--grids", *extra]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
