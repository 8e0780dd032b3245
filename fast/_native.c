/*
 * voxline.fast._native: the line kernels in plain C99 (Python C API + buffer protocol).
 *
 * The kernels themselves are in _kernels.h, compiled here once per instruction
 * set (runtime dispatch, as NumPy does): baseline (what the build flags give:
 * SSE2 on x86-64), and on x86-64 with GCC or clang also avx2 and avx512 (target
 * options switched on for those functions only, so the module still loads on
 * any x86-64 CPU). At import the best variant the CPU supports is chosen;
 * set_isa() (VOXLINE_ISA from Python) forces another.
 *
 *   kaufman  voxel by voxel, one decision per minor axis per voxel (paper section 3)
 *   spans    span by span, half computed and mirrored (sections 4-5)
 *   spans2   spans with Rokne's double step (section 5)
 *   floor    writes n + 1 voxels with no line logic: the cost of the output alone
 *   auto     per line: kaufman for short lines; beyond, per axis spans2 for long runs, else
 *            lanes (voxline.line/lines)
 *   lanes    voxline's own (not the paper's): a multi-lane DDA per axis, LANES steps per
 *            vector operation, no division
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

/* NumPy's C API: the arrays line() and lines() return are made here, in their final
 * layout (no Python call to numpy.empty, no transposed view made afterwards). */
#define NPY_NO_DEPRECATED_API NPY_1_22_API_VERSION
#define NPY_TARGET_VERSION NPY_1_22_API_VERSION
#include <numpy/arrayobject.h>

#include <stdint.h>
#include <string.h>

#if !defined(_WIN32)
#include <pthread.h>
#define VOXLINE_THREADS 1
#endif

#ifndef VOXLINE_CC
#define VOXLINE_CC "unknown"
#endif
#ifndef VOXLINE_CFLAGS
#define VOXLINE_CFLAGS "unknown"
#endif

#include "_kernel_defs.h" /* the codes, the kernels' types, auto's constants */

static const char *const POLICY_NAMES[NPOLICIES] = {
    "symmetric", "start", "end", "floor", "ceil", "even"};

static const char *const KERNEL_NAMES[NKERNELS] = {"kaufman", "spans", "spans2", "floor",
                                                   "auto", "lanes"};

/* The longest line workload() allocates a buffer for (ValueError beyond). */
#define MAX_COLUMNS ((int64_t)1 << 28)

#include "_clip.h" /* the kept steps of a clipped line, O(D) */

/* ------------------------------------------------------------ variants */

/* baseline: the build's own flags (_kernel_defs.h) */
#define ISA(name) name##_baseline
#define RUN_BLOCK BASELINE_RUN_BLOCK
#define LANES BASELINE_LANES
#define STORE_BLOCK(d, v) BASELINE_STORE_BLOCK(d, v)
#define STORE_HALF_BLOCK(d, v) BASELINE_STORE_HALF_BLOCK(d, v)
#include "_kernels.h"
#undef ISA
#undef RUN_BLOCK
#undef LANES
#undef STORE_LANES_PART
#undef STORE_BLOCK
#undef STORE_HALF_BLOCK

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(VOXLINE_NO_DISPATCH)
#define VOXLINE_X86_DISPATCH 1
#include <immintrin.h>

/* avx2: one 32-byte store per block of 8 */
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif
#define ISA(name) name##_avx2
#define RUN_BLOCK 8
#define LANES 8
/* the first c (< 8) lanes of a vector at d, nothing written beyond them */
#define STORE_LANES_PART(d, v, c)                                                            \
    _mm256_maskstore_epi32((int *)(void *)(d),                                               \
                           _mm256_cmpgt_epi32(_mm256_set1_epi32(c),                          \
                                              _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)),     \
                           (__m256i)(v))
#define STORE_BLOCK(d, v) _mm256_storeu_si256((__m256i *)(void *)(d), _mm256_set1_epi32(v))
#define STORE_HALF_BLOCK(d, v) _mm_storeu_si128((__m128i *)(void *)(d), _mm_set1_epi32(v))
#include "_kernels.h"
#undef ISA
#undef RUN_BLOCK
#undef LANES
#undef STORE_LANES_PART
#undef STORE_BLOCK
#undef STORE_HALF_BLOCK
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

/* avx512: one 64-byte store per block of 16 */
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,avx512f"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,avx512f")
#endif
#define ISA(name) name##_avx512
#define RUN_BLOCK 16
#define LANES 16
#define STORE_LANES_PART(d, v, c) \
    _mm512_mask_storeu_epi32((void *)(d), (__mmask16)((1u << (c)) - 1u), (__m512i)(v))
#define STORE_BLOCK(d, v) _mm512_storeu_si512((void *)(d), _mm512_set1_epi32(v))
#define STORE_HALF_BLOCK(d, v) _mm256_storeu_si256((__m256i *)(void *)(d), _mm256_set1_epi32(v))
#include "_kernels.h"
#undef ISA
#undef RUN_BLOCK
#undef LANES
#undef STORE_LANES_PART
#undef STORE_BLOCK
#undef STORE_HALF_BLOCK
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif

/* kernel_lanes_from of _kernels.h: the kept steps of a clipped line */
typedef void (*clipped_fn)(const int64_t *p, const int64_t *q, int dim, int64_t n, int policy,
                           int64_t first, int64_t count, int32_t *out, int64_t stride);

typedef struct {
    const char *name;
    const kernel_fn *kernels;
    clipped_fn clipped;
} isa_t;

static const isa_t ISAS[] = {
    {"baseline", kernels_baseline, kernel_lanes_from_baseline},
#ifdef VOXLINE_X86_DISPATCH
    {"avx2", kernels_avx2, kernel_lanes_from_avx2},
    {"avx512", kernels_avx512, kernel_lanes_from_avx512},
#endif
};
#define NISAS ((int)(sizeof ISAS / sizeof ISAS[0]))

/* Whether this CPU (and its OS) runs variant i. */
static int isa_supported(int i)
{
#ifdef VOXLINE_X86_DISPATCH
    __builtin_cpu_init();
    if (strcmp(ISAS[i].name, "avx2") == 0)
        return __builtin_cpu_supports("avx2");
    if (strcmp(ISAS[i].name, "avx512") == 0)
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("avx512f");
#endif
    return i == 0;
}

/* The variant in use: read and written only with the GIL held (entries copy the
 * pointer before releasing it). */
static int active_isa = 0;
#define KERNELS (ISAS[active_isa].kernels)

/* ------------------------------------------------------ shared checks */

/* n = max |q_k - p_k|, or -1 (with ValueError set if `raise`) outside int32. */
static int64_t chebyshev(const int64_t *p, const int64_t *q, int dim)
{
    int64_t n = 0;
    for (int k = 0; k < dim; k++) {
        if (p[k] < INT32_MIN || p[k] > INT32_MAX || q[k] < INT32_MIN || q[k] > INT32_MAX)
            return -1;
        int64_t d = q[k] >= p[k] ? q[k] - p[k] : p[k] - q[k];
        n = d > n ? d : n;
    }
    return n;
}

/* n = max |q_k - p_k| of a line already checked by chebyshev(). */
static inline int64_t length(const int64_t *p, const int64_t *q, int dim)
{
    int64_t n = 0;
    for (int k = 0; k < dim; k++) {
        int64_t d = q[k] >= p[k] ? q[k] - p[k] : p[k] - q[k];
        n = d > n ? d : n;
    }
    return n;
}

static const char KERNEL_LIST[] = "'kaufman', 'spans', 'spans2', 'floor', 'auto', 'lanes'";
static const char POLICY_LIST[] = "'symmetric', 'start', 'end', 'floor', 'ceil', 'even'";

