; voxline lemma real-is-spec-symmetric (8r real endpoints)
; claim: symmetric policy, integer endpoints: the real line's voxel on the plane p_a + sign(d_a)*i (0 < i < n) is spec.line's V_k(i)
; formula: forall a, b, pa, n >= 2, 0 < i < n, |b - a| <= n, s = +-1: plane_coordinate(a, b-a, pa, s*n, pa + s*i, 1) = coordinate(a, b, i, n)
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (= (+ (* a n) (* i (- b a))) (+ (* n lower) rem))) (a!2 (* (* s n) (ite (< (* s n) 0) (- 1) 1))) (a!3 (- (* (+ pa (* s i)) 1) pa)) (a!9 (<= (ite (< (* 2 i) n) a b) lower))) (let ((a!4 (* 2 a!3 (ite (< (* s n) 0) (- 1) 1))) (a!5 (= (ite (< (- b a) 0) (- 0 (- b a)) (- (- b a) 0)) a!2)) (a!10 (ite (ite (= (* 2 i) n) true a!9) lower (+ lower 1)))) (let ((a!6 (ite (> a!4 a!2) (ite a!5 (> (- b a) 0) (< (- b a) 0)) (distinct (- b a) 0))) (a!11 (ite (< (* 2 rem) n) lower (ite (> (* 2 rem) n) (+ lower 1) a!10)))) (let ((a!7 (ite (< a!4 a!2) (ite a!5 (< (- b a) 0) (> (- b a) 0)) a!6))) (let ((a!8 (ite (< (* 2 rem) (* 1 a!2)) lower (ite (> (* 2 rem) (* 1 a!2)) (+ lower 1) (ite a!7 lower (+ lower 1)))))) (and a!1 (>= rem 0) (< rem n) (= a!8 a!11)))))))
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
 (let ((?x30 (ite (< (* s n) 0) (- 1) 1)))
 (let ((?x26 (* s n)))
 (let ((?x34 (* ?x26 ?x30)))
 (let ((?x39 (* 1 ?x34)))
 (let ((?x37 (+ (* a ?x26) (* (- (* (+ pa (* s i)) 1) pa) (- b a)))))
 (= (* ?x37 ?x30) (+ (* ?x39 lower) rem))))))))
(assert
 (>= rem 0))
(assert
 (let ((?x30 (ite (< (* s n) 0) (- 1) 1)))
 (let ((?x26 (* s n)))
 (let ((?x34 (* ?x26 ?x30)))
 (let ((?x39 (* 1 ?x34)))
 (< rem ?x39))))))
(assert
 (let ((?x61 (+ lower 1)))
(let (($x79 (ite (= (* 2 i) n) true (<= (ite (< (* 2 i) n) a b) lower))))
(let ((?x84 (ite (< (* 2 rem) n) lower (ite (> (* 2 rem) n) ?x61 (ite $x79 lower ?x61)))))
(let ((?x16 (- b a)))
(let (($x17 (< ?x16 0)))
(let (($x51 (> ?x16 0)))
(let ((?x30 (ite (< (* s n) 0) (- 1) 1)))
(let ((?x26 (* s n)))
(let ((?x34 (* ?x26 ?x30)))
(let (($x50 (= (ite $x17 (- 0 ?x16) (- ?x16 0)) ?x34)))
(let ((?x54 (* 2 (* (- (* (+ pa (* s i)) 1) pa) ?x30))))
(let (($x59 (ite (< ?x54 ?x34) (ite $x50 $x17 $x51) (ite (> ?x54 ?x34) (ite $x50 $x51 $x17) (and (distinct ?x16 0) true)))))
(let ((?x66 (ite (< (* 2 rem) (* 1 ?x34)) lower (ite (> (* 2 rem) (* 1 ?x34)) ?x61 (ite $x59 lower ?x61)))))
(let (($x45 (>= rem 0)))
(let (($x86 (and (= (+ (* a n) (* i ?x16)) (+ (* n lower) rem)) $x45 (< rem n) (= ?x66 ?x84))))
(not $x86)))))))))))))))))
(check-sat)
