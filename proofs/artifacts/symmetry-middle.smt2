; voxline lemma symmetry-middle (1 central symmetry)
; claim: symmetric policy: at 2i == u, Y(i) is floor(v/2) on an unreflected axis and ceil(v/2) on a reflected one (the world's lower integer)
; formula: forall u = 2i >= 1, 0 <= v <= u: Y(i) = (reflected ? ceil(v/2) : floor(v/2))
; bound: unbounded
; world coordinates: Reflected means s = -1: world value p - Y, so ceil(v/2) in the frame is the lower world integer, as the spec's rule for 2i == n demands.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (= (* 2 u yup_i) (+ (* (* 2 i) v) u))) (a!2 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected))))) (= (ite (and a!1 a!2) (- yup_i 1) yup_i) (ite reflected (div (+ v 1) 2) (div v 2))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun yup_i () Int)
(declare-fun reflected () Bool)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (let ((?x12 (* 2 i)))
 (= ?x12 u)))
(assert
 (let ((?x14 (+ (* (* 2 i) v) u)))
 (let ((?x15 (* 2 u)))
 (let ((?x16 (* ?x15 yup_i)))
 (<= ?x16 ?x14)))))
(assert
 (let ((?x14 (+ (* (* 2 i) v) u)))
 (< ?x14 (+ (* (* 2 u) yup_i) (* 2 u)))))
(assert
 (let (($x27 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected)))))
(let (($x22 (and (= (* (* 2 u) yup_i) (+ (* (* 2 i) v) u)) $x27)))
(let ((?x29 (ite $x22 (- yup_i 1) yup_i)))
(let (($x39 (= ?x29 (ite reflected (div (+ v 1) 2) (div v 2)))))
(not $x39))))))
(check-sat)
