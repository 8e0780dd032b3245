"""A python: target that returns the right line three times over."""
from voxline import spec


def line(p, q):
    return spec.line(p, q) * 3
