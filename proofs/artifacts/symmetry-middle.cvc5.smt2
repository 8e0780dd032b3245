; voxline lemma symmetry-middle (1 central symmetry)
; the cvc5 formulation (named) of symmetry-middle.smt2: each product of two variables (i*v, u*yup_i, ...) is a fresh m<k> == x*y (cvc5 runs out of its budget on the original)
; why it is the same claim: the original query with auxiliary variables, each defined by one equality (m == term); substituting the definitions back gives the original assertions (tests/test_proofs_cvc5.py checks it term by term)
; claim: symmetric policy: at 2i == u, Y(i) is floor(v/2) on an unreflected axis and ceil(v/2) on a reflected one (the world's lower integer)
; formula: forall u = 2i >= 1, 0 <= v <= u: Y(i) = (reflected ? ceil(v/2) : floor(v/2))
; bound: unbounded
; world coordinates: Reflected means s = -1: world value p - Y, so ceil(v/2) in the frame is the lower world integer, as the spec's rule for 2i == n demands.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected))))) (let ((a!2 (ite (and (= m1 (+ m2 u)) a!1) (- yup_i 1) yup_i))) (= a!2 (ite reflected (div (+ v 1) 2) (div v 2)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun yup_i () Int)
(declare-fun u () Int)
(declare-fun m1 () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun m2 () Int)
(declare-fun reflected () Bool)
(assert
 (let ((?x15 (* 2 u)))
 (let ((?x16 (* ?x15 yup_i)))
 (= m1 ?x16))))
(assert
 (let ((?x12 (* 2 i)))
 (let ((?x13 (* ?x12 v)))
 (= m2 ?x13))))
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (let ((?x12 (* 2 i)))
 (= ?x12 u)))
(assert
 (let ((?x43 (+ m2 u)))
 (<= m1 ?x43)))
(assert
 (let ((?x15 (* 2 u)))
 (let ((?x45 (+ m1 ?x15)))
 (let ((?x43 (+ m2 u)))
 (< ?x43 ?x45)))))
(assert
 (let ((?x32 (div v 2)))
(let ((?x30 (+ v 1)))
(let ((?x31 (div ?x30 2)))
(let ((?x33 (ite reflected ?x31 ?x32)))
(let ((?x28 (- yup_i 1)))
(let (($x23 (not reflected)))
(let ((?x12 (* 2 i)))
(let (($x25 (> ?x12 u)))
(let (($x26 (ite $x25 false $x23)))
(let (($x24 (< ?x12 u)))
(let (($x27 (ite $x24 true $x26)))
(let ((?x43 (+ m2 u)))
(let (($x47 (= m1 ?x43)))
(let (($x48 (and $x47 $x27)))
(let ((?x49 (ite $x48 ?x28 yup_i)))
(let (($x50 (= ?x49 ?x33)))
(not $x50))))))))))))))))))
(check-sat)
