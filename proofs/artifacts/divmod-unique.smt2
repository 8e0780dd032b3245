; voxline lemma divmod-unique (1w central symmetry, world)
; claim: Euclidean division is unique: n*x + r == n*y + s with 0 <= r, s < n gives x == y and r == s (so a candidate quotient that satisfies the definition is divmod's)
; formula: forall n >= 1, 0 <= r, s < n: n*x + r = n*y + s => x = y and r = s
; bound: unbounded
; world coordinates: Arithmetic only: it links the candidate divisions of the world lemmas to the spec's divmod.
; ties to: arithmetic: the definition of the spec's divmod (voxline.spec.line.coordinate) for n >= 1
; goal (the last assertion is its negation): (and (= x y) (= r s))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun n () Int)
(declare-fun r () Int)
(declare-fun s () Int)
(declare-fun y () Int)
(declare-fun x () Int)
(assert
 (>= n 1))
(assert
 (>= r 0))
(assert
 (< r n))
(assert
 (>= s 0))
(assert
 (< s n))
(assert
 (= (+ (* n x) r) (+ (* n y) s)))
(assert
 (let (($x24 (and (= x y) (= r s))))
(not $x24)))
(check-sat)
