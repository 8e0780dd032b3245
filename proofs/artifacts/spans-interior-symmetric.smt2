; voxline lemma spans-interior-symmetric (4 span structure)
; claim: symmetric policy (corrected): every interior run has length floor(u/v) or ceil(u/v), except when v divides u a run of length u/v - 1 that holds a step i with |2i - u| <= 2
; formula: interior run length L = c_(k+1) - c_k in {floor(u/v), ceil(u/v)} or (v | u and L = u/v - 1 and 2c_k <= u + 2 and 2(c_(k+1) - 1) >= u - 2)
; bound: unbounded
; world coordinates: Runs are counted along the driving axis; in world coordinates the run of value k on axis k' is the run of value p + s*k, with the same lengths: the reflection s = -1 renames values and keeps lengths.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (and (= (* v f) u) (= (- c_next c_k) (- f 1)) (<= (* 2 c_k) (+ u 2)) (>= (* 2 (- c_next 1)) (- u 2))))) (or (= (- c_next c_k) f) (= (- c_next c_k) g) a!1))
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
 (let ((?x53 (* 2 c_k)))
 (let ((?x54 (* ?x53 v)))
 (let ((?x55 (+ ?x54 u)))
 (let ((?x38 (* 2 u)))
 (let ((?x56 (* ?x38 yup_k_at)))
 (<= ?x56 ?x55)))))))
(assert
 (let ((?x53 (* 2 c_k)))
 (let ((?x54 (* ?x53 v)))
 (let ((?x55 (+ ?x54 u)))
 (< ?x55 (+ (* (* 2 u) yup_k_at) (* 2 u)))))))
(assert
 (let (($x49 (ite (< (* 2 (- c_k 1)) u) true (ite (> (* 2 (- c_k 1)) u) false (not reflected)))))
 (let ((?x37 (+ (* (* 2 (- c_k 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x39 (* ?x38 yup_k_before)))
 (= (ite (and (= ?x39 ?x37) $x49) (- yup_k_before 1) yup_k_before) (- k 1)))))))
(assert
 (let (($x65 (ite (< (* 2 c_k) u) true (ite (> (* 2 c_k) u) false (not reflected)))))
 (let (($x61 (and (= (* (* 2 u) yup_k_at) (+ (* (* 2 c_k) v) u)) $x65)))
 (= (ite $x61 (- yup_k_at 1) yup_k_at) k))))
(assert
 (>= c_next 1))
(assert
 (<= c_next u))
(assert
 (let ((?x78 (+ (* (* 2 (- c_next 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x79 (* ?x38 yup_next_before)))
 (<= ?x79 ?x78)))))
(assert
 (let ((?x78 (+ (* (* 2 (- c_next 1)) v) u)))
 (< ?x78 (+ (* (* 2 u) yup_next_before) (* 2 u)))))
(assert
 (let ((?x92 (* 2 c_next)))
 (let ((?x93 (* ?x92 v)))
 (let ((?x94 (+ ?x93 u)))
 (let ((?x38 (* 2 u)))
 (let ((?x95 (* ?x38 yup_next_at)))
 (<= ?x95 ?x94)))))))
(assert
 (let ((?x92 (* 2 c_next)))
 (let ((?x93 (* ?x92 v)))
 (let ((?x94 (+ ?x93 u)))
 (< ?x94 (+ (* (* 2 u) yup_next_at) (* 2 u)))))))
(assert
 (let (($x88 (ite (< (* 2 (- c_next 1)) u) true (ite (> (* 2 (- c_next 1)) u) false (not reflected)))))
 (let ((?x78 (+ (* (* 2 (- c_next 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x79 (* ?x38 yup_next_before)))
 (let ((?x90 (ite (and (= ?x79 ?x78) $x88) (- yup_next_before 1) yup_next_before)))
 (= ?x90 (- (+ k 1) 1))))))))
(assert
 (let ((?x73 (+ k 1)))
 (let (($x104 (ite (< (* 2 c_next) u) true (ite (> (* 2 c_next) u) false (not reflected)))))
 (let ((?x92 (* 2 c_next)))
 (let ((?x93 (* ?x92 v)))
 (let ((?x94 (+ ?x93 u)))
 (let ((?x38 (* 2 u)))
 (let ((?x95 (* ?x38 yup_next_at)))
 (= (ite (and (= ?x95 ?x94) $x104) (- yup_next_at 1) yup_next_at) ?x73)))))))))
(assert
 (let (($x120 (and (= (* v f) u) (= (- c_next c_k) (- f 1)) (<= (* 2 c_k) (+ u 2)) (>= (* 2 (- c_next 1)) (- u 2)))))
(let (($x124 (or (or (= (- c_next c_k) f) (= (- c_next c_k) g)) $x120)))
(not $x124))))
(check-sat)
