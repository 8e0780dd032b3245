; voxline lemma real-within-half-start (8r real endpoints)
; claim: start policy: every plane voxel is within 1/2 of the crossing point
; formula: forall L >= 1, d_a != 0, pk, dk, pa, m: |V - S_k(t_m)| <= 1/2
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (< (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!2 (> (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!5 (+ (* pk da) (* (- (* m scale) pa) dk)))) (let ((a!3 (ite a!1 lower (ite a!2 (+ lower 1) (ite (> dk 0) lower (+ lower 1)))))) (let ((a!4 (* a!3 (* scale da (ite (< da 0) (- 1) 1))))) (let ((a!6 (- a!4 (* a!5 (ite (< da 0) (- 1) 1))))) (<= (ite (< (* 2 a!6) 0) (- (* 2 a!6)) (* 2 a!6)) (* scale da (ite (< da 0) (- 1) 1)))))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun da () Int)
(declare-fun dk () Int)
(declare-fun rem () Int)
(declare-fun lower () Int)
(declare-fun pa () Int)
(declare-fun m () Int)
(declare-fun pk () Int)
(assert
 (>= scale 1))
(assert
 (and (distinct da 0) true))
(assert
 (<= (ite (< dk 0) (- dk) dk) (ite (< da 0) (- da) da)))
(assert
 (let ((?x36 (+ (* (* scale (* da (ite (< da 0) (- 1) 1))) lower) rem)))
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x31 (* (+ (* pk da) (* (- (* m scale) pa) dk)) ?x23)))
 (= ?x31 ?x36))))))
(assert
 (>= rem 0))
(assert
 (let ((?x32 (* scale (* da (ite (< da 0) (- 1) 1)))))
 (< rem ?x32)))
(assert
 (let (($x18 (< da 0)))
(let ((?x23 (ite $x18 (- 1) 1)))
(let ((?x41 (* (* scale da) ?x23)))
(let ((?x31 (* (+ (* pk da) (* (- (* m scale) pa) dk)) ?x23)))
(let ((?x47 (+ lower 1)))
(let ((?x51 (ite (> (* 2 rem) (* scale (* da ?x23))) ?x47 (ite (> dk 0) lower ?x47))))
(let ((?x52 (ite (< (* 2 rem) (* scale (* da ?x23))) lower ?x51)))
(let ((?x26 (* 2 (- (* ?x52 ?x41) ?x31))))
(let (($x56 (<= (ite (< ?x26 0) (- ?x26) ?x26) ?x41)))
(not $x56)))))))))))
(check-sat)
