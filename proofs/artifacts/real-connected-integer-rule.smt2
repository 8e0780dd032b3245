; voxline lemma real-connected-integer-rule (8r real endpoints)
; claim: REFUTED (kept as a record): symmetric policy without the steep-axis exception (spec.line's rule read for real endpoints) keeps consecutive planes' voxels within 1 (it jumps 2 at the middle: the exception is needed)
; formula: forall L >= 1, |d_k| <= |d_a| != 0: |V(m + s) - V(m)| <= 1 with equal := False
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (* scale (* da (ite (< da 0) (- 1) 1)))) (a!2 (* (+ m (ite (< da 0) (- 1) 1)) scale)) (a!8 (* 2 (- (* m scale) pa) (ite (< da 0) (- 1) 1)))) (let ((a!3 (* 2 (- a!2 pa) (ite (< da 0) (- 1) 1))) (a!9 (< a!8 (* da (ite (< da 0) (- 1) 1)))) (a!10 (> a!8 (* da (ite (< da 0) (- 1) 1))))) (let ((a!4 (< a!3 (* da (ite (< da 0) (- 1) 1)))) (a!5 (> a!3 (* da (ite (< da 0) (- 1) 1)))) (a!11 (ite (ite a!9 (> dk 0) (ite a!10 (< dk 0) (distinct dk 0))) lower_0 (+ lower_0 1)))) (let ((a!6 (ite (ite a!4 (> dk 0) (ite a!5 (< dk 0) (distinct dk 0))) lower_1 (+ lower_1 1))) (a!12 (ite (< (* 2 rem_0) a!1) lower_0 (ite (> (* 2 rem_0) a!1) (+ lower_0 1) a!11)))) (let ((a!7 (ite (< (* 2 rem_1) a!1) lower_1 (ite (> (* 2 rem_1) a!1) (+ lower_1 1) a!6)))) (<= (ite (< (- a!7 a!12) 0) (- (- a!7 a!12)) (- a!7 a!12)) 1))))))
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
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x24 (* m scale)))
 (let ((?x25 (- ?x24 pa)))
 (let ((?x26 (* ?x25 ?x23)))
 (> ?x26 0)))))))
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
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x27 (* da ?x23)))
 (let ((?x32 (* scale ?x27)))
 (< rem_0 ?x32))))))
(assert
 (let ((?x65 (+ (* (* scale (* da (ite (< da 0) (- 1) 1))) lower_1) rem_1)))
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x61 (* (+ (* pk da) (* (- (* (+ m ?x23) scale) pa) dk)) ?x23)))
 (= ?x61 ?x65))))))
(assert
 (>= rem_1 0))
(assert
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x27 (* da ?x23)))
 (let ((?x32 (* scale ?x27)))
 (< rem_1 ?x32))))))
(assert
 (let ((?x53 (+ lower_0 1)))
(let (($x49 (and (distinct dk 0) true)))
(let (($x15 (< dk 0)))
(let (($x18 (< da 0)))
(let ((?x23 (ite $x18 (- 1) 1)))
(let ((?x27 (* da ?x23)))
(let ((?x24 (* m scale)))
(let ((?x25 (- ?x24 pa)))
(let ((?x26 (* ?x25 ?x23)))
(let ((?x46 (* 2 ?x26)))
(let (($x44 (> dk 0)))
(let ((?x54 (ite (ite (< ?x46 ?x27) $x44 (ite (> ?x46 ?x27) $x15 $x49)) lower_0 ?x53)))
(let ((?x58 (ite (< (* 2 rem_0) (* scale ?x27)) lower_0 (ite (> (* 2 rem_0) (* scale ?x27)) ?x53 ?x54))))
(let ((?x79 (+ lower_1 1)))
(let (($x76 (ite (> (* 2 (* (- (* (+ m ?x23) scale) pa) ?x23)) ?x27) $x15 $x49)))
(let (($x77 (ite (< (* 2 (* (- (* (+ m ?x23) scale) pa) ?x23)) ?x27) $x44 $x76)))
(let ((?x83 (ite (> (* 2 rem_1) (* scale ?x27)) ?x79 (ite $x77 lower_1 ?x79))))
(let ((?x84 (ite (< (* 2 rem_1) (* scale ?x27)) lower_1 ?x83)))
(let ((?x85 (- ?x84 ?x58)))
(let (($x89 (<= (ite (< ?x85 0) (- ?x85) ?x85) 1)))
(not $x89))))))))))))))))))))))
(check-sat)
