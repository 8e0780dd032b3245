; voxline lemma fast-loop-exit-symmetric (5d fast loop)
; claim: symmetric policy: when change_points' single-step loop stops, y = v // 2, and after the odd middle (place_middle when has_middle) every index 0 <= k < v of c was written exactly once, with the spec's change point c_k, and no other index was written
; formula: H(y): 0 <= y <= half, S(y), and c[k] written once with c_k iff k < y or k >= v - y, else never written; H(y), not y < half => y = half, and after `if has_middle: place_middle`: 0 <= k < v => c[k] written once with c_k; else never written
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans double_pass, single_pass, place_middle and the guards doubles_left, singles_left, has_middle evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (ite (= (mod v 2) 1) (ite (= half k) (+ count 1) count) count)) (a!2 (+ (* (* 2 (- c_final 1)) v) u)) (a!3 (ite (> (* 2 (- c_final 1)) u) false (not reflected))) (a!6 (= (* (* 2 u) yup_final_at) (+ (* (* 2 c_final) v) u))) (a!7 (ite (< (* 2 c_final) u) true (ite (> (* 2 c_final) u) false (not reflected))))) (let ((a!4 (ite (< (* 2 (- c_final 1)) u) true a!3))) (let ((a!5 (and (= (* (* 2 u) yup_final_before) a!2) a!4))) (let ((a!8 (and (= a!1 1) (>= c_final 1) (<= c_final u) (= (ite a!5 (- yup_final_before 1) yup_final_before) k) (= (ite (and a!6 a!7) (- yup_final_at 1) yup_final_at) (+ k 1))))) (and (= y half) (ite (and (>= k 0) (< k v)) a!8 (= a!1 0)))))))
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
(declare-fun half () Int)
(declare-fun value () Int)
(declare-fun c_old () Int)
(declare-fun yup_old_before () Int)
(declare-fun yup_old_at () Int)
(declare-fun count () Int)
(declare-fun k () Int)
(declare-fun reflected () Bool)
(declare-fun y () Int)
(declare-fun q () Int)
(declare-fun rem () Int)
(declare-fun w0 () Int)
(declare-fun c_final () Int)
(declare-fun yup_final_before () Int)
(declare-fun yup_final_at () Int)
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
 (let ((?x20 (* 2 u)))
 (= ?x20 (+ (* v a2) r2))))
(assert
 (>= r2 0))
(assert
 (< r2 v))
(assert
 (let ((?x32 (* 2 half)))
 (<= ?x32 v)))
(assert
 (let ((?x32 (* 2 half)))
 (let ((?x34 (+ ?x32 1)))
 (<= v ?x34))))
(assert
 (= c_old value))
(assert
 (let ((?x55 (+ (* (* 2 (- c_old 1)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x56 (* ?x20 yup_old_before)))
 (<= ?x56 ?x55)))))
(assert
 (let ((?x55 (+ (* (* 2 (- c_old 1)) v) u)))
 (< ?x55 (+ (* (* 2 u) yup_old_before) (* 2 u)))))
(assert
 (let ((?x70 (* 2 c_old)))
 (let ((?x71 (* ?x70 v)))
 (let ((?x72 (+ ?x71 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x73 (* ?x20 yup_old_at)))
 (<= ?x73 ?x72)))))))
(assert
 (let ((?x70 (* 2 c_old)))
 (let ((?x71 (* ?x70 v)))
 (let ((?x72 (+ ?x71 u)))
 (< ?x72 (+ (* (* 2 u) yup_old_at) (* 2 u)))))))
