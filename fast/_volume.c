/*
 * voxline.fast._volume: a volume read along lines (first hit, visibility, sums, values),
 * in plain C99 (plus the compiler's 128-bit integers), threads over rays, the GIL released.
 *
 * One idea: a line family is a generator of byte offsets into the volume, block by
 * block, and each reading (first_hit, project, gather) is a consumer of those blocks.
 * The clips, the walk's and the supercover's stepping are the families' own code,
 * included from the files that define them (one copy of each):
 *
 * - "line" (voxline.spec.line clipped to the volume): fast/_raster.c's O(D) clip, then
 *   this file's running offsets (Run: no tie test, no multiplication per step), walked
 *   in registers by first_hit and project when at most two axes are minor; the policy
 *   "even" keeps fast/_raster.c's DDA (its state w, r per axis; see there);
 * - "walk" (voxline.spec.walk) and "supercover" (voxline.spec.supercover), D = 2, 3:
 *   fast/_walk.c's exact integer Amanatides-Woo, its O(D^2) clip (kept), walk_range
 *   writing byte offsets (its rasterize's output) and supercover_range, run on windows
 *   of the walk's indices so that first_hit can stop early.
 *
 * The index first_hit reports is the step of the family's full sequence: the line's step
 * i; the walk's index (the number of moves made, sum_k |v_k - p_k|); the supercover's
 * position (sc_index: in closed form from the voxel, counting the corners before it).
 *
 * Range: line coordinates |c| < 2**30, walk and supercover |c| < 2**59 (checked;
 * fast/volume.py takes the others in exact Python integers), so every product below
 * fits its type (int64 for the line, __int128 for the walk's times). Offsets are sums
 * of v_k * stride_k with 0 <= v_k < shape_k: inside the caller's buffer. Inputs are
 * copied before the GIL is released; the volume is only read.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
/* The line's Axis, clip_tie_up, axis_next, axis_at, clip_line, coords_ok (with _clip.h). */
#define VOXLINE_LINE_DDA_ONLY
#include "_raster.c"
/* The walk's Seg, seg_init, kept, walk_range, supercover_range, segment_length, ...; its
 * first_reaching (the walk's own) renamed past the line's, its NPOLICIES (7) dropped. */
#define VOXLINE_WALK_CORE_ONLY
#define first_reaching walk_first_reaching
#include "_walk.c"
#undef first_reaching
#undef NPOLICIES
#undef CHUNK
#pragma GCC diagnostic pop

/* The corner policies of the walk: fast/_walk.c's PERMS (0 symmetric, then axis orders). */
#define NCORNERS ((int)(sizeof PERMS / sizeof PERMS[0]))
/* Walk and supercover coordinates: |c| < WALK_LIMIT (fast/walks.py's C_LIMIT). */
#define WALK_LIMIT ((int64_t)1 << 59)
/* Box faces for the walk's clip (fast/_walk.c's Box: clamped to +-2**62). */
#define WALK_BOX ((int64_t)1 << 62)
#define MAX_THREADS_VOLUME MAX_THREADS
/* The most steps generated per block. first_hit asks for FIRST_BLOCK steps, then twice
 * as many each block up to BLOCK, so a ray that hits early generates few steps past its
 * hit, and one that runs long pays for the block loop rarely. A supercover block of
 * BLOCK walk moves holds at most 1 + 7 * BLOCK / 3 voxels (7 per corner of 3 moves). */
#define BLOCK 64
#define FIRST_BLOCK 4
#define BUFFER (3 * BLOCK + 8)
/* Rays a thread takes at a time (thread t takes chunks t, t + T, t + 2T, ...). */
#define RAY_CHUNK 512

_Static_assert(sizeof(Py_ssize_t) == sizeof(int64_t), "offsets are 64-bit");

enum { F_LINE, F_WALK, F_SUPERCOVER, NFAMILIES };

/* ------------------------------------------------------------ generators */

/* The line by running offsets, for every tie policy whose choice at a tie does not depend on
 * the voxel ("even" does; it keeps fast/_raster.c's Axis). The coordinate of axis k at step
 * i is p + s*floor((2ie + n - d)/2n), d = 1 where a tie goes down (to Y - 1) and 0 where it
 * goes up (to Y): off a tie both are the nearest integer to ie/n, at a tie (2ie + n a
 * multiple of 2n) they are the two candidates. So with d fixed no step tests for a tie:
 * the state is r = (2ie + n - d) mod 2n, one step adds 2e to r and, when r reaches 2n,
 * subtracts 2n and moves the offset by s*stride (2e <= 2n: one carry at most). A policy's
 * d is constant along the ray except "symmetric" (down before the middle step, up after,
 * at 2i == n up iff s < 0): there d turns 1 -> 0 once per axis, at step sw, where r += 1
 * (with its carry at 2n) makes the state the one of d = 0; blocks end at sw. An axis with
 * e == n moves every step whatever d is (r never reaches 0 twice: floor((2in+n-d)/2n) = i),
 * one with e == 0 never: both are folded into `drive` and the start offset, so a block
 * costs one add per step plus one compare-and-add per minor axis (0 < e < n). */
typedef struct {
    int minors;                 /* the axes with 0 < e < n, in order */
    int64_t r[MAX_DIM], two_e[MAX_DIM], sw[MAX_DIM];
    Py_ssize_t move[MAX_DIM];   /* s*stride of each minor axis */
    int64_t two_n, next_sw;     /* the next step where an axis turns up (INT64_MAX: none) */
    Py_ssize_t at, drive;       /* the offset at the next step; its move per step */
} Run;

/* A family's walk through the volume: the next block of byte offsets, and what is needed
 * to name the voxel and the index of an entry of the last block (gen_voxel). */
typedef struct {
    int family, dim, policy;
    const Py_ssize_t *strides;
    /* the line: the DDA's axes (policy "even"), or the running offsets (every other) */
    Axis axes[MAX_DIM];
    Run run;
    int running;
    int64_t n, i, stop; /* next step i, one past the last kept step */
    /* the walk and the supercover */
    Seg seg;
    Box box;
    int64_t c[3], w, w1; /* counts at the next walk index w; the last index of the window */
    int endpoint, first, ended, drop;
    /* the last block: its start (counts, index), its end, and the entries it left out */
    int64_t c0[3], w0, stop0, skipped;
} Gen;

/* The step from which ties of an axis with direction s go up under policy "symmetric": the
 * first i with 2i > n, or 2i == n when s < 0 (fast/_clip.h's clip_tie_up). */
static int64_t symmetric_turn(int64_t n, int64_t s)
{
    uint64_t u = (uint64_t)n; /* n >= 0 */
    return (int64_t)((u + 1) / 2 + ((u & 1) == 0 && s > 0));
}

/* The running offsets of the line p..q from its kept step i0 (count > 0: that voxel is in
 * the volume). From i0 = 0, the usual case, no division. */
