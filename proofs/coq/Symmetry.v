(* voxline: central symmetry and the middle voxel of spec/line.py's rounding, over Z.

   A second, independent checker for the group 1 lemmas (world-symmetry and
   world-middle): the same definitions as voxline.spec.line, transcribed to Coq
   for the "symmetric" policy, and proved with Coq's own integer division
   (Z.div and Z.modulo, floor division for n > 0, the same as Python's divmod).

     numerator a b i n = a*n + i*(b - a)            (spec.line.numerator)
     nearest lower rem n down                        (spec.line.nearest)
     tie_goes_down_symmetric i n start end lower     (spec.line.tie_goes_down)
     coordinate a b i n                              (spec.line.coordinate)

   Checked by `coqc Symmetry.v` (make test; Debian's coq 8.16). *)

Require Import ZArith Lia.
Open Scope Z_scope.

Definition numerator (a b i n : Z) : Z := a * n + i * (b - a).

Definition tie_goes_down_symmetric (i n start end_ lower : Z) : bool :=
  if 2 * i =? n then true
  else (if 2 * i <? n then start else end_) <=? lower.

Definition nearest (lower rem n : Z) (goes_down : bool) : Z :=
  if 2 * rem <? n then lower
  else if n <? 2 * rem then lower + 1
  else if goes_down then lower else lower + 1.

Definition coordinate (a b i n : Z) : Z :=
  let lower := numerator a b i n / n in
  let rem := numerator a b i n mod n in
  nearest lower rem n (tie_goes_down_symmetric i n a b lower).

(* Euclidean division is unique: a candidate that satisfies the definition is it. *)
Lemma div_mod_pair : forall m n q r,
  0 < n -> 0 <= r < n -> m = n * q + r -> m / n = q /\ m mod n = r.
Proof.
  intros m n q r Hn Hr Hm. split.
  - symmetry. apply (Z.div_unique m n q r); lia.
  - symmetry. apply (Z.mod_unique m n q r); lia.
Qed.

Ltac cases :=
  unfold nearest, tie_goes_down_symmetric in *;
  repeat match goal with
  | |- context [if ?c then _ else _] => let E := fresh "E" in destruct c eqn:E
  | H : context [if ?c then _ else _] |- _ => let E := fresh "E" in destruct c eqn:E
  end;
  repeat match goal with
  | H : (_ <? _) = true |- _ => apply Z.ltb_lt in H
  | H : (_ <? _) = false |- _ => apply Z.ltb_ge in H
  | H : (_ <=? _) = true |- _ => apply Z.leb_le in H
  | H : (_ <=? _) = false |- _ => apply Z.leb_gt in H
  | H : (_ =? _) = true |- _ => apply Z.eqb_eq in H
  | H : (_ =? _) = false |- _ => apply Z.eqb_neq in H
  end.

(* Central symmetry: V(i) + V(n - i) = p + q on every coordinate, 2i <> n. *)
Theorem central_symmetry : forall a b i n,
  1 <= n -> b - a <= n -> a - b <= n -> 0 <= i <= n -> 2 * i <> n ->
  coordinate a b i n + coordinate a b (n - i) n = a + b.
Proof.
  intros a b i n Hn Hd1 Hd2 Hi Hmid.
  unfold coordinate.
  assert (Hsum : numerator a b (n - i) n = n * (a + b) - numerator a b i n)
    by (unfold numerator; ring).
  pose proof (Z.div_mod (numerator a b i n) n ltac:(lia)) as Hm.
  pose proof (Z.mod_pos_bound (numerator a b i n) n ltac:(lia)) as Hr.
  remember (numerator a b i n / n) as q.
  remember (numerator a b i n mod n) as r.
  destruct (Z.eq_dec r 0) as [H0 | H0].
  - destruct (div_mod_pair (numerator a b (n - i) n) n (a + b - q) 0)
      as [Hq' Hr']; try lia.
    rewrite Hq', Hr'. clear Hm Heqq Heqr Hsum Hq' Hr'. cases; lia.
  - destruct (div_mod_pair (numerator a b (n - i) n) n (a + b - q - 1) (n - r))
      as [Hq' Hr']; try lia.
    rewrite Hq', Hr'. clear Hm Heqq Heqr Hsum Hq' Hr'. cases; lia.
Qed.

(* The middle voxel: at 2i = n, V(i) = floor((p + q) / 2) on every coordinate. *)
Theorem middle_voxel : forall a b i,
  1 <= i -> coordinate a b i (2 * i) = (a + b) / 2.
Proof.
  intros a b i Hi.
  unfold coordinate.
  pose proof (Z.div_mod (a + b) 2 ltac:(lia)) as Hh.
  pose proof (Z.mod_pos_bound (a + b) 2 ltac:(lia)) as Ht.
  remember ((a + b) / 2) as h.
  remember ((a + b) mod 2) as t.
  destruct (div_mod_pair (numerator a b i (2 * i)) (2 * i) h (t * i)) as [Hq Hr].
  - lia.
  - nia.
  - unfold numerator. nia.
  - rewrite Hq, Hr. assert (t = 0 \/ t = 1) as [T | T] by lia; subst t; cases; lia.
Qed.

Print Assumptions central_symmetry.
Print Assumptions middle_voxel.
