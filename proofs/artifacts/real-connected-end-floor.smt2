; voxline lemma real-connected-end-floor (8r real endpoints)
; claim: floor policy: the last plane's voxel and the end voxel are neighbours (minor axes within 1, the driving axis steps by 0 or 1)
; formula: forall L >= 1, |d_k| <= |d_a| != 0, last plane before q_a inside the segment: |V_end - V(last)| <= 1, 0 <= (V_end_a - last)*s <= 1
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (ite (= r_k 0) (ite (ite (= dk 0) true (> dk 0)) (- up_k 1) up_k) up_k)) (a!2 (< (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!3 (> (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!5 (ite (= r_a 0) (ite (ite (= da 0) true (> da 0)) (- up_a 1) up_a) up_a))) (let ((a!4 (- a!1 (ite a!2 lower (ite a!3 (+ lower 1) lower)))) (a!6 (* (- a!5 last) (ite (< da 0) (- 1) 1)))) (and (<= (ite (< a!4 0) (- a!4) a!4) 1) (>= a!6 0) (<= a!6 1))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun da () Int)
(declare-fun dk () Int)
(declare-fun pa () Int)
(declare-fun last () Int)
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
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (< (* (- (* last scale) (+ pa da)) ?x23) 0))))
(assert
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (>= (* (- (* (+ last ?x23) scale) (+ pa da)) ?x23) 0))))
(assert
 (> (* (- (* last scale) pa) (ite (< da 0) (- 1) 1)) 0))
(assert
 (= (+ (* 2 (+ pk dk)) scale) (+ (* (* 2 scale) up_k) r_k)))
(assert
 (>= r_k 0))
(assert
 (let ((?x42 (* 2 scale)))
 (< r_k ?x42)))
(assert
 (= (+ (* 2 (+ pa da)) scale) (+ (* (* 2 scale) up_a) r_a)))
(assert
 (>= r_a 0))
(assert
 (let ((?x42 (* 2 scale)))
 (< r_a ?x42)))
(assert
 (let ((?x82 (+ (* (* scale (* da (ite (< da 0) (- 1) 1))) lower) rem)))
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (= (* (+ (* pk da) (* (- (* last scale) pa) dk)) ?x23) ?x82)))))
(assert
 (>= rem 0))
(assert
 (let ((?x78 (* scale (* da (ite (< da 0) (- 1) 1)))))
 (< rem ?x78)))
(assert
 (let (($x18 (< da 0)))
(let ((?x23 (ite $x18 (- 1) 1)))
(let ((?x71 (ite (ite (= da 0) true (> da 0)) (- up_a 1) up_a)))
(let (($x69 (= r_a 0)))
(let ((?x72 (ite $x69 ?x71 up_a)))
(let ((?x87 (* (- ?x72 last) ?x23)))
(let ((?x94 (ite (> (* 2 rem) (* scale (* da ?x23))) (+ lower 1) lower)))
(let ((?x95 (ite (< (* 2 rem) (* scale (* da ?x23))) lower ?x94)))
(let ((?x55 (ite (ite (= dk 0) true (> dk 0)) (- up_k 1) up_k)))
(let (($x53 (= r_k 0)))
(let ((?x56 (ite $x53 ?x55 up_k)))
(let ((?x88 (- ?x56 ?x95)))
(let (($x101 (and (<= (ite (< ?x88 0) (- ?x88) ?x88) 1) (>= ?x87 0) (<= ?x87 1))))
(not $x101)))))))))))))))
(check-sat)
