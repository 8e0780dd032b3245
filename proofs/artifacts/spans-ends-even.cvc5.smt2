; voxline lemma spans-ends-even (4 span structure)
; the cvc5 formulation (relogic) of spans-ends-even.smt2: the same query, declared in the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its budget on it
; why it is the same claim: the original assertions unchanged; only the declared logic differs (ALL instead of QF_NIA), which changes cvc5's configuration, not the claim
; claim: even policy: the first and the last run have a length F with u <= 2v*F <= u + 2v
; formula: F in {c_1, u + 1 - c_v}: u/(2v) <= F <= u/(2v) + 1
; bound: unbounded
; world coordinates: Runs are counted along the driving axis; in world coordinates the run of value k on axis k' is the run of value p + s*k, with the same lengths: the reflection s = -1 renames values and keeps lengths.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= u (* (* 2 v) (- (+ u 1) c_v)))) (a!2 (<= (* (* 2 v) (- (+ u 1) c_v)) (+ u (* 2 v))))) (and (<= u (* (* 2 v) c_1)) (<= (* (* 2 v) c_1) (+ u (* 2 v))) a!1 a!2))
; expected: unsat (no counterexample: the claim holds)
(set-logic ALL)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun c_1 () Int)
(declare-fun yup_first_before () Int)
(declare-fun yup_first_at () Int)
(declare-fun p_odd () Bool)
(declare-fun c_v () Int)
(declare-fun yup_last_before () Int)
(declare-fun yup_last_at () Int)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= v 1))
(assert
 (>= c_1 1))
(assert
 (<= c_1 u))
(assert
 (let ((?x22 (+ (* (* 2 (- c_1 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x24 (* ?x23 yup_first_before)))
 (<= ?x24 ?x22)))))
(assert
 (let ((?x22 (+ (* (* 2 (- c_1 1)) v) u)))
 (< ?x22 (+ (* (* 2 u) yup_first_before) (* 2 u)))))
(assert
 (let ((?x37 (* 2 c_1)))
 (let ((?x38 (* ?x37 v)))
 (let ((?x39 (+ ?x38 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x40 (* ?x23 yup_first_at)))
 (<= ?x40 ?x39)))))))
(assert
 (let ((?x37 (* 2 c_1)))
 (let ((?x38 (* ?x37 v)))
 (let ((?x39 (+ ?x38 u)))
 (< ?x39 (+ (* (* 2 u) yup_first_at) (* 2 u)))))))
(assert
 (let ((?x29 (- yup_first_before 1)))
 (let ((?x22 (+ (* (* 2 (- c_1 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x24 (* ?x23 yup_first_before)))
 (let ((?x35 (ite (and (= ?x24 ?x22) (not (xor p_odd (= (mod ?x29 2) 1)))) ?x29 yup_first_before)))
 (= ?x35 (- 1 1))))))))
(assert
 (let ((?x45 (- yup_first_at 1)))
 (let ((?x37 (* 2 c_1)))
 (let ((?x38 (* ?x37 v)))
 (let ((?x39 (+ ?x38 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x40 (* ?x23 yup_first_at)))
 (let ((?x51 (ite (and (= ?x40 ?x39) (not (xor p_odd (= (mod ?x45 2) 1)))) ?x45 yup_first_at)))
 (= 1 ?x51)))))))))
(assert
 (>= c_v 1))
(assert
 (<= c_v u))
(assert
 (let ((?x61 (+ (* (* 2 (- c_v 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x62 (* ?x23 yup_last_before)))
 (<= ?x62 ?x61)))))
(assert
 (let ((?x61 (+ (* (* 2 (- c_v 1)) v) u)))
 (< ?x61 (+ (* (* 2 u) yup_last_before) (* 2 u)))))
(assert
 (let ((?x75 (* 2 c_v)))
 (let ((?x76 (* ?x75 v)))
 (let ((?x77 (+ ?x76 u)))
 (let ((?x23 (* 2 u)))
 (let ((?x78 (* ?x23 yup_last_at)))
 (<= ?x78 ?x77)))))))
(assert
 (let ((?x75 (* 2 c_v)))
 (let ((?x76 (* ?x75 v)))
 (let ((?x77 (+ ?x76 u)))
 (< ?x77 (+ (* (* 2 u) yup_last_at) (* 2 u)))))))
(assert
 (let ((?x67 (- yup_last_before 1)))
 (let ((?x61 (+ (* (* 2 (- c_v 1)) v) u)))
 (let ((?x23 (* 2 u)))
 (let ((?x62 (* ?x23 yup_last_before)))
 (let ((?x73 (ite (and (= ?x62 ?x61) (not (xor p_odd (= (mod ?x67 2) 1)))) ?x67 yup_last_before)))
 (= ?x73 (- v 1))))))))
(assert
 (let ((?x83 (- yup_last_at 1)))
 (let (($x84 (and (= (* (* 2 u) yup_last_at) (+ (* (* 2 c_v) v) u)) (not (xor p_odd (= (mod ?x83 2) 1))))))
 (= (ite $x84 ?x83 yup_last_at) v))))
(assert
 (let ((?x97 (* 2 v)))
(let ((?x100 (+ u ?x97)))
(let ((?x96 (- (+ u 1) c_v)))
(let ((?x103 (* ?x97 ?x96)))
(let (($x107 (and (and (<= u (* ?x97 c_1)) (<= (* ?x97 c_1) ?x100)) (and (<= u ?x103) (<= ?x103 ?x100)))))
(not $x107)))))))
(check-sat)
