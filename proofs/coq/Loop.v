(* The induction principle that chains the z3 loop lemmas, for Kaufman's loop.

   reference.kaufman._walk runs, on each minor axis,
       for j in range(1, n + 1): state = advance(..., j, ..., state)
   which is [turns advance s0 m] after m turns. The z3 lemma
   kaufman-induction-<policy> proves its three premises for the head
   invariant H(j) (y = Y(j-1), err = 2jv - (2y+1)n, coordinate = p_k + s*y):
   H 1 s0 (initial), H j s -> H (j+1) (advance j s) for 1 <= j <= n (step),
   and H (n+1) s -> the coordinate is q_k (exit). [loop_induction] below is the
   step from those premises to "after every turn m <= n the state satisfies
   H (m+1)", so the coordinate yielded after turn m is the spec's and the last
   one is q_k. H, the body and the state are left abstract: this file checks
   the induction, z3 checks the premises. *)

From Coq Require Import ZArith Lia.
Open Scope Z_scope.

(* The state after m turns of [for j in range(1, m + 1): s = body j s]. *)
Fixpoint turns {S : Type} (body : Z -> S -> S) (s0 : S) (m : nat) : S :=
  match m with
  | O => s0
  | Datatypes.S k => body (Z.of_nat (Datatypes.S k)) (turns body s0 k)
  end.

Theorem loop_induction {S : Type} (H : Z -> S -> Prop) (body : Z -> S -> S)
    (n : Z) (s0 : S) :
  H 1 s0 ->
  (forall j s, 1 <= j <= n -> H j s -> H (j + 1) (body j s)) ->
  forall m : nat, Z.of_nat m <= n -> H (Z.of_nat m + 1) (turns body s0 m).
Proof.
  intros initial step m.
  induction m as [| k IH]; intros bound.
  - exact initial.
  - change (turns body s0 (Datatypes.S k))
      with (body (Z.of_nat (Datatypes.S k)) (turns body s0 k)).
    rewrite Nat2Z.inj_succ in *.
    unfold Z.succ in *.
    apply step.
    + lia.
    + apply IH. lia.
Qed.

(* With the exit premise: after the last turn (m = n, n >= 0) the exit property holds. *)
Theorem loop_exit {S : Type} (H : Z -> S -> Prop) (Exit : S -> Prop)
    (body : Z -> S -> S) (n : nat) (s0 : S) :
  H 1 s0 ->
  (forall j s, 1 <= j <= Z.of_nat n -> H j s -> H (j + 1) (body j s)) ->
  (forall s, H (Z.of_nat n + 1) s -> Exit s) ->
  Exit (turns body s0 n).
Proof.
  intros initial step exit.
  apply exit.
  apply (loop_induction H body (Z.of_nat n) s0 initial step n).
  lia.
Qed.

Print Assumptions loop_induction.
Print Assumptions loop_exit.
