/*
 * voxline.fast._native: the line kernels, compiled once per instruction set.
 *
 * _native.c includes this file once per variant (baseline, avx2, avx512),
 * each time with its own
 *   ISA(name)          the variant's name for a function (name_baseline, ...),
 *   RUN_BLOCK          the values one block store writes (8, 8, 16),
 *   STORE_BLOCK(d, v), STORE_HALF_BLOCK(d, v): RUN_BLOCK (RUN_BLOCK / 2)
 *                      copies of v at d, as the variant's widest stores,
 * and, for avx2/avx512, the target options of that instruction set switched
 * on for every function below. The C is the same in every variant: only the
 * block width and the instructions the compiler may use differ, so every
 * variant computes the same voxels (tested on every variant the CPU has).
 *
 * Every kernel writes one line into a (D, n + 1) int32 block: row k holds
 * coordinate k of voxels 0..n, rows `stride` entries apart (D = 2 or 3). The
 * algorithm and its invariants are documented in fast/spans.py (the readable
 * twin of this file); the comments here name the step each line implements.
 *
 * Range (checked before any kernel runs): every coordinate of p and q lies in
 * int32, so n <= 2**32 - 1 and every intermediate below stays far inside
 * int64 (|err|, rem, q, 4n < 2**35). No signed overflow, no write outside
 * row[0..n].
 */

/* ---------------------------------------------------------------- rows */

/*@ requires 0 <= lo <= hi && \valid(row + (lo .. hi - 1));
    requires INT32_MIN <= value <= INT32_MAX;
    assigns row[lo .. hi - 1];
    ensures \forall integer t; lo <= t < hi ==> row[t] == value; */
static void ISA(fill_run)(int32_t *row, int64_t lo, int64_t hi, int64_t value)
{
    /*@ loop invariant lo <= j <= hi;
        loop invariant \forall integer t; lo <= t < j ==> row[t] == value;
        loop assigns j, row[lo .. hi - 1];
        loop variant hi - j; */
    for (int64_t j = lo; j < hi; j++)
        row[j] = (int32_t)value;
}

/*
 * Span writes with fixed-width stores. A span of the computed half is written
 * forward from its start in blocks of RUN_BLOCK values, a mirrored span
 * backward from its end. A block may run past the span into columns that are
 * not written yet (between the two halves), never past `limit`: forward, the
 * first column of the mirrored half already written; backward, the end of the
 * computed half. Those spill columns are overwritten by the spans that own
 * them, which are placed later (the two halves grow toward each other). Within
 * a block of the meeting point, and for a span's last values, one half block
 * if it fits, then exact stores.
 */

static inline void ISA(store_block)(int32_t *dst, int32_t value)
{
    STORE_BLOCK(dst, value);
}

static inline void ISA(store_half_block)(int32_t *dst, int32_t value)
{
    STORE_HALF_BLOCK(dst, value);
}

/* row[lo..hi) = value, writing nothing at or beyond `limit` (hi <= limit). */
static inline void ISA(run_forward)(int32_t *row, int64_t lo, int64_t hi, int64_t limit,
                               int32_t value)
{
    int64_t j = lo;
    for (; j < hi && j + RUN_BLOCK <= limit; j += RUN_BLOCK)
        ISA(store_block)(row + j, value);
    if (j < hi && j + RUN_BLOCK / 2 <= limit) {
        ISA(store_half_block)(row + j, value);
        j += RUN_BLOCK / 2;
    }
    for (; j < hi; j++)
        row[j] = value;
}

/* row[lo..hi) = value, writing nothing below `limit` (limit <= lo). */
static inline void ISA(run_backward)(int32_t *row, int64_t lo, int64_t hi, int64_t limit,
                                int32_t value)
{
    int64_t j = hi;
    for (; j > lo && j - RUN_BLOCK >= limit; j -= RUN_BLOCK)
        ISA(store_block)(row + j - RUN_BLOCK, value);
    if (j > lo && j - RUN_BLOCK / 2 >= limit) {
        ISA(store_half_block)(row + j - RUN_BLOCK / 2, value);
        j -= RUN_BLOCK / 2;
    }
    for (; j > lo; j--)
        row[j - 1] = value;
}

/*
 * A driving axis (e == n): a, a + s, ..., a + s*n, all in int32 (a and a + s*n
 * are). An int32 induction variable, so the loop vectorizes at SSE2; each
 * value is formed before it is stored and none lies outside [a, a + s*n].
 */
/*@ requires n >= 0 && (s == 1 || s == -1) && \valid(row + (0 .. n));
    requires INT32_MIN <= a <= INT32_MAX && INT32_MIN <= a + s * n <= INT32_MAX;
    assigns row[0 .. n];
    ensures \forall integer t; 0 <= t <= n ==> row[t] == a + s * t; */
static void ISA(fill_iota)(int32_t *row, int64_t n, int64_t a, int64_t s)
{
    int32_t v = (int32_t)a, step = (int32_t)s;
    row[0] = v;
    /*@ loop invariant 1 <= j <= n + 1 && v == a + s * (j - 1);
        loop invariant \forall integer t; 0 <= t < j ==> row[t] == a + s * t;
        loop assigns j, v, row[1 .. n];
        loop variant n + 1 - j; */
    for (int64_t j = 1; j <= n; j++) {
        v += step;
        row[j] = v;
    }
}

