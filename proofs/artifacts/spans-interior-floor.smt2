; voxline lemma spans-interior-floor (4 span structure)
; claim: floor policy: every interior run has length floor(u/v) or ceil(u/v)
; formula: forall 1 <= k <= v-1: interior run length L = c_(k+1) - c_k in {floor(u/v), ceil(u/v)}
; bound: unbounded
; world coordinates: Runs are counted along the driving axis; in world coordinates the run of value k on axis k' is the run of value p + s*k, with the same lengths: the reflection s = -1 renames values and keeps lengths.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (or (= (- c_next c_k) f) (= (- c_next c_k) g))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun k () Int)
(declare-fun c_next () Int)
(declare-fun c_k () Int)
(declare-fun f () Int)
(declare-fun g () Int)
(declare-fun yup_k_before () Int)
(declare-fun yup_k_at () Int)
(declare-fun reflected () Bool)
(declare-fun yup_next_before () Int)
(declare-fun yup_next_at () Int)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= v 1))
(assert
 (>= k 1))
(assert
 (<= k (- v 1)))
(assert
 (< c_k c_next))
(assert
 (let ((?x14 (* v f)))
 (<= ?x14 u)))
(assert
 (< u (+ (* v f) v)))
(assert
 (let ((?x18 (* v g)))
 (<= u ?x18)))
(assert
 (< (- (* v g) v) u))
(assert
 (>= c_k 1))
(assert
 (<= c_k u))
(assert
 (let ((?x37 (+ (* (* 2 (- c_k 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x39 (* ?x38 yup_k_before)))
 (<= ?x39 ?x37)))))
(assert
 (let ((?x37 (+ (* (* 2 (- c_k 1)) v) u)))
 (< ?x37 (+ (* (* 2 u) yup_k_before) (* 2 u)))))
(assert
 (let ((?x49 (* 2 c_k)))
 (let ((?x50 (* ?x49 v)))
 (let ((?x51 (+ ?x50 u)))
 (let ((?x38 (* 2 u)))
 (let ((?x52 (* ?x38 yup_k_at)))
 (<= ?x52 ?x51)))))))
(assert
 (let ((?x49 (* 2 c_k)))
 (let ((?x50 (* ?x49 v)))
 (let ((?x51 (+ ?x50 u)))
 (< ?x51 (+ (* (* 2 u) yup_k_at) (* 2 u)))))))
(assert
 (let (($x45 (not reflected)))
 (let ((?x37 (+ (* (* 2 (- c_k 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x39 (* ?x38 yup_k_before)))
 (= (ite (and (= ?x39 ?x37) $x45) (- yup_k_before 1) yup_k_before) (- k 1)))))))
(assert
 (let (($x45 (not reflected)))
 (let (($x57 (and (= (* (* 2 u) yup_k_at) (+ (* (* 2 c_k) v) u)) $x45)))
 (= (ite $x57 (- yup_k_at 1) yup_k_at) k))))
(assert
 (>= c_next 1))
(assert
 (<= c_next u))
(assert
 (let ((?x70 (+ (* (* 2 (- c_next 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x71 (* ?x38 yup_next_before)))
 (<= ?x71 ?x70)))))
(assert
 (let ((?x70 (+ (* (* 2 (- c_next 1)) v) u)))
 (< ?x70 (+ (* (* 2 u) yup_next_before) (* 2 u)))))
(assert
 (let ((?x80 (* 2 c_next)))
 (let ((?x81 (* ?x80 v)))
 (let ((?x82 (+ ?x81 u)))
 (let ((?x38 (* 2 u)))
 (let ((?x83 (* ?x38 yup_next_at)))
 (<= ?x83 ?x82)))))))
(assert
 (let ((?x80 (* 2 c_next)))
 (let ((?x81 (* ?x80 v)))
 (let ((?x82 (+ ?x81 u)))
 (< ?x82 (+ (* (* 2 u) yup_next_at) (* 2 u)))))))
(assert
 (let (($x45 (not reflected)))
 (let ((?x70 (+ (* (* 2 (- c_next 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x71 (* ?x38 yup_next_before)))
 (let ((?x78 (ite (and (= ?x71 ?x70) $x45) (- yup_next_before 1) yup_next_before)))
 (= ?x78 (- (+ k 1) 1))))))))
(assert
 (let ((?x65 (+ k 1)))
 (let (($x45 (not reflected)))
 (let ((?x80 (* 2 c_next)))
 (let ((?x81 (* ?x80 v)))
 (let ((?x82 (+ ?x81 u)))
 (let ((?x38 (* 2 u)))
 (let ((?x83 (* ?x38 yup_next_at)))
 (= (ite (and (= ?x83 ?x82) $x45) (- yup_next_at 1) yup_next_at) ?x65)))))))))
(assert
 (let (($x99 (or (= (- c_next c_k) f) (= (- c_next c_k) g))))
(not $x99)))
(check-sat)
