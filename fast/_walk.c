/*
 * voxline.fast._walk: the 6-connected walk and the supercover of a segment, in plain C99
 * (plus the compiler's 128-bit integers).
 *
 * One idea: an exact integer Amanatides-Woo. The segment p -> q (integer endpoints,
 * a_k = |q_k - p_k|, s_k = sign) crosses the half-integer planes of axis k at the times
 * t = num / (2 a_k), num = 1, 3, ..., 2 a_k - 1 (docs: spec/traversal definitions). With
 * c_k crossings of axis k done, the next one is at num_k = 2 c_k + 1, and for two axes
 *
 *     E(k, l) = num_k * a_l - num_l * a_k      (t_k <= t_l  <=>  E(k, l) <= 0)
 *
 * A move on axis k adds 2 a_l to E(k, l) and 2 a_k to E(l, k) = -E(k, l): one addition
 * per pair and per move, no division, no floating point. An axis with a_k = 0 never
 * moves (E(l, k) = -a_l * num_k... < 0 for every moving l), and an axis that made its
 * a_k moves has num_k / 2a_k > 1, later than every crossing left: the loop runs exactly
 * N = sum a_k moves and never needs a bound check.
 *
 * Corner policies (the order of moves at one instant). The loop always prefers axis
 * 0, then 1, then 2 of its *labels*; a policy is a relabelling of the axes: "xyz" is
 * (0, 1, 2), "zyx" is (2, 1, 0). "symmetric" is three phases: the A = sum floor(a_k/2)
 * crossings before t = 1/2 in increasing index order, the crossings at t = 1/2 (the
 * axes with odd a_k) in increasing order if p <= q lexicographically, else
 * decreasing, then the rest in decreasing order. Each phase starts from the counts c_k
 * alone, so a walk can start at any index (clipping) in O(D^2).
 *
 * Range. |E| <= (2 a + 1) a for a = max a_k: with a <= 2**30 the loop runs on int64
 * (E_FAST), else on __int128 while a_k and N < 2**62 (checked: MAX_DELTA); Python sends any
 * other segment to its exact path (fast/walks.py). Voxel coordinates stay between p
 * and q. Inputs are copied before the GIL is released.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <pthread.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#ifndef __SIZEOF_INT128__
#error "voxline.fast._walk needs a compiler with __int128 (gcc, clang)"
#endif
typedef __int128 i128;

#ifndef VOXLINE_CC
#define VOXLINE_CC "unknown"
#endif
#ifndef VOXLINE_CFLAGS
#define VOXLINE_CFLAGS "unknown"
#endif

#define MAX_DELTA ((int64_t)1 << 62) /* every a_k < MAX_DELTA */
#define FAST_DELTA ((int64_t)1 << 30) /* every a_k <= FAST_DELTA: int64 errors */
#define MAX_THREADS 256
#define CHUNK 2048 /* voxels per block of rasterize */

