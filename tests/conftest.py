"""Hypothesis profiles, chosen by ``HYPOTHESIS_PROFILE`` (default ``dev``).

- ``dev``: quick, for editing;
- ``ci``: what ``make test`` uses: derandomized (the same examples every run),
  no deadline (the machines are shared and noisy), several times more examples;
- ``thorough``: tens of thousands of examples per test, for a long run
  (``HYPOTHESIS_PROFILE=thorough make test``).

Tests read :data:`THOROUGH` to widen their exhaustive ranges.

Two speeds (``full``): a costly case whose reduced form ``make test`` runs, or
which ``make test`` leaves out, is marked ``@pytest.mark.full``; it is skipped
unless ``VOXLINE_FULL=1``, which ``make test-full`` sets (it runs only those
cases). ``.ci/run`` runs both targets, so CI tests everything ``make test``
used to.
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

settings.register_profile("dev", max_examples=100, deadline=None)
settings.register_profile(
    "ci",
    max_examples=400,
    derandomize=True,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "thorough",
    max_examples=20_000,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)

PROFILE = os.environ.get("HYPOTHESIS_PROFILE", "dev")
settings.load_profile(PROFILE)

#: True under the ``thorough`` profile: exhaustive tests then cover larger cubes.
THOROUGH = PROFILE == "thorough"

#: True under ``make test-full`` (``VOXLINE_FULL=1``): the cases marked ``full`` run.
FULL = os.environ.get("VOXLINE_FULL", "") == "1"


def fewer_examples(fraction: float) -> settings:
    """Settings with ``fraction`` of the profile's examples, for costly tests (at least 10)."""
    return settings(max_examples=max(10, int(settings.default.max_examples * fraction)))


#: Test files whose z3 results depend on what ran before in the same process
#: (z3's global state): under pytest-xdist they all run in one worker, in
#: collection order (``--dist loadgroup``).
Z3_ORDERED = ("test_proofs",)


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "full: a costly case run by make test-full (VOXLINE_FULL=1), not make test")


def pytest_collection_modifyitems(config, items):
    """Keep the z3 tests together in one worker, in their default order; skip the
    ``full`` cases outside ``make test-full``."""
    import pytest

    skip = pytest.mark.skip(reason="a full case: make test-full (VOXLINE_FULL=1) runs it")
    for item in items:
        if item.path.name.startswith(Z3_ORDERED):
            item.add_marker(pytest.mark.xdist_group("z3"))
        if not FULL and item.get_closest_marker("full") is not None:
            item.add_marker(skip)
