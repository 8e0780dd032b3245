; voxline lemma kaufman-step-ceil (5a Kaufman step)
; claim: ceil policy: one step of reference.kaufman.step (with its tie_up) from invariant (I) at j emits Y(j) and re-establishes (I) at j+1; (I) holds at j=1
; formula: y = Y(j-1), err = 2jv - (2y+1)u, 1 <= j <= u  =>  step(...) = (err', y') with y' = Y(j), err' = 2(j+1)v - (2y'+1)u; and Y(0) = 0
; bound: unbounded
; world coordinates: reference._walk applies this step to every minor axis in world coordinates (p_k + s*y, reflected = s < 0, odd_here from the world voxel), which is the frame argument of voxline.proofs.model.
; ties to: code: voxline.reference.kaufman.step and tie_up evaluated on z3 terms, against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (and (= (* (* 2 u) yup_zero) (+ (* 2 0 v) u)) reflected)) (a!2 (ite (> err 0) true (ite (= err 0) (ite reflected false true) false))) (a!3 (and (= (* (* 2 u) yup_now) (+ (* 2 j v) u)) reflected))) (let ((a!4 (ite a!2 (+ err (- (* 2 v) (* 2 u))) (+ err (* 2 v)))) (a!5 (+ (* 2 (ite a!2 (+ y 1) y)) 1))) (let ((a!6 (= a!4 (- (* 2 (+ j 1) v) (* a!5 u))))) (and (= (ite a!1 (- yup_zero 1) yup_zero) 0) (= (ite a!2 (+ y 1) y) (ite a!3 (- yup_now 1) yup_now)) a!6))))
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
(declare-fun reflected () Bool)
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
 (let ((?x29 (* 2 j)))
 (let ((?x30 (* ?x29 v)))
 (let ((?x31 (+ ?x30 u)))
 (let ((?x19 (* 2 u)))
 (let ((?x32 (* ?x19 yup_now)))
 (<= ?x32 ?x31)))))))
(assert
 (let ((?x29 (* 2 j)))
 (let ((?x30 (* ?x29 v)))
 (let ((?x31 (+ ?x30 u)))
 (< ?x31 (+ (* (* 2 u) yup_now) (* 2 u)))))))
(assert
 (let ((?x44 (+ (* (* 2 0) v) u)))
 (let ((?x19 (* 2 u)))
 (let ((?x45 (* ?x19 yup_zero)))
 (<= ?x45 ?x44)))))
(assert
 (let ((?x44 (+ (* (* 2 0) v) u)))
 (< ?x44 (+ (* (* 2 u) yup_zero) (* 2 u)))))
(assert
 (let ((?x18 (+ (* (* 2 (- j 1)) v) u)))
 (let ((?x19 (* 2 u)))
 (let ((?x20 (* ?x19 yup_prev)))
 (= y (ite (and (= ?x20 ?x18) reflected) (- yup_prev 1) yup_prev))))))
(assert
 (= err (- (* (* 2 j) v) (* (+ (* 2 y) 1) u))))
(assert
 (let (($x68 (ite (> err 0) true (ite (= err 0) (ite reflected false true) false))))
(let ((?x73 (ite $x68 (+ y 1) y)))
(let ((?x82 (- (* (* 2 (+ j 1)) v) (* (+ (* 2 ?x73) 1) u))))
(let ((?x71 (ite $x68 (+ err (- (* 2 v) (* 2 u))) (+ err (* 2 v)))))
(let (($x37 (and (= (* (* 2 u) yup_now) (+ (* (* 2 j) v) u)) reflected)))
(let ((?x39 (ite $x37 (- yup_now 1) yup_now)))
(let (($x50 (and (= (* (* 2 u) yup_zero) (+ (* (* 2 0) v) u)) reflected)))
(let (($x84 (and (= (ite $x50 (- yup_zero 1) yup_zero) 0) (= ?x73 ?x39) (= ?x71 ?x82))))
(not $x84))))))))))
(check-sat)
