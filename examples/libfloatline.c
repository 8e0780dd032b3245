/* A nearest-voxel line on float64 endpoints, in doubles, as it is usually written,
 * behind the double ABI of `voxline check --endpoints float64` (docs/conformance.md):
 *
 *   int64_t SYMBOL(const double p[D], const double q[D], int64_t *out, int64_t capacity);
 *
 * `float_line_2d` (D = 2) and `float_line_3d` (D = 3). The end voxels are
 * floor(x + 0.5); on every integer plane m of the driving axis strictly between the
 * ends, the other coordinates are floor(p_k + (m - p_a) * (d_k / d_a) + 0.5), in
 * doubles. It writes at most `capacity` voxels and returns how many the line has.
 * It is wrong where the spec's end-voxel rule differs from floor(x + 0.5) (an
 * endpoint on a face) and where the double rounds a crossing near a tie to the
 * other side: `voxline check lib:examples/build/libfloatline.so:float_line_3d
 * --endpoints float64` shows the smallest such segment.
 */
#include <math.h>
#include <stdint.h>

static int64_t push(int64_t *out, int64_t count, int64_t capacity, const int64_t *v, int dim) {
    if (count > 0 && count <= capacity) {
        const int64_t *last = out + (count - 1) * dim;
        int same = 1;
        for (int k = 0; k < dim; k++) same &= last[k] == v[k];
        if (same) return count;
    }
    if (count < capacity)
        for (int k = 0; k < dim; k++) out[count * dim + k] = v[k];
    return count + 1;
}

static int64_t float_line(const double *p, const double *q, int64_t *out, int64_t capacity,
                          int dim) {
    double d[3];
    int64_t v[3];
    int a = 0;
    for (int k = 0; k < dim; k++) {
        d[k] = q[k] - p[k];
        if (fabs(d[k]) > fabs(d[a])) a = k;
        v[k] = (int64_t)floor(p[k] + 0.5);
    }
    int64_t count = push(out, 0, capacity, v, dim);
    if (d[a] != 0) {
        double lo = fmin(p[a], q[a]), hi = fmax(p[a], q[a]);
        int64_t first = (int64_t)floor(lo) + 1, last = (int64_t)ceil(hi) - 1;
        int64_t n = last - first + 1;
        for (int64_t i = 0; i < n; i++) {
            int64_t m = d[a] > 0 ? first + i : last - i;
            for (int k = 0; k < dim; k++)
                v[k] = k == a ? m : (int64_t)floor(p[k] + ((double)m - p[a]) * (d[k] / d[a]) + 0.5);
            count = push(out, count, capacity, v, dim);
        }
    }
    for (int k = 0; k < dim; k++) v[k] = (int64_t)floor(q[k] + 0.5);
    return push(out, count, capacity, v, dim);
}

int64_t float_line_2d(const double p[2], const double q[2], int64_t *out, int64_t capacity) {
    return float_line(p, q, out, capacity, 2);
}

int64_t float_line_3d(const double p[3], const double q[3], int64_t *out, int64_t capacity) {
    return float_line(p, q, out, capacity, 3);
}
