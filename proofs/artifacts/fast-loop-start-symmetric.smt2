; voxline lemma fast-loop-start-symmetric (5d fast loop)
; claim: symmetric policy: change_points' loops start from their head invariant H: first_state with nothing written gives H(0); when doubles_left fails, y >= half - 1 (the hand-over: the single-step loop starts from the same H(y) and runs at most once)
; formula: H(y): 0 <= y <= half, S(y), and c[k] written once with c_k iff k < y or k >= v - y, else never written; H(0) for (first_state, c = [0]*v); H(y), not y + 1 < half => y >= half - 1
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans double_pass, single_pass, place_middle and the guards doubles_left, singles_left, has_middle evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= (* (* 2 v) (div u (* 2 v))) (* (+ (* 2 0) 1) u))) (a!2 (+ (* (* 2 v) (div u (* 2 v))) (* 2 v))) (a!4 (- (* (+ (* 2 0) 1) u) (* (* 2 v) (div u (* 2 v))))) (a!5 (or (and (>= k 0) (> 0 k)) (and (<= (- v 0) k) (< k v)))) (a!6 (+ (* (* 2 (- c_initial 1)) v) u)) (a!7 (ite (> (* 2 (- c_initial 1)) u) false (not reflected))) (a!10 (= (* (* 2 u) yup_initial_at) (+ (* (* 2 c_initial) v) u))) (a!11 (ite (< (* 2 c_initial) u) true (ite (> (* 2 c_initial) u) false (not reflected)))) (a!13 (=> (not (< (+ y 1) half)) (>= y (- half 1))))) (let ((a!3 (< (* (+ (* 2 0) 1) u) a!2)) (a!8 (ite (< (* 2 (- c_initial 1)) u) true a!7))) (let ((a!9 (and (= (* (* 2 u) yup_initial_before) a!6) a!8))) (let ((a!12 (and (= 0 1) (>= c_initial 1) (<= c_initial u) (= (ite a!9 (- yup_initial_before 1) yup_initial_before) k) (= (ite (and a!10 a!11) (- yup_initial_at 1) yup_initial_at) (+ k 1))))) (and (>= 0 0) (<= 0 half) a!1 a!3 (= (mod u (* 2 v)) a!4) (ite a!5 a!12 (= 0 0)) a!13)))))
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
 (= 0 c_initial))
(assert
 (let ((?x128 (+ (* (* 2 (- c_initial 1)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x129 (* ?x20 yup_initial_before)))
 (<= ?x129 ?x128)))))
(assert
 (let ((?x128 (+ (* (* 2 (- c_initial 1)) v) u)))
 (< ?x128 (+ (* (* 2 u) yup_initial_before) (* 2 u)))))
(assert
 (let ((?x142 (* 2 c_initial)))
 (let ((?x143 (* ?x142 v)))
 (let ((?x144 (+ ?x143 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x145 (* ?x20 yup_initial_at)))
 (<= ?x145 ?x144)))))))
(assert
 (let ((?x142 (* 2 c_initial)))
 (let ((?x143 (* ?x142 v)))
 (let ((?x144 (+ ?x143 u)))
 (< ?x144 (+ (* (* 2 u) yup_initial_at) (* 2 u)))))))
(assert
 (let (($x164 (= 0 0)))
(let ((?x88 (+ k 1)))
(let (($x154 (ite (< (* 2 c_initial) u) true (ite (> (* 2 c_initial) u) false (not reflected)))))
(let ((?x142 (* 2 c_initial)))
(let ((?x143 (* ?x142 v)))
(let ((?x144 (+ ?x143 u)))
(let ((?x20 (* 2 u)))
(let ((?x145 (* ?x20 yup_initial_at)))
(let ((?x156 (ite (and (= ?x145 ?x144) $x154) (- yup_initial_at 1) yup_initial_at)))
(let (($x62 (not reflected)))
(let (($x138 (ite (< (* 2 (- c_initial 1)) u) true (ite (> (* 2 (- c_initial 1)) u) false $x62))))
(let ((?x128 (+ (* (* 2 (- c_initial 1)) v) u)))
(let ((?x129 (* ?x20 yup_initial_before)))
(let ((?x140 (ite (and (= ?x129 ?x128) $x138) (- yup_initial_before 1) yup_initial_before)))
(let (($x161 (and (>= c_initial 1) (<= c_initial u) (= ?x140 k) (= ?x156 ?x88))))
(let (($x122 (or (and (>= k 0) (> 0 k)) (and (<= (- v 0) k) (< k v)))))
(let ((?x26 (* 2 v)))
(let ((?x115 (div u ?x26)))
(let ((?x172 (* ?x26 ?x115)))
(let ((?x171 (* (+ (* 2 0) 1) u)))
(let ((?x116 (mod u ?x26)))
(let (($x179 (and (>= 0 0) (<= 0 half) (and (<= ?x172 ?x171) (< ?x171 (+ ?x172 ?x26)) (= ?x116 (- ?x171 ?x172))) (ite $x122 (and (= 0 1) $x161) $x164))))
(let (($x186 (and $x179 (=> (not (< (+ y 1) half)) (>= y (- half 1))))))
(not $x186)))))))))))))))))))))))))
(check-sat)
