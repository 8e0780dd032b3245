/*
 * voxline.fast._native: what every variant of _kernels.h shares (the policy and
 * kernel codes, the kernels' state types, auto's constants) and the baseline
 * variant's block stores. Included by _native.c, and by proofs/c/kernels.c, the
 * Frama-C/WP entry that proves the baseline variant (make prove-c).
 */
#include <stdint.h>
#include <string.h>

enum { SYMMETRIC, START, END, FLOOR, CEIL, EVEN, NPOLICIES };

enum { K_KAUFMAN, K_SPANS, K_SPANS2, K_FLOOR, K_AUTO, K_LANES, NKERNELS };

/*
 * auto's rule (_kernels.h, kernel_auto; calibrated in docs/fast.md): lines of at most
 * AUTO_KAUFMAN_MAX steps go to kaufman; beyond, an axis with e moves goes to the span DDA
 * when n >= AUTO_SPAN_BLOCKS * RUN_BLOCK * e, else to the lanes.
 */
#ifndef AUTO_KAUFMAN_MAX
#define AUTO_KAUFMAN_MAX 5
#endif
#ifndef AUTO_SPAN_BLOCKS
#define AUTO_SPAN_BLOCKS 2
#endif

/* lanes: the longest line (steps) its int32 lane comparisons cover; spans2 beyond. */
#define LANES_MAX_STEPS (((int64_t)1 << 29) - 1)

typedef void (*kernel_fn)(const int64_t *p, const int64_t *q, int dim, int64_t n,
                          int policy, int32_t *out, int64_t stride);

/* The state the kernels of _kernels.h keep (shared by every variant). */
typedef struct {
    int32_t *row;
    int64_t v, s, err, stay, move; /* invariant (I) of reference/kaufman.py */
    int reflected;
} dda_t;


typedef struct {
    int32_t *row;
    int64_t n, e, a0, s, parity;
    int policy, reflected;
    int64_t lo, hi; /* row[0..lo) and row[hi..n] are written */
} axis_t;


typedef struct {
    int64_t y, q, rem, half;
    int64_t two_e, a, b, a2, b2;
} dda_span_t;

/* lanes: which ties go down in a block of lanes (the policies reduce to these). */
enum { TIES_ALL, TIES_NONE, TIES_ODD, TIES_SYMMETRIC };

/* The baseline variant's block stores: `count` copies of v at d (two 16-byte stores of
 * a splat for 8, one for 4, at SSE2). */
/*@ requires 0 <= count <= 16 && \valid(d + (0 .. count - 1));
    assigns d[0 .. count - 1];
    ensures \forall integer i; 0 <= i < count ==> d[i] == v; */
static inline void store_copies(int32_t *d, int32_t v, int count)
{
    /*@ loop invariant 0 <= i_ <= count;
        loop invariant \forall integer t; 0 <= t < i_ ==> d[t] == v;
        loop assigns i_, d[0 .. count - 1];
        loop variant count - i_; */
    for (int i_ = 0; i_ < count; i_++)
        d[i_] = v;
}

/* baseline: the build's own flags */
#define BASELINE_RUN_BLOCK 8
#define BASELINE_LANES 4 /* lanes: one 16-byte register */
#define BASELINE_STORE_BLOCK(d, v) store_copies((d), (v), 8)
#define BASELINE_STORE_HALF_BLOCK(d, v) store_copies((d), (v), 4)

/*
 * The spec in ACSL (spec/line.py, as integer inequalities), for the contracts of
 * _kernels.h. V_k(i) is the integer v nearest to num/n, num = a*n + i*(b - a) (n = 1
 * when n = 0, as spec._voxel does): inside, 2nv - n < 2num < 2nv + n; at a tie
 * (2num = 2nv + n: v is the lower candidate, or 2num = 2nv - n: v is the upper one)
 * spec.tie_goes_down decides. `frame_value` is the same in the frame of an axis
 * (y moves of s = +-1 from a, e = |b - a|), where the kernels' state lives; the
 * lemma `frame_is_spec` turns one into the other.
 */
