"""``voxline.files``: output paths are checked up front and every write is atomic."""

from __future__ import annotations

import os
import signal
import stat
import subprocess
import sys
import threading
import time

import pytest

from voxline import files
from voxline.files import OutputError


def test_a_completed_write_replaces_the_file(tmp_path):
    target = tmp_path / "record.json"
    target.write_text("old")
    files.write_atomic(target, "new")
    assert target.read_text() == "new"
    assert sorted(os.listdir(tmp_path)) == ["record.json"]


def test_a_failed_write_leaves_the_old_file_intact(tmp_path, monkeypatch):
    target = tmp_path / "record.json"
    target.write_text("old contents")

    def no_space(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", no_space)
    with pytest.raises(OutputError, match="No space left on device"):
        files.write_atomic(target, "new contents that never land")
    assert target.read_text() == "old contents"
    assert sorted(os.listdir(tmp_path)) == ["record.json"]


def test_an_exception_while_writing_removes_the_temporary_file(tmp_path):
    target = tmp_path / "out.bin"

    def broken(handle):
        handle.write(b"partial")
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError):
        files.write_atomic_with(target, broken)
    assert os.listdir(tmp_path) == []


def test_the_new_file_keeps_the_old_permissions(tmp_path):
    target = tmp_path / "f"
    target.write_text("x")
    target.chmod(0o640)
    files.write_atomic(target, "y")
    assert target.stat().st_mode & 0o777 == 0o640


@pytest.mark.parametrize(
    ("path", "message"),
    [
        ("missing/out.json", "does not exist"),
        ("file.txt/out.json", "is not a directory"),
        (".", "is a directory"),
    ],
)
def test_unwritable_targets_are_refused_before_any_work(tmp_path, monkeypatch, path, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "file.txt").write_text("")
    with pytest.raises(OutputError, match=message) as info:
        files.writable_target(path, option="--json")
    assert str(info.value).startswith("--json: ")
    assert "\n" not in str(info.value)


def test_a_read_only_directory_is_refused(tmp_path):
    if os.geteuid() == 0:
        target = "/proc/x.json"  # root can write anywhere else
    else:
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o500)
        target = str(ro / "x.json")
    with pytest.raises(OutputError, match="not writable"):
        files.writable_target(target, option="--json")


def test_writable_directory_creates_it_and_refuses_a_file(tmp_path):
    made = files.writable_directory(tmp_path / "a" / "b", option="--out")
    assert made.is_dir()
    (tmp_path / "plain").write_text("")
    with pytest.raises(OutputError, match="--out: .* not a directory"):
        files.writable_directory(tmp_path / "plain", option="--out")


# -- issue 24: what is not a regular file is written in place; leftovers; sets ----------

ROOT = pytest.mark.skipif(os.geteuid() != 0, reason="creating a device node needs root")


def null_device(folder):
    """A private node of the null device (never the machine's /dev/null: a broken writer
    under test would replace the node it is given)."""
    node = folder / "null"
    os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    return node


@ROOT
def test_a_character_device_is_written_in_place_not_replaced(tmp_path):
    node = null_device(tmp_path)
    before = os.stat(node)
    files.write_atomic(node, "discarded\n")
    after = os.stat(node)
    assert stat.S_ISCHR(after.st_mode) and after.st_ino == before.st_ino
    assert sorted(os.listdir(tmp_path)) == ["null"]


@ROOT
def test_a_link_to_a_device_is_left_a_link_to_the_device(tmp_path):
    node = null_device(tmp_path)
    os.symlink(node, tmp_path / "link")
    files.write_atomic(tmp_path / "link", "discarded\n")
    assert os.path.islink(tmp_path / "link") and stat.S_ISCHR(os.stat(node).st_mode)


def test_a_fifo_is_written_in_place(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got: list[str] = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_text()), daemon=True)
    reader.start()
    files.write_atomic(fifo, "through the pipe\n")
    reader.join(timeout=10)
    assert got == ["through the pipe\n"] and stat.S_ISFIFO(os.stat(fifo).st_mode)
    assert sorted(os.listdir(tmp_path)) == ["pipe"]


def test_a_link_to_a_file_stays_a_link_and_its_target_is_replaced(tmp_path):
    (tmp_path / "real").write_text("old\n")
    os.symlink(tmp_path / "real", tmp_path / "link")
    files.write_atomic(tmp_path / "link", "new\n")
    assert os.path.islink(tmp_path / "link") and (tmp_path / "real").read_text() == "new\n"


