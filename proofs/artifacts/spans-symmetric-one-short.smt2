; voxline lemma spans-symmetric-one-short (4 span structure)
; claim: symmetric policy: at most one interior run has length u/v - 1 (when v divides u)
; formula: v | u and runs k_a, k_b both of length u/v - 1 => k_a = k_b
; bound: unbounded
; world coordinates: Runs are counted along the driving axis; in world coordinates the run of value k on axis k' is the run of value p + s*k, with the same lengths: the reflection s = -1 renames values and keeps lengths.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (= k_a k_b)
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun f () Int)
(declare-fun g () Int)
(declare-fun k_a () Int)
(declare-fun c_a () Int)
(declare-fun c_a_next () Int)
(declare-fun yup_a_before () Int)
(declare-fun yup_a_at () Int)
(declare-fun reflected () Bool)
(declare-fun yup_a_next_before () Int)
(declare-fun yup_a_next_at () Int)
(declare-fun k_b () Int)
(declare-fun c_b () Int)
(declare-fun c_b_next () Int)
(declare-fun yup_b_before () Int)
(declare-fun yup_b_at () Int)
(declare-fun yup_b_next_before () Int)
(declare-fun yup_b_next_at () Int)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= v 1))
(assert
 (let ((?x11 (* v f)))
 (= ?x11 u)))
(assert
 (let ((?x11 (* v f)))
 (<= ?x11 u)))
(assert
 (< u (+ (* v f) v)))
(assert
 (let ((?x15 (* v g)))
 (<= u ?x15)))
(assert
 (< (- (* v g) v) u))
(assert
 (>= k_a 1))
(assert
 (let ((?x30 (- v 1)))
 (<= k_a ?x30)))
(assert
 (let ((?x33 (- f 1)))
 (= (- c_a_next c_a) ?x33)))
(assert
 (>= c_a 1))
(assert
 (<= c_a u))
(assert
 (let ((?x40 (+ (* (* 2 (- c_a 1)) v) u)))
 (let ((?x41 (* 2 u)))
 (let ((?x42 (* ?x41 yup_a_before)))
 (<= ?x42 ?x40)))))
(assert
 (let ((?x40 (+ (* (* 2 (- c_a 1)) v) u)))
 (< ?x40 (+ (* (* 2 u) yup_a_before) (* 2 u)))))
(assert
 (let ((?x56 (* 2 c_a)))
 (let ((?x57 (* ?x56 v)))
 (let ((?x58 (+ ?x57 u)))
 (let ((?x41 (* 2 u)))
 (let ((?x59 (* ?x41 yup_a_at)))
 (<= ?x59 ?x58)))))))
(assert
 (let ((?x56 (* 2 c_a)))
 (let ((?x57 (* ?x56 v)))
 (let ((?x58 (+ ?x57 u)))
 (< ?x58 (+ (* (* 2 u) yup_a_at) (* 2 u)))))))
(assert
 (let (($x52 (ite (< (* 2 (- c_a 1)) u) true (ite (> (* 2 (- c_a 1)) u) false (not reflected)))))
 (let ((?x40 (+ (* (* 2 (- c_a 1)) v) u)))
 (let ((?x41 (* 2 u)))
 (let ((?x42 (* ?x41 yup_a_before)))
 (= (ite (and (= ?x42 ?x40) $x52) (- yup_a_before 1) yup_a_before) (- k_a 1)))))))
(assert
 (let (($x68 (ite (< (* 2 c_a) u) true (ite (> (* 2 c_a) u) false (not reflected)))))
 (let (($x64 (and (= (* (* 2 u) yup_a_at) (+ (* (* 2 c_a) v) u)) $x68)))
 (= (ite $x64 (- yup_a_at 1) yup_a_at) k_a))))
(assert
 (>= c_a_next 1))
(assert
 (<= c_a_next u))
(assert
 (let ((?x81 (+ (* (* 2 (- c_a_next 1)) v) u)))
 (let ((?x41 (* 2 u)))
 (let ((?x82 (* ?x41 yup_a_next_before)))
 (<= ?x82 ?x81)))))
(assert
 (let ((?x81 (+ (* (* 2 (- c_a_next 1)) v) u)))
 (< ?x81 (+ (* (* 2 u) yup_a_next_before) (* 2 u)))))
(assert
 (let ((?x95 (* 2 c_a_next)))
 (let ((?x96 (* ?x95 v)))
 (let ((?x97 (+ ?x96 u)))
 (let ((?x41 (* 2 u)))
 (let ((?x98 (* ?x41 yup_a_next_at)))
 (<= ?x98 ?x97)))))))
(assert
 (let ((?x95 (* 2 c_a_next)))
 (let ((?x96 (* ?x95 v)))
 (let ((?x97 (+ ?x96 u)))
 (< ?x97 (+ (* (* 2 u) yup_a_next_at) (* 2 u)))))))
(assert
 (let (($x91 (ite (< (* 2 (- c_a_next 1)) u) true (ite (> (* 2 (- c_a_next 1)) u) false (not reflected)))))
 (let ((?x81 (+ (* (* 2 (- c_a_next 1)) v) u)))
 (let ((?x41 (* 2 u)))
 (let ((?x82 (* ?x41 yup_a_next_before)))
 (let ((?x93 (ite (and (= ?x82 ?x81) $x91) (- yup_a_next_before 1) yup_a_next_before)))
 (= ?x93 (- (+ k_a 1) 1))))))))
