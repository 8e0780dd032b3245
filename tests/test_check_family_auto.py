"""``voxline check TARGET`` without ``--family``: the default ``auto`` tells the family.

A line target gets its line verdict, checked on the process that answered the
probes (started once); a walk or a supercover gets its traversal verdict;
garbage gets neither. ``--ties POLICY`` means a line and ``--corners POLICY``
a walk (no probe); ``--own`` checks the project's lines. A stop signal while
probing leaves no process behind.
"""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from voxline.cli import main
from voxline.conformance import process, targets

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"

#: a protocol program drawing ``FAMILY`` from voxline.spec, logging each start to LOG
PROGRAM = """
import sys, random
from voxline import spec
with open({log!r}, "a") as f:
    f.write("started\\n")
draw = {{"line": spec.line, "walk": spec.walk, "supercover": spec.supercover}}.get({family!r})
for request in sys.stdin:
    v = [int(t) for t in request.split()]
    p, q = v[: len(v) // 2], v[len(v) // 2:]
    if draw is None:  # garbage: voxels of random length and place
        voxels = [[random.randint(-3, 3) for _ in p] for _ in range(random.randint(1, 6))]
    else:
        voxels = draw(p, q)
    print(" ".join(str(c) for voxel in voxels for c in voxel), flush=True)
"""


def _program(tmp_path: Path, family: str) -> tuple[str, Path]:
    log = tmp_path / f"{family}.log"
    path = tmp_path / f"{family}.py"
    path.write_text(textwrap.dedent(PROGRAM.format(log=str(log), family=family)))
    return f"cmd:{sys.executable} {path}", log


def _check(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(["check", *argv])
    assert not process._LIVE, "a child process was left running"  # noqa: SLF001
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_a_line_target_gets_its_line_verdict_and_is_started_once(tmp_path, capsys):
    target, log = _program(tmp_path, "line")
    report = tmp_path / "r.json"
    code, out, err = _check(capsys, target, "--mode", "exhaustive", "--cube", "1", "--json",
                            str(report))
    assert code == 0, out
    assert json.loads(report.read_text())["family"] == "line"
    assert "--family auto: line (20 of 20 probe answers" in err
    assert "CONFORMS to symmetric" in out and "family walk" not in out
    assert log.read_text().count("started") == 1


@pytest.mark.parametrize(("family", "verdict"), [
    ("walk", "CONFORMS to walk corners=symmetric"), ("supercover", "CONFORMS to supercover")])
def test_a_traversal_target_gets_its_traversal_verdict(family, verdict, tmp_path, capsys):
    target, log = _program(tmp_path, family)
    report = tmp_path / "r.json"
    code, out, err = _check(capsys, target, "--mode", "exhaustive", "--cube", "1", "--quiet",
                            "--json", str(report))
    assert code == 0, out
    assert json.loads(report.read_text())["family"] == family
    assert verdict in out and f"(family {family}," in out
    assert "--family auto" not in err  # --quiet: no progress, no note
    assert log.read_text().count("started") == 2  # probed as a line, then in its own worker


def test_a_python_walker_without_family_is_checked_as_a_walk(capsys):
    code, out, err = _check(capsys, f"python:{EXAMPLES / 'walk6.py'}:line", "--mode",
                            "exhaustive", "--cube", "1")
    assert code == 0, out
    assert "--family auto: walk" in err and "CONFORMS to walk corners=xyz" in out


def test_garbage_gets_neither_verdict(tmp_path, capsys):
    target, _ = _program(tmp_path, "garbage")
    code, out, _ = _check(capsys, target, "--mode", "exhaustive", "--cube", "1", "--quiet")
    assert code == 1
    assert "CONFORMS to" not in out and "DOES NOT CONFORM" in out


def test_ties_means_a_line_and_corners_a_walk_without_a_probe(tmp_path, capsys):
    target, log = _program(tmp_path, "walk")
    code, out, err = _check(capsys, target, "--ties", "symmetric", "--mode", "exhaustive",
                            "--cube", "1")
    assert code == 1 and "--family auto" not in err
    assert "DOES NOT CONFORM to symmetric" in out and "--family walk" in out  # the hint
    assert log.read_text().count("started") == 1
    code, out, err = _check(capsys, target, "--corners", "symmetric", "--mode", "exhaustive",
                            "--cube", "1")
    assert code == 0 and "--family auto" not in err
    assert "CONFORMS to walk corners=symmetric" in out
    assert log.read_text().count("started") == 2


def test_own_checks_the_project_lines_unless_a_traversal_family_is_named(capsys):
    code, out, _ = _check(capsys, "--own", "--mode", "exhaustive", "--cube", "0", "--quiet")
    assert code == 0 and "spec" in out and "walk" not in out
    assert main(["check", "--own", "--family", "auto"]) == 2  # said explicitly: refused


def test_a_target_that_cannot_start_is_tried_once_and_reported(tmp_path, capsys):
    log = tmp_path / "imports.log"
    module = tmp_path / "broken.py"
    module.write_text(f"open({str(log)!r}, 'a').write('imported\\n')\nraise ImportError('no')\n")
    code, out, _ = _check(capsys, f"python:{module}:line", "--mode", "vectors", "--quiet")
    assert code == 2 and "ERROR: the target cannot be run" in out and "ImportError" in out
    assert log.read_text().count("imported") == 1


def test_a_worker_ready_before_the_checker_reads_it_is_not_stale_output(monkeypatch):
    made = targets.Child

    def slow_to_read(argv):  # this process is descheduled right after the start
        child = made(argv)
        time.sleep(1.5)
        return child

    monkeypatch.setattr(targets, "Child", slow_to_read)
    target = targets.parse_target("python:voxline.spec:line", dim=2, timeout=30.0)
    try:
        assert target.lines([((0, 0), (2, 1))], "symmetric") == [[(0, 0), (1, 0), (2, 1)]]
    finally:
        target.close()


SLOW_START = """
import sys, time
for request in sys.stdin:
    time.sleep(60)
"""


def test_a_stop_signal_while_probing_leaves_no_process(tmp_path):
    path = tmp_path / "slow.py"
    path.write_text(SLOW_START)
    checker = subprocess.Popen([sys.executable, "-m", "voxline", "check",
                                f"cmd:{sys.executable} {path}", "--timeout", "60"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        time.sleep(3.0)  # probing: the first probe waits for its answer
        checker.send_signal(signal.SIGINT)
        status = checker.wait(timeout=30)
        err = checker.stderr.read() if checker.stderr else ""
    finally:
        if checker.poll() is None:
            checker.kill()
            checker.wait()
    assert status == 130 and "Traceback" not in err, err
    found = subprocess.run(["pgrep", "-f", str(path)], capture_output=True, text=True,
                           check=False)
    assert found.stdout.strip() == ""
