"""voxline.conformance: judge any implementation of the line against the spec.

- :mod:`.oracle`: the spec's line under every tie policy at once (exact);
- :mod:`.geometry`: what a received line shows (nearest, 26-connected, ...);
- :mod:`.vectors`: the test vectors of ``spec/vectors/`` (generate, load);
- :mod:`.protocol`, :mod:`.process`, :mod:`.worker`, :mod:`.targets`: how a
  target is reached (``python:``, ``cmd:``, ``lib:``, or a project name);
- :mod:`.checker`: the vectors, fuzz and exhaustive drivers and the verdict;
- :mod:`.report`: the one-screen text and the JSON report.

Standard library only, except the fuzz driver, which needs hypothesis (the
``test`` extra) through :mod:`voxline.testing`.
"""
