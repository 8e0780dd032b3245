"""``python -m voxline``: the command line."""

from voxline.cli import main

raise SystemExit(main())
