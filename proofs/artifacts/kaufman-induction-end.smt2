; voxline lemma kaufman-induction-end (5a Kaufman step)
; claim: end policy: the three premises of the induction on j over reference.kaufman._walk's loop, for one minor axis from any p_k: first_err gives the loop-head invariant H(1); the loop body advance takes H(j) to H(j+1) for 1 <= j <= u (so the coordinate yielded at step j is the spec's); H(u+1) puts the coordinate on q_k
; formula: H(j): y = Y(j-1), err = 2jv - (2y+1)u, coordinate = p_k + s*y. H(1) for (p_k, first_err(2v, u), 0); 1 <= j <= u, H(j) => H(j+1) for advance(j, ...); H(u+1) => coordinate = p_k + s*v
; bound: unbounded
; world coordinates: World coordinates on the axis itself (p_k any integer, s = -1 when reflected); _walk runs advance on every minor axis, and each axis's state depends on that axis only, so the voxel is the tuple of the axes' coordinates.
; ties to: code: voxline.reference.kaufman.advance (with step and tie_up) and first_err evaluated on z3 terms, against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (= (* (* 2 u) yup_initial) (+ (* 2 (- 1 1) v) u))) (a!2 (- (* 2 1 v) (* (+ (* 2 0) 1) u))) (a!3 (= (* (* 2 u) yup_before) (+ (* 2 (- j 1) v) u))) (a!4 (- (* 2 j v) (* (+ (* 2 y) 1) u))) (a!6 (ite (> err 0) true (ite (= err 0) true false))) (a!7 (+ (* 2 (- (+ j 1) 1) v) u)) (a!15 (+ (* 2 (- (+ u 1) 1) v) u)) (a!17 (- (* 2 (+ u 1) v) (* (+ (* 2 y_end) 1) u)))) (let ((a!5 (and (>= j 1) (<= j u) (= y (ite (and a!3 false) (- yup_before 1) yup_before)) (= err a!4) (= coordinate (ite reflected (- p_k y) (+ p_k y))))) (a!8 (and (= (* (* 2 u) yup_after) a!7) false)) (a!9 (ite a!6 (+ err (- (* 2 v) (* 2 u))) (+ err (* 2 v)))) (a!10 (+ (* 2 (ite a!6 (+ y 1) y)) 1)) (a!12 (ite (= (ite a!6 (+ y 1) y) y) coordinate (+ coordinate (ite reflected (- 1) 1)))) (a!13 (ite reflected (- p_k (ite a!6 (+ y 1) y)) (+ p_k (ite a!6 (+ y 1) y)))) (a!16 (and (= (* (* 2 u) yup_exit) a!15) false))) (let ((a!11 (= a!9 (- (* 2 (+ j 1) v) (* a!10 u)))) (a!18 (and (= y_end (ite a!16 (- yup_exit 1) yup_exit)) (= err_end a!17) (= coordinate_end (ite reflected (- p_k y_end) (+ p_k y_end)))))) (let ((a!14 (and (= (ite a!6 (+ y 1) y) (ite a!8 (- yup_after 1) yup_after)) a!11 (= a!12 a!13))) (a!19 (=> a!18 (= coordinate_end (ite reflected (- p_k v) (+ p_k v)))))) (and (= 0 (ite (and a!1 false) (- yup_initial 1) yup_initial)) (= (- (* 2 v) u) a!2) (= p_k (ite reflected (- p_k 0) (+ p_k 0))) (=> a!5 a!14) a!19)))))
; expected: unsat (no counterexample: the claim holds)
(set-logic QF_NIA)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () Int)
(declare-fun v () Int)
(declare-fun yup_initial () Int)
(declare-fun j () Int)
(declare-fun yup_before () Int)
(declare-fun yup_after () Int)
(declare-fun yup_exit () Int)
(declare-fun p_k () Int)
(declare-fun reflected () Bool)
(declare-fun coordinate_end () Int)
(declare-fun y_end () Int)
(declare-fun err_end () Int)
(declare-fun y () Int)
(declare-fun err () Int)
(declare-fun coordinate () Int)
(assert
 (>= u 1))
(assert
 (>= v 0))
(assert
 (<= v u))
