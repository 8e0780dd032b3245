; voxline lemma spans-ends-symmetric (4 span structure)
; claim: symmetric policy: the first and the last run have a length F with u <= 2v*F <= u + 2v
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
 (let ((?x38 (* 2 c_1)))
 (let ((?x39 (* ?x38 v)))
 (let ((?x40 (+ ?x39 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x41 (* ?x23 yup_first_at)))
 (<= ?x41 ?x40)))))))
(assert
 (let ((?x38 (* 2 c_1)))
 (let ((?x39 (* ?x38 v)))
 (let ((?x40 (+ ?x39 u)))
 (< ?x40 (+ (* (* 2 u) yup_first_at) (* 2 u)))))))
(assert
 (let (($x34 (ite (< (* 2 (- c_1 1)) u) true (ite (> (* 2 (- c_1 1)) u) false (not reflected)))))
 (let ((?x22 (+ (* (* 2 (- c_1 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x24 (* ?x23 yup_first_before)))
 (let ((?x36 (ite (and (= ?x24 ?x22) $x34) (- yup_first_before 1) yup_first_before)))
 (= ?x36 (- 1 1))))))))
(assert
 (let (($x50 (ite (< (* 2 c_1) u) true (ite (> (* 2 c_1) u) false (not reflected)))))
 (let ((?x38 (* 2 c_1)))
 (let ((?x39 (* ?x38 v)))
 (let ((?x40 (+ ?x39 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x41 (* ?x23 yup_first_at)))
 (= 1 (ite (and (= ?x41 ?x40) $x50) (- yup_first_at 1) yup_first_at)))))))))
(assert
 (>= c_v 1))
(assert
 (<= c_v u))
(assert
 (let ((?x62 (+ (* (* 2 (- c_v 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x63 (* ?x23 yup_last_before)))
 (<= ?x63 ?x62)))))
(assert
 (let ((?x62 (+ (* (* 2 (- c_v 1)) v) u)))
 (< ?x62 (+ (* (* 2 u) yup_last_before) (* 2 u)))))
(assert
 (let ((?x76 (* 2 c_v)))
 (let ((?x77 (* ?x76 v)))
 (let ((?x78 (+ ?x77 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x79 (* ?x23 yup_last_at)))
 (<= ?x79 ?x78)))))))
(assert
 (let ((?x76 (* 2 c_v)))
 (let ((?x77 (* ?x76 v)))
 (let ((?x78 (+ ?x77 u)))
 (< ?x78 (+ (* (* 2 u) yup_last_at) (* 2 u)))))))
(assert
 (let (($x72 (ite (< (* 2 (- c_v 1)) u) true (ite (> (* 2 (- c_v 1)) u) false (not reflected)))))
 (let ((?x62 (+ (* (* 2 (- c_v 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x63 (* ?x23 yup_last_before)))
 (let ((?x74 (ite (and (= ?x63 ?x62) $x72) (- yup_last_before 1) yup_last_before)))
 (= ?x74 (- v 1))))))))
(assert
 (let (($x88 (ite (< (* 2 c_v) u) true (ite (> (* 2 c_v) u) false (not reflected)))))
 (let (($x84 (and (= (* (* 2 u) yup_last_at) (+ (* (* 2 c_v) v) u)) $x88)))
 (= (ite $x84 (- yup_last_at 1) yup_last_at) v))))
(assert
 (let ((?x98 (* 2 v)))
(let ((?x101 (+ u ?x98)))
(let ((?x97 (- (+ u 1) c_v)))
(let ((?x104 (* ?x98 ?x97)))
(let (($x108 (and (and (<= u (* ?x98 c_1)) (<= (* ?x98 c_1) ?x101)) (and (<= u ?x104) (<= ?x104 ?x101)))))
(not $x108)))))))
(check-sat)
