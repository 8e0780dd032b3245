; voxline lemma fast-loop-exit-even (5d fast loop)
; claim: even policy: when change_points' single-step loop stops, y = v // 2, and after the odd middle (place_middle when has_middle) every index 0 <= k < v of c was written exactly once, with the spec's change point c_k, and no other index was written
; formula: H(y): 0 <= y <= half, S(y), and c[k] written once with c_k iff k < y or k >= v - y, else never written; H(y), not y < half => y = half, and after `if has_middle: place_middle`: 0 <= k < v => c[k] written once with c_k; else never written
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans double_pass, single_pass, place_middle and the guards doubles_left, singles_left, has_middle evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (ite (= (mod v 2) 1) (ite (= half k) (+ count 1) count) count)) (a!2 (= (* (* 2 u) yup_final_before) (+ (* 2 (- c_final 1) v) u))) (a!3 (xor p_odd (= (mod (- yup_final_before 1) 2) 1))) (a!5 (xor p_odd (= (mod (- yup_final_at 1) 2) 1)))) (let ((a!4 (= (ite (and a!2 (not a!3)) (- yup_final_before 1) yup_final_before) k)) (a!6 (and (= (* (* 2 u) yup_final_at) (+ (* 2 c_final v) u)) (not a!5)))) (let ((a!7 (and (= a!1 1) (>= c_final 1) (<= c_final u) a!4 (= (ite a!6 (- yup_final_at 1) yup_final_at) (+ k 1))))) (and (= y half) (ite (and (>= k 0) (< k v)) a!7 (= a!1 0))))))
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
(declare-fun p_odd () Bool)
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
 (<= v (+ (* 2 half) 1)))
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
 (let ((?x69 (* 2 c_old)))
 (let ((?x70 (* ?x69 v)))
 (let ((?x71 (+ ?x70 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x72 (* ?x20 yup_old_at)))
 (<= ?x72 ?x71)))))))
(assert
 (let ((?x69 (* 2 c_old)))
 (let ((?x70 (* ?x69 v)))
 (let ((?x71 (+ ?x70 u)))
 (< ?x71 (+ (* (* 2 u) yup_old_at) (* 2 u)))))))
(assert
 (let (($x92 (= count 0)))
 (let ((?x87 (+ k 1)))
 (let ((?x77 (- yup_old_at 1)))
 (let ((?x69 (* 2 c_old)))
 (let ((?x70 (* ?x69 v)))
 (let ((?x71 (+ ?x70 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x72 (* ?x20 yup_old_at)))
 (let ((?x83 (ite (and (= ?x72 ?x71) (not (xor p_odd (= (mod ?x77 2) 1)))) ?x77 yup_old_at)))
 (let ((?x61 (- yup_old_before 1)))
 (let ((?x55 (+ (* (* 2 (- c_old 1)) v) u)))
 (let ((?x56 (* ?x20 yup_old_before)))
 (let ((?x67 (ite (and (= ?x56 ?x55) (not (xor p_odd (= (mod ?x61 2) 1)))) ?x61 yup_old_before)))
 (let (($x84 (>= c_old 1)))
 (let (($x90 (= count 1)))
 (let (($x49 (or (and (>= k 0) (< k y)) (and (<= (- v y) k) (< k v)))))
 (let (($x93 (ite $x49 (and $x90 (and $x84 (<= c_old u) (= ?x67 k) (= ?x83 ?x87))) $x92)))
 (let (($x105 (= rem (- (* (+ (* 2 y) 1) u) (* (* 2 v) q)))))
 (let ((?x99 (* (+ (* 2 y) 1) u)))
 (let (($x106 (and (<= (* (* 2 v) q) ?x99) (< ?x99 (+ (* (* 2 v) q) (* 2 v))) $x105)))
 (let (($x95 (>= y 0)))
 (and $x95 (<= y half) $x106 $x93)))))))))))))))))))))))
(assert
 (not (< y half)))
(assert
 (let ((?x122 (+ q 1)))
 (let (($x117 (= rem 0)))
 (let (($x121 (ite $x117 (= (mod (+ (ite p_odd 1 0) half) 2) 1) false)))
 (= w0 (ite $x117 (ite $x121 q ?x122) ?x122))))))
(assert
 (let (($x116 (= (mod v 2) 1)))
 (let ((?x131 (ite $x116 (ite (= half k) w0 value) value)))
 (= c_final ?x131))))
(assert
 (let ((?x139 (+ (* (* 2 (- c_final 1)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x140 (* ?x20 yup_final_before)))
 (<= ?x140 ?x139)))))
(assert
 (let ((?x139 (+ (* (* 2 (- c_final 1)) v) u)))
 (< ?x139 (+ (* (* 2 u) yup_final_before) (* 2 u)))))
(assert
 (let ((?x153 (* 2 c_final)))
 (let ((?x154 (* ?x153 v)))
 (let ((?x155 (+ ?x154 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x156 (* ?x20 yup_final_at)))
 (<= ?x156 ?x155)))))))
(assert
 (let ((?x153 (* 2 c_final)))
 (let ((?x154 (* ?x153 v)))
 (let ((?x155 (+ ?x154 u)))
 (< ?x155 (+ (* (* 2 u) yup_final_at) (* 2 u)))))))
(assert
 (let (($x116 (= (mod v 2) 1)))
(let ((?x132 (ite $x116 (ite (= half k) (+ count 1) count) count)))
(let ((?x87 (+ k 1)))
(let ((?x161 (- yup_final_at 1)))
(let ((?x153 (* 2 c_final)))
(let ((?x154 (* ?x153 v)))
(let ((?x155 (+ ?x154 u)))
(let ((?x20 (* 2 u)))
(let ((?x156 (* ?x20 yup_final_at)))
(let ((?x167 (ite (and (= ?x156 ?x155) (not (xor p_odd (= (mod ?x161 2) 1)))) ?x161 yup_final_at)))
(let ((?x145 (- yup_final_before 1)))
(let ((?x139 (+ (* (* 2 (- c_final 1)) v) u)))
(let ((?x140 (* ?x20 yup_final_before)))
(let ((?x151 (ite (and (= ?x140 ?x139) (not (xor p_odd (= (mod ?x145 2) 1)))) ?x145 yup_final_before)))
(let (($x168 (>= c_final 1)))
(let (($x174 (and (= ?x132 1) (and $x168 (<= c_final u) (= ?x151 k) (= ?x167 ?x87)))))
(let (($x179 (= y half)))
(let (($x180 (and $x179 (ite (and (>= k 0) (< k v)) $x174 (= ?x132 0)))))
(not $x180))))))))))))))))))))
(check-sat)
