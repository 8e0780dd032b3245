; voxline lemma kaufman-step-even (5a Kaufman step)
; claim: even policy: one step of reference.kaufman.step (with its tie_up) from invariant (I) at j emits Y(j) and re-establishes (I) at j+1; (I) holds at j=1
; formula: y = Y(j-1), err = 2jv - (2y+1)u, 1 <= j <= u  =>  step(...) = (err', y') with y' = Y(j), err' = 2(j+1)v - (2y'+1)u; and Y(0) = 0
; bound: unbounded
; world coordinates: reference._walk applies this step to every minor axis in world coordinates (p_k + s*y, reflected = s < 0, odd_here from the world voxel), which is the frame argument of voxline.proofs.model.
; ties to: code: voxline.reference.kaufman.step and tie_up evaluated on z3 terms, against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (xor p_odd (= (mod (- yup_zero 1) 2) 1))) (a!3 (ite (= err 0) (xor p_odd (= (mod y 2) 1)) false)) (a!5 (xor p_odd (= (mod (- yup_now 1) 2) 1)))) (let ((a!2 (and (= (* (* 2 u) yup_zero) (+ (* 2 0 v) u)) (not a!1))) (a!4 (ite (ite (> err 0) true a!3) (+ y 1) y)) (a!6 (and (= (* (* 2 u) yup_now) (+ (* 2 j v) u)) (not a!5))) (a!7 (ite (ite (> err 0) true a!3) (+ err (- (* 2 v) (* 2 u))) (+ err (* 2 v))))) (let ((a!8 (- (* 2 (+ j 1) v) (* (+ (* 2 a!4) 1) u)))) (and (= (ite a!2 (- yup_zero 1) yup_zero) 0) (= a!4 (ite a!6 (- yup_now 1) yup_now)) (= a!7 a!8)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun j () Int)
(declare-fun yup_prev () Int)
(declare-fun yup_now () Int)
(declare-fun yup_zero () Int)
(declare-fun p_odd () Bool)
(declare-fun y () Int)
(declare-fun err () Int)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= j 1))
(assert
 (<= j u))
(assert
 (let ((?x18 (+ (* (* 2 (- j 1)) v) u)))
 (let ((?x19 (* 2 u)))
 (let ((?x20 (* ?x19 yup_prev)))
 (<= ?x20 ?x18)))))
(assert
 (let ((?x18 (+ (* (* 2 (- j 1)) v) u)))
 (< ?x18 (+ (* (* 2 u) yup_prev) (* 2 u)))))
(assert
 (let ((?x33 (* 2 j)))
 (let ((?x34 (* ?x33 v)))
 (let ((?x35 (+ ?x34 u)))
 (let ((?x19 (* 2 u)))
 (let ((?x36 (* ?x19 yup_now)))
 (<= ?x36 ?x35)))))))
(assert
 (let ((?x33 (* 2 j)))
 (let ((?x34 (* ?x33 v)))
 (let ((?x35 (+ ?x34 u)))
 (< ?x35 (+ (* (* 2 u) yup_now) (* 2 u)))))))
(assert
 (let ((?x52 (+ (* (* 2 0) v) u)))
 (let ((?x19 (* 2 u)))
 (let ((?x53 (* ?x19 yup_zero)))
 (<= ?x53 ?x52)))))
(assert
 (let ((?x52 (+ (* (* 2 0) v) u)))
 (< ?x52 (+ (* (* 2 u) yup_zero) (* 2 u)))))
(assert
 (let ((?x25 (- yup_prev 1)))
 (let ((?x18 (+ (* (* 2 (- j 1)) v) u)))
 (let ((?x19 (* 2 u)))
 (let ((?x20 (* ?x19 yup_prev)))
 (let ((?x31 (ite (and (= ?x20 ?x18) (not (xor p_odd (= (mod ?x25 2) 1)))) ?x25 yup_prev)))
 (= y ?x31)))))))
(assert
 (= err (- (* (* 2 j) v) (* (+ (* 2 y) 1) u))))
(assert
 (let (($x79 (ite (> err 0) true (ite (= err 0) (xor p_odd (= (mod y 2) 1)) false))))
(let ((?x84 (ite $x79 (+ y 1) y)))
(let ((?x93 (- (* (* 2 (+ j 1)) v) (* (+ (* 2 ?x84) 1) u))))
(let ((?x82 (ite $x79 (+ err (- (* 2 v) (* 2 u))) (+ err (* 2 v)))))
(let ((?x41 (- yup_now 1)))
(let (($x42 (and (= (* (* 2 u) yup_now) (+ (* (* 2 j) v) u)) (not (xor p_odd (= (mod ?x41 2) 1))))))
(let ((?x47 (ite $x42 ?x41 yup_now)))
(let ((?x58 (- yup_zero 1)))
(let (($x59 (and (= (* (* 2 u) yup_zero) (+ (* (* 2 0) v) u)) (not (xor p_odd (= (mod ?x58 2) 1))))))
(let (($x95 (and (= (ite $x59 ?x58 yup_zero) 0) (= ?x84 ?x47) (= ?x82 ?x93))))
(not $x95))))))))))))
(check-sat)
