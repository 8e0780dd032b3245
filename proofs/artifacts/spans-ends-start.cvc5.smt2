; voxline lemma spans-ends-start (4 span structure)
; the cvc5 formulation (relogic) of spans-ends-start.smt2: the same query, declared in the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its budget on it
; why it is the same claim: the original assertions unchanged; only the declared logic differs (ALL instead of QF_NIA), which changes cvc5's configuration, not the claim
; claim: start policy: the first and the last run have a length F with u <= 2v*F <= u + 2v
; formula: F in {c_1, u + 1 - c_v}: u/(2v) <= F <= u/(2v) + 1
; bound: unbounded
; world coordinates: Runs are counted along the driving axis; in world coordinates the run of value k on axis k' is the run of value p + s*k, with the same lengths: the reflection s = -1 renames values and keeps lengths.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= u (* (* 2 v) (- (+ u 1) c_v)))) (a!2 (<= (* (* 2 v) (- (+ u 1) c_v)) (+ u (* 2 v))))) (and (<= u (* (* 2 v) c_1)) (<= (* (* 2 v) c_1) (+ u (* 2 v))) a!1 a!2))
; expected: unsat (no counterexample: the claim holds)
(set-logic ALL)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun c_1 () Int)
(declare-fun yup_first_before () Int)
(declare-fun yup_first_at () Int)
(declare-fun c_v () Int)
(declare-fun yup_last_before () Int)
(declare-fun yup_last_at () Int)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= v 1))
(assert
 (>= c_1 1))
(assert
 (<= c_1 u))
(assert
 (let ((?x22 (+ (* (* 2 (- c_1 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x24 (* ?x23 yup_first_before)))
 (<= ?x24 ?x22)))))
(assert
 (let ((?x22 (+ (* (* 2 (- c_1 1)) v) u)))
 (< ?x22 (+ (* (* 2 u) yup_first_before) (* 2 u)))))
(assert
 (let ((?x33 (* 2 c_1)))
 (let ((?x34 (* ?x33 v)))
 (let ((?x35 (+ ?x34 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x36 (* ?x23 yup_first_at)))
 (<= ?x36 ?x35)))))))
(assert
 (let ((?x33 (* 2 c_1)))
 (let ((?x34 (* ?x33 v)))
 (let ((?x35 (+ ?x34 u)))
 (< ?x35 (+ (* (* 2 u) yup_first_at) (* 2 u)))))))
(assert
 (let ((?x22 (+ (* (* 2 (- c_1 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x24 (* ?x23 yup_first_before)))
 (let ((?x31 (ite (and (= ?x24 ?x22) true) (- yup_first_before 1) yup_first_before)))
 (= ?x31 (- 1 1)))))))
(assert
 (let ((?x33 (* 2 c_1)))
 (let ((?x34 (* ?x33 v)))
 (let ((?x35 (+ ?x34 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x36 (* ?x23 yup_first_at)))
 (let ((?x43 (ite (and (= ?x36 ?x35) true) (- yup_first_at 1) yup_first_at)))
 (= 1 ?x43))))))))
(assert
 (>= c_v 1))
(assert
 (<= c_v u))
(assert
 (let ((?x53 (+ (* (* 2 (- c_v 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x54 (* ?x23 yup_last_before)))
 (<= ?x54 ?x53)))))
(assert
 (let ((?x53 (+ (* (* 2 (- c_v 1)) v) u)))
 (< ?x53 (+ (* (* 2 u) yup_last_before) (* 2 u)))))
(assert
 (let ((?x63 (* 2 c_v)))
 (let ((?x64 (* ?x63 v)))
 (let ((?x65 (+ ?x64 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x66 (* ?x23 yup_last_at)))
 (<= ?x66 ?x65)))))))
(assert
 (let ((?x63 (* 2 c_v)))
 (let ((?x64 (* ?x63 v)))
 (let ((?x65 (+ ?x64 u)))
 (< ?x65 (+ (* (* 2 u) yup_last_at) (* 2 u)))))))
(assert
 (let ((?x53 (+ (* (* 2 (- c_v 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x54 (* ?x23 yup_last_before)))
 (let ((?x61 (ite (and (= ?x54 ?x53) true) (- yup_last_before 1) yup_last_before)))
 (= ?x61 (- v 1)))))))
(assert
 (let (($x71 (and (= (* (* 2 u) yup_last_at) (+ (* (* 2 c_v) v) u)) true)))
 (= (ite $x71 (- yup_last_at 1) yup_last_at) v)))
(assert
 (let ((?x81 (* 2 v)))
(let ((?x84 (+ u ?x81)))
(let ((?x80 (- (+ u 1) c_v)))
(let ((?x87 (* ?x81 ?x80)))
(let (($x91 (and (and (<= u (* ?x81 c_1)) (<= (* ?x81 c_1) ?x84)) (and (<= u ?x87) (<= ?x87 ?x84)))))
(not $x91)))))))
(check-sat)
