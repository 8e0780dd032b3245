; voxline lemma fast-span-step-ceil (5b fast span step)
; claim: ceil policy: from invariant S(y), fast.spans.change_point gives the spec's change point c_y and span_step gives S(y+1); first_state gives S(0)
; formula: S(y): 2v*q <= (2y+1)u < 2v*q + 2v, rem = (2y+1)u - 2v*q, 0 <= y < v  =>  Y(c-1) = y, Y(c) = y+1 for c = change_point(q, rem, tie_up(y)); S(y+1) for span_step(q, rem, a, b, 2v); S(0) for (u div 2v, u mod 2v)
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans functions evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= (* (* 2 v) (div u (* 2 v))) (* (+ (* 2 0) 1) u))) (a!2 (+ (* (* 2 v) (div u (* 2 v))) (* 2 v))) (a!4 (- (* (+ (* 2 0) 1) u) (* (* 2 v) (div u (* 2 v))))) (a!5 (ite (= rem 0) (ite (ite reflected false true) q (+ q 1)) (+ q 1))) (a!8 (ite (>= (+ rem (* 2 r)) (* 2 v)) (+ (+ q a) 1) (+ q a))) (a!9 (* (+ (* 2 (+ y 1)) 1) u)) (a!11 (ite (>= (+ rem (* 2 r)) (* 2 v)) (- (+ rem (* 2 r)) (* 2 v)) (+ rem (* 2 r))))) (let ((a!3 (< (* (+ (* 2 0) 1) u) a!2)) (a!6 (= (* (* 2 u) yup_c_before) (+ (* 2 (- a!5 1) v) u))) (a!7 (and (= (* (* 2 u) yup_c_at) (+ (* 2 a!5 v) u)) reflected)) (a!10 (< a!9 (+ (* (* 2 v) a!8) (* 2 v)))) (a!12 (= a!11 (- a!9 (* (* 2 v) a!8))))) (and a!1 a!3 (= (mod u (* 2 v)) a!4) (>= a!5 1) (<= a!5 u) (= (ite (and a!6 reflected) (- yup_c_before 1) yup_c_before) y) (= (ite a!7 (- yup_c_at 1) yup_c_at) (+ y 1)) (<= (* (* 2 v) a!8) a!9) a!10 a!12)))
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
(declare-fun reflected () Bool)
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
 (let ((?x61 (+ q 1)))
 (let (($x59 (= rem 0)))
 (let ((?x63 (ite $x59 (ite (ite reflected false true) q ?x61) ?x61)))
 (let ((?x68 (+ (* (* 2 (- ?x63 1)) v) u)))
 (let ((?x44 (* 2 u)))
 (let ((?x69 (* ?x44 yup_c_before)))
 (<= ?x69 ?x68))))))))
(assert
 (let ((?x61 (+ q 1)))
 (let (($x59 (= rem 0)))
 (let ((?x63 (ite $x59 (ite (ite reflected false true) q ?x61) ?x61)))
 (let ((?x68 (+ (* (* 2 (- ?x63 1)) v) u)))
 (< ?x68 (+ (* (* 2 u) yup_c_before) (* 2 u))))))))
(assert
 (let ((?x61 (+ q 1)))
 (let (($x59 (= rem 0)))
 (let ((?x63 (ite $x59 (ite (ite reflected false true) q ?x61) ?x61)))
 (let ((?x80 (+ (* (* 2 ?x63) v) u)))
 (let ((?x44 (* 2 u)))
 (let ((?x81 (* ?x44 yup_c_at)))
 (<= ?x81 ?x80))))))))
(assert
 (let ((?x61 (+ q 1)))
 (let (($x59 (= rem 0)))
 (let ((?x63 (ite $x59 (ite (ite reflected false true) q ?x61) ?x61)))
 (let ((?x80 (+ (* (* 2 ?x63) v) u)))
 (< ?x80 (+ (* (* 2 u) yup_c_at) (* 2 u))))))))
(assert
 (let ((?x54 (+ q a)))
(let ((?x27 (* 2 v)))
(let ((?x50 (* 2 r)))
(let ((?x52 (+ rem ?x50)))
(let (($x53 (>= ?x52 ?x27)))
(let ((?x110 (* ?x27 (ite $x53 (+ ?x54 1) ?x54))))
(let ((?x109 (* (+ (* 2 (+ y 1)) 1) u)))
(let (($x116 (and (<= ?x110 ?x109) (< ?x109 (+ ?x110 ?x27)) (= (ite $x53 (- ?x52 ?x27) ?x52) (- ?x109 ?x110)))))
(let ((?x92 (+ y 1)))
(let ((?x61 (+ q 1)))
(let (($x59 (= rem 0)))
(let ((?x63 (ite $x59 (ite (ite reflected false true) q ?x61) ?x61)))
(let ((?x80 (+ (* (* 2 ?x63) v) u)))
(let ((?x44 (* 2 u)))
(let ((?x81 (* ?x44 yup_c_at)))
(let (($x93 (= (ite (and (= ?x81 ?x80) reflected) (- yup_c_at 1) yup_c_at) ?x92)))
(let ((?x68 (+ (* (* 2 (- ?x63 1)) v) u)))
(let ((?x69 (* ?x44 yup_c_before)))
(let ((?x76 (ite (and (= ?x69 ?x68) reflected) (- yup_c_before 1) yup_c_before)))
(let ((?x96 (mod u ?x27)))
(let (($x105 (= ?x96 (- (* (+ (* 2 0) 1) u) (* ?x27 (div u ?x27))))))
(let ((?x99 (* (+ (* 2 0) 1) u)))
(let (($x106 (and (<= (* ?x27 (div u ?x27)) ?x99) (< ?x99 (+ (* ?x27 (div u ?x27)) ?x27)) $x105)))
(let (($x117 (and $x106 (and (>= ?x63 1) (<= ?x63 u) (= ?x76 y) $x93) $x116)))
(not $x117))))))))))))))))))))))))))
(check-sat)
