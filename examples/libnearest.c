/*
 * libnearest: the nearest-voxel line with the spec's 'symmetric' ties, in C,
 * behind voxline's shared-library ABI:
 *
 *   int64_t voxline_line(const int64_t p[3], const int64_t q[3],
 *                        int64_t *out, int64_t capacity);
 *
 * writes the first min(n + 1, capacity) voxels as x y z triples into out and
 * returns n + 1, the number of voxels of the whole line (n = max |q_k - p_k|),
 * or -1 if n + 1 does not fit in int64.
 *
 * Voxel i rounds p_k + i * d_k / n per coordinate; in the frame where the
 * coordinate runs from 0 up to e = |d_k| that is y = (2*i*e + n) div (2*n),
 * except at a tie ((2*i*e) mod (2*n) == n), where 'symmetric' goes toward p
 * (down) if 2i < n, toward q (up) if 2i > n, and to the lower world integer at
 * 2i == n. i*e < 2**127, so 128-bit arithmetic is exact for every int64 input.
 */
#include <stdint.h>

__extension__ typedef __int128 wide;

static int64_t coordinate(int64_t a, int64_t b, wide i, wide n)
{
    wide d = (wide)b - a;
    int sign = d < 0 ? -1 : 1;
    wide e = d < 0 ? -d : d;
    wide twice = 2 * i * e;
    wide y = (twice + n) / (2 * n);           /* ties rounded up (toward q) */
    if (twice % (2 * n) == n) {               /* a tie: the policy decides */
        int down = 2 * i < n || (2 * i == n && sign > 0);
        if (down) y -= 1;
    }
    return (int64_t)(a + sign * y);
}

int64_t voxline_line(const int64_t p[3], const int64_t q[3], int64_t *out, int64_t capacity)
{
    wide n = 0;
    for (int k = 0; k < 3; k++) {
        wide d = (wide)q[k] - p[k];
        if (d < 0) d = -d;
        if (d > n) n = d;
    }
    if (n >= INT64_MAX) return -1;
    for (wide i = 0; i <= n && i < capacity; i++)
        for (int k = 0; k < 3; k++)
            out[3 * i + k] = n == 0 ? p[k] : coordinate(p[k], q[k], i, n);
    return (int64_t)(n + 1);
}
