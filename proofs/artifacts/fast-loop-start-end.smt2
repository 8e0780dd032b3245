; voxline lemma fast-loop-start-end (5d fast loop)
; claim: end policy: change_points' loops start from their head invariant H: first_state with nothing written gives H(0); when doubles_left fails, y >= half - 1 (the hand-over: the single-step loop starts from the same H(y) and runs at most once)
; formula: H(y): 0 <= y <= half, S(y), and c[k] written once with c_k iff k < y or k >= v - y, else never written; H(0) for (first_state, c = [0]*v); H(y), not y + 1 < half => y >= half - 1
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans double_pass, single_pass, place_middle and the guards doubles_left, singles_left, has_middle evaluated on z3 terms, against spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= (* (* 2 v) (div u (* 2 v))) (* (+ (* 2 0) 1) u))) (a!2 (+ (* (* 2 v) (div u (* 2 v))) (* 2 v))) (a!4 (- (* (+ (* 2 0) 1) u) (* (* 2 v) (div u (* 2 v))))) (a!5 (or (and (>= k 0) (> 0 k)) (and (<= (- v 0) k) (< k v)))) (a!6 (= (* (* 2 u) yup_initial_before) (+ (* 2 (- c_initial 1) v) u))) (a!7 (and (= (* (* 2 u) yup_initial_at) (+ (* 2 c_initial v) u)) false)) (a!9 (=> (not (< (+ y 1) half)) (>= y (- half 1))))) (let ((a!3 (< (* (+ (* 2 0) 1) u) a!2)) (a!8 (and (= 0 1) (>= c_initial 1) (<= c_initial u) (= (ite (and a!6 false) (- yup_initial_before 1) yup_initial_before) k) (= (ite a!7 (- yup_initial_at 1) yup_initial_at) (+ k 1))))) (and (>= 0 0) (<= 0 half) a!1 a!3 (= (mod u (* 2 v)) a!4) (ite a!5 a!8 (= 0 0)) a!9)))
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
 (let (($x80 (= (ite (and (= ?x68 ?x67) false) (- yup_old_at 1) yup_old_at) ?x79)))
 (let ((?x55 (+ (* (* 2 (- c_old 1)) v) u)))
 (let ((?x56 (* ?x20 yup_old_before)))
 (let ((?x63 (ite (and (= ?x56 ?x55) false) (- yup_old_before 1) yup_old_before)))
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
 (= 0 c_initial))
(assert
 (let ((?x119 (+ (* (* 2 (- c_initial 1)) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x120 (* ?x20 yup_initial_before)))
 (<= ?x120 ?x119)))))
(assert
 (let ((?x119 (+ (* (* 2 (- c_initial 1)) v) u)))
 (< ?x119 (+ (* (* 2 u) yup_initial_before) (* 2 u)))))
(assert
 (let ((?x129 (* 2 c_initial)))
 (let ((?x130 (* ?x129 v)))
 (let ((?x131 (+ ?x130 u)))
 (let ((?x20 (* 2 u)))
 (let ((?x132 (* ?x20 yup_initial_at)))
 (<= ?x132 ?x131)))))))
(assert
 (let ((?x129 (* 2 c_initial)))
 (let ((?x130 (* ?x129 v)))
 (let ((?x131 (+ ?x130 u)))
 (< ?x131 (+ (* (* 2 u) yup_initial_at) (* 2 u)))))))
(assert
 (let (($x147 (= 0 0)))
(let ((?x79 (+ k 1)))
(let ((?x129 (* 2 c_initial)))
(let ((?x130 (* ?x129 v)))
(let ((?x131 (+ ?x130 u)))
(let ((?x20 (* 2 u)))
(let ((?x132 (* ?x20 yup_initial_at)))
(let ((?x139 (ite (and (= ?x132 ?x131) false) (- yup_initial_at 1) yup_initial_at)))
(let ((?x119 (+ (* (* 2 (- c_initial 1)) v) u)))
(let ((?x120 (* ?x20 yup_initial_before)))
(let ((?x127 (ite (and (= ?x120 ?x119) false) (- yup_initial_before 1) yup_initial_before)))
(let (($x144 (and (>= c_initial 1) (<= c_initial u) (= ?x127 k) (= ?x139 ?x79))))
(let (($x113 (or (and (>= k 0) (> 0 k)) (and (<= (- v 0) k) (< k v)))))
(let ((?x26 (* 2 v)))
(let ((?x106 (div u ?x26)))
(let ((?x155 (* ?x26 ?x106)))
(let ((?x154 (* (+ (* 2 0) 1) u)))
(let ((?x107 (mod u ?x26)))
(let (($x162 (and (>= 0 0) (<= 0 half) (and (<= ?x155 ?x154) (< ?x154 (+ ?x155 ?x26)) (= ?x107 (- ?x154 ?x155))) (ite $x113 (and (= 0 1) $x144) $x147))))
(let (($x169 (and $x162 (=> (not (< (+ y 1) half)) (>= y (- half 1))))))
(not $x169))))))))))))))))))))))
(check-sat)
