; voxline lemma reversal-even (2 reversal)
; claim: even policy: the line from q to p is the line from p to q reversed
; formula: forall u, v, i, reflected, p_odd: Y_even(i) + Y'_even(u-i) = v (Y' on the reversed axis: reflected' = not reflected, p_odd' = p_odd xor v odd)
; bound: unbounded
; world coordinates: Per axis the forward value is p_k + s*Y(i) and the reverse value at n-i is q_k - s*Y'(n-i) = p_k + s*(v - Y'(n-i)); equal iff Y(i) + Y'(n-i) == v. Every coordinate is rounded on its own with the same n, so the voxels are equal.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (xor p_odd (= (mod (- yup_forward 1) 2) 1))) (a!3 (= (* (* 2 u) yup_backward) (+ (* 2 (- u i) v) u))) (a!4 (xor p_odd (= (mod v 2) 1) (= (mod (- yup_backward 1) 2) 1)))) (let ((a!2 (and (= (* (* 2 u) yup_forward) (+ (* 2 i v) u)) (not a!1)))) (let ((a!5 (+ (ite a!2 (- yup_forward 1) yup_forward) (ite (and a!3 (not a!4)) (- yup_backward 1) yup_backward)))) (= a!5 v))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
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
 (let ((?x37 (+ (* (* 2 (- u i)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x38 (* ?x20 yup_backward)))
 (<= ?x38 ?x37)))))
(assert
 (let ((?x37 (+ (* (* 2 (- u i)) v) u)))
 (< ?x37 (+ (* (* 2 u) yup_backward) (* 2 u)))))
(assert
 (let ((?x43 (- yup_backward 1)))
(let (($x47 (xor (xor p_odd (= (mod v 2) 1)) (= (mod ?x43 2) 1))))
(let ((?x37 (+ (* (* 2 (- u i)) v) u)))
(let ((?x20 (* 2 u)))
(let ((?x38 (* ?x20 yup_backward)))
(let ((?x49 (ite (and (= ?x38 ?x37) (not $x47)) ?x43 yup_backward)))
(let ((?x26 (- yup_forward 1)))
(let (($x31 (and (= (* ?x20 yup_forward) (+ (* (* 2 i) v) u)) (not (xor p_odd (= (mod ?x26 2) 1))))))
(let ((?x32 (ite $x31 ?x26 yup_forward)))
(let (($x57 (= (+ ?x32 ?x49) v)))
(not $x57))))))))))))
(check-sat)
