; voxline lemma fast-span-step-end (5b fast span step)
; claim: end policy: from invariant S(y), fast.spans.change_point gives the spec's change point c_y and span_step gives S(y+1); first_state gives S(0)
; formula: S(y): 2v*q <= (2y+1)u < 2v*q + 2v, rem = (2y+1)u - 2v*q, 0 <= y < v  =>  Y(c-1) = y, Y(c) = y+1 for c = change_point(q, rem, tie_up(y)); S(y+1) for span_step(q, rem, a, b, 2v); S(0) for (u div 2v, u mod 2v)
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans functions evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= (* (* 2 v) (div u (* 2 v))) (* (+ (* 2 0) 1) u))) (a!2 (+ (* (* 2 v) (div u (* 2 v))) (* 2 v))) (a!4 (- (* (+ (* 2 0) 1) u) (* (* 2 v) (div u (* 2 v))))) (a!5 (* 2 (- (ite (= rem 0) q (+ q 1)) 1) v)) (a!7 (+ (* 2 (ite (= rem 0) q (+ q 1)) v) u)) (a!9 (ite (>= (+ rem (* 2 r)) (* 2 v)) (+ (+ q a) 1) (+ q a))) (a!10 (* (+ (* 2 (+ y 1)) 1) u)) (a!12 (ite (>= (+ rem (* 2 r)) (* 2 v)) (- (+ rem (* 2 r)) (* 2 v)) (+ rem (* 2 r))))) (let ((a!3 (< (* (+ (* 2 0) 1) u) a!2)) (a!6 (and (= (* (* 2 u) yup_c_before) (+ a!5 u)) false)) (a!8 (and (= (* (* 2 u) yup_c_at) a!7) false)) (a!11 (< a!10 (+ (* (* 2 v) a!9) (* 2 v)))) (a!13 (= a!12 (- a!10 (* (* 2 v) a!9))))) (and a!1 a!3 (= (mod u (* 2 v)) a!4) (>= (ite (= rem 0) q (+ q 1)) 1) (<= (ite (= rem 0) q (+ q 1)) u) (= (ite a!6 (- yup_c_before 1) yup_c_before) y) (= (ite a!8 (- yup_c_at 1) yup_c_at) (+ y 1)) (<= (* (* 2 v) a!9) a!10) a!11 a!13)))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun y () Int)
(declare-fun q () Int)
(declare-fun rem () Int)
(declare-fun r () Int)
(declare-fun a () Int)
(declare-fun r2 () Int)
(declare-fun a2 () Int)
(declare-fun yup_c_before () Int)
(declare-fun yup_c_at () Int)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= v 1))
(assert
 (<= v (- u 1)))
(assert
 (>= y 0))
(assert
 (<= y (- v 1)))
(assert
 (let (($x33 (= rem (- (* (+ (* 2 y) 1) u) (* (* 2 v) q)))))
 (let ((?x26 (* (+ (* 2 y) 1) u)))
 (and (<= (* (* 2 v) q) ?x26) (< ?x26 (+ (* (* 2 v) q) (* 2 v))) $x33))))
(assert
 (= u (+ (* v a) r)))
(assert
 (>= r 0))
(assert
 (< r v))
(assert
 (let ((?x44 (* 2 u)))
 (= ?x44 (+ (* v a2) r2))))
(assert
 (>= r2 0))
(assert
 (< r2 v))
(assert
 (let ((?x66 (+ (* (* 2 (- (ite (= rem 0) q (+ q 1)) 1)) v) u)))
 (let ((?x44 (* 2 u)))
 (let ((?x67 (* ?x44 yup_c_before)))
 (<= ?x67 ?x66)))))
(assert
 (let ((?x66 (+ (* (* 2 (- (ite (= rem 0) q (+ q 1)) 1)) v) u)))
 (< ?x66 (+ (* (* 2 u) yup_c_before) (* 2 u)))))
(assert
 (let ((?x78 (+ (* (* 2 (ite (= rem 0) q (+ q 1))) v) u)))
 (let ((?x44 (* 2 u)))
 (let ((?x79 (* ?x44 yup_c_at)))
 (<= ?x79 ?x78)))))
(assert
 (let ((?x78 (+ (* (* 2 (ite (= rem 0) q (+ q 1))) v) u)))
 (< ?x78 (+ (* (* 2 u) yup_c_at) (* 2 u)))))
(assert
 (let ((?x54 (+ q a)))
(let ((?x27 (* 2 v)))
(let ((?x50 (* 2 r)))
(let ((?x52 (+ rem ?x50)))
(let (($x53 (>= ?x52 ?x27)))
(let ((?x108 (* ?x27 (ite $x53 (+ ?x54 1) ?x54))))
(let ((?x107 (* (+ (* 2 (+ y 1)) 1) u)))
(let (($x114 (and (<= ?x108 ?x107) (< ?x107 (+ ?x108 ?x27)) (= (ite $x53 (- ?x52 ?x27) ?x52) (- ?x107 ?x108)))))
(let ((?x90 (+ y 1)))
(let ((?x78 (+ (* (* 2 (ite (= rem 0) q (+ q 1))) v) u)))
(let ((?x44 (* 2 u)))
(let ((?x79 (* ?x44 yup_c_at)))
(let (($x91 (= (ite (and (= ?x79 ?x78) false) (- yup_c_at 1) yup_c_at) ?x90)))
(let ((?x66 (+ (* (* 2 (- (ite (= rem 0) q (+ q 1)) 1)) v) u)))
(let ((?x67 (* ?x44 yup_c_before)))
(let ((?x74 (ite (and (= ?x67 ?x66) false) (- yup_c_before 1) yup_c_before)))
(let (($x92 (and (>= (ite (= rem 0) q (+ q 1)) 1) (<= (ite (= rem 0) q (+ q 1)) u) (= ?x74 y) $x91)))
(let ((?x94 (mod u ?x27)))
(let (($x103 (= ?x94 (- (* (+ (* 2 0) 1) u) (* ?x27 (div u ?x27))))))
(let ((?x97 (* (+ (* 2 0) 1) u)))
(let (($x104 (and (<= (* ?x27 (div u ?x27)) ?x97) (< ?x97 (+ (* ?x27 (div u ?x27)) ?x27)) $x103)))
(let (($x115 (and $x104 $x92 $x114)))
(not $x115))))))))))))))))))))))))
(check-sat)
