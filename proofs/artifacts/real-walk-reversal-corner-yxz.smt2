; voxline lemma real-walk-reversal-corner-yxz (8r real endpoints)
; claim: REFUTED (kept as a record; the symmetric policy is needed): yxz corners, rational endpoints: at every corner of two axes the walk from q to p (at 1 - t, direction flipped) passes through the same middle voxel (the counterexample searched with p_0 = j + 1/4)
; formula: forall L >= 1, p, q, crossings c0, c1 at the same t: middle(p, q, t) = middle(q, p, 1 - t)
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1; each axis of a walk voxel on its own, every axis at the same time.
; ties to: the spec's own voxline.spec.real_walk.axis_crossings and crossing_time, and voxline.spec.corners.moves_first, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (ite (< q0 p0) (+ (- (- q1_0) 1) 1) q2_0)) (a!2 (ite (> q0 p0) 1 (ite (< q0 p0) (- 1) 0))) (a!4 (+ (- (- (- q1_0) 1) (+ q0_0 1)) 1)) (a!7 (ite (< q1 p1) (+ (- (- q1_1) 1) 1) q2_1)) (a!8 (ite (> q1 p1) 1 (ite (< q1 p1) (- 1) 0))) (a!10 (+ (- (- (- q1_1) 1) (+ q0_1 1)) 1))) (let ((a!3 (+ (ite (> q0 p0) (+ q0_0 1) a!1) (* a!2 (+ (- c0 1) (ite false 1 0))))) (a!5 (+ (ite (> q0 p0) (+ q0_0 1) a!1) (* a!2 (ite (> a!4 0) a!4 0)))) (a!6 (+ (- (ite (> a!4 0) a!4 0) c0) (ite false 1 0))) (a!9 (* a!8 (+ (- c1 1) (ite (not false) 1 0)))) (a!11 (+ (ite (> q1 p1) (+ q0_1 1) a!7) (* a!8 (ite (> a!10 0) a!10 0)))) (a!12 (+ (- (ite (> a!10 0) a!10 0) c1) (ite (not false) 1 0)))) (let ((a!13 (= (+ (ite (> q1 p1) (+ q0_1 1) a!7) a!9) (- a!11 (* a!8 a!12))))) (and (= a!3 (- a!5 (* a!2 a!6))) a!13))))
; expected: sat (a model is a counterexample: the claim is false)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun c0 () Int)
(declare-fun q0_0 () Int)
(declare-fun q1_0 () Int)
(declare-fun c1 () Int)
(declare-fun q0_1 () Int)
(declare-fun q1_1 () Int)
(declare-fun p0 () Int)
(declare-fun q0 () Int)
(declare-fun p1 () Int)
(declare-fun q1 () Int)
(declare-fun r0_0 () Int)
(declare-fun r1_0 () Int)
(declare-fun r2_0 () Int)
(declare-fun q2_0 () Int)
(declare-fun r0_1 () Int)
(declare-fun r1_1 () Int)
(declare-fun r2_1 () Int)
(declare-fun q2_1 () Int)
(assert
 (>= scale 1))
(assert
 (>= c0 1))
(assert
 (let ((?x44 (+ (- (- (- q1_0) 1) (+ q0_0 1)) 1)))
 (let ((?x46 (ite (> ?x44 0) ?x44 0)))
 (<= c0 ?x46))))
(assert
 (>= c1 1))
(assert
 (let ((?x96 (+ (- (- (- q1_1) 1) (+ q0_1 1)) 1)))
 (let ((?x98 (ite (> ?x96 0) ?x96 0)))
 (<= c1 ?x98))))