static void run_at(Gen *g, const int64_t *p, const int64_t *q, int64_t n, int64_t i0)
{
    Run *run = &g->run;
    run->minors = 0, run->two_n = 2 * n, run->next_sw = INT64_MAX, run->at = 0, run->drive = 0;
    for (int k = 0; k < g->dim; k++) {
        int64_t s = q[k] >= p[k] ? 1 : -1, e = s * (q[k] - p[k]);
        Py_ssize_t move = s * g->strides[k];
        if (e == n || e == 0) { /* every step (n > 0: i0 moves), or never */
            run->at += (p[k] + (e == 0 ? 0 : s * i0)) * g->strides[k];
            run->drive += e == 0 ? 0 : move;
            continue;
        }
        int64_t sw = g->policy == SYMMETRIC ? symmetric_turn(n, s) : INT64_MAX;
        int64_t d = g->policy == SYMMETRIC ? i0 < sw : !clip_tie_up(g->policy, 0, s, 0);
        uint64_t num = 2 * (uint64_t)i0 * (uint64_t)e + (uint64_t)(n - d);
        uint64_t y = i0 == 0 ? 0 : num / (uint64_t)(2 * n);
        int m = run->minors++;
        run->r[m] = (int64_t)(num - y * (uint64_t)(2 * n));
        run->two_e[m] = 2 * e, run->move[m] = move;
        run->sw[m] = d ? sw : INT64_MAX;
        run->next_sw = run->sw[m] < run->next_sw ? run->sw[m] : run->next_sw;
        run->at += (p[k] + s * (int64_t)y) * g->strides[k];
    }
}

/* The axes whose ties turn up at the next step i (policy "symmetric"): d 1 -> 0. */
static void run_turn(Run *run, int64_t i)
{
    run->next_sw = INT64_MAX;
    for (int m = 0; m < run->minors; m++) {
        if (run->sw[m] == i) {
            run->sw[m] = INT64_MAX;
            if (++run->r[m] == run->two_n)
                run->r[m] = 0, run->at += run->move[m];
        }
        run->next_sw = run->sw[m] < run->next_sw ? run->sw[m] : run->next_sw;
    }
}

/* Whether the box [0, shape) holds p and q, so every voxel of the line (between them on
 * every axis) and no clip is needed. */
static int both_inside(const int64_t *p, const int64_t *q, int dim, const int64_t *shape)
{
    int in = 1; /* 0 <= c < shape as one unsigned compare (shape >= 0) */
    for (int k = 0; k < dim; k++)
        in &= ((uint64_t)p[k] < (uint64_t)shape[k]) & ((uint64_t)q[k] < (uint64_t)shape[k]);
    return in;
}

/* Start the line p..q clipped to the volume; returns the kept count. */
static int64_t line_start(Gen *g, const int64_t *p, const int64_t *q, const int64_t *shape,
                          int skip_first, int skip_last)
{
    static const int64_t ZEROS[MAX_DIM]; /* the volume's lower faces */
    int64_t i0 = 0, n = 0, count;
    if (both_inside(p, q, g->dim, shape)) {
        for (int k = 0; k < g->dim; k++) {
            int64_t e = q[k] >= p[k] ? q[k] - p[k] : p[k] - q[k];
            n = e > n ? e : n;
        }
        count = skip_last ? n : n + 1; /* clip_line's [0, n] or [0, n - 1] */
    } else {
        count = clip_line(p, q, g->dim, ZEROS, shape, g->policy, !skip_last, &i0, &n);
    }
    if (skip_first && i0 == 0 && count > 0)
        i0 = 1, count -= 1;
    g->n = n, g->i = i0, g->stop = i0 + count;
    g->running = g->policy != EVEN;
    g->run.minors = 0, g->run.next_sw = INT64_MAX; /* no turn to make when nothing is kept */
    if (count > 0 && g->running)
        run_at(g, p, q, n, i0);
    for (int k = 0; k < g->dim && count > 0 && !g->running; k++)
        axis_at(&g->axes[k], p[k], q[k], n, i0);
    return count;
}

/* Up to `want` (<= BLOCK) offsets into off by the running offsets (ending at the next
 * turn of a symmetric axis); returns how many. Axis by axis: a first pass for the axes
 * that move every step, then one pass per minor axis adding its carries. */
static int64_t run_next(Gen *g, Py_ssize_t *off, int64_t want)
{
    Run *run = &g->run;
    if (g->i == run->next_sw)
        run_turn(run, g->i);
    int64_t len = g->stop - g->i < want ? g->stop - g->i : want;
    if (run->next_sw - g->i < len)
        len = run->next_sw - g->i;
    Py_ssize_t at = run->at, drive = run->drive;
    for (int64_t j = 0; j < len; j++, at += drive)
        off[j] = at;
    int64_t two_n = run->two_n;
    for (int m = 0; m < run->minors; m++) {
        int64_t r = run->r[m], two_e = run->two_e[m];
        Py_ssize_t move = run->move[m], acc = 0;
        for (int64_t j = 0; j < len; j++) {
            off[j] += acc;
            r += two_e;
            int64_t carry = r >= two_n;
            r -= carry ? two_n : 0;
            acc += carry ? move : 0;
        }
        run->r[m] = r;
        at += acc;
    }
    run->at = at;
    g->i += len;
    return len;
}

/* Up to `want` (<= BLOCK) offsets into off; returns how many (0 at the end). Axis by
 * axis, so each axis's state stays in registers. */
static int64_t line_next(Gen *g, Py_ssize_t *off, int64_t want)
{
    int64_t len = g->stop - g->i < want ? g->stop - g->i : want;
    int64_t h0 = 2 * g->i - g->n;
    for (int64_t j = 0; j < len; j++)
        off[j] = 0;
    for (int k = 0; k < g->dim; k++) {
        Axis a = g->axes[k];
        Py_ssize_t stride = g->strides[k];
        for (int64_t j = 0; j < len; j++)
            off[j] += axis_next(&a, g->policy, h0 + 2 * j) * stride;
        g->axes[k] = a;
    }
    g->i += len;
    return len;
}

/* The walk (or the supercover) p..q in the volume: its segment and the box [0, shape). */
static void seg_start(Gen *g, const int64_t *p, const int64_t *q, const int64_t *shape,
                      int skip_last)
{
    seg_init(&g->seg, g->dim, g->policy, p, q); /* in range: |c| < WALK_LIMIT, checked */
    g->box.on = 1;
    for (int k = 0; k < 3; k++) {
        g->box.lo[k] = 0;
        g->box.hi[k] = k < g->dim ? (shape[k] < WALK_BOX ? shape[k] : WALK_BOX) : 1;
    }
    g->endpoint = !skip_last;
    g->first = 1;
}