/* The index of `name` in `names`, or -1 with ValueError naming `what` and `accepted`. */
static int lookup(PyObject *name, const char *const *names, int count, const char *what,
                  const char *accepted)
{
    const char *s = PyUnicode_Check(name) ? PyUnicode_AsUTF8(name) : NULL;
    if (s != NULL)
        for (int i = 0; i < count; i++)
            if (strcmp(s, names[i]) == 0)
                return i;
    if (PyErr_Occurred())
        return -1;
    PyErr_Format(PyExc_ValueError, "%s must be one of %s, got %R", what, accepted, name);
    return -1;
}

/* A C-contiguous buffer of native signed integers of `itemsize` bytes. */
static int get_ints(PyObject *obj, Py_buffer *view, Py_ssize_t itemsize, int writable,
                    const char *name)
{
    int flags = PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj, view, flags) < 0) {
        PyErr_Format(PyExc_ValueError, "%s must be a C-contiguous%s buffer of int%d", name,
                     writable ? " writable" : "", (int)(8 * itemsize));
        return -1;
    }
    const char *f = view->format ? view->format : "B";
    if (*f == '@' || *f == '=' || (PY_LITTLE_ENDIAN && *f == '<'))
        f++;
    if (view->itemsize != itemsize || f[0] == '\0' || f[1] != '\0' || !strchr("bhilq", f[0])) {
        PyErr_Format(PyExc_ValueError, "%s must hold int%d, got format %s", name,
                     (int)(8 * itemsize), view->format ? view->format : "B");
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

/* starts/ends: int64 of shape (m, D), D = 2 or 3, both the same shape. */
static int get_points(PyObject *starts, PyObject *ends, Py_buffer *s, Py_buffer *e)
{
    if (get_ints(starts, s, 8, 0, "starts") < 0)
        return -1;
    if (get_ints(ends, e, 8, 0, "ends") < 0) {
        PyBuffer_Release(s);
        return -1;
    }
    if (s->ndim != 2 || e->ndim != 2 || s->shape[0] != e->shape[0] ||
        s->shape[1] != e->shape[1] || s->shape[1] < 2 || s->shape[1] > 3) {
        PyErr_SetString(PyExc_ValueError,
                        "starts and ends must have the same shape (m, D) with D = 2 or 3");
        PyBuffer_Release(s);
        PyBuffer_Release(e);
        return -1;
    }
    return 0;
}

static int range_error(Py_ssize_t j)
{
    PyErr_Format(PyExc_ValueError,
                 "line %zd: coordinates must lie in int32 [-2**31, 2**31 - 1] for the kernel",
                 j);
    return -1;
}

/* ------------------------------------------------------ Python entries */

static PyObject *py_fill(PyObject *self, PyObject *args)
{
    PyObject *kname, *pobj, *qobj, *tname, *outobj;
    int64_t p[3], q[3];
    (void)self;
    if (!PyArg_ParseTuple(args, "OOOOO:fill", &kname, &pobj, &qobj, &tname, &outobj))
        return NULL;
    int kernel = lookup(kname, KERNEL_NAMES, NKERNELS, "kernel", KERNEL_LIST);
    int policy = kernel < 0 ? -1 : lookup(tname, POLICY_NAMES, NPOLICIES, "ties", POLICY_LIST);
    if (policy < 0)
        return NULL;
    if (!PyTuple_Check(pobj) || !PyTuple_Check(qobj) || PyTuple_GET_SIZE(pobj) < 2 ||
        PyTuple_GET_SIZE(pobj) > 3 || PyTuple_GET_SIZE(qobj) != PyTuple_GET_SIZE(pobj)) {
        PyErr_SetString(PyExc_ValueError, "p and q must be tuples of 2 or 3 integers");
        return NULL;
    }
    int dim = (int)PyTuple_GET_SIZE(pobj);
    for (int k = 0; k < dim; k++) {
        int of1 = 0, of2 = 0;
        p[k] = PyLong_AsLongLongAndOverflow(PyTuple_GET_ITEM(pobj, k), &of1);
        q[k] = PyLong_AsLongLongAndOverflow(PyTuple_GET_ITEM(qobj, k), &of2);
        if (PyErr_Occurred())
            return NULL;
        if (of1 || of2)
            return range_error(0), NULL;
    }
    int64_t n = chebyshev(p, q, dim);
    if (n < 0)
        return range_error(0), NULL;
    Py_buffer out;
    if (get_ints(outobj, &out, 4, 1, "out") < 0)
        return NULL;
    if (out.len != (Py_ssize_t)(4 * dim * (n + 1))) {
        PyErr_Format(PyExc_ValueError, "out must hold D * (n + 1) = %lld int32, got %zd",
                     (long long)(dim * (n + 1)), out.len / 4);
        PyBuffer_Release(&out);
        return NULL;
    }
    kernel_fn fn = KERNELS[kernel]; /* read with the GIL held */
    Py_BEGIN_ALLOW_THREADS
    fn(p, q, dim, n, policy, (int32_t *)out.buf, n + 1);
    Py_END_ALLOW_THREADS
    PyBuffer_Release(&out);
    Py_RETURN_NONE;
}

/*
 * One endpoint for line() given as a buffer (exactly a numpy.ndarray,
 * array.array or memoryview): one dimension of 2 or 3 signed int32 or int64 values in int32.
 * Returns 1 and fills `v`, or 0 (nothing raised) for anything else, booleans,
 * unsigned and float formats included: those take the validated path.
 */
static int buffer_point(PyObject *obj, int64_t *v, Py_ssize_t *dim)
{
    Py_buffer view;
    /* exact types only: a subclass (a masked array) may mean more than its buffer */
    const char *type = Py_TYPE(obj)->tp_name;
    if (!PyMemoryView_Check(obj) && strcmp(type, "numpy.ndarray") != 0 &&
        strcmp(type, "array.array") != 0)
        return 0;
    if (!PyObject_CheckBuffer(obj))
        return 0;
    if (PyObject_GetBuffer(obj, &view, PyBUF_STRIDES | PyBUF_FORMAT) < 0) {
        PyErr_Clear();
        return 0;
    }
    const char *f = view.format ? view.format : "B";
    if (*f == '@' || *f == '=' || (PY_LITTLE_ENDIAN && *f == '<'))
        f++;
    int ok = view.ndim == 1 && view.shape[0] >= 2 && view.shape[0] <= 3 &&
             (*dim < 0 || view.shape[0] == *dim) && f[0] != '\0' && f[1] == '\0' &&
             strchr("ilq", f[0]) != NULL && (view.itemsize == 4 || view.itemsize == 8);
    for (Py_ssize_t k = 0; ok && k < view.shape[0]; k++) {
        const char *item = (const char *)view.buf + k * view.strides[0];
        int64_t c;
        if (view.itemsize == 4) {
            int32_t c32;
            memcpy(&c32, item, 4);
            c = c32;
        } else {
            memcpy(&c, item, 8);
        }
        ok = c >= INT32_MIN && c <= INT32_MAX;
        v[k] = c;
    }
    if (ok)
        *dim = view.shape[0];
    PyBuffer_Release(&view);
    return ok;
}

/*
 * One endpoint for line(): a tuple or list (exact types) of `dim` Python ints
 * (exact int: no bool, no subclass) that fit int32. Returns 1 and fills `v`,
 * 0 when the fast path does not apply (nothing raised), -1 on an error.
 */
static int fast_point(PyObject *obj, int64_t *v, Py_ssize_t *dim)
{
    PyObject **items;
    Py_ssize_t size;
    if (PyTuple_CheckExact(obj)) {
        items = &PyTuple_GET_ITEM(obj, 0);
        size = PyTuple_GET_SIZE(obj);
    } else if (PyList_CheckExact(obj)) {
        items = PySequence_Fast_ITEMS(obj);
        size = PyList_GET_SIZE(obj);
    } else {
        return buffer_point(obj, v, dim);
    }
    if (size < 2 || size > 3 || (*dim >= 0 && size != *dim))
        return 0;
    *dim = size;
    for (Py_ssize_t k = 0; k < size; k++) {
        int overflow = 0;
        if (!PyLong_CheckExact(items[k]))
            return 0;
        long long c = PyLong_AsLongLongAndOverflow(items[k], &overflow);
        if (c == -1 && PyErr_Occurred())
            return -1;
        if (overflow || c < INT32_MIN || c > INT32_MAX)
            return 0;
        v[k] = c;
    }
    return 1;
}

/*
 * A new int32 array holding `dim` rows of `cols` values, row k at k * cols: shape
 * (dim, cols) C-ordered, or with `voxels` the same memory seen as (cols, dim)
 * (Fortran-ordered, strides (4, 4 * cols)), the layout of voxline.line's result.
 */
static PyObject *new_rows(int dim, int64_t cols, int voxels, int type)
{
    npy_intp shape[2] = {dim, (npy_intp)cols};
    if (voxels) {
        shape[0] = (npy_intp)cols;
        shape[1] = dim;
    }
    return PyArray_EMPTY(2, shape, type, voxels);
}

/* The index of `name` among the policies, or -1 (nothing raised) when it is none of them. */
static int policy_of(PyObject *name)
{
    if (!PyUnicode_CheckExact(name))
        return -1;
    for (int i = 0; i < NPOLICIES; i++)
        if (PyUnicode_CompareWithASCIIString(name, POLICY_NAMES[i]) == 0)
            return i;
    return -1;
}

/*
 * line(kernel, p, q, ties, max_values, voxels=False): the fast path of
 * voxline.fast.native.line and .indices. When p and q are tuples or lists of 2
 * or 3 exact ints in int32 (or 1-D integer arrays: buffer_point), ties names a
 * policy and the line has at most max_values coordinates (D * (n + 1)),
 * returns a new int32 array written by the kernel: the (D, n + 1) block, or
 * with `voxels` true the same memory as (n + 1, D) (what voxline.line
 * returns). Returns None otherwise, with nothing raised: the caller then
 * validates the slow way, with the spec's errors. Same voxels as fill().
 */
/*
 * Whether `shape` (an exact tuple of `dim` exact ints) holds both endpoints: then it
 * holds the whole line (each coordinate lies between p_k and q_k), and clipping to
 * it keeps every voxel. Anything else, a malformed shape included, is 0 (nothing
 * raised): the caller then clips the slow way, with the spec's checks and errors.
 */
static int shape_holds(PyObject *shape, const int64_t *p, const int64_t *q, Py_ssize_t dim)
{
    if (!PyTuple_CheckExact(shape) || PyTuple_GET_SIZE(shape) != dim)
        return 0;
    for (Py_ssize_t k = 0; k < dim; k++) {
        PyObject *item = PyTuple_GET_ITEM(shape, k);
        int overflow = 0;
        long long s = PyLong_CheckExact(item) ? PyLong_AsLongLongAndOverflow(item, &overflow)
                                              : -1;
        if (s == -1 && PyErr_Occurred()) {
            PyErr_Clear();
            return 0;
        }
        if (overflow || s <= 0 || p[k] < 0 || q[k] < 0 || p[k] >= s || q[k] >= s)
            return 0;
    }
    return 1;
}

/* `face` (an exact tuple of `dim` exact ints, each >= low and <= INT32_MAX) into v: 1, else 0
 * (nothing raised). */
static int faces_of(PyObject *face, int64_t *v, Py_ssize_t dim, int64_t low)
{
    if (!PyTuple_CheckExact(face) || PyTuple_GET_SIZE(face) != dim)
        return 0;
    for (Py_ssize_t k = 0; k < dim; k++) {
        PyObject *item = PyTuple_GET_ITEM(face, k);
        int overflow = 0;
        long long c = PyLong_CheckExact(item) ? PyLong_AsLongLongAndOverflow(item, &overflow)
                                              : low - 1;
        if (c == -1 && PyErr_Occurred()) {
            PyErr_Clear();
            return 0;
        }
        if (overflow || c < low || c > INT32_MAX)
            return 0;
        v[k] = c;
    }
    return 1;
}

/* The box [lo, hi) of shape= (lo = 0) or box= (an exact tuple (lo, hi), lo <= hi, in int32):
 * 1, else 0 (nothing raised: the caller then takes the validated path and its errors). */
static int region_of(PyObject *shape, PyObject *box, Py_ssize_t dim, int64_t *lo, int64_t *hi)
{
    if (shape != NULL) {
        for (Py_ssize_t k = 0; k < dim; k++)
            lo[k] = 0;
        return faces_of(shape, hi, dim, 0);
    }
    if (!PyTuple_CheckExact(box) || PyTuple_GET_SIZE(box) != 2 ||
        !faces_of(PyTuple_GET_ITEM(box, 0), lo, dim, INT32_MIN) ||
        !faces_of(PyTuple_GET_ITEM(box, 1), hi, dim, INT32_MIN))
        return 0;
    for (Py_ssize_t k = 0; k < dim; k++)
        if (hi[k] < lo[k])
            return 0;
    return 1;
}

/*
 * line_of() with shape= when the shape does not hold both endpoints: the kept steps
 * (clip_range, O(D)) written by the lane kernel from its exact state at the first kept
 * step, so the cost is the kernel's on the kept steps plus O(D). None (nothing raised) when
 * the shape is not `dim` ints in 0..INT32_MAX, the policy is unknown, the line has more than
 * LANES_MAX_STEPS steps or the kept part more than limit values: the caller then clips the
 * slow way (fast/clip.py), with the spec's checks and errors.
 */
static PyObject *clipped_line(const int64_t *p, const int64_t *q, Py_ssize_t dim,
                              PyObject *ties, long long limit, int voxels, PyObject *shape,
                              PyObject *box)
{
    int64_t lo[3], hi[3], first = 0;
    int policy = policy_of(ties);
    int64_t n = chebyshev(p, q, (int)dim);
    if (!region_of(shape, box, dim, lo, hi) || policy < 0 || n < 0 || n > LANES_MAX_STEPS)
        return Py_NewRef(Py_None);
    int64_t count = clip_range(p, q, (int)dim, n, lo, hi, policy, &first);
    if (dim * count > limit)
        return Py_NewRef(Py_None);
    PyObject *out = new_rows((int)dim, count, voxels, NPY_INT32);
    if (out == NULL || count == 0)
        return out;
    int32_t *rows = PyArray_DATA((PyArrayObject *)out);
    clipped_fn fn = ISAS[active_isa].clipped; /* read with the GIL held */
    if (count < 4096) {
        fn(p, q, (int)dim, n, policy, first, count, rows, count);
    } else {
        Py_BEGIN_ALLOW_THREADS
        fn(p, q, (int)dim, n, policy, first, count, rows, count);
        Py_END_ALLOW_THREADS
    }
    return out;
}

static PyObject *line_of(int kernel, PyObject *pobj, PyObject *qobj, PyObject *ties,
                         long long limit, int voxels, PyObject *shape, PyObject *box)
{
    int64_t p[3], q[3];
    Py_ssize_t dim = -1;
    int fp = fast_point(pobj, p, &dim);
    int fq = fp == 1 ? fast_point(qobj, q, &dim) : fp;
    if (fq <= 0)
        return fq < 0 ? NULL : Py_NewRef(Py_None);
    if (box != NULL || (shape != NULL && !shape_holds(shape, p, q, dim)))
        return clipped_line(p, q, dim, ties, limit, voxels, shape, box);
    int policy = policy_of(ties);
    int64_t n = chebyshev(p, q, (int)dim); /* -1 outside int32: cannot happen here */
    if (n < 0 || policy < 0 || dim * (n + 1) > limit)
        return Py_NewRef(Py_None);
    PyObject *out = new_rows((int)dim, n + 1, voxels, NPY_INT32);
    if (out == NULL)
        return NULL;
    int32_t *rows = PyArray_DATA((PyArrayObject *)out);
    kernel_fn fn = KERNELS[kernel]; /* read with the GIL held */
    if (n < 4096) { /* a short line: releasing the GIL would cost more than the kernel */
        fn(p, q, (int)dim, n, policy, rows, n + 1);
    } else {
        Py_BEGIN_ALLOW_THREADS
        fn(p, q, (int)dim, n, policy, rows, n + 1);
        Py_END_ALLOW_THREADS
    }
    return out;
}

static PyObject *py_line(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 5 && nargs != 6) {
        PyErr_SetString(PyExc_TypeError,
                        "line(kernel, p, q, ties, max_values, voxels=False) takes 5 or 6 "
                        "arguments");
        return NULL;
    }
    int kernel = lookup(args[0], KERNEL_NAMES, NKERNELS, "kernel", KERNEL_LIST);
    if (kernel < 0)
        return NULL;
    int voxels = nargs == 6 ? PyObject_IsTrue(args[5]) : 0;
    long long limit = PyLong_AsLongLong(args[4]);
    if (voxels < 0 || (limit == -1 && PyErr_Occurred()))
        return NULL;
    return line_of(kernel, args[1], args[2], args[3], limit, voxels, NULL, NULL);
}

