/*
 * voxline.fast: which steps of a line lie in a box, in O(D) exact integer operations.
 *
 * The definition is voxline.spec.clip (the full line's voxels inside the box, in
 * order); fast/clip.py does the same arithmetic, and _raster.c's clip_line() (so
 * _volume.c's too) calls the two functions below. On an
 * axis of e moves from p_k toward q_k (s = +-1), the frame value y of step i is the
 * integer nearest to i*e/n, a tie (i*e/n = Y - 1/2) going up or down by the policy.
 * y is monotone in i, so the steps with lo_k <= p_k + s*y < hi_k are an interval,
 * bounded by change points: the first step whose y reaches u is
 * floor((2u - 1) n / 2e) + 1, or one less at a tie that goes up. The kept steps are
 * the intersection of the D intervals.
 *
 * Included by _native.c (voxline.line's C entry with shape=) and, with
 * VOXLINE_CLIP_STEPS_ONLY (no clip_range), by _raster.c. Needs the policy enum
 * (SYMMETRIC .. EVEN) defined first.
 *
 * Range: the callers pass n <= 2**31 (_native.c: int32 coordinates; _raster.c:
 * |c| < 2**30), and a product ((2u - 1) * n) is formed only for 0 < u <= e <= n, so it
 * is below 2**63 whatever the faces.
 */

/*
 * The contracts in ACSL (proved by `make prove-c`, proofs/c/README.md). `reaches`: the frame
 * value of step i (the integer nearest to i*e/n, a tie i*e/n = u - 1/2 going to u by
 * clip_tie_up's rule) is at least u: i*e/n > u - 1/2, or = u - 1/2 and the tie goes up.
 */
/*@
  logic integer clip_up(integer policy, integer w, integer s, integer h) =
    policy == SYMMETRIC ? (h > 0 ? 1 : (h < 0 ? 0 : (s < 0 ? 1 : 0))) :
    policy == START ? 0 :
    policy == END ? 1 :
    policy == FLOOR ? (s < 0 ? 1 : 0) :
    policy == CEIL ? (s > 0 ? 1 : 0) :
    (w % 2 == 0 ? 1 : 0);

  predicate reaches(integer u, integer e, integer n, integer p, integer s, integer policy,
                    integer i) =
    2 * i * e > (2 * u - 1) * n ||
    (2 * i * e == (2 * u - 1) * n && clip_up(policy, p + s * u, s, 2 * i - n) != 0);

  lemma clip_beyond:
    \forall integer u, e, n; 0 <= e < u && 1 <= n ==> 2 * n * e < (2 * u - 1) * n;
*/

/* Whether a tie between frame values u - 1 and u, at step i (h = 2i - n), goes to u: the
 * policy's rule (spec/line.py), where u's world value is w and the axis runs by s. */
/*@ requires 0 <= policy < NPOLICIES;
    assigns \nothing;
    ensures \result == clip_up(policy, w, s, h); */
static inline int clip_tie_up(int policy, int64_t w, int64_t s, int64_t h)
{
    switch (policy) {
    case SYMMETRIC:
        return h > 0 ? 1 : (h < 0 ? 0 : s < 0);
    case START:
        return 0;
    case END:
        return 1;
    case FLOOR:
        return s < 0;
    case CEIL:
        return s > 0;
    default: /* EVEN: the candidate whose world value is even */
        return w % 2 == 0;
    }
}

/* The first step in 0..n + 1 whose frame value is >= u, on an axis of e moves (n > 0). */
/*@ requires 0 <= policy < NPOLICIES && (s == 1 || s == -1);
    requires 1 <= n <= 0x80000000 && 0 <= e <= n;
    requires INT32_MIN <= p <= INT32_MAX && -0x400000000 <= u <= 0x400000000;
    assigns \nothing;
    ensures 0 <= \result <= n + 1;
    ensures \result <= n ==> reaches(u, e, n, p, s, policy, \result);
    behavior below:
      assumes u <= 0;
      ensures \result == 0;
    behavior beyond:
      assumes u > e;
      ensures \forall integer i; 0 <= i < \result ==> !reaches(u, e, n, p, s, policy, i);
    behavior inside:
      assumes 0 < u <= e;
      ensures \forall integer i; 0 <= i < \result ==> !reaches(u, e, n, p, s, policy, i);
    complete behaviors;
    disjoint behaviors; */