static int64_t walk_start(Gen *g, const int64_t *p, const int64_t *q, const int64_t *shape,
                          int skip_first, int skip_last)
{
    seg_start(g, p, q, shape, skip_last);
    kept(&g->seg, &g->box, g->endpoint, &g->w, &g->w1, g->c);
    int64_t count = g->w1 >= g->w ? g->w1 - g->w + 1 : 0;
    g->ended = count == 0;
    g->drop = skip_first && count > 0 && g->w == 0; /* the voxel p */
    return count - g->drop;
}

/* The walk's voxels w .. w + want - 1 of the window as offsets. walk_range writes the
 * voxels from the counts at its first index to its last, leaving the counts there: it
 * is run one voxel further (unless at the window's end) so the next block starts with
 * its own counts. */
static int64_t walk_next(Gen *g, Py_ssize_t *off, int64_t want)
{
    int64_t last = g->w + want - 1 < g->w1 ? g->w + want - 1 : g->w1;
    Rows rows = {0, {off, NULL, NULL}, g->strides};
    memcpy(g->c0, g->c, sizeof g->c);
    g->w0 = g->w, g->stop0 = last, g->skipped = 0;
    walk_range(&g->seg, g->c, g->w, last < g->w1 ? last + 1 : last, &rows, 0);
    g->ended = last == g->w1;
    g->w = last + 1;
    return last - g->w0 + 1;
}

/* Start the supercover; its kept count is not known without walking it (supercover_count),
 * so this returns 0. */
static int64_t supercover_start(Gen *g, const int64_t *p, const int64_t *q,
                                const int64_t *shape, int skip_first, int skip_last)
{
    seg_start(g, p, q, shape, skip_last);
    g->seg.policy = 1; /* the supercover is read off the walk "xyz" (supercover_clipped) */
    Box grown = g->box;
    for (int k = 0; k < g->dim; k++)
        grown.lo[k] -= 1, grown.hi[k] += 1;
    kept(&g->seg, &grown, 1, &g->w, &g->w1, g->c);
    g->ended = g->w1 < g->w;
    int64_t v[3];
    voxel_of(&g->seg, (int64_t[3]){0, 0, 0}, v);
    g->drop = skip_first && inside(&g->box, g->dim, v) &&
              (g->endpoint || g->seg.n > 0); /* p is kept, and first */
    return 0;
}

/* The kept count of a started supercover: one counting pass (segment_length). */
static int64_t supercover_count(const Gen *g)
{
    return segment_length(SUPERCOVER, &g->seg, &g->box, g->endpoint) - g->drop;
}

/* The supercover's voxels of the walk window w .. w + want (supercover_range, which
 * starts by the voxel at w: after the first block that voxel was the last block's
 * last, and is left out). */
static int64_t supercover_next(Gen *g, Py_ssize_t *off, int64_t want, Rows *rows)
{
    int64_t stop = g->w + want < g->w1 ? g->w + want : g->w1, v[3];
    if (rows == NULL) { /* a new block (else: gen_voxel re-running the last one) */
        memcpy(g->c0, g->c, sizeof g->c);
        g->w0 = g->w, g->stop0 = stop;
        voxel_of(&g->seg, g->c, v);
        g->skipped = !g->first && inside(&g->box, g->dim, v) && (g->endpoint || g->w < g->seg.n);
    }
    Rows offsets = {0, {off, NULL, NULL}, g->strides};
    Sink sink = {rows ? rows : &offsets, 0};
    int64_t c[3];
    memcpy(c, g->c0, sizeof c);
    supercover_range(&sink, &g->seg, &g->box, g->endpoint, c, g->w0, g->stop0);
    if (rows == NULL) {
        int64_t w = c[0] + c[1] + c[2]; /* the walk "xyz"'s index: its moves */
        memcpy(g->c, c, sizeof c);
        g->ended = w >= g->w1 || w == g->w;
        g->w = w, g->first = 0;
        if (g->skipped)
            memmove(off, off + 1, (size_t)(sink.at - 1) * sizeof *off);
    }
    return sink.at - g->skipped;
}

/* Start the family's generator; returns the kept count for the line and the walk (O(D)
 * and O(D^2)), 0 for the supercover (first_hit and project never need it). */
static int64_t gen_start(Gen *g, int family, const int64_t *p, const int64_t *q, int dim,
                         const int64_t *shape, const Py_ssize_t *strides, int policy,
                         int skip_first, int skip_last)
{
    g->family = family, g->dim = dim, g->policy = policy, g->strides = strides;
    g->ended = 0, g->drop = 0;
    if (family == F_WALK)
        return walk_start(g, p, q, shape, skip_first, skip_last);
    if (family == F_SUPERCOVER)
        return supercover_start(g, p, q, shape, skip_first, skip_last);
    return line_start(g, p, q, shape, skip_first, skip_last);
}

/* The next block of up to `want` (<= BLOCK) steps' offsets (the supercover: the voxels of
 * `want` walk moves, at most BUFFER); 0 at the end. */
static int64_t gen_next(Gen *g, Py_ssize_t *off, int64_t want)
{
    if (g->family == F_LINE)
        return g->running ? run_next(g, off, want) : line_next(g, off, want);
    int64_t len = 0;
    while (len == 0 && !g->ended) {
        len = g->family == F_WALK ? walk_next(g, off, want) : supercover_next(g, off, want, NULL);
        if (g->drop && len > 0) { /* skip_first: the voxel p, the first of the sequence */
            memmove(off, off + 1, (size_t)(len - 1) * sizeof *off);
            len -= 1, g->skipped += 1, g->drop = 0;
        }
    }
    return len;
}

/* The number of crossings of a pair (or triple) of axes at one instant, at times up to
 * num/den (strict: before it): the instants are m / 2G, m odd, G the gcd of the moves,
 * when every a_k / G is odd (else the axes never cross together). */
static int64_t gcd64(int64_t a, int64_t b)
{
    while (b != 0) {
        int64_t t = a % b;
        a = b, b = t;
    }
    return a;
}

static i128 together(const int64_t *a, const int *axes, int m, i128 num, i128 den, int strict)
{
    int64_t G = 0;
    for (int r = 0; r < m; r++) {
        if (a[axes[r]] == 0)
            return 0;
        G = gcd64(a[axes[r]], G);
    }
    for (int r = 0; r < m; r++)
        if ((a[axes[r]] / G) % 2 == 0)
            return 0;
    i128 x = 2 * (i128)G * num - (strict ? 1 : 0); /* largest m with m*den <= x */
    if (x < 0)
        return 0;
    i128 top = x / den;
    return (top + 1) / 2;
}

/* E(t): the supercover's voxels beyond the walk's up to time t: one per instant where two
 * axes cross together, four where three do, so the pairs' count plus the triples'. */
