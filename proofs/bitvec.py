"""Group 1, second encoding: the symmetry lemma in bit-vectors, for every ``u <= N``.

The same claim as :mod:`.symmetry`, decided by another procedure: unsigned
bit-vectors wide enough that no term overflows (``w = 2*bits(N) + 3``:
``2*i*v + u`` and ``2*u*(Yup + 1)`` stay below ``4*N**2 + 2*N < 2**w``), so z3
bit-blasts the query and the verdict is exact for ``u <= N``. ``Yup <= v`` is
stated too (it follows from ``i <= u``) so that ``2*u*Yup`` cannot wrap around.
It is bounded by construction; the ``Int`` artifacts are the unbounded proof.
Measured with z3 5.4.1.0 on one core: N = 12 in 0.3 s, N = 30 in 6 s, N = 60 in
72 s, N = 100 ``unknown`` after a 300 s timeout; the committed N is 31.
"""

from __future__ import annotations

import z3

from .lemma import Lemma, Query, negate

DEFAULT_BOUND = 31


def width(bound: int) -> int:
    """Bits so that every term of a query with ``u <= bound`` fits without overflow."""
    return 2 * bound.bit_length() + 3


def _y(tag: str, i: z3.BitVecRef, u: z3.BitVecRef, v: z3.BitVecRef, reflected: z3.BoolRef,
       bits: int) -> tuple[z3.BitVecRef, list[z3.BoolRef]]:
    """``Y(i)`` under ``symmetric``, by the division inequalities of :mod:`.model`."""
    yup = z3.BitVec(f"yup_{tag}", bits)
    numerator = 2 * i * v + u
    definition = [z3.ULE(2 * u * yup, numerator), z3.ULT(numerator, 2 * u * yup + 2 * u),
                  z3.ULE(yup, v)]
    tie = 2 * u * yup == numerator
    down = z3.If(z3.ULT(2 * i, u), True, z3.If(z3.UGT(2 * i, u), False, z3.Not(reflected)))
    return z3.If(z3.And(tie, down), yup - 1, yup), definition


def symmetry_bv(bound: int | None) -> Query:
    """Counterexamples to ``Y(i) + Y(u-i) == v`` (``2i != u``) with ``u <= bound``."""
    n = DEFAULT_BOUND if bound is None else bound
    bits = width(n)
    u, v, i = (z3.BitVec(name, bits) for name in ("u", "v", "i"))
    reflected = z3.Bool("reflected")
    y_i, def_i = _y("i", i, u, v, reflected, bits)
    y_m, def_m = _y("mirror", u - i, u, v, reflected, bits)
    facts = [z3.ULE(1, u), z3.ULE(u, n), z3.ULE(v, u), z3.ULE(i, u), 2 * i != u,
             *def_i, *def_m]
    return Query([*facts, negate(y_i + y_m == v)],
                 {"u": u, "v": v, "i": i, "Y(i)": y_i, "Y(u-i)": y_m})


LEMMAS = (
    Lemma(
        name="symmetry-bitvec",
        group="1 central symmetry",
        statement="symmetric policy: Y(i) + Y(u-i) == v for 2i != u, every u <= N, decided "
        "in unsigned bit-vectors wide enough not to overflow (a second decision procedure)",
        formula="forall 1 <= u <= N, 0 <= v <= u, 0 <= i <= u, 2i != u: Y(i) + Y(u-i) = v",
        policy="symmetric",
        expected="unsat",
        build=symmetry_bv,
        bound=DEFAULT_BOUND,
        world="as for the lemma symmetry",
    ),
)
