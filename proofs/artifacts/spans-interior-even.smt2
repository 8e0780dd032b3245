; voxline lemma spans-interior-even (4 span structure)
; claim: even policy (corrected): every interior run has length floor(u/v) or ceil(u/v), or, when v divides u, u/v - 1 or u/v + 1
; formula: interior run length L = c_(k+1) - c_k in {floor(u/v), ceil(u/v)} or (v | u and L in {u/v - 1, u/v + 1})
; bound: unbounded
; world coordinates: Runs are counted along the driving axis; in world coordinates the run of value k on axis k' is the run of value p + s*k, with the same lengths: the reflection s = -1 renames values and keeps lengths.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (and (= (* v f) u) (or (= (- c_next c_k) (- f 1)) (= (- c_next c_k) (+ f 1)))))) (or (= (- c_next c_k) f) (= (- c_next c_k) g) a!1))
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
(declare-fun p_odd () Bool)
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
 (let ((?x52 (* 2 c_k)))
 (let ((?x53 (* ?x52 v)))
 (let ((?x54 (+ ?x53 u)))
 (let ((?x38 (* 2 u)))
 (let ((?x55 (* ?x38 yup_k_at)))
 (<= ?x55 ?x54)))))))
(assert
 (let ((?x52 (* 2 c_k)))
 (let ((?x53 (* ?x52 v)))
 (let ((?x54 (+ ?x53 u)))
 (< ?x54 (+ (* (* 2 u) yup_k_at) (* 2 u)))))))
(assert
 (let ((?x44 (- yup_k_before 1)))
 (let ((?x37 (+ (* (* 2 (- c_k 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x39 (* ?x38 yup_k_before)))
 (let ((?x50 (ite (and (= ?x39 ?x37) (not (xor p_odd (= (mod ?x44 2) 1)))) ?x44 yup_k_before)))
 (= ?x50 (- k 1))))))))
(assert
 (let ((?x60 (- yup_k_at 1)))
 (let (($x61 (and (= (* (* 2 u) yup_k_at) (+ (* (* 2 c_k) v) u)) (not (xor p_odd (= (mod ?x60 2) 1))))))
 (= (ite $x61 ?x60 yup_k_at) k))))
(assert
 (>= c_next 1))
(assert
 (<= c_next u))
(assert
 (let ((?x77 (+ (* (* 2 (- c_next 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x78 (* ?x38 yup_next_before)))
 (<= ?x78 ?x77)))))
(assert
 (let ((?x77 (+ (* (* 2 (- c_next 1)) v) u)))
 (< ?x77 (+ (* (* 2 u) yup_next_before) (* 2 u)))))
(assert
 (let ((?x91 (* 2 c_next)))
 (let ((?x92 (* ?x91 v)))
 (let ((?x93 (+ ?x92 u)))
 (let ((?x38 (* 2 u)))
 (let ((?x94 (* ?x38 yup_next_at)))
 (<= ?x94 ?x93)))))))
(assert
 (let ((?x91 (* 2 c_next)))
 (let ((?x92 (* ?x91 v)))
 (let ((?x93 (+ ?x92 u)))
 (< ?x93 (+ (* (* 2 u) yup_next_at) (* 2 u)))))))
(assert
 (let ((?x83 (- yup_next_before 1)))
 (let ((?x77 (+ (* (* 2 (- c_next 1)) v) u)))
 (let ((?x38 (* 2 u)))
 (let ((?x78 (* ?x38 yup_next_before)))
 (let ((?x89 (ite (and (= ?x78 ?x77) (not (xor p_odd (= (mod ?x83 2) 1)))) ?x83 yup_next_before)))
 (= ?x89 (- (+ k 1) 1))))))))
(assert
 (let ((?x72 (+ k 1)))
 (let ((?x99 (- yup_next_at 1)))
 (let ((?x91 (* 2 c_next)))
 (let ((?x92 (* ?x91 v)))
 (let ((?x93 (+ ?x92 u)))
 (let ((?x38 (* 2 u)))
 (let ((?x94 (* ?x38 yup_next_at)))
 (let ((?x105 (ite (and (= ?x94 ?x93) (not (xor p_odd (= (mod ?x99 2) 1)))) ?x99 yup_next_at)))
 (= ?x105 ?x72))))))))))
(assert
 (let (($x117 (or (= (- c_next c_k) (- f 1)) (= (- c_next c_k) (+ f 1)))))
(let (($x122 (or (or (= (- c_next c_k) f) (= (- c_next c_k) g)) (and (= (* v f) u) $x117))))
(not $x122))))
(check-sat)
