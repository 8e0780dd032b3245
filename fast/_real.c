/*
 * voxline.fast._real: the nearest-voxel line, the 6-connected walk and the supercover of a
 * segment with real (dyadic) endpoints, exact, in plain C99 plus the compiler's 128-bit
 * integers.
 *
 * One idea: a float64 is an integer times a power of two, so a segment whose 2D
 * coordinates are multiples of 2**-F is the integer segment P -> Q in units of
 * S = 2**F (fast/real.py makes P, Q, F from the arrays). The definitions are
 * spec/real.py (line), spec/real_walk.py (walk) and spec/real_supercover.py,
 * docs/real-endpoints.md: this file
 * computes exactly them, and tests/test_real_fast.py holds it to them.
 *
 * End voxels (spec.real.end_coordinate): (X + S/2) >> F, except on a face (X + S/2 a
 * multiple of S), where the voxel is the one on the segment's side.
 *
 * Line. The driving axis a has the largest |D_k| = |Q_k - P_k| (lowest index on ties),
 * A = |D_a|. On the plane x_a = m, for every integer m strictly between p_a and q_a,
 * axis k is at (P_k*A + u*D_k) / (S*A), u = |m*S - P_a| (the time is u/A): one 128-bit
 * division on the first plane, then one 64-bit addition and carry per plane (Minor).
 * The line is V_start, the plane voxels, V_end, a voxel equal to the one before dropped.
 *
 * Walk. Axis k crosses the half-integer planes strictly inside the segment (count_k of
 * them, from the start voxel of spec.real_walk.axis_crossings); the next crossing is at
 * num_k / A_k, A_k = |D_k|, num_k advancing by S. E(k, l) = num_k*A_l - num_l*A_k
 * orders two axes (t_k < t_l <=> E < 0), a move on k adds S*A_l; equal times are a
 * corner, ordered by the policy (spec/corners.py). Counted moves: no bound is crossed.
 *
 * Supercover. The walk's events with equal times taken together (no policy); at p, at
 * each event and at q the voxels first touched there are listed from the point's cubes
 * (event_voxels), as spec/real_supercover.py lists them.
 *
 * Clipping (box, endpoint=False): the line from its first plane that can be kept, the
 * walk and the supercover from the walk's exact state before it enters the box (for the
 * supercover widened by 1), each voxel checked by a Sink: O(D) plus the voxels kept.
 *
 * Batches: the rows are split over up to `threads` threads by voxel count (fast/_pyjobs.h),
 * each row written by one thread, so the result does not depend on the count.
 *
 * Range (the domain, checked here and in fast/real.py, which sends every other segment
 * to the spec's exact path): D = 2 or 3, 1 <= F <= 61, every |P_k|, |Q_k| < 2**62.
 * Then |D_k| < 2**63, u < A, |P_k*A + u*D_k| < 2**126, S*A < 2**124, the Minor state
 * w < A < 2**63 (so 2w < 2**64 unsigned), num_k <= A_k + S and 0 <= products < 2**127;
 * the supercover's |v_k*S - Q_k| < 2**64.
 * Output: int64 rows (voxel coordinates lie within one of p/S and q/S).
 *
 * The float baselines at the end (float_line, float_walk) are for the benchmark only.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <string.h>

#include "_pyjobs.h" /* Buf, get_buffer, release, run_jobs: shared with fast/_walk.c */

#ifndef __SIZEOF_INT128__
#error "voxline.fast._real needs a compiler with __int128 (gcc, clang)"
#endif
typedef __int128 i128;

#ifndef VOXLINE_CC
#define VOXLINE_CC "unknown"
#endif
#ifndef VOXLINE_CFLAGS
#define VOXLINE_CFLAGS "unknown"
#endif

