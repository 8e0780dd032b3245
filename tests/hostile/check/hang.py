"""Reads a request and sleeps forever."""
import sys
import time

sys.stdin.readline()
time.sleep(3600)
