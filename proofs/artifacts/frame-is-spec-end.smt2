; voxline lemma frame-is-spec-end (0 frame is spec)
; claim: end policy: the frame transcription frame_y(i) equals the spec's own functions read in the frame, s*(coordinate(a, a + s*v, i, u) - a), for every i
; formula: forall u >= 1, 0 <= v <= u, 0 <= i <= u, reflected, p_odd: frame_y(i) = spec_y(i)
; bound: unbounded
; world coordinates: spec_y reads the world coordinate of the axis from a to a + s*v; translation-* moves a anywhere.
; ties to: spec: voxline.spec.line.numerator and rounded (with nearest and tie_goes_down) evaluated on z3 terms; divmod restated by its definition; against the frame transcription voxline.proofs.model.frame_y
; goal (the last assertion is its negation): (let ((a!1 (ite (< (* 2 rem_spec) u) lower_spec (ite (> (* 2 rem_spec) u) (+ lower_spec 1) (ite (> 0 q_k) lower_spec (+ lower_spec 1))))) (a!2 (and (= (* 2 u yup_frame) (+ (* 2 i v) u)) false))) (= (ite reflected (- 0 a!1) (- a!1 0)) (ite a!2 (- yup_frame 1) yup_frame)))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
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
 (= q_k (ite reflected (- 0 v) (+ 0 v))))
(assert
 (= (+ (* 0 u) (* i (- q_k 0))) (+ (* u lower_spec) rem_spec)))
(assert
 (>= rem_spec 0))
(assert
 (< rem_spec u))
(assert
 (let ((?x43 (+ (* (* 2 i) v) u)))
 (let ((?x44 (* 2 u)))
 (let ((?x45 (* ?x44 yup_frame)))
 (<= ?x45 ?x43)))))
(assert
 (let ((?x43 (+ (* (* 2 i) v) u)))
 (< ?x43 (+ (* (* 2 u) yup_frame) (* 2 u)))))
(assert
 (let (($x50 (and (= (* (* 2 u) yup_frame) (+ (* (* 2 i) v) u)) false)))
(let ((?x52 (ite $x50 (- yup_frame 1) yup_frame)))
(let ((?x27 (+ lower_spec 1)))
(let ((?x31 (ite (> (* 2 rem_spec) u) ?x27 (ite (> 0 q_k) lower_spec ?x27))))
(let ((?x32 (ite (< (* 2 rem_spec) u) lower_spec ?x31)))
(let ((?x35 (ite reflected (- 0 ?x32) (- ?x32 0))))
(let (($x58 (= ?x35 ?x52)))
(not $x58)))))))))
(check-sat)