#define COORD_LIMIT ((int64_t)1 << 62)
#define MAX_SHIFT 61
enum { LINE, WALK, SUPER };
enum { SYMMETRIC, START, END, FLOOR, CEIL, EVEN, NTIES };
#define NCORNERS 7 /* symmetric, then the axis orders of spec/corners.py */
static const int RANKS[NCORNERS][3] = { /* the rank of axis k in each order */
    {0, 1, 2}, {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {2, 0, 1}, {1, 2, 0}, {2, 1, 0}};

typedef struct {
    int dim, F, ties, a; /* a: the line's driving axis */
    int64_t P[3], Q[3], v0[3], vn[3];
} RSeg;

static int64_t abs64(int64_t x) { return x < 0 ? -x : x; }

/* floor(X / 2**F) and ceil(X / 2**F); gcc and clang shift negative numbers arithmetically */
static int64_t floor_shift(int64_t X, int F) { return X >> F; }
static int64_t ceil_shift(int64_t X, int F) { return -((-X) >> F); }

/* Whether a tie at the plane of time u/A on an axis moving by dk goes down (spec.real:
 * tie_goes_down); "toward p" is down when dk > 0; equal: |dk| == A. */
static int tie_down(int ties, i128 u, i128 A, int64_t dk, int equal, i128 lower)
{
    switch (ties) {
    case SYMMETRIC: {
        int first = equal ? dk < 0 : dk > 0, second = equal ? dk > 0 : dk < 0;
        return 2 * u < A ? first : (2 * u > A ? second : dk != 0);
    }
    case START: return dk > 0;
    case END: return dk < 0;
    case FLOOR: return 1;
    case CEIL: return 0;
    default: return lower % 2 == 0; /* EVEN */
    }
}

/* An end voxel's coordinate (spec.real.end_coordinate): the nearest integer to X/S; on a
 * face the side the segment is on (at p: down iff dk < 0; at q: down iff dk > 0; dk == 0:
 * the policy's tie at t = 0 on a still axis). */
static int64_t end_coordinate(int ties, int64_t X, int64_t dk, int F, int at_q)
{
    int64_t shifted = X + ((int64_t)1 << (F - 1)), up = floor_shift(shifted, F);
    if (shifted & (((int64_t)1 << F) - 1))
        return up;
    int down = dk == 0 ? tie_down(ties, 0, 1, 0, 0, up - 1) : (at_q ? dk > 0 : dk < 0);
    return down ? up - 1 : up;
}

/* The walk's start voxel on one axis and its planes strictly inside the segment
 * (spec.real_walk.axis_crossings): *count planes, the first at time *first / |dk|. */
static int64_t axis_start(int64_t P, int64_t Q, int F, int64_t *count, i128 *first)
{
    int64_t S = (int64_t)1 << F, H = S / 2, j0, j1;
    if (Q > P) {
        j0 = floor_shift(P - H, F) + 1;
        j1 = ceil_shift(Q - H, F) - 1;
        *count = j1 >= j0 ? j1 - j0 + 1 : 0;
        *first = (i128)j0 * S + H - P;
        return j0;
    }
    if (Q < P) {
        j1 = ceil_shift(P - H, F) - 1;
        j0 = floor_shift(Q - H, F) + 1;
        *count = j1 >= j0 ? j1 - j0 + 1 : 0;
        *first = P - ((i128)j1 * S + H);
        return j1 + 1;
    }
    *count = 0;
    *first = 0;
    return floor_shift(P + H, F);
}

/* Fill g from a row; 0 when the row is outside the domain. */
static int rseg_init(RSeg *g, int dim, int ties, const int64_t *P, const int64_t *Q, int64_t F)
{
    if (F < 1 || F > MAX_SHIFT)
        return 0;
    g->dim = dim;
    g->F = (int)F;
    g->ties = ties;
    g->a = 0;
    for (int k = 0; k < 3; k++) {
        g->P[k] = k < dim ? P[k] : 0;
        g->Q[k] = k < dim ? Q[k] : 0;
        if (g->P[k] <= -COORD_LIMIT || g->P[k] >= COORD_LIMIT || g->Q[k] <= -COORD_LIMIT ||
            g->Q[k] >= COORD_LIMIT)
            return 0;
        if (abs64(g->Q[k] - g->P[k]) > abs64(g->Q[g->a] - g->P[g->a]))
            g->a = k;
    }
    return 1;
}

static void put(int64_t *const *rows, int dim, const int64_t *v, int64_t at)
{
    for (int k = 0; k < dim; k++)
        rows[k][at] = v[k];
}

static int same(int dim, const int64_t *u, const int64_t *v)
{
    for (int k = 0; k < dim; k++)
        if (u[k] != v[k])
            return 0;
    return 1;
}

static i128 floor_div(i128 n, i128 d, i128 *rem) /* d > 0 */
{
    i128 q = n / d, r = n % d;
    if (r < 0)
        r += d, q -= 1;
    *rem = r;
    return q;
}

/* ---- where clipped voxels go ----
 *
 * A sink: rows (NULL: count only), the next column `at`, the column no voxel may reach
 * (`limit`: a wrong offset sets `over`, nothing is written past it); the voxels outside
 * `box` and, with drop_q (the supercover's endpoint=False), those whose cube holds q are
 * left out. */
typedef struct {
    int on;
    int64_t lo[3], hi[3]; /* a voxel is kept when lo_k <= v_k < hi_k on every axis */
} Box;

typedef struct {
    int64_t *const *rows;
    int64_t at, limit;
    int dim, drop_q, over;
    const RSeg *g;
    const Box *box; /* NULL: every voxel kept */
} Sink;

static int in_box(const Box *box, int dim, const int64_t *v)
{
    for (int k = 0; k < dim; k++)
        if (v[k] < box->lo[k] || v[k] >= box->hi[k])
            return 0;
    return 1;
}

/* Whether voxel v's closed cube holds q: |2*v_k*S - 2*Q_k| <= S on every axis. */
static int holds_q(const RSeg *g, const int64_t *v)
{
    i128 S = (i128)1 << g->F;
    for (int k = 0; k < g->dim; k++) {
        i128 gap = 2 * ((i128)v[k] * S - g->Q[k]);
        if (gap < -S || gap > S)
            return 0;
    }
    return 1;
}

static void sink_put(Sink *o, const int64_t *v)
{
    if ((o->drop_q && holds_q(o->g, v)) || (o->box && !in_box(o->box, o->dim, v)))
        return;
    if (o->rows && o->at >= o->limit) {
        o->over = 1;
        return;
    }
    if (o->rows)
        put(o->rows, o->dim, v, o->at);
    o->at++;
}

/* ---- the nearest-voxel line ---- */

/* The line's planes: the integers m strictly between p_a and q_a, from m0 in steps s. */
static int64_t planes(const RSeg *g, int64_t *m0, int64_t *s)
{
    int64_t pa = g->P[g->a], qa = g->Q[g->a], last;
    if (pa <= qa)
        *s = 1, *m0 = floor_shift(pa, g->F) + 1, last = ceil_shift(qa, g->F) - 1;
    else
        *s = -1, *m0 = ceil_shift(pa, g->F) - 1, last = floor_shift(qa, g->F) + 1;
    int64_t n = (last - *m0) * *s + 1;
    return n > 0 ? n : 0;
}

/* A minor axis on the planes, in 64 bits. Its coordinate is (lower*den + rem)/den with
 * den = S*A; every step adds S*d_k, a multiple of S, so rem = c + S*w with c = rem mod S
 * fixed and 0 <= w < A: a step is w += dw (mod A, the carry into lower) and lower += dq,
 * dq = floor(d_k / A). With e = 2c/S in [0, 2), 2*rem vs den is 2w + e vs A: the
 * coordinate rounds up when 2w >= thr (thr = A + 1, A or A - 1 for c = 0, 0 < 2c <= S,
 * 2c > S) and is a tie when 2w == tie (A for c = 0, A - 1 for 2c == S, else never). */
typedef struct {
    int64_t lower, dq;
    uint64_t w, dw, thr, tie;
} Minor;

/* The state of the line on the plane x_a = m. */
typedef struct {
    int64_t m, s;
    uint64_t A;
    Minor axis[3];
} Planes;

#define NO_TIE UINT64_MAX

static void planes_at(const RSeg *g, Planes *w, int64_t m, int64_t s)
{
    int a = g->a;
    i128 S = (i128)1 << g->F, A = abs64(g->Q[a] - g->P[a]), den = S * A;
    i128 u = s * ((i128)m * S - g->P[a]);
    w->m = m;
    w->s = s;
    w->A = (uint64_t)A;
    for (int k = 0; k < g->dim; k++) {
        if (k == a)
            continue;
        Minor *x = &w->axis[k];
        i128 d = (i128)g->Q[k] - g->P[k], rem, dw;
        x->lower = (int64_t)floor_div((i128)g->P[k] * A + u * d, den, &rem);
        x->dq = (int64_t)floor_div(d, A, &dw);
        x->dw = (uint64_t)dw;
        i128 c = rem % S; /* rem >= 0 */
        x->w = (uint64_t)(rem / S);
        x->thr = c == 0 ? w->A + 1 : (2 * c <= S ? w->A : w->A - 1);
        x->tie = c == 0 ? w->A : (2 * c == S ? w->A - 1 : NO_TIE);
    }
}

static void plane_voxel(const RSeg *g, const Planes *w, int64_t *v)
{
    for (int k = 0; k < g->dim; k++) {
        if (k == g->a) {
            v[k] = w->m;
            continue;
        }
        const Minor *x = &w->axis[k];
        uint64_t twice = 2 * x->w;
        int up = twice >= x->thr;
        if (twice == x->tie) { /* the time of this plane, u/A, only for the policy */
            i128 u = w->s * ((i128)w->m * ((i128)1 << g->F) - g->P[g->a]);
            int64_t dk = g->Q[k] - g->P[k];
            up = !tie_down(g->ties, u, (i128)w->A, dk, (uint64_t)abs64(dk) == w->A, x->lower);
        }
        v[k] = x->lower + up;
    }
}

static void planes_next(const RSeg *g, Planes *w)
{
    w->m += w->s;
    for (int k = 0; k < g->dim; k++) {
        if (k == g->a)
            continue;
        Minor *x = &w->axis[k];
        x->lower += x->dq;
        x->w += x->dw;
        if (x->w >= w->A)
            x->w -= w->A, x->lower += 1;
    }
}

static void end_voxels(const RSeg *g, int64_t *start, int64_t *end)
{
    for (int k = 0; k < g->dim; k++) {
        int64_t dk = g->Q[k] - g->P[k];
        start[k] = end_coordinate(g->ties, g->P[k], dk, g->F, 0);
        end[k] = end_coordinate(g->ties, g->Q[k], dk, g->F, 1);
    }
}

/* V_start, the plane voxels, V_end, a voxel equal to the one before dropped. */
static int64_t line_length(const RSeg *g)
{
    int64_t start[3], end[3], v[3], m0, s;
    end_voxels(g, start, end);
    int64_t n = planes(g, &m0, &s);
    if (n == 0)
        return 1 + !same(g->dim, start, end);
    Planes w;
    planes_at(g, &w, m0, s);
    plane_voxel(g, &w, v);
    int64_t count = 2 + n - same(g->dim, start, v);
    planes_at(g, &w, m0 + s * (n - 1), s);
    plane_voxel(g, &w, v);
    return count - same(g->dim, end, v);
}

static int64_t line_fill(const RSeg *g, int64_t *const *rows, int64_t at)
{
    int64_t start[3], end[3], v[3], last[3], m0, s;
    end_voxels(g, start, end);
    put(rows, g->dim, start, at++);
    memcpy(last, start, sizeof last);
    int64_t n = planes(g, &m0, &s);
    Planes w;
    if (n)
        planes_at(g, &w, m0, s);
    for (int64_t i = 0; i < n; i++) {
        plane_voxel(g, &w, v);
        if (i > 0 || !same(g->dim, v, last))
            put(rows, g->dim, v, at++);
        memcpy(last, v, sizeof last);
        planes_next(g, &w);
    }
    if (!same(g->dim, end, last))
        put(rows, g->dim, end, at++);
    return at;
}

/* ---- the line clipped to a box, from its first plane that can be kept ----
 *
 * A plane voxel is in the box only where every coordinate of the segment there is within
 * 1/2 of the box's range: on the driving axis m itself, on a minor axis k the point's
 * X_k = P_k + u*D_k/A in [lo_k*S - S/2, hi_k*S - S/2] (u the plane's time, in (0, A)). Each
 * bound is a range of u (moving axis: one division) and so of planes; a still axis's
 * coordinate is one voxel for every plane (no tie policy depends on u there). The planes
 * left hold every kept voxel, plus at most one tie plane per bound, checked voxel by
 * voxel by the sink: O(D) set-up (planes_at starts there), then the kept planes. */

static i128 ceil_div(i128 n, i128 d) /* d > 0 */
{
    i128 rem, q = floor_div(n, d, &rem);
    return q + (rem != 0);
}

/* Narrow [*lo_u, *hi_u] to the u in [0, A] with P + u*(Q - P)/A >= Y; 0 if there is none. */
static int at_least(i128 P, i128 Q, i128 A, i128 Y, i128 *lo_u, i128 *hi_u)
{
    i128 d = Q - P, rem;
    if (d == 0 || Y <= (d > 0 ? P : Q))
        return P >= Y || d != 0;
    if (Y > (d > 0 ? Q : P))
        return 0;
    if (d > 0) { /* (Y - P)*A <= d*A < 2**126 */
        i128 u = ceil_div((Y - P) * A, d);
        *lo_u = u > *lo_u ? u : *lo_u;
    } else {
        i128 u = floor_div((P - Y) * A, -d, &rem);
        *hi_u = u < *hi_u ? u : *hi_u;
    }
    return 1;
}

/* The planes i (m = m0 + s*i) of [*first, *last] that can hold a kept voxel; `plane0` is
 * the voxel on plane 0 (for the still axes). 0 when none can. */
static int clip_planes(const RSeg *g, const Box *box, int64_t m0, int64_t s,
                       const int64_t *plane0, int64_t *first, int64_t *last)
{
    int a = g->a;
    i128 S = (i128)1 << g->F, H = S / 2, A = abs64(g->Q[a] - g->P[a]);
    i128 lo_i = *first, hi_i = *last, lo_u = 0, hi_u = A;
    i128 i0 = s > 0 ? (i128)box->lo[a] - m0 : (i128)m0 - ((i128)box->hi[a] - 1);
    i128 i1 = s > 0 ? (i128)box->hi[a] - 1 - m0 : (i128)m0 - box->lo[a];
    lo_i = i0 > lo_i ? i0 : lo_i;
    hi_i = i1 < hi_i ? i1 : hi_i;
    for (int k = 0; k < g->dim; k++) {
        if (k == a)
            continue;
        if (g->P[k] == g->Q[k]) {
            if (plane0[k] < box->lo[k] || plane0[k] >= box->hi[k])
                return 0;
            continue;
        }
        i128 Y_lo = (i128)box->lo[k] * S - H, Y_hi = (i128)box->hi[k] * S - H;
        if (!at_least(g->P[k], g->Q[k], A, Y_lo, &lo_u, &hi_u) ||
            !at_least(-(i128)g->P[k], -(i128)g->Q[k], A, -Y_hi, &lo_u, &hi_u))
            return 0;
    }
    i128 u0 = s * ((i128)m0 * S - g->P[a]), rem; /* plane i is at u0 + i*S */
    i128 j0 = ceil_div(lo_u - u0, S), j1 = floor_div(hi_u - u0, S, &rem);
    lo_i = j0 > lo_i ? j0 : lo_i;
    hi_i = j1 < hi_i ? j1 : hi_i;
    if (lo_i > hi_i)
        return 0;
    *first = (int64_t)lo_i;
    *last = (int64_t)hi_i;
    return 1;
}

/* The line's voxels in the box, the line's last voxel left out unless `endpoint`. */
static void line_clipped(const RSeg *g, const Box *box, int endpoint, Sink *o)
{
    int64_t start[3], end[3], v0[3], vn[3], m0, s;
    end_voxels(g, start, end);
    int64_t n = planes(g, &m0, &s), first = 0;
    Planes w;
    if (n) {
        planes_at(g, &w, m0, s);
        plane_voxel(g, &w, v0);
        first = same(g->dim, start, v0); /* plane 0 repeats V_start: not listed */
        planes_at(g, &w, m0 + s * (n - 1), s);
        plane_voxel(g, &w, vn);
    }
    int has_end = !same(g->dim, end, n ? vn : start), has_start = 1;
    int64_t last = n - 1;
    if (!endpoint) { /* the line's last voxel: V_end, else the last listed plane or V_start */
        if (has_end)
            has_end = 0;
        else if (n > first)
            last = n - 2;
        else
            has_start = 0;
    }
    if (has_start)
        sink_put(o, start);
    if (first <= last && (!box || clip_planes(g, box, m0, s, v0, &first, &last))) {
        planes_at(g, &w, m0 + s * first, s);
        for (int64_t i = first; i <= last; i++) {
            plane_voxel(g, &w, v0);
            sink_put(o, v0);
            planes_next(g, &w);
        }
    }
    if (has_end)
        sink_put(o, end);
}

/* ---- the 6-connected walk ---- */

static int64_t walk_length(const RSeg *g)
{
    int64_t n = 1, count;
    i128 first;
    for (int k = 0; k < g->dim; k++) {
        axis_start(g->P[k], g->Q[k], g->F, &count, &first);
        n += count;
    }
    return n;
}

/* Whether axis l moves before axis k at a corner at time num_k / A_k (spec/corners.py). */
static int first_at_corner(int corners, int forward, int l, int k, i128 num_k, i128 A_k)
{
    if (corners != 0)
        return RANKS[corners][l] < RANKS[corners][k];
    i128 twice = 2 * num_k;
    int increasing = twice < A_k || (twice == A_k && forward);
    return increasing ? l < k : l > k;
}

static int lex_forward(const RSeg *g)
{
    for (int k = 0; k < g->dim; k++)
        if (g->P[k] != g->Q[k])
            return g->P[k] < g->Q[k];
    return 1;
}

static int64_t walk_fill(const RSeg *g, int64_t *const *rows, int64_t at)
{
    i128 S = (i128)1 << g->F, num[3] = {0, 0, 0}, A[3] = {0, 0, 0}, E[3][3];
    int64_t left[3] = {0, 0, 0}, s[3] = {1, 1, 1}, v[3] = {0, 0, 0};
    int forward = lex_forward(g), dim = g->dim, corners = g->ties;
    int64_t total = 0;
    for (int k = 0; k < dim; k++) {
        v[k] = axis_start(g->P[k], g->Q[k], g->F, &left[k], &num[k]);
        s[k] = g->Q[k] >= g->P[k] ? 1 : -1;
        A[k] = abs64(g->Q[k] - g->P[k]);
        total += left[k];
    }
    for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++)
            E[k][l] = num[k] * A[l] - num[l] * A[k];
    put(rows, dim, v, at++);
    for (int64_t i = 0; i < total; i++) {
        int best = -1;
        for (int l = 0; l < dim; l++) {
            if (!left[l])
                continue;
            if (best < 0 || E[best][l] > 0 ||
                (E[best][l] == 0 && first_at_corner(corners, forward, l, best, num[best],
                                                    A[best])))
                best = l;
        }
        left[best] -= 1;
        v[best] += s[best];
        num[best] += S;
        for (int l = 0; l < 3; l++) {
            E[best][l] += S * A[l];
            E[l][best] = -E[best][l];
        }
        put(rows, dim, v, at++);
    }
    return at;
}

