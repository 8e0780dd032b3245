; voxline lemma real-within-half-symmetric (8r real endpoints)
; claim: symmetric policy: every plane voxel is within 1/2 of the crossing point
; formula: forall L >= 1, d_a != 0, pk, dk, pa, m: |V - S_k(t_m)| <= 1/2
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (* scale (* da (ite (< da 0) (- 1) 1)))) (a!2 (* 2 (- (* m scale) pa) (ite (< da 0) (- 1) 1))) (a!4 (= (ite (< dk 0) (- 0 dk) (- dk 0)) (* da (ite (< da 0) (- 1) 1)))) (a!9 (+ (* pk da) (* (- (* m scale) pa) dk)))) (let ((a!3 (< a!2 (* da (ite (< da 0) (- 1) 1)))) (a!5 (> a!2 (* da (ite (< da 0) (- 1) 1))))) (let ((a!6 (ite a!3 (ite a!4 (< dk 0) (> dk 0)) (ite a!5 (ite a!4 (> dk 0) (< dk 0)) (distinct dk 0))))) (let ((a!7 (ite (< (* 2 rem) a!1) lower (ite (> (* 2 rem) a!1) (+ lower 1) (ite a!6 lower (+ lower 1)))))) (let ((a!8 (* a!7 (* scale da (ite (< da 0) (- 1) 1))))) (let ((a!10 (- a!8 (* a!9 (ite (< da 0) (- 1) 1))))) (<= (ite (< (* 2 a!10) 0) (- (* 2 a!10)) (* 2 a!10)) (* scale da (ite (< da 0) (- 1) 1)))))))))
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
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x27 (* da ?x23)))
 (let ((?x32 (* scale ?x27)))
 (< rem ?x32))))))
(assert
 (let (($x18 (< da 0)))
(let ((?x23 (ite $x18 (- 1) 1)))
(let ((?x62 (* (* scale da) ?x23)))
(let ((?x31 (* (+ (* pk da) (* (- (* m scale) pa) dk)) ?x23)))
(let ((?x55 (+ lower 1)))
(let (($x15 (< dk 0)))
(let (($x44 (> dk 0)))
(let ((?x27 (* da ?x23)))
(let (($x43 (= (ite $x15 (- 0 dk) (- dk 0)) ?x27)))
(let (($x52 (ite (> (* 2 (* (- (* m scale) pa) ?x23)) ?x27) (ite $x43 $x44 $x15) (and (distinct dk 0) true))))
(let (($x53 (ite (< (* 2 (* (- (* m scale) pa) ?x23)) ?x27) (ite $x43 $x15 $x44) $x52)))
(let ((?x59 (ite (> (* 2 rem) (* scale ?x27)) ?x55 (ite $x53 lower ?x55))))
(let ((?x60 (ite (< (* 2 rem) (* scale ?x27)) lower ?x59)))
(let ((?x65 (* 2 (- (* ?x60 ?x62) ?x31))))
(let (($x69 (<= (ite (< ?x65 0) (- ?x65) ?x65) ?x62)))
(not $x69)))))))))))))))))
(check-sat)
