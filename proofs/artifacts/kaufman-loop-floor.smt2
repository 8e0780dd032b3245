; voxline lemma kaufman-loop-floor (5a Kaufman step)
; claim: floor policy: reference.kaufman.first_err gives invariant (I) at j = 1; after the last step y = Y(u) = v (the walk ends on q_k); a driving axis has Y(j) = j and a constant axis Y(j) = 0 (the axes _walk moves without a decision)
; formula: (first_err(2v, u), 0) satisfies (I) at j = 1, Y(0) = 0; Y(u) = v; v = u => Y(j) = j; v = 0 => Y(j) = 0
; bound: unbounded
; world coordinates: _walk: the driving axes step by s at every j, the constant axes stay, the minor axes run step() from first_err; with kaufman-step-* this is the loop's induction on j, for every length.
; ties to: code: voxline.reference.kaufman.first_err on z3 terms, against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (and (= (* (* 2 u) yup_zero) (+ (* 2 0 v) u)) (not reflected))) (a!2 (= (* (* 2 u) yup_last) (+ (* (* 2 u) v) u))) (a!4 (and (= (* (* 2 u) yup_j) (+ (* 2 j v) u)) (not reflected)))) (let ((a!3 (= (ite (and a!2 (not reflected)) (- yup_last 1) yup_last) v)) (a!5 (=> (= v u) (= (ite a!4 (- yup_j 1) yup_j) j))) (a!6 (=> (= v 0) (= (ite a!4 (- yup_j 1) yup_j) 0)))) (and (= (ite a!1 (- yup_zero 1) yup_zero) 0) (= (- (* 2 v) u) (- (* 2 v) (* 1 u))) a!3 a!5 a!6)))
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
(declare-fun reflected () Bool)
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
 (let ((?x29 (+ (* (* 2 u) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x30 (* ?x16 yup_last)))
 (<= ?x30 ?x29)))))
(assert
 (let ((?x29 (+ (* (* 2 u) v) u)))
 (< ?x29 (+ (* (* 2 u) yup_last) (* 2 u)))))
(assert
 (let ((?x41 (+ (* (* 2 j) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x42 (* ?x16 yup_j)))
 (<= ?x42 ?x41)))))
(assert
 (let ((?x41 (+ (* (* 2 j) v) u)))
 (< ?x41 (+ (* (* 2 u) yup_j) (* 2 u)))))
(assert
 (let (($x24 (not reflected)))
(let (($x47 (and (= (* (* 2 u) yup_j) (+ (* (* 2 j) v) u)) $x24)))
(let ((?x49 (ite $x47 (- yup_j 1) yup_j)))
(let (($x61 (= v 0)))
(let (($x35 (and (= (* (* 2 u) yup_last) (+ (* (* 2 u) v) u)) $x24)))
(let ((?x37 (ite $x35 (- yup_last 1) yup_last)))
(let (($x23 (and (= (* (* 2 u) yup_zero) (+ (* (* 2 0) v) u)) $x24)))
(let ((?x26 (ite $x23 (- yup_zero 1) yup_zero)))
(let (($x56 (and (= ?x26 0) (= (- (* 2 v) u) (- (* 2 v) (* 1 u))))))
(let (($x64 (and $x56 (= ?x37 v) (=> (= v u) (= ?x49 j)) (=> $x61 (= ?x49 0)))))
(not $x64))))))))))))
(check-sat)