(assert
 (let ((?x125 (* 2 (ite (< (- q0 p0) 0) (- (- q0 p0)) (- q0 p0)))))
 (let ((?x21 (* 2 scale)))
 (let ((?x99 (* 2 p1)))
 (let (($x70 (< q1 p1)))
 (let ((?x119 (ite $x70 (- ?x99 (* (+ (* 2 (- (- q1_1) 1)) 1) scale)) ?x21)))
 (let (($x69 (> q1 p1)))
 (let ((?x120 (ite $x69 (- (* (+ (* 2 (+ q0_1 1)) 1) scale) ?x99) ?x119)))
 (let ((?x133 (* 2 (ite (< (- q1 p1) 0) (- (- q1 p1)) (- q1 p1)))))
 (let ((?x47 (* 2 p0)))
 (let (($x15 (< q0 p0)))
 (let ((?x67 (ite $x15 (- ?x47 (* (+ (* 2 (- (- q1_0) 1)) 1) scale)) ?x21)))
 (let (($x14 (> q0 p0)))
 (let ((?x68 (ite $x14 (- (* (+ (* 2 (+ q0_0 1)) 1) scale) ?x47) ?x67)))
 (let ((?x128 (+ ?x68 (* ?x21 (- c0 1)))))
 (= (* ?x128 ?x133) (* (+ ?x120 (* ?x21 (- c1 1))) ?x125)))))))))))))))))
(assert
 (= scale 4))
(assert
 (= (mod p0 4) 1))
(assert
 (= (- (* 2 (ite (> q0 p0) p0 q0)) scale) (+ (* (* 2 scale) q0_0) r0_0)))
(assert
 (>= r0_0 0))
(assert
 (let ((?x21 (* 2 scale)))
 (< r0_0 ?x21)))
(assert
 (= (- (- (* 2 (ite (> q0 p0) q0 p0)) scale)) (+ (* (* 2 scale) q1_0) r1_0)))
(assert
 (>= r1_0 0))
(assert
 (let ((?x21 (* 2 scale)))
 (< r1_0 ?x21)))
(assert
 (= (+ (* 2 p0) scale) (+ (* (* 2 scale) q2_0) r2_0)))
(assert
 (>= r2_0 0))
(assert
 (let ((?x21 (* 2 scale)))
 (< r2_0 ?x21)))
(assert
 (= (- (* 2 (ite (> q1 p1) p1 q1)) scale) (+ (* (* 2 scale) q0_1) r0_1)))
(assert
 (>= r0_1 0))
(assert
 (let ((?x21 (* 2 scale)))
 (< r0_1 ?x21)))
(assert
 (= (- (- (* 2 (ite (> q1 p1) q1 p1)) scale)) (+ (* (* 2 scale) q1_1) r1_1)))
(assert
 (>= r1_1 0))
(assert
 (let ((?x21 (* 2 scale)))
 (< r1_1 ?x21)))
(assert
 (= (+ (* 2 p1) scale) (+ (* (* 2 scale) q2_1) r2_1)))
(assert
 (>= r2_1 0))
(assert
 (let ((?x21 (* 2 scale)))
 (< r2_1 ?x21)))
(assert
 (let ((?x169 (ite (not false) 1 0)))
(let ((?x96 (+ (- (- (- q1_1) 1) (+ q0_1 1)) 1)))
(let ((?x98 (ite (> ?x96 0) ?x96 0)))
(let (($x69 (> q1 p1)))
(let ((?x157 (ite $x69 1 (ite (< q1 p1) (- 1) 0))))
(let ((?x82 (+ q0_1 1)))
(let ((?x110 (ite $x69 ?x82 (ite (< q1 p1) (+ (- (- q1_1) 1) 1) q2_1))))
(let ((?x178 (- (+ ?x110 (* ?x157 ?x98)) (* ?x157 (+ (- ?x98 c1) ?x169)))))
(let ((?x172 (+ ?x110 (* ?x157 (+ (- c1 1) ?x169)))))
(let ((?x159 (ite false 1 0)))
(let ((?x44 (+ (- (- (- q1_0) 1) (+ q0_0 1)) 1)))
(let ((?x46 (ite (> ?x44 0) ?x44 0)))
(let (($x14 (> q0 p0)))
(let ((?x155 (ite $x14 1 (ite (< q0 p0) (- 1) 0))))
(let ((?x30 (+ q0_0 1)))
(let ((?x58 (ite $x14 ?x30 (ite (< q0 p0) (+ (- (- q1_0) 1) 1) q2_0))))
(let ((?x168 (- (+ ?x58 (* ?x155 ?x46)) (* ?x155 (+ (- ?x46 c0) ?x159)))))
(let ((?x162 (+ ?x58 (* ?x155 (+ (- c0 1) ?x159)))))
(let (($x181 (and (= ?x162 ?x168) (= ?x172 ?x178))))
(not $x181)))))))))))))))))))))
(check-sat)
