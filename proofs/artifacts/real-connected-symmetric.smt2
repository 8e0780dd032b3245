; voxline lemma real-connected-symmetric (8r real endpoints)
; claim: symmetric policy: consecutive planes' voxels differ by at most 1 on every axis
; formula: forall L >= 1, |d_k| <= |d_a| != 0, both planes inside: |V(m + s) - V(m)| <= 1
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (* scale (* da (ite (< da 0) (- 1) 1)))) (a!2 (* (+ m (ite (< da 0) (- 1) 1)) scale)) (a!5 (= (ite (< dk 0) (- 0 dk) (- dk 0)) (* da (ite (< da 0) (- 1) 1)))) (a!9 (* 2 (- (* m scale) pa) (ite (< da 0) (- 1) 1)))) (let ((a!3 (* 2 (- a!2 pa) (ite (< da 0) (- 1) 1))) (a!10 (< a!9 (* da (ite (< da 0) (- 1) 1)))) (a!11 (> a!9 (* da (ite (< da 0) (- 1) 1))))) (let ((a!4 (< a!3 (* da (ite (< da 0) (- 1) 1)))) (a!6 (> a!3 (* da (ite (< da 0) (- 1) 1)))) (a!12 (ite a!10 (ite a!5 (< dk 0) (> dk 0)) (ite a!11 (ite a!5 (> dk 0) (< dk 0)) (distinct dk 0))))) (let ((a!7 (ite a!4 (ite a!5 (< dk 0) (> dk 0)) (ite a!6 (ite a!5 (> dk 0) (< dk 0)) (distinct dk 0)))) (a!13 (ite (< (* 2 rem_0) a!1) lower_0 (ite (> (* 2 rem_0) a!1) (+ lower_0 1) (ite a!12 lower_0 (+ lower_0 1)))))) (let ((a!8 (ite (< (* 2 rem_1) a!1) lower_1 (ite (> (* 2 rem_1) a!1) (+ lower_1 1) (ite a!7 lower_1 (+ lower_1 1)))))) (<= (ite (< (- a!8 a!13) 0) (- (- a!8 a!13)) (- a!8 a!13)) 1))))))
; expected: unsat (no counterexample: the claim holds)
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
 (let ((?x71 (+ (* (* scale (* da (ite (< da 0) (- 1) 1))) lower_1) rem_1)))
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x67 (* (+ (* pk da) (* (- (* (+ m ?x23) scale) pa) dk)) ?x23)))
 (= ?x67 ?x71))))))
(assert
 (>= rem_1 0))
(assert
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x27 (* da ?x23)))
 (let ((?x32 (* scale ?x27)))
 (< rem_1 ?x32))))))
(assert
 (let ((?x55 (+ lower_0 1)))
(let (($x51 (and (distinct dk 0) true)))
(let (($x15 (< dk 0)))
(let (($x44 (> dk 0)))
(let (($x18 (< da 0)))
(let ((?x23 (ite $x18 (- 1) 1)))
(let ((?x27 (* da ?x23)))
(let (($x43 (= (ite $x15 (- 0 dk) (- dk 0)) ?x27)))
(let (($x46 (ite $x43 $x44 $x15)))
(let (($x52 (ite (> (* 2 (* (- (* m scale) pa) ?x23)) ?x27) $x46 $x51)))
(let (($x45 (ite $x43 $x15 $x44)))
(let (($x53 (ite (< (* 2 (* (- (* m scale) pa) ?x23)) ?x27) $x45 $x52)))
(let ((?x59 (ite (> (* 2 rem_0) (* scale ?x27)) ?x55 (ite $x53 lower_0 ?x55))))
(let ((?x60 (ite (< (* 2 rem_0) (* scale ?x27)) lower_0 ?x59)))
(let ((?x81 (+ lower_1 1)))
(let (($x78 (ite (> (* 2 (* (- (* (+ m ?x23) scale) pa) ?x23)) ?x27) $x46 $x51)))
(let (($x79 (ite (< (* 2 (* (- (* (+ m ?x23) scale) pa) ?x23)) ?x27) $x45 $x78)))
(let ((?x85 (ite (> (* 2 rem_1) (* scale ?x27)) ?x81 (ite $x79 lower_1 ?x81))))
(let ((?x86 (ite (< (* 2 rem_1) (* scale ?x27)) lower_1 ?x85)))
(let ((?x91 (- ?x86 ?x60)))
(let (($x95 (<= (ite (< ?x91 0) (- ?x91) ?x91) 1)))
(not $x95)))))))))))))))))))))))
(check-sat)
