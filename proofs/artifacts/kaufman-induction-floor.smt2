; voxline lemma kaufman-induction-floor (5a Kaufman step)
; claim: floor policy: the three premises of the induction on j over reference.kaufman._walk's loop, for one minor axis from any p_k: first_err gives the loop-head invariant H(1); the loop body advance takes H(j) to H(j+1) for 1 <= j <= u (so the coordinate yielded at step j is the spec's); H(u+1) puts the coordinate on q_k
; formula: H(j): y = Y(j-1), err = 2jv - (2y+1)u, coordinate = p_k + s*y. H(1) for (p_k, first_err(2v, u), 0); 1 <= j <= u, H(j) => H(j+1) for advance(j, ...); H(u+1) => coordinate = p_k + s*v
; bound: unbounded
; world coordinates: World coordinates on the axis itself (p_k any integer, s = -1 when reflected); _walk runs advance on every minor axis, and each axis's state depends on that axis only, so the voxel is the tuple of the axes' coordinates.
; ties to: code: voxline.reference.kaufman.advance (with step and tie_up) and first_err evaluated on z3 terms, against the spec, through the frame: voxline.proofs.model.frame_y, proved equal to the spec's own functions (voxline.spec.line.numerator, rounded) by frame-is-spec-<policy>
; goal (the last assertion is its negation): (let ((a!1 (= (* (* 2 u) yup_initial) (+ (* 2 (- 1 1) v) u))) (a!3 (- (* 2 1 v) (* (+ (* 2 0) 1) u))) (a!4 (= (* (* 2 u) yup_before) (+ (* 2 (- j 1) v) u))) (a!6 (- (* 2 j v) (* (+ (* 2 y) 1) u))) (a!8 (ite (> err 0) true (ite (= err 0) (< (ite reflected (- 1) 1) 0) false))) (a!9 (+ (* 2 (- (+ j 1) 1) v) u)) (a!17 (+ (* 2 (- (+ u 1) 1) v) u)) (a!19 (- (* 2 (+ u 1) v) (* (+ (* 2 y_end) 1) u)))) (let ((a!2 (= 0 (ite (and a!1 (not reflected)) (- yup_initial 1) yup_initial))) (a!5 (= y (ite (and a!4 (not reflected)) (- yup_before 1) yup_before))) (a!10 (and (= (* (* 2 u) yup_after) a!9) (not reflected))) (a!11 (ite a!8 (+ err (- (* 2 v) (* 2 u))) (+ err (* 2 v)))) (a!12 (+ (* 2 (ite a!8 (+ y 1) y)) 1)) (a!14 (ite (= (ite a!8 (+ y 1) y) y) coordinate (+ coordinate (ite reflected (- 1) 1)))) (a!15 (ite reflected (- p_k (ite a!8 (+ y 1) y)) (+ p_k (ite a!8 (+ y 1) y)))) (a!18 (and (= (* (* 2 u) yup_exit) a!17) (not reflected)))) (let ((a!7 (and (>= j 1) (<= j u) a!5 (= err a!6) (= coordinate (ite reflected (- p_k y) (+ p_k y))))) (a!13 (= a!11 (- (* 2 (+ j 1) v) (* a!12 u)))) (a!20 (and (= y_end (ite a!18 (- yup_exit 1) yup_exit)) (= err_end a!19) (= coordinate_end (ite reflected (- p_k y_end) (+ p_k y_end)))))) (let ((a!16 (and (= (ite a!8 (+ y 1) y) (ite a!10 (- yup_after 1) yup_after)) a!13 (= a!14 a!15))) (a!21 (=> a!20 (= coordinate_end (ite reflected (- p_k v) (+ p_k v)))))) (and a!2 (= (- (* 2 v) u) a!3) (= p_k (ite reflected (- p_k 0) (+ p_k 0))) (=> a!7 a!16) a!21)))))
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
 (let ((?x55 (+ (* (* 2 (- j 1)) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x56 (* ?x16 yup_before)))
 (<= ?x56 ?x55)))))