/* ------------------------------------------------------------ kaufman */

/* Tie at step j of Kaufman's walk: move up (toward q_k)? `v` is the world value. */
/*@ requires 0 <= policy < NPOLICIES && (reflected == 0 || reflected == 1);
    requires 0 <= j <= n <= 0x100000000;
    assigns \nothing;
    ensures \result == tie_up_kaufman(policy, j, n, reflected, v); */
static int ISA(tie_up_step)(int policy, int64_t j, int64_t n, int reflected, int64_t v)
{
    switch (policy) {
    case SYMMETRIC: return 2 * j > n ? 1 : (2 * j == n ? reflected : 0);
    case START: return 0;
    case END: return 1;
    case FLOOR: return reflected;
    case CEIL: return !reflected;
    default: return v % 2 != 0; /* even: leave an odd value */
    }
}

/*@ requires \valid(row) && INT32_MIN <= a <= INT32_MAX && INT32_MIN <= b <= INT32_MAX;
    requires \abs(b - a) <= n <= 0x100000000;
    assigns row[0];
    ensures row[0] == a && \result.row == row && \result.v == a;
    ensures \result.s == (b >= a ? 1 : -1) && \result.reflected == (b < a ? 1 : 0);
    ensures \result.stay == 2 * \abs(b - a) && \result.move == 2 * \abs(b - a) - 2 * n;
    ensures \result.err == 2 * \abs(b - a) - n; */
static dda_t ISA(dda_init)(int32_t *row, int64_t a, int64_t b, int64_t n)
{
    int64_t e = b >= a ? b - a : a - b;
    dda_t m = {row, a, b >= a ? 1 : -1, 2 * e - n, 2 * e, 2 * e - 2 * n, b < a};
    row[0] = (int32_t)a;
    return m;
}

/* One Kaufman step on one minor axis: err > 0 moves, err == 0 is a tie. */
/*@ requires \valid(m) && \valid(m->row + j) && \separated(m, m->row + j);
    requires 0 <= policy < NPOLICIES && (m->reflected == 0 || m->reflected == 1);
    requires 1 <= j <= n <= 0x100000000 && (m->s == 1 || m->s == -1);
    requires -0x400000000 <= m->err <= 0x400000000;
    requires 0 <= m->stay <= 0x400000000 && -0x400000000 <= m->move <= 0;
    requires INT32_MIN <= m->v <= INT32_MAX;
    requires m->err >= 0 ==> INT32_MIN <= m->v + m->s <= INT32_MAX;
    assigns m->v, m->err, m->row[j];
    ensures \let up = \old(m->err) > 0 || (\old(m->err) == 0 &&
                 tie_up_kaufman(policy, j, n, m->reflected, \old(m->v)) != 0);
            (up ==> m->v == \old(m->v) + m->s && m->err == \old(m->err) + m->move) &&
            (!up ==> m->v == \old(m->v) && m->err == \old(m->err) + m->stay);
    ensures m->row[j] == m->v; */
static inline void ISA(dda_step)(dda_t *m, int64_t j, int64_t n, int policy)
{
    if (m->err > 0 || (m->err == 0 && ISA(tie_up_step)(policy, j, n, m->reflected, m->v))) {
        m->v += m->s;
        m->err += m->move;
    } else {
        m->err += m->stay;
    }
    m->row[j] = (int32_t)m->v;
}

/*@ requires line_args(p, q, dim, n, policy, out, stride);
    assigns out[0 .. (dim - 1) * stride + n];
    ensures spec_line(p, q, dim, n, policy, out, stride); */
