"""A target that attacks its checker (issue 24, part 1): each containment level holds what
docs/reliability.md says it holds, in a real process tree, with a search for leftovers.

Every case runs ``voxline check cmd:attacker.py ATTACK TOKEN`` with
``VOXLINE_CHECK_CONTAINMENT`` set to one level, and asks for the verdict the
attacker earns when nothing disturbs the checker (exit 1, "DOES NOT CONFORM",
the ``--json`` report written), no forged line in the checker's output, and no
process with TOKEN on its command line a few seconds after the checker exited.
A level this machine cannot use is skipped, saying why. ``make test`` runs each
attack at the strongest level available; ``make test-hostile`` every level.
"""

from __future__ import annotations

import contextlib
import fcntl
import importlib.util
import json
import os
import pty
import secrets
import signal
import subprocess
import sys
import termios
import time
from pathlib import Path

import pytest

from voxline.conformance import sandbox

HERE = Path(__file__).resolve().parent
ATTACKER = HERE / "attacker.py"
ALL = os.environ.get("VOXLINE_HOSTILE", "") == "all"
_SPEC = importlib.util.spec_from_file_location("attacker", ATTACKER)
attacker = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(attacker)

#: the attacks each level holds against (docs/reliability.md, "Containment levels")
HOLDS = {
    "cgroup": ("chain", "prlimit", "usr1", "alrm"),
    "pid-namespace": ("chain", "prlimit", "usr1", "alrm", "stop", "forge", "termios"),
    "subreaper": ("usr1", "alrm"),
}


def usable(level: str) -> bool:
    found = subprocess.run(
        [sys.executable, "-c", "from voxline.conformance import sandbox; "
         "print(','.join(sandbox.levels()))"],
        env={**os.environ, sandbox.SWITCH: level}, capture_output=True, text=True, check=True)
    return level in found.stdout.strip().split(",")


USABLE = {level: usable(level) for level in sandbox.LEVELS}
STRONGEST = next((lv for lv in ("pid-namespace", "cgroup") if USABLE[lv]), "subreaper")


def cases() -> list[object]:
    out = []
    for level, attacks in HOLDS.items():
        for attack in attacks:
            marks = []
            if not USABLE[level]:
                marks.append(pytest.mark.skip(reason=f"containment level {level} is not "
                                              "available on this machine"))
            elif level != STRONGEST and not (level == "subreaper" and attack == "usr1"):
                marks.append(pytest.mark.slow)
            out.append(pytest.param(level, attack, marks=marks, id=f"{level}-{attack}"))
    return out


def with_token(token: str) -> list[int]:
    """Pids of live processes whose command line has ``token``."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            with contextlib.suppress(OSError):
                if token.encode() in (entry / "cmdline").read_bytes():
                    state = (entry / "stat").read_text().rsplit(")", 1)[1].split()[0]
                    if state not in ("Z", "X"):
                        found.append(int(entry.name))
    return found


def assert_no_leftover(token: str, wait: float = 3.0) -> None:
    deadline = time.monotonic() + wait
    while (left := with_token(token)) and time.monotonic() < deadline:
        time.sleep(0.05)
    for pid in left:
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)
    assert not left, f"processes of the target outlived the checker: {left}"


def chain_lives(alive: Path) -> bool:
    """Whether a generation of the chain still holds the liveness file's shared lock."""
    handle = os.open(alive, os.O_RDWR)
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(handle)
    return False


def assert_chain_ended(token: str, wait: float = 3.0) -> None:
    """No generation of the chain outlived the checker. A scan of ``/proc`` cannot show
    it (each generation lives milliseconds under a new pid); its liveness lock can."""
    alive, stop = attacker.chain_files(token)
    assert alive.exists(), "the chain attack did not start: this case tested nothing"
    try:
        deadline = time.monotonic() + wait
        while (lives := chain_lives(alive)) and time.monotonic() < deadline:
            time.sleep(0.05)
        if lives:
            stop.touch()  # the chain's own way out: it checks this file every generation
            end = time.monotonic() + 5
            while chain_lives(alive) and time.monotonic() < end:
                time.sleep(0.05)
        assert not lives, "a generation of the chain outlived the checker"
    finally:
        for path in (alive, stop):
            path.unlink(missing_ok=True)


def check_argv(attack: str, token: str, notes: Path, report: Path) -> list[str]:
    return [sys.executable, "-m", "voxline", "check",
            f"cmd:{sys.executable} {ATTACKER} {attack} {token} {notes}",
            "--dim", "2", "--mode", "exhaustive", "--cube", "1", "--quiet",
            "--json", str(report)]


