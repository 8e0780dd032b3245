"""The one fixture every ``test_fast*`` module uses: run the test on the pure and the native path.

``fast`` is the module :mod:`voxline.fast.pure` or :mod:`voxline.fast.native`
(same ``line`` / ``indices`` / ``lines``). The native path runs once per
instruction-set variant of the kernel this CPU supports (``native-baseline``,
``native-avx2``, ``native-avx512``: ``_native.set_isa``), so every dispatch
target passes the same suites. When the C kernel is not built the native case
is skipped, or fails if ``VOXLINE_REQUIRE_NATIVE`` is set (``make test``), so CI
cannot pass on the fallback by accident.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator
from types import ModuleType

import pytest
from voxline.fast._env import flag

REQUIRE_NATIVE = flag("VOXLINE_REQUIRE_NATIVE")


def _isas() -> tuple[str, ...]:
    try:
        from voxline.fast import _native
    except ImportError:
        return ("baseline",)
    return tuple(_native.supported_isas())


#: The instruction sets the native tests run on (every one this CPU supports).
ISAS = _isas()
PATHS = ("pure", *(f"native-{isa}" for isa in ISAS))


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


def using_isa(isa: str) -> Iterator[ModuleType]:
    """``voxline.fast._native`` switched to ``isa`` for the duration; the previous one after."""
    native = native_module()
    before = native.isa()
    native.set_isa(isa)
    try:
        yield native
    finally:
        native.set_isa(before)


@pytest.fixture(params=PATHS, scope="module")
def fast(request: pytest.FixtureRequest) -> Iterator[ModuleType]:
    """The fast implementation under test: ``pure``, or ``native`` on one instruction set."""
    if request.param == "pure":
        yield load("pure")
        return
    module = load("native")
    for _ in using_isa(request.param.removeprefix("native-")):
        yield module


def every_isa(native: ModuleType) -> Iterator[str]:
    """Switch ``native`` to each variant the CPU supports in turn (yielding its name), then
    back: for tests that compute the truth once and check every variant against it."""
    for isa in ISAS:
        for _ in using_isa(isa):
            yield isa