/* ---- the walk clipped to a box, from the last voxel before it enters ----
 *
 * Axis k is inside the box while its crossings done c_k lie in [in_k, out_k] (the walk is
 * monotone on each axis), so the walk is in the box on one run of steps: after the
 * crossing that brings the last axis in (time T_in) and before the first that takes an
 * axis out (T_out). The walk restarts from its exact state just before T_in (every
 * crossing earlier than T_in done: counted per axis with one division) and runs the
 * steps up to T_out, its corners ordered as always; the sink keeps those in the box. */

/* How many of axis k's crossings (the first at time first_k / A_k, then every S / A_k)
 * come before the time tn / td (or at it too, when `or_at`). */
static int64_t crossings_before(i128 first_k, i128 A_k, int64_t count_k, i128 S, i128 tn,
                                i128 td, int or_at)
{
    if (count_k == 0)
        return 0;
    i128 rem, x = tn * A_k - first_k * td; /* j crosses before <=> j*S*td < x */
    i128 j = floor_div(x, S * td, &rem);
    i128 n = or_at || rem != 0 ? j + 1 : j;
    return n < 0 ? 0 : (n > count_k ? count_k : (int64_t)n);
}

/* The crossings each axis may have done inside the box: [*in_k, *out_k]; 0 if none. */
static int axis_window(int64_t v0, int64_t s, int64_t count, i128 lo, i128 hi,
                       int64_t *in, int64_t *out)
{
    i128 a = s > 0 ? lo - v0 : (i128)v0 - (hi - 1);
    i128 b = s > 0 ? hi - 1 - v0 : (i128)v0 - lo;
    a = a < 0 ? 0 : a;
    b = b > count ? count : b;
    if (a > b)
        return 0;
    *in = (int64_t)a, *out = (int64_t)b;
    return 1;
}

