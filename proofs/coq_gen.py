"""Coq definitions generated from ``spec/line.py``: a translator of its integer-and-select subset.

``python -m voxline.proofs.coq_gen`` writes ``proofs/coq/Spec.v`` from the text
of ``spec/line.py`` (the functions of :data:`FUNCTIONS`), so a change of the
spec changes the Coq text; ``tests/test_proofs_coq.py`` checks that the
committed file is the translation of the spec as it is, and ``make test-coq``
compiles it, runs it on 10**4 inputs against Python (``Compute.v``, written by
:func:`compute_file`) and proves that its ``coordinate`` for ``symmetric`` is
``Symmetry.v``'s (``SpecLink.v``), so ``central_symmetry`` and ``middle_voxel``
are theorems about the generated code.

The subset, and its Coq reading (everything else is refused with an error
naming the construct):

- ``def f(x, ...)`` with a docstring, assignments ``x = e`` and
  ``lower, rem = divmod(e, n)``, ``if ties == "<policy>": return e`` chains and
  a final ``return e``: ``Definition``, ``let``, ``Z.div``/``Z.modulo`` (floor
  division, Python's for ``n > 0``), ``match ties with``;
- integer constants, ``+ - * %``, comparisons ``< <= == >`` (``Z.ltb``,
  ``Z.leb``, ``Z.eqb``), ``True``/``False``, ``select(c, a, b)`` (``if c then a
  else b``) and calls of the translated functions.

Parameter types: ``ties`` is the inductive ``ties``; a parameter used as a
``select`` condition is ``bool``; every other one is ``Z``.
"""

from __future__ import annotations

import ast
import importlib
import sys
from pathlib import Path

#: the functions that are translated, in dependency order: spec/inputs.py's ``n``,
#: then spec/line.py's rounding of one coordinate and of a whole voxel
INPUTS_FUNCTIONS = ("distance", "chebyshev_length")
FUNCTIONS = ("tie_goes_down", "numerator", "nearest", "rounded", "coordinate",
             "rounded_voxel", "_voxel")
CONSTRUCTORS = {"symmetric": "Symmetric", "start": "Start", "end": "End_", "floor": "Floor",
                "ceil": "Ceil", "even": "Even"}
#: Python names that are Coq keywords
RENAMED = {"end": "end_", "_voxel": "voxel_"}
TARGET = Path(__file__).parent / "coq" / "Spec.v"


class Untranslatable(ValueError):
    """A construct outside the subset the translator reads."""


def _name(name: str) -> str:
    return RENAMED.get(name, name)


