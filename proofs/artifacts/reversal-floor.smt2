; voxline lemma reversal-floor (2 reversal)
; claim: floor policy: the line from q to p is the line from p to q reversed
; formula: forall u, v, i, reflected, p_odd: Y_floor(i) + Y'_floor(u-i) = v (Y' on the reversed axis: reflected' = not reflected, p_odd' = p_odd xor v odd)
; bound: unbounded
; world coordinates: Per axis the forward value is p_k + s*Y(i) and the reverse value at n-i is q_k - s*Y'(n-i) = p_k + s*(v - Y'(n-i)); equal iff Y(i) + Y'(n-i) == v. Every coordinate is rounded on its own with the same n, so the voxels are equal.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (and (= (* (* 2 u) yup_forward) (+ (* 2 i v) u)) (not reflected))) (a!2 (= (* (* 2 u) yup_backward) (+ (* 2 (- u i) v) u)))) (let ((a!3 (ite (and a!2 (not (not reflected))) (- yup_backward 1) yup_backward))) (= (+ (ite a!1 (- yup_forward 1) yup_forward) a!3) v)))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun yup_forward () Int)
(declare-fun yup_backward () Int)
(declare-fun reflected () Bool)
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
 (let ((?x33 (+ (* (* 2 (- u i)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x34 (* ?x20 yup_backward)))
 (<= ?x34 ?x33)))))
(assert
 (let ((?x33 (+ (* (* 2 (- u i)) v) u)))
 (< ?x33 (+ (* (* 2 u) yup_backward) (* 2 u)))))
(assert
 (let ((?x33 (+ (* (* 2 (- u i)) v) u)))
(let ((?x20 (* 2 u)))
(let ((?x34 (* ?x20 yup_backward)))
(let ((?x42 (ite (and (= ?x34 ?x33) (not (not reflected))) (- yup_backward 1) yup_backward)))
(let (($x9 (not reflected)))
(let ((?x28 (ite (and (= (* ?x20 yup_forward) (+ (* (* 2 i) v) u)) $x9) (- yup_forward 1) yup_forward)))
(let (($x50 (= (+ ?x28 ?x42) v)))
(not $x50)))))))))
(check-sat)