(assert
 (let ((?x76 (+ k_a 1)))
 (let (($x107 (ite (< (* 2 c_a_next) u) true (ite (> (* 2 c_a_next) u) false (not reflected)))))
 (let ((?x95 (* 2 c_a_next)))
 (let ((?x96 (* ?x95 v)))
 (let ((?x97 (+ ?x96 u)))
 (let ((?x41 (* 2 u)))
 (let ((?x98 (* ?x41 yup_a_next_at)))
 (let ((?x109 (ite (and (= ?x98 ?x97) $x107) (- yup_a_next_at 1) yup_a_next_at)))
 (= ?x109 ?x76))))))))))
(assert
 (>= k_b 1))
(assert
 (let ((?x30 (- v 1)))
 (<= k_b ?x30)))
(assert
 (let ((?x33 (- f 1)))
 (= (- c_b_next c_b) ?x33)))
(assert
 (>= c_b 1))
(assert
 (<= c_b u))
(assert
 (let ((?x126 (+ (* (* 2 (- c_b 1)) v) u)))
 (let ((?x41 (* 2 u)))
 (let ((?x127 (* ?x41 yup_b_before)))
 (<= ?x127 ?x126)))))
(assert
 (let ((?x126 (+ (* (* 2 (- c_b 1)) v) u)))
 (< ?x126 (+ (* (* 2 u) yup_b_before) (* 2 u)))))
(assert
 (let ((?x140 (* 2 c_b)))
 (let ((?x141 (* ?x140 v)))
 (let ((?x142 (+ ?x141 u)))
 (let ((?x41 (* 2 u)))
 (let ((?x143 (* ?x41 yup_b_at)))
 (<= ?x143 ?x142)))))))
(assert
 (let ((?x140 (* 2 c_b)))
 (let ((?x141 (* ?x140 v)))
 (let ((?x142 (+ ?x141 u)))
 (< ?x142 (+ (* (* 2 u) yup_b_at) (* 2 u)))))))
(assert
 (let (($x136 (ite (< (* 2 (- c_b 1)) u) true (ite (> (* 2 (- c_b 1)) u) false (not reflected)))))
 (let ((?x126 (+ (* (* 2 (- c_b 1)) v) u)))
 (let ((?x41 (* 2 u)))
 (let ((?x127 (* ?x41 yup_b_before)))
 (= (ite (and (= ?x127 ?x126) $x136) (- yup_b_before 1) yup_b_before) (- k_b 1)))))))
(assert
 (let (($x152 (ite (< (* 2 c_b) u) true (ite (> (* 2 c_b) u) false (not reflected)))))
 (let (($x148 (and (= (* (* 2 u) yup_b_at) (+ (* (* 2 c_b) v) u)) $x152)))
 (= (ite $x148 (- yup_b_at 1) yup_b_at) k_b))))
(assert
 (>= c_b_next 1))
(assert
 (<= c_b_next u))
(assert
 (let ((?x165 (+ (* (* 2 (- c_b_next 1)) v) u)))
 (let ((?x41 (* 2 u)))
 (let ((?x166 (* ?x41 yup_b_next_before)))
 (<= ?x166 ?x165)))))
(assert
 (let ((?x165 (+ (* (* 2 (- c_b_next 1)) v) u)))
 (< ?x165 (+ (* (* 2 u) yup_b_next_before) (* 2 u)))))
(assert
 (let ((?x179 (* 2 c_b_next)))
 (let ((?x180 (* ?x179 v)))
 (let ((?x181 (+ ?x180 u)))
 (let ((?x41 (* 2 u)))
 (let ((?x182 (* ?x41 yup_b_next_at)))
 (<= ?x182 ?x181)))))))
(assert
 (let ((?x179 (* 2 c_b_next)))
 (let ((?x180 (* ?x179 v)))
 (let ((?x181 (+ ?x180 u)))
 (< ?x181 (+ (* (* 2 u) yup_b_next_at) (* 2 u)))))))
(assert
 (let (($x175 (ite (< (* 2 (- c_b_next 1)) u) true (ite (> (* 2 (- c_b_next 1)) u) false (not reflected)))))
 (let ((?x165 (+ (* (* 2 (- c_b_next 1)) v) u)))
 (let ((?x41 (* 2 u)))
 (let ((?x166 (* ?x41 yup_b_next_before)))
 (let ((?x177 (ite (and (= ?x166 ?x165) $x175) (- yup_b_next_before 1) yup_b_next_before)))
 (= ?x177 (- (+ k_b 1) 1))))))))
(assert
 (let ((?x160 (+ k_b 1)))
 (let (($x191 (ite (< (* 2 c_b_next) u) true (ite (> (* 2 c_b_next) u) false (not reflected)))))
 (let ((?x179 (* 2 c_b_next)))
 (let ((?x180 (* ?x179 v)))
 (let ((?x181 (+ ?x180 u)))
 (let ((?x41 (* 2 u)))
 (let ((?x182 (* ?x41 yup_b_next_at)))
 (let ((?x193 (ite (and (= ?x182 ?x181) $x191) (- yup_b_next_at 1) yup_b_next_at)))
 (= ?x193 ?x160))))))))))
(assert
 (let (($x199 (= k_a k_b)))
(not $x199)))
(check-sat)
