; voxline lemma nearest-ceil (3 nearest and connected)
; the cvc5 formulation (relogic) of nearest-ceil.smt2: the same query, declared in the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its budget on it
; why it is the same claim: the original assertions unchanged; only the declared logic differs (ALL instead of QF_NIA), which changes cvc5's configuration, not the claim
; claim: ceil policy: Y(i) is within 1/2 of i*v/u
; formula: forall 0 <= i <= u: |2u*Y(i) - 2i*v| <= u
; bound: unbounded
; world coordinates: The world coordinate is p_k + s*Y(i) and the exact one p_k + s*i*v/u, so their distance is |Y(i) - i*v/u| and a world step is |Y(i+1) - Y(i)|, on every axis: each voxel is within 1/2 of the exact point per coordinate and the line is 26-connected (the driving axis moves by exactly 1).
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (and (= (* (* 2 u) yup_i) (+ (* 2 i v) u)) reflected))) (let ((a!2 (- (* (* 2 u) (ite a!1 (- yup_i 1) yup_i)) (* 2 i v)))) (and (<= (- u) a!2) (<= a!2 u))))
; expected: unsat (no counterexample: the claim holds)
(set-logic ALL)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun yup_i () Int)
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
 (<= i u))
(assert
 (let ((?x13 (* (* 2 i) v)))
 (let ((?x14 (+ ?x13 u)))
 (let ((?x15 (* 2 u)))
 (let ((?x16 (* ?x15 yup_i)))
 (<= ?x16 ?x14))))))
(assert
 (let ((?x13 (* (* 2 i) v)))
 (let ((?x14 (+ ?x13 u)))
 (< ?x14 (+ (* (* 2 u) yup_i) (* 2 u))))))
(assert
 (let ((?x13 (* (* 2 i) v)))
(let ((?x24 (ite (and (= (* (* 2 u) yup_i) (+ ?x13 u)) reflected) (- yup_i 1) yup_i)))
(let ((?x15 (* 2 u)))
(let ((?x26 (- (* ?x15 ?x24) ?x13)))
(let (($x36 (and (<= (- u) ?x26) (<= ?x26 u))))
(not $x36)))))))
(check-sat)
