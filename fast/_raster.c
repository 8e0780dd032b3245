/*
 * voxline.fast._raster: clipped lines and rays accumulated into a grid, in plain C99.
 *
 * One idea: the nearest-voxel line started at any step i0 with its exact
 * state, so that only the steps inside a box are ever generated
 * (voxline.spec.clip gives the definition of the kept range).
 *
 * The DDA of one axis (frame: y counts the moves from p_k toward q_k, world
 * value p_k + s*y, e = |q_k - p_k|). The spec's coordinate at step i is the
 * nearest integer to i*e/n, that is floor(N/2n) with N = 2ie + n, except at
 * a tie (N divisible by 2n: i*e/n = Y - 1/2), where the policy picks Y or
 * Y - 1. The state is
 *
 *     w = p_k + s*Y    the world value of the upper candidate Y = floor(N/2n)
 *     r = N mod 2n     0 <= r < 2n; r == 0 exactly at a tie
 *
 * and one step adds 2e to r, with one carry (w += s) when r reaches 2n
 * (2e <= 2n). The same state drives fast/spans.py's change points.
 *
 * Range. clip_lines() and rasterize() compute states themselves and take
 * coordinates with |c| < 2**30 (checked), so n, e < 2**31 and every product
 * below (2*i0*e + n, (2u - 1)*n) is < 2**63. fill_state() takes a state that
 * Python computed exactly from integers of any size (fast/clip.py), as long
 * as 4n fits int64 (r + 2e < 4n). Inputs are copied before the GIL is released; the
 * caller's arrays are never read after that.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum { SYMMETRIC, START, END, FLOOR, CEIL, EVEN, NPOLICIES };

/* |coordinate| < COORD_LIMIT for the states computed here; box faces are clamped to
 * +-BOX_LIMIT, beyond every such coordinate, which keeps the same voxels. */
#define COORD_LIMIT ((int64_t)1 << 30)
#define BOX_LIMIT ((int64_t)1 << 31)
#define MAX_DIM 32
#define MAX_THREADS 256

typedef struct {
    int64_t w;     /* world value of the upper candidate */
    int64_t r;     /* (2ie + n) mod 2n */
    int64_t two_e; /* 2e */
    int64_t two_n; /* 2n */
    int64_t s;     /* +1 or -1: the direction from p_k to q_k */
} Axis;

/* clip_tie_up (whether a tie goes to the upper candidate, per policy) and
 * clip_first_reaching (the first step whose frame value reaches u): one copy, shared with
 * _native.c's clipped line. */
#define VOXLINE_CLIP_STEPS_ONLY
#include "_clip.h"
#undef VOXLINE_CLIP_STEPS_ONLY

/* The axis's world value at the current step (h = 2i - n), then advance one step. */
static inline int64_t axis_next(Axis *a, int policy, int64_t h)
{
    int64_t v = a->w;
    if (a->r == 0 && !clip_tie_up(policy, a->w, a->s, h))
        v -= a->s;
    a->r += a->two_e;
    int64_t carry = a->r >= a->two_n; /* branch-free: a minor axis carries at random */
    a->r -= carry * a->two_n;
    a->w += carry * a->s;
    return v;
}

/* The state of one axis at step i0 (coordinates below COORD_LIMIT, 0 <= i0 <= n). */
static void axis_at(Axis *a, int64_t p, int64_t q, int64_t n, int64_t i0)
{
    int64_t e = q >= p ? q - p : p - q;
    a->s = q >= p ? 1 : -1;
    if (n == 0) { /* one voxel: r never reaches 0 or 2n */
        a->w = p, a->r = 1, a->two_e = 0, a->two_n = 2;
        return;
    }
    uint64_t num = 2 * (uint64_t)i0 * (uint64_t)e + (uint64_t)n, two_n = 2 * (uint64_t)n;
    a->w = p + a->s * (int64_t)(num / two_n);
    a->r = (int64_t)(num % two_n);
    a->two_e = 2 * e;
    a->two_n = (int64_t)two_n;
}

