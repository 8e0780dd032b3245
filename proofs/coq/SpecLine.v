(* voxline_symmetric_line: the whole line of spec/line.py, in any dimension, over the
   definitions GENERATED from the spec (Spec.v: chebyshev_length and distance from
   spec/inputs.py; coordinate, rounded_voxel and voxel_ = _voxel from spec/line.py).

   The one hand-written definition is `line`: the list iter_line/line build for
   box = None, shape = None, endpoint = True, i.e. the generator
       (_voxel(p, q, i, n, ties) for i in range(n + 1)),  n = chebyshev_length(p, q).
   Points are lists of integers of one length (Python's zip(..., strict=True) raises
   otherwise; here `length p = length q` is a hypothesis).

   Checked by `bash proofs/coq/check.sh` (make test-coq), with no axioms
   (Print Assumptions at the end). *)

Require Import ZArith Lia List.
Require Spec SpecLink.
Import ListNotations.
Open Scope Z_scope.

Definition line (p q : list Z) (t : Spec.ties) : list (list Z) :=
  let n := Spec.chebyshev_length p q in
  map (fun i => Spec.voxel_ p q (Z.of_nat i) n t) (seq 0 (S (Z.to_nat n))).

(* Coordinatewise sum, and the coordinatewise floor of the midpoint. *)
Definition vadd (u v : list Z) : list Z := map (fun xy => fst xy + snd xy) (combine u v).
Definition vmid (u v : list Z) : list Z := map (fun xy => (fst xy + snd xy) / 2) (combine u v).

Ltac cases :=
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

Ltac open_coordinate :=
  cbv beta iota zeta delta [Spec.coordinate Spec.rounded Spec.nearest Spec.tie_goes_down].

(* ---- one coordinate, any policy unless named ---- *)

Lemma coordinate_start : forall a b n t, 1 <= n -> Spec.coordinate a b 0 n t = a.
Proof.
  intros a b n t Hn. open_coordinate.
  replace (Spec.numerator a b 0 n) with (a * n) by (unfold Spec.numerator; ring).
  rewrite Z.div_mul, Z.mod_mul by lia.
  destruct t; cases; lia.
Qed.

Lemma coordinate_end : forall a b n t, 1 <= n -> Spec.coordinate a b n n t = b.
Proof.
  intros a b n t Hn. open_coordinate.
  replace (Spec.numerator a b n n) with (b * n) by (unfold Spec.numerator; ring).
  rewrite Z.div_mul, Z.mod_mul by lia.
  destruct t; cases; lia.
Qed.

(* |V - c| <= 1/2, i.e. |2 (n V - numerator)| <= n, with c = numerator / n. *)
Lemma coordinate_within_half : forall a b i n t, 1 <= n ->
  Z.abs (2 * (n * Spec.coordinate a b i n t - Spec.numerator a b i n)) <= n.
Proof.
  intros a b i n t Hn. open_coordinate.
  pose proof (Z.div_mod (Spec.numerator a b i n) n ltac:(lia)) as Hm.
  pose proof (Z.mod_pos_bound (Spec.numerator a b i n) n ltac:(lia)) as Hr.
  remember (Spec.numerator a b i n) as m.
  remember (m / n) as lower. remember (m mod n) as rem.
  destruct t; cases; nia.
Qed.

(* Reversal: the coordinate from b to a at step j is the one from a to b at n - j. *)
Lemma coordinate_reversal : forall a b j n, 1 <= n ->
  Spec.coordinate b a j n Spec.Symmetric = Spec.coordinate a b (n - j) n Spec.Symmetric.
Proof.
  intros a b j n Hn. open_coordinate.
  replace (Spec.numerator b a j n) with (Spec.numerator a b (n - j) n)
    by (unfold Spec.numerator; ring).
  cases; lia.
Qed.


(* ---- n = chebyshev_length p q, the generated fold ---- *)

Definition step (n : Z) (ab : Z * Z) : Z :=
  let '(a, b) := ab in let d := Spec.distance a b in if n <? d then d else n.

