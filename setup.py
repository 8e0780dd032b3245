"""Build of voxline's one C extension, ``voxline.fast._native`` (metadata: pyproject.toml).

The kernel is plain C99 against the Python C API and the buffer protocol: it
needs a C compiler and Python's headers, not NumPy's. Every kernel lives in the
one source file, so they are all compiled with the same flags; the exact
compiler command line is recorded in the module (``build_info()``).

Without a working compiler the install still succeeds, with a warning, and
``voxline.fast`` runs its pure-Python path. With ``VOXLINE_REQUIRE_NATIVE=1``
a failed build fails the install instead.
"""

from __future__ import annotations

import os
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

#: The optimisation and language flags of the kernel (after Python's own CFLAGS).
KERNEL_FLAGS = ["-std=c99", "-O3", "-Wall", "-Wextra"]


def _c_string(text: str) -> str:
    """``text`` as a C string literal, for a ``-D`` macro."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


class OptionalBuildExt(build_ext):
    """``build_ext`` that records its flags, and warns instead of failing without a compiler."""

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
            super().build_extension(ext)
        except Exception as exc:  # compiler missing or failing: the pure path remains
            self._give_up(exc)
            stale = self.get_ext_fullpath(ext.name)  # left in build/ by an earlier build
            if os.path.exists(stale):
                os.remove(stale)

    @staticmethod
    def _give_up(exc: Exception) -> None:
        if os.environ.get("VOXLINE_REQUIRE_NATIVE") == "1":
            raise exc
        print(
            "WARNING: voxline.fast._native could not be compiled "
            f"({type(exc).__name__}: {exc}); voxline.fast will use its pure-Python path. "
            "Set VOXLINE_REQUIRE_NATIVE=1 to make this an error.",
            file=sys.stderr,
        )


setup(
    ext_modules=[
        Extension(
            "voxline.fast._native",
            sources=["fast/_native.c"],
            extra_compile_args=KERNEL_FLAGS,
        )
    ],
    cmdclass={"build_ext": OptionalBuildExt},
)
