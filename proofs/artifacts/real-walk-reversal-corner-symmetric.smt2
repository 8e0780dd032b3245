; voxline lemma real-walk-reversal-corner-symmetric (8r real endpoints)
; claim: symmetric corners, rational endpoints: at every corner of two axes the walk from q to p (at 1 - t, direction flipped) passes through the same middle voxel
; formula: forall L >= 1, p, q, crossings c0, c1 at the same t: middle(p, q, t) = middle(q, p, 1 - t)
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1; each axis of a walk voxel on its own, every axis at the same time.
; ties to: the spec's own voxline.spec.real_walk.axis_crossings and crossing_time, and voxline.spec.corners.moves_first, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (ite (< q0 p0) (+ (- (- q1_0) 1) 1) q2_0)) (a!2 (ite (> q0 p0) 1 (ite (< q0 p0) (- 1) 0))) (a!3 (* (+ (* 2 (+ q0_0 1)) 1) scale)) (a!4 (+ (* 2 (- (- q1_0) 1)) 1)) (a!7 (* 2 (ite (< (- q0 p0) 0) (- (- q0 p0)) (- q0 p0)))) (a!8 (or (< p0 q0) (and (= p0 q0) (<= p1 q1)))) (a!11 (+ (- (- (- q1_0) 1) (+ q0_0 1)) 1)) (a!16 (ite (< q1 p1) (+ (- (- q1_1) 1) 1) q2_1)) (a!17 (ite (> q1 p1) 1 (ite (< q1 p1) (- 1) 0))) (a!19 (+ (- (- (- q1_1) 1) (+ q0_1 1)) 1))) (let ((a!5 (ite (> q0 p0) (- a!3 (* 2 p0)) (ite (< q0 p0) (- (* 2 p0) (* a!4 scale)) (* 2 scale)))) (a!12 (+ (ite (> q0 p0) (+ q0_0 1) a!1) (* a!2 (ite (> a!11 0) a!11 0)))) (a!20 (+ (ite (> q1 p1) (+ q0_1 1) a!16) (* a!17 (ite (> a!19 0) a!19 0))))) (let ((a!6 (* 2 (+ a!5 (* (* 2 scale) (- c0 1))))) (a!13 (- a!7 (+ a!5 (* (* 2 scale) (- c0 1)))))) (let ((a!9 (ite (ite (< a!6 a!7) true (ite (> a!6 a!7) false a!8)) true false)) (a!14 (ite (< (* 2 a!13) a!7) true (ite (> (* 2 a!13) a!7) false (not a!8))))) (let ((a!10 (+ (ite (> q0 p0) (+ q0_0 1) a!1) (* a!2 (+ (- c0 1) (ite a!9 1 0))))) (a!15 (+ (- (ite (> a!11 0) a!11 0) c0) (ite (ite a!14 true false) 1 0))) (a!18 (* a!17 (+ (- c1 1) (ite (not a!9) 1 0)))) (a!21 (+ (- (ite (> a!19 0) a!19 0) c1) (ite (not (ite a!14 true false)) 1 0)))) (let ((a!22 (= (+ (ite (> q1 p1) (+ q0_1 1) a!16) a!18) (- a!20 (* a!17 a!21))))) (and (= a!10 (- a!12 (* a!2 a!15))) a!22)))))))
; expected: unsat (no counterexample: the claim holds)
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
 (let ((?x125 (* 2 (ite (< (- q0 p0) 0) (- (- q0 p0)) (- q0 p0)))))
(let ((?x21 (* 2 scale)))
(let ((?x47 (* 2 p0)))
(let (($x15 (< q0 p0)))
(let ((?x67 (ite $x15 (- ?x47 (* (+ (* 2 (- (- q1_0) 1)) 1) scale)) ?x21)))
(let (($x14 (> q0 p0)))
(let ((?x68 (ite $x14 (- (* (+ (* 2 (+ q0_0 1)) 1) scale) ?x47) ?x67)))
(let ((?x128 (+ ?x68 (* ?x21 (- c0 1)))))
(let ((?x157 (* 2 (- ?x125 ?x128))))
(let (($x160 (ite (> ?x157 ?x125) false (not (or (< p0 q0) (and (= p0 q0) (<= p1 q1)))))))
(let (($x162 (ite (ite (< ?x157 ?x125) true $x160) true false)))
(let ((?x96 (+ (- (- (- q1_1) 1) (+ q0_1 1)) 1)))
(let ((?x98 (ite (> ?x96 0) ?x96 0)))
(let (($x69 (> q1 p1)))
(let ((?x167 (ite $x69 1 (ite (< q1 p1) (- 1) 0))))
(let ((?x82 (+ q0_1 1)))
(let ((?x110 (ite $x69 ?x82 (ite (< q1 p1) (+ (- (- q1_1) 1) 1) q2_1))))
(let ((?x191 (- (+ ?x110 (* ?x167 ?x98)) (* ?x167 (+ (- ?x98 c1) (ite (not $x162) 1 0))))))
(let (($x148 (or (< p0 q0) (and (= p0 q0) (<= p1 q1)))))
(let (($x153 (ite (< (* 2 ?x128) ?x125) true (ite (> (* 2 ?x128) ?x125) false $x148))))
(let (($x154 (ite $x153 true false)))
(let ((?x134 (- c1 1)))
(let ((?x184 (+ ?x110 (* ?x167 (+ ?x134 (ite (not $x154) 1 0))))))
(let ((?x44 (+ (- (- (- q1_0) 1) (+ q0_0 1)) 1)))
(let ((?x46 (ite (> ?x44 0) ?x44 0)))
(let ((?x165 (ite $x14 1 (ite $x15 (- 1) 0))))
(let ((?x30 (+ q0_0 1)))
(let ((?x58 (ite $x14 ?x30 (ite $x15 (+ (- (- q1_0) 1) 1) q2_0))))
(let ((?x180 (- (+ ?x58 (* ?x165 ?x46)) (* ?x165 (+ (- ?x46 c0) (ite $x162 1 0))))))
(let ((?x173 (+ ?x58 (* ?x165 (+ (- c0 1) (ite $x154 1 0))))))
(let (($x194 (and (= ?x173 ?x180) (= ?x184 ?x191))))
(not $x194)))))))))))))))))))))))))))))))))
(check-sat)
