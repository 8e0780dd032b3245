"""Writes stderr at full speed and never answers."""
import sys

block = "x" * 65536
while True:
    sys.stderr.write(block)