/*
 * entry(function, kernel, max_values): `function` (voxline.fast.native.line) with
 * its common call taken in C. A call f(p, q), with the keywords ties=t and shape=s
 * or box=b, first tries line_of() (the (n + 1, D) array; with shape= holding both
 * endpoints nothing is clipped: one comparison per axis and endpoint, then the
 * unclipped kernel; otherwise clipped_line(): O(D) clip, then the lane kernel on the
 * kept steps only); any other call, or one line_of() declines,
 * goes to `function` with the very same arguments, so results and errors are
 * the function's. The entry
 * carries the function's attributes (__wrapped__, __doc__, __name__, ...: set by
 * functools.update_wrapper through its __dict__), so help() and
 * inspect.signature() show the function; it pickles by name.
 */
typedef struct {
    PyObject_HEAD
    vectorcallfunc vectorcall;
    PyObject *function, *dict;
    int kernel;
    long long limit;
} entry_t;

static PyObject *TIES_NAME, *SYMMETRIC_NAME, *SHAPE_NAME, *BOX_NAME; /* interned names */

static PyObject *entry_call(PyObject *self, PyObject *const *args, size_t nargsf,
                            PyObject *kwnames)
{
    entry_t *e = (entry_t *)self;
    Py_ssize_t nargs = PyVectorcall_NARGS(nargsf);
    Py_ssize_t nkw = kwnames == NULL ? 0 : PyTuple_GET_SIZE(kwnames);
    int plain = nargs == 2 && nkw <= 2;
    PyObject *ties = SYMMETRIC_NAME, *shape = NULL, *box = NULL;
    for (Py_ssize_t k = 0; plain && k < nkw; k++) {
        PyObject *name = PyTuple_GET_ITEM(kwnames, k);
        if ((name == TIES_NAME || PyUnicode_Compare(name, TIES_NAME) == 0))
            ties = args[2 + k];
        else if ((name == SHAPE_NAME || PyUnicode_Compare(name, SHAPE_NAME) == 0))
            shape = args[2 + k];
        else if ((name == BOX_NAME || PyUnicode_Compare(name, BOX_NAME) == 0))
            box = args[2 + k];
        else
            plain = 0;
    }
    plain = plain && !(shape != NULL && box != NULL); /* both: the function's error */
    if (PyErr_Occurred()) /* PyUnicode_Compare cannot fail on str names; be safe */
        return NULL;
    if (plain) {
        PyObject *got = line_of(e->kernel, args[0], args[1], ties, e->limit, 1, shape, box);
        if (got != Py_None)
            return got; /* the line, or NULL on an error (MemoryError) */
        Py_DECREF(got);
    }
    return PyObject_Vectorcall(e->function, args, nargsf, kwnames);
}

