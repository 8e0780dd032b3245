; voxline lemma fast-count-ceil (5d fast loop)
; claim: ceil policy: the spec's change point c_y of increment y (0 <= y < v) is at most j exactly when y < Y(j): so #{y : c_y <= j} = Y(j), the value pure.axis_row repeats over the runs of the change points
; formula: Y(c_y - 1) = y, Y(c_y) = y + 1, 0 <= j <= u  =>  (c_y <= j <=> y < Y(j))
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (and (= (* 2 u yup_j) (+ (* 2 j v) u)) reflected))) (= (<= c j) (< y (ite a!1 (- yup_j 1) yup_j))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun j () Int)
(declare-fun y () Int)
(declare-fun yup_j () Int)
(declare-fun c () Int)
(declare-fun yup_c_before () Int)
(declare-fun yup_c_at () Int)
(declare-fun reflected () Bool)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= v 1))
(assert
 (>= j 0))
(assert
 (<= j u))
(assert
 (>= y 0))
(assert
 (<= y (- v 1)))
(assert
 (let ((?x16 (+ (* (* 2 j) v) u)))
 (let ((?x17 (* 2 u)))
 (let ((?x18 (* ?x17 yup_j)))
 (<= ?x18 ?x16)))))
(assert
 (let ((?x16 (+ (* (* 2 j) v) u)))
 (< ?x16 (+ (* (* 2 u) yup_j) (* 2 u)))))
(assert
 (let ((?x31 (+ (* (* 2 (- c 1)) v) u)))
 (let ((?x17 (* 2 u)))
 (let ((?x32 (* ?x17 yup_c_before)))
 (<= ?x32 ?x31)))))
(assert
 (let ((?x31 (+ (* (* 2 (- c 1)) v) u)))
 (< ?x31 (+ (* (* 2 u) yup_c_before) (* 2 u)))))
(assert
 (let ((?x41 (* 2 c)))
 (let ((?x42 (* ?x41 v)))
 (let ((?x43 (+ ?x42 u)))
 (let ((?x17 (* 2 u)))
 (let ((?x44 (* ?x17 yup_c_at)))
 (<= ?x44 ?x43)))))))
(assert
 (let ((?x41 (* 2 c)))
 (let ((?x42 (* ?x41 v)))
 (let ((?x43 (+ ?x42 u)))
 (< ?x43 (+ (* (* 2 u) yup_c_at) (* 2 u)))))))
(assert
 (let (($x49 (and (= (* (* 2 u) yup_c_at) (+ (* (* 2 c) v) u)) reflected)))
 (let ((?x31 (+ (* (* 2 (- c 1)) v) u)))
 (let ((?x17 (* 2 u)))
 (let ((?x32 (* ?x17 yup_c_before)))
 (let ((?x39 (ite (and (= ?x32 ?x31) reflected) (- yup_c_before 1) yup_c_before)))
 (let (($x52 (>= c 1)))
 (and $x52 (<= c u) (= ?x39 y) (= (ite $x49 (- yup_c_at 1) yup_c_at) (+ y 1))))))))))
(assert
 (let (($x24 (and (= (* (* 2 u) yup_j) (+ (* (* 2 j) v) u)) reflected)))
(let ((?x26 (ite $x24 (- yup_j 1) yup_j)))
(let (($x70 (= (<= c j) (< y ?x26))))
(not $x70)))))
(check-sat)
