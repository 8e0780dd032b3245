; voxline lemma fast-count-symmetric (5d fast loop)
; claim: symmetric policy: the spec's change point c_y of increment y (0 <= y < v) is at most j exactly when y < Y(j): so #{y : c_y <= j} = Y(j), the value pure.axis_row repeats over the runs of the change points
; formula: Y(c_y - 1) = y, Y(c_y) = y + 1, 0 <= j <= u  =>  (c_y <= j <=> y < Y(j))
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (= (* 2 u yup_j) (+ (* (* 2 j) v) u))) (a!2 (ite (< (* 2 j) u) true (ite (> (* 2 j) u) false (not reflected))))) (= (<= c j) (< y (ite (and a!1 a!2) (- yup_j 1) yup_j))))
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
 (let ((?x36 (+ (* (* 2 (- c 1)) v) u)))
 (let ((?x17 (* 2 u)))
 (let ((?x37 (* ?x17 yup_c_before)))
 (<= ?x37 ?x36)))))
(assert
 (let ((?x36 (+ (* (* 2 (- c 1)) v) u)))
 (< ?x36 (+ (* (* 2 u) yup_c_before) (* 2 u)))))
(assert
 (let ((?x50 (* 2 c)))
 (let ((?x51 (* ?x50 v)))
 (let ((?x52 (+ ?x51 u)))
 (let ((?x17 (* 2 u)))
 (let ((?x53 (* ?x17 yup_c_at)))
 (<= ?x53 ?x52)))))))
(assert
 (let ((?x50 (* 2 c)))
 (let ((?x51 (* ?x50 v)))
 (let ((?x52 (+ ?x51 u)))
 (< ?x52 (+ (* (* 2 u) yup_c_at) (* 2 u)))))))
(assert
 (let (($x62 (ite (< (* 2 c) u) true (ite (> (* 2 c) u) false (not reflected)))))
 (let (($x58 (and (= (* (* 2 u) yup_c_at) (+ (* (* 2 c) v) u)) $x62)))
 (let (($x46 (ite (< (* 2 (- c 1)) u) true (ite (> (* 2 (- c 1)) u) false (not reflected)))))
 (let ((?x36 (+ (* (* 2 (- c 1)) v) u)))
 (let ((?x17 (* 2 u)))
 (let ((?x37 (* ?x17 yup_c_before)))
 (let (($x67 (= (ite (and (= ?x37 ?x36) $x46) (- yup_c_before 1) yup_c_before) y)))
 (let (($x65 (>= c 1)))
 (and $x65 (<= c u) $x67 (= (ite $x58 (- yup_c_at 1) yup_c_at) (+ y 1))))))))))))
(assert
 (let (($x29 (ite (< (* 2 j) u) true (ite (> (* 2 j) u) false (not reflected)))))
(let (($x24 (and (= (* (* 2 u) yup_j) (+ (* (* 2 j) v) u)) $x29)))
(let ((?x31 (ite $x24 (- yup_j 1) yup_j)))
(let (($x83 (= (<= c j) (< y ?x31))))
(not $x83))))))
(check-sat)