(assert
 (let (($x93 (= count 0)))
 (let ((?x88 (+ k 1)))
 (let (($x82 (ite (< (* 2 c_old) u) true (ite (> (* 2 c_old) u) false (not reflected)))))
 (let ((?x70 (* 2 c_old)))
 (let ((?x71 (* ?x70 v)))
 (let ((?x72 (+ ?x71 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x73 (* ?x20 yup_old_at)))
 (let (($x89 (= (ite (and (= ?x73 ?x72) $x82) (- yup_old_at 1) yup_old_at) ?x88)))
 (let (($x66 (ite (< (* 2 (- c_old 1)) u) true (ite (> (* 2 (- c_old 1)) u) false (not reflected)))))
 (let ((?x55 (+ (* (* 2 (- c_old 1)) v) u)))
 (let ((?x56 (* ?x20 yup_old_before)))
 (let ((?x68 (ite (and (= ?x56 ?x55) $x66) (- yup_old_before 1) yup_old_before)))
 (let (($x85 (>= c_old 1)))
 (let (($x91 (= count 1)))
 (let (($x49 (or (and (>= k 0) (< k y)) (and (<= (- v y) k) (< k v)))))
 (let (($x94 (ite $x49 (and $x91 (and $x85 (<= c_old u) (= ?x68 k) $x89)) $x93)))
 (let (($x106 (= rem (- (* (+ (* 2 y) 1) u) (* (* 2 v) q)))))
 (let ((?x100 (* (+ (* 2 y) 1) u)))
 (let (($x107 (and (<= (* (* 2 v) q) ?x100) (< ?x100 (+ (* (* 2 v) q) (* 2 v))) $x106)))
 (let (($x96 (>= y 0)))
 (and $x96 (<= y half) $x107 $x94)))))))))))))))))))))))
(assert
 (not (< y half)))
(assert
 (let ((?x124 (+ q 1)))
 (let (($x122 (ite (< (+ (* 2 half) 1) v) false (ite (> (+ (* 2 half) 1) v) true reflected))))
 (let (($x118 (= rem 0)))
 (= w0 (ite $x118 (ite (ite $x118 $x122 false) q ?x124) ?x124))))))
(assert
 (let (($x117 (= (mod v 2) 1)))
 (let ((?x133 (ite $x117 (ite (= half k) w0 value) value)))
 (= c_final ?x133))))
(assert
 (let ((?x141 (+ (* (* 2 (- c_final 1)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x142 (* ?x20 yup_final_before)))
 (<= ?x142 ?x141)))))
(assert
 (let ((?x141 (+ (* (* 2 (- c_final 1)) v) u)))
 (< ?x141 (+ (* (* 2 u) yup_final_before) (* 2 u)))))
(assert
 (let ((?x155 (* 2 c_final)))
 (let ((?x156 (* ?x155 v)))
 (let ((?x157 (+ ?x156 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x158 (* ?x20 yup_final_at)))
 (<= ?x158 ?x157)))))))
(assert
 (let ((?x155 (* 2 c_final)))
 (let ((?x156 (* ?x155 v)))
 (let ((?x157 (+ ?x156 u)))
 (< ?x157 (+ (* (* 2 u) yup_final_at) (* 2 u)))))))
(assert
 (let (($x117 (= (mod v 2) 1)))
(let ((?x134 (ite $x117 (ite (= half k) (+ count 1) count) count)))
(let ((?x88 (+ k 1)))
(let (($x167 (ite (< (* 2 c_final) u) true (ite (> (* 2 c_final) u) false (not reflected)))))
(let ((?x155 (* 2 c_final)))
(let ((?x156 (* ?x155 v)))
(let ((?x157 (+ ?x156 u)))
(let ((?x20 (* 2 u)))
(let ((?x158 (* ?x20 yup_final_at)))
(let (($x173 (= (ite (and (= ?x158 ?x157) $x167) (- yup_final_at 1) yup_final_at) ?x88)))
(let (($x151 (ite (< (* 2 (- c_final 1)) u) true (ite (> (* 2 (- c_final 1)) u) false (not reflected)))))
(let ((?x141 (+ (* (* 2 (- c_final 1)) v) u)))
(let ((?x142 (* ?x20 yup_final_before)))
(let ((?x153 (ite (and (= ?x142 ?x141) $x151) (- yup_final_before 1) yup_final_before)))
(let (($x170 (>= c_final 1)))
(let (($x176 (and (= ?x134 1) (and $x170 (<= c_final u) (= ?x153 k) $x173))))
(let (($x181 (= y half)))
(let (($x182 (and $x181 (ite (and (>= k 0) (< k v)) $x176 (= ?x134 0)))))
(not $x182))))))))))))))))))))
(check-sat)