static i128 extras(const Seg *g, i128 num, i128 den, int strict)
{
    static const int PAIRS[3][2] = {{0, 1}, {0, 2}, {1, 2}}, ALL[3] = {0, 1, 2};
    i128 e = 0;
    for (int r = 0; r < (g->dim == 3 ? 3 : 1); r++)
        e += together(g->a, PAIRS[r], 2, num, den, strict);
    if (g->dim == 3)
        e += together(g->a, ALL, 3, num, den, strict);
    return e;
}

/* The position of voxel v in the supercover of the segment g (v in it): with counts c_k
 * = |v_k - p_k|, v follows its instant's group (the walk's voxel between corners) when
 * every crossing done is earlier than every one pending: sum c + E(last done). Else v is
 * one of the corner voxels of the instant t both fall on: after the voxel u before the
 * corner (counts c less the axes done at t), in lexicographic order (corner_voxels). */
static int64_t sc_index(const Seg *g, const int64_t *v)
{
    int64_t c[3] = {0, 0, 0}, sum = 0;
    i128 dn = 0, dd = 1, nn = -1, nd = 1; /* last done (0 if none), next pending (none) */
    for (int k = 0; k < g->dim; k++) {
        c[k] = g->s[k] * (v[k] - g->p[k]);
        sum += c[k];
        if (c[k] >= 1 && (2 * (i128)c[k] - 1) * dd > dn * 2 * (i128)g->a[k])
            dn = 2 * (i128)c[k] - 1, dd = 2 * (i128)g->a[k];
        if (c[k] < g->a[k] && (nn < 0 || (2 * (i128)c[k] + 1) * nd < nn * 2 * (i128)g->a[k]))
            nn = 2 * (i128)c[k] + 1, nd = 2 * (i128)g->a[k];
    }
    if (sum == 0)
        return 0;
    if (nn < 0 || dn * nd < nn * dd) /* after a group */
        return sum + (int64_t)extras(g, dn, dd, 0);
    int axes[3], m = 0;
    int64_t u[3];
    memcpy(u, c, sizeof u);
    for (int k = 0; k < g->dim; k++) { /* the instant's axes, done (undone in u) or not */
        int done = c[k] >= 1 && (2 * (i128)c[k] - 1) * dd == dn * 2 * (i128)g->a[k];
        int pending = c[k] < g->a[k] && (2 * (i128)c[k] + 1) * dd == dn * 2 * (i128)g->a[k];
        if (done)
            u[k] -= 1;
        if (done || pending)
            axes[m++] = k;
    }
    int64_t base = u[0] + u[1] + u[2] + (int64_t)extras(g, dn, dd, 1), w[3];
    int64_t rows[3][6];
    Rows out = {8, {rows[0], rows[1], rows[2]}, NULL};
    Sink sink = {&out, 0};
    Box all = {0, {0, 0, 0}, {0, 0, 0}};
    voxel_of(g, u, w);
    corner_voxels(&sink, g, &all, w, axes, m);
    for (int64_t r = 0; r < sink.at; r++) {
        int same = 1;
        for (int k = 0; k < g->dim; k++)
            same &= rows[k][r] == v[k];
        if (same)
            return base + 1 + r;
    }
    return -1; /* not reached for v in the supercover */
}

/* The voxel (into v) and the family's index of entry `at` of the last block (of `len`). */
static int64_t gen_voxel(Gen *g, const int64_t *p, const int64_t *q, int64_t len, int64_t at,
                         int64_t *v)
{
    if (g->family == F_LINE) {
        int64_t i = g->i - len + at;
        for (int k = 0; k < g->dim; k++) {
            Axis a;
            axis_at(&a, p[k], q[k], g->n, i);
            v[k] = axis_next(&a, g->policy, 2 * i - g->n);
        }
        return i;
    }
    int64_t rows[3][BUFFER], c[3];
    Rows out = {8, {rows[0], rows[1], rows[2]}, NULL};
    int64_t entry = at + g->skipped;
    if (g->family == F_WALK) {
        memcpy(c, g->c0, sizeof c);
        walk_range(&g->seg, c, g->w0, g->w0 + entry, &out, 0);
    } else {
        supercover_next(g, NULL, 0, &out);
    }
    for (int k = 0; k < g->dim; k++)
        v[k] = rows[k][entry];
    return g->family == F_WALK ? g->w0 + entry : sc_index(&g->seg, v);
}

/* ------------------------------------------------------------ consumers, per dtype */

/* The volume's element types, by the code fast/volume.py passes (its CODES). */
enum { V_I8, V_I16, V_I32, V_I64, V_U8, V_U16, V_U32, V_U64, V_F32, V_F64, NCODES };
static const int SIZES[NCODES] = {1, 2, 4, 8, 1, 2, 4, 8, 4, 8};

/* What makes a voxel a hit: nonzero, or above a threshold the caller made exact for the
 * type (an integer type's floor of it, a float type's largest double not above it). */
enum { T_NONZERO, T_ABOVE, T_ALWAYS };
typedef struct {
    int mode;
    int64_t ti;
    uint64_t tu;
    double tf;
} Test;

typedef int64_t (*hit_fn)(const char *base, const Py_ssize_t *off, int64_t len, const Test *t);
typedef void (*sum_fn)(const char *base, const Py_ssize_t *off, int64_t len, void *acc);

/* The first j in 0..len - 1 whose voxel is a hit, or -1. */
#define HIT(SUFFIX, T, ABOVE)                                                                 \
    static int64_t hit_##SUFFIX(const char *base, const Py_ssize_t *off, int64_t len,          \
                                const Test *t)                                              \
    {                                                                                       \
        if (t->mode == T_ALWAYS)                                                            \
            return len > 0 ? 0 : -1;                                                        \
        if (t->mode == T_NONZERO) {                                                         \
            for (int64_t j = 0; j < len; j++)                                               \
                if (*(const T *)(base + off[j]) != 0)                                       \
                    return j;                                                               \
            return -1;                                                                      \
        }                                                                                   \
        for (int64_t j = 0; j < len; j++) {                                                 \
            T x = *(const T *)(base + off[j]);                                              \
            if (ABOVE)                                                                      \
                return j;                                                                   \
        }                                                                                   \
        return -1;                                                                          \
    }

HIT(i8, int8_t, (int64_t)x > t->ti)
HIT(i16, int16_t, (int64_t)x > t->ti)
HIT(i32, int32_t, (int64_t)x > t->ti)
HIT(i64, int64_t, x > t->ti)
HIT(u8, uint8_t, (uint64_t)x > t->tu)
HIT(u16, uint16_t, (uint64_t)x > t->tu)
HIT(u32, uint32_t, (uint64_t)x > t->tu)
HIT(u64, uint64_t, x > t->tu)
HIT(f32, float, (double)x > t->tf)
HIT(f64, double, x > t->tf)

/* acc += every voxel, in order: integers in uint64 (wrapping modulo 2**64, the int64
 * result's own rule), floats converted exactly to double and added one by one. */
