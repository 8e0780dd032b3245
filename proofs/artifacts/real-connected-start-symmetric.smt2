; voxline lemma real-connected-start-symmetric (8r real endpoints)
; claim: symmetric policy: the start voxel and the first plane's voxel are neighbours (minor axes within 1, the driving axis steps by 0 or 1)
; formula: forall L >= 1, |d_k| <= |d_a| != 0, first plane past p_a inside the segment: |V(first) - V_start| <= 1, 0 <= (first - V_start_a)*s <= 1
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (* scale (* da (ite (< da 0) (- 1) 1)))) (a!2 (* 2 (- (* first scale) pa) (ite (< da 0) (- 1) 1))) (a!4 (= (ite (< dk 0) (- 0 dk) (- dk 0)) (* da (ite (< da 0) (- 1) 1)))) (a!8 (ite (= r_k 0) (ite (ite (= dk 0) false (< dk 0)) (- up_k 1) up_k) up_k)) (a!10 (ite (= r_a 0) (ite (ite (= da 0) false (< da 0)) (- up_a 1) up_a) up_a))) (let ((a!3 (< a!2 (* da (ite (< da 0) (- 1) 1)))) (a!5 (> a!2 (* da (ite (< da 0) (- 1) 1)))) (a!11 (* (- first a!10) (ite (< da 0) (- 1) 1)))) (let ((a!6 (ite a!3 (ite a!4 (< dk 0) (> dk 0)) (ite a!5 (ite a!4 (> dk 0) (< dk 0)) (distinct dk 0))))) (let ((a!7 (ite (< (* 2 rem) a!1) lower (ite (> (* 2 rem) a!1) (+ lower 1) (ite a!6 lower (+ lower 1)))))) (let ((a!9 (<= (ite (< (- a!7 a!8) 0) (- (- a!7 a!8)) (- a!7 a!8)) 1))) (and a!9 (>= a!11 0) (<= a!11 1)))))))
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
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x25 (* first scale)))
 (let ((?x26 (- ?x25 pa)))
 (let ((?x27 (* ?x26 ?x23)))
 (> ?x27 0)))))))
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
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (let ((?x69 (* da ?x23)))
 (let ((?x74 (* scale ?x69)))
 (< rem ?x74))))))
(assert
 (let (($x18 (< da 0)))
(let ((?x23 (ite $x18 (- 1) 1)))
(let (($x65 (= r_a 0)))
(let ((?x68 (ite $x65 (ite (ite (= da 0) false $x18) (- up_a 1) up_a) up_a)))
(let ((?x103 (* (- first ?x68) ?x23)))
(let ((?x52 (ite (ite (= dk 0) false (< dk 0)) (- up_k 1) up_k)))
(let (($x50 (= r_k 0)))
(let ((?x53 (ite $x50 ?x52 up_k)))
(let ((?x96 (+ lower 1)))
(let (($x15 (< dk 0)))
(let (($x86 (> dk 0)))
(let ((?x69 (* da ?x23)))
(let (($x85 (= (ite $x15 (- 0 dk) (- dk 0)) ?x69)))
(let (($x93 (ite (> (* 2 (* (- (* first scale) pa) ?x23)) ?x69) (ite $x85 $x86 $x15) (and (distinct dk 0) true))))
(let (($x94 (ite (< (* 2 (* (- (* first scale) pa) ?x23)) ?x69) (ite $x85 $x15 $x86) $x93)))
(let ((?x100 (ite (> (* 2 rem) (* scale ?x69)) ?x96 (ite $x94 lower ?x96))))
(let ((?x101 (ite (< (* 2 rem) (* scale ?x69)) lower ?x100)))
(let ((?x104 (- ?x101 ?x53)))
(let (($x111 (and (<= (ite (< ?x104 0) (- ?x104) ?x104) 1) (>= ?x103 0) (<= ?x103 1))))
(not $x111)))))))))))))))))))))
(check-sat)
