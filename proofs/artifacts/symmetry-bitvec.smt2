; voxline lemma symmetry-bitvec (1 central symmetry)
; claim: symmetric policy: Y(i) + Y(u-i) == v for 2i != u, every u <= N, decided in unsigned bit-vectors wide enough not to overflow (a second decision procedure)
; formula: forall 1 <= u <= N, 0 <= v <= u, 0 <= i <= u, 2i != u: Y(i) + Y(u-i) = v
; bound: u <= 31
; world coordinates: as for the lemma symmetry
; ties to: model: voxline.proofs.model.spec_y (tested against voxline.spec)
; expected: unsat (no counterexample: the claim holds)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun u () (_ BitVec 13))
(declare-fun v () (_ BitVec 13))
(declare-fun i () (_ BitVec 13))
(declare-fun yup_i () (_ BitVec 13))
(declare-fun yup_mirror () (_ BitVec 13))
(declare-fun reflected () Bool)
(assert
 (bvule (_ bv1 13) u))
(assert
 (bvule u (_ bv31 13)))
(assert
 (bvule v u))
(assert
 (bvule i u))
(assert
 (let ((?x11 (bvmul (_ bv2 13) i)))
 (and (distinct ?x11 u) true)))
(assert
 (let ((?x13 (bvadd (bvmul (bvmul (_ bv2 13) i) v) u)))
 (let ((?x14 (bvmul (_ bv2 13) u)))
 (let ((?x15 (bvmul ?x14 yup_i)))
 (bvule ?x15 ?x13)))))
(assert
 (let ((?x13 (bvadd (bvmul (bvmul (_ bv2 13) i) v) u)))
 (bvult ?x13 (bvadd (bvmul (bvmul (_ bv2 13) u) yup_i) (bvmul (_ bv2 13) u)))))
(assert
 (bvule yup_i v))
(assert
 (let ((?x34 (bvadd (bvmul (bvmul (_ bv2 13) (bvsub u i)) v) u)))
 (let ((?x14 (bvmul (_ bv2 13) u)))
 (let ((?x35 (bvmul ?x14 yup_mirror)))
 (bvule ?x35 ?x34)))))
(assert
 (let ((?x34 (bvadd (bvmul (bvmul (_ bv2 13) (bvsub u i)) v) u)))
 (bvult ?x34 (bvadd (bvmul (bvmul (_ bv2 13) u) yup_mirror) (bvmul (_ bv2 13) u)))))
(assert
 (bvule yup_mirror v))
(assert
 (let (($x23 (not reflected)))
(let (($x44 (ite (bvult (bvmul (_ bv2 13) (bvsub u i)) u) true (ite (bvugt (bvmul (_ bv2 13) (bvsub u i)) u) false $x23))))
(let ((?x34 (bvadd (bvmul (bvmul (_ bv2 13) (bvsub u i)) v) u)))
(let ((?x14 (bvmul (_ bv2 13) u)))
(let ((?x35 (bvmul ?x14 yup_mirror)))
(let ((?x47 (ite (and (= ?x35 ?x34) $x44) (bvsub yup_mirror (_ bv1 13)) yup_mirror)))
(let (($x25 (ite (bvult (bvmul (_ bv2 13) i) u) true (ite (bvugt (bvmul (_ bv2 13) i) u) false $x23))))
(let (($x26 (and (= (bvmul ?x14 yup_i) (bvadd (bvmul (bvmul (_ bv2 13) i) v) u)) $x25)))
(let ((?x29 (ite $x26 (bvsub yup_i (_ bv1 13)) yup_i)))
(not (= (bvadd ?x29 ?x47) v))))))))))))
(check-sat)