(assert
 (let ((?x24 (+ (* (* 2 (- 1 1)) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x25 (* ?x16 yup_initial)))
 (<= ?x25 ?x24)))))
(assert
 (let ((?x24 (+ (* (* 2 (- 1 1)) v) u)))
 (< ?x24 (+ (* (* 2 u) yup_initial) (* 2 u)))))
(assert
 (let ((?x54 (+ (* (* 2 (- j 1)) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x55 (* ?x16 yup_before)))
 (<= ?x55 ?x54)))))
(assert
 (let ((?x54 (+ (* (* 2 (- j 1)) v) u)))
 (< ?x54 (+ (* (* 2 u) yup_before) (* 2 u)))))
(assert
 (let ((?x93 (+ (* (* 2 (- (+ j 1) 1)) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x94 (* ?x16 yup_after)))
 (<= ?x94 ?x93)))))
(assert
 (let ((?x93 (+ (* (* 2 (- (+ j 1) 1)) v) u)))
 (< ?x93 (+ (* (* 2 u) yup_after) (* 2 u)))))
(assert
 (let ((?x123 (+ (* (* 2 (- (+ u 1) 1)) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x124 (* ?x16 yup_exit)))
 (<= ?x124 ?x123)))))
(assert
 (let ((?x123 (+ (* (* 2 (- (+ u 1) 1)) v) u)))
 (< ?x123 (+ (* (* 2 u) yup_exit) (* 2 u)))))
(assert
 (let (($x143 (= coordinate_end (ite reflected (- p_k y_end) (+ p_k y_end)))))
(let ((?x141 (- (* (* 2 (+ u 1)) v) (* (+ (* 2 y_end) 1) u))))
(let ((?x123 (+ (* (* 2 (- (+ u 1) 1)) v) u)))
(let ((?x16 (* 2 u)))
(let ((?x124 (* ?x16 yup_exit)))
(let (($x135 (= y_end (ite (and (= ?x124 ?x123) false) (- yup_exit 1) yup_exit))))
(let (($x153 (=> (and $x135 (= err_end ?x141) $x143) (= coordinate_end (ite reflected (- p_k v) (+ p_k v))))))
(let (($x82 (ite (> err 0) true (ite (= err 0) true false))))
(let ((?x87 (ite $x82 (+ y 1) y)))
(let ((?x90 (ite (= ?x87 y) coordinate (+ coordinate (ite reflected (- 1) 1)))))
(let ((?x111 (- (* (* 2 (+ j 1)) v) (* (+ (* 2 ?x87) 1) u))))
(let (($x112 (= (ite $x82 (+ err (- (* 2 v) ?x16)) (+ err (* 2 v))) ?x111)))
(let ((?x93 (+ (* (* 2 (- (+ j 1) 1)) v) u)))
(let ((?x94 (* ?x16 yup_after)))
(let (($x105 (= ?x87 (ite (and (= ?x94 ?x93) false) (- yup_after 1) yup_after))))
(let (($x114 (and $x105 $x112 (= ?x90 (ite reflected (- p_k ?x87) (+ p_k ?x87))))))
(let (($x73 (= err (- (* (* 2 j) v) (* (+ (* 2 y) 1) u)))))
(let (($x60 (and (= (* ?x16 yup_before) (+ (* (* 2 (- j 1)) v) u)) false)))
(let (($x75 (and (= y (ite $x60 (- yup_before 1) yup_before)) $x73 (= coordinate (ite reflected (- p_k y) (+ p_k y))))))
(let (($x145 (>= j 1)))
(let (($x43 (= (- (* 2 v) u) (- (* (* 2 1) v) (* (+ (* 2 0) 1) u)))))
(let ((?x24 (+ (* (* 2 (- 1 1)) v) u)))
(let ((?x25 (* ?x16 yup_initial)))
(let (($x36 (= 0 (ite (and (= ?x25 ?x24) false) (- yup_initial 1) yup_initial))))
(let (($x45 (and $x36 $x43 (= p_k (ite reflected (- p_k 0) (+ p_k 0))))))
(let (($x154 (and $x45 (=> (and $x145 (<= j u) $x75) $x114) $x153)))
(not $x154))))))))))))))))))))))))))))
(check-sat)