enum { WALK, SUPERCOVER };
/* Policies: 0 symmetric, then the axis orders in the order of PERMS. */
#define NPOLICIES 7
static const int PERMS[NPOLICIES][3] = {
    {0, 1, 2}, {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
static const int ASCENDING[3] = {0, 1, 2}, DESCENDING[3] = {2, 1, 0};

typedef struct {
    int dim;       /* 2 or 3 */
    int policy;    /* 0 symmetric, 1..6 an axis order */
    int ascending; /* p <= q lexicographically (the midpoint chain, supercover ties) */
    int64_t p[3], a[3], s[3];
    int64_t n; /* moves: sum a_k */
} Seg;

/* Fill g from p, q (D = dim); 0 when a difference is outside the C range. */
static int seg_init(Seg *g, int dim, int policy, const int64_t *p, const int64_t *q)
{
    g->dim = dim;
    g->policy = policy;
    g->ascending = 1;
    i128 n = 0;
    int decided = 0;
    for (int k = 0; k < 3; k++) {
        g->p[k] = k < dim ? p[k] : 0;
        i128 d = k < dim ? (i128)q[k] - p[k] : 0;
        i128 a = d < 0 ? -d : d;
        if (a >= MAX_DELTA)
            return 0;
        g->a[k] = (int64_t)a;
        g->s[k] = d < 0 ? -1 : 1;
        n += a;
        if (!decided && d != 0) {
            g->ascending = d > 0;
            decided = 1;
        }
    }
    g->n = (int64_t)(n < MAX_DELTA ? n : 0);
    return n < MAX_DELTA;
}

/* The rank of axis k in the policy's fixed order (axis-order policies). */
static int rank_of(int policy, int k)
{
    for (int r = 0; r < 3; r++)
        if (PERMS[policy][r] == k)
            return r;
    return 3;
}

/* Whether axis l moves before axis k when both cross at the time (2j - 1) / 2a_k. */
static int moves_before(const Seg *g, int l, int k, int64_t j)
{
    if (g->policy != 0)
        return rank_of(g->policy, l) < rank_of(g->policy, k);
    i128 num = 2 * (i128)j - 1;
    if (num != g->a[k])
        return num < g->a[k] ? l < k : l > k;
    return g->ascending ? l < k : l > k;
}

/* The counts c at the walk index right after the j-th move on axis k (1 <= j <= a_k);
 * returns that index. For l != k, c_l is the number of crossings of axis l at times
 * (2i - 1)/2a_l <= (2j - 1)/2a_k, less the one at an equal time if it moves after k. */
static int64_t counts_at_move(const Seg *g, int k, int64_t j, int64_t c[3])
{
    int64_t index = j;
    for (int l = 0; l < 3; l++) {
        if (l == k) {
            c[l] = j;
            continue;
        }
        i128 x = (2 * (i128)j - 1) * g->a[l] + g->a[k], den = 2 * (i128)g->a[k];
        int64_t cl = (int64_t)(x / den);
        if (x % den == 0 && !moves_before(g, l, k, j))
            cl -= 1;
        c[l] = cl;
        index += cl;
    }
    return index;
}

/* ---- the walk loop, on int64 or __int128 errors, into int32 or int64 rows ---- */

#define DEFINE_RUN(NAME, E, T)                                                          \
    static void NAME(const Seg *g, const int *perm, int64_t *c, int64_t steps,         \
                     T *const *rows, int64_t at)                                        \
    {                                                                                   \
        int x = perm[0], y = perm[1];                                                   \
        int64_t vx = g->p[x] + g->s[x] * c[x], vy = g->p[y] + g->s[y] * c[y];          \
        const int64_t sx = g->s[x], sy = g->s[y];                                       \
        const E ax = g->a[x], ay = g->a[y];                                             \
        T *rx = rows[x] + at, *ry = rows[y] + at;                                       \
        E exy = (E)((2 * (i128)c[x] + 1) * ay - (2 * (i128)c[y] + 1) * ax);             \
        if (g->dim == 2) {                                                              \
            for (int64_t i = 0; i < steps; i++) {                                       \
                if (exy <= 0) {                                                         \
                    vx += sx;                                                           \
                    exy += 2 * ay;                                                      \
                } else {                                                                \
                    vy += sy;                                                           \
                    exy -= 2 * ax;                                                      \
                }                                                                       \
                rx[i] = (T)vx;                                                          \
                ry[i] = (T)vy;                                                          \
            }                                                                           \
        } else {                                                                        \
            int z = perm[2];                                                            \
            int64_t vz = g->p[z] + g->s[z] * c[z];                                     \
            const int64_t sz = g->s[z];                                                 \
            const E az = g->a[z];                                                       \
            T *rz = rows[z] + at;                                                       \
            E exz = (E)((2 * (i128)c[x] + 1) * az - (2 * (i128)c[z] + 1) * ax);         \
            E eyz = (E)((2 * (i128)c[y] + 1) * az - (2 * (i128)c[z] + 1) * ay);         \
            for (int64_t i = 0; i < steps; i++) {                                       \
                if (exy <= 0 && exz <= 0) {                                             \
                    vx += sx;                                                           \
                    exy += 2 * ay;                                                      \
                    exz += 2 * az;                                                      \
                } else if (eyz <= 0) {                                                  \
                    vy += sy;                                                           \
                    exy -= 2 * ax;                                                      \
                    eyz += 2 * az;                                                      \
                } else {                                                                \
                    vz += sz;                                                           \
                    exz -= 2 * ax;                                                      \
                    eyz -= 2 * ay;                                                      \
                }                                                                       \
                rx[i] = (T)vx;                                                          \
                ry[i] = (T)vy;                                                          \
                rz[i] = (T)vz;                                                          \
            }                                                                           \
            c[z] = sz * (vz - g->p[z]);                                                 \
        }                                                                               \
        c[x] = sx * (vx - g->p[x]);                                                     \
        c[y] = sy * (vy - g->p[y]);                                                     \
    }

DEFINE_RUN(run_fast32, int64_t, int32_t)
DEFINE_RUN(run_wide32, i128, int32_t)
DEFINE_RUN(run_fast64, int64_t, int64_t)
DEFINE_RUN(run_wide64, i128, int64_t)

/* The same loop for rasterize: each voxel as its byte offset in a grid of strides `st`
 * (one addition per move), so the grid is added to without coordinates. */
#define DEFINE_OFFSETS(NAME, E)                                                         \
    static void NAME(const Seg *g, const int *perm, int64_t *c, int64_t steps,         \
                     Py_ssize_t *offs, const Py_ssize_t *st)                            \
    {                                                                                   \
        int x = perm[0], y = perm[1], z = perm[2];                                      \
        const E ax = g->a[x], ay = g->a[y], az = g->a[z];                               \
        const Py_ssize_t mx = (Py_ssize_t)g->s[x] * st[x], my = (Py_ssize_t)g->s[y] * st[y]; \
        const Py_ssize_t mz = (Py_ssize_t)g->s[z] * st[z];                              \
        Py_ssize_t o = 0;                                                               \
        for (int k = 0; k < g->dim; k++)                                                \
            o += (Py_ssize_t)(g->p[k] + g->s[k] * c[k]) * st[k];                        \
        int64_t nx = 0, ny = 0, nz = 0;                                                 \
        E exy = (E)((2 * (i128)c[x] + 1) * ay - (2 * (i128)c[y] + 1) * ax);             \
        E exz = (E)((2 * (i128)c[x] + 1) * az - (2 * (i128)c[z] + 1) * ax);             \
        E eyz = (E)((2 * (i128)c[y] + 1) * az - (2 * (i128)c[z] + 1) * ay);             \
        for (int64_t i = 0; i < steps; i++) {                                           \
            if (exy <= 0 && exz <= 0) {                                                 \
                o += mx, nx++;                                                          \
                exy += 2 * ay;                                                          \
                exz += 2 * az;                                                          \
            } else if (eyz <= 0) {                                                      \
                o += my, ny++;                                                          \
                exy -= 2 * ax;                                                          \
                eyz += 2 * az;                                                          \
            } else {                                                                    \
                o += mz, nz++;                                                          \
                exz -= 2 * ax;                                                          \
                eyz -= 2 * ay;                                                          \
            }                                                                           \
            offs[i] = o;                                                                \
        }                                                                               \
        c[x] += nx, c[y] += ny, c[z] += nz;                                             \
    }

DEFINE_OFFSETS(offsets_fast, int64_t)
DEFINE_OFFSETS(offsets_wide, i128)

static int fast_errors(const Seg *g)
{
    return g->a[0] <= FAST_DELTA && g->a[1] <= FAST_DELTA && g->a[2] <= FAST_DELTA;
}

/* Rows of int32 or int64 (width 4 or 8), written from column `at` on; width 0: one row
 * of byte offsets (Py_ssize_t) in a grid of strides `strides` (rasterize). */
typedef struct {
    int width;
    void *rows[3];
    const Py_ssize_t *strides;
} Rows;

static void run(const Seg *g, const int *perm, int64_t *c, int64_t steps, Rows *out,
                int64_t at)
{
    if (steps <= 0)
        return;
    int order[3] = {perm[0], perm[1], perm[2]};
    if (g->dim == 2) { /* the order of x and y alone */
        int r = 0;
        for (int i = 0; i < 3; i++)
            if (perm[i] != 2)
                order[r++] = perm[i];
        order[2] = 2;
    }
    perm = order;
    int fast = fast_errors(g);
    if (out->width == 0) /* in D = 2 the third axis has a = 0: it never moves */
        (fast ? offsets_fast : offsets_wide)(g, perm, c, steps, (Py_ssize_t *)out->rows[0] + at,
                                             out->strides);
    else if (out->width == 4) {
        int32_t *r[3] = {out->rows[0], out->rows[1], out->rows[2]};
        (fast ? run_fast32 : run_wide32)(g, perm, c, steps, r, at);
    } else {
        int64_t *r[3] = {out->rows[0], out->rows[1], out->rows[2]};
        (fast ? run_fast64 : run_wide64)(g, perm, c, steps, r, at);
    }
}

static void put(Rows *out, int dim, const int64_t *v, int64_t at)
{
    if (out->width == 0) {
        Py_ssize_t o = 0;
        for (int k = 0; k < dim; k++)
            o += (Py_ssize_t)v[k] * out->strides[k];
        ((Py_ssize_t *)out->rows[0])[at] = o;
        return;
    }
    for (int k = 0; k < dim; k++) {
        if (out->width == 4)
            ((int32_t *)out->rows[k])[at] = (int32_t)v[k];
        else
            ((int64_t *)out->rows[k])[at] = v[k];
    }
}

static void voxel_of(const Seg *g, const int64_t *c, int64_t *v)
{
    for (int k = 0; k < 3; k++)
        v[k] = g->p[k] + g->s[k] * c[k];
}

/* Write the walk's voxels i0..i1 (c: the counts at i0) at columns at, at + 1, ...
 * (the policy's phases, each from the counts alone). */
static void walk_range(const Seg *g, int64_t *c, int64_t i0, int64_t i1, Rows *out,
                       int64_t at)
{
    int64_t v[3];
    voxel_of(g, c, v);
    put(out, g->dim, v, at);
    int64_t i = i0;
    if (g->policy != 0) {
        run(g, PERMS[g->policy], c, i1 - i, out, at + 1);
        return;
    }
    int64_t half = g->a[0] / 2 + g->a[1] / 2 + g->a[2] / 2;
    if (i < half) {
        int64_t steps = (i1 < half ? i1 : half) - i;
        run(g, ASCENDING, c, steps, out, at + 1);
        i += steps;
    }
    int odd[3], m = 0;
    for (int r = 0; r < 3; r++) {
        int k = g->ascending ? r : 2 - r;
        if (g->a[k] % 2)
            odd[m++] = k;
    }
    for (; i < i1 && i < half + m; i++) { /* the crossings at t = 1/2 */
        int k = odd[i - half];
        c[k] += 1;
        voxel_of(g, c, v);
        put(out, g->dim, v, at + 1 + (i - i0));
    }
    run(g, DESCENDING, c, i1 - i, out, at + 1 + (i - i0));
}

/* ---- clipping: the walk's kept index range in O(D^2) ---- */

typedef struct {
    int on;           /* a box is given */
    int64_t lo[3], hi[3]; /* lo_k <= v_k < hi_k (clamped by Python to +-2**62) */
} Box;

/* The first walk index whose axis-k count reaches u, and the counts there; n + 1 if
 * never (0 and zero counts for u <= 0). */
static int64_t first_reaching(const Seg *g, int k, int64_t u, int64_t c[3])
{
    if (u <= 0) {
        c[0] = c[1] = c[2] = 0;
        return 0;
    }
    if (u > g->a[k])
        return g->n + 1;
    return counts_at_move(g, k, u, c);
}

/* The kept range [*i0, *i1] of the walk inside the box (empty: *i1 < *i0), before q
 * unless endpoint, and the counts c at *i0. */
static void kept(const Seg *g, const Box *box, int endpoint, int64_t *i0, int64_t *i1,
                 int64_t c[3])
{
    *i0 = 0;
    *i1 = endpoint ? g->n : g->n - 1;
    c[0] = c[1] = c[2] = 0;
    if (!box->on)
        return;
    for (int k = 0; k < g->dim; k++) {
        int64_t lo = box->lo[k], hi = box->hi[k], p = g->p[k], t[3];
        if (g->a[k] == 0) {
            if (!(lo <= p && p < hi))
                *i1 = -1;
            continue;
        }
        int64_t ylo = g->s[k] > 0 ? lo - p : p - hi + 1, yhi = g->s[k] > 0 ? hi - p : p - lo + 1;
        int64_t start = first_reaching(g, k, ylo, t);
        if (start > *i0) {
            *i0 = start;
            memcpy(c, t, sizeof t);
        }
        int64_t stop = first_reaching(g, k, yhi, t) - 1;
        if (stop < *i1)
            *i1 = stop;
    }
}

/* ---- the supercover: the walk "xyz" grouped by instant ---- */

static int inside(const Box *box, int dim, const int64_t *v)
{
    if (!box->on)
        return 1;
    for (int k = 0; k < dim; k++)
        if (v[k] < box->lo[k] || v[k] >= box->hi[k])
            return 0;
    return 1;
}

/* Lexicographic comparison of two voxels. */
static int lex(int dim, const int64_t *u, const int64_t *v)
{
    for (int k = 0; k < dim; k++)
        if (u[k] != v[k])
            return u[k] < v[k] ? -1 : 1;
    return 0;
}

typedef struct {
    Rows *out;    /* NULL: count only */
    int64_t at;   /* the next column */
} Sink;

static void emit(Sink *sink, const Seg *g, const Box *box, const int64_t *v)
{
    if (!inside(box, g->dim, v))
        return;
    if (sink->out)
        put(sink->out, g->dim, v, sink->at);
    sink->at += 1;
}

/* The voxels touched only at the instant of a corner: v plus every nonempty proper
 * subset of the moves in `axes` (m of them), in lexicographic order (ascending iff
 * p <= q), each kept if in the box. */
static void corner_voxels(Sink *sink, const Seg *g, const Box *box, const int64_t *v,
                          const int *axes, int m)
{
    int64_t u[6][3];
    int count = 0;
    for (int mask = 1; mask < (1 << m) - 1; mask++) {
        int64_t *w = u[count++];
        memcpy(w, v, 3 * sizeof *w);
        for (int b = 0; b < m; b++)
            if (mask >> b & 1)
                w[axes[b]] += g->s[axes[b]];
    }
    for (int i = 1; i < count; i++) /* insertion sort of at most 6 voxels */
        for (int j = i; j > 0; j--) {
            int order = lex(g->dim, u[j - 1], u[j]);
            if (g->ascending ? order < 0 : order > 0)
                break;
            int64_t w[3];
            memcpy(w, u[j], sizeof w);
            memcpy(u[j], u[j - 1], sizeof w);
            memcpy(u[j - 1], w, sizeof w);
        }
    for (int i = 0; i < count; i++)
        emit(sink, g, box, u[i]);
}

/* t_k <= t_l for the next crossings (counts c): num_k a_l <= num_l a_k. */
static i128 compare(const Seg *g, const int64_t *c, int k, int l)
{
    return (2 * (i128)c[k] + 1) * g->a[l] - (2 * (i128)c[l] + 1) * g->a[k];
}

/* The supercover's voxels between walk ("xyz") indices w0 and w1 (counts c at w0),
 * those in the box, skipping q unless endpoint. Correct whenever every walk voxel
 * within distance 1 of a kept voxel lies in [w0, w1] (see sc_window). */
static void supercover_range(Sink *sink, const Seg *g, const Box *box, int endpoint,
                             int64_t *c, int64_t w0, int64_t w1)
{
    int64_t v[3];
    voxel_of(g, c, v);
    if (endpoint || w0 < g->n)
        emit(sink, g, box, v);
    for (int64_t i = w0; i < w1;) {
        int first = -1, axes[3], m = 0;
        for (int k = 0; k < g->dim; k++)
            if (c[k] < g->a[k] && (first < 0 || compare(g, c, k, first) < 0))
                first = k;
        for (int k = 0; k < g->dim; k++)
            if (c[k] < g->a[k] && compare(g, c, k, first) == 0)
                axes[m++] = k;
        if (i + m > w1)
            break;
        if (m > 1)
            corner_voxels(sink, g, box, v, axes, m);
        for (int b = 0; b < m; b++) {
            c[axes[b]] += 1;
            v[axes[b]] += g->s[axes[b]];
        }
        i += m;
        if (endpoint || i < g->n)
            emit(sink, g, box, v);
    }
}

/* The walk-"xyz" window of a clipped supercover: the walk's range in the box grown by
 * one voxel on every side (a voxel whose cube meets S(t) is within 1 of the walk's
 * voxel at t, and the walk's voxels in a box are an index interval). */
static void supercover_clipped(Sink *sink, const Seg *g0, const Box *box, int endpoint)
{
    Seg g = *g0;
    g.policy = 1; /* xyz */
    Box grown = *box;
    for (int k = 0; k < g.dim && box->on; k++) {
        grown.lo[k] -= 1;
        grown.hi[k] += 1;
    }
    int64_t w0, w1, c[3];
    kept(&g, &grown, 1, &w0, &w1, c);
    if (w1 >= w0)
        supercover_range(sink, &g, box, endpoint, c, w0, w1);
}

/* ---- one segment of a batch ---- */

static int64_t segment_length(int family, const Seg *g, const Box *box, int endpoint)
{
    if (family == WALK) {
        int64_t i0, i1, c[3];
        kept(g, box, endpoint, &i0, &i1, c);
        return i1 < i0 ? 0 : i1 - i0 + 1;
    }
    Sink sink = {NULL, 0};
    supercover_clipped(&sink, g, box, endpoint);
    return sink.at;
}

static void segment_fill(int family, const Seg *g, const Box *box, int endpoint, Rows *out,
                         int64_t at)
{
    if (family == WALK) {
        int64_t i0, i1, c[3];
        kept(g, box, endpoint, &i0, &i1, c);
        if (i1 >= i0)
            walk_range(g, c, i0, i1, out, at);
        return;
    }
    Sink sink = {out, at};
    supercover_clipped(&sink, g, box, endpoint);
}

/* fast/_volume.c includes this file up to here for the walk and the supercover. */
#ifndef VOXLINE_WALK_CORE_ONLY

/* ---- Python: buffers and threads (fast/_pyjobs.h, shared with fast/_real.c) ---- */

#include "_pyjobs.h"

typedef struct {
    int family, policy, dim, endpoint;
    Py_ssize_t m;
    const int64_t *starts, *ends;
    Box box;
} Batch;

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

/* Parse (family, starts, ends, m, dim, policy, lo, hi, endpoint) into b; the segment
 * buffers stay held in s, e. */
static int read_batch(PyObject *args, Batch *b, Buf *s, Buf *e, PyObject **rest, int nrest)
{
    PyObject *so, *eo, *lo, *hi, *more[4] = {NULL, NULL, NULL, NULL};
    if (!PyArg_ParseTuple(args, "iOOniiOOp|OOOO", &b->family, &so, &eo, &b->m, &b->dim,
                          &b->policy, &lo, &hi, &b->endpoint, &more[0], &more[1], &more[2],
                          &more[3]))
        return -1;
    for (int i = 0; i < nrest; i++) {
        if (!more[i]) {
            PyErr_SetString(PyExc_TypeError, "missing argument");
            return -1;
        }
        rest[i] = more[i];
    }
    if ((b->dim != 2 && b->dim != 3) || b->policy < 0 || b->policy >= NPOLICIES ||
        b->family < WALK || b->family > SUPERCOVER + 1 || b->m < 0) {
        PyErr_SetString(PyExc_ValueError, "family, dim (2, 3) or policy out of range");
        return -1;
    }
    if (get_buffer(so, s, 0, 8, b->m * b->dim, "starts") < 0 ||
        get_buffer(eo, e, 0, 8, b->m * b->dim, "ends") < 0 ||
        read_box(lo, hi, b->dim, &b->box) < 0)
        return -1;
    b->starts = s->view.buf;
    b->ends = e->view.buf;
    return 0;
}

/* The family of lengths/fill/rasterize: the walk or the supercover (workload has 3). */
static int family_checked(const Batch *b)
{
    if (b->family == WALK || b->family == SUPERCOVER)
        return 0;
    PyErr_SetString(PyExc_ValueError, "family must be 0 (walk) or 1 (supercover)");
    return -1;
}

static int seg_of(const Batch *b, Py_ssize_t j, Seg *g)
{
    return seg_init(g, b->dim, b->policy, b->starts + j * b->dim, b->ends + j * b->dim);
}

/* lengths(family, starts, ends, m, dim, policy, lo, hi, endpoint, out_lengths) */
static PyObject *py_lengths(PyObject *self, PyObject *args)
{
    (void)self;
    Batch b;
    Buf s = {.held = 0}, e = {.held = 0}, o = {.held = 0};
    PyObject *rest[1], *result = NULL;
    if (read_batch(args, &b, &s, &e, rest, 1) < 0 || family_checked(&b) < 0 ||
        get_buffer(rest[0], &o, 1, 8, b.m, "lengths") < 0)
        goto done;
    int64_t *lengths = o.view.buf;
    int ok = 1;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t j = 0; j < b.m && ok; j++) {
        Seg g;
        ok = seg_of(&b, j, &g);
        if (ok)
            lengths[j] = segment_length(b.family, &g, &b.box, b.endpoint);
    }
    Py_END_ALLOW_THREADS
    if (!ok)
        PyErr_SetString(PyExc_OverflowError, "a difference is outside the C walk's range");
    else
        result = Py_NewRef(Py_None);
done:
    release(&s);
    release(&e);
    release(&o);
    return result;
}

typedef struct {
    const Batch *b;
    const int64_t *offsets;
    Rows out;
    Py_ssize_t first, stop;
} FillJob;

static void *fill_job(void *arg)
{
    FillJob *job = arg;
    for (Py_ssize_t j = job->first; j < job->stop; j++) {
        Seg g;
        seg_of(job->b, j, &g); /* checked by the caller */
        segment_fill(job->b->family, &g, &job->b->box, job->b->endpoint, &job->out,
                     job->offsets[j]);
    }
    return NULL;
}

/* fill(family, starts, ends, m, dim, policy, lo, hi, endpoint, offsets, out, threads):
 * segment j into columns offsets[j].. of the (dim, total) rows `out` (int32 or int64). */
static PyObject *py_fill(PyObject *self, PyObject *args)
{
    (void)self;
    Batch b;
    Buf s = {.held = 0}, e = {.held = 0}, f = {.held = 0}, o = {.held = 0};
    PyObject *rest[3], *result = NULL;
    if (read_batch(args, &b, &s, &e, rest, 3) < 0 || family_checked(&b) < 0 ||
        get_buffer(rest[0], &f, 0, 8, b.m + 1, "offsets") < 0)
        goto done;
    if (PyObject_GetBuffer(rest[1], &o.view, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE) < 0)
        goto done;
    o.held = 1;
    const int64_t *offsets = f.view.buf;
    int width = (int)o.view.itemsize;
    int64_t total = offsets[b.m];
    long threads = PyLong_AsLong(rest[2]);
    if (threads == -1 && PyErr_Occurred())
        goto done;
    if ((width != 4 && width != 8) || o.view.len != (Py_ssize_t)(total * b.dim * width)) {
        PyErr_SetString(PyExc_ValueError, "out must be (dim, total) int32 or int64");
        goto done;
    }
    for (Py_ssize_t j = 0; j < b.m; j++) {
        Seg g;
        if (!seg_of(&b, j, &g)) {
            PyErr_SetString(PyExc_OverflowError, "a difference is outside the C walk's range");
            goto done;
        }
        if (offsets[j] < 0 || offsets[j + 1] < offsets[j] || offsets[j + 1] > total) {
            PyErr_SetString(PyExc_ValueError, "offsets must be nondecreasing in 0..total");
            goto done;
        }
    }
    int count = threads < 1 ? 1 : (threads > MAX_THREADS ? MAX_THREADS : (int)threads);
    if (count > b.m)
        count = b.m > 0 ? (int)b.m : 1;
    FillJob jobs[MAX_THREADS];
    Py_ssize_t next = 0;
    for (int t = 0; t < count; t++) { /* split by voxels: job t ends near (t+1)/count */
        Py_ssize_t stop = next;
        while (stop < b.m && (offsets[stop] * (int64_t)count < total * (t + 1) || t == count - 1))
            stop++;
        jobs[t] = (FillJob){&b, offsets, {width, {NULL, NULL, NULL}, NULL}, next, stop};
        for (int k = 0; k < b.dim; k++)
            jobs[t].out.rows[k] = (char *)o.view.buf + (size_t)k * total * width;
        next = stop;
    }
    Py_BEGIN_ALLOW_THREADS
    run_jobs(fill_job, jobs, sizeof jobs[0], count);
    Py_END_ALLOW_THREADS
    result = Py_NewRef(Py_None);
done:
    release(&s);
    release(&e);
    release(&f);
    release(&o);
    return result;
}

/* ---- rasterize: every kept voxel of every segment adds its weight into a grid ---- */

typedef struct {
    const Batch *b;
    char *grid;
    int code;
    Py_ssize_t strides[3];
    const char *weights; /* NULL: 1 */
    Box slab;            /* this thread's part of the grid (axis 0) */
    int out_of_memory;   /* a ray's offsets could not be allocated: MemoryError */
} RasterJob;

#define ADD_CASE(CODE, T)                                                               \
    case CODE:                                                                          \
        for (int64_t i = 0; i < count; i++)                                             \
            *(T *)(grid + offs[i]) += w ? *(const T *)w : (T)1;                         \
        break;

/* Add the weight w (NULL: 1) at every byte offset; the codes of fast/raster.py's
 * GRID_CODES. */
static void add_at(char *grid, int code, const Py_ssize_t *offs, int64_t count, const char *w)
{
    switch (code) {
        ADD_CASE(0, int8_t)
        ADD_CASE(1, int16_t)
        ADD_CASE(2, int32_t)
        ADD_CASE(3, int64_t)
        ADD_CASE(4, uint8_t)
        ADD_CASE(5, uint16_t)
        ADD_CASE(6, uint32_t)
        ADD_CASE(7, uint64_t)
        ADD_CASE(8, float)
        ADD_CASE(9, double)
    }
}

static const int ITEMSIZE[10] = {1, 2, 4, 8, 1, 2, 4, 8, 4, 8};

static void *raster_job(void *arg)
{
    RasterJob *job = arg;
    const Batch *b = job->b;
    Py_ssize_t buffer[CHUNK];
    Rows out = {0, {buffer, NULL, NULL}, job->strides};
    for (Py_ssize_t j = 0; j < b->m; j++) {
        Seg g;
        seg_of(b, j, &g);
        const char *w = job->weights ? job->weights + j * ITEMSIZE[job->code] : NULL;
        if (b->family == SUPERCOVER) { /* count, then fill the kept voxels' offsets */
            int64_t total = segment_length(SUPERCOVER, &g, &job->slab, b->endpoint);
            Py_ssize_t *offs = total <= CHUNK ? buffer : malloc((size_t)total * sizeof *offs);
            if (!offs) {
                job->out_of_memory = 1;
                return NULL;
            }
            Rows all = {0, {offs, NULL, NULL}, job->strides};
            segment_fill(SUPERCOVER, &g, &job->slab, b->endpoint, &all, 0);
            add_at(job->grid, job->code, offs, total, w);
            if (offs != buffer)
                free(offs);
            continue;
        }
        int64_t i0, i1, c[3];
        kept(&g, &job->slab, b->endpoint, &i0, &i1, c);
        /* chunks of CHUNK voxels; each starts at the last voxel of the one before (its
         * counts are those walk_range leaves in c), which is not added twice */
        for (int64_t i = i0, skip = 0; i <= i1; i += CHUNK - 1, skip = 1) {
            int64_t stop = i1 - i < CHUNK - 1 ? i1 : i + CHUNK - 1;
            walk_range(&g, c, i, stop, &out, 0);
            add_at(job->grid, job->code, buffer + skip, stop - i + 1 - skip, w);
        }
    }
    return NULL;
}

/* rasterize(family, starts, ends, m, dim, policy, None, None, endpoint, weights, grid,
 * code, threads): the grid (any strides, shape s) gets every kept voxel of every
 * segment in the box [0, s); thread t owns a slab of axis 0, so each cell receives its
 * additions in segment order, the same for any number of threads. */
static PyObject *py_rasterize(PyObject *self, PyObject *args)
{
    (void)self;
    Batch b;
    Buf s = {.held = 0}, e = {.held = 0}, w = {.held = 0};
    Py_buffer grid;
    int grid_held = 0;
    PyObject *rest[4], *result = NULL;
    if (read_batch(args, &b, &s, &e, rest, 4) < 0 || family_checked(&b) < 0)
        goto done;
    int code = (int)PyLong_AsLong(rest[2]);
    long threads = PyLong_AsLong(rest[3]);
    if (PyErr_Occurred())
        goto done;
    if (code < 0 || code > 9) {
        PyErr_SetString(PyExc_ValueError, "grid code out of range");
        goto done;
    }
    if (rest[0] != Py_None && get_buffer(rest[0], &w, 0, ITEMSIZE[code], b.m, "weights") < 0)
        goto done;
    if (PyObject_GetBuffer(rest[1], &grid, PyBUF_STRIDES | PyBUF_WRITABLE) < 0)
        goto done;
    grid_held = 1;
    if (grid.ndim != b.dim || grid.itemsize != ITEMSIZE[code]) {
        PyErr_SetString(PyExc_ValueError, "grid must have dim axes of the code's dtype");
        goto done;
    }
    for (Py_ssize_t j = 0; j < b.m; j++) {
        Seg g;
        if (!seg_of(&b, j, &g)) {
            PyErr_SetString(PyExc_OverflowError, "a difference is outside the C walk's range");
            goto done;
        }
    }
    int count = threads < 1 ? 1 : (threads > MAX_THREADS ? MAX_THREADS : (int)threads);
    if (count > grid.shape[0])
        count = grid.shape[0] > 0 ? (int)grid.shape[0] : 1;
    RasterJob *jobs = calloc((size_t)count, sizeof *jobs);
    if (!jobs) {
        PyErr_NoMemory();
        goto done;
    }
    for (int t = 0; t < count; t++) {
        RasterJob *job = &jobs[t];
        *job = (RasterJob){&b, grid.buf, code, {0, 0, 0}, w.held ? w.view.buf : NULL,
                            {.on = 1}, 0};
        for (int k = 0; k < b.dim; k++) {
            job->strides[k] = grid.strides[k];
            job->slab.lo[k] = 0;
            job->slab.hi[k] = grid.shape[k];
        }
        job->slab.lo[0] = grid.shape[0] * t / count;
        job->slab.hi[0] = grid.shape[0] * (t + 1) / count;
    }
    Py_BEGIN_ALLOW_THREADS
    run_jobs(raster_job, jobs, sizeof jobs[0], count);
    Py_END_ALLOW_THREADS
    int failed = 0;
    for (int t = 0; t < count; t++)
        failed |= jobs[t].out_of_memory;
    free(jobs);
    if (failed) /* the grid holds part of the additions */
        PyErr_SetString(PyExc_MemoryError, "rasterize: no memory for a supercover's voxels; "
                        "the grid holds part of the additions");
    else
        result = Py_NewRef(Py_None);
done:
    release(&s);
    release(&e);
    release(&w);
    if (grid_held)
        PyBuffer_Release(&grid);
    return result;
}

/* ---- the benchmark's workloads (voxline bench --family walk) ---- */

/*
 * The baseline a user would write: Amanatides-Woo in double precision, t in [0, 1]
 * along the segment, the first crossing of axis k at 1/(2 a_k), then every 1/a_k; the
 * smallest tMax moves (`<`: a tie between x and y moves y, any tie with z moves z, the
 * policy "zyx" when the sums are exact). It runs the known N moves. Not exact: a tMax
 * rounded the wrong way misorders a corner. Never used for a result, only timed and
 * compared with the exact walk.
 */
static void float_walk(const int64_t *p, const int64_t *q, int dim, int64_t n,
                       int32_t *const *rows)
{
    int32_t x = (int32_t)p[0], y = (int32_t)p[1], z = dim == 3 ? (int32_t)p[2] : 0;
    int64_t dx = q[0] - p[0], dy = q[1] - p[1], dz = dim == 3 ? q[2] - p[2] : 0;
    int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1, step_z = dz > 0 ? 1 : -1;
    double t_delta_x = dx ? 1.0 / fabs((double)dx) : INFINITY;
    double t_delta_y = dy ? 1.0 / fabs((double)dy) : INFINITY;
    double t_delta_z = dz ? 1.0 / fabs((double)dz) : INFINITY;
    double t_max_x = 0.5 * t_delta_x, t_max_y = 0.5 * t_delta_y, t_max_z = 0.5 * t_delta_z;
    int32_t *rx = rows[0], *ry = rows[1], *rz = rows[2];
    rx[0] = x, ry[0] = y, rz[0] = z;
    for (int64_t i = 1; i <= n; i++) { /* the paper's loop, with the known number of moves */
        if (t_max_x < t_max_y) {
            if (t_max_x < t_max_z) {
                x += step_x;
                t_max_x += t_delta_x;
            } else {
                z += step_z;
                t_max_z += t_delta_z;
            }
        } else {
            if (t_max_y < t_max_z) {
                y += step_y;
                t_max_y += t_delta_y;
            } else {
                z += step_z;
                t_max_z += t_delta_z;
            }
        }
        rx[i] = x, ry[i] = y, rz[i] = z;
    }
}

/*
 * The span idea tried on the walk (issue 19 asks whether it pays): the driving axis X
 * (largest a_k) moves in runs between the moves of the other axes, whose walk indices
 * come in closed form (counts_at_move: one division per other axis). So the loop does
 * no comparison per voxel, only per minor move, at the price of two divisions there.
 * int64 arithmetic: for segments with every a_k <= FAST_DELTA (checked by the caller).
 */
static int64_t move_index(const Seg *g, int k, int64_t j)
{
    if (j > g->a[k])
        return g->n + 1;
    int64_t index = j;
    for (int l = 0; l < 3; l++) {
        if (l == k)
            continue;
        int64_t x = (2 * j - 1) * g->a[l] + g->a[k], den = 2 * g->a[k];
        index += x / den - (x % den == 0 && !moves_before(g, l, k, j));
    }
    return index;
}

static void span_walk(const Seg *g, int32_t *const *rows3)
{
    int X = 0;
    for (int k = 1; k < 3; k++)
        X = g->a[k] > g->a[X] ? k : X;
    int Y = X == 0 ? 1 : 0, Z = 3 - X - Y;
    int32_t *rx = rows3[X], *ry = rows3[Y], *rz = rows3[Z];
    int32_t vx = (int32_t)g->p[X], vy = (int32_t)g->p[Y], vz = (int32_t)g->p[Z];
    const int32_t sx = (int32_t)g->s[X], sy = (int32_t)g->s[Y], sz = (int32_t)g->s[Z];
    rx[0] = vx, ry[0] = vy, rz[0] = vz;
    int64_t jy = 1, jz = 1, iy = move_index(g, Y, 1), iz = move_index(g, Z, 1);
    for (int64_t i = 1; i <= g->n; i++) {
        int64_t next = iy < iz ? iy : iz;
        for (; i < next; i++) { /* a run of the driving axis */
            vx += sx;
            rx[i] = vx, ry[i] = vy, rz[i] = vz;
        }
        if (i > g->n)
            break;
        if (iy < iz) {
            vy += sy;
            iy = move_index(g, Y, ++jy);
        } else {
            vz += sz;
            iz = move_index(g, Z, ++jz);
        }
        rx[i] = vx, ry[i] = vy, rz[i] = vz;
    }
}

static inline void clobber(void *buf)
{
    __asm__ __volatile__("" : : "r"(buf) : "memory");
}

static uint64_t fold(int32_t *const *rows, int dim, int64_t count)
{
    uint64_t h = 0;
    for (int64_t i = 0; i < count; i++)
        for (int k = 0; k < dim; k++)
            h = h * 1000003u + (uint32_t)rows[k][i];
    return h;
}

/* workload(kind, starts, ends, m, dim, policy, None, None, True, checksum): every segment
 * into one reused int32 buffer, a compiler barrier after each (the line kernels' timing,
 * _native.workload). kind 0: the exact walk; 1: the float baseline. Returns the voxels
 * written, or with checksum the fold of every voxel. Coordinates must fit int32. */
static PyObject *py_workload(PyObject *self, PyObject *args)
{
    (void)self;
    Batch b;
    Buf s = {.held = 0}, e = {.held = 0};
    PyObject *rest[1], *result = NULL;
    int32_t *buf = NULL;
    if (read_batch(args, &b, &s, &e, rest, 1) < 0)
        goto done;
    int sum = PyObject_IsTrue(rest[0]);
    int64_t longest = 0;
    for (Py_ssize_t j = 0; j < b.m * b.dim; j++)
        if (b.starts[j] < INT32_MIN || b.starts[j] > INT32_MAX || b.ends[j] < INT32_MIN ||
            b.ends[j] > INT32_MAX) {
            PyErr_SetString(PyExc_ValueError, "workload: coordinates must fit int32");
            goto done;
        }
    for (Py_ssize_t j = 0; j < b.m; j++) {
        Seg g;
        seg_of(&b, j, &g);
        longest = g.n > longest ? g.n : longest;
    }
    if (longest >= ((int64_t)1 << 28)) {
        PyErr_SetString(PyExc_ValueError, "workload: a segment longer than 2**28 moves");
        goto done;
    }
    buf = PyMem_RawMalloc((size_t)(3 * (longest + 1)) * sizeof(int32_t));
    if (!buf) {
        PyErr_NoMemory();
        goto done;
    }
    int32_t *rows[3] = {buf, buf + longest + 1, buf + 2 * (longest + 1)};
    Rows out = {4, {rows[0], rows[1], rows[2]}, NULL};
    uint64_t total = 0;
    int kind = b.family; /* the first argument: 0 exact, 1 float, 2 spans (D = 3) */
    if (kind == 2 && (b.dim != 3 || longest > FAST_DELTA)) {
        PyErr_SetString(PyExc_ValueError, "workload: spans take D = 3 and a_k <= 2**30");
        goto done;
    }
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t j = 0; j < b.m; j++) {
        Seg g;
        int64_t c[3] = {0, 0, 0};
        seg_of(&b, j, &g);
        if (kind == 0)
            walk_range(&g, c, 0, g.n, &out, 0);
        else if (kind == 1)
            float_walk(b.starts + j * b.dim, b.ends + j * b.dim, b.dim, g.n, rows);
        else
            span_walk(&g, rows);
        if (sum) {
            total = total * 1000003u + (2 * (uint64_t)j + 1) * fold(rows, b.dim, g.n + 1);
        } else {
            clobber(buf);
            total += (uint64_t)g.n + 1;
        }
    }
    Py_END_ALLOW_THREADS
    result = PyLong_FromUnsignedLongLong(total);
done:
    PyMem_RawFree(buf);
    release(&s);
    release(&e);
    return result;
}