class _Function:
    def __init__(self, node: ast.FunctionDef, known: dict[str, _Function]) -> None:
        self.node, self.known = node, known
        self.params = [a.arg for a in node.args.args]
        self.bools = self._select_conditions()
        self.lists = self._points()

    def _points(self) -> set[str]:
        """The parameters used as points: zipped, or passed where a known function takes one."""
        found = set()
        for sub in ast.walk(self.node):
            if not (isinstance(sub, ast.Call) and isinstance(sub.func, ast.Name)):
                continue
            for position, arg in enumerate(sub.args):
                if not isinstance(arg, ast.Name):
                    continue
                callee = self.known.get(sub.func.id)
                if sub.func.id == "zip" or (callee is not None and position < len(callee.params)
                                            and callee.type_of(callee.params[position])
                                            == "list Z"):
                    found.add(arg.id)
        return found & set(self.params)

    def _select_conditions(self) -> set[str]:
        found = set()
        for sub in ast.walk(self.node):
            if isinstance(sub, ast.Call) and isinstance(sub.func, ast.Name) \
                    and sub.func.id == "select" and isinstance(sub.args[0], ast.Name):
                found.add(sub.args[0].id)
        return found & set(self.params)

    def type_of(self, param: str) -> str:
        if param == "ties":
            return "ties"
        if param in self.lists:
            return "list Z"
        return "bool" if param in self.bools else "Z"

    def expr(self, node: ast.expr) -> str:
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool):
                return "true" if node.value else "false"
            if isinstance(node.value, int):
                return str(node.value) if node.value >= 0 else f"({node.value})"
        if isinstance(node, ast.Name):
            return _name(node.id)
        if isinstance(node, ast.BinOp):
            ops = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Mod: "mod"}
            if type(node.op) in ops:
                return f"({self.expr(node.left)} {ops[type(node.op)]} {self.expr(node.right)})"
        if isinstance(node, ast.Compare) and len(node.ops) == 1:
            left, right = self.expr(node.left), self.expr(node.comparators[0])
            op = type(node.ops[0])
            table = {ast.Lt: f"({left} <? {right})", ast.LtE: f"({left} <=? {right})",
                     ast.Eq: f"({left} =? {right})", ast.Gt: f"({right} <? {left})",
                     ast.GtE: f"({right} <=? {left})"}
            if op in table:
                return table[op]
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
            if node.func.id == "tuple" and len(node.args) == 1 \
                    and isinstance(node.args[0], ast.GeneratorExp):
                return self._map(node.args[0])
            args = [self.expr(a) for a in node.args]
            if node.func.id == "select" and len(args) == 3:
                return f"(if {args[0]} then {args[1]} else {args[2]})"
            if node.func.id in self.known and not node.keywords:
                return f"({_name(node.func.id)} {' '.join(args)})"
        raise Untranslatable(f"{self.node.name}: {ast.unparse(node)!r} is outside the subset")

    def _pairs(self, target: ast.expr, iterable: ast.expr) -> tuple[str, str]:
        """``for a, b in zip(p, q, strict=True)``: the Coq pattern and list of its pairs."""
        if isinstance(target, ast.Tuple) and len(target.elts) == 2 \
                and all(isinstance(e, ast.Name) for e in target.elts) \
                and isinstance(iterable, ast.Call) and isinstance(iterable.func, ast.Name) \
                and iterable.func.id == "zip" and len(iterable.args) == 2 \
                and [(k.arg, getattr(k.value, "value", None)) for k in iterable.keywords] \
                == [("strict", True)]:
            a, b = (_name(e.id) for e in target.elts)  # type: ignore[attr-defined]
            p, q = (self.expr(e) for e in iterable.args)
            return f"'({a}, {b})", f"(combine {p} {q})"
        raise Untranslatable(f"{self.node.name}: only `for a, b in zip(p, q, strict=True)`")

    def _map(self, generator: ast.GeneratorExp) -> str:
        """``tuple(e for a, b in zip(p, q, strict=True))``: ``map`` over the pairs."""
        if len(generator.generators) != 1 or generator.generators[0].ifs:
            raise Untranslatable(f"{self.node.name}: one `for` and no `if` in a tuple(...)")
        loop = generator.generators[0]
        pattern, pairs = self._pairs(loop.target, loop.iter)
        return f"(map (fun {pattern} => {self.expr(generator.elt)}) {pairs})"

    def _fold(self, accumulator: str, initial: str, loop: ast.For, rest: list[ast.stmt]) -> str:
        """``x = e; for a, b in zip(...): ...x = ...; return x``: ``fold_left`` over the pairs."""
        if loop.orelse or not (len(rest) == 1 and isinstance(rest[0], ast.Return)
                               and isinstance(rest[0].value, ast.Name)
                               and rest[0].value.id == accumulator):
            raise Untranslatable(f"{self.node.name}: a loop must be followed by `return "
                                 f"{accumulator}`")
        pattern, pairs = self._pairs(loop.target, loop.iter)
        step = self._loop_step(accumulator, loop.body)
        name = _name(accumulator)
        return f"fold_left (fun {name} {pattern} =>\n    {step}) {pairs} {initial}"

    def _loop_step(self, accumulator: str, statements: list[ast.stmt]) -> str:
        first = statements[0] if statements else None
        if not (isinstance(first, ast.Assign) and len(first.targets) == 1
                and isinstance(first.targets[0], ast.Name)):
            raise Untranslatable(f"{self.node.name}: a loop body of assignments only")
        value = self.expr(first.value)
        if first.targets[0].id == accumulator:
            if len(statements) != 1:
                raise Untranslatable(f"{self.node.name}: `{accumulator} = ...` must end the loop")
            return value
        return f"let {_name(first.targets[0].id)} := {value} in\n    " \
               + self._loop_step(accumulator, statements[1:])

    def body(self, statements: list[ast.stmt]) -> str:
        statements = [s for s in statements if not (isinstance(s, ast.Expr)
                                                    and isinstance(s.value, ast.Constant))]
        if not statements:
            raise Untranslatable(f"{self.node.name}: a path without return")
        first, rest = statements[0], statements[1:]
        if isinstance(first, ast.Return) and first.value is not None:
            return self.expr(first.value)
        if isinstance(first, ast.AnnAssign) and first.value is not None:
            first = ast.Assign(targets=[first.target], value=first.value)
        if isinstance(first, ast.Assign) and len(first.targets) == 1:
            target = first.targets[0]
            if isinstance(target, ast.Name) and rest and isinstance(rest[0], ast.For):
                return self._fold(target.id, self.expr(first.value), rest[0], rest[1:])
            if isinstance(target, ast.Name):
                return f"let {_name(target.id)} := {self.expr(first.value)} in\n  " \
                       + self.body(rest)
            value = first.value
            if isinstance(target, ast.Tuple) and len(target.elts) == 2 \
                    and isinstance(value, ast.Call) and isinstance(value.func, ast.Name) \
                    and value.func.id == "divmod":
                q, r = (_name(e.id) for e in target.elts)  # type: ignore[attr-defined]
                x, n = (self.expr(a) for a in value.args)
                return f"let {q} := Z.div {x} {n} in\n  let {r} := Z.modulo {x} {n} in\n  " \
                       + self.body(rest)
        if isinstance(first, ast.If) and not first.orelse:
            return self._policy_match(statements)
        raise Untranslatable(f"{self.node.name}: {ast.unparse(first)!r} is outside the subset")

    def _policy_match(self, statements: list[ast.stmt]) -> str:
        arms, seen = [], []
        while statements and isinstance(statements[0], ast.If):
            test = statements[0].test
            if not (isinstance(test, ast.Compare) and isinstance(test.left, ast.Name)
                    and test.left.id == "ties" and isinstance(test.ops[0], ast.Eq)
                    and isinstance(test.comparators[0], ast.Constant)):
                raise Untranslatable(f"{self.node.name}: only `if ties == \"...\":` branches")
            policy = test.comparators[0].value
            seen.append(policy)
            arms.append(f"  | {CONSTRUCTORS[policy]} =>\n    {self.body(statements[0].body)}")
            statements = statements[1:]
        left = [p for p in CONSTRUCTORS if p not in seen]
        if len(left) != 1:
            raise Untranslatable(f"{self.node.name}: the final return must be one policy")
        arms.append(f"  | {CONSTRUCTORS[left[0]]} =>\n    {self.body(statements)}")
        return "match ties with\n" + "\n".join(arms) + "\n  end"

    def result_type(self) -> str:
        """``bool`` for a ``tie_`` rule, ``list Z`` for a voxel, else ``Z``."""
        if self.node.name.startswith("tie_"):
            return "bool"
        final = self.node.body[-1]
        value = final.value if isinstance(final, ast.Return) else None
        if isinstance(value, ast.Call) and isinstance(value.func, ast.Name):
            if value.func.id == "tuple":
                return "list Z"
            if value.func.id in self.known:
                return self.known[value.func.id].result_type()
        return "Z"

    def definition(self) -> str:
        params = " ".join(f"({_name(p)} : {self.type_of(p)})" for p in self.params)
        return (f"Definition {_name(self.node.name)} {params} : {self.result_type()} :=\n  "
                f"{self.body(self.node.body)}.\n")


