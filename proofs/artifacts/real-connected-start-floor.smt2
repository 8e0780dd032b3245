; voxline lemma real-connected-start-floor (8r real endpoints)
; claim: floor policy: the start voxel and the first plane's voxel are neighbours (minor axes within 1, the driving axis steps by 0 or 1)
; formula: forall L >= 1, |d_k| <= |d_a| != 0, first plane past p_a inside the segment: |V(first) - V_start| <= 1, 0 <= (first - V_start_a)*s <= 1
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (< (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!2 (> (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!3 (ite (= r_k 0) (ite (ite (= dk 0) true (< dk 0)) (- up_k 1) up_k) up_k)) (a!5 (ite (= r_a 0) (ite (ite (= da 0) true (< da 0)) (- up_a 1) up_a) up_a))) (let ((a!4 (- (ite a!1 lower (ite a!2 (+ lower 1) lower)) a!3)) (a!6 (* (- first a!5) (ite (< da 0) (- 1) 1)))) (and (<= (ite (< a!4 0) (- a!4) a!4) 1) (>= a!6 0) (<= a!6 1))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun da () Int)
(declare-fun dk () Int)
(declare-fun pa () Int)
(declare-fun first () Int)
(declare-fun r_k () Int)
(declare-fun up_k () Int)
(declare-fun pk () Int)
(declare-fun r_a () Int)
(declare-fun up_a () Int)
(declare-fun rem () Int)
(declare-fun lower () Int)
(assert
 (>= scale 1))
(assert
 (and (distinct da 0) true))
(assert
 (<= (ite (< dk 0) (- dk) dk) (ite (< da 0) (- da) da)))
(assert
 (> (* (- (* first scale) pa) (ite (< da 0) (- 1) 1)) 0))
(assert
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (<= (* (- (* (- first ?x23) scale) pa) ?x23) 0))))
(assert
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (< (* (- (- (* first scale) pa) da) ?x23) 0))))
(assert
 (= (+ (* 2 pk) scale) (+ (* (* 2 scale) up_k) r_k)))
(assert
 (>= r_k 0))
(assert
 (let ((?x40 (* 2 scale)))
 (< r_k ?x40)))
(assert
 (= (+ (* 2 pa) scale) (+ (* (* 2 scale) up_a) r_a)))
(assert
 (>= r_a 0))
(assert
 (let ((?x40 (* 2 scale)))
 (< r_a ?x40)))
(assert
 (let ((?x78 (+ (* (* scale (* da (ite (< da 0) (- 1) 1))) lower) rem)))
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (= (* (+ (* pk da) (* (- (* first scale) pa) dk)) ?x23) ?x78)))))
(assert
 (>= rem 0))
(assert
 (let ((?x74 (* scale (* da (ite (< da 0) (- 1) 1)))))
 (< rem ?x74)))
(assert
 (let (($x18 (< da 0)))
(let ((?x23 (ite $x18 (- 1) 1)))
(let (($x65 (= r_a 0)))
(let ((?x68 (ite $x65 (ite (ite (= da 0) true $x18) (- up_a 1) up_a) up_a)))
(let ((?x83 (* (- first ?x68) ?x23)))
(let ((?x52 (ite (ite (= dk 0) true (< dk 0)) (- up_k 1) up_k)))
(let (($x50 (= r_k 0)))
(let ((?x53 (ite $x50 ?x52 up_k)))
(let ((?x90 (ite (> (* 2 rem) (* scale (* da ?x23))) (+ lower 1) lower)))
(let ((?x91 (ite (< (* 2 rem) (* scale (* da ?x23))) lower ?x90)))
(let ((?x84 (- ?x91 ?x53)))
(let (($x97 (and (<= (ite (< ?x84 0) (- ?x84) ?x84) 1) (>= ?x83 0) (<= ?x83 1))))
(not $x97))))))))))))))
(check-sat)
