; voxline lemma fast-mirror-floor (5c fast mirror)
; claim: floor policy: for y < v // 2, fast.spans.mirror of the computed c_y is the spec's change point c_(v-1-y): the mirrored half equals the half not computed
; formula: S(y): 2v*q <= (2y+1)u < 2v*q + 2v, rem = (2y+1)u - 2v*q, 0 <= y < v div 2  =>  c' = mirror(c_y, u, rem = 0, up(y), up(v-1-y)) has Y(c'-1) = v-1-y, Y(c') = v-y
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans functions evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (- (+ u 1) (ite (= rem 0) (ite reflected q (+ q 1)) (+ q 1))))) (let ((a!2 (ite (= rem 0) (- (- (+ a!1 1) (ite reflected 1 0)) (ite reflected 1 0)) a!1))) (let ((a!3 (= (* (* 2 u) yup_m_before) (+ (* 2 (- a!2 1) v) u))) (a!5 (and (= (* (* 2 u) yup_m_at) (+ (* 2 a!2 v) u)) (not reflected)))) (let ((a!4 (= (ite (and a!3 (not reflected)) (- yup_m_before 1) yup_m_before) (- (- v 1) y))) (a!6 (= (ite a!5 (- yup_m_at 1) yup_m_at) (+ (- (- v 1) y) 1)))) (and (>= a!2 1) (<= a!2 u) a!4 a!6)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun y () Int)
(declare-fun q () Int)
(declare-fun rem () Int)
(declare-fun reflected () Bool)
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
 (let ((?x80 (div v 2)))
 (< y ?x80)))
(assert
 (let ((?x35 (+ q 1)))
 (let (($x36 (= rem 0)))
 (let ((?x38 (ite $x36 (ite reflected q ?x35) ?x35)))
 (let ((?x41 (- (+ u 1) ?x38)))
 (let ((?x39 (ite reflected 1 0)))
 (let ((?x45 (ite $x36 (- (- (+ ?x41 1) ?x39) ?x39) ?x41)))
 (let ((?x51 (+ (* (* 2 (- ?x45 1)) v) u)))
 (let ((?x52 (* 2 u)))
 (let ((?x53 (* ?x52 yup_m_before)))
 (<= ?x53 ?x51)))))))))))
(assert
 (let ((?x35 (+ q 1)))
 (let (($x36 (= rem 0)))
 (let ((?x38 (ite $x36 (ite reflected q ?x35) ?x35)))
 (let ((?x41 (- (+ u 1) ?x38)))
 (let ((?x39 (ite reflected 1 0)))
 (let ((?x45 (ite $x36 (- (- (+ ?x41 1) ?x39) ?x39) ?x41)))
 (let ((?x51 (+ (* (* 2 (- ?x45 1)) v) u)))
 (< ?x51 (+ (* (* 2 u) yup_m_before) (* 2 u)))))))))))
(assert
 (let ((?x35 (+ q 1)))
 (let (($x36 (= rem 0)))
 (let ((?x38 (ite $x36 (ite reflected q ?x35) ?x35)))
 (let ((?x41 (- (+ u 1) ?x38)))
 (let ((?x39 (ite reflected 1 0)))
 (let ((?x45 (ite $x36 (- (- (+ ?x41 1) ?x39) ?x39) ?x41)))
 (let ((?x65 (+ (* (* 2 ?x45) v) u)))
 (let ((?x52 (* 2 u)))
 (let ((?x66 (* ?x52 yup_m_at)))
 (<= ?x66 ?x65)))))))))))
(assert
 (let ((?x35 (+ q 1)))
 (let (($x36 (= rem 0)))
 (let ((?x38 (ite $x36 (ite reflected q ?x35) ?x35)))
 (let ((?x41 (- (+ u 1) ?x38)))
 (let ((?x39 (ite reflected 1 0)))
 (let ((?x45 (ite $x36 (- (- (+ ?x41 1) ?x39) ?x39) ?x41)))
 (let ((?x65 (+ (* (* 2 ?x45) v) u)))
 (< ?x65 (+ (* (* 2 u) yup_m_at) (* 2 u)))))))))))
(assert
 (let (($x59 (not reflected)))
(let ((?x35 (+ q 1)))
(let (($x36 (= rem 0)))
(let ((?x38 (ite $x36 (ite reflected q ?x35) ?x35)))
(let ((?x41 (- (+ u 1) ?x38)))
(let ((?x39 (ite reflected 1 0)))
(let ((?x45 (ite $x36 (- (- (+ ?x41 1) ?x39) ?x39) ?x41)))
(let ((?x65 (+ (* (* 2 ?x45) v) u)))
(let ((?x52 (* 2 u)))
(let ((?x66 (* ?x52 yup_m_at)))
(let (($x78 (= (ite (and (= ?x66 ?x65) $x59) (- yup_m_at 1) yup_m_at) (+ (- (- v 1) y) 1))))
(let ((?x21 (- v 1)))
(let ((?x46 (- ?x21 y)))
(let ((?x51 (+ (* (* 2 (- ?x45 1)) v) u)))
(let ((?x53 (* ?x52 yup_m_before)))
(let (($x76 (= (ite (and (= ?x53 ?x51) $x59) (- yup_m_before 1) yup_m_before) ?x46)))
(let (($x79 (and (>= ?x45 1) (<= ?x45 u) $x76 $x78)))
(not $x79)))))))))))))))))))
(check-sat)