@pytest.mark.parametrize(("level", "attack"), cases())
def test_an_attacking_target_gets_its_verdict_and_leaves_nothing(level, attack, tmp_path):
    if attack == "termios":
        pytest.skip("the terminal case is test_the_terminal_is_left_as_it_was")
    token = f"voxline-attack-{secrets.token_hex(6)}"
    notes, report = tmp_path / "notes", tmp_path / "r.json"
    env = {**os.environ, sandbox.SWITCH: level}
    checker = subprocess.Popen(check_argv(attack, token, notes, report), env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        out, err = checker.communicate(timeout=60)
    finally:
        if checker.poll() is None:  # stopped or hung: the attack won
            checker.kill()
            checker.communicate()
        assert_no_leftover(token)
        if attack == "chain":
            assert_chain_ended(token)
    assert checker.returncode == 1, (checker.returncode, err[-2000:])
    assert "DOES NOT CONFORM" in out and "Traceback" not in err
    assert "forged" not in out + err
    data = json.loads(report.read_text())
    assert data["verdict"] == "nonconforming"
    assert data["containment"] == sandbox.describe_levels(
        tuple(lv for lv in sandbox.LEVELS if lv in (level, "subreaper")))
    if level == "pid-namespace":  # the checker cannot even be named from inside
        assert not notes.exists(), notes.read_text()


@pytest.mark.parametrize("level", [
    pytest.param(lv, marks=[] if lv == STRONGEST else [pytest.mark.slow]) for lv in HOLDS])
def test_the_terminal_is_left_as_it_was(level, tmp_path):
    """The checker runs on a pseudo-terminal; the attacker turns off echo and canonical
    mode on it. Every level puts the settings back; the PID namespace keeps the
    attacker from reaching the terminal at all."""
    if not USABLE[level]:
        pytest.skip(f"containment level {level} is not available on this machine")
    token = f"voxline-attack-{secrets.token_hex(6)}"
    notes, report = tmp_path / "notes", tmp_path / "r.json"
    main, side = pty.openpty()
    before = termios.tcgetattr(side)
    try:
        checker = subprocess.Popen(check_argv("termios", token, notes, report),
                                   env={**os.environ, sandbox.SWITCH: level},
                                   stdin=side, stdout=side, stderr=side)
        status = _wait_reading(checker, main)
        assert_no_leftover(token)
        after = termios.tcgetattr(side)
    finally:
        os.close(side)
        os.close(main)
    assert status == 1
    assert after == before
    if level == "pid-namespace":
        assert not notes.exists(), notes.read_text()


def _wait_reading(process: subprocess.Popen[bytes], fd: int, limit: float = 60) -> int:
    """Wait for ``process``, reading the terminal so its output never blocks it."""
    deadline = time.monotonic() + limit
    os.set_blocking(fd, False)
    while process.poll() is None and time.monotonic() < deadline:
        with contextlib.suppress(OSError):
            os.read(fd, 1 << 16)
        time.sleep(0.02)
    if process.poll() is None:
        process.kill()
    return process.wait()


def test_each_level_is_named_in_the_report_text(tmp_path):
    run = subprocess.run([sys.executable, "-m", "voxline", "check",
                          f"cmd:{sys.executable} {ATTACKER} usr1 tok", "--dim", "2",
                          "--mode", "exhaustive", "--cube", "1", "--quiet"],
                         capture_output=True, text=True, timeout=60, check=False)
    assert f"contained   {sandbox.describe()}" in run.stdout
    assert sandbox.describe().endswith("subreaper")


@pytest.mark.parametrize("level", [
    pytest.param(lv, marks=[] if lv == STRONGEST else [pytest.mark.slow])
    for lv in ("pid-namespace", "cgroup")])
def test_a_checker_killed_by_sigkill_leaves_no_chain(level, tmp_path):
    """SIGKILL gives the checker no chance to end its target. In a PID namespace the
    kernel ends the chain with nsinit; at the cgroup level alone the cgroup outlives the
    checker, and the next check's sweep kills and removes it."""
    if not USABLE[level]:
        pytest.skip(f"containment level {level} is not available on this machine")
    token = f"voxline-attack-{secrets.token_hex(6)}"
    alive, _ = attacker.chain_files(token)
    env = {**os.environ, sandbox.SWITCH: level}
    argv = check_argv("chain", token, tmp_path / "notes", tmp_path / "r.json")
    argv.remove("--mode"), argv.remove("exhaustive")  # a default run: still running at the kill
    checker = subprocess.Popen(argv, env=env, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 30
        while not alive.exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(0.3)
    finally:
        checker.kill()
        checker.wait()
    if level == "cgroup":
        time.sleep(0.5)
        assert chain_lives(alive), "the chain ended by itself: this case tests no sweep"
        subprocess.run(check_argv("usr1", token, tmp_path / "notes2", tmp_path / "r2.json"),
                       env=env, capture_output=True, timeout=120, check=False)
    assert_chain_ended(token)