#define SUM(SUFFIX, T, ACC, CAST)                                                             \
    static void sum_##SUFFIX(const char *base, const Py_ssize_t *off, int64_t len, void *acc)  \
    {                                                                                       \
        ACC total = *(ACC *)acc;                                                            \
        for (int64_t j = 0; j < len; j++)                                                   \
            total += CAST(*(const T *)(base + off[j]));                                     \
        *(ACC *)acc = total;                                                                \
    }

#define AS_U64(x) ((uint64_t)(int64_t)(x))
#define AS_F64(x) ((double)(x))
SUM(i8, int8_t, uint64_t, AS_U64)
SUM(i16, int16_t, uint64_t, AS_U64)
SUM(i32, int32_t, uint64_t, AS_U64)
SUM(i64, int64_t, uint64_t, AS_U64)
SUM(u8, uint8_t, uint64_t, (uint64_t))
SUM(u16, uint16_t, uint64_t, (uint64_t))
SUM(u32, uint32_t, uint64_t, (uint64_t))
SUM(u64, uint64_t, uint64_t, (uint64_t))
SUM(f32, float, double, AS_F64)
SUM(f64, double, double, AS_F64)

static const hit_fn HITS[NCODES] = {hit_i8, hit_i16, hit_i32, hit_i64, hit_u8,
                                    hit_u16, hit_u32, hit_u64, hit_f32, hit_f64};
static const sum_fn SUMS[NCODES] = {sum_i8, sum_i16, sum_i32, sum_i64, sum_u8,
                                    sum_u16, sum_u32, sum_u64, sum_f32, sum_f64};

/* ------------------------------------------------------------ the running line, fused */

/* The running line (Run) with at most two minor axes (D <= 3, and most rays of any D),
 * read without a buffer: the next `len` steps are walked in registers, BODY run at each
 * with `x` the voxel's value (type T) and `j` its position; BODY may return (then the
 * state is left behind: the ray is done). An absent minor axis has 2e = 0 and r = 0,
 * so it never carries. */
#define RUN_STEPS(run, len, T, BODY)                                                          \
    do {                                                                                    \
        int64_t r0 = 0, r1 = 0, e0 = 0, e1 = 0, two_n = (run)->two_n;                       \
        Py_ssize_t m0 = 0, m1 = 0, at = (run)->at, drive = (run)->drive;                    \
        if ((run)->minors > 0)                                                              \
            r0 = (run)->r[0], e0 = (run)->two_e[0], m0 = (run)->move[0];                    \
        if ((run)->minors > 1)                                                              \
            r1 = (run)->r[1], e1 = (run)->two_e[1], m1 = (run)->move[1];                    \
        for (int64_t j = 0; j < (len); j++) {                                               \
            T x = *(const T *)(base + at);                                                  \
            BODY                                                                            \
            at += drive;                                                                    \
            r0 += e0, r1 += e1;                                                             \
            int64_t c0 = r0 >= two_n, c1 = r1 >= two_n;                                     \
            r0 -= c0 ? two_n : 0, r1 -= c1 ? two_n : 0;                                     \
            at += (c0 ? m0 : 0) + (c1 ? m1 : 0);                                            \
        }                                                                                   \
        if ((run)->minors > 0)                                                              \
            (run)->r[0] = r0;                                                               \
        if ((run)->minors > 1)                                                              \
            (run)->r[1] = r1;                                                               \
        (run)->at = at;                                                                     \
    } while (0)

typedef int64_t (*scan_fn)(const char *base, Run *run, int64_t len, const Test *t);
typedef void (*add_fn)(const char *base, Run *run, int64_t len, void *acc);

/* The first of the next `len` steps whose voxel is a hit (its position), or -1 (the run
 * then `len` steps further): hit_ SUFFIX's test, step by step. */
#define SCAN(SUFFIX, T, ABOVE)                                                                \
    static int64_t scan_##SUFFIX(const char *base, Run *run, int64_t len, const Test *t)    \
    {                                                                                       \
        if (t->mode == T_ALWAYS)                                                            \
            return len > 0 ? 0 : -1;                                                        \
        if (t->mode == T_NONZERO)                                                           \
            RUN_STEPS(run, len, T, if (x != 0) return j;);                                  \
        else                                                                                \
            RUN_STEPS(run, len, T, if (ABOVE) return j;);                                   \
        return -1;                                                                          \
    }

SCAN(i8, int8_t, (int64_t)x > t->ti)
SCAN(i16, int16_t, (int64_t)x > t->ti)
SCAN(i32, int32_t, (int64_t)x > t->ti)
SCAN(i64, int64_t, x > t->ti)
SCAN(u8, uint8_t, (uint64_t)x > t->tu)
SCAN(u16, uint16_t, (uint64_t)x > t->tu)
SCAN(u32, uint32_t, (uint64_t)x > t->tu)
SCAN(u64, uint64_t, x > t->tu)
SCAN(f32, float, (double)x > t->tf)
SCAN(f64, double, x > t->tf)

/* acc += the next `len` steps' voxels, one at a time in ray order (sum_ SUFFIX's rule). */
#define ADD(SUFFIX, T, ACC, CAST)                                                             \
    static void add_##SUFFIX(const char *base, Run *run, int64_t len, void *acc)            \
    {                                                                                       \
        ACC total = *(ACC *)acc;                                                            \
        RUN_STEPS(run, len, T, total += CAST(x););                                          \
        *(ACC *)acc = total;                                                                \
    }

ADD(i8, int8_t, uint64_t, AS_U64)
ADD(i16, int16_t, uint64_t, AS_U64)
ADD(i32, int32_t, uint64_t, AS_U64)
ADD(i64, int64_t, uint64_t, AS_U64)
ADD(u8, uint8_t, uint64_t, (uint64_t))
ADD(u16, uint16_t, uint64_t, (uint64_t))
ADD(u32, uint32_t, uint64_t, (uint64_t))
ADD(u64, uint64_t, uint64_t, (uint64_t))
ADD(f32, float, double, AS_F64)
ADD(f64, double, double, AS_F64)

static const scan_fn SCANS[NCODES] = {scan_i8, scan_i16, scan_i32, scan_i64, scan_u8,
                                      scan_u16, scan_u32, scan_u64, scan_f32, scan_f64};
static const add_fn ADDS[NCODES] = {add_i8, add_i16, add_i32, add_i64, add_u8,
                                    add_u16, add_u32, add_u64, add_f32, add_f64};

/* Whether a started generator is the running line with at most two minor axes. */
static int fused(const Gen *g)
{
    return g->family == F_LINE && g->running && g->run.minors <= 2;
}

/* The steps of the running line up to its next turn (or its end); the turn made first. */
static int64_t run_stretch(Gen *g)
{
    if (g->i == g->run.next_sw)
        run_turn(&g->run, g->i);
    return (g->stop < g->run.next_sw ? g->stop : g->run.next_sw) - g->i;
}