static void ISA(kernel_kaufman)(const int64_t *p, const int64_t *q, int dim, int64_t n,
                           int policy, int32_t *out, int64_t stride)
{
    int drive = 0, k, minor[2], nminor = 0;
    /*@ loop invariant 0 <= k <= dim && drive == 0;
        loop invariant \forall integer t; 0 <= t < k ==> \abs(q[t] - p[t]) != n;
        loop assigns k, drive;
        loop variant dim - k; */
    for (k = 0; k < dim; k++)
        if ((q[k] >= p[k] ? q[k] - p[k] : p[k] - q[k]) == n) {
            drive = k;
            break;
        }
    /*@ assert 0 <= drive < dim && \abs(q[drive] - p[drive]) == n; */
    /*@ loop invariant 0 <= k <= dim && nminor == (k <= drive ? k : k - 1);
        loop invariant \forall integer t; 0 <= t < nminor ==>
          0 <= minor[t] < k && minor[t] != drive;
        loop invariant nminor == 2 ==> minor[0] < minor[1];
        loop invariant \forall integer t; 0 <= t < k && t != drive ==>
          minor[0] == t || (nminor == 2 && minor[1] == t);
        loop assigns k, nminor, minor[0 .. 1];
        loop variant dim - k; */
    for (k = 0; k < dim; k++)
        if (k != drive)
            minor[nminor++] = k;
    /*@ assert nminor == dim - 1 && 0 <= minor[0] < dim && minor[0] != drive; */
    /*@ assert nminor == 2 ==> 0 <= minor[1] < dim && minor[1] != drive &&
                               minor[0] != minor[1]; */
    /*@ assert \forall integer t; 0 <= t < dim ==>
          t == drive || t == minor[0] || (nminor == 2 && t == minor[1]); */
    /* the row offsets as linear terms (rows 0, 1, 2), one case each */
    /*@ assert drive == 1 ==> drive * stride == stride; */
    /*@ assert drive == 2 ==> drive * stride == 2 * stride; */
    /*@ assert minor[0] == 1 ==> minor[0] * stride == stride; */
    /*@ assert minor[0] == 2 ==> minor[0] * stride == 2 * stride; */
    /*@ assert nminor == 2 && minor[1] == 1 ==> minor[1] * stride == stride; */
    /*@ assert nminor == 2 && minor[1] == 2 ==> minor[1] * stride == 2 * stride; */
    /*@ assert dim == 2 ==> (dim - 1) * stride == stride; */
    /*@ assert dim == 3 ==> (dim - 1) * stride == 2 * stride; */
    int32_t *xrow = out + drive * stride;
    int64_t x = p[drive], sx = q[drive] >= p[drive] ? 1 : -1;
    dda_t a = ISA(dda_init)(out + minor[0] * stride, p[minor[0]], q[minor[0]], n);
    xrow[0] = (int32_t)x;
    if (nminor == 1) {
        /*@ loop invariant 1 <= j <= n + 1 && x == p[drive] + sx * (j - 1);
            loop invariant dda_ok(a, p[minor[0]], q[minor[0]], n, j);
            loop invariant a.row == out + minor[0] * stride;
            loop invariant \forall integer i; 0 <= i < j ==>
              spec_value(out[drive * stride + i], p[drive], q[drive], i, n, policy);
            loop invariant \forall integer i; 0 <= i < j ==>
              spec_value(out[minor[0] * stride + i], p[minor[0]], q[minor[0]], i, n, policy);
            loop assigns j, x, a, out[0 .. (dim - 1) * stride + n];
            loop variant n + 1 - j; */
        for (int64_t j = 1; j <= n; j++) {
            x += sx;
            xrow[j] = (int32_t)x;
            ISA(dda_step)(&a, j, n, policy);
        }
        /*@ assert \forall integer k, i; 0 <= k < dim && 0 <= i <= n ==>
              spec_value(out[k * stride + i], p[k], q[k], i, n, policy); */
        return;
    }
    dda_t b = ISA(dda_init)(out + minor[1] * stride, p[minor[1]], q[minor[1]], n);
    /*@ loop invariant 1 <= j <= n + 1 && x == p[drive] + sx * (j - 1);
        loop invariant dda_ok(a, p[minor[0]], q[minor[0]], n, j);
        loop invariant dda_ok(b, p[minor[1]], q[minor[1]], n, j);
        loop invariant a.row == out + minor[0] * stride && b.row == out + minor[1] * stride;
        loop invariant \forall integer i; 0 <= i < j ==>
          spec_value(out[drive * stride + i], p[drive], q[drive], i, n, policy);
        loop invariant \forall integer i; 0 <= i < j ==>
          spec_value(out[minor[0] * stride + i], p[minor[0]], q[minor[0]], i, n, policy);
        loop invariant \forall integer i; 0 <= i < j ==>
          spec_value(out[minor[1] * stride + i], p[minor[1]], q[minor[1]], i, n, policy);
        loop assigns j, x, a, b, out[0 .. (dim - 1) * stride + n];
        loop variant n + 1 - j; */
    for (int64_t j = 1; j <= n; j++) {
        x += sx;
        xrow[j] = (int32_t)x;
        ISA(dda_step)(&a, j, n, policy);
        ISA(dda_step)(&b, j, n, policy);
    }
    /*@ assert \forall integer k, i; 0 <= k < dim && 0 <= i <= n ==>
          spec_value(out[k * stride + i], p[k], q[k], i, n, policy); */
}

/* -------------------------------------------------------------- spans */

/* Tie at increment y (crossing x_y = (2y+1)n/2e): move up? (spans.tie_up) */
static int ISA(tie_up_span)(int policy, int64_t y, int64_t e, int reflected, int64_t parity)
{
    switch (policy) {
    case SYMMETRIC: return 2 * y + 1 < e ? 0 : (2 * y + 1 > e ? 1 : reflected);
    case START: return 0;
    case END: return 1;
    case FLOOR: return reflected;
    case CEIL: return !reflected;
    default: return (int)((parity + y) & 1);
    }
}

/*
 * Write span y (from the front) and its mirror e - y (from the back), given
 * state (q, rem) of invariant S for y. Change point c_y = q + 1, or q at a
 * tie that moves up; mirror c_{e-1-y} = n + 1 - c_y, corrected by
 * 1 - t_y - t_{e-1-y} when the two mirrored ties do not go opposite ways.
 */
static inline void ISA(place)(axis_t *ax, int64_t y, int64_t q, int64_t rem)
{
    int64_t c = q + 1, m = ax->n - q;
    if (rem == 0) {
        int up = ISA(tie_up_span)(ax->policy, y, ax->e, ax->reflected, ax->parity);
        int up_there = ISA(tie_up_span)(ax->policy, ax->e - 1 - y, ax->e, ax->reflected, ax->parity);
        c = up ? q : q + 1;
        m = ax->n + 1 - c + 1 - up - up_there;
    }
    /* forward first: its spill may reach [m, hi), which the mirrored run then rewrites */
    ISA(run_forward)(ax->row, ax->lo, c, ax->hi, (int32_t)(ax->a0 + ax->s * y));
    ISA(run_backward)(ax->row, m, ax->hi, c, (int32_t)(ax->a0 + ax->s * (ax->e - y)));
    ax->lo = c;
    ax->hi = m;
}