def _source(module: str) -> str:
    return Path(str(importlib.import_module(module).__file__)).read_text(encoding="utf-8")


def translate(source: str, inputs: str | None = None) -> str:
    """The Coq text of :data:`INPUTS_FUNCTIONS` (from ``inputs``, the text of
    ``spec/inputs.py``, read from the installed module when None) and of
    :data:`FUNCTIONS` (from ``source``, the text of ``spec/line.py``)."""
    known: dict[str, _Function] = {}
    parts = [HEADER, "Inductive ties := " + " | ".join(CONSTRUCTORS.values()) + ".\n"]
    inputs = _source("voxline.spec.inputs") if inputs is None else inputs
    for text, names, where in ((inputs, INPUTS_FUNCTIONS, "spec/inputs.py"),
                               (source, FUNCTIONS, "spec/line.py")):
        tree = ast.parse(text)
        nodes = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
        for name in names:
            if name not in nodes:
                raise Untranslatable(f"{where} has no function {name}")
            function = _Function(nodes[name], known)
            parts.append(function.definition())
            known[name] = function
    return "\n".join(parts)


HEADER = """(* GENERATED from spec/line.py and spec/inputs.py by proofs/coq_gen.py
   (python -m voxline.proofs.coq_gen).
   Do not edit: tests/test_proofs_coq.py checks that this is the translation of the
   spec as it is. Python's divmod is Z.div / Z.modulo (floor division, the same for
   n > 0); select(c, a, b) is `if c then a else b`. *)

Require Import ZArith List.
Open Scope Z_scope.
"""


