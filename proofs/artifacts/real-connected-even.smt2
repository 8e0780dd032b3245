; voxline lemma real-connected-even (8r real endpoints)
; claim: REFUTED (kept as a record): even policy: consecutive planes' voxels differ by at most 1 (two ties 1 apart round to even integers 2 apart)
; formula: forall L >= 1, |d_k| <= |d_a| != 0, both planes inside: |V(m + s) - V(m)| <= 1
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (< (* 2 rem_1) (* scale da (ite (< da 0) (- 1) 1)))) (a!2 (> (* 2 rem_1) (* scale da (ite (< da 0) (- 1) 1)))) (a!4 (< (* 2 rem_0) (* scale da (ite (< da 0) (- 1) 1)))) (a!5 (> (* 2 rem_0) (* scale da (ite (< da 0) (- 1) 1))))) (let ((a!3 (ite a!2 (+ lower_1 1) (ite (= (mod lower_1 2) 0) lower_1 (+ lower_1 1)))) (a!6 (ite a!5 (+ lower_0 1) (ite (= (mod lower_0 2) 0) lower_0 (+ lower_0 1))))) (let ((a!7 (ite (< (- (ite a!1 lower_1 a!3) (ite a!4 lower_0 a!6)) 0) (- (- (ite a!1 lower_1 a!3) (ite a!4 lower_0 a!6))) (- (ite a!1 lower_1 a!3) (ite a!4 lower_0 a!6))))) (<= a!7 1))))
; expected: sat (a model is a counterexample: the claim is false)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun da () Int)
(declare-fun dk () Int)
(declare-fun pa () Int)
(declare-fun m () Int)
(declare-fun rem_0 () Int)
(declare-fun lower_0 () Int)
(declare-fun pk () Int)
(declare-fun rem_1 () Int)
(declare-fun lower_1 () Int)
(assert
 (>= scale 1))
(assert
 (and (distinct da 0) true))
(assert
 (<= (ite (< dk 0) (- dk) dk) (ite (< da 0) (- da) da)))
(assert
 (> (* (- (* m scale) pa) (ite (< da 0) (- 1) 1)) 0))
(assert
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (< (* (- (- (* (+ m ?x23) scale) pa) da) ?x23) 0))))
(assert
 (let ((?x36 (+ (* (* scale (* da (ite (< da 0) (- 1) 1))) lower_0) rem_0)))
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (= (* (+ (* pk da) (* (- (* m scale) pa) dk)) ?x23) ?x36)))))
(assert
 (>= rem_0 0))
(assert
 (let ((?x32 (* scale (* da (ite (< da 0) (- 1) 1)))))
 (< rem_0 ?x32)))
(assert
 (let ((?x59 (+ (* (* scale (* da (ite (< da 0) (- 1) 1))) lower_1) rem_1)))
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x55 (* (+ (* pk da) (* (- (* (+ m ?x23) scale) pa) dk)) ?x23)))
 (= ?x55 ?x59))))))
(assert
 (>= rem_1 0))
(assert
 (let ((?x32 (* scale (* da (ite (< da 0) (- 1) 1)))))
 (< rem_1 ?x32)))
(assert
 (let ((?x48 (+ lower_0 1)))
(let ((?x32 (* scale (* da (ite (< da 0) (- 1) 1)))))
(let ((?x47 (* 2 rem_0)))
(let ((?x52 (ite (> ?x47 ?x32) ?x48 (ite (= (mod lower_0 2) 0) lower_0 ?x48))))
(let ((?x53 (ite (< ?x47 ?x32) lower_0 ?x52)))
(let ((?x70 (+ lower_1 1)))
(let ((?x74 (ite (> (* 2 rem_1) ?x32) ?x70 (ite (= (mod lower_1 2) 0) lower_1 ?x70))))
(let ((?x75 (ite (< (* 2 rem_1) ?x32) lower_1 ?x74)))
(let ((?x76 (- ?x75 ?x53)))
(let (($x80 (<= (ite (< ?x76 0) (- ?x76) ?x76) 1)))
(not $x80))))))))))))
(check-sat)
