"""What a benchmark result was measured on: CPU, cores, compiler and flags, versions.

Everything is read, never guessed: the CPU model comes from ``/proc/cpuinfo``
(or :func:`platform.processor`), the compiler and flags from the C module's own
``build_info()`` (recorded when it was compiled). A value that cannot be found
is ``None``, not a placeholder.
"""

from __future__ import annotations

import hashlib
import os
import platform
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np


def cpu_model() -> str | None:
    """The ``model name`` line of ``/proc/cpuinfo``, else :func:`platform.processor`."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or None


def cpu_flags_of_note() -> list[str]:
    """The vector extensions the CPU reports (sse4_2, avx2, avx512f), from /proc/cpuinfo."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return []
    for line in text.splitlines():
        if line.startswith("flags"):
            flags = set(line.split(":", 1)[1].split())
            return [f for f in ("sse4_2", "avx2", "avx512f") if f in flags]
    return []


def build_info() -> dict[str, Any]:
    """The C module's compiler and flags, or why there are none."""
    try:
        from voxline.fast import _native
    except ImportError as exc:
        return {"compiler": None, "cflags": None, "error": f"not built: {exc}"}
    return dict(_native.build_info())


def source() -> dict[str, Any]:
    """Which code was measured: the git commit of the checkout (if any) and the
    SHA-256 of the kernel source ``fast/_native.c`` beside the imported package."""
    try:
        import voxline.fast as fast_pkg
    except ImportError:
        return {"git_commit": None, "native_c_sha256": None}
    folder = Path(fast_pkg.__file__).parent
    c_file = folder / "_native.c"
    digest = hashlib.sha256(c_file.read_bytes()).hexdigest() if c_file.exists() else None
    try:
        done = subprocess.run(["git", "-C", str(folder), "rev-parse", "HEAD"],
                              capture_output=True, text=True, check=False, timeout=10)
        commit = done.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        commit = None
    return {"git_commit": commit, "native_c_sha256": digest}


def machine() -> dict[str, Any]:
    """The record stored in every JSON result under ``machine``."""
    return {
        "cpu_model": cpu_model(),
        "cpu_flags": cpu_flags_of_note(),
        "logical_cores": os.cpu_count(),
        "usable_cores": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
        else os.cpu_count(),
        "platform": platform.platform(),
        "python": sys.version.split()[0],
        "python_implementation": platform.python_implementation(),
        "numpy": np.__version__,
        "load_average_at_start": list(os.getloadavg()) if hasattr(os, "getloadavg") else None,
        "native": build_info(),
        "source": source(),
    }


def describe(info: dict[str, Any]) -> str:
    """One line for the text output."""
    native = info["native"]
    load = info.get("load_average_at_start")
    busy = f"; load average {load[0]:.2f}" if load else ""
    return (f"{info['cpu_model']}, {info['usable_cores']} cores, {info['platform']}{busy}; "
            f"Python {info['python']}, NumPy {info['numpy']}; "
            f"C: {native.get('compiler')} {native.get('cflags')}")
