"""The hostile suite's two speeds: ``make test`` runs the quick cases, ``make
test-hostile`` (``VOXLINE_HOSTILE=all``) also the slow ones (marked ``slow``)."""

from __future__ import annotations

import os

import pytest

ALL = os.environ.get("VOXLINE_HOSTILE", "") == "all"


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "slow: run by make test-hostile only (floods, hangs)")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    if ALL:
        return
    skip = pytest.mark.skip(reason="slow: make test-hostile (VOXLINE_HOSTILE=all) runs it")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)
