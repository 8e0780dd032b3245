; voxline lemma fast-span-step-symmetric (5b fast span step)
; claim: symmetric policy: from invariant S(y), fast.spans.change_point gives the spec's change point c_y and span_step gives S(y+1); first_state gives S(0)
; formula: S(y): 2v*q <= (2y+1)u < 2v*q + 2v, rem = (2y+1)u - 2v*q, 0 <= y < v  =>  Y(c-1) = y, Y(c) = y+1 for c = change_point(q, rem, tie_up(y)); S(y+1) for span_step(q, rem, a, b, 2v); S(0) for (u div 2v, u mod 2v)
; bound: unbounded
; world coordinates: pure.axis_row calls change_points(n, e, ties, s < 0, a % 2) per axis with 0 < e < n and repeats world values a + s*y over the runs: the frame argument of voxline.proofs.model (reflected = s < 0, p_odd = a odd).
; ties to: code: voxline.fast.spans functions evaluated on z3 terms
; expected: unsat (no counterexample: the claim holds)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun y () Int)
(declare-fun q () Int)
(declare-fun rem () Int)
(declare-fun r () Int)
(declare-fun a () Int)
(declare-fun r2 () Int)
(declare-fun a2 () Int)
(declare-fun reflected () Bool)
(declare-fun yup_c_before () Int)
(declare-fun yup_c_at () Int)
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
 (>= y 0))
(assert
 (<= y (- v 1)))
(assert
 (let (($x33 (= rem (- (* (+ (* 2 y) 1) u) (* (* 2 v) q)))))
 (let ((?x24 (* 2 y)))
 (let ((?x25 (+ ?x24 1)))
 (let ((?x26 (* ?x25 u)))
 (and (<= (* (* 2 v) q) ?x26) (< ?x26 (+ (* (* 2 v) q) (* 2 v))) $x33))))))
(assert
 (= u (+ (* v a) r)))
(assert
 (>= r 0))
(assert
 (< r v))
(assert
 (let ((?x44 (* 2 u)))
 (= ?x44 (+ (* v a2) r2))))
(assert
 (>= r2 0))
(assert
 (< r2 v))
(assert
 (let ((?x64 (+ q 1)))
 (let (($x63 (ite (< (+ (* 2 y) 1) v) false (ite (> (+ (* 2 y) 1) v) true reflected))))
 (let (($x59 (= rem 0)))
 (let ((?x66 (ite $x59 (ite $x63 q ?x64) ?x64)))
 (let ((?x69 (* 2 (- ?x66 1))))
 (let ((?x71 (+ (* ?x69 v) u)))
 (let ((?x44 (* 2 u)))
 (let ((?x72 (* ?x44 yup_c_before)))
 (<= ?x72 ?x71))))))))))
(assert
 (let ((?x64 (+ q 1)))
 (let (($x63 (ite (< (+ (* 2 y) 1) v) false (ite (> (+ (* 2 y) 1) v) true reflected))))
 (let (($x59 (= rem 0)))
 (let ((?x66 (ite $x59 (ite $x63 q ?x64) ?x64)))
 (let ((?x69 (* 2 (- ?x66 1))))
 (let ((?x71 (+ (* ?x69 v) u)))
 (< ?x71 (+ (* (* 2 u) yup_c_before) (* 2 u))))))))))
(assert
 (let ((?x64 (+ q 1)))
 (let (($x63 (ite (< (+ (* 2 y) 1) v) false (ite (> (+ (* 2 y) 1) v) true reflected))))
 (let (($x59 (= rem 0)))
 (let ((?x66 (ite $x59 (ite $x63 q ?x64) ?x64)))
 (let ((?x86 (* 2 ?x66)))
 (let ((?x88 (+ (* ?x86 v) u)))
 (let ((?x44 (* 2 u)))
 (let ((?x89 (* ?x44 yup_c_at)))
 (<= ?x89 ?x88))))))))))
(assert
 (let ((?x64 (+ q 1)))
 (let (($x63 (ite (< (+ (* 2 y) 1) v) false (ite (> (+ (* 2 y) 1) v) true reflected))))
 (let (($x59 (= rem 0)))
 (let ((?x66 (ite $x59 (ite $x63 q ?x64) ?x64)))
 (let ((?x86 (* 2 ?x66)))
 (let ((?x88 (+ (* ?x86 v) u)))
 (< ?x88 (+ (* (* 2 u) yup_c_at) (* 2 u))))))))))
(assert
 (let ((?x54 (+ q a)))
(let ((?x27 (* 2 v)))
(let ((?x50 (* 2 r)))
(let ((?x52 (+ rem ?x50)))
(let (($x53 (>= ?x52 ?x27)))
(let ((?x122 (* ?x27 (ite $x53 (+ ?x54 1) ?x54))))
(let ((?x121 (* (+ (* 2 (+ y 1)) 1) u)))
(let (($x128 (and (<= ?x122 ?x121) (< ?x121 (+ ?x122 ?x27)) (= (ite $x53 (- ?x52 ?x27) ?x52) (- ?x121 ?x122)))))
(let ((?x104 (+ y 1)))
(let (($x78 (not reflected)))
(let ((?x64 (+ q 1)))
(let (($x63 (ite (< (+ (* 2 y) 1) v) false (ite (> (+ (* 2 y) 1) v) true reflected))))
(let (($x59 (= rem 0)))
(let ((?x66 (ite $x59 (ite $x63 q ?x64) ?x64)))
(let ((?x86 (* 2 ?x66)))
(let (($x94 (and (= (* (* 2 u) yup_c_at) (+ (* ?x86 v) u)) (ite (< ?x86 u) true (ite (> ?x86 u) false $x78)))))
(let (($x82 (ite (< (* 2 (- ?x66 1)) u) true (ite (> (* 2 (- ?x66 1)) u) false $x78))))
(let ((?x71 (+ (* (* 2 (- ?x66 1)) v) u)))
(let ((?x44 (* 2 u)))
(let ((?x72 (* ?x44 yup_c_before)))
(let (($x103 (= (ite (and (= ?x72 ?x71) $x82) (- yup_c_before 1) yup_c_before) y)))
(let (($x106 (and (>= ?x66 1) (<= ?x66 u) $x103 (= (ite $x94 (- yup_c_at 1) yup_c_at) ?x104))))
(let ((?x108 (mod u ?x27)))
(let (($x117 (= ?x108 (- (* (+ (* 2 0) 1) u) (* ?x27 (div u ?x27))))))
(let ((?x111 (* (+ (* 2 0) 1) u)))
(let (($x118 (and (<= (* ?x27 (div u ?x27)) ?x111) (< ?x111 (+ (* ?x27 (div u ?x27)) ?x27)) $x117)))
(not (and $x118 $x106 $x128)))))))))))))))))))))))))))))
(check-sat)
