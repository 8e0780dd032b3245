/*
 * voxline.fast._real: the nearest-voxel line and the 6-connected walk of a segment with
 * real (dyadic) endpoints, exact, in plain C99 plus the compiler's 128-bit integers.
 *
 * One idea: a float64 is an integer times a power of two, so a segment whose 2D
 * coordinates are multiples of 2**-F is the integer segment P -> Q in units of
 * S = 2**F (fast/real_fixed.py, the pure-Python twin of this file, says the
 * definitions; fast/real.py makes P, Q, F from the arrays). The voxel of a point is
 * (X + S/2) >> F: a point on a face belongs to the upper voxel.
 *
 * Line. The driving axis a has the largest |D_k| = |Q_k - P_k| (lowest index on ties),
 * A = |D_a|. On the plane x_a = m (m strictly between the end voxels) axis k is at
 * (P_k*A + u*D_k) / (S*A), u = |m*S - P_a|: a step to the next plane adds S to u and
 * S*D_k to the numerator, so (lower, rem) of the division advance by one addition and
 * one carry (a tie is 2*rem == S*A, decided by the policy as real_fixed.tie_goes_down).
 *
 * Walk. Axis k makes |VN_k - V0_k| moves; its next crossing is at num_k / A_k with
 * num_k = B_k + c_k*S (B_k: from P_k to the first plane in the direction of motion).
 * E(k, l) = num_k*A_l - num_l*A_k orders two axes (t_k < t_l <=> E < 0); a move on k
 * adds S*A_l. Axes that made their moves are out of the comparison (counted, since
 * the plane past voxel(q) can be crossed at t = 1 exactly when q lies on its face).
 *
 * Range (the domain, checked here and in fast/real.py, which sends every other
 * segment to the twin): D = 2 or 3, 1 <= F <= 61, every |P_k|, |Q_k| < 2**62. Then
 * |D_k| < 2**63, u < A, |P_k*A + u*D_k| < 2**126, S*A < 2**124, |E| < 2**127.
 * Output: int64 rows (voxel coordinates are within one of p/S, q/S).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <stdint.h>
#include <string.h>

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
enum { LINE, WALK };
enum { SYMMETRIC, START, END, FLOOR, CEIL, EVEN, NTIES };
#define NCORNERS 7 /* symmetric, then the axis orders of spec/corners.py */
static const int RANKS[NCORNERS][3] = { /* the rank of axis k in each order */
    {0, 1, 2}, {0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {2, 0, 1}, {1, 2, 0}, {2, 1, 0}};

typedef struct {
    int dim, F;
    int64_t P[3], Q[3], v0[3], vn[3];
} RSeg;

static int64_t voxel1(int64_t X, int F)
{
    /* floor((X + S/2) / S); gcc and clang shift negative numbers arithmetically */
    return (X + ((int64_t)1 << (F - 1))) >> F;
}

/* Fill g from row j; 0 when the row is outside the domain. */
static int rseg_init(RSeg *g, int dim, const int64_t *P, const int64_t *Q, int64_t F)
{
    if (F < 1 || F > MAX_SHIFT)
        return 0;
    g->dim = dim;
    g->F = (int)F;
    for (int k = 0; k < 3; k++) {
        g->P[k] = k < dim ? P[k] : 0;
        g->Q[k] = k < dim ? Q[k] : 0;
        if (g->P[k] <= -COORD_LIMIT || g->P[k] >= COORD_LIMIT || g->Q[k] <= -COORD_LIMIT ||
            g->Q[k] >= COORD_LIMIT)
            return 0;
        g->v0[k] = voxel1(g->P[k], g->F);
        g->vn[k] = voxel1(g->Q[k], g->F);
    }
    return 1;
}

static int64_t abs64(int64_t x) { return x < 0 ? -x : x; }

static int driving_axis(const RSeg *g)
{
    int a = 0;
    for (int k = 1; k < g->dim; k++)
        if (abs64(g->Q[k] - g->P[k]) > abs64(g->Q[a] - g->P[a]))
            a = k;
    return a;
}

static int same_voxel(const RSeg *g)
{
    return g->v0[0] == g->vn[0] && g->v0[1] == g->vn[1] && g->v0[2] == g->vn[2];
}

/* The voxels of the line: V0, one per plane strictly between, VN when it differs. */
static int64_t line_length(const RSeg *g)
{
    int a = driving_axis(g);
    int64_t between = abs64(g->vn[a] - g->v0[a]) - 1;
    return 1 + (between > 0 ? between : 0) + !same_voxel(g);
}

static int64_t walk_length(const RSeg *g)
{
    int64_t n = 1;
    for (int k = 0; k < g->dim; k++)
        n += abs64(g->vn[k] - g->v0[k]);
    return n;
}

static void put(int64_t *const *rows, int dim, const int64_t *v, int64_t at)
{
    for (int k = 0; k < dim; k++)
        rows[k][at] = v[k];
}

static i128 floor_div(i128 n, i128 d, i128 *rem) /* d > 0 */
{
    i128 q = n / d, r = n % d;
    if (r < 0)
        r += d, q -= 1;
    *rem = r;
    return q;
}

/* Whether a tie between lower and lower + 1 at t = u/A goes to lower (real_fixed.py). */
static int tie_down(int ties, i128 twice_u, i128 A, i128 lower, const RSeg *g, int k)
{
    i128 point = lower * ((i128)1 << g->F) + ((i128)1 << (g->F - 1));
    switch (ties) {
    case SYMMETRIC:
        if (twice_u == A)
            return 1;
        return (twice_u < A ? g->P[k] : g->Q[k]) < point;
    case START: return g->P[k] < point;
    case END: return g->Q[k] < point;
    case FLOOR: return 1;
    case CEIL: return 0;
    default: return lower % 2 == 0; /* EVEN */
    }
}

typedef struct {
    i128 lower, rem, step_q, step_r;
} Minor;

static void line_fill(const RSeg *g, int ties, int64_t *const *rows, int64_t at)
{
    int a = driving_axis(g);
    int64_t v[3];
    put(rows, g->dim, g->v0, at++);
    if (line_length(g) == 1)
        return;
    int64_t s = g->vn[a] > g->v0[a] ? 1 : -1;
    i128 S = (i128)1 << g->F, A = abs64(g->Q[a] - g->P[a]), den = S * A;
    int64_t m = g->v0[a] + s;
    i128 u = s * ((i128)m * S - g->P[a]);
    Minor axis[3];
    for (int k = 0; k < g->dim; k++) {
        if (k == a)
            continue;
        i128 d = (i128)g->Q[k] - g->P[k];
        axis[k].lower = floor_div((i128)g->P[k] * A + u * d, den, &axis[k].rem);
        axis[k].step_q = floor_div(S * d, den, &axis[k].step_r);
    }
    for (int64_t left = abs64(g->vn[a] - g->v0[a]) - 1; left > 0; left--, m += s, u += S) {
        for (int k = 0; k < g->dim; k++) {
            if (k == a) {
                v[k] = m;
                continue;
            }
            Minor *x = &axis[k];
            i128 twice = 2 * x->rem;
            int up = twice > den || (twice == den && !tie_down(ties, 2 * u, A, x->lower, g, k));
            v[k] = (int64_t)(x->lower + up);
            x->lower += x->step_q;
            x->rem += x->step_r;
            if (x->rem >= den)
                x->rem -= den, x->lower += 1;
        }
        put(rows, g->dim, v, at++);
    }
    if (!same_voxel(g))
        put(rows, g->dim, g->vn, at);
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

static void walk_fill(const RSeg *g, int corners, int64_t *const *rows, int64_t at)
{
    i128 S = (i128)1 << g->F, H = S / 2, num[3], A[3], E[3][3];
    int64_t left[3], s[3], v[3];
    int forward = lex_forward(g), dim = g->dim;
    int64_t total = 0;
    for (int k = 0; k < 3; k++) {
        v[k] = g->v0[k];
        s[k] = g->Q[k] >= g->P[k] ? 1 : -1;
        left[k] = k < dim ? abs64(g->vn[k] - g->v0[k]) : 0;
        A[k] = k < dim ? abs64(g->Q[k] - g->P[k]) : 0;
        num[k] = s[k] * ((i128)g->v0[k] * S + s[k] * H - g->P[k]);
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
}

/* ---- the Python entry points ---- */

typedef struct {
    Py_buffer view;
    int held;
} Buf;

static int get_buffer(PyObject *obj, Buf *b, int writable, Py_ssize_t items, const char *name)
{
    int flags = PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj, &b->view, flags) < 0)
        return -1;
    b->held = 1;
    if (b->view.itemsize != 8 || b->view.len != items * 8) {
        PyErr_Format(PyExc_ValueError, "%s: expected %zd items of 8 bytes", name, items);
        return -1;
    }
    return 0;
}

static void release(Buf *b)
{
    if (b->held)
        PyBuffer_Release(&b->view);
    b->held = 0;
}

typedef struct {
    int family, policy, dim;
    Py_ssize_t m;
    Buf P, Q, F;
} Batch;

/* (family, P, Q, F, m, dim, policy, ...): P, Q int64 (m, dim), F int64 (m,). */
static int read_batch(PyObject *args, Batch *b, PyObject **rest)
{
    PyObject *po, *qo, *fo;
    if (!PyArg_ParseTuple(args, "iOOOniiOO", &b->family, &po, &qo, &fo, &b->m, &b->dim,
                          &b->policy, &rest[0], &rest[1]))
        return -1;
    int policies = b->family == LINE ? NTIES : NCORNERS;
    if ((b->dim != 2 && b->dim != 3) || b->m < 0 || (b->family != LINE && b->family != WALK) ||
        b->policy < 0 || b->policy >= policies) {
        PyErr_SetString(PyExc_ValueError, "family, dim (2, 3) or policy out of range");
        return -1;
    }
    if (get_buffer(po, &b->P, 0, b->m * b->dim, "P") < 0 ||
        get_buffer(qo, &b->Q, 0, b->m * b->dim, "Q") < 0 ||
        get_buffer(fo, &b->F, 0, b->m, "F") < 0)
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
    return rseg_init(g, b->dim, P + j * b->dim, Q + j * b->dim, F[j]);
}

/* lengths(family, P, Q, F, m, dim, policy, lengths, _): voxels per row; -1 for a row
 * outside the domain (the caller computes it another way). */
static PyObject *py_lengths(PyObject *self, PyObject *args)
{
    (void)self;
    Batch b = {.P.held = 0, .Q.held = 0, .F.held = 0};
    Buf out = {.held = 0};
    PyObject *rest[2], *result = NULL;
    if (read_batch(args, &b, rest) < 0 || get_buffer(rest[0], &out, 1, b.m, "lengths") < 0)
        goto done;
    int64_t *lengths = out.view.buf;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t j = 0; j < b.m; j++) {
        RSeg g;
        lengths[j] = !row(&b, j, &g) ? -1 : b.family == LINE ? line_length(&g) : walk_length(&g);
    }
    Py_END_ALLOW_THREADS
    result = Py_NewRef(Py_None);
done:
    release_batch(&b);
    release(&out);
    return result;
}

