; voxline lemma fast-loop-start-even (5d fast loop)
; claim: even policy: change_points' loops start from their head invariant H: first_state with nothing written gives H(0); when doubles_left fails, y >= half - 1 (the hand-over: the single-step loop starts from the same H(y) and runs at most once)
; formula: H(y): 0 <= y <= half, S(y), and c[k] written once with c_k iff k < y or k >= v - y, else never written; H(0) for (first_state, c = [0]*v); H(y), not y + 1 < half => y >= half - 1
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans double_pass, single_pass, place_middle and the guards doubles_left, singles_left, has_middle evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= (* (* 2 v) (div u (* 2 v))) (* (+ (* 2 0) 1) u))) (a!2 (+ (* (* 2 v) (div u (* 2 v))) (* 2 v))) (a!4 (- (* (+ (* 2 0) 1) u) (* (* 2 v) (div u (* 2 v))))) (a!5 (or (and (>= k 0) (> 0 k)) (and (<= (- v 0) k) (< k v)))) (a!6 (= (* (* 2 u) yup_initial_before) (+ (* 2 (- c_initial 1) v) u))) (a!7 (xor p_odd (= (mod (- yup_initial_before 1) 2) 1))) (a!9 (xor p_odd (= (mod (- yup_initial_at 1) 2) 1))) (a!12 (=> (not (< (+ y 1) half)) (>= y (- half 1))))) (let ((a!3 (< (* (+ (* 2 0) 1) u) a!2)) (a!8 (= (ite (and a!6 (not a!7)) (- yup_initial_before 1) yup_initial_before) k)) (a!10 (and (= (* (* 2 u) yup_initial_at) (+ (* 2 c_initial v) u)) (not a!9)))) (let ((a!11 (and (= 0 1) (>= c_initial 1) (<= c_initial u) a!8 (= (ite a!10 (- yup_initial_at 1) yup_initial_at) (+ k 1))))) (and (>= 0 0) (<= 0 half) a!1 a!3 (= (mod u (* 2 v)) a!4) (ite a!5 a!11 (= 0 0)) a!12))))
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
 (= 0 c_initial))
(assert
 (let ((?x127 (+ (* (* 2 (- c_initial 1)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x128 (* ?x20 yup_initial_before)))
 (<= ?x128 ?x127)))))
(assert
 (let ((?x127 (+ (* (* 2 (- c_initial 1)) v) u)))
 (< ?x127 (+ (* (* 2 u) yup_initial_before) (* 2 u)))))
(assert
 (let ((?x141 (* 2 c_initial)))
 (let ((?x142 (* ?x141 v)))
 (let ((?x143 (+ ?x142 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x144 (* ?x20 yup_initial_at)))
 (<= ?x144 ?x143)))))))
(assert
 (let ((?x141 (* 2 c_initial)))
 (let ((?x142 (* ?x141 v)))
 (let ((?x143 (+ ?x142 u)))
 (< ?x143 (+ (* (* 2 u) yup_initial_at) (* 2 u)))))))
(assert
 (let (($x163 (= 0 0)))
(let ((?x87 (+ k 1)))
(let ((?x149 (- yup_initial_at 1)))
(let ((?x141 (* 2 c_initial)))
(let ((?x142 (* ?x141 v)))
(let ((?x143 (+ ?x142 u)))
(let ((?x20 (* 2 u)))
(let ((?x144 (* ?x20 yup_initial_at)))
(let ((?x155 (ite (and (= ?x144 ?x143) (not (xor p_odd (= (mod ?x149 2) 1)))) ?x149 yup_initial_at)))
(let ((?x133 (- yup_initial_before 1)))
(let ((?x127 (+ (* (* 2 (- c_initial 1)) v) u)))
(let ((?x128 (* ?x20 yup_initial_before)))
(let ((?x139 (ite (and (= ?x128 ?x127) (not (xor p_odd (= (mod ?x133 2) 1)))) ?x133 yup_initial_before)))
(let (($x160 (and (>= c_initial 1) (<= c_initial u) (= ?x139 k) (= ?x155 ?x87))))
(let (($x121 (or (and (>= k 0) (> 0 k)) (and (<= (- v 0) k) (< k v)))))
(let ((?x26 (* 2 v)))
(let ((?x114 (div u ?x26)))
(let ((?x171 (* ?x26 ?x114)))
(let ((?x170 (* (+ (* 2 0) 1) u)))
(let ((?x115 (mod u ?x26)))
(let (($x178 (and (>= 0 0) (<= 0 half) (and (<= ?x171 ?x170) (< ?x170 (+ ?x171 ?x26)) (= ?x115 (- ?x170 ?x171))) (ite $x121 (and (= 0 1) $x160) $x163))))
(let (($x185 (and $x178 (=> (not (< (+ y 1) half)) (>= y (- half 1))))))
(not $x185))))))))))))))))))))))))
(check-sat)