/* ------------------------------------------------------------ jobs over rays */

enum { OP_FIRST_HIT, OP_PROJECT };

typedef struct {
    const int64_t *st, *en;
    Py_ssize_t m;
    int family, dim, policy, skip_first, skip_last, op, code, threads;
    const char *base;
    int64_t shape[MAX_DIM];
    Py_ssize_t strides[MAX_DIM];
    Test test;
    int64_t *index, *voxel; /* first_hit: m steps, (m, D) voxels */
    char *sums;             /* project: m accumulators of 8 bytes (uint64 or double) */
} Job;

typedef struct {
    const Job *job;
    int t;
    int64_t walked; /* steps generated by this thread */
} Worker;

/* first_hit of ray j: its step and voxel, or -1 and -1s; returns the steps walked. */
static int64_t first_hit_ray(const Job *b, Py_ssize_t j)
{
    const int64_t *p = b->st + j * b->dim, *q = b->en + j * b->dim;
    Py_ssize_t off[BUFFER];
    int64_t walked = 0, found = -1, len, want = FIRST_BLOCK;
    int64_t *v = b->voxel + j * b->dim;
    Gen g;
    gen_start(&g, b->family, p, q, b->dim, b->shape, b->strides, b->policy, b->skip_first,
              b->skip_last);
    if (fused(&g)) { /* the line, in registers: no blocks, no buffer */
        scan_fn scan = SCANS[b->code];
        while (found < 0 && (len = run_stretch(&g)) > 0) {
            int64_t at = scan(b->base, &g.run, len, &b->test);
            walked += at >= 0 ? at + 1 : len;
            g.i += len;
            if (at >= 0)
                found = gen_voxel(&g, p, q, len, at, v);
        }
    }
    hit_fn hit = HITS[b->code];
    while (found < 0 && !fused(&g) && (len = gen_next(&g, off, want)) > 0) {
        walked += len;
        want = 2 * want < BLOCK ? 2 * want : BLOCK;
        int64_t at = hit(b->base, off, len, &b->test);
        if (at >= 0)
            found = gen_voxel(&g, p, q, len, at, v);
    }
    b->index[j] = found;
    if (found < 0)
        for (int k = 0; k < b->dim; k++)
            v[k] = -1;
    return walked;
}

/* project of ray j: the sum of its kept voxels into sums[j]; returns the steps walked. */
static int64_t project_ray(const Job *b, Py_ssize_t j)
{
    const int64_t *p = b->st + j * b->dim, *q = b->en + j * b->dim;
    Py_ssize_t off[BUFFER];
    int64_t walked = 0, len;
    char acc[8] = {0}; /* all-zero bytes: 0 as uint64 and as double (IEEE 754) */
    Gen g;
    gen_start(&g, b->family, p, q, b->dim, b->shape, b->strides, b->policy, b->skip_first,
              b->skip_last);
    if (fused(&g)) {
        add_fn add = ADDS[b->code];
        while ((len = run_stretch(&g)) > 0) {
            add(b->base, &g.run, len, acc);
            walked += len, g.i += len;
        }
    }
    sum_fn sum = SUMS[b->code];
    while (!fused(&g) && (len = gen_next(&g, off, BLOCK)) > 0) {
        walked += len;
        sum(b->base, off, len, acc);
    }
    memcpy(b->sums + 8 * j, acc, 8);
    return walked;
}

static void *run_worker(void *arg)
{
    Worker *w = arg;
    const Job *b = w->job;
    for (Py_ssize_t c = (Py_ssize_t)w->t * RAY_CHUNK; c < b->m;
         c += (Py_ssize_t)b->threads * RAY_CHUNK) {
        Py_ssize_t stop = c + RAY_CHUNK < b->m ? c + RAY_CHUNK : b->m;
        for (Py_ssize_t j = c; j < stop; j++)
            w->walked += b->op == OP_FIRST_HIT ? first_hit_ray(b, j) : project_ray(b, j);
    }
    return NULL;
}

/* Every ray on `threads` threads (the caller's included; a thread that cannot start has
 * its share run by the caller). Returns the steps walked. Called without the GIL. */
static int64_t run_job(Job *b)
{
    Worker workers[MAX_THREADS];
    pthread_t ids[MAX_THREADS];
    int started[MAX_THREADS] = {0};
    int64_t walked = 0;
    for (int t = 0; t < b->threads; t++)
        workers[t] = (Worker){b, t, 0};
    for (int t = 1; t < b->threads; t++)
        started[t] = pthread_create(&ids[t], NULL, run_worker, &workers[t]) == 0;
    run_worker(&workers[0]);
    for (int t = 1; t < b->threads; t++) {
        if (started[t])
            pthread_join(ids[t], NULL);
        else
            run_worker(&workers[t]);
    }
    for (int t = 0; t < b->threads; t++)
        walked += workers[t].walked;
    return walked;
}

/* ------------------------------------------------------------ buffers */

/* A C-contiguous int64 buffer of `count` entries, copied into malloc'd memory. */
static int64_t *copy_int64(PyObject *obj, Py_ssize_t count, const char *name)
{
    Py_buffer view;
    if (PyObject_GetBuffer(obj, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0)
        return NULL;
    int ok = view.itemsize == 8 && view.format != NULL && strchr("lq", view.format[0]) &&
             view.format[1] == '\0' && view.len == count * 8;
    int64_t *copy = ok ? malloc((size_t)(count > 0 ? count : 1) * 8) : NULL;
    if (copy != NULL)
        memcpy(copy, view.buf, (size_t)count * 8);
    PyBuffer_Release(&view);
    if (!ok)
        PyErr_Format(PyExc_ValueError, "%s must be a C-contiguous int64 buffer of %zd entries",
                     name, count);
    else if (copy == NULL)
        PyErr_NoMemory();
    return copy;
}

/* Every coordinate in the family's range of this file: (-2**30, 2**30) for the line,
 * (-2**59, 2**59) for the walk and the supercover, whose D must be 2 or 3. */
static int family_ok(int family, int dim, const int64_t *c, Py_ssize_t count)
{
    if (family == F_LINE)
        return coords_ok(c, count);
    if (dim != 2 && dim != 3)
        return 0;
    for (Py_ssize_t j = 0; j < count; j++)
        if (c[j] <= -WALK_LIMIT || c[j] >= WALK_LIMIT)
            return 0;
    return 1;
}

/* Whether `policy` names a policy of the family: a tie policy, or a corner policy. */
static int policy_ok(int family, int policy)
{
    return policy >= 0 && policy < (family == F_LINE ? NPOLICIES : NCORNERS);
}

/* A writable C-contiguous buffer of exactly `len` bytes. */
static int writable(PyObject *obj, Py_buffer *view, Py_ssize_t len, const char *name)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE) < 0)
        return -1;
    if (view->len != len) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_ValueError, "%s must be a writable buffer of %zd bytes", name, len);
        return -1;
    }
    return 0;
}

