; voxline lemma real-walk-axis (8r real endpoints)
; claim: walk, one axis, rational endpoints: the start voxel holds p_k, every crossing is strictly inside (0, 1), and after count moves the voxel holds q_k
; formula: forall L >= 1, pk != qk: |start - p_k| <= 1/2, |start + s*count - q_k| <= 1/2, 0 < t_1 < ... < t_count < 1
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (ite (< qk pk) (+ (- (- q1) 1) 1) q2)) (a!3 (+ (- (- (- q1) 1) (+ q0 1)) 1)) (a!6 (* (+ (* 2 (+ q0 1)) 1) scale)) (a!7 (+ (* 2 (- (- q1) 1)) 1)) (a!10 (* 2 (ite (< (- qk pk) 0) (- (- qk pk)) (- qk pk))))) (let ((a!2 (- (* 2 (ite (> qk pk) (+ q0 1) a!1) scale) (* 2 pk))) (a!4 (+ (ite (> qk pk) (+ q0 1) a!1) (* (ite (> qk pk) 1 (- 1)) (ite (> a!3 0) a!3 0)))) (a!8 (ite (> qk pk) (- a!6 (* 2 pk)) (ite (< qk pk) (- (* 2 pk) (* a!7 scale)) (* 2 scale)))) (a!9 (* (* 2 scale) (- (ite (> a!3 0) a!3 0) 1)))) (let ((a!5 (ite (< (- (* 2 a!4 scale) (* 2 qk)) 0) (- (- (* 2 a!4 scale) (* 2 qk))) (- (* 2 a!4 scale) (* 2 qk)))) (a!11 (=> (> (ite (> a!3 0) a!3 0) 0) (and (> a!8 0) (< (+ a!8 a!9) a!10)))) (a!12 (or (= (ite (> a!3 0) a!3 0) 0) (<= a!8 (* 2 scale))))) (and (<= (ite (< a!2 0) (- a!2) a!2) scale) (<= a!5 scale) a!11 a!12 (>= (ite (> a!3 0) a!3 0) 0)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun qk () Int)
(declare-fun pk () Int)
(declare-fun r0 () Int)
(declare-fun q0 () Int)
(declare-fun r1 () Int)
(declare-fun q1 () Int)
(declare-fun r2 () Int)
(declare-fun q2 () Int)
(assert
 (>= scale 1))
(assert
 (and (distinct pk qk) true))
(assert
 (= (- (* 2 (ite (> qk pk) pk qk)) scale) (+ (* (* 2 scale) q0) r0)))
(assert
 (>= r0 0))
(assert
 (let ((?x18 (* 2 scale)))
 (< r0 ?x18)))
(assert
 (= (- (- (* 2 (ite (> qk pk) qk pk)) scale)) (+ (* (* 2 scale) q1) r1)))
(assert
 (>= r1 0))
(assert
 (let ((?x18 (* 2 scale)))
 (< r1 ?x18)))
(assert
 (= (+ (* 2 pk) scale) (+ (* (* 2 scale) q2) r2)))
(assert
 (>= r2 0))
(assert
 (let ((?x18 (* 2 scale)))
 (< r2 ?x18)))
(assert
 (let ((?x41 (+ (- (- (- q1) 1) (+ q0 1)) 1)))
(let ((?x43 (ite (> ?x41 0) ?x41 0)))
(let ((?x18 (* 2 scale)))
(let ((?x44 (* 2 pk)))
(let (($x12 (< qk pk)))
(let ((?x64 (ite $x12 (- ?x44 (* (+ (* 2 (- (- q1) 1)) 1) scale)) ?x18)))
(let (($x11 (> qk pk)))
(let ((?x65 (ite $x11 (- (* (+ (* 2 (+ q0 1)) 1) scale) ?x44) ?x64)))
(let ((?x72 (* 2 (ite (< (- qk pk) 0) (- (- qk pk)) (- qk pk)))))
(let (($x97 (=> (> ?x43 0) (and (> ?x65 0) (< (+ ?x65 (* ?x18 (- ?x43 1))) ?x72)))))
(let ((?x84 (* 2 qk)))
(let ((?x27 (+ q0 1)))
(let ((?x55 (ite $x11 ?x27 (ite $x12 (+ (- (- q1) 1) 1) q2))))
(let ((?x85 (- (* (* 2 (+ ?x55 (* (ite $x11 1 (- 1)) ?x43))) scale) ?x84)))
(let ((?x77 (- (* (* 2 ?x55) scale) ?x44)))
(let (($x102 (and (<= (ite (< ?x77 0) (- ?x77) ?x77) scale) (<= (ite (< ?x85 0) (- ?x85) ?x85) scale) $x97 (or (= ?x43 0) (<= ?x65 ?x18)) (>= ?x43 0))))
(not $x102))))))))))))))))))
(check-sat)