/* fill(family, P, Q, F, m, dim, policy, offsets, rows): row j's voxels into columns
 * offsets[j].. of the int64 (dim, total) array rows; rows outside the domain are skipped. */
static PyObject *py_fill(PyObject *self, PyObject *args)
{
    (void)self;
    Batch b = {.P.held = 0, .Q.held = 0, .F.held = 0};
    Buf offsets = {.held = 0}, out = {.held = 0};
    PyObject *rest[2], *result = NULL;
    if (read_batch(args, &b, rest) < 0 ||
        get_buffer(rest[0], &offsets, 0, b.m + 1, "offsets") < 0)
        goto done;
    const int64_t *offs = offsets.view.buf;
    int64_t total = offs[b.m];
    if (get_buffer(rest[1], &out, 1, b.dim * total, "rows") < 0)
        goto done;
    int64_t *base = out.view.buf;
    int64_t *rows[3] = {base, base + total, base + 2 * total};
    int bad = 0;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t j = 0; j < b.m && !bad; j++) {
        RSeg g;
        if (!row(&b, j, &g))
            continue;
        int64_t count = b.family == LINE ? line_length(&g) : walk_length(&g);
        if (offs[j] < 0 || offs[j + 1] - offs[j] != count || offs[j + 1] > total) {
            bad = 1;
            break;
        }
        if (b.family == LINE)
            line_fill(&g, b.policy, rows, offs[j]);
        else
            walk_fill(&g, b.policy, rows, offs[j]);
    }
    Py_END_ALLOW_THREADS
    if (bad)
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
    {"lengths", py_lengths, METH_VARARGS, "Voxels per row of a real batch (-1: outside)."},
    {"fill", py_fill, METH_VARARGS, "Write a real batch's voxels into int64 rows."},
    {"build_info", py_build_info, METH_NOARGS, "How this module was built, and its domain."},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "voxline.fast._real",
                                    "Lines and walks with real (dyadic) endpoints, exact.", -1,
                                    methods, NULL, NULL, NULL, NULL};

PyMODINIT_FUNC PyInit__real(void) { return PyModule_Create(&module); }