/* The volume (any strides, item size of `code`, D axes) into the job's base/shape/strides. */
static int load_volume(Job *b, PyObject *volume, Py_buffer *view)
{
    if (PyObject_GetBuffer(volume, view, PyBUF_STRIDES) < 0)
        return -1;
    if (view->ndim != b->dim || view->itemsize != SIZES[b->code]) {
        PyBuffer_Release(view);
        PyErr_SetString(PyExc_ValueError, "volume must have D axes and the code's item size");
        return -1;
    }
    for (int k = 0; k < b->dim; k++) {
        b->shape[k] = view->shape[k];
        b->strides[k] = view->strides[k];
    }
    b->base = view->buf;
    return 0;
}

/*
 * read(op, family, starts, ends, m, dim, policy, skip_first, skip_last, volume, code, mode,
 *      ti, tu, tf, threads, out_a, out_b) -> steps walked. op 0 (first_hit): out_a the
 * (m,) int64 indices, out_b the (m, D) int64 voxels; op 1 (project): out_a m 8-byte sums
 * (uint64 for integer codes, double for float ones), out_b None. family 0 (line, policy:
 * a tie policy), 1 (walk, policy: a corner policy), 2 (supercover). starts/ends: int64
 * (m, D) in the family's range (family_ok). GIL released while the rays run.
 */
static PyObject *py_read(PyObject *self, PyObject *args)
{
    PyObject *starts, *ends, *volume, *out_a, *out_b;
    Py_ssize_t m;
    long long ti;
    unsigned long long tu;
    Job b = {0};
    (void)self;
    if (!PyArg_ParseTuple(args, "iiOOniippOiiLKdiOO:read", &b.op, &b.family, &starts, &ends,
                          &m, &b.dim, &b.policy, &b.skip_first, &b.skip_last, &volume, &b.code,
                          &b.test.mode, &ti, &tu, &b.test.tf, &b.threads, &out_a, &out_b))
        return NULL;
    b.m = m, b.test.ti = (int64_t)ti, b.test.tu = (uint64_t)tu;
    if (b.op < 0 || b.op > OP_PROJECT || b.family < 0 || b.family >= NFAMILIES ||
        !policy_ok(b.family, b.policy) || b.dim < 1 || b.dim > MAX_DIM || m < 0 ||
        b.code < 0 || b.code >= NCODES || b.test.mode < 0 || b.test.mode > T_ALWAYS ||
        b.threads < 1)
        return PyErr_Format(PyExc_ValueError,
                            "bad op, family, policy, D, m, code, test or threads");
    if (b.threads > MAX_THREADS)
        b.threads = MAX_THREADS;
    Py_buffer vol, va, vb;
    int have_b = 0;
    int64_t walked = 0, *st = NULL, *en = NULL;
    if (load_volume(&b, volume, &vol) < 0)
        return NULL;
    st = copy_int64(starts, m * b.dim, "starts");
    en = st ? copy_int64(ends, m * b.dim, "ends") : NULL;
    if (en == NULL)
        goto release_volume;
    if (!family_ok(b.family, b.dim, st, m * b.dim) || !family_ok(b.family, b.dim, en, m * b.dim)) {
        PyErr_SetString(PyExc_ValueError, "starts and ends must lie in the family's range here "
                        "(the line: (-2**30, 2**30); the walk, the supercover: D = 2, 3 and "
                        "(-2**59, 2**59))");
        goto release_volume;
    }
    b.st = st, b.en = en;
    if (writable(out_a, &va, m * 8, "out_a") < 0)
        goto release_volume;
    if (b.op == OP_FIRST_HIT) {
        if (writable(out_b, &vb, m * b.dim * 8, "out_b") < 0)
            goto release_a;
        have_b = 1;
        b.index = va.buf, b.voxel = vb.buf;
    } else {
        b.sums = va.buf;
    }
    Py_BEGIN_ALLOW_THREADS
    walked = run_job(&b);
    Py_END_ALLOW_THREADS
    if (have_b)
        PyBuffer_Release(&vb);
release_a:
    PyBuffer_Release(&va);
release_volume:
    PyBuffer_Release(&vol);
    free(st), free(en);
    if (PyErr_Occurred())
        return NULL;
    return PyLong_FromLongLong((long long)walked);
}

/* One ray's arguments (family, p, q, dim, policy, skip_first, skip_last) into b, p, q. */
static int one_ray(Job *b, PyObject *p_obj, PyObject *q_obj, int64_t **p, int64_t **q)
{
    if (b->family < 0 || b->family >= NFAMILIES || !policy_ok(b->family, b->policy) ||
        b->dim < 1 || b->dim > MAX_DIM || b->code < 0 || b->code >= NCODES) {
        PyErr_SetString(PyExc_ValueError, "bad family, policy, D or code");
        return -1;
    }
    *p = copy_int64(p_obj, b->dim, "p");
    *q = *p ? copy_int64(q_obj, b->dim, "q") : NULL;
    if (*q != NULL && (!family_ok(b->family, b->dim, *p, b->dim) ||
                       !family_ok(b->family, b->dim, *q, b->dim)))
        PyErr_SetString(PyExc_ValueError, "p and q must lie in the family's range here");
    return PyErr_Occurred() ? -1 : 0;
}

/*
 * kept(family, p, q, dim, policy, skip_first, skip_last, volume, code) -> count: the
 * number of kept voxels of one ray (p, q: int64 (D,), in the family's range) in the
 * volume, which gather() reads.
 */
static PyObject *py_kept(PyObject *self, PyObject *args)
{
    PyObject *p_obj, *q_obj, *volume;
    Job b = {0};
    int64_t *p = NULL, *q = NULL, count = 0;
    (void)self;
    if (!PyArg_ParseTuple(args, "iOOiippOi:kept", &b.family, &p_obj, &q_obj, &b.dim, &b.policy,
                          &b.skip_first, &b.skip_last, &volume, &b.code))
        return NULL;
    if (b.code < 0 || b.code >= NCODES)
        return PyErr_Format(PyExc_ValueError, "bad code");
    Py_buffer vol;
    if (load_volume(&b, volume, &vol) < 0)
        return NULL;
    if (one_ray(&b, p_obj, q_obj, &p, &q) == 0) {
        Gen g;
        count = gen_start(&g, b.family, p, q, b.dim, b.shape, b.strides, b.policy,
                          b.skip_first, b.skip_last);
        if (b.family == F_SUPERCOVER)
            count = supercover_count(&g);
    }
    PyBuffer_Release(&vol);
    free(p), free(q);
    if (PyErr_Occurred())
        return NULL;
    return PyLong_FromLongLong((long long)count);
}

