; voxline lemma kaufman-step-symmetric (5a Kaufman step)
; claim: symmetric policy: one step of reference.kaufman.step (with its tie_up) from invariant (I) at j emits Y(j) and re-establishes (I) at j+1; (I) holds at j=1
; formula: y = Y(j-1), err = 2jv - (2y+1)u, 1 <= j <= u  =>  step(...) = (err', y') with y' = Y(j), err' = 2(j+1)v - (2y'+1)u; and Y(0) = 0
; bound: unbounded
; world coordinates: reference._walk applies this step to every minor axis in world coordinates (p_k + s*y, reflected = s < 0, odd_here from the world voxel), which is the frame argument of voxline.proofs.model.
; ties to: code: voxline.reference.kaufman.step and tie_up evaluated on z3 terms, against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (= (* (* 2 u) yup_zero) (+ (* (* 2 0) v) u))) (a!2 (ite (< (* 2 0) u) true (ite (> (* 2 0) u) false (not reflected)))) (a!3 (ite (= j (div u 2)) (ite (= (mod u 2) 1) false reflected) false)) (a!6 (= (* (* 2 u) yup_now) (+ (* (* 2 j) v) u))) (a!7 (ite (< (* 2 j) u) true (ite (> (* 2 j) u) false (not reflected))))) (let ((a!4 (ite (= err 0) (ite (> j (div u 2)) true a!3) false))) (let ((a!5 (ite (ite (> err 0) true a!4) (+ y 1) y)) (a!8 (ite (ite (> err 0) true a!4) (+ err (- (* 2 v) (* 2 u))) (+ err (* 2 v))))) (let ((a!9 (- (* 2 (+ j 1) v) (* (+ (* 2 a!5) 1) u)))) (and (= (ite (and a!1 a!2) (- yup_zero 1) yup_zero) 0) (= a!5 (ite (and a!6 a!7) (- yup_now 1) yup_now)) (= a!8 a!9))))))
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
 (let ((?x34 (* 2 j)))
 (let ((?x35 (* ?x34 v)))
 (let ((?x36 (+ ?x35 u)))
 (let ((?x19 (* 2 u)))
 (let ((?x37 (* ?x19 yup_now)))
 (<= ?x37 ?x36)))))))
(assert
 (let ((?x34 (* 2 j)))
 (let ((?x35 (* ?x34 v)))
 (let ((?x36 (+ ?x35 u)))
 (< ?x36 (+ (* (* 2 u) yup_now) (* 2 u)))))))
(assert
 (let ((?x53 (+ (* (* 2 0) v) u)))
 (let ((?x19 (* 2 u)))
 (let ((?x54 (* ?x19 yup_zero)))
 (<= ?x54 ?x53)))))
(assert
 (let ((?x53 (+ (* (* 2 0) v) u)))
 (< ?x53 (+ (* (* 2 u) yup_zero) (* 2 u)))))
(assert
 (let (($x30 (ite (< (* 2 (- j 1)) u) true (ite (> (* 2 (- j 1)) u) false (not reflected)))))
 (let ((?x18 (+ (* (* 2 (- j 1)) v) u)))
 (let ((?x19 (* 2 u)))
 (let ((?x20 (* ?x19 yup_prev)))
 (= y (ite (and (= ?x20 ?x18) $x30) (- yup_prev 1) yup_prev)))))))
(assert
 (= err (- (* (* 2 j) v) (* (+ (* 2 y) 1) u))))
(assert
 (let (($x81 (ite (= j (div u 2)) (ite (= (mod u 2) 1) false reflected) false)))
(let (($x86 (= err 0)))
(let (($x88 (ite (> err 0) true (ite $x86 (ite (> j (div u 2)) true $x81) false))))
(let ((?x93 (ite $x88 (+ y 1) y)))
(let ((?x102 (- (* (* 2 (+ j 1)) v) (* (+ (* 2 ?x93) 1) u))))
(let ((?x91 (ite $x88 (+ err (- (* 2 v) (* 2 u))) (+ err (* 2 v)))))
(let (($x46 (ite (< (* 2 j) u) true (ite (> (* 2 j) u) false (not reflected)))))
(let (($x42 (and (= (* (* 2 u) yup_now) (+ (* (* 2 j) v) u)) $x46)))
(let ((?x48 (ite $x42 (- yup_now 1) yup_now)))
(let (($x63 (ite (< (* 2 0) u) true (ite (> (* 2 0) u) false (not reflected)))))
(let (($x59 (and (= (* (* 2 u) yup_zero) (+ (* (* 2 0) v) u)) $x63)))
(let (($x104 (and (= (ite $x59 (- yup_zero 1) yup_zero) 0) (= ?x93 ?x48) (= ?x91 ?x102))))
(not $x104))))))))))))))
(check-sat)
