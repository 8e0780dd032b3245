; voxline lemma kaufman-loop-end (5a Kaufman step)
; the cvc5 formulation (relogic) of kaufman-loop-end.smt2: the same query, declared in the logic ALL: under QF_NIA cvc5 1.4.2 runs out of its budget on it
; why it is the same claim: the original assertions unchanged; only the declared logic differs (ALL instead of QF_NIA), which changes cvc5's configuration, not the claim
; claim: end policy: reference.kaufman.first_err gives invariant (I) at j = 1; after the last step y = Y(u) = v (the walk ends on q_k); a driving axis has Y(j) = j and a constant axis Y(j) = 0 (the axes _walk moves without a decision)
; formula: (first_err(2v, u), 0) satisfies (I) at j = 1, Y(0) = 0; Y(u) = v; v = u => Y(j) = j; v = 0 => Y(j) = 0
; bound: unbounded
; world coordinates: _walk: the driving axes step by s at every j, the constant axes stay, the minor axes run step() from first_err; with kaufman-step-* this is the loop's induction on j, for every length.
; ties to: code: voxline.reference.kaufman.first_err on z3 terms, against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (and (= (* (* 2 u) yup_zero) (+ (* 2 0 v) u)) false)) (a!2 (= (* (* 2 u) yup_last) (+ (* (* 2 u) v) u))) (a!3 (and (= (* (* 2 u) yup_j) (+ (* 2 j v) u)) false))) (let ((a!4 (=> (= v u) (= (ite a!3 (- yup_j 1) yup_j) j))) (a!5 (=> (= v 0) (= (ite a!3 (- yup_j 1) yup_j) 0)))) (and (= (ite a!1 (- yup_zero 1) yup_zero) 0) (= (- (* 2 v) u) (- (* 2 v) (* 1 u))) (= (ite (and a!2 false) (- yup_last 1) yup_last) v) a!4 a!5)))
; expected: unsat (no counterexample: the claim holds)
(set-logic ALL)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun j () Int)
(declare-fun yup_zero () Int)
(declare-fun yup_last () Int)
(declare-fun yup_j () Int)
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
 (let ((?x28 (+ (* (* 2 u) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x29 (* ?x16 yup_last)))
 (<= ?x29 ?x28)))))
(assert
 (let ((?x28 (+ (* (* 2 u) v) u)))
 (< ?x28 (+ (* (* 2 u) yup_last) (* 2 u)))))
(assert
 (let ((?x40 (+ (* (* 2 j) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x41 (* ?x16 yup_j)))
 (<= ?x41 ?x40)))))
(assert
 (let ((?x40 (+ (* (* 2 j) v) u)))
 (< ?x40 (+ (* (* 2 u) yup_j) (* 2 u)))))
(assert
 (let (($x46 (and (= (* (* 2 u) yup_j) (+ (* (* 2 j) v) u)) false)))
(let ((?x48 (ite $x46 (- yup_j 1) yup_j)))
(let (($x60 (= v 0)))
(let (($x34 (and (= (* (* 2 u) yup_last) (+ (* (* 2 u) v) u)) false)))
(let ((?x36 (ite $x34 (- yup_last 1) yup_last)))
(let (($x23 (and (= (* (* 2 u) yup_zero) (+ (* (* 2 0) v) u)) false)))
(let ((?x25 (ite $x23 (- yup_zero 1) yup_zero)))
(let (($x55 (and (= ?x25 0) (= (- (* 2 v) u) (- (* 2 v) (* 1 u))))))
(let (($x63 (and $x55 (= ?x36 v) (=> (= v u) (= ?x48 j)) (=> $x60 (= ?x48 0)))))
(not $x63)))))))))))
(check-sat)