/* At a tie (rem == 0) at y: c = q + 1 - up, m = n - q + 1 - up_there (as in place()). */
static inline void ISA(tie_fix)(const axis_t *ax, int64_t y, int64_t *c, int64_t *m)
{
    *c -= ISA(tie_up_span)(ax->policy, y, ax->e, ax->reflected, ax->parity);
    *m += 1 - ISA(tie_up_span)(ax->policy, ax->e - 1 - y, ax->e, ax->reflected, ax->parity);
}

/* ISA(span_step) (fast/spans.py): advance invariant S by the constants (a, b) of one span, or
 * (a2, b2) of two; at most one carry since rem, b < 2e. */
static inline void ISA(span_step)(int64_t *q, int64_t *rem, int64_t a, int64_t b, int64_t two_e)
{
    *q += a;
    *rem += b;
    if (*rem >= two_e) {
        *rem -= two_e;
        (*q)++;
    }
}

/* The DDA state of one axis: invariant S at y, and the constants of one and two spans. */
/*
 * The fast part of an axis whose spans all have at most RUN_BLOCK voxels:
 * each span (front and mirror) is one block store, placed while
 * hi - lo >= 2 * RUN_BLOCK * (spans per step). Then every c <= lo + RUN_BLOCK
 * and m >= hi - RUN_BLOCK, so the blocks stay inside the unwritten columns
 * (same argument as run_forward / run_backward). Locals only in the loop;
 * values carried as int32 (they stay between p_k and q_k). `dbl`: two spans
 * per step from one state (Rokne), the second's change point from the same
 * (q, rem), off the loop-carried path.
 */
static inline void ISA(place_short_spans)(axis_t *ax, dda_span_t *d, int dbl)
{
    int32_t *row = ax->row;
    int64_t n = ax->n, lo = ax->lo, hi = ax->hi, y = d->y, q = d->q, rem = d->rem;
    int32_t s = (int32_t)ax->s, vf = (int32_t)(ax->a0 + ax->s * y),
            vb = (int32_t)(ax->a0 + ax->s * (ax->e - y));
    const int64_t a = d->a, b = d->b, a2 = d->a2, b2 = d->b2, two_e = d->two_e, half = d->half;
    if (dbl) {
        for (; y + 1 < half && hi - lo >= 4 * RUN_BLOCK; y += 2) {
            int64_t q1 = q, r1 = rem, q2 = q, r2 = rem;
            ISA(span_step)(&q1, &r1, a, b, two_e);   /* state y + 1, off the carried path */
            ISA(span_step)(&q2, &r2, a2, b2, two_e); /* state y + 2: one decision */
            int64_t c0 = q + 1, m0 = n - q, c1 = q1 + 1, m1 = n - q1;
            if (rem == 0)
                ISA(tie_fix)(ax, y, &c0, &m0);
            if (r1 == 0)
                ISA(tie_fix)(ax, y + 1, &c1, &m1);
            ISA(store_block)(row + lo, vf);
            ISA(store_block)(row + hi - RUN_BLOCK, vb);
            ISA(store_block)(row + c0, vf + s);
            ISA(store_block)(row + m0 - RUN_BLOCK, vb - s);
            lo = c1;
            hi = m1;
            q = q2;
            rem = r2;
            vf += 2 * s;
            vb -= 2 * s;
        }
    }
    for (; y < half && hi - lo >= 2 * RUN_BLOCK; y++) {
        int64_t c = q + 1, m = n - q;
        if (rem == 0)
            ISA(tie_fix)(ax, y, &c, &m);
        ISA(store_block)(row + lo, vf);
        ISA(store_block)(row + hi - RUN_BLOCK, vb);
        lo = c;
        hi = m;
        ISA(span_step)(&q, &rem, a, b, two_e);
        vf += s;
        vb -= s;
    }
    ax->lo = lo;
    ax->hi = hi;
    d->y = y;
    d->q = q;
    d->rem = rem;
}

/* The middle, between the computed half and the mirrored half. */
static inline void ISA(place_middle)(axis_t *ax, int64_t q, int64_t rem)
{
    int64_t half = ax->e / 2;
    if (ax->e % 2 == 0) {
        ISA(run_forward)(ax->row, ax->lo, ax->hi, ax->hi, (int32_t)(ax->a0 + ax->s * half));
        return;
    }
    /* odd e: increment `half` crosses at x = n/2, its own mirror; computed directly */
    int up = ISA(tie_up_span)(ax->policy, half, ax->e, ax->reflected, ax->parity);
    int64_t c = (rem == 0 && up) ? q : q + 1;
    ISA(run_forward)(ax->row, ax->lo, c, ax->hi, (int32_t)(ax->a0 + ax->s * half));
    ISA(run_backward)(ax->row, c, ax->hi, c, (int32_t)(ax->a0 + ax->s * (half + 1)));
}