Lemma chebyshev_is_fold : forall p q,
  Spec.chebyshev_length p q = fold_left step (combine p q) 0.
Proof. reflexivity. Qed.

Lemma step_is_max : forall n a b, step n (a, b) = Z.max n (Z.abs (b - a)).
Proof. intros. unfold step, Spec.distance. cases; lia. Qed.

Lemma fold_from : forall l acc, 0 <= acc ->
  fold_left step l acc = Z.max acc (fold_left step l 0).
Proof.
  induction l as [| [a b] l IH]; intros acc Hacc; cbn [fold_left].
  - lia.
  - rewrite !step_is_max. rewrite (IH (Z.max acc _)) by lia.
    rewrite (IH (Z.max 0 _)) by lia. lia.
Qed.

Lemma chebyshev_nil_l : forall q, Spec.chebyshev_length [] q = 0.
Proof. reflexivity. Qed.

Lemma chebyshev_nil_r : forall p, Spec.chebyshev_length p [] = 0.
Proof. destruct p; reflexivity. Qed.

Lemma chebyshev_cons : forall a b p q,
  Spec.chebyshev_length (a :: p) (b :: q) = Z.max (Z.abs (b - a)) (Spec.chebyshev_length p q).
Proof.
  intros. rewrite !chebyshev_is_fold. cbn [combine fold_left].
  rewrite step_is_max, fold_from by lia. lia.
Qed.

(* n = max_k |q_k - p_k| (and 0 for D = 0): the generated fold is the maximum. *)
Lemma chebyshev_is_max : forall p q,
  Spec.chebyshev_length p q
  = fold_right (fun ab m => Z.max (Z.abs (snd ab - fst ab)) m) 0 (combine p q).
Proof.
  induction p as [| a p IH]; intros [| b q]; try reflexivity.
  rewrite chebyshev_cons, IH. reflexivity.
Qed.

Lemma chebyshev_nonneg : forall p q, 0 <= Spec.chebyshev_length p q.
Proof.
  induction p as [| a p IH]; intros [| b q];
    try (rewrite ?chebyshev_nil_l, ?chebyshev_nil_r; lia).
  rewrite chebyshev_cons. specialize (IH q). lia.
Qed.

Lemma chebyshev_bounds : forall p q a b, In (a, b) (combine p q) ->
  Z.abs (b - a) <= Spec.chebyshev_length p q.
Proof.
  induction p as [| a0 p IH]; intros [| b0 q] a b Hin; simpl in Hin; try contradiction.
  rewrite chebyshev_cons. destruct Hin as [E | Hin].
  - inversion E; subst. lia.
  - specialize (IH q a b Hin). lia.
Qed.

Lemma chebyshev_symmetric : forall p q, Spec.chebyshev_length q p = Spec.chebyshev_length p q.
Proof.
  induction p as [| a p IH]; intros [| b q]; try reflexivity.
  rewrite !chebyshev_cons, IH. lia.
Qed.

Lemma chebyshev_zero : forall p q, length p = length q ->
  Spec.chebyshev_length p q = 0 -> p = q.
Proof.
  induction p as [| a p IH]; intros [| b q] Hl Hz; simpl in Hl; try (reflexivity || lia).
  rewrite chebyshev_cons in Hz. pose proof (chebyshev_nonneg p q).
  rewrite (IH q) by lia. f_equal. lia.
Qed.

(* ---- lists of pairs ---- *)

Lemma map_fst_combine : forall (p q : list Z), length p = length q -> map fst (combine p q) = p.
Proof.
  induction p as [| a p IH]; intros [| b q] Hl; simpl in *; try (reflexivity || lia).
  rewrite IH by lia. reflexivity.
Qed.

Lemma map_snd_combine : forall (p q : list Z), length p = length q -> map snd (combine p q) = q.
Proof.
  induction p as [| a p IH]; intros [| b q] Hl; simpl in *; try (reflexivity || lia).
  rewrite IH by lia. reflexivity.
