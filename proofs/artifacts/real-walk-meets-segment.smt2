; voxline lemma real-walk-meets-segment (8r real endpoints)
; claim: walk, rational endpoints: every voxel of the walk holds the segment's point at the time of its move (the walk lies in the supercover)
; formula: forall L >= 1, pk, qk, 0 <= T <= 1, before(T) <= c <= by(T): |start + s*c - S_k(T)| <= 1/2
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1; each axis of a walk voxel on its own, every axis at the same time.
; ties to: the spec's own voxline.spec.real_walk.axis_crossings and crossing_time, and voxline.spec.corners.moves_first, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (ite (< qk pk) (+ (- (- q1) 1) 1) q2)) (a!2 (* (ite (> qk pk) 1 (ite (< qk pk) (- 1) 0)) c))) (let ((a!3 (* (+ (ite (> qk pk) (+ q0 1) a!1) a!2) scale td))) (let ((a!4 (- a!3 (+ (* pk td) (* tn (- qk pk)))))) (<= (ite (< (* 2 a!4) 0) (- (* 2 a!4)) (* 2 a!4)) (* scale td)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun td () Int)
(declare-fun tn () Int)
(declare-fun c () Int)
(declare-fun q0 () Int)
(declare-fun q1 () Int)
(declare-fun pk () Int)
(declare-fun qk () Int)
(declare-fun r0 () Int)
(declare-fun r1 () Int)
(declare-fun r2 () Int)
(declare-fun q2 () Int)
(assert
 (>= scale 1))
(assert
 (>= td 1))
(assert
 (>= tn 0))
(assert
 (<= tn td))
(assert
 (>= c 0))
(assert
 (let ((?x46 (+ (- (- (- q1) 1) (+ q0 1)) 1)))
 (let ((?x48 (ite (> ?x46 0) ?x46 0)))
 (<= c ?x48))))
(assert
 (let ((?x75 (* 2 (ite (< (- qk pk) 0) (- (- qk pk)) (- qk pk)))))
 (let ((?x85 (* tn ?x75)))
 (let ((?x24 (* 2 scale)))
 (let ((?x49 (* 2 pk)))
 (let (($x18 (< qk pk)))
 (let ((?x69 (ite $x18 (- ?x49 (* (+ (* 2 (- (- q1) 1)) 1) scale)) ?x24)))
 (let (($x17 (> qk pk)))
 (let ((?x70 (ite $x17 (- (* (+ (* 2 (+ q0 1)) 1) scale) ?x49) ?x69)))
 (let (($x83 (= c 0)))
 (or $x83 (<= (* (+ ?x70 (* ?x24 (- c 1))) td) ?x85))))))))))))
(assert
 (let ((?x75 (* 2 (ite (< (- qk pk) 0) (- (- qk pk)) (- qk pk)))))
 (let ((?x85 (* tn ?x75)))
 (let ((?x24 (* 2 scale)))
 (let ((?x49 (* 2 pk)))
 (let (($x18 (< qk pk)))
 (let ((?x69 (ite $x18 (- ?x49 (* (+ (* 2 (- (- q1) 1)) 1) scale)) ?x24)))
 (let (($x17 (> qk pk)))
 (let ((?x70 (ite $x17 (- (* (+ (* 2 (+ q0 1)) 1) scale) ?x49) ?x69)))
 (let ((?x46 (+ (- (- (- q1) 1) (+ q0 1)) 1)))
 (let ((?x48 (ite (> ?x46 0) ?x46 0)))
 (or (= c ?x48) (>= (* (+ ?x70 (* ?x24 c)) td) ?x85)))))))))))))
(assert
 (= (- (* 2 (ite (> qk pk) pk qk)) scale) (+ (* (* 2 scale) q0) r0)))
(assert
 (>= r0 0))
(assert
 (let ((?x24 (* 2 scale)))
 (< r0 ?x24)))
(assert
 (= (- (- (* 2 (ite (> qk pk) qk pk)) scale)) (+ (* (* 2 scale) q1) r1)))
(assert
 (>= r1 0))
(assert
 (let ((?x24 (* 2 scale)))
 (< r1 ?x24)))
(assert
 (= (+ (* 2 pk) scale) (+ (* (* 2 scale) q2) r2)))
(assert
 (>= r2 0))
(assert
 (let ((?x24 (* 2 scale)))
 (< r2 ?x24)))
(assert
 (let ((?x107 (* scale td)))
(let ((?x32 (+ q0 1)))
(let (($x17 (> qk pk)))
(let ((?x60 (ite $x17 ?x32 (ite (< qk pk) (+ (- (- q1) 1) 1) q2))))
(let ((?x96 (+ ?x60 (* (ite $x17 1 (ite (< qk pk) (- 1) 0)) c))))
(let ((?x102 (- (* (* ?x96 scale) td) (+ (* pk td) (* tn (- qk pk))))))
(let ((?x103 (* 2 ?x102)))
(let (($x108 (<= (ite (< ?x103 0) (- ?x103) ?x103) ?x107)))
(not $x108))))))))))
(check-sat)
