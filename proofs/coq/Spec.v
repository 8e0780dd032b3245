(* GENERATED from spec/line.py and spec/inputs.py by proofs/coq_gen.py
   (python -m voxline.proofs.coq_gen).
   Do not edit: tests/test_proofs_coq.py checks that this is the translation of the
   spec as it is. Python's divmod is Z.div / Z.modulo (floor division, the same for
   n > 0); select(c, a, b) is `if c then a else b`. *)

Require Import ZArith List.
Open Scope Z_scope.

Inductive ties := Symmetric | Start | End_ | Floor | Ceil | Even.

Definition distance (a : Z) (b : Z) : Z :=
  (if (b <? a) then (a - b) else (b - a)).

Definition chebyshev_length (p : list Z) (q : list Z) : Z :=
  fold_left (fun n '(a, b) =>
    let d := (distance a b) in
    (if (n <? d) then d else n)) (combine p q) 0.

Definition tie_goes_down (ties : ties) (i : Z) (n : Z) (start : Z) (end_ : Z) (lower : Z) : bool :=
  match ties with
  | Symmetric =>
    let toward := (if ((2 * i) <? n) then start else end_) in
  (if ((2 * i) =? n) then true else (toward <=? lower))
  | Start =>
    (start <? end_)
  | End_ =>
    (end_ <? start)
  | Floor =>
    true
  | Ceil =>
    false
  | Even =>
    ((lower mod 2) =? 0)
  end.

Definition numerator (a : Z) (b : Z) (i : Z) (n : Z) : Z :=
  ((a * n) + (i * (b - a))).

Definition nearest (lower : Z) (rem : Z) (n : Z) (goes_down : bool) : Z :=
  let twice := (2 * rem) in
  let at_tie := (if goes_down then lower else (lower + 1)) in
  (if (twice <? n) then lower else (if (n <? twice) then (lower + 1) else at_tie)).

Definition rounded (lower : Z) (rem : Z) (a : Z) (b : Z) (i : Z) (n : Z) (ties : ties) : Z :=
  (nearest lower rem n (tie_goes_down ties i n a b lower)).

Definition coordinate (a : Z) (b : Z) (i : Z) (n : Z) (ties : ties) : Z :=
  let lower := Z.div (numerator a b i n) n in
  let rem := Z.modulo (numerator a b i n) n in
  (rounded lower rem a b i n ties).

Definition rounded_voxel (p : list Z) (q : list Z) (i : Z) (n : Z) (ties : ties) : list Z :=
  (map (fun '(a, b) => (coordinate a b i n ties)) (combine p q)).

Definition voxel_ (p : list Z) (q : list Z) (i : Z) (n : Z) (ties : ties) : list Z :=
  (rounded_voxel p q i (if (n =? 0) then 1 else n) ties).
