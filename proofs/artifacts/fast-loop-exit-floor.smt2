; voxline lemma fast-loop-exit-floor (5d fast loop)
; claim: floor policy: when change_points' single-step loop stops, y = v // 2, and after the odd middle (place_middle when has_middle) every index 0 <= k < v of c was written exactly once, with the spec's change point c_k, and no other index was written
; formula: H(y): 0 <= y <= half, S(y), and c[k] written once with c_k iff k < y or k >= v - y, else never written; H(y), not y < half => y = half, and after `if has_middle: place_middle`: 0 <= k < v => c[k] written once with c_k; else never written
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans double_pass, single_pass, place_middle and the guards doubles_left, singles_left, has_middle evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (ite (= (mod v 2) 1) (ite (= half k) (+ count 1) count) count)) (a!2 (= (* (* 2 u) yup_final_before) (+ (* 2 (- c_final 1) v) u))) (a!4 (and (= (* (* 2 u) yup_final_at) (+ (* 2 c_final v) u)) (not reflected)))) (let ((a!3 (= (ite (and a!2 (not reflected)) (- yup_final_before 1) yup_final_before) k))) (let ((a!5 (and (= a!1 1) (>= c_final 1) (<= c_final u) a!3 (= (ite a!4 (- yup_final_at 1) yup_final_at) (+ k 1))))) (and (= y half) (ite (and (>= k 0) (< k v)) a!5 (= a!1 0))))))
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
 (let ((?x66 (* 2 c_old)))
 (let ((?x67 (* ?x66 v)))
 (let ((?x68 (+ ?x67 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x69 (* ?x20 yup_old_at)))
 (<= ?x69 ?x68)))))))
(assert
 (let ((?x66 (* 2 c_old)))
 (let ((?x67 (* ?x66 v)))
 (let ((?x68 (+ ?x67 u)))
 (< ?x68 (+ (* (* 2 u) yup_old_at) (* 2 u)))))))
(assert
 (let (($x85 (= count 0)))
 (let ((?x80 (+ k 1)))
 (let (($x62 (not reflected)))
 (let ((?x66 (* 2 c_old)))
 (let ((?x67 (* ?x66 v)))
 (let ((?x68 (+ ?x67 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x69 (* ?x20 yup_old_at)))
 (let (($x81 (= (ite (and (= ?x69 ?x68) $x62) (- yup_old_at 1) yup_old_at) ?x80)))
 (let ((?x55 (+ (* (* 2 (- c_old 1)) v) u)))
 (let ((?x56 (* ?x20 yup_old_before)))
 (let ((?x64 (ite (and (= ?x56 ?x55) $x62) (- yup_old_before 1) yup_old_before)))
 (let (($x77 (>= c_old 1)))
 (let (($x83 (= count 1)))
 (let (($x49 (or (and (>= k 0) (< k y)) (and (<= (- v y) k) (< k v)))))
 (let (($x86 (ite $x49 (and $x83 (and $x77 (<= c_old u) (= ?x64 k) $x81)) $x85)))
 (let (($x98 (= rem (- (* (+ (* 2 y) 1) u) (* (* 2 v) q)))))
 (let ((?x92 (* (+ (* 2 y) 1) u)))
 (let (($x99 (and (<= (* (* 2 v) q) ?x92) (< ?x92 (+ (* (* 2 v) q) (* 2 v))) $x98)))
 (let (($x88 (>= y 0)))
 (and $x88 (<= y half) $x99 $x86))))))))))))))))))))))
(assert
 (not (< y half)))
(assert
 (let ((?x112 (+ q 1)))
 (let (($x110 (= rem 0)))
 (= w0 (ite $x110 (ite (ite $x110 reflected false) q ?x112) ?x112)))))
(assert
 (let (($x109 (= (mod v 2) 1)))
 (let ((?x121 (ite $x109 (ite (= half k) w0 value) value)))
 (= c_final ?x121))))
(assert
 (let ((?x129 (+ (* (* 2 (- c_final 1)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x130 (* ?x20 yup_final_before)))
 (<= ?x130 ?x129)))))
(assert
 (let ((?x129 (+ (* (* 2 (- c_final 1)) v) u)))
 (< ?x129 (+ (* (* 2 u) yup_final_before) (* 2 u)))))
(assert
 (let ((?x139 (* 2 c_final)))
 (let ((?x140 (* ?x139 v)))
 (let ((?x141 (+ ?x140 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x142 (* ?x20 yup_final_at)))
 (<= ?x142 ?x141)))))))
(assert
 (let ((?x139 (* 2 c_final)))
 (let ((?x140 (* ?x139 v)))
 (let ((?x141 (+ ?x140 u)))
 (< ?x141 (+ (* (* 2 u) yup_final_at) (* 2 u)))))))
(assert
 (let (($x109 (= (mod v 2) 1)))
(let ((?x122 (ite $x109 (ite (= half k) (+ count 1) count) count)))
(let ((?x80 (+ k 1)))
(let (($x62 (not reflected)))
(let ((?x139 (* 2 c_final)))
(let ((?x140 (* ?x139 v)))
(let ((?x141 (+ ?x140 u)))
(let ((?x20 (* 2 u)))
(let ((?x142 (* ?x20 yup_final_at)))
(let (($x153 (= (ite (and (= ?x142 ?x141) $x62) (- yup_final_at 1) yup_final_at) ?x80)))
(let ((?x129 (+ (* (* 2 (- c_final 1)) v) u)))
(let ((?x130 (* ?x20 yup_final_before)))
(let ((?x137 (ite (and (= ?x130 ?x129) $x62) (- yup_final_before 1) yup_final_before)))
(let (($x150 (>= c_final 1)))
(let (($x156 (and (= ?x122 1) (and $x150 (<= c_final u) (= ?x137 k) $x153))))
(let (($x161 (= y half)))
(let (($x162 (and $x161 (ite (and (>= k 0) (< k v)) $x156 (= ?x122 0)))))
(not $x162)))))))))))))))))))
(check-sat)
