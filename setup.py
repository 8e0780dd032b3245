"""Build of voxline's C extensions, ``voxline.fast._native`` and ``._raster`` (see pyproject).

The kernel is plain C99 against the Python C API, the buffer protocol and (for
the arrays ``line`` and ``lines`` return) NumPy's C API: it needs a C compiler,
Python's headers and NumPy's (a build requirement in pyproject.toml). Every
kernel lives in the one source file, so they are all compiled with the same
flags; the exact compiler command line is recorded in the module (``build_info()``).

Without a working compiler the install fails, with a message that says why
and what to do: pip shows a failing build's output, but hides a successful
build's warnings unless run with ``-v``, so a silent slow install is never
the result. ``VOXLINE_ALLOW_PURE=1`` (or ``yes``/``true``/``on``: the same
reading as at run time, ``fast/_env.py``) lets the install succeed without
the kernels: ``voxline.fast`` then runs its exact pure-Python path and warns
at import. ``VOXLINE_REQUIRE_NATIVE=1`` always fails a failed build. The
kernel runs its batches on POSIX threads (``-pthread``).
"""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

#: The optimisation and language flags of the kernel (after Python's own CFLAGS).
KERNEL_FLAGS = ["-std=c99", "-O3", "-Wall", "-Wextra"]
#: Threads for ``fill_many`` (not on Windows, where the kernel runs batches on one thread).
THREAD_FLAGS = [] if sys.platform == "win32" else ["-pthread"]


def _env_flag(name: str) -> bool:
    """``fast/_env.py``'s reading of a switch (loaded by path: nothing is installed yet)."""
    spec = importlib.util.spec_from_file_location("_voxline_env", Path(__file__).parent
                                                  / "fast" / "_env.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return bool(module.flag(name))


def _c_string(text: str) -> str:
    """``text`` as a C string literal, for a ``-D`` macro."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _numpy_include() -> str:
    """NumPy's C headers (imported late: without NumPy the build fails like a compile error)."""
    import numpy

    return str(numpy.get_include())


class OptionalBuildExt(build_ext):
    """``build_ext`` that records its flags and, without a compiler, fails with a clear
    message (or warns, with ``VOXLINE_ALLOW_PURE=1``)."""

    def finalize_options(self) -> None:
        super().finalize_options()
        # Always recompile: an object left in build/ by another configuration
        # (make test-sanitize) must never be linked into a normal build.
        self.force = True

    def run(self) -> None:
        try:
            super().run()
        except Exception as exc:  # no compiler at all: setuptools raises at setup time
            self._give_up(exc)

    def build_extension(self, ext: Extension) -> None:
        command = list(getattr(self.compiler, "compiler_so", None) or ["unknown"])
        ext.define_macros = [
            *ext.define_macros,
            ("VOXLINE_CC", _c_string(command[0])),
            ("VOXLINE_CFLAGS", _c_string(" ".join(command[1:] + ext.extra_compile_args))),
        ]
        try:
            if ext.name == "voxline.fast._native":
                ext.include_dirs = [*ext.include_dirs, _numpy_include()]
            super().build_extension(ext)
        except Exception as exc:  # compiler missing or failing: the pure path remains
            self._give_up(exc)
            stale = self.get_ext_fullpath(ext.name)  # left in build/ by an earlier build
            if os.path.exists(stale):
                os.remove(stale)

    @staticmethod
    def _give_up(exc: Exception) -> None:
        reason = f"{type(exc).__name__}: {exc}"
        if _env_flag("VOXLINE_REQUIRE_NATIVE") or not _env_flag("VOXLINE_ALLOW_PURE"):
            raise SystemExit(
                "\nERROR: voxline's C kernels could not be compiled "
                f"({reason}).\n"
                "  Install a C compiler and Python's headers (Debian/Ubuntu: apt-get install "
                "gcc python3-dev) and install again, or install a prebuilt wheel "
                "(pip install voxline).\n"
                "  To install without the kernels (voxline.fast then runs its exact "
                "pure-Python path, much slower), set VOXLINE_ALLOW_PURE=1.\n"
            ) from exc
        print(
            f"WARNING: voxline's C kernels could not be compiled ({reason}); "
            "VOXLINE_ALLOW_PURE is set, so voxline.fast will use its pure-Python path "
            "and warn at import (voxline.fast.NATIVE is False).",
            file=sys.stderr,
        )


setup(
    ext_modules=[
        Extension(
            "voxline.fast._native",
            sources=["fast/_native.c"],
            depends=["fast/_kernels.h", "fast/_kernel_defs.h", "fast/_clip.h"],
            extra_compile_args=KERNEL_FLAGS + THREAD_FLAGS,
            extra_link_args=THREAD_FLAGS,
        ),
        Extension(  # clipped lines and rays into grids (fast/clip.py, fast/raster.py)
            "voxline.fast._raster",
            sources=["fast/_raster.c"],
            depends=["fast/_clip.h"],  # the clip's first step, shared with _native.c
            extra_compile_args=KERNEL_FLAGS + THREAD_FLAGS,
            extra_link_args=THREAD_FLAGS,
        ),
        Extension(  # the 6-connected walk and the supercover (fast/walks.py)
            "voxline.fast._walk",
            sources=["fast/_walk.c"],
            depends=["fast/_pyjobs.h"],
            extra_compile_args=KERNEL_FLAGS + THREAD_FLAGS,
            extra_link_args=THREAD_FLAGS,
        ),
        Extension("voxline.fast._volume", sources=["fast/_volume.c"],  # fast/volume.py
                  depends=["fast/_raster.c", "fast/_clip.h", "fast/_walk.c"],  # their cores
                  extra_compile_args=KERNEL_FLAGS + THREAD_FLAGS, extra_link_args=THREAD_FLAGS),
        Extension("voxline.fast._real", sources=["fast/_real.c"],  # real endpoints, fast/real.py
                  depends=["fast/_pyjobs.h"],
                  extra_compile_args=KERNEL_FLAGS + THREAD_FLAGS, extra_link_args=THREAD_FLAGS),
    ],
    cmdclass={"build_ext": OptionalBuildExt},
)