Qed.

Lemma combine_map : forall (f g : Z * Z -> Z) (l : list (Z * Z)),
  combine (map f l) (map g l) = map (fun ab => (f ab, g ab)) l.
Proof. induction l; simpl; congruence. Qed.

Lemma combine_swap : forall (p q : list Z),
  combine q p = map (fun ab => (snd ab, fst ab)) (combine p q).
Proof. induction p as [| a p IH]; intros [| b q]; simpl; try rewrite IH; reflexivity. Qed.

(* ---- the voxel and the line ---- *)

Lemma voxel_is_map : forall p q i n t,
  Spec.voxel_ p q i n t
  = map (fun ab => Spec.coordinate (fst ab) (snd ab) i (Z.max 1 n) t) (combine p q)
  \/ n < 0.
Proof.
  intros. destruct (Z_lt_le_dec n 0) as [H | H]; [right; exact H | left].
  unfold Spec.voxel_, Spec.rounded_voxel.
  replace (if n =? 0 then 1 else n) with (Z.max 1 n) by (cases; lia).
  apply map_ext_in. intros [a b] _. reflexivity.
Qed.

Lemma voxel_map : forall p q i t,
  Spec.voxel_ p q i (Spec.chebyshev_length p q) t
  = map (fun ab => Spec.coordinate (fst ab) (snd ab) i (Z.max 1 (Spec.chebyshev_length p q)) t)
        (combine p q).
Proof.
  intros. destruct (voxel_is_map p q i (Spec.chebyshev_length p q) t) as [H | H]; [exact H |].
  pose proof (chebyshev_nonneg p q). lia.
Qed.

Lemma line_length : forall p q t,
  length (line p q t) = S (Z.to_nat (Spec.chebyshev_length p q)).
Proof. intros. unfold line. rewrite map_length, seq_length. reflexivity. Qed.

Lemma line_nth : forall p q t j, (j <= Z.to_nat (Spec.chebyshev_length p q))%nat ->
  nth j (line p q t) [] = Spec.voxel_ p q (Z.of_nat j) (Spec.chebyshev_length p q) t.
Proof.
  intros p q t j Hj. set (n := Spec.chebyshev_length p q) in *.
  rewrite (nth_indep _ [] (Spec.voxel_ p q (Z.of_nat 0) n t)) by (rewrite line_length; lia).
  unfold line. fold n.
  pose proof (map_nth (fun i => Spec.voxel_ p q (Z.of_nat i) n t) (seq 0 (S (Z.to_nat n))) 0%nat j)
    as H. cbn beta in H. rewrite H, seq_nth by lia. reflexivity.
Qed.

Lemma line_voxel : forall p q t i, (i <= Z.to_nat (Spec.chebyshev_length p q))%nat ->
  nth i (line p q t) []
  = map (fun ab => Spec.coordinate (fst ab) (snd ab) (Z.of_nat i)
                     (Z.max 1 (Spec.chebyshev_length p q)) t) (combine p q).
Proof. intros. rewrite line_nth by assumption. apply voxel_map. Qed.

Lemma vadd_map : forall (f g : Z * Z -> Z) l,
  vadd (map f l) (map g l) = map (fun ab => f ab + g ab) l.
Proof. intros. unfold vadd. rewrite combine_map, map_map. reflexivity. Qed.

Lemma nth_map_combine : forall (f : Z * Z -> Z) (p q : list Z) k,
  length p = length q -> (k < length p)%nat ->
  nth k (map f (combine p q)) 0 = f (nth k p 0, nth k q 0).
Proof.
  intros f p q k Hl Hk.
  rewrite (nth_indep _ 0 (f (0, 0))) by (rewrite map_length, combine_length; lia).
  rewrite map_nth, combine_nth by assumption. reflexivity.
Qed.

Lemma same_when_zero : forall p q a b, Spec.chebyshev_length p q = 0 ->
  In (a, b) (combine p q) -> b = a.