static PyObject *py_build_info(PyObject *self, PyObject *unused)
{
    (void)self;
    (void)unused;
    return Py_BuildValue("{s:s,s:s,s:s}", "compiler", VOXLINE_CC, "version", __VERSION__,
                         "cflags", VOXLINE_CFLAGS);
}

static PyMethodDef methods[] = {
    {"lengths", py_lengths, METH_VARARGS,
     "lengths(family, starts, ends, m, dim, policy, lo, hi, endpoint, out): the voxel count "
     "of every segment (kept in the box lo..hi when lo is not None) into out (int64)."},
    {"fill", py_fill, METH_VARARGS,
     "fill(family, starts, ends, m, dim, policy, lo, hi, endpoint, offsets, out, threads): "
     "segment j into columns offsets[j]..offsets[j + 1] of the (dim, total) rows out."},
    {"rasterize", py_rasterize, METH_VARARGS,
     "rasterize(family, starts, ends, m, dim, policy, None, None, endpoint, weights, grid, "
     "code, threads): add every kept voxel's weight into grid."},
    {"workload", py_workload, METH_VARARGS,
     "workload(kind, starts, ends, m, dim, policy, None, None, True, checksum): the "
     "benchmark's loop (kind 0 the exact walk, 1 the float baseline) into a reused buffer."},
    {"build_info", py_build_info, METH_NOARGS, "build_info() -> dict: compiler and flags."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "voxline.fast._walk",
                                    "The exact 6-connected walk and supercover (fast/walks.py).",
                                    -1, methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__walk(void)
{
    return PyModule_Create(&module);
}
#endif /* VOXLINE_WALK_CORE_ONLY */
