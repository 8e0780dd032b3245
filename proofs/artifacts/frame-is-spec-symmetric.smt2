; voxline lemma frame-is-spec-symmetric (0 frame is spec)
; claim: symmetric policy: the frame transcription frame_y(i) equals the spec's own functions read in the frame, s*(coordinate(a, a + s*v, i, u) - a), for every i
; formula: forall u >= 1, 0 <= v <= u, 0 <= i <= u, reflected, p_odd: frame_y(i) = spec_y(i)
; bound: unbounded
; world coordinates: spec_y reads the world coordinate of the axis from a to a + s*v; translation-* moves a anywhere.
; ties to: spec: voxline.spec.line.numerator and rounded (with nearest and tie_goes_down) evaluated on z3 terms; divmod restated by its definition; against the frame transcription voxline.proofs.model.frame_y
; goal (the last assertion is its negation): (let ((a!1 (<= (ite (< (* 2 i) u) 0 q_k) lower_spec)) (a!4 (= (* 2 u yup_frame) (+ (* (* 2 i) v) u))) (a!5 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected))))) (let ((a!2 (ite (ite (= (* 2 i) u) true a!1) lower_spec (+ lower_spec 1)))) (let ((a!3 (ite (< (* 2 rem_spec) u) lower_spec (ite (> (* 2 rem_spec) u) (+ lower_spec 1) a!2)))) (= (ite reflected (- 0 a!3) (- a!3 0)) (ite (and a!4 a!5) (- yup_frame 1) yup_frame)))))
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
 (let ((?x47 (+ (* (* 2 i) v) u)))
 (let ((?x48 (* 2 u)))
 (let ((?x49 (* ?x48 yup_frame)))
 (<= ?x49 ?x47)))))
(assert
 (let ((?x47 (+ (* (* 2 i) v) u)))
 (< ?x47 (+ (* (* 2 u) yup_frame) (* 2 u)))))
(assert
 (let ((?x24 (* 2 i)))
(let (($x25 (< ?x24 u)))
(let (($x54 (and (= (* (* 2 u) yup_frame) (+ (* ?x24 v) u)) (ite $x25 true (ite (> ?x24 u) false (not reflected))))))
(let ((?x60 (ite $x54 (- yup_frame 1) yup_frame)))
(let ((?x32 (+ lower_spec 1)))
(let ((?x33 (ite (ite (= ?x24 u) true (<= (ite $x25 0 q_k) lower_spec)) lower_spec ?x32)))
(let ((?x37 (ite (< (* 2 rem_spec) u) lower_spec (ite (> (* 2 rem_spec) u) ?x32 ?x33))))
(let ((?x40 (ite reflected (- 0 ?x37) (- ?x37 0))))
(let (($x66 (= ?x40 ?x60)))
(not $x66)))))))))))
(check-sat)
