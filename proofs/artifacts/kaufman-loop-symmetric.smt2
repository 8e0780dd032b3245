; voxline lemma kaufman-loop-symmetric (5a Kaufman step)
; claim: symmetric policy: reference.kaufman.first_err gives invariant (I) at j = 1; after the last step y = Y(u) = v (the walk ends on q_k); a driving axis has Y(j) = j and a constant axis Y(j) = 0 (the axes _walk moves without a decision)
; formula: (first_err(2v, u), 0) satisfies (I) at j = 1, Y(0) = 0; Y(u) = v; v = u => Y(j) = j; v = 0 => Y(j) = 0
; bound: unbounded
; world coordinates: _walk: the driving axes step by s at every j, the constant axes stay, the minor axes run step() from first_err; with kaufman-step-* this is the loop's induction on j, for every length.
; ties to: code: voxline.reference.kaufman.first_err on z3 terms, against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (= (* (* 2 u) yup_zero) (+ (* (* 2 0) v) u))) (a!2 (ite (< (* 2 0) u) true (ite (> (* 2 0) u) false (not reflected)))) (a!3 (= (* (* 2 u) yup_last) (+ (* (* 2 u) v) u))) (a!4 (ite (< (* 2 u) u) true (ite (> (* 2 u) u) false (not reflected)))) (a!5 (= (* (* 2 u) yup_j) (+ (* (* 2 j) v) u))) (a!6 (ite (< (* 2 j) u) true (ite (> (* 2 j) u) false (not reflected))))) (let ((a!7 (=> (= v u) (= (ite (and a!5 a!6) (- yup_j 1) yup_j) j))) (a!8 (=> (= v 0) (= (ite (and a!5 a!6) (- yup_j 1) yup_j) 0)))) (and (= (ite (and a!1 a!2) (- yup_zero 1) yup_zero) 0) (= (- (* 2 v) u) (- (* 2 v) (* 1 u))) (= (ite (and a!3 a!4) (- yup_last 1) yup_last) v) a!7 a!8)))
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
 (let ((?x33 (+ (* (* 2 u) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x34 (* ?x16 yup_last)))
 (<= ?x34 ?x33)))))
(assert
 (let ((?x33 (+ (* (* 2 u) v) u)))
 (< ?x33 (+ (* (* 2 u) yup_last) (* 2 u)))))
(assert
 (let ((?x49 (+ (* (* 2 j) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x50 (* ?x16 yup_j)))
 (<= ?x50 ?x49)))))
(assert
 (let ((?x49 (+ (* (* 2 j) v) u)))
 (< ?x49 (+ (* (* 2 u) yup_j) (* 2 u)))))
(assert
 (let (($x59 (ite (< (* 2 j) u) true (ite (> (* 2 j) u) false (not reflected)))))
(let (($x55 (and (= (* (* 2 u) yup_j) (+ (* (* 2 j) v) u)) $x59)))
(let ((?x61 (ite $x55 (- yup_j 1) yup_j)))
(let (($x73 (= v 0)))
(let (($x43 (ite (< (* 2 u) u) true (ite (> (* 2 u) u) false (not reflected)))))
(let (($x39 (and (= (* (* 2 u) yup_last) (+ (* (* 2 u) v) u)) $x43)))
(let ((?x45 (ite $x39 (- yup_last 1) yup_last)))
(let (($x28 (ite (< (* 2 0) u) true (ite (> (* 2 0) u) false (not reflected)))))
(let (($x23 (and (= (* (* 2 u) yup_zero) (+ (* (* 2 0) v) u)) $x28)))
(let ((?x30 (ite $x23 (- yup_zero 1) yup_zero)))
(let (($x68 (and (= ?x30 0) (= (- (* 2 v) u) (- (* 2 v) (* 1 u))))))
(let (($x76 (and $x68 (= ?x45 v) (=> (= v u) (= ?x61 j)) (=> $x73 (= ?x61 0)))))
(not $x76))))))))))))))
(check-sat)