(assert
 (let ((?x55 (+ (* (* 2 (- j 1)) v) u)))
 (< ?x55 (+ (* (* 2 u) yup_before) (* 2 u)))))
(assert
 (let ((?x95 (+ (* (* 2 (- (+ j 1) 1)) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x96 (* ?x16 yup_after)))
 (<= ?x96 ?x95)))))
(assert
 (let ((?x95 (+ (* (* 2 (- (+ j 1) 1)) v) u)))
 (< ?x95 (+ (* (* 2 u) yup_after) (* 2 u)))))
(assert
 (let ((?x125 (+ (* (* 2 (- (+ u 1) 1)) v) u)))
 (let ((?x16 (* 2 u)))
 (let ((?x126 (* ?x16 yup_exit)))
 (<= ?x126 ?x125)))))
(assert
 (let ((?x125 (+ (* (* 2 (- (+ u 1) 1)) v) u)))
 (< ?x125 (+ (* (* 2 u) yup_exit) (* 2 u)))))
(assert
 (let (($x145 (= coordinate_end (ite reflected (- p_k y_end) (+ p_k y_end)))))
(let ((?x143 (- (* (* 2 (+ u 1)) v) (* (+ (* 2 y_end) 1) u))))
(let (($x31 (not reflected)))
(let ((?x125 (+ (* (* 2 (- (+ u 1) 1)) v) u)))
(let ((?x16 (* 2 u)))
(let ((?x126 (* ?x16 yup_exit)))
(let (($x137 (= y_end (ite (and (= ?x126 ?x125) $x31) (- yup_exit 1) yup_exit))))
(let (($x155 (=> (and $x137 (= err_end ?x143) $x145) (= coordinate_end (ite reflected (- p_k v) (+ p_k v))))))
(let (($x84 (ite (> err 0) true (ite (= err 0) (< (ite reflected (- 1) 1) 0) false))))
(let ((?x89 (ite $x84 (+ y 1) y)))
(let ((?x92 (ite (= ?x89 y) coordinate (+ coordinate (ite reflected (- 1) 1)))))
(let ((?x113 (- (* (* 2 (+ j 1)) v) (* (+ (* 2 ?x89) 1) u))))
(let (($x114 (= (ite $x84 (+ err (- (* 2 v) ?x16)) (+ err (* 2 v))) ?x113)))
(let ((?x95 (+ (* (* 2 (- (+ j 1) 1)) v) u)))
(let ((?x96 (* ?x16 yup_after)))
(let (($x107 (= ?x89 (ite (and (= ?x96 ?x95) $x31) (- yup_after 1) yup_after))))
(let (($x116 (and $x107 $x114 (= ?x92 (ite reflected (- p_k ?x89) (+ p_k ?x89))))))
(let (($x74 (= err (- (* (* 2 j) v) (* (+ (* 2 y) 1) u)))))
(let (($x61 (and (= (* ?x16 yup_before) (+ (* (* 2 (- j 1)) v) u)) $x31)))
(let (($x76 (and (= y (ite $x61 (- yup_before 1) yup_before)) $x74 (= coordinate (ite reflected (- p_k y) (+ p_k y))))))
(let (($x147 (>= j 1)))
(let (($x44 (= (- (* 2 v) u) (- (* (* 2 1) v) (* (+ (* 2 0) 1) u)))))
(let ((?x24 (+ (* (* 2 (- 1 1)) v) u)))
(let ((?x25 (* ?x16 yup_initial)))
(let (($x37 (= 0 (ite (and (= ?x25 ?x24) $x31) (- yup_initial 1) yup_initial))))
(let (($x46 (and $x37 $x44 (= p_k (ite reflected (- p_k 0) (+ p_k 0))))))
(let (($x156 (and $x46 (=> (and $x147 (<= j u) $x76) $x116) $x155)))
(not $x156)))))))))))))))))))))))))))))
(check-sat)
