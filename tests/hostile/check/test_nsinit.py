"""The PID namespace's init (issue 24, part 1): the target is PID 2 under nsinit, its real
end is reported (exit status, signal, "cannot start"), and nothing of it is left.

Each case starts a real target through :class:`voxline.conformance.process.Child`
with only the PID-namespace level on (plus the subreaper, always on) and is skipped
where this machine cannot make a PID namespace.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from voxline.conformance import process, sandbox


def _usable() -> bool:
    saved, before = dict(sandbox._PROBED), os.environ.get(sandbox.SWITCH)  # noqa: SLF001
    os.environ[sandbox.SWITCH] = "pid-namespace"
    sandbox._PROBED.clear()  # noqa: SLF001
    try:
        return "pid-namespace" in sandbox.levels()
    finally:
        sandbox._PROBED.clear()  # noqa: SLF001
        sandbox._PROBED.update(saved)  # noqa: SLF001
        if before is None:
            del os.environ[sandbox.SWITCH]
        else:
            os.environ[sandbox.SWITCH] = before


needs_ns = pytest.mark.skipif(not _usable(), reason="this machine cannot make a PID namespace")


def _with_token(token: str) -> list[int]:
    """Live processes with ``token`` on their command line."""
    found = []
    for entry in Path("/proc").iterdir():
        with contextlib.suppress(OSError):
            if entry.name.isdigit() and token.encode() in (entry / "cmdline").read_bytes():
                if (entry / "stat").read_text().rsplit(")", 1)[1].split()[0] not in "ZX":
                    found.append(int(entry.name))
    return found


@pytest.fixture
def namespace_only(monkeypatch):
    monkeypatch.setenv(sandbox.SWITCH, "pid-namespace")
    monkeypatch.setattr(sandbox, "_PROBED", {})
    assert sandbox.levels() == ("pid-namespace", "subreaper")
    yield


def _ended(argv: list[str]) -> str:
    """The ChildError message of a target that ends on its first request."""
    child = process.Child(argv)
    try:
        with pytest.raises(process.ChildError) as caught:
            child.exchange(b"0 0 0 1 1 1\n", timeout=30, limit=1000)
    finally:
        child.close(grace=0.0)
    return str(caught.value)


@needs_ns
def test_the_pid_namespace_is_on_by_default_where_it_works(monkeypatch):
    monkeypatch.delenv(sandbox.SWITCH, raising=False)
    monkeypatch.setattr(sandbox, "_PROBED", {})
    assert "pid-namespace" in sandbox.levels()
    assert "PID namespace" in sandbox.describe()


@needs_ns
def test_the_target_is_pid_2_under_an_init(namespace_only):
    child = process.Child(["/bin/sh", "-c", "read x; echo $$ $PPID; read y"])
    try:
        assert child.exchange(b"go\n", timeout=30, limit=100) == b"2 1"
    finally:
        child.close(grace=0.0)


@needs_ns
def test_an_abort_is_reported_as_the_signal_not_an_exit(namespace_only):
    message = _ended(["/bin/sh", "-c", "read x; kill -ABRT $$"])
    assert "was killed by signal SIGABRT" in message, message


@needs_ns
def test_a_segfault_is_reported_as_the_signal(namespace_only):
    message = _ended(["/bin/sh", "-c", "read x; kill -SEGV $$"])
    assert "was killed by signal SIGSEGV" in message, message


@needs_ns
def test_the_exit_status_is_the_targets_own(namespace_only):
    message = _ended(["/bin/sh", "-c", "read x; exit 3"])
    assert "exited with status 3" in message, message


@needs_ns
def test_a_program_that_does_not_exist_cannot_start(namespace_only):
    with pytest.raises(process.ChildError) as caught:
        process.Child(["/nonexistent/voxline-target"])
    assert "cannot start /nonexistent/voxline-target: No such file or directory" in str(
        caught.value)


@needs_ns
def test_the_init_ignores_what_the_target_sends_it(namespace_only):
    # from inside the namespace, PID 1 without handlers drops SIGTERM, SIGINT, SIGSTOP
    child = process.Child(["/bin/sh", "-c", "kill -TERM 1; kill -INT 1; kill -STOP 1; "
                                            "kill -USR1 1; read x; echo still here"])
    try:
        time.sleep(0.2)
        assert child.exchange(b"go\n", timeout=30, limit=100) == b"still here"
    finally:
        child.close(grace=0.0)


@needs_ns
def test_what_the_target_started_ends_with_it(namespace_only):
    token = f"voxline-ns-{secrets.token_hex(6)}"
    sleeper = f"{sys.executable} -c 'import time; time.sleep(600)' {token}"
    child = process.Child(["/bin/sh", "-c", f"(setsid {sleeper} &) ; read x; exit 0"])
    time.sleep(0.3)
    with pytest.raises(process.ChildError):
        child.exchange(b"go\n", timeout=30, limit=100)
    child.close(grace=0.0)
    deadline = time.monotonic() + 3
    while (left := _with_token(token)) and time.monotonic() < deadline:
        time.sleep(0.05)
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    assert not left, f"processes of the target outlived it: {left}"


def test_nsinit_is_usable_wherever_unshare_makes_a_pid_namespace():
    """The probe runs nsinit itself: a broken nsinit must fail here, not skip the rest."""
    unshare = shutil.which("unshare")
    if unshare is None:
        pytest.skip("no unshare program")
    raw = subprocess.run([unshare, "--pid", "--fork", "--mount-proc", "--kill-child", "true"],
                         capture_output=True, timeout=30, check=False)
    if raw.returncode != 0:
        pytest.skip("unshare cannot make a PID namespace here")
    assert _usable()
