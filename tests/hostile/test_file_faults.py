"""Every file voxline writes survives a failing write: the old file intact, one line, exit 2.

Each command that writes a file runs (in-process, ``voxline.cli.main``) over
an existing file while the disk "fills up": ``os.fsync`` or the final
``os.replace`` fails with ENOSPC, as in ``strace -e inject=...``. A command
writing through :mod:`voxline.files` (temporary file, fsync, rename) leaves the
old file exactly as it was and exits 2 with one line; one that writes in place
replaces the file (or truncates it) and the case fails.
"""

from __future__ import annotations

import errno
import os

import pytest

from voxline.cli import main

OLD = "the previous record, which must survive\n"

#: (command, the file it writes relative to the temporary directory, options)
WRITERS = {
    "check --json": (["check", "spec", "--mode", "vectors", "--ties", "symmetric", "--quiet",
                      "--json", "{out}"], "record.json"),
    "vectors --out": (["vectors", "--out", "{dir}"], "near_miss_test.json"),
    "prove --out": (["prove", "symmetry", "--out", "{dir}"], "symmetry.json"),
    "bench --json": (["bench", "--x", "1", "--repeat", "1", "--min-time", "0", "--lines", "50",
                      "--sample", "5", "--no-python", "--quiet", "--json", "{out}"],
                     "bench.json"),
    "bench --plot": (["bench", "--x", "1", "--repeat", "1", "--min-time", "0", "--lines", "50",
                      "--sample", "5", "--no-python", "--quiet", "--plot", "{out}"],
                     "bench.png"),
}

#: Writers known to write in place (none today): a name here marks its cases xfail.
IN_PLACE: dict[str, str] = {}

FAULTS = {"fsync": "fsync", "rename": "replace"}


def _no_space(*args: object, **kwargs: object) -> None:
    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))


def _cases() -> list[object]:
    cases = []
    for name in WRITERS:
        for fault in FAULTS:
            marks = [] if fault == "fsync" else [pytest.mark.slow]
            if (name, fault) == ("vectors --out", "fsync"):  # regenerates every group first
                marks = [pytest.mark.full]
            if name in IN_PLACE:
                marks.append(pytest.mark.xfail(reason=IN_PLACE[name]))
            cases.append(pytest.param(name, fault, marks=marks, id=f"{name}-{fault}"))
    return cases


@pytest.mark.parametrize(("name", "fault"), _cases())
def test_a_failing_write_leaves_the_old_file_intact(name, fault, tmp_path, monkeypatch, capsys):
    if name.startswith("prove"):
        pytest.importorskip("z3")
    if name == "bench --plot":
        pytest.importorskip("matplotlib")
    argv, filename = WRITERS[name]
    target = tmp_path / filename
    target.write_text(OLD)
    argv = [a.format(out=target, dir=tmp_path) for a in argv]
    monkeypatch.setattr(os, FAULTS[fault], _no_space)
    status = main(argv)
    monkeypatch.undo()
    err = capsys.readouterr().err.strip().splitlines()
    assert target.read_text() == OLD
    assert status == 2
    errors = [line for line in err if ": error: " in line]  # progress lines may precede it
    assert len(errors) == 1 and "No space left on device" in errors[0], err
    assert not any("Traceback" in line for line in err), err
    assert not [p for p in os.listdir(tmp_path) if p.endswith(".tmp")]


def test_the_harness_passes_a_writer_that_goes_through_voxline_files(tmp_path, monkeypatch,
                                                                      capsys):
    import argparse
    import types

    from voxline import cli, files

    def run(args: argparse.Namespace) -> int:
        files.write_atomic(args.out, "the new record\n")
        return 0

    fake = types.SimpleNamespace(NAME="fake", HELP="writes a file", run=run,
                                 register=lambda p: p.add_argument("--out"))
    monkeypatch.setattr(cli, "_command_modules", lambda: [fake])
    target = tmp_path / "record.json"
    target.write_text(OLD)
    with monkeypatch.context() as faults:
        faults.setattr(os, "fsync", _no_space)
        assert main(["fake", "--out", str(target)]) == 2
    assert target.read_text() == OLD
    assert capsys.readouterr().err == f"voxline fake: error: cannot write {target}: " \
        "No space left on device\n"
    assert main(["fake", "--out", str(target)]) == 0
    assert target.read_text() == "the new record\n"


# -- issue 24: an output that is not a regular file is written in place, never replaced ---

_ROOT = pytest.mark.skipif(os.geteuid() != 0, reason="creating a device node needs root")


@_ROOT
@pytest.mark.parametrize("option", ["--json", "--junit"])
def test_a_device_given_as_a_report_stays_a_device(option, tmp_path):
    """As root, ``--json /dev/null`` used to replace the device node with a regular file
    (here on a private node of the null device, never the machine's own)."""
    import stat

    node = tmp_path / "null"
    os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    assert main(["check", "spec", "--mode", "vectors", "--ties", "symmetric", "--quiet",
                 option, str(node)]) == 0
    assert stat.S_ISCHR(os.stat(node).st_mode) and os.listdir(tmp_path) == ["null"]


def test_a_junit_report_to_dev_stdout_is_written_into_the_stream(tmp_path):
    """``--junit /dev/stdout`` used to replace the symbolic link; now the XML goes into
    the stream (before the text report, which is printed after the files are written),
    and neither overwrites the other."""
    import subprocess
    import sys

    out = tmp_path / "out"
    with open(out, "w") as handle:
        run = subprocess.run([sys.executable, "-m", "voxline", "check", "spec", "--mode",
                              "vectors", "--ties", "symmetric", "--junit", "/dev/stdout"],
                             stdout=handle, stderr=subprocess.PIPE, text=True, timeout=300,
                             check=False)
    assert run.returncode == 0, run.stderr
    text = out.read_text()
    xml_end = text.index("</testsuites>")
    assert text.startswith("<?xml") and text.index("voxline check spec  (") > xml_end
    assert sorted(os.listdir(tmp_path)) == ["out"]