def policy_term(policy: str) -> str:
    return CONSTRUCTORS[policy]


#: the inputs of the Compute check: a linear congruential sequence both sides run
#: (Park and Miller's minimal standard generator, modulo the prime 2**31 - 1: small
#: numbers, which Coq's binary integers divide fast, and no short-period low bits)
LCG_A, LCG_C, LCG_M = 48271, 0, 2**31 - 1
#: the check compares one polynomial hash of all values, modulo this prime
HASH_M = 2**31 - 1


def _lcg(state: int) -> int:
    return (LCG_A * state + LCG_C) % LCG_M


def compute_inputs(count: int, seed: int) -> list[tuple[int, int, int, int, str]]:
    """``count`` inputs ``(a, b, i, n, policy)`` from the sequence, as ``Compute.v`` draws them:
    ``n`` in 1..12 or 1..10**6, ``a`` in -10**6..10**6, ``|b - a| <= n``, ``0 <= i <= n``."""
    policies = tuple(CONSTRUCTORS)
    state, found = seed % LCG_M or 1, []
    for _ in range(count):
        draws = []
        for _ in range(6):
            state = _lcg(state)
            draws.append(state)
        n = 1 + draws[0] % (12 if draws[1] % 2 == 0 else 10**6)
        a = draws[2] % (2 * 10**6 + 1) - 10**6
        b = a + draws[3] % (2 * n + 1) - n
        i = draws[4] % (n + 1)
        found.append((a, b, i, n, policies[draws[5] % 6]))
    return found


def compute_hash(count: int, seed: int) -> int:
    """Python's side: the hash of ``spec.line.coordinate`` over :func:`compute_inputs`."""
    spec_line = importlib.import_module("voxline.spec.line")
    value = 0
    for a, b, i, n, policy in compute_inputs(count, seed):
        value = (value * 1000003 + spec_line.coordinate(a, b, i, n, policy)) % HASH_M
    return value


def voxel_inputs(count: int, seed: int) -> list[tuple[list[int], list[int], int, str]]:
    """``count`` inputs ``(p, q, i, policy)`` of the whole voxel, as ``Compute.v`` draws them:
    ``D`` in 1..4, ``p_k`` in -1000..1000, ``|q_k - p_k| <= 20``, ``0 <= i <= n``."""
    spec_inputs = importlib.import_module("voxline.spec.inputs")
    policies = tuple(CONSTRUCTORS)
    state, found = seed % LCG_M or 1, []
    for _ in range(count):
        state = _lcg(state)
        p, q = [], []
        for _ in range(1 + state % 4):
            first = _lcg(state)
            state = _lcg(first)
            p.append(first % 2001 - 1000)
            q.append(p[-1] + state % 41 - 20)
        state = _lcg(state)
        policy = policies[state % 6]
        state = _lcg(state)
        found.append((p, q, state % (spec_inputs.chebyshev_length(p, q) + 1), policy))
    return found


def voxel_hash(count: int, seed: int) -> int:
    """Python's side: the hash of ``n`` and ``spec.line._voxel`` over :func:`voxel_inputs`."""
    spec_line = importlib.import_module("voxline.spec.line")
    spec_inputs = importlib.import_module("voxline.spec.inputs")
    value = 0
    for p, q, i, policy in voxel_inputs(count, seed):
        n = spec_inputs.chebyshev_length(p, q)
        for part in (n, *spec_line._voxel(tuple(p), tuple(q), i, n, policy)):
            value = (value * 1000003 + part) % HASH_M
    return value