/*
 * gather(family, p, q, dim, policy, skip_first, skip_last, volume, code, out): the
 * volume's values along one ray (as kept() counts them) into out, a writable C-contiguous
 * buffer of count items of the volume's item size. GIL released while copying.
 */
static PyObject *py_gather(PyObject *self, PyObject *args)
{
    PyObject *p_obj, *q_obj, *volume, *out_obj;
    Job b = {0};
    int64_t *p = NULL, *q = NULL;
    (void)self;
    if (!PyArg_ParseTuple(args, "iOOiippOiO:gather", &b.family, &p_obj, &q_obj, &b.dim,
                          &b.policy, &b.skip_first, &b.skip_last, &volume, &b.code, &out_obj))
        return NULL;
    if (b.code < 0 || b.code >= NCODES)
        return PyErr_Format(PyExc_ValueError, "bad code");
    Py_buffer vol, out;
    if (load_volume(&b, volume, &vol) < 0)
        return NULL;
    if (one_ray(&b, p_obj, q_obj, &p, &q) == 0) {
        Gen g;
        int64_t count = gen_start(&g, b.family, p, q, b.dim, b.shape, b.strides, b.policy,
                                  b.skip_first, b.skip_last);
        if (b.family == F_SUPERCOVER)
            count = supercover_count(&g);
        int size = SIZES[b.code];
        if (writable(out_obj, &out, (Py_ssize_t)(count * size), "out") == 0) {
            char *dst = out.buf, *end = dst + count * size;
            Py_ssize_t off[BUFFER];
            int64_t len;
            Py_BEGIN_ALLOW_THREADS
            while ((len = gen_next(&g, off, BLOCK)) > 0)
                for (int64_t j = 0; j < len && dst < end; j++, dst += size)
                    memcpy(dst, b.base + off[j], (size_t)size);
            Py_END_ALLOW_THREADS
            PyBuffer_Release(&out);
        }
    }
    PyBuffer_Release(&vol);
    free(p), free(q);
    if (PyErr_Occurred())
        return NULL;
    Py_RETURN_NONE;
}

/* ------------------------------------------------------------ the benchmark's baseline */

/*
 * The baseline a user would write (voxline bench --volume): first_hit by Amanatides-Woo
 * in double precision on a C-contiguous uint8 3D volume, for rays from p toward q (both
 * inside the volume). t runs over [0, 1] along the segment between voxel centres; axis k
 * first crosses at t = 1/(2 a_k), then every 1/a_k; the smallest tMax moves (strict `<`:
 * the walk "zyx" when the sums are exact). It makes the known N = sum a_k moves. Not
 * exact: a tMax rounded the wrong way misorders a corner. Never used for a result, only
 * timed and compared with first_hit(family="walk", corners="zyx").
 */
static int64_t float_first_hit(const uint8_t *vol, const int64_t *shape, const int64_t *p,
                               const int64_t *q)
{
    int64_t v[3], step[3], n = 0;
    double tmax[3], tdelta[3];
    for (int k = 0; k < 3; k++) {
        int64_t d = q[k] - p[k];
        v[k] = p[k];
        step[k] = d > 0 ? 1 : -1;
        n += d > 0 ? d : -d;
        tdelta[k] = d != 0 ? 1.0 / (double)(d > 0 ? d : -d) : HUGE_VAL;
        tmax[k] = d != 0 ? 0.5 * tdelta[k] : HUGE_VAL;
    }
    for (int64_t i = 0;; i++) {
        if (vol[(v[0] * shape[1] + v[1]) * shape[2] + v[2]] != 0)
            return i;
        if (i == n)
            return -1;
        int k = tmax[0] < tmax[1] ? (tmax[0] < tmax[2] ? 0 : 2) : (tmax[1] < tmax[2] ? 1 : 2);
        v[k] += step[k];
        tmax[k] += tdelta[k];
    }
}

/* float_first_hit(starts, ends, m, volume, out_index): the baseline on every ray (int64
 * (m, 3), both ends inside the C-contiguous uint8 volume), one thread, the GIL released. */
static PyObject *py_float_first_hit(PyObject *self, PyObject *args)
{
    PyObject *starts, *ends, *volume, *out_obj;
    Py_ssize_t m;
    (void)self;
    if (!PyArg_ParseTuple(args, "OOnOO:float_first_hit", &starts, &ends, &m, &volume, &out_obj))
        return NULL;
    Py_buffer vol, out;
    if (PyObject_GetBuffer(volume, &vol, PyBUF_C_CONTIGUOUS) < 0)
        return NULL;
    int64_t *st = copy_int64(starts, m * 3, "starts");
    int64_t *en = st ? copy_int64(ends, m * 3, "ends") : NULL;
    if (en != NULL && (vol.ndim != 3 || vol.itemsize != 1))
        PyErr_SetString(PyExc_ValueError, "volume must be a C-contiguous 3D uint8 array");
    if (en != NULL && !PyErr_Occurred()) {
        int64_t shape[3] = {vol.shape[0], vol.shape[1], vol.shape[2]};
        for (Py_ssize_t j = 0; j < 3 * m && !PyErr_Occurred(); j++)
            if (st[j] < 0 || en[j] < 0 || st[j] >= shape[j % 3] || en[j] >= shape[j % 3])
                PyErr_SetString(PyExc_ValueError, "both ends must lie inside the volume");
        if (!PyErr_Occurred() && writable(out_obj, &out, m * 8, "out_index") == 0) {
            int64_t *index = out.buf;
            Py_BEGIN_ALLOW_THREADS
            for (Py_ssize_t j = 0; j < m; j++)
                index[j] = float_first_hit(vol.buf, shape, st + 3 * j, en + 3 * j);
            Py_END_ALLOW_THREADS
            PyBuffer_Release(&out);
        }
    }
    PyBuffer_Release(&vol);
    free(st), free(en);
    if (PyErr_Occurred())
        return NULL;
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"read", py_read, METH_VARARGS,
     "read(op, family, starts, ends, m, dim, policy, skip_first, skip_last, volume, code, "
     "mode, ti, tu, tf, threads, out_a, out_b) -> steps walked: first_hit (op 0) or project "
     "(op 1) of every ray; GIL released, threads over rays."},
    {"kept", py_kept, METH_VARARGS,
     "kept(family, p, q, dim, policy, skip_first, skip_last, volume, code) -> count."},
    {"gather", py_gather, METH_VARARGS,
     "gather(family, p, q, dim, policy, skip_first, skip_last, volume, code, out): one "
     "ray's values."},
    {"float_first_hit", py_float_first_hit, METH_VARARGS,
     "float_first_hit(starts, ends, m, volume, out_index): the benchmark's float "
     "Amanatides-Woo baseline (not exact)."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "voxline.fast._volume",
                                    "A volume read along lines, in C99.", -1, methods,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__volume(void)
{
    return PyModule_Create(&module);
}
