; voxline lemma reversal-ceil (2 reversal)
; the cvc5 formulation (candidate) of reversal-ceil.smt2: yup_backward is given as mirror_yup(yup_forward) = (tie ? v + 1 - yup_forward : v - yup_forward) and its division inequalities move into the claim (cvc5 answers unknown on the original, with both quotients free)
; why it is the same claim: the original query with a division supplied as a candidate quotient whose definition is part of the claim; Euclidean division is unique (divmod-unique), so the candidate is the quotient the original query leaves free
; claim: ceil policy: the line from q to p is the line from p to q reversed
; formula: forall u, v, i, reflected, p_odd: Y_ceil(i) + Y'_ceil(u-i) = v (Y' on the reversed axis: reflected' = not reflected, p_odd' = p_odd xor v odd)
; bound: unbounded
; world coordinates: Per axis the forward value is p_k + s*Y(i) and the reverse value at n-i is q_k - s*Y'(n-i) = p_k + s*(v - Y'(n-i)); equal iff Y(i) + Y'(n-i) == v. Every coordinate is rounded on its own with the same n, so the voxels are equal.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (<= (* (* 2 u) yup_backward) (+ (* 2 (- u i) v) u))) (a!2 (< (+ (* 2 (- u i) v) u) (+ (* (* 2 u) yup_backward) (* 2 u)))) (a!3 (and (= (* (* 2 u) yup_forward) (+ (* 2 i v) u)) reflected)) (a!4 (= (* (* 2 u) yup_backward) (+ (* 2 (- u i) v) u)))) (let ((a!5 (+ (ite a!3 (- yup_forward 1) yup_forward) (ite (and a!4 (not reflected)) (- yup_backward 1) yup_backward)))) (and a!1 a!2 (= a!5 v))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun yup_forward () Int)
(declare-fun yup_backward () Int)
(declare-fun reflected () Bool)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= i 0))
(assert
 (<= i u))
(assert
 (let ((?x19 (+ (* (* 2 i) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x21 (* ?x20 yup_forward)))
 (<= ?x21 ?x19)))))
(assert
 (let ((?x19 (+ (* (* 2 i) v) u)))
 (< ?x19 (+ (* (* 2 u) yup_forward) (* 2 u)))))
(assert
 (let ((?x19 (+ (* (* 2 i) v) u)))
 (let ((?x20 (* 2 u)))
 (let ((?x21 (* ?x20 yup_forward)))
 (let (($x25 (= ?x21 ?x19)))
 (= yup_backward (ite $x25 (- (+ v 1) yup_forward) (- v yup_forward))))))))
(assert
 (let (($x9 (not reflected)))
(let ((?x39 (+ (* (* 2 (- u i)) v) u)))
(let ((?x20 (* 2 u)))
(let ((?x36 (* ?x20 yup_backward)))
(let ((?x43 (ite (and (= ?x36 ?x39) $x9) (- yup_backward 1) yup_backward)))
(let ((?x19 (+ (* (* 2 i) v) u)))
(let ((?x21 (* ?x20 yup_forward)))
(let (($x25 (= ?x21 ?x19)))
(let ((?x28 (ite (and $x25 reflected) (- yup_forward 1) yup_forward)))
(let (($x55 (and (<= ?x36 ?x39) (< ?x39 (+ ?x36 ?x20)) (= (+ ?x28 ?x43) v))))
(not $x55))))))))))))
(check-sat)
