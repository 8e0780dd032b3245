; voxline lemma paper-not-nearest (6 paper's algorithm)
; claim: REFUTED (kept as a record): the paper's printed Figure 1 draws the nearest-voxel line; its voxel m = u // v (still y = 0, the first span is S = 0^m 1) is within 1/2 of the exact point, on its own domain
; formula: exists u >= v >= 2, v >= t >= 1, gcd(u,v) = gcd(v,t) = 1: |0 - m*v/u| > 1/2, m = floor(u/v)
; bound: unbounded
; world coordinates: The segment (0,0,0)-(u,v,t) is already in the normalized frame (driving axis x, u >= v >= t >= 0), so the model is a world counterexample as it stands.
; ties to: model of reference.paper's prologue (span 1 = S), against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>; the tests run reference.paper.line and spec.line on the model
; goal (the last assertion is its negation): (let ((a!1 (- (* 2 u 0) (* 2 (div u v) v)))) (and (<= (- u) a!1) (<= a!1 u)))
; expected: sat (a model is a counterexample: the claim is false)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun t () Int)
(declare-fun bezout_b () Int)
(declare-fun bezout_a () Int)
(declare-fun bezout_d () Int)
(declare-fun bezout_c () Int)
(declare-fun yup_m () Int)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (>= v 2))
(assert
 (>= t 1))
(assert
 (<= t v))
(assert
 (= (+ (* bezout_a u) (* bezout_b v)) 1))
(assert
 (= (+ (* bezout_c v) (* bezout_d t)) 1))
(assert
 (let ((?x12 (div u v)))
 (let ((?x31 (* 2 ?x12)))
 (let ((?x32 (* ?x31 v)))
 (let ((?x33 (+ ?x32 u)))
 (let ((?x34 (* 2 u)))
 (let ((?x35 (* ?x34 yup_m)))
 (<= ?x35 ?x33))))))))
(assert
 (let ((?x12 (div u v)))
 (let ((?x31 (* 2 ?x12)))
 (let ((?x32 (* ?x31 v)))
 (let ((?x33 (+ ?x32 u)))
 (< ?x33 (+ (* (* 2 u) yup_m) (* 2 u))))))))
(assert
 (let ((?x12 (div u v)))
(let ((?x31 (* 2 ?x12)))
(let ((?x32 (* ?x31 v)))
(let ((?x50 (- (* (* 2 u) 0) ?x32)))
(let (($x53 (and (<= (- u) ?x50) (<= ?x50 u))))
(not $x53)))))))
(check-sat)
