; voxline lemma spans-ends-floor (4 span structure)
; claim: floor policy: the first and the last run have a length F with u <= 2v*F <= u + 2v
; formula: F in {c_1, u + 1 - c_v}: u/(2v) <= F <= u/(2v) + 1
; bound: unbounded
; world coordinates: Runs are counted along the driving axis; in world coordinates the run of value k on axis k' is the run of value p + s*k, with the same lengths: the reflection s = -1 renames values and keeps lengths.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= u (* (* 2 v) (- (+ u 1) c_v)))) (a!2 (<= (* (* 2 v) (- (+ u 1) c_v)) (+ u (* 2 v))))) (and (<= u (* (* 2 v) c_1)) (<= (* (* 2 v) c_1) (+ u (* 2 v))) a!1 a!2))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun c_1 () Int)
(declare-fun yup_first_before () Int)
(declare-fun yup_first_at () Int)
(declare-fun reflected () Bool)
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
 (let ((?x34 (* 2 c_1)))
 (let ((?x35 (* ?x34 v)))
 (let ((?x36 (+ ?x35 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x37 (* ?x23 yup_first_at)))
 (<= ?x37 ?x36)))))))
(assert
 (let ((?x34 (* 2 c_1)))
 (let ((?x35 (* ?x34 v)))
 (let ((?x36 (+ ?x35 u)))
 (< ?x36 (+ (* (* 2 u) yup_first_at) (* 2 u)))))))
(assert
 (let (($x30 (not reflected)))
 (let ((?x22 (+ (* (* 2 (- c_1 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x24 (* ?x23 yup_first_before)))
 (let ((?x32 (ite (and (= ?x24 ?x22) $x30) (- yup_first_before 1) yup_first_before)))
 (= ?x32 (- 1 1))))))))
(assert
 (let (($x30 (not reflected)))
 (let ((?x34 (* 2 c_1)))
 (let ((?x35 (* ?x34 v)))
 (let ((?x36 (+ ?x35 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x37 (* ?x23 yup_first_at)))
 (= 1 (ite (and (= ?x37 ?x36) $x30) (- yup_first_at 1) yup_first_at)))))))))
(assert
 (>= c_v 1))
(assert
 (<= c_v u))
(assert
 (let ((?x54 (+ (* (* 2 (- c_v 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x55 (* ?x23 yup_last_before)))
 (<= ?x55 ?x54)))))
(assert
 (let ((?x54 (+ (* (* 2 (- c_v 1)) v) u)))
 (< ?x54 (+ (* (* 2 u) yup_last_before) (* 2 u)))))
(assert
 (let ((?x64 (* 2 c_v)))
 (let ((?x65 (* ?x64 v)))
 (let ((?x66 (+ ?x65 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x67 (* ?x23 yup_last_at)))
 (<= ?x67 ?x66)))))))
(assert
 (let ((?x64 (* 2 c_v)))
 (let ((?x65 (* ?x64 v)))
 (let ((?x66 (+ ?x65 u)))
 (< ?x66 (+ (* (* 2 u) yup_last_at) (* 2 u)))))))
(assert
 (let (($x30 (not reflected)))
 (let ((?x54 (+ (* (* 2 (- c_v 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x55 (* ?x23 yup_last_before)))
 (let ((?x62 (ite (and (= ?x55 ?x54) $x30) (- yup_last_before 1) yup_last_before)))
 (= ?x62 (- v 1))))))))
(assert
 (let (($x30 (not reflected)))
 (let (($x72 (and (= (* (* 2 u) yup_last_at) (+ (* (* 2 c_v) v) u)) $x30)))
 (= (ite $x72 (- yup_last_at 1) yup_last_at) v))))
(assert
 (let ((?x82 (* 2 v)))
(let ((?x85 (+ u ?x82)))
(let ((?x81 (- (+ u 1) c_v)))
(let ((?x88 (* ?x82 ?x81)))
(let (($x92 (and (and (<= u (* ?x82 c_1)) (<= (* ?x82 c_1) ?x85)) (and (<= u ?x88) (<= ?x88 ?x85)))))
(not $x92)))))))
(check-sat)