/* The walk's state, restarted inside the segment. */
typedef struct {
    i128 num[3], A[3], E[3][3];
    int64_t left[3], s[3], v[3];
    int64_t skipped, steps, remaining; /* crossings before the restart, to run, left */
} Run;

/* The walk restarted just before it enters `box` widened by `widen` on every side (box
 * NULL: at its start), with r->steps its crossings up to the one that takes it out; 0
 * when it is never inside. */
static int walk_run(const RSeg *g, const Box *box, int widen, Run *r)
{
    i128 S = (i128)1 << g->F, first[3] = {0, 0, 0};
    int64_t count[3] = {0, 0, 0}, in[3] = {0, 0, 0}, out[3] = {0, 0, 0};
    i128 tin_n = 0, tin_d = 1, tout_n = 1, tout_d = 0; /* T_in = 0, T_out = never */
    *r = (Run){.skipped = 0};
    for (int k = 0; k < 3; k++)
        r->s[k] = 1;
    for (int k = 0; k < g->dim; k++) {
        r->v[k] = axis_start(g->P[k], g->Q[k], g->F, &count[k], &first[k]);
        r->s[k] = g->Q[k] >= g->P[k] ? 1 : -1;
        r->A[k] = abs64(g->Q[k] - g->P[k]);
        if (!box)
            in[k] = 0, out[k] = count[k];
        else if (!axis_window(r->v[k], r->s[k], count[k], (i128)box->lo[k] - widen,
                              (i128)box->hi[k] + widen, &in[k], &out[k]))
            return 0;
        i128 t_in = first[k] + (in[k] - 1) * S, t_out = first[k] + out[k] * S;
        if (in[k] > 0 && t_in * tin_d > tin_n * r->A[k]) /* later than T_in */
            tin_n = t_in, tin_d = r->A[k];
        if (out[k] < count[k] && (tout_d == 0 || t_out * tout_d < tout_n * r->A[k]))
            tout_n = t_out, tout_d = r->A[k];
    }
    if (tout_d != 0 && tin_n * tout_d > tout_n * tin_d) /* out before in: nothing kept */
        return 0;
    for (int k = 0; k < g->dim; k++) {
        int64_t done = crossings_before(first[k], r->A[k], count[k], S, tin_n, tin_d, 0);
        int64_t until = tout_d == 0 ? count[k]
                                    : crossings_before(first[k], r->A[k], count[k], S, tout_n,
                                                       tout_d, 1);
        r->v[k] += r->s[k] * done;
        r->num[k] = first[k] + done * S;
        r->left[k] = count[k] - done;
        r->skipped += done;
        r->steps += until - done;
        r->remaining += r->left[k];
    }
    for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++)
            r->E[k][l] = r->num[k] * r->A[l] - r->num[l] * r->A[k];
    return 1;
}

