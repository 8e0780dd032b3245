; voxline lemma real-reversal-even (8r real endpoints)
; claim: even policy: the segment from q to p has the same plane voxels, and its start voxel is the forward end voxel
; formula: forall L >= 1, pk, dk, pa, da != 0, m: plane_even(q, -d, m) = plane_even(p, d, m), start_even(q, -d) = end_even(p, d)
; bound: unbounded
; world coordinates: Scaled coordinates: every rational endpoint is an integer tuple over one scale L >= 1, so all integers here are all rational endpoints; each coordinate of a plane voxel is plane_coordinate on its own, with the same m.
; ties to: the spec's own voxline.spec.real.plane_coordinate / end_coordinate (with tie_goes_down, spec.line.nearest) and spec.real_walk.axis_crossings, evaluated on z3 terms
; goal (the last assertion is its negation): (let ((a!1 (+ (* (+ pk dk) (- da)) (* (- (* m scale) (+ pa da)) (- dk)))) (a!3 (* scale (- da) (ite (< (- da) 0) (- 1) 1))) (a!4 (= (+ (* 2 (+ pk dk)) scale) (+ (* (* 2 scale) up) r))) (a!5 (< (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!6 (> (* 2 rem) (* scale da (ite (< da 0) (- 1) 1)))) (a!7 (ite (= (mod lower 2) 0) lower (+ lower 1))) (a!10 (ite (= dk 0) (= (mod (- up 1) 2) 0) (> dk 0))) (a!11 (ite (= (- dk) 0) (= (mod (- up 1) 2) 0) (< (- dk) 0)))) (let ((a!2 (* a!1 (ite (< (- da) 0) (- 1) 1))) (a!8 (ite (< (* 2 rem) a!3) lower (ite (> (* 2 rem) a!3) (+ lower 1) a!7))) (a!12 (= (ite (= r 0) (ite a!10 (- up 1) up) up) (ite (= r 0) (ite a!11 (- up 1) up) up)))) (let ((a!9 (= (ite a!5 lower (ite a!6 (+ lower 1) a!7)) a!8))) (and (= a!2 (+ (* a!3 lower) rem)) (>= rem 0) (< rem a!3) a!4 (>= r 0) (< r (* 2 scale)) a!9 a!12))))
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
 (let ((?x67 (* 2 scale)))
 (< r ?x67)))
(assert
 (let ((?x79 (- up 1)))
(let (($x80 (= (mod ?x79 2) 0)))
(let (($x84 (= r 0)))
(let ((?x91 (ite $x84 (ite (ite (= (- dk) 0) $x80 (< (- dk) 0)) ?x79 up) up)))
(let ((?x86 (ite $x84 (ite (ite (= dk 0) $x80 (> dk 0)) ?x79 up) up)))
(let ((?x48 (+ lower 1)))
(let (($x45 (= (mod lower 2) 0)))
(let ((?x49 (ite $x45 lower ?x48)))
(let ((?x60 (* scale (* (- da) (ite (< (- da) 0) (- 1) 1)))))
(let ((?x47 (* 2 rem)))
(let ((?x73 (ite (< ?x47 ?x60) lower (ite (> ?x47 ?x60) ?x48 ?x49))))
(let ((?x52 (ite (> ?x47 (* scale (* da (ite (< da 0) (- 1) 1)))) ?x48 ?x49)))
(let ((?x53 (ite (< ?x47 (* scale (* da (ite (< da 0) (- 1) 1)))) lower ?x52)))
(let ((?x67 (* 2 scale)))
(let (($x77 (< r ?x67)))
(let (($x76 (>= r 0)))
(let (($x75 (= (+ (* 2 (+ pk dk)) scale) (+ (* ?x67 up) r))))
(let (($x38 (>= rem 0)))
(let ((?x43 (ite (< (- da) 0) (- 1) 1)))
(let ((?x58 (+ (* (+ pk dk) (- da)) (* (- (* m scale) (+ pa da)) (- dk)))))
(let (($x94 (and (= (* ?x58 ?x43) (+ (* ?x60 lower) rem)) $x38 (< rem ?x60) $x75 $x76 $x77 (= ?x53 ?x73) (= ?x86 ?x91))))
(not $x94)))))))))))))))))))))))
(check-sat)