static int64_t clip_first_reaching(int64_t u, int64_t e, int64_t n, int64_t p, int64_t s,
                                   int policy)
{
    if (u <= 0) {
        /*@ assert (2 * u - 1) * n < 0; */
        /*@ assert reaches(u, e, n, p, s, policy, 0); */
        return 0;
    }
    if (u > e) {
        /*@ assert \forall integer i; 0 <= i <= n ==> 2 * i * e <= 2 * n * e; */
        /*@ assert 2 * n * e < (2 * u - 1) * n; */
        /*@ assert \forall integer i; 0 <= i <= n ==> !reaches(u, e, n, p, s, policy, i); */
        return n + 1;
    }
    /* the products as facts the provers check one by one (ground nonlinear arithmetic) */
    /*@ assert 0 < (2 * u - 1) * n <= (2 * n - 1) * n < 0x7fffffffffffffff; */
    /*@ assert (2 * u - 1) * n < 2 * e * n; */
    int64_t num = (2 * u - 1) * n, two_e = 2 * e;
    int64_t b = num / two_e;
    /*@ assert num == 2 * e * b + num % two_e && 0 <= num % two_e < 2 * e; */
    /*@ assert 0 <= b < n; */
    /*@ assert \forall integer i; 0 <= i <= b ==> 2 * i * e <= 2 * e * b; */
    if (num % two_e != 0) {
        /*@ assert \forall integer i; 0 <= i <= b ==> !reaches(u, e, n, p, s, policy, i); */
        return b + 1;
    }
    /*@ assert \forall integer i; 0 <= i < b ==> !reaches(u, e, n, p, s, policy, i); */
    /*@ assert reaches(u, e, n, p, s, policy, b + 1); */
    /*@ assert clip_up(policy, p + s * u, s, 2 * b - n) == 0 ==>
          \forall integer i; 0 <= i <= b ==> !reaches(u, e, n, p, s, policy, i); */
    return clip_tie_up(policy, p + s * u, s, 2 * b - n) ? b : b + 1; /* a tie at step b */
}

#ifndef VOXLINE_CLIP_STEPS_ONLY /* _raster.c: clip_tie_up and clip_first_reaching only */
/* The kept steps [*first, *first + count) of the line p..q (n steps) in the box [lo, hi),
 * all steps 0..n (endpoint included); returns count (0: nothing kept). */
static int64_t clip_range(const int64_t *p, const int64_t *q, int dim, int64_t n,
                          const int64_t *lo, const int64_t *hi, int policy, int64_t *first)
{
    int64_t i0 = 0, i1 = n;
    for (int k = 0; k < dim && i0 <= i1; k++) {
        int64_t s = q[k] >= p[k] ? 1 : -1, e = s * (q[k] - p[k]);
        if (n == 0) {
            i1 = lo[k] <= p[k] && p[k] < hi[k] ? i1 : -1;
            continue;
        }
        int64_t ylo = s > 0 ? lo[k] - p[k] : p[k] - hi[k] + 1; /* the frame's [ylo, yhi) */
        int64_t yhi = s > 0 ? hi[k] - p[k] : p[k] - lo[k] + 1;
        int64_t f = clip_first_reaching(ylo, e, n, p[k], s, policy);
        int64_t l = clip_first_reaching(yhi, e, n, p[k], s, policy) - 1;
        i0 = f > i0 ? f : i0;
        i1 = l < i1 ? l : i1;
    }
    *first = i0;
    return i1 >= i0 ? i1 - i0 + 1 : 0;
}
#endif