static PyObject *entry_reduce(PyObject *self, PyObject *unused)
{
    (void)unused;
    return PyObject_GetAttrString(self, "__qualname__"); /* pickled as a global, by name */
}

static int entry_traverse(PyObject *self, visitproc visit, void *arg)
{
    Py_VISIT(((entry_t *)self)->function);
    Py_VISIT(((entry_t *)self)->dict);
    return 0;
}

static int entry_clear(PyObject *self)
{
    Py_CLEAR(((entry_t *)self)->function);
    Py_CLEAR(((entry_t *)self)->dict);
    return 0;
}

static void entry_dealloc(PyObject *self)
{
    PyObject_GC_UnTrack(self);
    entry_clear(self);
    PyObject_GC_Del(self);
}

static PyMethodDef entry_methods[] = {
    {"__reduce__", entry_reduce, METH_NOARGS, "Pickle by name (a module-level function)."},
    {NULL, NULL, 0, NULL}};

static PyGetSetDef entry_getset[] = {
    {"__dict__", PyObject_GenericGetDict, PyObject_GenericSetDict, NULL, NULL},
    {NULL, NULL, NULL, NULL, NULL}};

static PyTypeObject EntryType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "voxline.fast._native.entry",
    .tp_basicsize = sizeof(entry_t),
    .tp_dealloc = entry_dealloc,
    .tp_vectorcall_offset = offsetof(entry_t, vectorcall),
    .tp_call = PyVectorcall_Call,
    .tp_getattro = PyObject_GenericGetAttr,
    .tp_setattro = PyObject_GenericSetAttr,
    .tp_flags = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_HAVE_GC | Py_TPFLAGS_HAVE_VECTORCALL,
    .tp_doc = "A voxline.fast function with its common call taken in C (_native.entry).",
    .tp_traverse = entry_traverse,
    .tp_clear = entry_clear,
    .tp_methods = entry_methods,
    .tp_getset = entry_getset,
    .tp_dictoffset = offsetof(entry_t, dict),
};

static PyObject *py_entry(PyObject *self, PyObject *args)
{
    PyObject *function, *kname;
    long long limit;
    (void)self;
    if (!PyArg_ParseTuple(args, "OOL:entry", &function, &kname, &limit))
        return NULL;
    int kernel = lookup(kname, KERNEL_NAMES, NKERNELS, "kernel", KERNEL_LIST);
    if (kernel < 0)
        return NULL;
    if (!PyCallable_Check(function))
        return PyErr_Format(PyExc_TypeError, "entry: function must be callable");
    entry_t *e = PyObject_GC_New(entry_t, &EntryType);
    if (e == NULL)
        return NULL;
    e->vectorcall = entry_call;
    e->function = Py_NewRef(function);
    e->dict = NULL;
    e->kernel = kernel;
    e->limit = limit;
    PyObject_GC_Track((PyObject *)e);
    return (PyObject *)e;
}