@pytest.mark.parametrize("path", ["/dev/stdout", "/dev/fd/1", "/proc/self/fd/1"])
def test_a_standard_stream_is_written_through_its_descriptor(path, tmp_path):
    """The report follows what was printed before it (no reopening at offset 0)."""
    out = tmp_path / "out"
    code = ("import sys; from voxline import files; print('first', flush=True); "
            f"files.write_atomic({path!r}, 'second\\n')")
    with open(out, "w") as handle:
        subprocess.run([sys.executable, "-c", code], stdout=handle, check=True)
    assert out.read_text() == "first\nsecond\n"


def test_a_stale_temporary_file_is_removed_by_the_next_write(tmp_path):
    stale = tmp_path / ".r.json.k1x2y3.tmp"
    fresh = tmp_path / ".r.json.a9b8c7.tmp"  # a concurrent writer's: left alone
    for leftover in (stale, fresh):
        leftover.write_text("partial")
    old = time.time() - files.STALE_SECONDS - 5
    os.utime(stale, (old, old))
    files.write_atomic(tmp_path / "r.json", "{}\n")
    assert sorted(os.listdir(tmp_path)) == [fresh.name, "r.json"]


def test_a_reserved_file_older_than_the_stale_age_is_still_written(tmp_path):
    """A long run (``check --json`` of more than STALE_SECONDS) reserves its temporary
    file at the start; its own final write must not remove it as stale."""
    out = tmp_path / "report.json"
    files.writable_target(out, option="--json")
    (reserved,) = [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    old = time.time() - files.STALE_SECONDS - 5
    os.utime(reserved, (old, old))
    files.write_atomic(out, "{}\n")
    assert out.read_text() == "{}\n"
    assert sorted(os.listdir(tmp_path)) == ["report.json"]


_HOLDER = """
import fcntl, os, sys, time
fd = os.open(sys.argv[1], os.O_RDWR)
fcntl.flock(fd, fcntl.LOCK_EX)
os.utime(sys.argv[1], (time.time() - 10**4,) * 2)
print("held", flush=True)
sys.stdin.read()
"""


def test_an_old_temporary_file_another_process_holds_is_left_alone(tmp_path):
    held = tmp_path / ".r.json.h0ld3r.tmp"
    held.write_text("in use")
    holder = subprocess.Popen([sys.executable, "-c", _HOLDER, str(held)],
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline() == "held\n"
        files.write_atomic(tmp_path / "r.json", "{}\n")
        assert held.exists()
    finally:
        holder.communicate("")
    files.write_atomic(tmp_path / "r.json", "{}\n")  # released: now it is stale
    assert sorted(os.listdir(tmp_path)) == ["r.json"]


_KILLED_WRITER = """
import os, signal, sys
from voxline import files
calls = {"n": 0}
real = os.replace
def replace(a, b):
    calls["n"] += 1
    if calls["n"] == int(sys.argv[2]):
        os.kill(os.getpid(), signal.SIGKILL)
    real(a, b)
os.replace = replace
files.write_set(sys.argv[1], {"a.json": "new a", "b.json": "new b", "c.json": "new c"})
"""


@pytest.mark.parametrize(("kill_at", "expected"), [
    (1, "old"),   # the journal's own rename: the set was never committed
    (3, "new"),   # after one file of the set was renamed: finished by the next run
])
def test_a_set_killed_half_way_is_never_left_mixed(tmp_path, kill_at, expected):
    for name in ("a.json", "b.json", "c.json"):
        (tmp_path / name).write_text(f"old {name[0]}")
    run = subprocess.run([sys.executable, "-c", _KILLED_WRITER, str(tmp_path), str(kill_at)],
                         check=False)
    assert run.returncode == -signal.SIGKILL
    files.recover(tmp_path)
    files.remove_stale(tmp_path, older=0)
    assert {(tmp_path / n).read_text() for n in ("a.json", "b.json", "c.json")} == {
        f"{expected} {c}" for c in "abc"}
    assert sorted(os.listdir(tmp_path)) == ["a.json", "b.json", "c.json"]


def test_a_set_that_fails_to_write_replaces_nothing(tmp_path, monkeypatch):
    (tmp_path / "a.json").write_text("old a")
    writes = {"n": 0}
    real = os.fsync

    def fsync(fd):
        writes["n"] += 1
        if writes["n"] == 2:
            raise OSError(28, "No space left on device")
        real(fd)
    monkeypatch.setattr(os, "fsync", fsync)
    with pytest.raises(OutputError, match="No space left"):
        files.write_set(tmp_path, {"a.json": "new a", "b.json": "new b"})
    assert sorted(os.listdir(tmp_path)) == ["a.json"]
    assert (tmp_path / "a.json").read_text() == "old a"
