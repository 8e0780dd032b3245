"""Answers every request with a 4400-digit token (more than Python's int() accepts)."""
import sys

for _ in sys.stdin:
    print("1" * 4400, flush=True)