/*
 * The checksum of one line (the formula is in _native.pyi): per row k a 32-bit
 * wrapping sum of v[i] xor (i * 0x9E3779B1), mixed as sum_k (2k + 1) * S_k
 * modulo 2**64. Changing any one voxel changes its row's sum (xor with a fixed
 * mask is a bijection); the mask makes the sum depend on where each value sits.
 * The row loop is one load, one xor and two adds per voxel, which the compiler
 * vectorizes at baseline SSE2, so the checksum costs little next to the kernels.
 */
#define CHECKSUM_MASK 0x9E3779B1u

static uint32_t row_sum(const int32_t *row, uint32_t len)
{
    uint32_t s = 0, mask = 0; /* mask == i * CHECKSUM_MASK (mod 2**32) */
    /* unrolled (GCC and clang; other compilers ignore it): rows are 10-1000 voxels */
#pragma GCC unroll 4
    for (uint32_t i = 0; i < len; i++, mask += CHECKSUM_MASK)
        s += (uint32_t)row[i] ^ mask;
    return s;
}

static uint64_t checksum(const int32_t *out, int64_t stride, int dim, int64_t len)
{
    uint64_t h = 0;
    for (int k = 0; k < dim; k++)
        h += (uint64_t)(2 * k + 1) * row_sum(out + k * stride, (uint32_t)len);
    return h;
}

/* ------------------------------------------------------------ batches */

/*
 * A batch is copied, under the GIL, into memory that only this call can see
 * before anything is checked; the checks and the kernels (which run with the
 * GIL released, perhaps on several threads) then read the very same values.
 * A caller that changes its arrays meanwhile changes nothing this call
 * reads: the result is the lines of the values as copied and checked, or an
 * error, never a write outside `out`.
 */
typedef struct {
    Py_ssize_t m;
    int dim;
    int64_t *st, *en, *offsets; /* one allocation; offsets (m + 1 entries) may be NULL */
} batch_t;

static void batch_free(batch_t *b)
{
    PyMem_RawFree(b->st);
    b->st = b->en = b->offsets = NULL;
}

/* Copy starts, ends (and offsets when oobj != NULL); check every coordinate is in int32. */
static int batch_copy(batch_t *b, PyObject *sobj, PyObject *eobj, PyObject *oobj)
{
    Py_buffer s, e, o;
    if (get_points(sobj, eobj, &s, &e) < 0)
        return -1;
    b->m = s.shape[0];
    b->dim = (int)s.shape[1];
    b->st = NULL;
    size_t points = (size_t)b->m * (size_t)b->dim, extra = 0;
    int ok = 1;
    if (oobj != NULL) {
        ok = get_ints(oobj, &o, 8, 0, "offsets") == 0;
        if (ok && (o.ndim != 1 || o.shape[0] != b->m + 1)) {
            PyErr_Format(PyExc_ValueError, "offsets must have m + 1 = %zd entries", b->m + 1);
            PyBuffer_Release(&o);
            ok = 0;
        }
        extra = (size_t)b->m + 1;
    }
    if (ok) {
        b->st = PyMem_RawMalloc((2 * points + extra + 1) * sizeof(int64_t));
        if (b->st == NULL) {
            PyErr_NoMemory();
        } else {
            b->en = b->st + points;
            b->offsets = oobj != NULL ? b->en + points : NULL;
            memcpy(b->st, s.buf, points * sizeof(int64_t));
            memcpy(b->en, e.buf, points * sizeof(int64_t));
            if (oobj != NULL)
                memcpy(b->offsets, o.buf, extra * sizeof(int64_t));
        }
        if (oobj != NULL)
            PyBuffer_Release(&o);
    }
    PyBuffer_Release(&s);
    PyBuffer_Release(&e);
    if (b->st == NULL)
        return -1;
    for (Py_ssize_t j = 0; j < b->m; j++)
        if (chebyshev(b->st + j * b->dim, b->en + j * b->dim, b->dim) < 0) {
            batch_free(b);
            return range_error(j);
        }
    return 0;
}

/* The copied offsets against the copied lines' lengths: the total, or -1 with an error. */
static int64_t batch_total(const batch_t *b)
{
    const int64_t *offsets = b->offsets;
    if (offsets[0] != 0) {
        PyErr_SetString(PyExc_ValueError, "offsets[0] must be 0");
        return -1;
    }
    for (Py_ssize_t j = 0; j < b->m; j++) {
        int64_t n = length(b->st + j * b->dim, b->en + j * b->dim, b->dim);
        /* offsets[j] is a sum of j lengths (<= 2**32 each): offsets[j] + n + 1 cannot overflow */
        if (offsets[j + 1] != offsets[j] + n + 1) {
            PyErr_Format(PyExc_ValueError, "offsets[%zd] - offsets[%zd] must be n + 1 = %lld",
                         j + 1, j, (long long)(n + 1));
            return -1;
        }
    }
    return offsets[b->m];
}

/* One thread's share of fill_many: lines lo..hi-1. */
typedef struct {
    const batch_t *b;
    const kernel_fn *kernels;
    int kernel, policy;
    Py_ssize_t lo, hi;
    void *out;          /* int32 or int64 (D, total) */
    int wide;           /* out is int64: each line goes through `scratch`, then widens */
    int32_t *scratch;   /* D * (longest line of the share + 1) int32 when wide */
    int64_t total;
} share_t;

static void *fill_share(void *arg)
{
    const share_t *t = arg;
    const batch_t *b = t->b;
    kernel_fn fn = t->kernels[t->kernel];
    for (Py_ssize_t j = t->lo; j < t->hi; j++) {
        const int64_t *p = b->st + j * b->dim, *q = b->en + j * b->dim;
        int64_t at = b->offsets[j], n = b->offsets[j + 1] - at - 1;
        if (!t->wide) {
            fn(p, q, b->dim, n, t->policy, (int32_t *)t->out + at, t->total);
            continue;
        }
        fn(p, q, b->dim, n, t->policy, t->scratch, n + 1);
        for (int k = 0; k < b->dim; k++) {
            int64_t *row = (int64_t *)t->out + k * t->total + at;
            const int32_t *src = t->scratch + k * (n + 1);
            for (int64_t i = 0; i <= n; i++)
                row[i] = src[i];
        }
    }
    return NULL;
}