def compute_file(count: int = 10**4, seed: int = 18) -> str:
    """A Coq file that runs the generated ``coordinate`` on ``count`` inputs against Python.

    Coq draws the same inputs (:func:`compute_inputs`, the same sequence written in
    Coq) and computes the same hash of the values; the ``Example`` states that it is
    Python's, so ``coqc`` fails if one value differs (barring a hash collision).
    """
    policies = " ".join(CONSTRUCTORS.values())
    return f"""(* GENERATED by proofs/coq_gen.py: the generated coordinate on {count} inputs
   (seed {seed}) against Python's spec.line.coordinate, by one hash of all values. *)
Require Import ZArith List.
Import ListNotations.
Open Scope Z_scope.
Require Import Spec.

Definition lcg (s : Z) : Z := ({LCG_A} * s + {LCG_C}) mod {LCG_M}.
Definition top (s : Z) : Z := s.
Definition policy (k : Z) : ties :=
  nth (Z.to_nat (k mod 6)) [{policies.replace(" ", "; ")}] Symmetric.

(* one input from the state: (a, b, i, n, policy) and the next state *)
Definition draw (s0 : Z) : (Z * Z * Z * Z * ties) * Z :=
  let s1 := lcg s0 in let s2 := lcg s1 in let s3 := lcg s2 in
  let s4 := lcg s3 in let s5 := lcg s4 in let s6 := lcg s5 in
  let n := 1 + top s1 mod (if (top s2 mod 2 =? 0) then 12 else 1000000) in
  let a := top s3 mod 2000001 - 1000000 in
  let b := a + top s4 mod (2 * n + 1) - n in
  let i := top s5 mod (n + 1) in
  ((a, b, i, n, policy (top s6)), s6).

Fixpoint run (k : nat) (s h : Z) : Z :=
  match k with
  | O => h
  | S k' => let '((a, b, i, n, t), s') := draw s in
            run k' s' ((h * 1000003 + coordinate a b i n t) mod {HASH_M})
  end.

Example python_and_coq_agree : run {count} {seed} 0 = {compute_hash(count, seed)}.
Proof. vm_compute. reflexivity. Qed.

(* the whole voxel: D in 1..4 drawn, then (p_k, q_k) per axis, the policy, and i in 0..n *)
Fixpoint points (k : nat) (s : Z) : list Z * list Z * Z :=
  match k with
  | O => ([], [], s)
  | S k' => let s1 := lcg s in let s2 := lcg s1 in
            let a := s1 mod 2001 - 1000 in
            let '(p, q, s') := points k' s2 in (a :: p, (a + s2 mod 41 - 20) :: q, s')
  end.

Definition hash_list (h : Z) (l : list Z) : Z :=
  fold_left (fun h v => (h * 1000003 + v) mod {HASH_M}) l h.

Fixpoint run_voxels (k : nat) (s h : Z) : Z :=
  match k with
  | O => h
  | S k' => let s1 := lcg s in
            let '(p, q, s2) := points (Z.to_nat (1 + s1 mod 4)) s1 in
            let s3 := lcg s2 in let s4 := lcg s3 in
            let n := chebyshev_length p q in
            run_voxels k' s4 (hash_list h (n :: voxel_ p q (s4 mod (n + 1)) n (policy s3)))
  end.

Example python_and_coq_agree_on_voxels : run_voxels {count} {seed} 0 = {voxel_hash(count, seed)}.
Proof. vm_compute. reflexivity. Qed.
"""


def _z(value: int) -> str:
    return str(value) if value >= 0 else f"({value})"


def main(argv: list[str]) -> int:
    """Write ``proofs/coq/Spec.v`` (no argument) or ``Compute.v`` into the directory given."""
    spec_line = importlib.import_module("voxline.spec.line")
    source = Path(str(spec_line.__file__)).read_text(encoding="utf-8")
    if argv:
        Path(argv[0], "Compute.v").write_text(compute_file(), encoding="utf-8")
        return 0
    TARGET.write_text(translate(source), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
