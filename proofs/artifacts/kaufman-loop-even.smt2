; voxline lemma kaufman-loop-even (5a Kaufman step)
; claim: even policy: reference.kaufman.first_err gives invariant (I) at j = 1; after the last step y = Y(u) = v (the walk ends on q_k); a driving axis has Y(j) = j and a constant axis Y(j) = 0 (the axes _walk moves without a decision)
; formula: (first_err(2v, u), 0) satisfies (I) at j = 1, Y(0) = 0; Y(u) = v; v = u => Y(j) = j; v = 0 => Y(j) = 0
; bound: unbounded
; world coordinates: _walk: the driving axes step by s at every j, the constant axes stay, the minor axes run step() from first_err; with kaufman-step-* this is the loop's induction on j, for every length.
; ties to: code: voxline.reference.kaufman.first_err on z3 terms, against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (xor p_odd (= (mod (- yup_zero 1) 2) 1))) (a!3 (= (* (* 2 u) yup_last) (+ (* (* 2 u) v) u))) (a!4 (xor p_odd (= (mod (- yup_last 1) 2) 1))) (a!6 (xor p_odd (= (mod (- yup_j 1) 2) 1)))) (let ((a!2 (and (= (* (* 2 u) yup_zero) (+ (* 2 0 v) u)) (not a!1))) (a!5 (= (ite (and a!3 (not a!4)) (- yup_last 1) yup_last) v)) (a!7 (and (= (* (* 2 u) yup_j) (+ (* 2 j v) u)) (not a!6)))) (let ((a!8 (=> (= v u) (= (ite a!7 (- yup_j 1) yup_j) j))) (a!9 (=> (= v 0) (= (ite a!7 (- yup_j 1) yup_j) 0)))) (and (= (ite a!2 (- yup_zero 1) yup_zero) 0) (= (- (* 2 v) u) (- (* 2 v) (* 1 u))) a!5 a!8 a!9))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun j () Int)
(declare-fun yup_zero () Int)
(declare-fun yup_last () Int)
(declare-fun yup_j () Int)
(declare-fun p_odd () Bool)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= j 0))
(assert
 (<= j u))
(assert
 (let ((?x15 (+ (* (* 2 0) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x17 (* ?x16 yup_zero)))
 (<= ?x17 ?x15)))))
(assert
 (let ((?x15 (+ (* (* 2 0) v) u)))
 (< ?x15 (+ (* (* 2 u) yup_zero) (* 2 u)))))
(assert
 (let ((?x32 (+ (* (* 2 u) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x33 (* ?x16 yup_last)))
 (<= ?x33 ?x32)))))
(assert
 (let ((?x32 (+ (* (* 2 u) v) u)))
 (< ?x32 (+ (* (* 2 u) yup_last) (* 2 u)))))
(assert
 (let ((?x48 (+ (* (* 2 j) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x49 (* ?x16 yup_j)))
 (<= ?x49 ?x48)))))
(assert
 (let ((?x48 (+ (* (* 2 j) v) u)))
 (< ?x48 (+ (* (* 2 u) yup_j) (* 2 u)))))
(assert
 (let ((?x54 (- yup_j 1)))
(let (($x55 (and (= (* (* 2 u) yup_j) (+ (* (* 2 j) v) u)) (not (xor p_odd (= (mod ?x54 2) 1))))))
(let ((?x60 (ite $x55 ?x54 yup_j)))
(let (($x72 (= v 0)))
(let ((?x38 (- yup_last 1)))
(let (($x39 (and (= (* (* 2 u) yup_last) (+ (* (* 2 u) v) u)) (not (xor p_odd (= (mod ?x38 2) 1))))))
(let ((?x44 (ite $x39 ?x38 yup_last)))
(let ((?x23 (- yup_zero 1)))
(let (($x24 (and (= (* (* 2 u) yup_zero) (+ (* (* 2 0) v) u)) (not (xor p_odd (= (mod ?x23 2) 1))))))
(let ((?x29 (ite $x24 ?x23 yup_zero)))
(let (($x67 (and (= ?x29 0) (= (- (* 2 v) u) (- (* 2 v) (* 1 u))))))
(let (($x75 (and $x67 (= ?x44 v) (=> (= v u) (= ?x60 j)) (=> $x72 (= ?x60 0)))))
(not $x75))))))))))))))
(check-sat)