/* Axis k moves: one crossing done. */
static void run_move(const RSeg *g, Run *r, int k)
{
    i128 S = (i128)1 << g->F;
    r->left[k] -= 1, r->remaining -= 1, r->steps -= 1;
    r->v[k] += r->s[k];
    r->num[k] += S;
    for (int l = 0; l < g->dim; l++)
        if (l != k)
            r->E[k][l] += S * r->A[l], r->E[l][k] = -r->E[k][l];
}

/* The axis whose next crossing comes first (ties: the one the policy moves first;
 * corners < 0: the lowest of them). */
static int run_next(const RSeg *g, const Run *r, int corners, int forward)
{
    int best = -1;
    for (int l = 0; l < g->dim; l++)
        if (r->left[l] && (best < 0 || r->E[best][l] > 0 ||
                           (corners >= 0 && r->E[best][l] == 0 &&
                            first_at_corner(corners, forward, l, best, r->num[best],
                                            r->A[best]))))
            best = l;
    return best;
}

static void walk_clipped(const RSeg *g, const Box *box, int endpoint, Sink *o)
{
    Run r;
    int forward = lex_forward(g);
    if (!walk_run(g, box, 0, &r))
        return;
    if (endpoint || r.remaining > 0)
        sink_put(o, r.v);
    while (r.steps > 0) {
        run_move(g, &r, run_next(g, &r, g->ties, forward));
        if (endpoint || r.remaining > 0)
            sink_put(o, r.v);
    }
}

/* ---- the supercover ---- */

/* One axis at an event: the voxel coordinates whose cubes hold the point there (one, or
 * two when the coordinate is half way) and which of them is marked (below). `event`: the
 * axis is half way because it moves through a half-integer plane now. */
typedef struct {
    int64_t val[2];
    int mark[2], n, event;
} Cubes;

enum { AT_P, INSIDE, AT_Q };

/* The voxels first touched at one event (spec.real_supercover: the cubes holding S(t_e),
 * less those holding S just before), in the spec's order: by t_last, then lexicographic,
 * ascending when forward. The point's cubes are the product of the axes' values.
 * At p every voxel is new; those with a marked value (the cube behind p on an axis that
 * leaves it at once) have t_last = 0 and come first. Inside, the axes crossing now hold
 * {before, after (marked)}: a voxel is new when some value is marked, and t_last = t_e
 * (first) unless every crossing axis has moved. At q the axes on a face hold {before,
 * beyond (marked)}: new when marked, all with t_last = 1. Other voxels of one group share
 * their t_last (the next event), so the two groups are the whole order. */
static void event_voxels(Sink *o, Cubes *ax, int forward, int when)
{
    int dim = o->dim, n = 1;
    for (int k = 0; k < dim; k++) {
        Cubes *x = &ax[k];
        if (x->n == 2 && (x->val[0] > x->val[1]) == forward) {
            int64_t v = x->val[0];
            int m = x->mark[0];
            x->val[0] = x->val[1], x->mark[0] = x->mark[1];
            x->val[1] = v, x->mark[1] = m;
        }
        n *= x->n;
    }
    for (int pass = 0; pass < 2; pass++)
        for (int i = 0; i < n; i++) {
            int64_t v[3];
            int marked = 0, unmoved = 0, rest = i;
            for (int k = dim - 1; k >= 0; k--) { /* axis 0 varies slowest: lexicographic */
                int c = rest % ax[k].n;
                rest /= ax[k].n;
                v[k] = ax[k].val[c];
                marked |= ax[k].mark[c];
                unmoved |= ax[k].event && !ax[k].mark[c];
            }
            if (when != AT_P && !marked)
                continue;
            int early = when == AT_P ? marked : (when == INSIDE ? unmoved : 0);
            if (early == (pass == 0))
                sink_put(o, v);
        }
}

/* Whether X/S is half way between two integers. */
static int half_way(const RSeg *g, int64_t X)
{
    return ((X + ((int64_t)1 << (g->F - 1))) & (((int64_t)1 << g->F) - 1)) == 0;
}

/* Axis k's cubes away from its own events: the walk's coordinate w, and on a still axis
 * half way (w = c + 1 by the walk's half-open rule) both c and c + 1. */
static void still_cubes(const RSeg *g, int k, int64_t w, Cubes *x)
{
    *x = (Cubes){{w, w}, {0, 0}, 1, 0};
    if (g->P[k] == g->Q[k] && half_way(g, g->P[k]))
        x->val[0] = w - 1, x->n = 2;
}

/* An axis at its own event: here (unmarked) and there (marked). */
static void moving_cubes(int64_t here, int64_t there, Cubes *x)
{
    *x = (Cubes){{here, there}, {0, 1}, 2, 1};
}