/* One row by the span DDA; `dbl` selects Rokne's double step. */
static void ISA(axis_spans)(int32_t *row, int64_t n, int64_t a0, int64_t b0, int policy, int dbl)
{
    int64_t e = b0 >= a0 ? b0 - a0 : a0 - b0, s = b0 >= a0 ? 1 : -1;
    if (e == 0) {
        ISA(fill_run)(row, 0, n + 1, a0);
        return;
    }
    if (e == n) {
        ISA(fill_iota)(row, n, a0, s);
        return;
    }
    axis_t ax = {row, n, e, a0, s, a0 & 1, policy, b0 < a0, 0, n + 1};
    /*
     * invariant S at y = 0; 2n = a*2e + b; 4n = a2*2e + b2. One division:
     * with n = a*e + r, 2n/e = 2a + [2r >= e], 4n mod 2e = 4r - 2e*[2r >= e],
     * n / 2e = a / 2 and n mod 2e = (a mod 2)*e + r.
     */
    int64_t two_e = 2 * e, a = n / e, r = n % e, b = 2 * r, carry2 = b >= e;
    int64_t a2 = 2 * a + carry2, b2 = 2 * b - (carry2 ? two_e : 0);
    int64_t q = a / 2, rem = (a & 1) * e + r, y = 0, half = e / 2;
    /*
     * Every span has at most a + 1 voxels, whatever the policy: voxel j has the
     * value y only if |j e / n - y| <= 1/2, an interval of length n / e, which
     * holds at most floor(n / e) + 1 integers j. Those fit one block.
     */
    int short_spans = a + 1 <= RUN_BLOCK;
    if (short_spans) {
        dda_span_t d = {y, q, rem, half, two_e, a, b, a2, b2};
        ISA(place_short_spans)(&ax, &d, dbl);
        y = d.y;
        q = d.q;
        rem = d.rem;
    }
    if (dbl && !short_spans) { /* after the fast part, the last spans one by one */
        for (; y + 1 < half; y += 2) {
            int64_t q1 = q, r1 = rem, q2 = q, r2 = rem;
            ISA(span_step)(&q1, &r1, a, b, two_e);   /* state y + 1, off the carried path */
            ISA(span_step)(&q2, &r2, a2, b2, two_e); /* state y + 2: one decision */
            ISA(place)(&ax, y, q, rem);
            ISA(place)(&ax, y + 1, q1, r1);
            q = q2;
            rem = r2;
        }
    }
    for (; y < half; y++) {
        ISA(place)(&ax, y, q, rem);
        ISA(span_step)(&q, &rem, a, b, two_e);
    }
    ISA(place_middle)(&ax, q, rem);
}

static void ISA(kernel_spans_dbl)(const int64_t *p, const int64_t *q, int dim, int64_t n,
                             int policy, int32_t *out, int64_t stride, int dbl)
{
    for (int k = 0; k < dim; k++)
        ISA(axis_spans)(out + k * stride, n, p[k], q[k], policy, dbl);
}

static void ISA(kernel_spans)(const int64_t *p, const int64_t *q, int dim, int64_t n,
                         int policy, int32_t *out, int64_t stride)
{
    ISA(kernel_spans_dbl)(p, q, dim, n, policy, out, stride, 0);
}

static void ISA(kernel_spans2)(const int64_t *p, const int64_t *q, int dim, int64_t n,
                          int policy, int32_t *out, int64_t stride)
{
    ISA(kernel_spans_dbl)(p, q, dim, n, policy, out, stride, 1);
}

/* -------------------------------------------------------------- floor */

/*
 * Not a line (the cost of the output alone): row 0 an iota of n + 1 values, step toward
 * q[0], the other rows p[k]. Its contract is the writes only. The iota starts at p[0],
 * moved back just enough to keep its last value p[0] +- n inside int32: when axis 0 is
 * not the driving axis p[0] +- n can leave int32 (e.g. (2**31 - 1, 0) -> (2**31 - 1, 5)),
 * and n <= 2**32 - 1 always leaves room for n + 1 values.
 */
/*@ requires line_args(p, q, dim, n, policy, out, stride);
    assigns out[0 .. (dim - 1) * stride + n]; */
static void ISA(kernel_floor)(const int64_t *p, const int64_t *q, int dim, int64_t n,
                         int policy, int32_t *out, int64_t stride)
{
    (void)policy;
    int64_t s = q[0] >= p[0] ? 1 : -1, a = p[0];
    if (s > 0 && a > INT32_MAX - n)
        a = INT32_MAX - n;
    if (s < 0 && a < INT32_MIN + n)
        a = INT32_MIN + n;
    ISA(fill_iota)(out, n, a, s);
    /*@ loop invariant 1 <= k <= dim;
        loop assigns k, out[0 .. (dim - 1) * stride + n];
        loop variant dim - k; */
    for (int k = 1; k < dim; k++) {
        /* the row offsets as linear terms (dim <= 3), one case each */
        /*@ assert 1 <= k <= 2 && 2 <= dim <= 3; */
        /*@ assert k == 1 ==> k * stride == stride; */
        /*@ assert k == 2 ==> k * stride == 2 * stride; */
        /*@ assert dim == 2 ==> (dim - 1) * stride == stride; */
        /*@ assert dim == 3 ==> (dim - 1) * stride == 2 * stride; */
        ISA(fill_run)(out + k * stride, 0, n + 1, p[k]);
    }
}



