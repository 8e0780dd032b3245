; voxline lemma real-walk-reversal-axis (8r real endpoints)
; the cvc5 formulation (relogic) of real-walk-reversal-axis.smt2: the same query, declared in the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its budget on it
; why it is the same claim: the original assertions unchanged; only the declared logic differs (ALL instead of QF_NIA), which changes cvc5's configuration, not the claim
; claim: walk, rational endpoints, one axis: from q to p the same count of crossings, the start is the forward walk's end, and the j-th crossing is at 1 - t of the forward (count + 1 - j)-th
; formula: forall L >= 1, pk, qk: count(q, p) = count(p, q), start(q, p) = start(p, q) + s*count, t_j(q, p) = 1 - t_(count+1-j)(p, q)
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1; each axis of a walk voxel on its own, every axis at the same time.
; ties to: the spec's own voxline.spec.real_walk.axis_crossings and crossing_time, and voxline.spec.corners.moves_first, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (- (* 2 (ite (> pk qk) qk pk)) scale)) (a!3 (- (* 2 (ite (> pk qk) pk qk)) scale)) (a!5 (+ (- (- (- q1) 1) (+ q0 1)) 1)) (a!6 (ite (< pk qk) (+ (- (- q1) 1) 1) q2_back)) (a!7 (ite (< qk pk) (+ (- (- q1) 1) 1) q2)) (a!11 (* 2 (ite (< (- qk pk) 0) (- (- qk pk)) (- qk pk)))) (a!12 (* (+ (* 2 (+ q0 1)) 1) scale)) (a!13 (+ (* 2 (- (- q1) 1)) 1))) (let ((a!2 (= a!1 (+ (* (* 2 scale) q0) r0))) (a!4 (= (- a!3) (+ (* (* 2 scale) q1) r1))) (a!8 (* (ite (> qk pk) 1 (ite (< qk pk) (- 1) 0)) (ite (> a!5 0) a!5 0))) (a!10 (and (>= j 1) (<= j (ite (> a!5 0) a!5 0)))) (a!14 (ite (> pk qk) (- a!12 (* 2 qk)) (ite (< pk qk) (- (* 2 qk) (* a!13 scale)) (* 2 scale)))) (a!15 (ite (> qk pk) (- a!12 (* 2 pk)) (ite (< qk pk) (- (* 2 pk) (* a!13 scale)) (* 2 scale)))) (a!16 (* (* 2 scale) (- (ite (> a!5 0) a!5 0) j)))) (let ((a!9 (= (ite (> pk qk) (+ q0 1) a!6) (+ (ite (> qk pk) (+ q0 1) a!7) a!8))) (a!17 (= (+ a!14 (* (* 2 scale) (- j 1))) (- a!11 (+ a!15 a!16))))) (and a!2 (>= r0 0) (< r0 (* 2 scale)) a!4 (>= r1 0) (< r1 (* 2 scale)) (= (ite (> a!5 0) a!5 0) (ite (> a!5 0) a!5 0)) a!9 (=> a!10 (and (= a!11 a!11) a!17))))))
; expected: unsat (no counterexample: the claim holds)
(set-logic ALL)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun r0 () Int)
(declare-fun q0 () Int)
(declare-fun qk () Int)
(declare-fun pk () Int)
(declare-fun r1 () Int)
(declare-fun q1 () Int)
(declare-fun r2 () Int)
(declare-fun q2 () Int)
(declare-fun r2_back () Int)
(declare-fun q2_back () Int)
(declare-fun j () Int)
(assert
 (>= scale 1))
(assert
 (let ((?x22 (+ (* (* 2 scale) q0) r0)))
 (= (- (* 2 (ite (> qk pk) pk qk)) scale) ?x22)))
(assert
 (>= r0 0))
(assert
 (let ((?x18 (* 2 scale)))
 (< r0 ?x18)))
(assert
 (let ((?x34 (+ (* (* 2 scale) q1) r1)))
 (= (- (- (* 2 (ite (> qk pk) qk pk)) scale)) ?x34)))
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
 (= (+ (* 2 qk) scale) (+ (* (* 2 scale) q2_back) r2_back)))
(assert
 (>= r2_back 0))
(assert
 (let ((?x18 (* 2 scale)))
 (< r2_back ?x18)))
(assert
 (let ((?x41 (+ (- (- (- q1) 1) (+ q0 1)) 1)))
(let ((?x43 (ite (> ?x41 0) ?x41 0)))
(let ((?x18 (* 2 scale)))
(let ((?x62 (* (+ (* 2 (- (- q1) 1)) 1) scale)))
(let ((?x44 (* 2 pk)))
(let (($x12 (< qk pk)))
(let (($x11 (> qk pk)))
(let ((?x65 (ite $x11 (- (* (+ (* 2 (+ q0 1)) 1) scale) ?x44) (ite $x12 (- ?x44 ?x62) ?x18))))
(let ((?x96 (* 2 (ite (< (- qk pk) 0) (- (- qk pk)) (- qk pk)))))
(let (($x66 (> pk qk)))
(let ((?x91 (ite $x66 (- (* (+ (* 2 (+ q0 1)) 1) scale) (* 2 qk)) (ite (< pk qk) (- (* 2 qk) ?x62) ?x18))))
(let (($x108 (= (+ ?x91 (* ?x18 (- j 1))) (- ?x96 (+ ?x65 (* ?x18 (- ?x43 j)))))))
(let ((?x27 (+ q0 1)))
(let ((?x55 (ite $x11 ?x27 (ite $x12 (+ (- (- q1) 1) 1) q2))))
(let ((?x87 (ite $x66 ?x27 (ite (< pk qk) (+ (- (- q1) 1) 1) q2_back))))
(let (($x37 (< r1 ?x18)))
(let (($x36 (>= r1 0)))
(let ((?x34 (+ (* ?x18 q1) r1)))
(let (($x26 (< r0 ?x18)))
(let (($x25 (>= r0 0)))
(let ((?x22 (+ (* ?x18 q0) r0)))
(let (($x118 (and (= (- (* 2 (ite $x66 qk pk)) scale) ?x22) $x25 $x26 (= (- (- (* 2 (ite $x66 pk qk)) scale)) ?x34) $x36 $x37 (= ?x43 ?x43) (= ?x87 (+ ?x55 (* (ite $x11 1 (ite $x12 (- 1) 0)) ?x43))) (=> (and (>= j 1) (<= j ?x43)) (and (= ?x96 ?x96) $x108)))))
(not $x118))))))))))))))))))))))))
(check-sat)
