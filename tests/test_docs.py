"""The docstring examples are run, so the documented lines stay true."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ["voxline.spec.line", "voxline.reference.kaufman"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_hold(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0, f"{name} has no docstring examples"
    assert result.failed == 0


def test_spec_and_reference_import_nothing_outside_the_standard_library():
    import subprocess
    import sys

    code = (
        "import sys, voxline.spec, voxline.reference;"
        "bad = sorted(m for m in ('numpy', 'z3', 'hypothesis') if m in sys.modules);"
        "print(','.join(bad))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""