/* The supercover into o (spec.real_supercover): the walk's events (the crossings of the
 * half-integer planes strictly inside, equal times together) between t = 0 and t = 1.
 * With a box, the events whose walk voxel before them lies in the box widened by 1 (a
 * voxel first touched at an event is within 1 of it on every axis, so no other event
 * touches the box): the walk restarts before them (walk_run), p's and q's events only
 * when the run holds them. */
static void super_run(const RSeg *g, Sink *o)
{
    Run r;
    int forward = lex_forward(g), dim = g->dim, moving = 0;
    Cubes ax[3];
    if (!walk_run(g, o->box, 1, &r))
        return;
    for (int k = 0; k < dim; k++) {
        moving |= r.A[k] != 0;
        still_cubes(g, k, r.v[k], &ax[k]);
        if (r.A[k] && half_way(g, g->P[k])) /* the walk starts on the side it moves to */
            moving_cubes(r.v[k], r.v[k] - r.s[k], &ax[k]);
    }
    if (r.skipped == 0)
        event_voxels(o, ax, forward, AT_P);
    while (r.steps > 0) {
        int best = run_next(g, &r, -1, forward), now[3] = {0, 0, 0};
        for (int l = 0; l < dim; l++)
            now[l] = r.left[l] && (l == best || r.E[best][l] == 0);
        for (int k = 0; k < dim; k++) {
            still_cubes(g, k, r.v[k], &ax[k]);
            if (now[k])
                moving_cubes(r.v[k], r.v[k] + r.s[k], &ax[k]);
        }
        event_voxels(o, ax, forward, INSIDE);
        for (int k = 0; k < dim; k++)
            if (now[k])
                run_move(g, &r, k);
    }
    if (!moving || r.remaining > 0)
        return;
    for (int k = 0; k < dim; k++) {
        still_cubes(g, k, r.v[k], &ax[k]);
        if (r.A[k] && half_way(g, g->Q[k]))
            moving_cubes(r.v[k], r.v[k] + r.s[k], &ax[k]);
    }
    event_voxels(o, ax, forward, AT_Q);
}

/* ---- float baselines: timed and compared by `voxline bench --endpoints float64`, never
 * used for a result ----
 *
 * float_line: the definition's structure written in doubles as a user would: end voxels
 * floor(x + 0.5), the planes strictly inside, each minor coordinate stepped by
 * d_k / |d_a| per plane and rounded by floor(x + 0.5) (a tie goes up: the "ceil"
 * policy), a voxel equal to the one before dropped. float_walk: Amanatides-Woo in
 * doubles: start voxel floor(p + 0.5), tMax_k the time of the first plane, tDelta_k =
 * 1/|d_k|, move the smallest tMax while it is < 1 (`<` comparisons: a tie moves the
 * later axis, the policy "zyx"). Both write through `emit` (rows NULL: count only). */
static int64_t emit(int64_t *const *rows, int dim, const int64_t *v, int64_t *last, int64_t at,
                    int dedupe)
{
    if (dedupe && at > 0 && same(dim, v, last))
        return at;
    if (rows)
        put(rows, dim, v, at);
    memcpy(last, v, 3 * sizeof(int64_t));
    return at + 1;
}

static int64_t float_line(const double *p, const double *q, int dim, int64_t *const *rows)
{
    int64_t v[3] = {0, 0, 0}, last[3] = {0, 0, 0}, n = 0;
    double d[3] = {0, 0, 0}, x[3] = {0, 0, 0}, slope[3] = {0, 0, 0};
    int a = 0;
    for (int k = 0; k < dim; k++) {
        d[k] = q[k] - p[k];
        if (fabs(d[k]) > fabs(d[a]))
            a = k;
        v[k] = (int64_t)floor(p[k] + 0.5);
    }
    n = emit(rows, dim, v, last, n, 0);
    if (d[a] != 0) {
        int64_t s = d[a] > 0 ? 1 : -1;
        int64_t m0 = s > 0 ? (int64_t)floor(p[a]) + 1 : (int64_t)ceil(p[a]) - 1;
        int64_t m1 = s > 0 ? (int64_t)ceil(q[a]) - 1 : (int64_t)floor(q[a]) + 1;
        for (int k = 0; k < dim; k++) {
            slope[k] = d[k] / fabs(d[a]);
            x[k] = p[k] + ((double)m0 - p[a]) / d[a] * d[k];
        }
        for (int64_t m = m0; (m1 - m) * s >= 0; m += s) {
            for (int k = 0; k < dim; k++) {
                v[k] = k == a ? m : (int64_t)floor(x[k] + 0.5);
                x[k] += slope[k];
            }
            n = emit(rows, dim, v, last, n, 1);
        }
    }
    for (int k = 0; k < dim; k++)
        v[k] = (int64_t)floor(q[k] + 0.5);
    return emit(rows, dim, v, last, n, 1);
}

static int64_t float_walk(const double *p, const double *q, int dim, int64_t *const *rows)
{
    int64_t v[3] = {0, 0, 0}, last[3] = {0, 0, 0}, step[3] = {1, 1, 1}, n = 0;
    double t_max[3] = {INFINITY, INFINITY, INFINITY}, t_delta[3] = {0, 0, 0};
    for (int k = 0; k < dim; k++) {
        double d = q[k] - p[k];
        v[k] = (int64_t)floor(p[k] + 0.5);
        step[k] = d > 0 ? 1 : -1;
        if (d != 0) {
            t_delta[k] = 1.0 / fabs(d);
            t_max[k] = ((double)v[k] + 0.5 * (double)step[k] - p[k]) / d;
        }
    }
    n = emit(rows, dim, v, last, n, 0);
    for (;;) {
        int k = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2)
                                    : (t_max[1] < t_max[2] ? 1 : 2);
        if (!(t_max[k] < 1.0))
            break;
        v[k] += step[k];
        t_max[k] += t_delta[k];
        n = emit(rows, dim, v, last, n, 0);
    }
    return n;
}

/* float_lines(family, starts, ends, m, dim, offsets or None, rows or lengths): family 0
 * the float line, 1 the float walk, on float64 (m, dim) endpoints; with offsets None
 * writes each row's count into `lengths`, else the voxels into the (dim, total) rows. */
