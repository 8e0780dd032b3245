; voxline lemma real-is-spec-even (8r real endpoints)
; claim: even policy, integer endpoints: the real line's voxel on the plane p_a + sign(d_a)*i (0 < i < n) is spec.line's V_k(i)
; formula: forall a, b, pa, n >= 2, 0 < i < n, |b - a| <= n, s = +-1: plane_coordinate(a, b-a, pa, s*n, pa + s*i, 1) = coordinate(a, b, i, n)
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (= (+ (* a n) (* i (- b a))) (+ (* n lower) rem))) (a!2 (* 1 (* s n) (ite (< (* s n) 0) (- 1) 1))) (a!3 (ite (= (mod lower 2) 0) lower (+ lower 1)))) (let ((a!4 (ite (< (* 2 rem) a!2) lower (ite (> (* 2 rem) a!2) (+ lower 1) a!3))) (a!5 (ite (< (* 2 rem) n) lower (ite (> (* 2 rem) n) (+ lower 1) a!3)))) (and a!1 (>= rem 0) (< rem n) (= a!4 a!5))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun n () Int)
(declare-fun i () Int)
(declare-fun a () Int)
(declare-fun b () Int)
(declare-fun s () Int)
(declare-fun rem () Int)
(declare-fun lower () Int)
(declare-fun pa () Int)
(assert
 (>= n 2))
(assert
 (> i 0))
(assert
 (< i n))
(assert
 (<= (ite (< (- b a) 0) (- (- b a)) (- b a)) n))
(assert
 (or (= s 1) (= s (- 1))))
(assert
 (let ((?x39 (* 1 (* (* s n) (ite (< (* s n) 0) (- 1) 1)))))
 (let ((?x30 (ite (< (* s n) 0) (- 1) 1)))
 (let ((?x37 (+ (* a (* s n)) (* (- (* (+ pa (* s i)) 1) pa) (- b a)))))
 (= (* ?x37 ?x30) (+ (* ?x39 lower) rem))))))
(assert
 (>= rem 0))
(assert
 (let ((?x39 (* 1 (* (* s n) (ite (< (* s n) 0) (- 1) 1)))))
 (< rem ?x39)))
(assert
 (let ((?x54 (+ lower 1)))
(let (($x51 (= (mod lower 2) 0)))
(let ((?x55 (ite $x51 lower ?x54)))
(let ((?x65 (ite (< (* 2 rem) n) lower (ite (> (* 2 rem) n) ?x54 ?x55))))
(let ((?x39 (* 1 (* (* s n) (ite (< (* s n) 0) (- 1) 1)))))
(let ((?x53 (* 2 rem)))
(let ((?x59 (ite (< ?x53 ?x39) lower (ite (> ?x53 ?x39) ?x54 ?x55))))
(let (($x45 (>= rem 0)))
(let (($x67 (and (= (+ (* a n) (* i (- b a))) (+ (* n lower) rem)) $x45 (< rem n) (= ?x59 ?x65))))
(not $x67)))))))))))
(check-sat)
