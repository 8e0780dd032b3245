; voxline lemma frame-is-spec-even (0 frame is spec)
; claim: even policy: the frame transcription frame_y(i) equals the spec's own functions read in the frame, s*(coordinate(a, a + s*v, i, u) - a), for every i
; formula: forall u >= 1, 0 <= v <= u, 0 <= i <= u, reflected, p_odd: frame_y(i) = spec_y(i)
; bound: unbounded
; world coordinates: spec_y reads the world coordinate of the axis from a to a + s*v; translation-* moves a anywhere.
; ties to: spec: voxline.spec.line.numerator and rounded (with nearest and tie_goes_down) evaluated on z3 terms; divmod restated by its definition; against the frame transcription voxline.proofs.model.frame_y
; goal (the last assertion is its negation): (let ((a!1 (ite (> (* 2 rem_spec) u) (+ lower_spec 1) (ite (= (mod lower_spec 2) 0) lower_spec (+ lower_spec 1)))) (a!4 (xor p_odd (= (mod (- yup_frame 1) 2) 1)))) (let ((a!2 (- (ite p_odd 1 0) (ite (< (* 2 rem_spec) u) lower_spec a!1))) (a!3 (- (ite (< (* 2 rem_spec) u) lower_spec a!1) (ite p_odd 1 0))) (a!5 (and (= (* 2 u yup_frame) (+ (* 2 i v) u)) (not a!4)))) (= (ite reflected a!2 a!3) (ite a!5 (- yup_frame 1) yup_frame))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun p_odd () Bool)
(declare-fun reflected () Bool)
(declare-fun q_k () Int)
(declare-fun rem_spec () Int)
(declare-fun lower_spec () Int)
(declare-fun yup_frame () Int)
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
 (let ((?x40 (ite reflected (- (ite p_odd 1 0) v) (+ (ite p_odd 1 0) v))))
 (= q_k ?x40)))
(assert
 (let ((?x17 (+ (* (ite p_odd 1 0) u) (* i (- q_k (ite p_odd 1 0))))))
 (= ?x17 (+ (* u lower_spec) rem_spec))))
(assert
 (>= rem_spec 0))
(assert
 (< rem_spec u))
(assert
 (let ((?x45 (+ (* (* 2 i) v) u)))
 (let ((?x46 (* 2 u)))
 (let ((?x47 (* ?x46 yup_frame)))
 (<= ?x47 ?x45)))))
(assert
 (let ((?x45 (+ (* (* 2 i) v) u)))
 (< ?x45 (+ (* (* 2 u) yup_frame) (* 2 u)))))
(assert
 (let ((?x52 (- yup_frame 1)))
(let (($x53 (and (= (* (* 2 u) yup_frame) (+ (* (* 2 i) v) u)) (not (xor p_odd (= (mod ?x52 2) 1))))))
(let ((?x58 (ite $x53 ?x52 yup_frame)))
(let ((?x12 (ite p_odd 1 0)))
(let ((?x29 (+ lower_spec 1)))
(let (($x27 (= (mod lower_spec 2) 0)))
(let ((?x34 (ite (< (* 2 rem_spec) u) lower_spec (ite (> (* 2 rem_spec) u) ?x29 (ite $x27 lower_spec ?x29)))))
(let ((?x37 (ite reflected (- ?x12 ?x34) (- ?x34 ?x12))))
(let (($x64 (= ?x37 ?x58)))
(not $x64)))))))))))
(check-sat)