static inline int64_t clamp(int64_t v, int64_t lo, int64_t hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* The kept steps [*first, *first + count) of the line p..q in the box [lo, hi) (and before q
 * without endpoint): the intersection of the axes' intervals. Returns count; *n_out = n. */
static int64_t clip_line(const int64_t *p, const int64_t *q, int dim, const int64_t *lo,
                         const int64_t *hi, int policy, int endpoint, int64_t *first,
                         int64_t *n_out)
{
    int64_t n = 0;
    for (int k = 0; k < dim; k++) {
        int64_t e = q[k] >= p[k] ? q[k] - p[k] : p[k] - q[k];
        n = e > n ? e : n;
    }
    int64_t i0 = 0, i1 = endpoint ? n : n - 1;
    for (int k = 0; k < dim && i0 <= i1; k++) {
        int64_t s = q[k] >= p[k] ? 1 : -1, e = s * (q[k] - p[k]);
        int64_t a = clamp(lo[k], -BOX_LIMIT, BOX_LIMIT), b = clamp(hi[k], -BOX_LIMIT, BOX_LIMIT);
        int64_t ylo = s > 0 ? a - p[k] : p[k] - b + 1; /* the frame's [ylo, yhi) */
        int64_t yhi = s > 0 ? b - p[k] : p[k] - a + 1;
        int64_t f = clip_first_reaching(ylo, e, n, p[k], s, policy);
        int64_t l = clip_first_reaching(yhi, e, n, p[k], s, policy) - 1;
        i0 = f > i0 ? f : i0;
        i1 = l < i1 ? l : i1;
    }
    *first = i0;
    *n_out = n;
    return i1 >= i0 ? i1 - i0 + 1 : 0;
}

static int coords_ok(const int64_t *c, int64_t count)
{
    for (int64_t j = 0; j < count; j++)
        if (c[j] <= -COORD_LIMIT || c[j] >= COORD_LIMIT)
            return 0;
    return 1;
}

/* count voxels from the axes' states (step i0, h0 = 2*i0 - n, clamped by the caller when
 * large) into out: row k at out + k*stride, int32 (size 4) or int64 (size 8). Axis by axis,
 * so each axis's state stays in registers and its row is written in order. */
static void fill_axes(Axis *axes, int dim, int64_t count, int64_t h0, int policy, void *out,
                      int64_t stride, int size)
{
    for (int k = 0; k < dim; k++) {
        Axis a = axes[k];
        if (size == 4) {
            int32_t *row = (int32_t *)out + k * stride;
            for (int64_t j = 0; j < count; j++)
                row[j] = (int32_t)axis_next(&a, policy, h0 + 2 * j);
        } else {
            int64_t *row = (int64_t *)out + k * stride;
            for (int64_t j = 0; j < count; j++)
                row[j] = axis_next(&a, policy, h0 + 2 * j);
        }
        axes[k] = a;
    }
}

/* fast/_volume.c includes this file up to here for the DDA and clip above (one copy). */
#ifndef VOXLINE_LINE_DDA_ONLY

/* ------------------------------------------------------------ buffers */

/* *res = a * b * c when every factor is >= 0 and the product fits Py_ssize_t; else 0 and
 * *res untouched. Every size product of this file goes through here (issue 24's audit). */
static int size_product(int64_t a, int64_t b, int64_t c, Py_ssize_t *res)
{
    if (a < 0 || b < 0 || c < 0)
        return 0;
    if (b != 0 && a > PY_SSIZE_T_MAX / b)
        return 0;
    int64_t ab = a * b;
    if (c != 0 && ab > PY_SSIZE_T_MAX / c)
        return 0;
    *res = (Py_ssize_t)(ab * c);
    return 1;
}

/* A C-contiguous int64 buffer of `count` entries, copied into malloc'd memory. */
static int64_t *copy_int64(PyObject *obj, Py_ssize_t count, const char *name)
{
    Py_buffer view;
    Py_ssize_t bytes;
    if (!size_product(count, 8, 1, &bytes)) {
        PyErr_Format(PyExc_ValueError, "%s: %zd entries do not fit the address space", name,
                     count);
        return NULL;
    }
    if (PyObject_GetBuffer(obj, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0)
        return NULL;
    int ok = view.itemsize == 8 && view.format != NULL && strchr("lq", view.format[0]) &&
             view.format[1] == '\0' && view.len == bytes;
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

static int check_policy(int policy)
{
    if (policy < 0 || policy >= NPOLICIES) {
        PyErr_Format(PyExc_ValueError, "ties code must be in 0..%d, got %d", NPOLICIES - 1,
                     policy);
        return -1;
    }
    return 0;
}

/* ------------------------------------------------------------ lines */

typedef struct {
    int64_t *st, *en, *lo, *hi, *first, *offsets;
    Py_ssize_t m;
    int dim, policy, endpoint;
} Batch;

static void batch_free(Batch *b)
{
    free(b->st), free(b->en), free(b->lo), free(b->hi), free(b->first), free(b->offsets);
}

static int batch_load(Batch *b, PyObject *starts, PyObject *ends, PyObject *lo, PyObject *hi)
{
    b->st = copy_int64(starts, b->m * b->dim, "starts");
    b->en = b->st ? copy_int64(ends, b->m * b->dim, "ends") : NULL;
    b->lo = b->en ? copy_int64(lo, b->dim, "lo") : NULL;
    b->hi = b->lo ? copy_int64(hi, b->dim, "hi") : NULL;
    if (b->hi == NULL)
        return -1;
    if (!coords_ok(b->st, b->m * b->dim) || !coords_ok(b->en, b->m * b->dim)) {
        PyErr_SetString(PyExc_ValueError, "starts and ends must lie in (-2**30, 2**30) here");
        return -1;
    }
    return 0;
}

/*
 * clip_lines(starts, ends, lo, hi, m, dim, ties, endpoint, empty, dtype, limit) ->
 * (block, offsets): every line clipped to [lo, hi) (int64 (m, D), (m, D), (D,), (D,); ties a
 * code). The (D, total) block of dtype int32 or int64 and the (m + 1,) int64 offsets are
 * allocated by empty(shape, dtype); line j is block[:, offsets[j]:offsets[j + 1]]. When
 * total > limit, returns total (an int) and allocates nothing.
 */
static PyObject *py_clip_lines(PyObject *self, PyObject *args)
{
    PyObject *starts, *ends, *lo, *hi, *empty, *dtype, *block = NULL, *offs = NULL;
    Py_ssize_t m;
    long long limit;
    Batch b = {0};
    (void)self;
    if (!PyArg_ParseTuple(args, "OOOOniipOOL:clip_lines", &starts, &ends, &lo, &hi, &m,
                          &b.dim, &b.policy, &b.endpoint, &empty, &dtype, &limit))
        return NULL;
    b.m = m;
    Py_ssize_t bytes;
    if (check_policy(b.policy) < 0 || b.dim < 1 || b.dim > MAX_DIM || m < 0 ||
        !size_product(m + 1, b.dim, 8, &bytes))
        return PyErr_Occurred() ? NULL : PyErr_Format(PyExc_ValueError, "bad m or D");
    if (batch_load(&b, starts, ends, lo, hi) < 0)
        goto done;
    b.first = malloc((size_t)(m + 1) * 8);
    b.offsets = malloc((size_t)(m + 1) * 8);
    if (b.first == NULL || b.offsets == NULL) {
        PyErr_NoMemory();
        goto done;
    }
    b.offsets[0] = 0; /* O(D) per line: not worth releasing the GIL for */
    for (Py_ssize_t j = 0; j < m; j++) {
        int64_t n;
        int64_t count = clip_line(b.st + j * b.dim, b.en + j * b.dim, b.dim, b.lo, b.hi,
                                  b.policy, b.endpoint, &b.first[j], &n);
        b.offsets[j + 1] = b.offsets[j] + count;
    }
    int64_t total = b.offsets[m];
    if (total > limit) { /* the caller raises its own error, naming the limit */
        batch_free(&b);
        return PyLong_FromLongLong((long long)total);
    }
    block = PyObject_CallFunction(empty, "((iL)O)", b.dim, (long long)total, dtype);
    offs = block ? PyObject_CallFunction(empty, "((n)s)", m + 1, "int64") : NULL;
    Py_buffer out, ov;
    if (offs == NULL || PyObject_GetBuffer(block, &out, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE) < 0)
        goto done;
    if (PyObject_GetBuffer(offs, &ov, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE) < 0) {
        PyBuffer_Release(&out);
        goto done;
    }
    int size = (int)out.itemsize;
    Py_ssize_t want = -1;
    if ((size != 4 && size != 8) || !size_product(b.dim, total, size, &want) ||
        out.len != want || ov.len != (Py_ssize_t)((m + 1) * 8)) {
        PyErr_SetString(PyExc_ValueError, "empty() returned a buffer of the wrong size");
    } else {
        memcpy(ov.buf, b.offsets, (size_t)(m + 1) * 8);
        void *base = out.buf;
        PyThreadState *save = total >= 4096 ? PyEval_SaveThread() : NULL; /* GIL released */
        Axis axes[MAX_DIM];
        for (Py_ssize_t j = 0; j < m; j++) {
            const int64_t *p = b.st + j * b.dim, *q = b.en + j * b.dim;
            int64_t count = b.offsets[j + 1] - b.offsets[j], n = 0, i0 = b.first[j];
            if (count == 0)
                continue;
            for (int k = 0; k < b.dim; k++) {
                int64_t e = q[k] >= p[k] ? q[k] - p[k] : p[k] - q[k];
                n = e > n ? e : n;
            }
            for (int k = 0; k < b.dim; k++)
                axis_at(&axes[k], p[k], q[k], n, i0);
            char *dst = (char *)base + b.offsets[j] * size;
            fill_axes(axes, b.dim, count, 2 * i0 - n, b.policy, dst, total, size);
        }
        if (save != NULL)
            PyEval_RestoreThread(save);
    }
    PyBuffer_Release(&out);
    PyBuffer_Release(&ov);
done:
    batch_free(&b);
    if (PyErr_Occurred()) {
        Py_XDECREF(block);
        Py_XDECREF(offs);
        return NULL;
    }
    PyObject *result = PyTuple_Pack(2, block, offs);
    Py_DECREF(block);
    Py_DECREF(offs);
    return result;
}

/*
 * fill_state(axes, dim, count, h0, ties, out): count voxels from a state Python computed
 * exactly (axes: int64 (D, 5) rows w, r, 2e, 2n, s with 0 <= r < 2n, 0 <= 2e <= 2n,
 * 2n <= INT64_MAX / 2, s = +-1;
 * h0 = 2*i0 - n clamped to [-2*count - 1, 1]) into out, a writable C-contiguous (D, count)
 * int32 or int64 buffer. Every value stays between p_k and q_k, so no overflow.
 */
static PyObject *py_fill_state(PyObject *self, PyObject *args)
{
    PyObject *axes_obj, *out_obj;
    int dim, policy;
    long long count, h0;
    (void)self;
    if (!PyArg_ParseTuple(args, "OiLLiO:fill_state", &axes_obj, &dim, &count, &h0, &policy,
                          &out_obj))
        return NULL;
    if (check_policy(policy) < 0)
        return NULL;
    Py_ssize_t values;
    if (dim < 1 || dim > MAX_DIM || !size_product(dim, count, 8, &values) ||
        h0 < -2 * count - 1 || h0 > 1) /* count < 2**60 here: -2 * count - 1 fits */
        return PyErr_Format(PyExc_ValueError, "bad dim, count or h0");
    int64_t *state = copy_int64(axes_obj, (Py_ssize_t)dim * 5, "axes");
    if (state == NULL)
        return NULL;
    Axis axes[MAX_DIM];
    for (int k = 0; k < dim; k++) {
        const int64_t *row = state + 5 * k;
        axes[k] = (Axis){row[0], row[1], row[2], row[3], row[4]};
        int ok = row[3] > 0 && row[3] <= INT64_MAX / 2 && row[1] >= 0 && row[1] < row[3] &&
                 row[2] >= 0 && row[2] <= row[3] && (row[4] == 1 || row[4] == -1);
        if (!ok) {
            free(state);
            return PyErr_Format(PyExc_ValueError, "axes row %d is not a valid state", k);
        }
    }
    free(state);
    Py_buffer out;
    if (PyObject_GetBuffer(out_obj, &out, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE) < 0)
        return NULL;
    int size = (int)out.itemsize;
    Py_ssize_t want = -1;
    if ((size != 4 && size != 8) || !size_product(dim, count, size, &want) || out.len != want) {
        PyBuffer_Release(&out);
        return PyErr_Format(PyExc_ValueError, "out must hold D * count int32 or int64");
    }
    Py_BEGIN_ALLOW_THREADS
    fill_axes(axes, dim, count, h0, policy, out.buf, count, size);
    Py_END_ALLOW_THREADS
    PyBuffer_Release(&out);
    Py_RETURN_NONE;
}

/* ------------------------------------------------------------ rasterize */

/* The grid's element types, by the code fast/raster.py passes (GRID_CODES there). */
enum { G_I8, G_I16, G_I32, G_I64, G_U8, G_U16, G_U32, G_U64, G_F32, G_F64, NGRID };
static const int GRID_SIZE[NGRID] = {1, 2, 4, 8, 1, 2, 4, 8, 4, 8};

typedef void (*walk_fn)(Axis *axes, int dim, int64_t count, int64_t h0, int policy,
                        char *base, const int64_t *strides, const char *weight);

/* The byte offsets in the grid of the next count (<= WALK_BLOCK) voxels, axis by axis. */
enum { WALK_BLOCK = 256 };

static void block_offsets(Axis *axes, int dim, int64_t count, int64_t h0, int policy,
                          const int64_t *strides, int64_t *off)
{
    for (int64_t j = 0; j < count; j++)
        off[j] = 0;
    for (int k = 0; k < dim; k++) {
        Axis a = axes[k];
        int64_t stride = strides[k];
        for (int64_t j = 0; j < count; j++)
            off[j] += axis_next(&a, policy, h0 + 2 * j) * stride;
        axes[k] = a;
    }
}

/* count voxels from the axes' states, adding *weight to each one's cell of the grid at
 * base (strides in bytes), WALK_BLOCK voxels at a time. Integers wrap modulo 2**bits,
 * like NumPy's add. */
#define WALK(SUFFIX, T, ADD)                                                                  \
    static void walk_##SUFFIX(Axis *axes, int dim, int64_t count, int64_t h0, int policy,    \
                              char *base, const int64_t *strides, const char *weight)        \
    {                                                                                         \
        T w;                                                                                  \
        int64_t off[WALK_BLOCK];                                                              \
        memcpy(&w, weight, sizeof w);                                                         \
        for (int64_t b = 0; b < count; b += WALK_BLOCK) {                                     \
            int64_t len = count - b < WALK_BLOCK ? count - b : WALK_BLOCK;                    \
            block_offsets(axes, dim, len, h0 + 2 * b, policy, strides, off);                  \
            for (int64_t j = 0; j < len; j++) {                                               \
                T *cell = (T *)(base + off[j]);                                               \
                ADD;                                                                          \
            }                                                                                 \
        }                                                                                     \
    }

#define WRAP(T, U) *cell = (T)(U)((U)*cell + (U)w)
WALK(i8, int8_t, WRAP(int8_t, uint8_t))
WALK(i16, int16_t, WRAP(int16_t, uint16_t))
WALK(i32, int32_t, WRAP(int32_t, uint32_t))
WALK(i64, int64_t, WRAP(int64_t, uint64_t))
WALK(u8, uint8_t, WRAP(uint8_t, uint8_t))
WALK(u16, uint16_t, WRAP(uint16_t, uint16_t))
WALK(u32, uint32_t, *cell += w)
WALK(u64, uint64_t, *cell += w)
WALK(f32, float, *cell += w)
WALK(f64, double, *cell += w)

static const walk_fn WALKS[NGRID] = {walk_i8,  walk_i16, walk_i32, walk_i64, walk_u8,
                                     walk_u16, walk_u32, walk_u64, walk_f32, walk_f64};

typedef struct {
    const int64_t *st, *en;
    const char *weights; /* m weights of the grid's type, or NULL for 1 */
    char one[8];         /* 1 in the grid's type */
    Py_ssize_t m;
    int dim, policy, endpoint, size;
    walk_fn walk;
    char *base;
    int64_t shape[MAX_DIM], strides[MAX_DIM];
} Raster;

typedef struct {
    const Raster *r;
    int64_t lo0, hi0; /* this thread's slab of axis 0 */
} Slab;

/* Every ray's voxels with lo0 <= v_0 < hi0, in ray order: no two slabs share a cell, so
 * threads never write the same memory, and each cell sees its additions in ray order. */
static void *run_slab(void *arg)
{
    const Slab *slab = arg;
    const Raster *r = slab->r;
    int64_t lo[MAX_DIM] = {0}, hi[MAX_DIM];
    Axis axes[MAX_DIM];
    memcpy(hi, r->shape, sizeof(int64_t) * (size_t)r->dim);
    lo[0] = slab->lo0, hi[0] = slab->hi0;
    for (Py_ssize_t j = 0; j < r->m; j++) {
        const int64_t *p = r->st + j * r->dim, *q = r->en + j * r->dim;
        if ((p[0] < lo[0] && q[0] < lo[0]) || (p[0] >= hi[0] && q[0] >= hi[0]))
            continue; /* the whole ray is outside this slab */
        int64_t i0, n, count = clip_line(p, q, r->dim, lo, hi, r->policy, r->endpoint, &i0, &n);
        if (count == 0)
            continue;
        for (int k = 0; k < r->dim; k++)
            axis_at(&axes[k], p[k], q[k], n, i0);
        const char *w = r->weights ? r->weights + j * r->size : r->one;
        r->walk(axes, r->dim, count, 2 * i0 - n, r->policy, r->base, r->strides, w);
    }
    return NULL;
}

/* Run the slabs on `threads` threads (the caller's thread included); a thread that cannot be
 * started has its slab run by the caller. Called without the GIL. */
static void run_slabs(const Raster *r, int threads)
{
    Slab slabs[MAX_THREADS];
    pthread_t ids[MAX_THREADS];
    int started[MAX_THREADS] = {0};
    /* extent * t / threads without the product (extent can be near INT64_MAX: a strided
     * view): with extent = whole * threads + rest, it is whole * t + rest * t / threads */
    int64_t extent = r->shape[0], whole = extent / threads, rest = extent % threads;
    for (int t = 0; t < threads; t++)
        slabs[t] = (Slab){r, whole * t + rest * t / threads,
                          whole * (t + 1) + rest * (t + 1) / threads};
    for (int t = 1; t < threads; t++)
        started[t] = pthread_create(&ids[t], NULL, run_slab, &slabs[t]) == 0;
    run_slab(&slabs[0]);
    for (int t = 1; t < threads; t++) {
        if (started[t])
            pthread_join(ids[t], NULL);
        else
            run_slab(&slabs[t]);
    }
}

static int set_one(Raster *r, int code)
{
    memset(r->one, 0, sizeof r->one);
    if (code == G_F32) {
        float f = 1.0f;
        memcpy(r->one, &f, 4);
    } else if (code == G_F64) {
        double d = 1.0;
        memcpy(r->one, &d, 8);
    } else {
        uint64_t u = 1; /* little or big endian: build the value in its own type */
        switch (GRID_SIZE[code]) {
        case 1: { uint8_t v = 1; memcpy(r->one, &v, 1); break; }
        case 2: { uint16_t v = 1; memcpy(r->one, &v, 2); break; }
        case 4: { uint32_t v = 1; memcpy(r->one, &v, 4); break; }
        default: memcpy(r->one, &u, 8);
        }
    }
    return 0;
}

/*
 * rasterize(starts, ends, m, dim, ties, endpoint, weights, out, code, threads): add the
 * weight of every ray (starts/ends int64 (m, D), |c| < 2**30) to every voxel of it inside
 * out, a writable D-dimensional grid of element type `code` (any strides); weights is None
 * or a C-contiguous buffer of m elements of that type. GIL released; threads >= 1.
 */
static PyObject *py_rasterize(PyObject *self, PyObject *args)
{
    PyObject *starts, *ends, *weights_obj, *out_obj;
    Py_ssize_t m;
    int dim, policy, endpoint, code, threads;
    Raster r = {0};
    (void)self;
    if (!PyArg_ParseTuple(args, "OOniipOOii:rasterize", &starts, &ends, &m, &dim, &policy,
                          &endpoint, &weights_obj, &out_obj, &code, &threads))
        return NULL;
    if (check_policy(policy) < 0)
        return NULL;
    Py_ssize_t bytes;
    if (dim < 1 || dim > MAX_DIM || m < 0 || code < 0 || code >= NGRID || threads < 1 ||
        !size_product(m, dim, 8, &bytes)) /* then m * dim and m * GRID_SIZE fit */
        return PyErr_Format(PyExc_ValueError, "bad m, D, grid code or threads");
    Py_buffer grid;
    if (PyObject_GetBuffer(out_obj, &grid, PyBUF_STRIDES | PyBUF_WRITABLE) < 0)
        return NULL;
    char *weights = NULL;
    int64_t *st = NULL, *en = NULL;
    if (grid.ndim != dim || grid.itemsize != GRID_SIZE[code]) {
        PyErr_SetString(PyExc_ValueError, "out must have D axes and the grid code's item size");
        goto done;
    }
    st = copy_int64(starts, m * dim, "starts");
    en = st ? copy_int64(ends, m * dim, "ends") : NULL;
    if (en == NULL)
        goto done;
    if (!coords_ok(st, m * dim) || !coords_ok(en, m * dim)) {
        PyErr_SetString(PyExc_ValueError, "starts and ends must lie in (-2**30, 2**30) here");
        goto done;
    }
    if (weights_obj != Py_None) {
        Py_buffer wv;
        if (PyObject_GetBuffer(weights_obj, &wv, PyBUF_C_CONTIGUOUS) < 0)
            goto done;
        if (wv.len != m * GRID_SIZE[code]) {
            PyErr_SetString(PyExc_ValueError, "weights must hold m items of the grid's type");
        } else if ((weights = malloc((size_t)(wv.len > 0 ? wv.len : 1))) == NULL) {
            PyErr_NoMemory();
        } else {
            memcpy(weights, wv.buf, (size_t)wv.len);
        }
        PyBuffer_Release(&wv);
        if (weights == NULL)
            goto done;
    }
    r = (Raster){.st = st, .en = en, .weights = weights, .m = m, .dim = dim, .policy = policy,
                 .endpoint = endpoint, .size = GRID_SIZE[code], .walk = WALKS[code],
                 .base = grid.buf};
    set_one(&r, code);
    for (int k = 0; k < dim; k++) {
        r.shape[k] = grid.shape[k];
        r.strides[k] = grid.strides[k];
    }
    if (threads > MAX_THREADS)
        threads = MAX_THREADS;
    if (threads > r.shape[0])
        threads = r.shape[0] > 0 ? (int)r.shape[0] : 1;
    Py_BEGIN_ALLOW_THREADS
    run_slabs(&r, threads);
    Py_END_ALLOW_THREADS
done:
    PyBuffer_Release(&grid);
    free(st), free(en), free(weights);
    if (PyErr_Occurred())
        return NULL;
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"clip_lines", py_clip_lines, METH_VARARGS,
     "clip_lines(starts, ends, lo, hi, m, dim, ties, endpoint, empty, dtype, limit) -> "
     "(block, offsets) or total: every line's voxels in [lo, hi); GIL released."},
    {"fill_state", py_fill_state, METH_VARARGS,
     "fill_state(axes, dim, count, h0, ties, out): count voxels from an exact state."},
    {"rasterize", py_rasterize, METH_VARARGS,
     "rasterize(starts, ends, m, dim, ties, endpoint, weights, out, code, threads): every "
     "ray's weight added to its voxels in out; GIL released, threads by slabs of axis 0."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "voxline.fast._raster",
                                    "Clipped lines and rays into grids, in C99.", -1, methods,
                                    NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__raster(void)
{
    return PyModule_Create(&module);
}
#endif /* VOXLINE_LINE_DDA_ONLY */
