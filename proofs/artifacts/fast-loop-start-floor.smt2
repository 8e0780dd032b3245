; voxline lemma fast-loop-start-floor (5d fast loop)
; claim: floor policy: change_points' loops start from their head invariant H: first_state with nothing written gives H(0); when doubles_left fails, y >= half - 1 (the hand-over: the single-step loop starts from the same H(y) and runs at most once)
; formula: H(y): 0 <= y <= half, S(y), and c[k] written once with c_k iff k < y or k >= v - y, else never written; H(0) for (first_state, c = [0]*v); H(y), not y + 1 < half => y >= half - 1
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans double_pass, single_pass, place_middle and the guards doubles_left, singles_left, has_middle evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= (* (* 2 v) (div u (* 2 v))) (* (+ (* 2 0) 1) u))) (a!2 (+ (* (* 2 v) (div u (* 2 v))) (* 2 v))) (a!4 (- (* (+ (* 2 0) 1) u) (* (* 2 v) (div u (* 2 v))))) (a!5 (or (and (>= k 0) (> 0 k)) (and (<= (- v 0) k) (< k v)))) (a!6 (= (* (* 2 u) yup_initial_before) (+ (* 2 (- c_initial 1) v) u))) (a!8 (and (= (* (* 2 u) yup_initial_at) (+ (* 2 c_initial v) u)) (not reflected))) (a!10 (=> (not (< (+ y 1) half)) (>= y (- half 1))))) (let ((a!3 (< (* (+ (* 2 0) 1) u) a!2)) (a!7 (= (ite (and a!6 (not reflected)) (- yup_initial_before 1) yup_initial_before) k))) (let ((a!9 (and (= 0 1) (>= c_initial 1) (<= c_initial u) a!7 (= (ite a!8 (- yup_initial_at 1) yup_initial_at) (+ k 1))))) (and (>= 0 0) (<= 0 half) a!1 a!3 (= (mod u (* 2 v)) a!4) (ite a!5 a!9 (= 0 0)) a!10))))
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
(declare-fun c_initial () Int)
(declare-fun yup_initial_before () Int)
(declare-fun yup_initial_at () Int)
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
 (= 0 c_initial))
(assert
 (let ((?x120 (+ (* (* 2 (- c_initial 1)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x121 (* ?x20 yup_initial_before)))
 (<= ?x121 ?x120)))))
(assert
 (let ((?x120 (+ (* (* 2 (- c_initial 1)) v) u)))
 (< ?x120 (+ (* (* 2 u) yup_initial_before) (* 2 u)))))
(assert
 (let ((?x130 (* 2 c_initial)))
 (let ((?x131 (* ?x130 v)))
 (let ((?x132 (+ ?x131 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x133 (* ?x20 yup_initial_at)))
 (<= ?x133 ?x132)))))))
(assert
 (let ((?x130 (* 2 c_initial)))
 (let ((?x131 (* ?x130 v)))
 (let ((?x132 (+ ?x131 u)))
 (< ?x132 (+ (* (* 2 u) yup_initial_at) (* 2 u)))))))
(assert
 (let (($x148 (= 0 0)))
(let ((?x80 (+ k 1)))
(let (($x62 (not reflected)))
(let ((?x130 (* 2 c_initial)))
(let ((?x131 (* ?x130 v)))
(let ((?x132 (+ ?x131 u)))
(let ((?x20 (* 2 u)))
(let ((?x133 (* ?x20 yup_initial_at)))
(let ((?x140 (ite (and (= ?x133 ?x132) $x62) (- yup_initial_at 1) yup_initial_at)))
(let ((?x120 (+ (* (* 2 (- c_initial 1)) v) u)))
(let ((?x121 (* ?x20 yup_initial_before)))
(let ((?x128 (ite (and (= ?x121 ?x120) $x62) (- yup_initial_before 1) yup_initial_before)))
(let (($x145 (and (>= c_initial 1) (<= c_initial u) (= ?x128 k) (= ?x140 ?x80))))
(let (($x114 (or (and (>= k 0) (> 0 k)) (and (<= (- v 0) k) (< k v)))))
(let ((?x26 (* 2 v)))
(let ((?x107 (div u ?x26)))
(let ((?x156 (* ?x26 ?x107)))
(let ((?x155 (* (+ (* 2 0) 1) u)))
(let ((?x108 (mod u ?x26)))
(let (($x163 (and (>= 0 0) (<= 0 half) (and (<= ?x156 ?x155) (< ?x155 (+ ?x156 ?x26)) (= ?x108 (- ?x155 ?x156))) (ite $x114 (and (= 0 1) $x145) $x148))))
(let (($x170 (and $x163 (=> (not (< (+ y 1) half)) (>= y (- half 1))))))
(not $x170)))))))))))))))))))))))
(check-sat)
