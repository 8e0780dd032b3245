; voxline lemma fast-loop-control (5d fast loop)
; claim: change_points' control flow (fill's next_action) runs a double pass only under doubles_left, a single pass only under singles_left, the middle only at the loops' exit with has_middle, stops (DONE) only after the middle or at the exit without one, keeps 0 <= y <= half (y = half after the middle) and lowers a variant >= 0 at every turn; both starts are loop stages
; formula: stage in {DOUBLE, SINGLE} with 0 <= y <= half, or MIDDLE with y = half; a = next_action(stage, y) => a = DOUBLE -> y + 1 < half; a = SINGLE -> y < half; a = MIDDLE -> stage != MIDDLE, y >= half, v odd; a = DONE -> stage = MIDDLE or (y >= half, v even); a != DONE -> y' in range, 0 <= m(a, y') < m(stage, y), m = 2(half - y) + 1 (0 after the middle)
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans next_action (the control flow of fill, which change_points runs), first_stage, the guards doubles_left, singles_left, has_middle and the y of each ACTIONS body, evaluated on z3 terms; the spec's change points enter through the lemmas whose hypotheses it supplies (fast-loop-double, -single, -exit)
; goal (the last assertion is its negation): (let ((a!1 (ite (< y (div v 2)) 1 (ite (= (mod v 2) 1) 2 3))) (a!3 (and (or (= stage 0) (= stage 1)) (not (< y (div v 2))) (= (mod v 2) 1))) (a!4 (and (not (< y (div v 2))) (not (= (mod v 2) 1)))) (a!8 (+ (* 2 (- (div v 2) y)) 1))) (let ((a!2 (ite (= stage 0) (ite (< (+ y 1) (div v 2)) 0 a!1) (ite (= stage 1) a!1 3)))) (let ((a!5 (ite (= a!2 0) (+ y 2) (ite (= a!2 1) (+ y 1) y)))) (let ((a!6 (ite (= a!2 2) (= a!5 (div v 2)) (and (>= a!5 0) (<= a!5 (div v 2))))) (a!7 (+ (* 2 (- (div v 2) a!5)) 1))) (let ((a!9 (and a!6 (< (ite (= a!2 2) 0 a!7) (ite (= stage 2) 0 a!8)) (>= (ite (= a!2 2) 0 a!7) 0)))) (and (or true false) (or false true) (or (= a!2 0) (= a!2 1) (= a!2 2) (= a!2 3)) (=> (= a!2 0) (< (+ y 1) (div v 2))) (=> (= a!2 1) (< y (div v 2))) (=> (= a!2 2) a!3) (=> (= a!2 3) (or (= stage 2) a!4)) (=> (distinct a!2 3) a!9)))))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun r () Int)
(declare-fun a () Int)
(declare-fun r2 () Int)
(declare-fun a2 () Int)
(declare-fun r4 () Int)
(declare-fun a4 () Int)
(declare-fun y () Int)
(declare-fun stage () Int)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= v 1))
(assert
 (<= v (- u 1)))
(assert
 (= u (+ (* v a) r)))
(assert
 (>= r 0))
(assert
 (< r v))
(assert
 (let ((?x22 (* 2 u)))
 (= ?x22 (+ (* v a2) r2))))
(assert
 (>= r2 0))
(assert
 (< r2 v))
(assert
 (let ((?x31 (* 4 u)))
 (= ?x31 (+ (* (* 2 v) a4) r4))))
(assert
 (>= r4 0))
(assert
 (let ((?x13 (* 2 v)))
 (< r4 ?x13)))
(assert
 (let (($x54 (= stage 1)))
 (let (($x50 (= stage 0)))
 (let (($x57 (or $x50 $x54)))
 (ite $x57 (and (>= y 0) (<= y (div v 2))) (and (= stage 2) (= y (div v 2))))))))
(assert
 (let ((?x51 (+ y 1)))
(let (($x45 (= (mod v 2) 1)))
(let ((?x47 (ite $x45 2 3)))
(let ((?x39 (div v 2)))
(let (($x48 (< y ?x39)))
(let ((?x49 (ite $x48 1 ?x47)))
(let (($x54 (= stage 1)))
(let (($x50 (= stage 0)))
(let ((?x56 (ite $x50 (ite (< ?x51 ?x39) 0 ?x49) (ite $x54 ?x49 3))))
(let (($x73 (= ?x56 1)))
(let (($x65 (= ?x56 0)))
(let ((?x87 (ite $x65 (+ y 2) (ite $x73 ?x51 y))))
(let (($x75 (= ?x56 2)))
(let ((?x82 (ite $x75 0 (+ (* 2 (- ?x39 ?x87)) 1))))
(let (($x98 (< ?x82 (ite (= stage 2) 0 (+ (* 2 (- ?x39 y)) 1)))))
(let (($x103 (and (ite $x75 (= ?x87 ?x39) (and (>= ?x87 0) (<= ?x87 ?x39))) $x98 (>= ?x82 0))))
(let (($x76 (= ?x56 3)))
(let (($x100 (and (or true false) (or false true) (or $x65 $x73 $x75 $x76) (=> $x65 (< ?x51 ?x39)) (=> $x73 $x48) (=> $x75 (and (or $x50 $x54) (not $x48) $x45)) (=> $x76 (or (= stage 2) (and (not $x48) (not $x45)))) (=> (and (distinct ?x56 3) true) $x103))))
(not $x100))))))))))))))))))))
(check-sat)