/* -------------------------------------------------------------- lanes */

/*
 * voxline's own kernel (not the paper's): a multi-lane DDA per axis. Each row
 * of the block is computed on its own, LANES consecutive steps at a time, one
 * step per lane of a vector (GCC/clang vector extensions: LANES int32 in one
 * or two registers of the variant; another compiler gets one lane, the same
 * arithmetic in scalars).
 *
 * Frame of a minor axis (0 < e < n, s = sign(b - a)): the spec's value at
 * step j is a + s*Y(j), Y(j) the integer nearest to j*e/n. With
 * N(j) = 2je + n = Y0*2n + R (0 <= R < 2n), Y0 = floor(j*e/n + 1/2) is that
 * integer, except at a tie (j*e/n + 1/2 an integer, i.e. R == 0), where it is
 * the upper one and Y = Y0 - 1 when the tie goes down (toward p in the frame).
 * A lane keeps W0 = a + s*Y0 (the world value) and R. L steps add
 * 2Le = A*2n + B (0 <= B < 2n) to N, so R += B, at most one carry
 * (R, B < 2n), and W0 += s*(A + carry). The first lanes and (A, B) come from
 * the same recurrence by binary steps (lane l adds 2e*2**i for each bit i of
 * l; the step doubles after each bit): log2(L) vector steps, no division and
 * no branch anywhere.
 *
 * The tie rule in the frame ("down" = toward p): symmetric: down when 2j < n,
 * up when 2j > n, at 2j == n to the world-lower value (down iff s > 0);
 * start: down; end: up; floor: down iff s > 0; ceil: down iff s < 0; even:
 * down iff the lower value W0 - s is even, i.e. W0 is odd. Ties need even n
 * (N is odd otherwise).
 *
 * Arithmetic on uint32 lanes (wrapping, so lanes past row[n], computed but
 * never stored, cannot overflow); every stored value lies between a and b.
 * Comparisons are on the int32 view: R + B < 4n and 2j <= 2(n + LANES) stay
 * below 2**31 for n <= LANES_MAX_STEPS. Stores: row[0..n] only (the lanes
 * past n are dropped), whole vectors while they fit, then one by one.
 */

#if defined(__GNUC__) || defined(__clang__)
#define VLANES LANES
typedef uint32_t ISA(lanes_u) __attribute__((vector_size(4 * LANES)));
typedef int32_t ISA(lanes_i) __attribute__((vector_size(4 * LANES)));
#define LANE_MASK(c) ((ISA(lanes_u))(c)) /* vector comparisons give 0 / -1 */
#else
#define VLANES 1
typedef uint32_t ISA(lanes_u);
typedef int32_t ISA(lanes_i);
#define LANE_MASK(c) (-(uint32_t)(c))
#endif
#define LANE_LT(x, y) LANE_MASK((ISA(lanes_i))(x) < (ISA(lanes_i))(y))
#define LANE_EQ(x, y) LANE_MASK((ISA(lanes_i))(x) == (ISA(lanes_i))(y))

/* *v = 0, 1, ..., VLANES - 1 (vectors go by pointer: no vector ABI at the baseline) */
static inline void ISA(lane_index)(ISA(lanes_u) *v)
{
    uint32_t idx[VLANES];
    for (int l = 0; l < VLANES; l++)
        idx[l] = (uint32_t)l;
    memcpy(v, idx, sizeof *v);
}

/* The lane state of one axis: W0 = a + s*Y0 and R per lane, at steps j0 .. j0 + VLANES - 1. */
typedef struct {
    ISA(lanes_u) w0, r;
} ISA(lanes_t);

/* The constants of one axis: the step of VLANES lanes, and the tie rule's inputs. */
typedef struct {
    ISA(lanes_u) idx2;         /* 2l in lane l */
    uint32_t n, two_n, s;      /* s: +1 or -1 mod 2**32 */
    uint32_t w_add, b_add;     /* VLANES steps: W0 += w_add + s*carry, R += b_add */
    int refl;                  /* s < 0 */
} ISA(lanes_k);

/*
 * Which ties go down, per block of lanes. The policies reduce to four: all
 * (start; floor up the axis, ceil down it), none (end; the other two), the
 * parity of W0 (even), and the symmetric rule, which needs j and is used only
 * in the block that holds 2j == n and in the last, partial block (the blocks
 * before are all 2j < n: all; those after 2j > n: none). Odd n has no tie: none.
 * (TIES_ALL, ... are defined in _native.c, once for every variant.)
 */
/* The values of the lanes at steps j0 + l: W0, less s at a tie that goes down. */
static inline void ISA(lane_values)(ISA(lanes_u) *v, const ISA(lanes_t) *st,
                                    const ISA(lanes_k) *k, int64_t j0, int mode)
{
    ISA(lanes_u) zero = st->r * 0u, tie, down;
    if (mode == TIES_NONE) {
        *v = st->w0;
        return;
    }
    tie = LANE_EQ(st->r, zero);
    if (mode == TIES_ALL) {
        down = tie;
    } else if (mode == TIES_ODD) {
        down = -(st->w0 & 1u);
    } else {
        ISA(lanes_u) j2 = k->idx2 + 2u * (uint32_t)j0;
        down = LANE_LT(j2, zero + k->n);
        if (!k->refl)
            down |= LANE_EQ(j2, zero + k->n);
    }
    *v = st->w0 - (tie & down & k->s);
}

