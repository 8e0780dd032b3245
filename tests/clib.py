"""Compile a C source into a shared library for a ``lib:`` target of ``voxline check``."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest


def shared_library(tmp_path_factory: pytest.TempPathFactory, name: str, source: str) -> Path:
    """``name.so`` built from ``source`` with the system compiler (the test skips without one)."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler on this machine")
    folder = tmp_path_factory.mktemp(name)
    (folder / f"{name}.c").write_text(source)
    subprocess.run([cc, "-O1", "-shared", "-fPIC", "-o", str(folder / f"{name}.so"),
                    str(folder / f"{name}.c")], check=True)
    return folder / f"{name}.so"