/*@
  logic integer num(integer a, integer b, integer i, integer n) = a * n + i * (b - a);

  predicate goes_down(integer pol, integer i, integer n, integer a, integer b, integer lower) =
    pol == SYMMETRIC ? (2 * i == n || (2 * i < n ? a <= lower : b <= lower)) :
    pol == START ? a < b :
    pol == END ? b < a :
    pol == FLOOR ? \true :
    pol == CEIL ? \false :
    lower % 2 == 0;

  predicate spec_value_n(integer v, integer a, integer b, integer i, integer n, integer pol) =
    (2 * n * v - n < 2 * num(a, b, i, n) && 2 * num(a, b, i, n) < 2 * n * v + n) ||
    (2 * num(a, b, i, n) == 2 * n * v + n && goes_down(pol, i, n, a, b, v)) ||
    (2 * num(a, b, i, n) == 2 * n * v - n && !goes_down(pol, i, n, a, b, v - 1));

  predicate spec_value(integer v, integer a, integer b, integer i, integer n, integer pol) =
    spec_value_n(v, a, b, i, n == 0 ? 1 : n, pol);

  predicate frame_value(integer y, integer e, integer s, integer a, integer b, integer v,
                        integer i, integer n, integer pol) =
    (-n < 2 * i * e - 2 * n * y && 2 * i * e - 2 * n * y < n) ||
    (s * (2 * i * e - 2 * n * y) == n && goes_down(pol, i, n, a, b, v)) ||
    (s * (2 * i * e - 2 * n * y) == -n && !goes_down(pol, i, n, a, b, v - 1));

  lemma frame_up:
    \forall integer a, b, v, i, n; 2 * num(a, b, i, n) - 2 * n * v ==
      2 * i * (b - a) - 2 * n * (v - a);
  lemma frame_down:
    \forall integer a, b, v, i, n; 2 * num(a, b, i, n) - 2 * n * v ==
      -(2 * i * (a - b) - 2 * n * (a - v));

  lemma frame_is_spec_up:
    \forall integer v, a, b, i, n, pol;
      n >= 1 && b >= a && frame_value(v - a, b - a, 1, a, b, v, i, n, pol)
      ==> spec_value_n(v, a, b, i, n, pol);
  lemma frame_is_spec_down:
    \forall integer v, a, b, i, n, pol;
      n >= 1 && b < a && frame_value(a - v, a - b, -1, a, b, v, i, n, pol)
      ==> spec_value_n(v, a, b, i, n, pol);

  // The state of one Kaufman axis (dda_t) before step j (j >= 1): y moves done, the
  // error of invariant (I) of reference/kaufman.py, and the bounds that keep it exact.
  predicate dda_ok(dda_t m, integer a, integer b, integer n, integer j) =
    \let e = (b >= a ? b - a : a - b);
    \let y = (b >= a ? m.v - a : a - m.v);
    m.s == (b >= a ? 1 : -1) && m.reflected == (b < a ? 1 : 0) &&
    m.stay == 2 * e && m.move == 2 * e - 2 * n && 0 <= y <= e &&
    m.err == 2 * e * j - n * (2 * y + 1) && 2 * e - 2 * n <= m.err <= 2 * e &&
    (e == n ==> m.err == n) && (e == 0 ==> m.err == -n);

  // What every kernel is called with (fast/checks.py and the entries of _native.c):
  // D = 2 or 3 coordinates in int32 per endpoint, n the Chebyshev length, and a
  // (D, stride) block of rows with stride >= n + 1.
  predicate line_args{L}(int64_t *p, int64_t *q, integer dim, integer n, integer policy,
                         int32_t *out, integer stride) =
    2 <= dim <= 3 && \valid_read(p + (0 .. dim - 1)) && \valid_read(q + (0 .. dim - 1)) &&
    (\forall integer k; 0 <= k < dim ==>
       INT32_MIN <= p[k] <= INT32_MAX && INT32_MIN <= q[k] <= INT32_MAX &&
       \abs(q[k] - p[k]) <= n) &&
    (\exists integer k; 0 <= k < dim && \abs(q[k] - p[k]) == n) &&
    0 <= policy < NPOLICIES && n + 1 <= stride <= 0x100000001 &&
    \valid(out + (0 .. (dim - 1) * stride + n));

  // The spec's line in the block: coordinate k of voxel i at out[k * stride + i].
  predicate spec_line{L}(int64_t *p, int64_t *q, integer dim, integer n, integer policy,
                         int32_t *out, integer stride) =
    \forall integer k, i; 0 <= k < dim && 0 <= i <= n ==>
      spec_value(out[k * stride + i], p[k], q[k], i, n, policy);
*/

/*
 * Kaufman's tie rule (tie_up_step in _kernels.h): at a tie of step j, move from the
 * world value v toward q? `tie_moves_is_spec`: exactly when the spec's tie rule picks
 * the candidate one move on (for s = 1 the lower candidate is v, for s = -1 it is v - 1).
 */
/*@
  logic integer tie_up_kaufman(integer pol, integer j, integer n, integer refl, integer v) =
    pol == SYMMETRIC ? (2 * j > n ? 1 : (2 * j == n ? refl : 0)) :
    pol == START ? 0 :
    pol == END ? 1 :
    pol == FLOOR ? refl :
    pol == CEIL ? (refl == 0 ? 1 : 0) :
    (v % 2 == 0 ? 0 : 1);

  lemma tie_moves_is_spec:
    \forall integer pol, j, n, a, b, v;
      0 <= (b >= a ? 1 : -1) * (v - a) < \abs(b - a) && 0 <= pol < NPOLICIES ==>
      (tie_up_kaufman(pol, j, n, b < a ? 1 : 0, v) != 0 <==>
       (b >= a ? !goes_down(pol, j, n, a, b, v) : goes_down(pol, j, n, a, b, v - 1)));
*/
