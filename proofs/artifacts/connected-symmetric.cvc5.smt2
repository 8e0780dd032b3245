; voxline lemma connected-symmetric (3 nearest and connected)
; the cvc5 formulation (relogic) of connected-symmetric.smt2: the same query, declared in the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its budget on it
; why it is the same claim: the original assertions unchanged; only the declared logic differs (ALL instead of QF_NIA), which changes cvc5's configuration, not the claim
; claim: symmetric policy: Y(i+1) - Y(i) is 0 or 1
; formula: forall 0 <= i < u: Y(i+1) - Y(i) in {0, 1}
; bound: unbounded
; world coordinates: The world coordinate is p_k + s*Y(i) and the exact one p_k + s*i*v/u, so their distance is |Y(i) - i*v/u| and a world step is |Y(i+1) - Y(i)|, on every axis: each voxel is within 1/2 of the exact point per coordinate and the line is 26-connected (the driving axis moves by exactly 1).
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (+ (* (* 2 (+ i 1)) v) u)) (a!2 (ite (> (* 2 (+ i 1)) u) false (not reflected))) (a!5 (= (* (* 2 u) yup_i) (+ (* (* 2 i) v) u))) (a!6 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected))))) (let ((a!3 (ite (< (* 2 (+ i 1)) u) true a!2))) (let ((a!4 (and (= (* (* 2 u) yup_next) a!1) a!3))) (let ((a!7 (- (ite a!4 (- yup_next 1) yup_next) (ite (and a!5 a!6) (- yup_i 1) yup_i)))) (or (= a!7 0) (= a!7 1))))))
; expected: unsat (no counterexample: the claim holds)
(set-logic ALL)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun yup_i () Int)
(declare-fun yup_next () Int)
(declare-fun reflected () Bool)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= i 0))
(assert
 (< i u))
(assert
 (let ((?x12 (* 2 i)))
 (let ((?x13 (* ?x12 v)))
 (let ((?x14 (+ ?x13 u)))
 (let ((?x15 (* 2 u)))
 (let ((?x16 (* ?x15 yup_i)))
 (<= ?x16 ?x14)))))))
(assert
 (let ((?x12 (* 2 i)))
 (let ((?x13 (* ?x12 v)))
 (let ((?x14 (+ ?x13 u)))
 (< ?x14 (+ (* (* 2 u) yup_i) (* 2 u)))))))
(assert
 (let ((?x34 (+ (* (* 2 (+ i 1)) v) u)))
 (let ((?x15 (* 2 u)))
 (let ((?x35 (* ?x15 yup_next)))
 (<= ?x35 ?x34)))))
(assert
 (let ((?x34 (+ (* (* 2 (+ i 1)) v) u)))
 (< ?x34 (+ (* (* 2 u) yup_next) (* 2 u)))))
(assert
 (let (($x27 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected)))))
(let (($x22 (and (= (* (* 2 u) yup_i) (+ (* (* 2 i) v) u)) $x27)))
(let ((?x29 (ite $x22 (- yup_i 1) yup_i)))
(let (($x44 (ite (< (* 2 (+ i 1)) u) true (ite (> (* 2 (+ i 1)) u) false (not reflected)))))
(let ((?x34 (+ (* (* 2 (+ i 1)) v) u)))
(let ((?x15 (* 2 u)))
(let ((?x35 (* ?x15 yup_next)))
(let ((?x46 (ite (and (= ?x35 ?x34) $x44) (- yup_next 1) yup_next)))
(let ((?x53 (- ?x46 ?x29)))
(let (($x56 (or (= ?x53 0) (= ?x53 1))))
(not $x56))))))))))))
(check-sat)
