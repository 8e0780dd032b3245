; voxline lemma fast-count-even (5d fast loop)
; claim: even policy: the spec's change point c_y of increment y (0 <= y < v) is at most j exactly when y < Y(j): so #{y : c_y <= j} = Y(j), the value pure.axis_row repeats over the runs of the change points
; formula: Y(c_y - 1) = y, Y(c_y) = y + 1, 0 <= j <= u  =>  (c_y <= j <=> y < Y(j))
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (xor p_odd (= (mod (- yup_j 1) 2) 1)))) (let ((a!2 (and (= (* 2 u yup_j) (+ (* 2 j v) u)) (not a!1)))) (= (<= c j) (< y (ite a!2 (- yup_j 1) yup_j)))))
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
(declare-fun p_odd () Bool)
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
 (let ((?x35 (+ (* (* 2 (- c 1)) v) u)))
 (let ((?x17 (* 2 u)))
 (let ((?x36 (* ?x17 yup_c_before)))
 (<= ?x36 ?x35)))))
(assert
 (let ((?x35 (+ (* (* 2 (- c 1)) v) u)))
 (< ?x35 (+ (* (* 2 u) yup_c_before) (* 2 u)))))
(assert
 (let ((?x49 (* 2 c)))
 (let ((?x50 (* ?x49 v)))
 (let ((?x51 (+ ?x50 u)))
 (let ((?x17 (* 2 u)))
 (let ((?x52 (* ?x17 yup_c_at)))
 (<= ?x52 ?x51)))))))
(assert
 (let ((?x49 (* 2 c)))
 (let ((?x50 (* ?x49 v)))
 (let ((?x51 (+ ?x50 u)))
 (< ?x51 (+ (* (* 2 u) yup_c_at) (* 2 u)))))))
(assert
 (let ((?x57 (- yup_c_at 1)))
 (let (($x58 (and (= (* (* 2 u) yup_c_at) (+ (* (* 2 c) v) u)) (not (xor p_odd (= (mod ?x57 2) 1))))))
 (let ((?x41 (- yup_c_before 1)))
 (let ((?x35 (+ (* (* 2 (- c 1)) v) u)))
 (let ((?x17 (* 2 u)))
 (let ((?x36 (* ?x17 yup_c_before)))
 (let ((?x47 (ite (and (= ?x36 ?x35) (not (xor p_odd (= (mod ?x41 2) 1)))) ?x41 yup_c_before)))
 (let (($x64 (>= c 1)))
 (and $x64 (<= c u) (= ?x47 y) (= (ite $x58 ?x57 yup_c_at) (+ y 1))))))))))))
(assert
 (let ((?x24 (- yup_j 1)))
(let (($x25 (and (= (* (* 2 u) yup_j) (+ (* (* 2 j) v) u)) (not (xor p_odd (= (mod ?x24 2) 1))))))
(let ((?x30 (ite $x25 ?x24 yup_j)))
(let (($x82 (= (<= c j) (< y ?x30))))
(not $x82))))))
(check-sat)