static PyObject *py_float_lines(PyObject *self, PyObject *args)
{
    (void)self;
    PyObject *so, *eo, *oo, *ro, *result = NULL;
    int family, dim;
    Py_ssize_t m;
    if (!PyArg_ParseTuple(args, "iOOniOO", &family, &so, &eo, &m, &dim, &oo, &ro))
        return NULL;
    if ((dim != 2 && dim != 3) || m < 0) {
        PyErr_SetString(PyExc_ValueError, "dim must be 2 or 3");
        return NULL;
    }
    Buf s = {.held = 0}, e = {.held = 0}, o = {.held = 0}, r = {.held = 0};
    if (get_buffer(so, &s, 0, 8, m * dim, "starts") < 0 ||
        get_buffer(eo, &e, 0, 8, m * dim, "ends") < 0)
        goto done;
    const double *P = s.view.buf, *Q = e.view.buf;
    if (oo == Py_None) {
        if (get_buffer(ro, &r, 1, 8, m, "lengths") < 0)
            goto done;
        int64_t *lengths = r.view.buf;
        for (Py_ssize_t j = 0; j < m; j++)
            lengths[j] = family == 0 ? float_line(P + j * dim, Q + j * dim, dim, NULL)
                                     : float_walk(P + j * dim, Q + j * dim, dim, NULL);
    } else {
        if (get_buffer(oo, &o, 0, 8, m + 1, "offsets") < 0)
            goto done;
        const int64_t *offs = o.view.buf;
        int64_t total = offs[m];
        if (get_buffer(ro, &r, 1, 8, dim * total, "rows") < 0)
            goto done;
        int64_t *base = r.view.buf;
        Py_BEGIN_ALLOW_THREADS
        for (Py_ssize_t j = 0; j < m; j++) {
            int64_t *rows[3] = {base + offs[j], base + total + offs[j],
                                base + 2 * total + offs[j]};
            if (family == 0)
                float_line(P + j * dim, Q + j * dim, dim, rows);
            else
                float_walk(P + j * dim, Q + j * dim, dim, rows);
        }
        Py_END_ALLOW_THREADS
    }
    result = Py_NewRef(Py_None);
done:
    release(&s);
    release(&e);
    release(&o);
    release(&r);
    return result;
}

/* ---- the Python entry points ---- */

typedef struct {
    int family, policy, dim, endpoint;
    Py_ssize_t m;
    Buf P, Q, F;
    Box box;
} Batch;

/* The box of a batch: lo, hi int64 sequences of dim entries, or None (no box). */
static int read_box(PyObject *lo, PyObject *hi, int dim, Box *box)
{
    box->on = lo != Py_None;
    if (!box->on)
        return 0;
    Buf l = {.held = 0}, h = {.held = 0};
    int status = -1;
    if (get_buffer(lo, &l, 0, 8, dim, "lo") == 0 && get_buffer(hi, &h, 0, 8, dim, "hi") == 0) {
        memcpy(box->lo, l.view.buf, dim * sizeof(int64_t));
        memcpy(box->hi, h.view.buf, dim * sizeof(int64_t));
        status = 0;
    }
    release(&l);
    release(&h);
    return status;
}

/* (family, P, Q, F, m, dim, policy, out[, offsets][, threads[, lo, hi, endpoint]]): P, Q
 * int64 (m, dim), F int64 (m,); policy: the ties (line), the corners (walk), or 1 for
 * endpoint=False (supercover); threads 1 when left out; lo, hi: the box (None: none) and
 * endpoint (the line's and walk's last voxel kept), by default None, None, True. */
static int read_batch(PyObject *args, Batch *b, PyObject **rest, int nrest, int *threads)
{
    PyObject *po, *qo, *fo, *more[6] = {NULL, NULL, NULL, NULL, NULL, NULL};
    if (!PyArg_ParseTuple(args, "iOOOnii|OOOOOO", &b->family, &po, &qo, &fo, &b->m, &b->dim,
                          &b->policy, &more[0], &more[1], &more[2], &more[3], &more[4],
                          &more[5]))
        return -1;
    for (int i = 0; i < nrest; i++)
        if (!more[i]) {
            PyErr_SetString(PyExc_TypeError, "missing argument");
            return -1;
        }
    memcpy(rest, more, nrest * sizeof *rest);
    long wanted = more[nrest] ? PyLong_AsLong(more[nrest]) : 1;
    if (wanted == -1 && PyErr_Occurred())
        return -1;
    *threads = wanted < 1 ? 1 : (wanted > MAX_THREADS ? MAX_THREADS : (int)wanted);
    b->endpoint = more[nrest + 3] ? PyObject_IsTrue(more[nrest + 3]) : 1;
    if (b->endpoint < 0)
        return -1;
    int policies = b->family == LINE ? NTIES : (b->family == WALK ? NCORNERS : 2);
    if ((b->dim != 2 && b->dim != 3) || b->m < 0 || b->family < LINE || b->family > SUPER ||
        b->policy < 0 || b->policy >= policies) {
        PyErr_SetString(PyExc_ValueError, "family, dim (2, 3) or policy out of range");
        return -1;
    }
    if (read_box(more[nrest + 1] ? more[nrest + 1] : Py_None,
                 more[nrest + 2] ? more[nrest + 2] : Py_None, b->dim, &b->box) < 0)
        return -1;
    if (get_buffer(po, &b->P, 0, 8, b->m * b->dim, "P") < 0 ||
        get_buffer(qo, &b->Q, 0, 8, b->m * b->dim, "Q") < 0 ||
        get_buffer(fo, &b->F, 0, 8, b->m, "F") < 0)
        return -1;
    return 0;
}

static void release_batch(Batch *b)
{
    release(&b->P);
    release(&b->Q);
    release(&b->F);
}

static int row(const Batch *b, Py_ssize_t j, RSeg *g)
{
    const int64_t *P = b->P.view.buf, *Q = b->Q.view.buf, *F = b->F.view.buf;
    return rseg_init(g, b->dim, b->policy, P + j * b->dim, Q + j * b->dim, F[j]);
}

/* Whether a row goes through a sink: the supercover, and every clipped line or walk. */
static int sunk(const Batch *b)
{
    return b->family == SUPER || b->box.on || !b->endpoint;
}

static void row_sink(const Batch *b, const RSeg *g, Sink *o)
{
    if (b->family == LINE)
        line_clipped(g, o->box, b->endpoint, o);
    else if (b->family == WALK)
        walk_clipped(g, o->box, b->endpoint, o);
    else
        super_run(g, o);
}

static Sink sink_of(const Batch *b, const RSeg *g, int64_t *const *rows, int64_t at,
                    int64_t limit)
{
    return (Sink){.rows = rows, .at = at, .limit = limit, .dim = g->dim,
                  .drop_q = b->family == SUPER && b->policy, .over = 0, .g = g,
                  .box = b->box.on ? &b->box : NULL};
}

