; voxline lemma real-reversal-ceil (8r real endpoints)
; claim: ceil policy: the segment from q to p has the same plane voxels, and its start voxel is the forward end voxel
; formula: forall L >= 1, pk, dk, pa, da != 0, m: plane_ceil(q, -d, m) = plane_ceil(p, d, m), start_ceil(q, -d) = end_ceil(p, d)
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (+ (* (+ pk dk) (- da)) (* (- (* m scale) (+ pa da)) (- dk)))) (a!3 (* scale (- da) (ite (< (- da) 0) (- 1) 1))) (a!4 (= (+ (* 2 (+ pk dk)) scale) (+ (* (* 2 scale) up) r))) (a!5 (< (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!6 (> (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!9 (ite (= r 0) (ite (ite (= dk 0) false (> dk 0)) (- up 1) up) up)) (a!10 (ite (ite (= (- dk) 0) false (< (- dk) 0)) (- up 1) up))) (let ((a!2 (* a!1 (ite (< (- da) 0) (- 1) 1))) (a!7 (ite (< (* 2 rem) a!3) lower (ite (> (* 2 rem) a!3) (+ lower 1) (+ lower 1))))) (let ((a!8 (= (ite a!5 lower (ite a!6 (+ lower 1) (+ lower 1))) a!7))) (and (= a!2 (+ (* a!3 lower) rem)) (>= rem 0) (< rem a!3) a!4 (>= r 0) (< r (* 2 scale)) a!8 (= a!9 (ite (= r 0) a!10 up))))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun scale () Int)
(declare-fun da () Int)
(declare-fun dk () Int)
(declare-fun rem () Int)
(declare-fun lower () Int)
(declare-fun pa () Int)
(declare-fun m () Int)
(declare-fun pk () Int)
(declare-fun r () Int)
(declare-fun up () Int)
(assert
 (>= scale 1))
(assert
 (and (distinct da 0) true))
(assert
 (<= (ite (< dk 0) (- dk) dk) (ite (< da 0) (- da) da)))
(assert
 (let ((?x36 (+ (* (* scale (* da (ite (< da 0) (- 1) 1))) lower) rem)))
 (let (($x18 (< da 0)))
 (let ((?x23 (ite $x18 (- 1) 1)))
 (= (* (+ (* pk da) (* (- (* m scale) pa) dk)) ?x23) ?x36)))))
(assert
 (>= rem 0))
(assert
 (let ((?x32 (* scale (* da (ite (< da 0) (- 1) 1)))))
 (< rem ?x32)))
(assert
 (= (+ (* 2 (+ pk dk)) scale) (+ (* (* 2 scale) up) r)))
(assert
 (>= r 0))
(assert
 (let ((?x64 (* 2 scale)))
 (< r ?x64)))
(assert
 (let ((?x79 (- up 1)))
(let (($x78 (= r 0)))
(let ((?x86 (ite $x78 (ite (ite (= (- dk) 0) false (< (- dk) 0)) ?x79 up) up)))
(let ((?x81 (ite $x78 (ite (ite (= dk 0) false (> dk 0)) ?x79 up) up)))
(let ((?x46 (+ lower 1)))
(let ((?x57 (* scale (* (- da) (ite (< (- da) 0) (- 1) 1)))))
(let ((?x45 (* 2 rem)))
(let ((?x70 (ite (< ?x45 ?x57) lower (ite (> ?x45 ?x57) ?x46 ?x46))))
(let ((?x49 (ite (> ?x45 (* scale (* da (ite (< da 0) (- 1) 1)))) ?x46 ?x46)))
(let ((?x50 (ite (< ?x45 (* scale (* da (ite (< da 0) (- 1) 1)))) lower ?x49)))
(let ((?x64 (* 2 scale)))
(let (($x74 (< r ?x64)))
(let (($x73 (>= r 0)))
(let (($x72 (= (+ (* 2 (+ pk dk)) scale) (+ (* ?x64 up) r))))
(let (($x38 (>= rem 0)))
(let ((?x43 (ite (< (- da) 0) (- 1) 1)))
(let ((?x55 (+ (* (+ pk dk) (- da)) (* (- (* m scale) (+ pa da)) (- dk)))))
(let (($x89 (and (= (* ?x55 ?x43) (+ (* ?x57 lower) rem)) $x38 (< rem ?x57) $x72 $x73 $x74 (= ?x50 ?x70) (= ?x81 ?x86))))
(not $x89))))))))))))))))))))
(check-sat)
