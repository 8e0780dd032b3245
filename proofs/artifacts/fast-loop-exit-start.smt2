; voxline lemma fast-loop-exit-start (5d fast loop)
; claim: start policy: when change_points' single-step loop stops, y = v // 2, and after the odd middle (place_middle when has_middle) every index 0 <= k < v of c was written exactly once, with the spec's change point c_k, and no other index was written
; formula: H(y): 0 <= y <= half, S(y), and c[k] written once with c_k iff k < y or k >= v - y, else never written; H(y), not y < half => y = half, and after `if has_middle: place_middle`: 0 <= k < v => c[k] written once with c_k; else never written
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans double_pass, single_pass, place_middle and the guards doubles_left, singles_left, has_middle evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (ite (= (mod v 2) 1) (ite (= half k) (+ count 1) count) count)) (a!2 (= (* (* 2 u) yup_final_before) (+ (* 2 (- c_final 1) v) u))) (a!3 (and (= (* (* 2 u) yup_final_at) (+ (* 2 c_final v) u)) true))) (let ((a!4 (and (= a!1 1) (>= c_final 1) (<= c_final u) (= (ite (and a!2 true) (- yup_final_before 1) yup_final_before) k) (= (ite a!3 (- yup_final_at 1) yup_final_at) (+ k 1))))) (and (= y half) (ite (and (>= k 0) (< k v)) a!4 (= a!1 0)))))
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
 (let ((?x65 (* 2 c_old)))
 (let ((?x66 (* ?x65 v)))
 (let ((?x67 (+ ?x66 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x68 (* ?x20 yup_old_at)))
 (<= ?x68 ?x67)))))))
(assert
 (let ((?x65 (* 2 c_old)))
 (let ((?x66 (* ?x65 v)))
 (let ((?x67 (+ ?x66 u)))
 (< ?x67 (+ (* (* 2 u) yup_old_at) (* 2 u)))))))
(assert
 (let (($x84 (= count 0)))
 (let ((?x79 (+ k 1)))
 (let ((?x65 (* 2 c_old)))
 (let ((?x66 (* ?x65 v)))
 (let ((?x67 (+ ?x66 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x68 (* ?x20 yup_old_at)))
 (let (($x80 (= (ite (and (= ?x68 ?x67) true) (- yup_old_at 1) yup_old_at) ?x79)))
 (let ((?x55 (+ (* (* 2 (- c_old 1)) v) u)))
 (let ((?x56 (* ?x20 yup_old_before)))
 (let ((?x63 (ite (and (= ?x56 ?x55) true) (- yup_old_before 1) yup_old_before)))
 (let (($x76 (>= c_old 1)))
 (let (($x82 (= count 1)))
 (let (($x49 (or (and (>= k 0) (< k y)) (and (<= (- v y) k) (< k v)))))
 (let (($x85 (ite $x49 (and $x82 (and $x76 (<= c_old u) (= ?x63 k) $x80)) $x84)))
 (let (($x97 (= rem (- (* (+ (* 2 y) 1) u) (* (* 2 v) q)))))
 (let ((?x91 (* (+ (* 2 y) 1) u)))
 (let (($x98 (and (<= (* (* 2 v) q) ?x91) (< ?x91 (+ (* (* 2 v) q) (* 2 v))) $x97)))
 (let (($x87 (>= y 0)))
 (and $x87 (<= y half) $x98 $x85)))))))))))))))))))))
(assert
 (not (< y half)))
(assert
 (let ((?x111 (+ q 1)))
 (let (($x109 (= rem 0)))
 (= w0 (ite $x109 (ite (ite $x109 false false) q ?x111) ?x111)))))
(assert
 (let (($x108 (= (mod v 2) 1)))
 (let ((?x120 (ite $x108 (ite (= half k) w0 value) value)))
 (= c_final ?x120))))
(assert
 (let ((?x128 (+ (* (* 2 (- c_final 1)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x129 (* ?x20 yup_final_before)))
 (<= ?x129 ?x128)))))
(assert
 (let ((?x128 (+ (* (* 2 (- c_final 1)) v) u)))
 (< ?x128 (+ (* (* 2 u) yup_final_before) (* 2 u)))))
(assert
 (let ((?x138 (* 2 c_final)))
 (let ((?x139 (* ?x138 v)))
 (let ((?x140 (+ ?x139 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x141 (* ?x20 yup_final_at)))
 (<= ?x141 ?x140)))))))
(assert
 (let ((?x138 (* 2 c_final)))
 (let ((?x139 (* ?x138 v)))
 (let ((?x140 (+ ?x139 u)))
 (< ?x140 (+ (* (* 2 u) yup_final_at) (* 2 u)))))))
(assert
 (let (($x108 (= (mod v 2) 1)))
(let ((?x121 (ite $x108 (ite (= half k) (+ count 1) count) count)))
(let ((?x79 (+ k 1)))
(let ((?x138 (* 2 c_final)))
(let ((?x139 (* ?x138 v)))
(let ((?x140 (+ ?x139 u)))
(let ((?x20 (* 2 u)))
(let ((?x141 (* ?x20 yup_final_at)))
(let ((?x148 (ite (and (= ?x141 ?x140) true) (- yup_final_at 1) yup_final_at)))
(let ((?x128 (+ (* (* 2 (- c_final 1)) v) u)))
(let ((?x129 (* ?x20 yup_final_before)))
(let ((?x136 (ite (and (= ?x129 ?x128) true) (- yup_final_before 1) yup_final_before)))
(let (($x149 (>= c_final 1)))
(let (($x155 (and (= ?x121 1) (and $x149 (<= c_final u) (= ?x136 k) (= ?x148 ?x79)))))
(let (($x160 (= y half)))
(let (($x161 (and $x160 (ite (and (>= k 0) (< k v)) $x155 (= ?x121 0)))))
(not $x161))))))))))))))))))
(check-sat)
