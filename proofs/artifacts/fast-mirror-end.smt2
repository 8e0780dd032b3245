; voxline lemma fast-mirror-end (5c fast mirror)
; claim: end policy: for y < v // 2, fast.spans.mirror of the computed c_y is the spec's change point c_(v-1-y): the mirrored half equals the half not computed
; formula: S(y): 2v*q <= (2y+1)u < 2v*q + 2v, rem = (2y+1)u - 2v*q, 0 <= y < v div 2  =>  c' = mirror(c_y, u, rem = 0, up(y), up(v-1-y)) has Y(c'-1) = v-1-y, Y(c') = v-y
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans functions evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (- (+ u 1) (ite (= rem 0) q (+ q 1))))) (let ((a!2 (ite (= rem 0) (- (- (+ a!1 1) 1) 1) a!1))) (let ((a!3 (= (* (* 2 u) yup_m_before) (+ (* 2 (- a!2 1) v) u))) (a!4 (and (= (* (* 2 u) yup_m_at) (+ (* 2 a!2 v) u)) false))) (let ((a!5 (= (ite a!4 (- yup_m_at 1) yup_m_at) (+ (- (- v 1) y) 1)))) (and (>= a!2 1) (<= a!2 u) (= (ite (and a!3 false) (- yup_m_before 1) yup_m_before) (- (- v 1) y)) a!5)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun y () Int)
(declare-fun q () Int)
(declare-fun rem () Int)
(declare-fun yup_m_before () Int)
(declare-fun yup_m_at () Int)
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
 (let ((?x21 (- v 1)))
 (<= y ?x21)))
(assert
 (let (($x33 (= rem (- (* (+ (* 2 y) 1) u) (* (* 2 v) q)))))
 (let ((?x26 (* (+ (* 2 y) 1) u)))
 (and (<= (* (* 2 v) q) ?x26) (< ?x26 (+ (* (* 2 v) q) (* 2 v))) $x33))))
(assert
 (let ((?x77 (div v 2)))
 (< y ?x77)))
(assert
 (let (($x36 (= rem 0)))
 (let ((?x37 (ite $x36 q (+ q 1))))
 (let ((?x39 (- (+ u 1) ?x37)))
 (let ((?x43 (ite $x36 (- (- (+ ?x39 1) 1) 1) ?x39)))
 (let ((?x49 (+ (* (* 2 (- ?x43 1)) v) u)))
 (let ((?x50 (* 2 u)))
 (let ((?x51 (* ?x50 yup_m_before)))
 (<= ?x51 ?x49)))))))))
(assert
 (let (($x36 (= rem 0)))
 (let ((?x37 (ite $x36 q (+ q 1))))
 (let ((?x39 (- (+ u 1) ?x37)))
 (let ((?x43 (ite $x36 (- (- (+ ?x39 1) 1) 1) ?x39)))
 (let ((?x49 (+ (* (* 2 (- ?x43 1)) v) u)))
 (< ?x49 (+ (* (* 2 u) yup_m_before) (* 2 u)))))))))
(assert
 (let (($x36 (= rem 0)))
 (let ((?x37 (ite $x36 q (+ q 1))))
 (let ((?x39 (- (+ u 1) ?x37)))
 (let ((?x43 (ite $x36 (- (- (+ ?x39 1) 1) 1) ?x39)))
 (let ((?x62 (+ (* (* 2 ?x43) v) u)))
 (let ((?x50 (* 2 u)))
 (let ((?x63 (* ?x50 yup_m_at)))
 (<= ?x63 ?x62)))))))))
(assert
 (let (($x36 (= rem 0)))
 (let ((?x37 (ite $x36 q (+ q 1))))
 (let ((?x39 (- (+ u 1) ?x37)))
 (let ((?x43 (ite $x36 (- (- (+ ?x39 1) 1) 1) ?x39)))
 (let ((?x62 (+ (* (* 2 ?x43) v) u)))
 (< ?x62 (+ (* (* 2 u) yup_m_at) (* 2 u)))))))))
(assert
 (let (($x36 (= rem 0)))
(let ((?x37 (ite $x36 q (+ q 1))))
(let ((?x39 (- (+ u 1) ?x37)))
(let ((?x43 (ite $x36 (- (- (+ ?x39 1) 1) 1) ?x39)))
(let ((?x62 (+ (* (* 2 ?x43) v) u)))
(let ((?x50 (* 2 u)))
(let ((?x63 (* ?x50 yup_m_at)))
(let (($x75 (= (ite (and (= ?x63 ?x62) false) (- yup_m_at 1) yup_m_at) (+ (- (- v 1) y) 1))))
(let ((?x21 (- v 1)))
(let ((?x44 (- ?x21 y)))
(let ((?x49 (+ (* (* 2 (- ?x43 1)) v) u)))
(let ((?x51 (* ?x50 yup_m_before)))
(let ((?x58 (ite (and (= ?x51 ?x49) false) (- yup_m_before 1) yup_m_before)))
(let (($x76 (and (>= ?x43 1) (<= ?x43 u) (= ?x58 ?x44) $x75)))
(not $x76))))))))))))))))
(check-sat)
