; voxline lemma real-ends-are-spec (8r real endpoints)
; claim: integer endpoints: the end voxels are p and q, every policy
; formula: forall a, d: end_coordinate(a, d, 1, start) = a, end_coordinate(a+d, d, 1, end) = a+d
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (= (mod (+ (* 2 a) 1) 2) 0)) (a!2 (- (div (+ (* 2 a) 1) 2) 1)) (a!5 (mod (+ (* 2 (+ a d)) 1) 2)) (a!6 (div (+ (* 2 (+ a d)) 1) 2))) (let ((a!3 (ite (ite (= d 0) false (< d 0)) a!2 (div (+ (* 2 a) 1) 2))) (a!7 (ite (= a!5 0) (ite (ite (= d 0) false (> d 0)) (- a!6 1) a!6) a!6)) (a!8 (ite (ite (= d 0) true (< d 0)) a!2 (div (+ (* 2 a) 1) 2))) (a!10 (ite (= a!5 0) (ite (ite (= d 0) true (> d 0)) (- a!6 1) a!6) a!6)) (a!11 (ite (ite (= d 0) (= (mod a!2 2) 0) (< d 0)) a!2 (div (+ (* 2 a) 1) 2))) (a!13 (ite (= d 0) (= (mod (- a!6 1) 2) 0) (> d 0)))) (let ((a!4 (ite a!1 a!3 (div (+ (* 2 a) 1) 2))) (a!9 (ite a!1 a!8 (div (+ (* 2 a) 1) 2))) (a!12 (ite a!1 a!11 (div (+ (* 2 a) 1) 2))) (a!14 (= (ite (= a!5 0) (ite a!13 (- a!6 1) a!6) a!6) (+ a d)))) (and (= a!4 a) (= a!7 (+ a d)) (= a!4 a) (= a!7 (+ a d)) (= a!4 a) (= a!7 (+ a d)) (= a!9 a) (= a!10 (+ a d)) (= a!4 a) (= a!7 (+ a d)) (= a!12 a) a!14))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun d () Int)
(declare-fun a () Int)
(assert
 (let ((?x21 (+ a d)))
(let ((?x23 (+ (* 2 ?x21) 1)))
(let ((?x24 (div ?x23 2)))
(let ((?x29 (- ?x24 1)))
(let ((?x50 (ite (ite (= d 0) (= (mod ?x29 2) 0) (> d 0)) ?x29 ?x24)))
(let (($x28 (= (mod ?x23 2) 0)))
(let ((?x8 (* 2 a)))
(let ((?x10 (+ ?x8 1)))
(let ((?x11 (div ?x10 2)))
(let ((?x18 (- ?x11 1)))
(let ((?x45 (ite (ite (= d 0) (= (mod ?x18 2) 0) (< d 0)) ?x18 ?x11)))
(let (($x17 (= (mod ?x10 2) 0)))
(let ((?x31 (ite $x28 (ite (ite (= d 0) false (> d 0)) ?x29 ?x24) ?x24)))
(let (($x33 (= ?x31 ?x21)))
(let ((?x20 (ite $x17 (ite (ite (= d 0) false (< d 0)) ?x18 ?x11) ?x11)))
(let (($x32 (= ?x20 a)))
(let ((?x39 (ite $x28 (ite (ite (= d 0) true (> d 0)) ?x29 ?x24) ?x24)))
(let ((?x36 (ite $x17 (ite (ite (= d 0) true (< d 0)) ?x18 ?x11) ?x11)))
(let (($x54 (and $x32 $x33 $x32 $x33 $x32 $x33 (= ?x36 a) (= ?x39 ?x21) $x32 $x33 (= (ite $x17 ?x45 ?x11) a) (= (ite $x28 ?x50 ?x24) ?x21))))
(not $x54)))))))))))))))))))))
(check-sat)
