"""voxline.proofs: machine-checked z3 artifacts for the claims the implementations rely on.

- :mod:`.model`: the spec's ``Y(i)`` as z3 terms, by division inequalities;
- :mod:`.lemma`: what a lemma is (claim, query, expected verdict, bound);
- one module per group of claims: :mod:`.symmetry`, :mod:`.reversal`,
  :mod:`.local`, :mod:`.spans`, :mod:`.kaufman`, :mod:`.fast`, :mod:`.paper`;
- :mod:`.registry`: every lemma, in order, and the quick subset;
- :mod:`.runner`: checks one lemma and writes its ``.smt2`` and JSON record.

``voxline prove`` runs them; the committed records are in ``proofs/artifacts/``
of the repository (see ``proofs/README.md``). Needs ``z3-solver`` (the
``proofs`` extra).
"""
