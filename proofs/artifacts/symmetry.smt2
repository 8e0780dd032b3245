; voxline lemma symmetry (1 central symmetry)
; claim: symmetric policy: Y(i) + Y(u-i) == v for every 0 <= i <= u with 2i != u
; formula: forall u >= 1, 0 <= v <= u, 0 <= i <= u, 2i != u: Y(i) + Y(u-i) = v
; bound: unbounded
; world coordinates: World voxel i is p + s*Y(i) per coordinate, s = sign(q - p); Y(i) + Y(n-i) == v gives V_k(i) + V_k(n-i) == p_k + q_k, i.e. V(n-i) = p + q - V(i) on every axis (v = 0 and v = n included), which is the central symmetry of the whole line.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (= (* (* 2 u) yup_i) (+ (* (* 2 i) v) u))) (a!2 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected)))) (a!3 (+ (* (* 2 (- u i)) v) u)) (a!4 (ite (> (* 2 (- u i)) u) false (not reflected)))) (let ((a!5 (ite (< (* 2 (- u i)) u) true a!4))) (let ((a!6 (and (= (* (* 2 u) yup_mirror) a!3) a!5))) (= (+ (ite (and a!1 a!2) (- yup_i 1) yup_i) (ite a!6 (- yup_mirror 1) yup_mirror)) v))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun yup_i () Int)
(declare-fun yup_mirror () Int)
(declare-fun reflected () Bool)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= i 0))
(assert
 (<= i u))
(assert
 (let ((?x12 (* 2 i)))
 (and (distinct ?x12 u) true)))
(assert
 (let ((?x14 (+ (* (* 2 i) v) u)))
 (let ((?x15 (* 2 u)))
 (let ((?x16 (* ?x15 yup_i)))
 (<= ?x16 ?x14)))))
(assert
 (let ((?x14 (+ (* (* 2 i) v) u)))
 (< ?x14 (+ (* (* 2 u) yup_i) (* 2 u)))))
(assert
 (let ((?x34 (+ (* (* 2 (- u i)) v) u)))
 (let ((?x15 (* 2 u)))
 (let ((?x35 (* ?x15 yup_mirror)))
 (<= ?x35 ?x34)))))
(assert
 (let ((?x34 (+ (* (* 2 (- u i)) v) u)))
 (< ?x34 (+ (* (* 2 u) yup_mirror) (* 2 u)))))
(assert
 (let (($x44 (ite (< (* 2 (- u i)) u) true (ite (> (* 2 (- u i)) u) false (not reflected)))))
(let ((?x34 (+ (* (* 2 (- u i)) v) u)))
(let ((?x15 (* 2 u)))
(let ((?x35 (* ?x15 yup_mirror)))
(let ((?x46 (ite (and (= ?x35 ?x34) $x44) (- yup_mirror 1) yup_mirror)))
(let (($x27 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected)))))
(let ((?x29 (ite (and (= (* ?x15 yup_i) (+ (* (* 2 i) v) u)) $x27) (- yup_i 1) yup_i)))
(let (($x55 (= (+ ?x29 ?x46) v)))
(not $x55))))))))))
(check-sat)