Proof. intros p q a b H0 Hin. pose proof (chebyshev_bounds p q a b Hin). lia. Qed.

(* ---- the line's properties, one lemma each (n = chebyshev_length p q) ---- *)

Section Line.
Variables p q : list Z.
Hypothesis Hl : length p = length q.
Let n := Spec.chebyshev_length p q.
Let L := line p q Spec.Symmetric.

Lemma n_nonneg : 0 <= n.
Proof. apply chebyshev_nonneg. Qed.

Lemma line_first : nth 0 L [] = p.
Proof.
  unfold L. rewrite line_voxel by lia.
  transitivity (map fst (combine p q)); [| apply map_fst_combine; assumption].
  apply map_ext_in. intros [a b] _. apply coordinate_start. lia.
Qed.

Lemma line_last : nth (Z.to_nat n) L [] = q.
Proof.
  pose proof n_nonneg. destruct (Z.eq_dec n 0) as [Z0 | Z0].
  - rewrite Z0. change (Z.to_nat 0) with 0%nat. rewrite line_first.
    apply chebyshev_zero; assumption.
  - unfold L. rewrite line_voxel by (unfold n in *; lia). fold n.
    transitivity (map snd (combine p q)); [| apply map_snd_combine; assumption].
    apply map_ext_in. intros [a b] _. simpl.
    rewrite Z2Nat.id by lia. replace (Z.max 1 n) with n by lia.
    apply coordinate_end. lia.
Qed.

Lemma line_within_half : forall i k, (i <= Z.to_nat n)%nat -> (k < length p)%nat ->
  length (nth i L []) = length p
  /\ Z.abs (2 * (Z.max 1 n * nth k (nth i L []) 0
                 - Spec.numerator (nth k p 0) (nth k q 0) (Z.of_nat i) (Z.max 1 n)))
     <= Z.max 1 n.
Proof.
  intros i k Hi Hk. unfold L. rewrite line_voxel by assumption. fold n. split.
  - rewrite map_length, combine_length. lia.
  - rewrite nth_map_combine by assumption. simpl. apply coordinate_within_half. lia.
Qed.

Lemma line_central_symmetry : forall i, (i <= Z.to_nat n)%nat -> (2 * i <> Z.to_nat n)%nat ->
  vadd (nth i L []) (nth (Z.to_nat n - i) L []) = vadd p q.
Proof.
  intros i Hi Hmid. pose proof n_nonneg.
  assert (Hpos : 1 <= n) by (destruct (Z.eq_dec n 0) as [Z0 | Z0]; [| lia];
                             exfalso; rewrite Z0 in Hi, Hmid; simpl in Hi, Hmid; lia).
  unfold L. rewrite !line_voxel by lia. fold n. rewrite vadd_map.
  unfold vadd. apply map_ext_in. intros [a b] Hin. simpl.
  pose proof (chebyshev_bounds p q a b Hin) as Hb. fold n in Hb.
  replace (Z.max 1 n) with n by lia.
  rewrite Nat2Z.inj_sub, Z2Nat.id by lia.
  apply SpecLink.spec_central_symmetry; lia.
Qed.

Lemma line_middle : forall i, (2 * i = Z.to_nat n)%nat -> nth i L [] = vmid p q.
Proof.
  intros i Hmid. pose proof n_nonneg. unfold L. rewrite line_voxel by lia. fold n.
  unfold vmid. apply map_ext_in. intros [a b] Hin. simpl.
  destruct (Z.eq_dec n 0) as [Z0 | Z0].
  - assert (i = 0%nat) by (rewrite Z0 in Hmid; simpl in Hmid; lia). subst i.
    rewrite (same_when_zero p q a b Z0 Hin), coordinate_start by lia.
    replace (a + a) with (a * 2) by ring. rewrite Z.div_mul by lia. reflexivity.
  - replace (Z.max 1 n) with (2 * Z.of_nat i) by lia.
    apply SpecLink.spec_middle_voxel. lia.
Qed.

Lemma line_reversal : line q p Spec.Symmetric = rev L.
Proof.
  pose proof n_nonneg.
  assert (Hqp : Spec.chebyshev_length q p = n) by apply chebyshev_symmetric.
  apply nth_ext with (d := []) (d' := []).
  - unfold L. rewrite rev_length, !line_length, Hqp. reflexivity.
  - intros j Hj. unfold L in *. rewrite line_length, Hqp in Hj.
    rewrite rev_nth by (rewrite line_length; fold n; lia). rewrite line_length. fold n.
    replace (S (Z.to_nat n) - S j)%nat with (Z.to_nat n - j)%nat by lia.
    rewrite line_voxel by (rewrite Hqp; lia). rewrite line_voxel by (fold n; lia).
    rewrite Hqp. fold n.
    rewrite combine_swap, map_map. apply map_ext_in. intros [a b] Hin. simpl.
    destruct (Z.eq_dec n 0) as [Z0 | Z0].
    + assert (j = 0%nat) by (rewrite Z0 in Hj; simpl in Hj; lia). subst j.
      replace (Z.of_nat (Z.to_nat n - 0)) with 0 by (rewrite Z0; reflexivity).
      rewrite (same_when_zero p q a b Z0 Hin), !coordinate_start by lia. reflexivity.
    + replace (Z.max 1 n) with n by lia.
      replace (Z.of_nat (Z.to_nat n - j)) with (n - Z.of_nat j) by lia.
      apply coordinate_reversal. lia.
Qed.

End Line.

(* ---- the theorem ---- *)

(* For all p, q in Z^D (any D), with n = max_k |q_k - p_k| and V(i) the i-th element
   of the list `line p q Symmetric`:
   - n is the maximum of |q_k - p_k| (the generated chebyshev_length);
   - the line has n + 1 voxels, V(0) = p and V(n) = q;
   - every V(i) has D coordinates, each within 1/2 of c_k(i) = numerator_k / n
     (|2 (n V_k(i) - numerator_k)| <= n; for n = 0 the one voxel is p, read with n = 1);
   - central symmetry V(i) + V(n - i) = p + q for every i with 2i <> n;
   - the middle voxel (2i = n) is floor((p + q) / 2) coordinatewise;
   - reversal invariance: the line from q to p is the reversed line from p to q. *)
Theorem voxline_symmetric_line : forall p q : list Z,
  length p = length q ->
  let n := Spec.chebyshev_length p q in
  let L := line p q Spec.Symmetric in
  let V := fun i : nat => nth i L [] in
  n = fold_right (fun ab m => Z.max (Z.abs (snd ab - fst ab)) m) 0 (combine p q)
  /\ length L = S (Z.to_nat n)
  /\ V 0%nat = p
  /\ V (Z.to_nat n) = q
  /\ (forall i k, (i <= Z.to_nat n)%nat -> (k < length p)%nat ->
        length (V i) = length p
        /\ Z.abs (2 * (Z.max 1 n * nth k (V i) 0
                       - Spec.numerator (nth k p 0) (nth k q 0) (Z.of_nat i) (Z.max 1 n)))
           <= Z.max 1 n)
  /\ (forall i, (i <= Z.to_nat n)%nat -> (2 * i <> Z.to_nat n)%nat ->
        vadd (V i) (V (Z.to_nat n - i)%nat) = vadd p q)
  /\ (forall i, (2 * i = Z.to_nat n)%nat -> V i = vmid p q)
  /\ line q p Spec.Symmetric = rev L.
Proof.
  intros p q Hl n L V.
  split; [apply chebyshev_is_max |].
  split; [apply line_length |].
  split; [apply line_first; exact Hl |].
  split; [apply line_last; exact Hl |].
  split; [intros; apply line_within_half; assumption |].
  split; [intros; apply line_central_symmetry; assumption |].
  split; [intros; apply line_middle; assumption |].
  apply line_reversal; assumption.
Qed.

Print Assumptions voxline_symmetric_line.
