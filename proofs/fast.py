"""Group 5b/5c: the fast span DDA (placeholder until fast/spans.py is committed)."""

LEMMAS = ()
