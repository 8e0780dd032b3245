"""The ``VOXLINE_*`` switches, read one way by ``setup.py`` and by ``voxline.fast`` alike.

A switch is on for ``1``, ``yes``, ``true``, ``on``, off for ``0``, ``no``,
``false``, ``off`` or unset/empty (any case, spaces ignored); any other value
raises ``ValueError`` naming the variable, so a typo never silently means
"off". Standard library only: ``setup.py`` loads this file by its path.
"""

from __future__ import annotations

import os
from collections.abc import Mapping

ON = ("1", "yes", "true", "on")
OFF = ("", "0", "no", "false", "off")


def flag(name: str, environ: Mapping[str, str] | None = None) -> bool:
    """Whether the switch ``name`` is on (see the module doc)."""
    value = (os.environ if environ is None else environ).get(name, "").strip().lower()
    if value in ON:
        return True
    if value in OFF:
        return False
    raise ValueError(f"{name} must be one of {', '.join(ON)} (on) or {', '.join(OFF[1:])} "
                     f"or empty (off), got {value!r}")
