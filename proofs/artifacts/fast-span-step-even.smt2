; voxline lemma fast-span-step-even (5b fast span step)
; claim: even policy: from invariant S(y), fast.spans.change_point gives the spec's change point c_y and span_step gives S(y+1); first_state gives S(0)
; formula: S(y): 2v*q <= (2y+1)u < 2v*q + 2v, rem = (2y+1)u - 2v*q, 0 <= y < v  =>  Y(c-1) = y, Y(c) = y+1 for c = change_point(q, rem, tie_up(y)); S(y+1) for span_step(q, rem, a, b, 2v); S(0) for (u div 2v, u mod 2v)
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans functions evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= (* (* 2 v) (div u (* 2 v))) (* (+ (* 2 0) 1) u))) (a!2 (+ (* (* 2 v) (div u (* 2 v))) (* 2 v))) (a!4 (- (* (+ (* 2 0) 1) u) (* (* 2 v) (div u (* 2 v))))) (a!5 (= (mod (+ (ite p_odd 1 0) y) 2) 1)) (a!8 (xor p_odd (= (mod (- yup_c_before 1) 2) 1))) (a!10 (xor p_odd (= (mod (- yup_c_at 1) 2) 1))) (a!12 (ite (>= (+ rem (* 2 r)) (* 2 v)) (+ (+ q a) 1) (+ q a))) (a!13 (* (+ (* 2 (+ y 1)) 1) u)) (a!15 (ite (>= (+ rem (* 2 r)) (* 2 v)) (- (+ rem (* 2 r)) (* 2 v)) (+ rem (* 2 r))))) (let ((a!3 (< (* (+ (* 2 0) 1) u) a!2)) (a!6 (ite (= rem 0) (ite a!5 q (+ q 1)) (+ q 1))) (a!14 (< a!13 (+ (* (* 2 v) a!12) (* 2 v)))) (a!16 (= a!15 (- a!13 (* (* 2 v) a!12))))) (let ((a!7 (= (* (* 2 u) yup_c_before) (+ (* 2 (- a!6 1) v) u))) (a!11 (and (= (* (* 2 u) yup_c_at) (+ (* 2 a!6 v) u)) (not a!10)))) (let ((a!9 (= (ite (and a!7 (not a!8)) (- yup_c_before 1) yup_c_before) y))) (and a!1 a!3 (= (mod u (* 2 v)) a!4) (>= a!6 1) (<= a!6 u) a!9 (= (ite a!11 (- yup_c_at 1) yup_c_at) (+ y 1)) (<= (* (* 2 v) a!12) a!13) a!14 a!16)))))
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
(declare-fun p_odd () Bool)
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
 (let ((?x64 (+ q 1)))
 (let ((?x65 (ite (= (mod (+ (ite p_odd 1 0) y) 2) 1) q ?x64)))
 (let (($x63 (= rem 0)))
 (let ((?x66 (ite $x63 ?x65 ?x64)))
 (let ((?x71 (+ (* (* 2 (- ?x66 1)) v) u)))
 (let ((?x44 (* 2 u)))
 (let ((?x72 (* ?x44 yup_c_before)))
 (<= ?x72 ?x71)))))))))
(assert
 (let ((?x64 (+ q 1)))
 (let ((?x65 (ite (= (mod (+ (ite p_odd 1 0) y) 2) 1) q ?x64)))
 (let (($x63 (= rem 0)))
 (let ((?x66 (ite $x63 ?x65 ?x64)))
 (let ((?x71 (+ (* (* 2 (- ?x66 1)) v) u)))
 (< ?x71 (+ (* (* 2 u) yup_c_before) (* 2 u)))))))))
(assert
 (let ((?x64 (+ q 1)))
 (let ((?x65 (ite (= (mod (+ (ite p_odd 1 0) y) 2) 1) q ?x64)))
 (let (($x63 (= rem 0)))
 (let ((?x66 (ite $x63 ?x65 ?x64)))
 (let ((?x87 (+ (* (* 2 ?x66) v) u)))
 (let ((?x44 (* 2 u)))
 (let ((?x88 (* ?x44 yup_c_at)))
 (<= ?x88 ?x87)))))))))
(assert
 (let ((?x64 (+ q 1)))
 (let ((?x65 (ite (= (mod (+ (ite p_odd 1 0) y) 2) 1) q ?x64)))
 (let (($x63 (= rem 0)))
 (let ((?x66 (ite $x63 ?x65 ?x64)))
 (let ((?x87 (+ (* (* 2 ?x66) v) u)))
 (< ?x87 (+ (* (* 2 u) yup_c_at) (* 2 u)))))))))
(assert
 (let ((?x54 (+ q a)))
(let ((?x27 (* 2 v)))
(let ((?x50 (* 2 r)))
(let ((?x52 (+ rem ?x50)))
(let (($x53 (>= ?x52 ?x27)))
(let ((?x121 (* ?x27 (ite $x53 (+ ?x54 1) ?x54))))
(let ((?x120 (* (+ (* 2 (+ y 1)) 1) u)))
(let (($x127 (and (<= ?x121 ?x120) (< ?x120 (+ ?x121 ?x27)) (= (ite $x53 (- ?x52 ?x27) ?x52) (- ?x120 ?x121)))))
(let ((?x103 (+ y 1)))
(let ((?x93 (- yup_c_at 1)))
(let ((?x64 (+ q 1)))
(let ((?x65 (ite (= (mod (+ (ite p_odd 1 0) y) 2) 1) q ?x64)))
(let (($x63 (= rem 0)))
(let ((?x66 (ite $x63 ?x65 ?x64)))
(let ((?x87 (+ (* (* 2 ?x66) v) u)))
(let ((?x44 (* 2 u)))
(let ((?x88 (* ?x44 yup_c_at)))
(let ((?x99 (ite (and (= ?x88 ?x87) (not (xor p_odd (= (mod ?x93 2) 1)))) ?x93 yup_c_at)))
(let ((?x77 (- yup_c_before 1)))
(let ((?x71 (+ (* (* 2 (- ?x66 1)) v) u)))
(let ((?x72 (* ?x44 yup_c_before)))
(let ((?x83 (ite (and (= ?x72 ?x71) (not (xor p_odd (= (mod ?x77 2) 1)))) ?x77 yup_c_before)))
(let ((?x107 (mod u ?x27)))
(let (($x116 (= ?x107 (- (* (+ (* 2 0) 1) u) (* ?x27 (div u ?x27))))))
(let ((?x110 (* (+ (* 2 0) 1) u)))
(let (($x117 (and (<= (* ?x27 (div u ?x27)) ?x110) (< ?x110 (+ (* ?x27 (div u ?x27)) ?x27)) $x116)))
(let (($x128 (and $x117 (and (>= ?x66 1) (<= ?x66 u) (= ?x83 y) (= ?x99 ?x103)) $x127)))
(not $x128)))))))))))))))))))))))))))))
(check-sat)