static int64_t row_length(const Batch *b, const RSeg *g)
{
    if (!sunk(b))
        return b->family == LINE ? line_length(g) : walk_length(g);
    Sink o = sink_of(b, g, NULL, 0, 0);
    row_sink(b, g, &o);
    return o.at;
}

/* Row j's voxels into columns lo..hi-1 of rows; 0 when they are not hi - lo voxels
 * (nothing is written past hi: the line's and walk's counts are checked first, a sink
 * stops at its limit). */
static int row_fill(const Batch *b, const RSeg *g, int64_t *const *rows, int64_t lo,
                    int64_t hi)
{
    if (sunk(b)) {
        Sink o = sink_of(b, g, rows, lo, hi);
        row_sink(b, g, &o);
        return !o.over && o.at == hi;
    }
    if (row_length(b, g) != hi - lo)
        return 0;
    return (b->family == LINE ? line_fill(g, rows, lo) : walk_fill(g, rows, lo)) == hi;
}

/* One thread's rows first..stop-1: their lengths (lengths != NULL) or their voxels. */
typedef struct {
    const Batch *b;
    int64_t *lengths;
    const int64_t *offs;
    int64_t *rows[3];
    int64_t total;
    Py_ssize_t first, stop;
    int bad;
} Job;

static void *run_job(void *arg)
{
    Job *job = arg;
    const int64_t *offs = job->offs;
    for (Py_ssize_t j = job->first; j < job->stop && !job->bad; j++) {
        RSeg g;
        int inside = row(job->b, j, &g);
        if (job->lengths) {
            job->lengths[j] = inside ? row_length(job->b, &g) : -1;
            continue;
        }
        if (!inside)
            continue;
        if (offs[j] < 0 || offs[j + 1] < offs[j] || offs[j + 1] > job->total ||
            !row_fill(job->b, &g, job->rows, offs[j], offs[j + 1]))
            job->bad = 1;
    }
    return NULL;
}

/* Split rows 0..m-1 into `count` jobs of about equal work (weights: the offsets, or one
 * per row), run them (the first on this thread) with the GIL released; 0 if a job saw
 * offsets that do not match its rows. */
static int run_batch(const Batch *b, int count, int64_t *lengths, const int64_t *offs,
                     int64_t *base, int64_t total)
{
    Job jobs[MAX_THREADS];
    if (count > b->m)
        count = b->m > 0 ? (int)b->m : 1;
    Py_ssize_t next = 0;
    for (int t = 0; t < count; t++) {
        Py_ssize_t stop = t == count - 1 ? b->m : next;
        if (offs) /* job t ends where the voxels pass (t+1)/count of the total */
            while (stop < b->m && offs[stop] * (i128)count < (i128)total * (t + 1))
                stop++;
        else
            stop = t == count - 1 ? b->m : (Py_ssize_t)((i128)b->m * (t + 1) / count);
        jobs[t] = (Job){b, lengths, offs, {base, base + total, base + 2 * total}, total,
                        next, stop, 0};
        next = stop;
    }
    int bad = 0;
    Py_BEGIN_ALLOW_THREADS
    run_jobs(run_job, jobs, sizeof jobs[0], count);
    Py_END_ALLOW_THREADS
    for (int t = 0; t < count; t++)
        bad |= jobs[t].bad;
    return !bad;
}

/* lengths(family, P, Q, F, m, dim, policy, lengths, threads): voxels per row; -1 for a
 * row outside the domain (the caller computes it another way). */
static PyObject *py_lengths(PyObject *self, PyObject *args)
{
    (void)self;
    Batch b = {.P.held = 0, .Q.held = 0, .F.held = 0, .box.on = 0};
    Buf out = {.held = 0};
    PyObject *rest[1], *result = NULL;
    int threads;
    if (read_batch(args, &b, rest, 1, &threads) < 0 ||
        get_buffer(rest[0], &out, 1, 8, b.m, "lengths") < 0)
        goto done;
    run_batch(&b, threads, out.view.buf, NULL, NULL, 0);
    result = Py_NewRef(Py_None);
done:
    release_batch(&b);
    release(&out);
    return result;
}

/* fill(family, P, Q, F, m, dim, policy, offsets, rows, threads): row j's voxels into
 * columns offsets[j].. of the int64 (dim, total) array rows, the rows split over up to
 * `threads` threads by voxel count (each row written by one thread: the same result for
 * any count); rows outside the domain are skipped. */
static PyObject *py_fill(PyObject *self, PyObject *args)
{
    (void)self;
    Batch b = {.P.held = 0, .Q.held = 0, .F.held = 0, .box.on = 0};
    Buf offsets = {.held = 0}, out = {.held = 0};
    PyObject *rest[2], *result = NULL;
    int threads;
    if (read_batch(args, &b, rest, 2, &threads) < 0 ||
        get_buffer(rest[0], &offsets, 0, 8, b.m + 1, "offsets") < 0)
        goto done;
    const int64_t *offs = offsets.view.buf;
    int64_t total = offs[b.m];
    if (total < 0) {
        PyErr_SetString(PyExc_ValueError, "offsets[m] must be >= 0");
        goto done;
    }
    if (get_buffer(rest[1], &out, 1, 8, b.dim * total, "rows") < 0)
        goto done;
    if (!run_batch(&b, threads, NULL, offs, out.view.buf, total))
        PyErr_SetString(PyExc_ValueError, "offsets do not match the rows' lengths");
    else
        result = Py_NewRef(Py_None);
done:
    release_batch(&b);
    release(&offsets);
    release(&out);
    return result;
}

static PyObject *py_build_info(PyObject *self, PyObject *unused)
{
    (void)self;
    (void)unused;
    return Py_BuildValue("{s:s,s:s,s:i,s:L}", "compiler", VOXLINE_CC, "cflags", VOXLINE_CFLAGS,
                         "max_shift", MAX_SHIFT, "coord_limit", (long long)COORD_LIMIT);
}

static PyMethodDef methods[] = {
    {"float_lines", py_float_lines, METH_VARARGS, "The float baselines (bench only)."},
    {"lengths", py_lengths, METH_VARARGS, "Voxels per row of a real batch (-1: outside)."},
    {"fill", py_fill, METH_VARARGS, "Write a real batch's voxels into int64 rows."},
    {"build_info", py_build_info, METH_NOARGS, "How this module was built, and its domain."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "voxline.fast._real",
                                    "Lines and walks with real (dyadic) endpoints, exact.", -1,
                                    methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__real(void) { return PyModule_Create(&module); }
