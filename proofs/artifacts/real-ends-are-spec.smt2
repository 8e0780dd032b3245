; voxline lemma real-ends-are-spec (8r real endpoints)
; claim: integer endpoints: the end voxels are p and q, every policy
; formula: forall a, b, d = b - a: end_coordinate(a, d, 1, at p) = a, end_coordinate(b, d, 1, at q) = b
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (= (mod (+ (* 2 a) 1) 2) 0)) (a!2 (- (div (+ (* 2 a) 1) 2) 1)) (a!5 (= (mod (+ (* 2 b) 1) 2) 0)) (a!6 (- (div (+ (* 2 b) 1) 2) 1))) (let ((a!3 (ite (ite (= d 0) false (< d 0)) a!2 (div (+ (* 2 a) 1) 2))) (a!7 (ite (ite (= d 0) false (> d 0)) a!6 (div (+ (* 2 b) 1) 2))) (a!9 (ite (ite (= d 0) true (< d 0)) a!2 (div (+ (* 2 a) 1) 2))) (a!11 (ite (ite (= d 0) true (> d 0)) a!6 (div (+ (* 2 b) 1) 2))) (a!13 (ite (ite (= d 0) (= (mod a!2 2) 0) (< d 0)) a!2 (div (+ (* 2 a) 1) 2))) (a!15 (ite (ite (= d 0) (= (mod a!6 2) 0) (> d 0)) a!6 (div (+ (* 2 b) 1) 2)))) (let ((a!4 (ite a!1 a!3 (div (+ (* 2 a) 1) 2))) (a!8 (ite a!5 a!7 (div (+ (* 2 b) 1) 2))) (a!10 (ite a!1 a!9 (div (+ (* 2 a) 1) 2))) (a!12 (ite a!5 a!11 (div (+ (* 2 b) 1) 2))) (a!14 (ite a!1 a!13 (div (+ (* 2 a) 1) 2))) (a!16 (ite a!5 a!15 (div (+ (* 2 b) 1) 2)))) (and (= a!4 a) (= a!8 b) (= a!4 a) (= a!8 b) (= a!4 a) (= a!8 b) (= a!10 a) (= a!12 b) (= a!4 a) (= a!8 b) (= a!14 a) (= a!16 b)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun a () Int)
(declare-fun b () Int)
(declare-fun d () Int)
(assert
 (= d (- b a)))
(assert
 (let ((?x24 (* 2 b)))
(let ((?x25 (+ ?x24 1)))
(let ((?x26 (div ?x25 2)))
(let ((?x31 (- ?x26 1)))
(let ((?x52 (ite (ite (= d 0) (= (mod ?x31 2) 0) (> d 0)) ?x31 ?x26)))
(let (($x30 (= (mod ?x25 2) 0)))
(let ((?x11 (* 2 a)))
(let ((?x13 (+ ?x11 1)))
(let ((?x14 (div ?x13 2)))
(let ((?x21 (- ?x14 1)))
(let ((?x47 (ite (ite (= d 0) (= (mod ?x21 2) 0) (< d 0)) ?x21 ?x14)))
(let (($x20 (= (mod ?x13 2) 0)))
(let ((?x33 (ite $x30 (ite (ite (= d 0) false (> d 0)) ?x31 ?x26) ?x26)))
(let (($x35 (= ?x33 b)))
(let ((?x23 (ite $x20 (ite (ite (= d 0) false (< d 0)) ?x21 ?x14) ?x14)))
(let (($x34 (= ?x23 a)))
(let ((?x41 (ite $x30 (ite (ite (= d 0) true (> d 0)) ?x31 ?x26) ?x26)))
(let ((?x38 (ite $x20 (ite (ite (= d 0) true (< d 0)) ?x21 ?x14) ?x14)))
(let (($x56 (and $x34 $x35 $x34 $x35 $x34 $x35 (= ?x38 a) (= ?x41 b) $x34 $x35 (= (ite $x20 ?x47 ?x14) a) (= (ite $x30 ?x52 ?x26) b))))
(not $x56)))))))))))))))))))))
(check-sat)