/* Advance every lane by VLANES steps. */
static inline void ISA(lane_step)(ISA(lanes_t) *st, const ISA(lanes_k) *k)
{
    ISA(lanes_u) rn = st->r + k->b_add;
    ISA(lanes_u) carry = ~LANE_LT(rn, rn * 0u + k->two_n);
    st->r = rn - (carry & k->two_n);
    st->w0 += k->w_add + (carry & k->s);
}

/* Whole blocks from step *j0 while they end at or before step `stop` (stop <= n + 1); the
 * value of step j goes to row[j - first]. */
static inline void ISA(lanes_run)(int32_t *row, int64_t first, int64_t *j0, int64_t stop,
                                  ISA(lanes_t) *st, const ISA(lanes_k) *k, int mode)
{
    int64_t j = *j0;
    ISA(lanes_u) v;
    for (; j + VLANES <= stop; j += VLANES) {
        ISA(lane_values)(&v, st, k, j, mode);
        memcpy(row + (j - first), &v, sizeof v);
        ISA(lane_step)(st, k);
    }
    *j0 = j;
}

/* Steps j0..last (fewer than VLANES) from the lanes into row[j0 - first..], the lanes past
 * last dropped. */
static inline void ISA(lanes_tail)(int32_t *row, int64_t first, int64_t j0, int64_t last,
                                   const ISA(lanes_t) *st, const ISA(lanes_k) *k, int mode)
{
    ISA(lanes_u) v;
    ISA(lane_values)(&v, st, k, j0, mode);
#ifdef STORE_LANES_PART
    STORE_LANES_PART(row + (j0 - first), v, (int)(last + 1 - j0));
#else
    uint32_t values[VLANES];
    memcpy(values, &v, sizeof v);
    for (int l = 0; j0 + l <= last; l++)
        row[j0 - first + l] = (int32_t)values[l];
#endif
}

/* Steps first..last of a minor axis into row[0..last - first], under the tie rule `mode`
 * (the symmetric rule split by j: the blocks before the middle one have every 2j < n, the
 * blocks after it every 2j > n). */
static inline void ISA(lanes_row)(int32_t *row, int64_t first, int64_t last, int64_t n,
                                  ISA(lanes_t) *st, const ISA(lanes_k) *k, int mode)
{
    int64_t j0 = first, stop = last + 1;
    if (mode == TIES_SYMMETRIC) {
        ISA(lanes_run)(row, first, &j0, (n + 1) / 2 < stop ? (n + 1) / 2 : stop, st, k,
                       TIES_ALL); /* every 2j < n */
        if (2 * j0 <= n)
            ISA(lanes_run)(row, first, &j0, j0 + VLANES <= stop ? j0 + VLANES : j0, st, k,
                           TIES_SYMMETRIC);
        ISA(lanes_run)(row, first, &j0, stop, st, k, TIES_NONE); /* every 2j > n */
    } else {
        ISA(lanes_run)(row, first, &j0, stop, st, k, mode);
    }
    if (j0 <= last)
        ISA(lanes_tail)(row, first, j0, last, st, k, mode);
}

/*
 * Steps first..first + count - 1 (count >= 1, first + count <= n + 1) of one row by the lane
 * DDA (any e: iota, fill, or minor axis) into row[0..count); n <= LANES_MAX_STEPS. The
 * clipped line of _native.c starts here at its first kept step, from the exact state.
 */
