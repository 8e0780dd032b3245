"""A python: target that returns an empty line."""


def line(p, q):
    return []