/* The first line j with offsets[j] >= target (offsets ascending, offsets[m] = total). */
static Py_ssize_t first_line_at(const int64_t *offsets, Py_ssize_t m, int64_t target)
{
    Py_ssize_t lo = 0, hi = m;
    while (lo < hi) {
        Py_ssize_t mid = lo + (hi - lo) / 2;
        if (offsets[mid] >= target)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

/* Below this many voxels per share another thread costs more than it saves. */
#define MIN_SHARE_VOXELS ((int64_t)1 << 16)
#define MAX_THREADS 256

/*
 * Run the shares of a checked batch: at most `threads` of them (each at least
 * `min_share` voxels, MIN_SHARE_VOXELS by default; split by voxel count, not line count), the first on
 * the calling thread, with the GIL released. Lines never straddle shares and
 * every line is written by one kernel call, so the result does not depend on
 * the number of threads. A thread that cannot be started has its share run
 * on the calling thread. Returns -1 with MemoryError set if a scratch buffer
 * cannot be allocated (nothing written then).
 */
static int run_shares(const batch_t *b, int kernel, int policy, void *out, int wide,
                      int64_t total, int threads, int64_t min_share)
{
    share_t shares[MAX_THREADS];
    int64_t most = total / min_share;
    int count = threads < 1 ? 1 : (threads > MAX_THREADS ? MAX_THREADS : threads);
    if (count > most)
        count = most < 1 ? 1 : (int)most;
    for (int t = 0; t < count; t++) {
        Py_ssize_t lo = first_line_at(b->offsets, b->m, total * t / count);
        shares[t] = (share_t){b, KERNELS, kernel, policy, lo, b->m, out, wide, NULL, total};
        if (t > 0)
            shares[t - 1].hi = lo;
    }
    for (int t = 0; wide && t < count; t++) {
        int64_t longest = 0;
        for (Py_ssize_t j = shares[t].lo; j < shares[t].hi; j++) {
            int64_t len = b->offsets[j + 1] - b->offsets[j];
            longest = len > longest ? len : longest;
        }
        shares[t].scratch = PyMem_RawMalloc((size_t)(b->dim * longest + 1) * sizeof(int32_t));
        if (shares[t].scratch == NULL) {
            for (int u = 0; u < t; u++)
                PyMem_RawFree(shares[u].scratch);
            PyErr_NoMemory();
            return -1;
        }
    }
    Py_BEGIN_ALLOW_THREADS
#ifdef VOXLINE_THREADS
    pthread_t ids[MAX_THREADS];
    int started[MAX_THREADS];
    for (int t = 1; t < count; t++)
        started[t] = pthread_create(&ids[t], NULL, fill_share, &shares[t]) == 0;
    fill_share(&shares[0]);
    for (int t = 1; t < count; t++) {
        if (started[t])
            pthread_join(ids[t], NULL);
        else
            fill_share(&shares[t]);
    }
#else
    for (int t = 0; t < count; t++)
        fill_share(&shares[t]);
#endif
    Py_END_ALLOW_THREADS
    for (int t = 0; t < count; t++)
        PyMem_RawFree(shares[t].scratch);
    return 0;
}

/* `out` of fill_many: a writable C-contiguous buffer of int32 or int64. */
static int get_out(PyObject *obj, Py_buffer *view)
{
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | PyBUF_WRITABLE) < 0) {
        PyErr_SetString(PyExc_ValueError, "out must be a C-contiguous writable buffer of "
                                          "int32 or int64");
        return -1;
    }
    const char *f = view->format ? view->format : "B";
    if (*f == '@' || *f == '=' || (PY_LITTLE_ENDIAN && *f == '<'))
        f++;
    if ((view->itemsize != 4 && view->itemsize != 8) || f[0] == '\0' || f[1] != '\0' ||
        !strchr("ilq", f[0])) {
        PyErr_Format(PyExc_ValueError, "out must hold int32 or int64, got format %s",
                     view->format ? view->format : "B");
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

static PyObject *py_fill_many(PyObject *self, PyObject *args)
{
    PyObject *kname, *sobj, *eobj, *oobj, *tname, *outobj, *result = NULL;
    int threads = 1;
    long long min_share = MIN_SHARE_VOXELS;
    batch_t b;
    Py_buffer out;
    (void)self;
    if (!PyArg_ParseTuple(args, "OOOOOO|iL:fill_many", &kname, &sobj, &eobj, &oobj, &tname,
                          &outobj, &threads, &min_share))
        return NULL;
    int kernel = lookup(kname, KERNEL_NAMES, NKERNELS, "kernel", KERNEL_LIST);
    int policy = kernel < 0 ? -1 : lookup(tname, POLICY_NAMES, NPOLICIES, "ties", POLICY_LIST);
    if (policy < 0)
        return NULL;
    if (threads < 1)
        return PyErr_Format(PyExc_ValueError, "threads must be >= 1, got %d", threads);
    if (min_share < 1)
        return PyErr_Format(PyExc_ValueError, "min_share must be >= 1, got %lld", min_share);
    if (batch_copy(&b, sobj, eobj, oobj) < 0)
        return NULL;
    int64_t total = batch_total(&b);
    if (total >= 0 && get_out(outobj, &out) == 0) {
        /* total is a sum of line lengths the caller's offsets gave: check the product */
        if (total > PY_SSIZE_T_MAX / 8 / b.dim ||
            out.len != (Py_ssize_t)(out.itemsize * b.dim * total))
            PyErr_Format(PyExc_ValueError, "out must hold D * total = %lld values, got %zd",
                         (long long)(b.dim * total), out.len / out.itemsize);
        else if (run_shares(&b, kernel, policy, out.buf, out.itemsize == 8, total, threads,
                            min_share) == 0)
            result = Py_NewRef(Py_None);
        PyBuffer_Release(&out);
    }
    batch_free(&b);
    return result;
}

/*
 * starts/ends on the fast batch path: exactly a numpy.ndarray of shape (m, D),
 * m >= 1, D = 2 or 3, of native signed int32 or int64, any strides.
 */
static int plain_points(PyObject *obj)
{
    if (!PyArray_CheckExact(obj))
        return 0;
    PyArrayObject *a = (PyArrayObject *)obj;
    return PyArray_NDIM(a) == 2 && PyArray_DIM(a, 0) >= 1 &&
           (PyArray_DIM(a, 1) == 2 || PyArray_DIM(a, 1) == 3) && PyArray_ISSIGNED(a) &&
           PyArray_ISNOTSWAPPED(a) && PyArray_ISALIGNED(a) &&
           (PyArray_ITEMSIZE(a) == 4 || PyArray_ITEMSIZE(a) == 8);
}

/* The (m, dim) coordinates of a plain_points() array into `dst`, row after row, as int64. */
static void copy_points(int64_t *dst, PyArrayObject *a, Py_ssize_t m, int dim)
{
    const char *base = PyArray_BYTES(a);
    npy_intp s0 = PyArray_STRIDE(a, 0), s1 = PyArray_STRIDE(a, 1);
    int wide = PyArray_ITEMSIZE(a) == 8;
    for (Py_ssize_t j = 0; j < m; j++)
        for (int k = 0; k < dim; k++) {
            const char *item = base + j * s0 + k * s1;
            if (wide) {
                memcpy(&dst[j * dim + k], item, 8);
            } else {
                int32_t c;
                memcpy(&c, item, 4);
                dst[j * dim + k] = c;
            }
        }
}

/*
 * The out= of the fast batch path: exactly a writable, aligned numpy.ndarray of
 * native int32 or int64, either the (D, total) block (C-contiguous) or the
 * (total, D) voxels of an earlier call (Fortran-contiguous: its transpose is
 * the block). Returns 1 (block), 2 (voxels) or 0 (anything else).
 */
static int plain_out(PyObject *obj, int dim, int64_t total)
{
    if (!PyArray_CheckExact(obj))
        return 0;
    PyArrayObject *a = (PyArrayObject *)obj;
    if (PyArray_NDIM(a) != 2 || !PyArray_ISSIGNED(a) || !PyArray_ISNOTSWAPPED(a) ||
        !PyArray_ISALIGNED(a) || !PyArray_ISWRITEABLE(a) ||
        (PyArray_ITEMSIZE(a) != 4 && PyArray_ITEMSIZE(a) != 8))
        return 0;
    if (PyArray_DIM(a, 0) == total && PyArray_DIM(a, 1) == dim && PyArray_IS_F_CONTIGUOUS(a))
        return 2; /* checked first, as voxline.fast.batch.batch_out does */
    if (PyArray_DIM(a, 0) == dim && PyArray_DIM(a, 1) == total && PyArray_IS_C_CONTIGUOUS(a))
        return 1;
    return 0;
}

/*
 * The lengths of the copied lines of `b` into b->offsets (m + 1 entries, from 0):
 * the total, or -1 when a coordinate is outside int32 or the output would hold
 * more than `limit` coordinates (D * total). Nothing raised.
 */
static int64_t measure(batch_t *b, long long limit)
{
    int64_t total = 0;
    b->offsets[0] = 0;
    for (Py_ssize_t j = 0; j < b->m; j++) {
        int64_t n = chebyshev(b->st + j * b->dim, b->en + j * b->dim, b->dim);
        if (n < 0)
            return -1;
        total += n + 1; /* <= limit / D + 2**32 + 1 here: no overflow */
        if (b->dim * total > limit)
            return -1;
        b->offsets[j + 1] = total;
    }
    return total;
}

/* The voxels lines() returns: the new (total, D) array, or a view of the caller's out=. */
static PyObject *batch_voxels(PyObject *out, int form, int dim, int64_t total)
{
    if (out == Py_None)
        return new_rows(dim, total, 1, NPY_INT32);
    if (form == 1)
        return PyArray_Transpose((PyArrayObject *)out, NULL);
    return PyArray_View((PyArrayObject *)out, NULL, NULL);
}

/*
 * lines(kernel, starts, ends, ties, out, threads, max_values): the fast path of
 * voxline.fast.native.lines. When starts and ends are plain_points() arrays of
 * one shape, ties names a policy, every coordinate lies in int32, the output
 * holds at most max_values coordinates, and out is None or a plain_out() array
 * of the batch's size: returns (voxels, offsets) as voxline.lines does, the
 * voxels written by the kernel (into out when given) on up to `threads`
 * threads. Otherwise returns None with nothing raised (nothing written): the
 * caller then checks the call the slow way, with its errors.
 *
 * Copy, then check: starts and ends are copied under the GIL into memory of
 * this call's own, and every check, the lengths, the offsets (written straight
 * into the new offsets array, which no one else sees yet) and the kernels read
 * that copy only.
 */
static PyObject *py_lines(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 7) {
        PyErr_SetString(PyExc_TypeError, "lines(kernel, starts, ends, ties, out, threads, "
                                         "max_values) takes 7 arguments");
        return NULL;
    }
    int kernel = lookup(args[0], KERNEL_NAMES, NKERNELS, "kernel", KERNEL_LIST);
    if (kernel < 0)
        return NULL;
    long wanted = PyLong_AsLong(args[5]);
    long long limit = PyLong_AsLongLong(args[6]);
    if (PyErr_Occurred())
        return NULL;
    int threads = wanted < 1 ? 1 : (wanted > MAX_THREADS ? MAX_THREADS : (int)wanted);
    PyObject *sobj = args[1], *eobj = args[2], *out = args[4];
    int policy = policy_of(args[3]);
    if (policy < 0 || !plain_points(sobj) || !plain_points(eobj))
        return Py_NewRef(Py_None);
    PyArrayObject *sa = (PyArrayObject *)sobj, *ea = (PyArrayObject *)eobj;
    if (PyArray_DIM(sa, 0) != PyArray_DIM(ea, 0) || PyArray_DIM(sa, 1) != PyArray_DIM(ea, 1))
        return Py_NewRef(Py_None);
    batch_t b = {PyArray_DIM(sa, 0), (int)PyArray_DIM(sa, 1), NULL, NULL, NULL};
    size_t points = (size_t)b.m * (size_t)b.dim;
    npy_intp count = b.m + 1;
    PyObject *offsets = PyArray_SimpleNew(1, &count, NPY_INT64);
    if (offsets == NULL)
        return NULL;
    b.st = PyMem_RawMalloc(2 * points * sizeof(int64_t));
    if (b.st == NULL) {
        Py_DECREF(offsets);
        return PyErr_NoMemory();
    }
    b.en = b.st + points;
    b.offsets = PyArray_DATA((PyArrayObject *)offsets);
    copy_points(b.st, sa, b.m, b.dim);
    copy_points(b.en, ea, b.m, b.dim);
    PyObject *voxels = NULL, *result = NULL;
    int64_t total = measure(&b, limit);
    int form = total < 0 ? -1 : (out == Py_None ? 0 : plain_out(out, b.dim, total));
    if (form < 0 || (out != Py_None && form == 0)) {
        result = Py_NewRef(Py_None);
    } else if ((voxels = batch_voxels(out, form, b.dim, total)) != NULL) {
        PyArrayObject *target = (PyArrayObject *)(out == Py_None ? voxels : out);
        if (run_shares(&b, kernel, policy, PyArray_DATA(target), PyArray_ITEMSIZE(target) == 8,
                       total, threads, MIN_SHARE_VOXELS) == 0)
            result = PyTuple_Pack(2, voxels, offsets);
    }
    b.offsets = NULL; /* owned by the offsets array */
    batch_free(&b);
    Py_XDECREF(voxels);
    Py_DECREF(offsets);
    return result;
}

/* Keeps the stores of a line written into `buf` from being optimised away (no code). */
static inline void clobber(void *buf)
{
#if defined(__GNUC__) || defined(__clang__)
    __asm__ __volatile__("" : : "r"(buf) : "memory");
#else
    static void *volatile sink;
    sink = buf;
#endif
}

/*
 * Every line of a checked batch into one reused buffer. With `sum`, the
 * checksum of all voxels (line j weighted by 2j + 1); without, each line is
 * followed by a compiler barrier only (the stores must happen, nothing reads
 * them) and the result is the number of voxels written: the paper's timing.
 */
static uint64_t workload_run(const batch_t *b, kernel_fn fn, int policy, int32_t *buf, int sum)
{
    uint64_t total = 0;
    for (Py_ssize_t j = 0; j < b->m; j++) {
        const int64_t *p = b->st + j * b->dim, *q = b->en + j * b->dim;
        int64_t n = length(p, q, b->dim); /* in range: checked by batch_copy */
        fn(p, q, b->dim, n, policy, buf, n + 1);
        if (sum) {
            total += (2 * (uint64_t)j + 1) * checksum(buf, n + 1, b->dim, n + 1);
        } else {
            clobber(buf);
            total += (uint64_t)n + 1;
        }
    }
    return total;
}

static PyObject *py_workload(PyObject *self, PyObject *args, PyObject *kwargs)
{
    static char *keywords[] = {"kernel", "starts", "ends", "ties", "checksum", NULL};
    PyObject *kname, *sobj, *eobj, *tname = NULL;
    int sum = 1;
    batch_t b;
    (void)self;
    if (!PyArg_ParseTupleAndKeywords(args, kwargs, "OOO|Op:workload", keywords, &kname, &sobj,
                                     &eobj, &tname, &sum))
        return NULL;
    int kernel = lookup(kname, KERNEL_NAMES, NKERNELS, "kernel", KERNEL_LIST);
    int policy = 0;
    if (kernel >= 0 && tname != NULL)
        policy = lookup(tname, POLICY_NAMES, NPOLICIES, "ties", POLICY_LIST);
    if (kernel < 0 || policy < 0 || batch_copy(&b, sobj, eobj, NULL) < 0)
        return NULL;
    int64_t longest = 0;
    for (Py_ssize_t j = 0; j < b.m; j++) {
        int64_t n = length(b.st + j * b.dim, b.en + j * b.dim, b.dim);
        longest = n > longest ? n : longest;
    }
    if (longest + 1 > MAX_COLUMNS) {
        batch_free(&b);
        return PyErr_Format(PyExc_ValueError,
                            "the longest line has %lld voxels, more than the kernel's "
                            "buffer limit of 2**28", (long long)(longest + 1));
    }
    int32_t *buf = PyMem_RawMalloc((size_t)(b.dim * (longest + 1)) * sizeof(int32_t));
    if (buf == NULL) {
        batch_free(&b);
        return PyErr_NoMemory();
    }
    uint64_t total;
    kernel_fn fn = KERNELS[kernel]; /* read with the GIL held */
    Py_BEGIN_ALLOW_THREADS
    total = workload_run(&b, fn, policy, buf, sum);
    Py_END_ALLOW_THREADS
    PyMem_RawFree(buf);
    batch_free(&b);
    return PyLong_FromUnsignedLongLong(total);
}

static PyObject *py_build_info(PyObject *self, PyObject *unused)
{
    (void)self;
    (void)unused;
#ifdef __VERSION__
    const char *version = __VERSION__;
#else
    const char *version = "unknown version";
#endif
    return Py_BuildValue("{s:s,s:s,s:s,s:s}", "compiler", VOXLINE_CC, "version", version,
                         "cflags", VOXLINE_CFLAGS, "isa", ISAS[active_isa].name);
}

/* The variants compiled in, and those this CPU runs (a tuple of names each). */
static PyObject *isa_names(int only_supported)
{
    PyObject *t = PyList_New(0);
    for (int i = 0; t != NULL && i < NISAS; i++) {
        if (only_supported && !isa_supported(i))
            continue;
        PyObject *s = PyUnicode_FromString(ISAS[i].name);
        if (s == NULL || PyList_Append(t, s) < 0) {
            Py_XDECREF(s);
            Py_DECREF(t);
            return NULL;
        }
        Py_DECREF(s);
    }
    PyObject *tuple = t == NULL ? NULL : PyList_AsTuple(t);
    Py_XDECREF(t);
    return tuple;
}

static PyObject *py_supported_isas(PyObject *self, PyObject *unused)
{
    (void)self;
    (void)unused;
    return isa_names(1);
}

static PyObject *py_isa(PyObject *self, PyObject *unused)
{
    (void)self;
    (void)unused;
    return PyUnicode_FromString(ISAS[active_isa].name);
}

static PyObject *py_set_isa(PyObject *self, PyObject *name)
{
    (void)self;
    const char *s = PyUnicode_Check(name) ? PyUnicode_AsUTF8(name) : NULL;
    for (int i = 0; s != NULL && i < NISAS; i++)
        if (strcmp(s, ISAS[i].name) == 0) {
            if (!isa_supported(i))
                return PyErr_Format(PyExc_ValueError,
                                    "instruction set %R is compiled in but this CPU lacks it",
                                    name);
            active_isa = i;
            Py_RETURN_NONE;
        }
    if (PyErr_Occurred())
        return NULL;
    PyObject *names = isa_names(0);
    if (names != NULL) {
        PyErr_Format(PyExc_ValueError, "instruction set must be one of %R, got %R", names, name);
        Py_DECREF(names);
    }
    return NULL;
}

static PyMethodDef methods[] = {
    {"fill", py_fill, METH_VARARGS,
     "fill(kernel, p, q, ties, out): one line into out, a (D, n + 1) int32 buffer."},
    {"line", (PyCFunction)(void (*)(void))py_line, METH_FASTCALL,
     "line(kernel, p, q, ties, max_values, voxels=False) -> array or None: one line in a new "
     "int32 (D, n + 1) block (or its (n + 1, D) view, `voxels`) when p, q are tuples or lists "
     "of 2 or 3 ints in int32 (else None)."},
    {"fill_many", py_fill_many, METH_VARARGS,
     "fill_many(kernel, starts, ends, offsets, ties, out, threads=1, min_share=65536): many "
     "lines into a "
     "(D, total) int32 or int64 buffer, line j in columns offsets[j]..offsets[j+1]; the "
     "inputs copied first; GIL released, work split by voxels over up to `threads` threads "
     "of at least min_share voxels each."},
    {"entry", py_entry, METH_VARARGS,
     "entry(function, kernel, max_values) -> callable: `function` with its common call "
     "f(p, q[, ties=]) taken by line(kernel, p, q, ties, max_values, True) first."},
    {"lines", (PyCFunction)(void (*)(void))py_lines, METH_FASTCALL,
     "lines(kernel, starts, ends, ties, out, threads, max_values) -> (voxels, offsets) or None: "
     "the common call of voxline.lines (int32/int64 arrays of shape (m, 2 or 3) in int32, out "
     "None or its (D, total) block or (total, D) voxels); inputs copied, then checked; None "
     "for anything else."},
    {"workload", (PyCFunction)(void (*)(void))py_workload, METH_VARARGS | METH_KEYWORDS,
     "workload(kernel, starts, ends, ties='symmetric', checksum=True) -> int: every line "
     "into one reused buffer; the checksum of all voxels written, or (checksum=False) a "
     "compiler barrier per line and the number of voxels; GIL released."},
    {"supported_isas", py_supported_isas, METH_NOARGS,
     "supported_isas() -> tuple: the compiled variants this CPU runs, best last."},
    {"isa", py_isa, METH_NOARGS, "isa() -> str: the variant in use."},
    {"set_isa", py_set_isa, METH_O,
     "set_isa(name): use variant `name` (one of ISAS, supported by this CPU) from now on."},
    {"build_info", py_build_info, METH_NOARGS,
     "build_info() -> dict: the compiler and the exact flags this module was built with, "
     "and the instruction set in use."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "voxline.fast._native",
                                    "The line kernels of voxline.fast, in C99.", -1,
                                    methods, NULL, NULL, NULL, NULL};

static PyObject *names_tuple(const char *const *names, int count)
{
    PyObject *t = PyTuple_New(count);
    for (int i = 0; t != NULL && i < count; i++) {
        PyObject *s = PyUnicode_FromString(names[i]);
        if (s == NULL) {
            Py_DECREF(t);
            return NULL;
        }
        PyTuple_SET_ITEM(t, i, s);
    }
    return t;
}

PyMODINIT_FUNC PyInit__native(void)
{
    if (_import_array() < 0 || PyType_Ready(&EntryType) < 0)
        return NULL;
    TIES_NAME = PyUnicode_InternFromString("ties");
    SYMMETRIC_NAME = PyUnicode_InternFromString("symmetric");
    SHAPE_NAME = PyUnicode_InternFromString("shape");
    BOX_NAME = PyUnicode_InternFromString("box");
    if (TIES_NAME == NULL || SYMMETRIC_NAME == NULL || SHAPE_NAME == NULL || BOX_NAME == NULL)
        return NULL;
    PyObject *mod = PyModule_Create(&module);
    if (mod == NULL)
        return NULL;
    PyObject *kernels = names_tuple(KERNEL_NAMES, NKERNELS);
    PyObject *ties = names_tuple(POLICY_NAMES, NPOLICIES);
    if (kernels == NULL || ties == NULL || PyModule_AddObject(mod, "KERNELS", kernels) < 0) {
        Py_XDECREF(kernels);
        Py_XDECREF(ties);
        Py_DECREF(mod);
        return NULL;
    }
    if (PyModule_AddObject(mod, "TIES", ties) < 0) {
        Py_DECREF(ties);
        Py_DECREF(mod);
        return NULL;
    }
    PyObject *isas = isa_names(0);
    if (isas == NULL || PyModule_AddObject(mod, "ISAS", isas) < 0) {
        Py_XDECREF(isas);
        Py_DECREF(mod);
        return NULL;
    }
    for (int i = 0; i < NISAS; i++) /* the best the CPU runs; set_isa() may change it */
        if (isa_supported(i))
            active_isa = i;
    return mod;
}
