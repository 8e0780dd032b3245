; voxline lemma real-symmetry-ends (8r real endpoints)
; claim: symmetric policy, p + q integral: the end voxels add up to p + q on every axis but one with d_k == 0 and p_k half way
; formula: forall L >= 1, 2pk + dk = L*sk, not (dk = 0 and sk odd): end(p) + end(q) = sk
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate and end_coordinate (with tie_goes_down, spec.line.nearest), evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (ite (= r_p 0) (ite (ite (= dk 0) false (< dk 0)) (- up_p 1) up_p) up_p)) (a!2 (ite (= r_q 0) (ite (ite (= dk 0) false (> dk 0)) (- up_q 1) up_q) up_q))) (= (+ a!1 a!2) sk))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun sk () Int)
(declare-fun dk () Int)
(declare-fun pk () Int)
(declare-fun r_p () Int)
(declare-fun up_p () Int)
(declare-fun r_q () Int)
(declare-fun up_q () Int)
(assert
 (>= scale 1))
(assert
 (let ((?x14 (* scale sk)))
 (= (+ (* 2 pk) dk) ?x14)))
(assert
 (not (and (= dk 0) (= (mod sk 2) 1))))
(assert
 (= (+ (* 2 pk) scale) (+ (* (* 2 scale) up_p) r_p)))
(assert
 (>= r_p 0))
(assert
 (let ((?x23 (* 2 scale)))
 (< r_p ?x23)))
(assert
 (= (+ (* 2 (+ pk dk)) scale) (+ (* (* 2 scale) up_q) r_q)))
(assert
 (>= r_q 0))
(assert
 (let ((?x23 (* 2 scale)))
 (< r_q ?x23)))
(assert
 (let ((?x51 (ite (ite (= dk 0) false (> dk 0)) (- up_q 1) up_q)))
(let (($x49 (= r_q 0)))
(let ((?x52 (ite $x49 ?x51 up_q)))
(let ((?x35 (ite (ite (= dk 0) false (< dk 0)) (- up_p 1) up_p)))
(let (($x33 (= r_p 0)))
(let ((?x36 (ite $x33 ?x35 up_p)))
(let (($x54 (= (+ ?x36 ?x52) sk)))
(not $x54)))))))))
(check-sat)
