"""The one fixture every ``test_fast*`` module uses: run the test on the pure and the native path.

``fast`` is the module :mod:`voxline.fast.pure` or :mod:`voxline.fast.native`
(same ``line`` / ``indices`` / ``lines``). When the C kernel is not built the
native case is skipped, or fails if ``VOXLINE_REQUIRE_NATIVE=1`` (``make
test``), so CI cannot pass on the fallback by accident.
"""

from __future__ import annotations

import importlib
import os
from types import ModuleType

import pytest

PATHS = ("pure", "native")
REQUIRE_NATIVE = os.environ.get("VOXLINE_REQUIRE_NATIVE", "") not in ("", "0")


def load(path: str) -> ModuleType:
    """``voxline.fast.<path>``; skip (or fail, when required) if the kernel is missing."""
    try:
        return importlib.import_module(f"voxline.fast.{path}")
    except ImportError as exc:
        if REQUIRE_NATIVE:
            pytest.fail(f"VOXLINE_REQUIRE_NATIVE=1 but voxline.fast.{path} does not import: {exc}")
        pytest.skip(f"voxline.fast.{path} is not available here: {exc}")


def native_module() -> ModuleType:
    """``voxline.fast._native`` itself (skip or fail like :func:`load`)."""
    load("native")
    return importlib.import_module("voxline.fast._native")


@pytest.fixture(params=PATHS, scope="module")
def fast(request: pytest.FixtureRequest) -> ModuleType:
    """The fast implementation under test: ``pure`` or ``native``."""
    return load(request.param)
