"""``voxline.files``: output paths are checked up front and every write is atomic."""

from __future__ import annotations

import os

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