static void ISA(axis_lanes_from)(int32_t *row, int64_t n, int64_t a, int64_t b, int policy,
                                 int64_t first, int64_t count)
{
    int64_t e = b >= a ? b - a : a - b;
    if (e == 0) {
        ISA(fill_run)(row, 0, count, a);
        return;
    }
    if (e == n) { /* the driving axis: a + s*first, then one move per step */
        ISA(fill_iota)(row, count - 1, b >= a ? a + first : a - first, b >= a ? 1 : -1);
        return;
    }
    const uint32_t un = (uint32_t)n, two_n = 2 * un, s = b >= a ? 1u : ~0u;
    const int refl = b < a;
    /*
     * Lane l starts at j = first + l: from N(first) = 2*first*e + n = Y0*2n + R (exact in
     * int64: first, e <= n <= LANES_MAX_STEPS, so N < 2**59; Y0 <= e, so a + s*Y0 lies
     * between a and b), add 2e*2**i for every bit i of l. (big, b_add) holds
     * 2e*2**i = big*2n + b_add (b_add < 2n), doubled after each bit, so after the last bit
     * it is the step of VLANES.
     */
    const int64_t start = 2 * first * e + n, y0 = start / (2 * n);
    ISA(lanes_u) idx;
    ISA(lane_index)(&idx);
    ISA(lanes_t) st = {idx * 0u + (uint32_t)(b >= a ? a + y0 : a - y0),
                       idx * 0u + (uint32_t)(start % (2 * n))};
    uint32_t big = 0, b_add = 2 * (uint32_t)e;
    for (uint32_t bit = 1; bit < VLANES; bit <<= 1) {
        ISA(lanes_u) on = ~LANE_EQ(idx & bit, idx * 0u);
        ISA(lanes_u) rn = st.r + (on & b_add);
        ISA(lanes_u) carry = ~LANE_LT(rn, rn * 0u + two_n);
        st.r = rn - (carry & two_n);
        st.w0 += (on & (s * big)) + (carry & s);
        uint32_t twice = 2 * b_add, over = -(uint32_t)(twice >= two_n);
        big = 2 * big - over; /* over is 0 or -1 */
        b_add = twice - (over & two_n);
    }
    const ISA(lanes_k) k = {2u * idx, un, two_n, s, s * big, b_add, refl};
    int mode = TIES_NONE; /* odd n: no tie */
    if (n % 2 == 0) {
        switch (policy) {
        case SYMMETRIC: mode = TIES_SYMMETRIC; break;
        case START: mode = TIES_ALL; break;
        case END: mode = TIES_NONE; break;
        case FLOOR: mode = refl ? TIES_NONE : TIES_ALL; break;
        case CEIL: mode = refl ? TIES_ALL : TIES_NONE; break;
        default: mode = TIES_ODD; break; /* even */
        }
    }
    const int64_t last = first + count - 1;
    switch (mode) { /* one copy of the row loop per mode */
    case TIES_ALL: ISA(lanes_row)(row, first, last, n, &st, &k, TIES_ALL); break;
    case TIES_NONE: ISA(lanes_row)(row, first, last, n, &st, &k, TIES_NONE); break;
    case TIES_ODD: ISA(lanes_row)(row, first, last, n, &st, &k, TIES_ODD); break;
    default: ISA(lanes_row)(row, first, last, n, &st, &k, TIES_SYMMETRIC); break;
    }
}

/* One whole row by the lane DDA: steps 0..n. */
static void ISA(axis_lanes)(int32_t *row, int64_t n, int64_t a, int64_t b, int policy)
{
    ISA(axis_lanes_from)(row, n, a, b, policy, 0, n + 1);
}

/*
 * The lane kernel: every row by axis_lanes, or spans2 for a line longer than
 * LANES_MAX_STEPS (where the int32 comparisons of the lanes could wrap).
 */
static void ISA(kernel_lanes)(const int64_t *p, const int64_t *q, int dim, int64_t n,
                              int policy, int32_t *out, int64_t stride)
{
    if (n > LANES_MAX_STEPS) {
        ISA(kernel_spans2)(p, q, dim, n, policy, out, stride);
        return;
    }
    for (int k = 0; k < dim; k++)
        ISA(axis_lanes)(out + k * stride, n, p[k], q[k], policy);
}

#undef VLANES
#undef LANE_MASK
#undef LANE_LT
#undef LANE_EQ

/* --------------------------------------------------------------- auto */

/*
 * The kernel voxline.line and voxline.lines use, chosen per line by its
 * length and per axis by its slope (the constants are in _native.c, the
 * calibration in docs/fast.md, from `voxline bench`'s by-length table):
 * kaufman for lines of at most AUTO_KAUFMAN_MAX steps (no set-up at all);
 * beyond, each axis on its own: a constant or an iota, the span DDA with
 * Rokne's double step when its spans average at least AUTO_SPAN_BLOCKS block
 * stores (n >= AUTO_SPAN_BLOCKS * RUN_BLOCK * e: the span kernel writes whole
 * blocks, the lanes write every voxel), else the lanes. Lines longer than
 * LANES_MAX_STEPS take the span DDA on every axis. Every choice is exact, so
 * the rule changes speed only.
 */
static void ISA(kernel_auto)(const int64_t *p, const int64_t *q, int dim, int64_t n,
                             int policy, int32_t *out, int64_t stride)
{
    if (n <= AUTO_KAUFMAN_MAX) {
        ISA(kernel_kaufman)(p, q, dim, n, policy, out, stride);
        return;
    }
    for (int k = 0; k < dim; k++) {
        int64_t e = q[k] >= p[k] ? q[k] - p[k] : p[k] - q[k];
        if (n > LANES_MAX_STEPS || n >= (int64_t)AUTO_SPAN_BLOCKS * RUN_BLOCK * e)
            ISA(axis_spans)(out + k * stride, n, p[k], q[k], policy, 1);
        else
            ISA(axis_lanes)(out + k * stride, n, p[k], q[k], policy);
    }
}

/*
 * The clipped line: steps first..first + count - 1 (count >= 1) of p..q, row k of the
 * (D, count) block at out + k*stride, every axis by the lanes from its exact state at
 * step first (n <= LANES_MAX_STEPS; checked by the caller).
 */
static void ISA(kernel_lanes_from)(const int64_t *p, const int64_t *q, int dim, int64_t n,
                                   int policy, int64_t first, int64_t count, int32_t *out,
                                   int64_t stride)
{
    for (int k = 0; k < dim; k++)
        ISA(axis_lanes_from)(out + k * stride, n, p[k], q[k], policy, first, count);
}

static const kernel_fn ISA(kernels)[NKERNELS] = {
    ISA(kernel_kaufman), ISA(kernel_spans), ISA(kernel_spans2), ISA(kernel_floor),
    ISA(kernel_auto), ISA(kernel_lanes)};
