; voxline lemma reversal-even (2 reversal)
; the cvc5 formulation (candidate) of reversal-even.smt2: yup_backward is given as mirror_yup(yup_forward) = (tie ? v + 1 - yup_forward : v - yup_forward) and its division inequalities move into the claim (cvc5 answers unknown on the original, with both quotients free); the file declares the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its budget even on the parity fact (v - y) mod 2 of the tie rule, which it proves at once under ALL
; why it is the same claim: the original query with a division supplied as a candidate quotient whose definition is part of the claim; Euclidean division is unique (divmod-unique), so the candidate is the quotient the original query leaves free
; claim: even policy: the line from q to p is the line from p to q reversed
; formula: forall u, v, i, reflected, p_odd: Y_even(i) + Y'_even(u-i) = v (Y' on the reversed axis: reflected' = not reflected, p_odd' = p_odd xor v odd)
; bound: unbounded
; world coordinates: Per axis the forward value is p_k + s*Y(i) and the reverse value at n-i is q_k - s*Y'(n-i) = p_k + s*(v - Y'(n-i)); equal iff Y(i) + Y'(n-i) == v. Every coordinate is rounded on its own with the same n, so the voxels are equal.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= (* (* 2 u) yup_backward) (+ (* 2 (- u i) v) u))) (a!2 (< (+ (* 2 (- u i) v) u) (+ (* (* 2 u) yup_backward) (* 2 u)))) (a!3 (xor p_odd (= (mod (- yup_forward 1) 2) 1))) (a!5 (= (* (* 2 u) yup_backward) (+ (* 2 (- u i) v) u))) (a!6 (xor p_odd (= (mod v 2) 1) (= (mod (- yup_backward 1) 2) 1)))) (let ((a!4 (and (= (* (* 2 u) yup_forward) (+ (* 2 i v) u)) (not a!3)))) (let ((a!7 (+ (ite a!4 (- yup_forward 1) yup_forward) (ite (and a!5 (not a!6)) (- yup_backward 1) yup_backward)))) (and a!1 a!2 (= a!7 v)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic ALL)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun yup_forward () Int)
(declare-fun yup_backward () Int)
(declare-fun p_odd () Bool)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= i 0))
(assert
 (<= i u))
(assert
 (let ((?x19 (+ (* (* 2 i) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x21 (* ?x20 yup_forward)))
 (<= ?x21 ?x19)))))
(assert
 (let ((?x19 (+ (* (* 2 i) v) u)))
 (< ?x19 (+ (* (* 2 u) yup_forward) (* 2 u)))))
(assert
 (let ((?x19 (+ (* (* 2 i) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x21 (* ?x20 yup_forward)))
 (let (($x25 (= ?x21 ?x19)))
 (= yup_backward (ite $x25 (- (+ v 1) yup_forward) (- v yup_forward))))))))
(assert
 (let ((?x45 (- yup_backward 1)))
(let (($x49 (xor (xor p_odd (= (mod v 2) 1)) (= (mod ?x45 2) 1))))
(let ((?x43 (+ (* (* 2 (- u i)) v) u)))
(let ((?x20 (* 2 u)))
(let ((?x40 (* ?x20 yup_backward)))
(let ((?x51 (ite (and (= ?x40 ?x43) (not $x49)) ?x45 yup_backward)))
(let ((?x26 (- yup_forward 1)))
(let ((?x19 (+ (* (* 2 i) v) u)))
(let ((?x21 (* ?x20 yup_forward)))
(let (($x25 (= ?x21 ?x19)))
(let ((?x32 (ite (and $x25 (not (xor p_odd (= (mod ?x26 2) 1)))) ?x26 yup_forward)))
(let (($x63 (and (<= ?x40 ?x43) (< ?x43 (+ ?x40 ?x20)) (= (+ ?x32 ?x51) v))))
(not $x63))))))))))))))
(check-sat)
