; voxline lemma connected-even (3 nearest and connected)
; the cvc5 formulation (relogic) of connected-even.smt2: the same query, declared in the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its budget on it
; why it is the same claim: the original assertions unchanged; only the declared logic differs (ALL instead of QF_NIA), which changes cvc5's configuration, not the claim
; claim: even policy: Y(i+1) - Y(i) is 0 or 1
; formula: forall 0 <= i < u: Y(i+1) - Y(i) in {0, 1}
; bound: unbounded
; world coordinates: The world coordinate is p_k + s*Y(i) and the exact one p_k + s*i*v/u, so their distance is |Y(i) - i*v/u| and a world step is |Y(i+1) - Y(i)|, on every axis: each voxel is within 1/2 of the exact point per coordinate and the line is 26-connected (the driving axis moves by exactly 1).
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (= (* (* 2 u) yup_next) (+ (* 2 (+ i 1) v) u))) (a!2 (xor p_odd (= (mod (- yup_next 1) 2) 1))) (a!3 (xor p_odd (= (mod (- yup_i 1) 2) 1)))) (let ((a!4 (and (= (* (* 2 u) yup_i) (+ (* 2 i v) u)) (not a!3)))) (let ((a!5 (- (ite (and a!1 (not a!2)) (- yup_next 1) yup_next) (ite a!4 (- yup_i 1) yup_i)))) (or (= a!5 0) (= a!5 1)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic ALL)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun yup_i () Int)
(declare-fun yup_next () Int)
(declare-fun p_odd () Bool)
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
 (let ((?x33 (+ (* (* 2 (+ i 1)) v) u)))
 (let ((?x15 (* 2 u)))
 (let ((?x34 (* ?x15 yup_next)))
 (<= ?x34 ?x33)))))
(assert
 (let ((?x33 (+ (* (* 2 (+ i 1)) v) u)))
 (< ?x33 (+ (* (* 2 u) yup_next) (* 2 u)))))
(assert
 (let ((?x22 (- yup_i 1)))
(let (($x23 (and (= (* (* 2 u) yup_i) (+ (* (* 2 i) v) u)) (not (xor p_odd (= (mod ?x22 2) 1))))))
(let ((?x28 (ite $x23 ?x22 yup_i)))
(let ((?x39 (- yup_next 1)))
(let ((?x33 (+ (* (* 2 (+ i 1)) v) u)))
(let ((?x15 (* 2 u)))
(let ((?x34 (* ?x15 yup_next)))
(let ((?x45 (ite (and (= ?x34 ?x33) (not (xor p_odd (= (mod ?x39 2) 1)))) ?x39 yup_next)))
(let ((?x52 (- ?x45 ?x28)))
(let (($x55 (or (= ?x52 0) (= ?x52 1))))
(not $x55))))))))))))
(check-sat)
