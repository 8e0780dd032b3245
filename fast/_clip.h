/*
 * voxline.fast: which steps of a line lie in a box, in O(D) exact integer operations.
 *
 * The definition is voxline.spec.clip (the full line's voxels inside the box, in
 * order); fast/clip.py and _raster.c's clip_line() do the same arithmetic. On an
 * axis of e moves from p_k toward q_k (s = +-1), the frame value y of step i is the
 * integer nearest to i*e/n, a tie (i*e/n = Y - 1/2) going up or down by the policy.
 * y is monotone in i, so the steps with lo_k <= p_k + s*y < hi_k are an interval,
 * bounded by change points: the first step whose y reaches u is
 * floor((2u - 1) n / 2e) + 1, or one less at a tie that goes up. The kept steps are
 * the intersection of the D intervals.
 *
 * Included by _native.c (voxline.line's C entry with shape=). Needs the policy enum
 * (SYMMETRIC .. EVEN) defined first.
 *
 * Range: the caller passes coordinates and faces in int32 and n <= 2**31, so every
 * product below ((2u - 1) * n with 0 < u <= e <= n) is below 2**63.
 */

/* Whether a tie between frame values u - 1 and u, at step i (h = 2i - n), goes to u: the
 * policy's rule (spec/line.py), where u's world value is w and the axis runs by s. */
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
static int64_t clip_first_reaching(int64_t u, int64_t e, int64_t n, int64_t p, int64_t s,
                                   int policy)
{
    if (u <= 0)
        return 0;
    if (u > e)
        return n + 1;
    int64_t num = (2 * u - 1) * n, two_e = 2 * e;
    int64_t b = num / two_e;
    if (num % two_e != 0)
        return b + 1;
    return clip_tie_up(policy, p + s * u, s, 2 * b - n) ? b : b + 1; /* a tie at step b */
}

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
