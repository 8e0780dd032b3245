; voxline lemma symmetry (1 central symmetry)
; the cvc5 formulation (candidate) of symmetry.smt2: yup_mirror is given as mirror_yup(yup_i) = (tie ? v + 1 - yup_i : v - yup_i) and its division inequalities move into the claim (cvc5 answers unknown on the original, with both quotients free)
; why it is the same claim: the original query with a division supplied as a candidate quotient whose definition is part of the claim; Euclidean division is unique (divmod-unique), so the candidate is the quotient the original query leaves free
; claim: symmetric policy: Y(i) + Y(u-i) == v for every 0 <= i <= u with 2i != u
; formula: forall u >= 1, 0 <= v <= u, 0 <= i <= u, 2i != u: Y(i) + Y(u-i) = v
; bound: unbounded
; world coordinates: World voxel i is p + s*Y(i) per coordinate, s = sign(q - p); Y(i) + Y(n-i) == v gives V_k(i) + V_k(n-i) == p_k + q_k, i.e. V(n-i) = p + q - V(i) on every axis (v = 0 and v = n included), which is the central symmetry of the whole line.
; ties to: spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (+ (* (* 2 (- u i)) v) u)) (a!3 (= (* (* 2 u) yup_i) (+ (* (* 2 i) v) u))) (a!4 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected)))) (a!5 (ite (> (* 2 (- u i)) u) false (not reflected)))) (let ((a!2 (< a!1 (+ (* (* 2 u) yup_mirror) (* 2 u)))) (a!6 (ite (< (* 2 (- u i)) u) true a!5))) (let ((a!7 (and (= (* (* 2 u) yup_mirror) a!1) a!6))) (let ((a!8 (= (+ (ite (and a!3 a!4) (- yup_i 1) yup_i) (ite a!7 (- yup_mirror 1) yup_mirror)) v))) (and (<= (* (* 2 u) yup_mirror) a!1) a!2 a!8)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun i () Int)
(declare-fun yup_i () Int)
(declare-fun yup_mirror () Int)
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
 (let ((?x12 (* 2 i)))
 (and (distinct ?x12 u) true)))
(assert
 (let ((?x14 (+ (* (* 2 i) v) u)))
 (let ((?x15 (* 2 u)))
 (let ((?x16 (* ?x15 yup_i)))
 (<= ?x16 ?x14)))))
(assert
 (let ((?x14 (+ (* (* 2 i) v) u)))
 (< ?x14 (+ (* (* 2 u) yup_i) (* 2 u)))))
(assert
 (let ((?x14 (+ (* (* 2 i) v) u)))
 (let ((?x15 (* 2 u)))
 (let ((?x16 (* ?x15 yup_i)))
 (let (($x20 (= ?x16 ?x14)))
 (= yup_mirror (ite $x20 (- (+ v 1) yup_i) (- v yup_i))))))))
(assert
 (let (($x46 (ite (< (* 2 (- u i)) u) true (ite (> (* 2 (- u i)) u) false (not reflected)))))
(let ((?x40 (+ (* (* 2 (- u i)) v) u)))
(let ((?x15 (* 2 u)))
(let ((?x37 (* ?x15 yup_mirror)))
(let ((?x48 (ite (and (= ?x37 ?x40) $x46) (- yup_mirror 1) yup_mirror)))
(let (($x27 (ite (< (* 2 i) u) true (ite (> (* 2 i) u) false (not reflected)))))
(let ((?x14 (+ (* (* 2 i) v) u)))
(let ((?x16 (* ?x15 yup_i)))
(let (($x20 (= ?x16 ?x14)))
(let ((?x29 (ite (and $x20 $x27) (- yup_i 1) yup_i)))
(let (($x61 (and (<= ?x37 ?x40) (< ?x40 (+ ?x37 ?x15)) (= (+ ?x29 ?x48) v))))
(not $x61)))))))))))))
(check-sat)
