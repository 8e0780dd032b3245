/*
 * bresenham3d: a classic integer Bresenham line in 1 to 8 dimensions, speaking
 * voxline's line protocol, written the way third-party line code usually is.
 *
 *   request (stdin):  x0 y0 z0 x1 y1 z1          (2D integers: p then q)
 *   answer  (stdout): the D*(n+1) integers of the voxels, on one line, flushed
 *
 * Every axis keeps the decision variable err = 2*j*e - (2*y + 1)*n of
 * Kaufman's DDA (voxline.reference.kaufman) and steps when err > 0. At a tie
 * (err == 0) it does not step: the voxel stays on the side of p, which is the
 * spec's 'start' policy, not the default 'symmetric' one.
 *
 * With --sorted it first swaps p and q when the driving coordinate decreases,
 * as textbook code does to draw left to right, and prints the voxels back in
 * request order: ties then go toward the endpoint with the smaller driving
 * coordinate, which is none of the spec's policies.
 *
 * Requests whose numbers do not fit in int64 get the answer "overflow".
 * Error terms are 128-bit (__int128, GCC and Clang), so no int64 request
 * overflows.
 */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_DIM 8
#define MAX_LINE 4096

__extension__ typedef __int128 wide;

static int sorted = 0;

/* Parse up to 2*MAX_DIM integers; return their count, or -1 if one is out of range. */
static int parse(char *text, int64_t *values)
{
    int count = 0;
    char *end;
    for (;;) {
        while (*text == ' ' || *text == '\t') text++;
        if (*text == '\n' || *text == '\0') return count;
        if (count == 2 * MAX_DIM) return -2;
        errno = 0;
        long long v = strtoll(text, &end, 10);
        if (end == text) return -2;
        if (errno == ERANGE) return -1;
        values[count++] = (int64_t)v;
        text = end;
    }
}

/* The voxels from p to q into out (n+1 rows of dim values), the classic way. */
static void draw(int dim, const int64_t *p, const int64_t *q, wide n, int64_t *out)
{
    wide err[MAX_DIM], two_e[MAX_DIM];
    int64_t v[MAX_DIM], step[MAX_DIM];
    for (int k = 0; k < dim; k++) {
        wide d = (wide)q[k] - p[k];
        step[k] = d < 0 ? -1 : 1;
        two_e[k] = 2 * (d < 0 ? -d : d);
        err[k] = two_e[k] - n;      /* err at j = 1, y = 0 */
        v[k] = p[k];
    }
    memcpy(out, v, sizeof(int64_t) * dim);
    for (wide j = 1; j <= n; j++) {
        for (int k = 0; k < dim; k++) {
            if (err[k] > 0) {       /* classic: step only past the half-way mark */
                v[k] += step[k];
                err[k] -= 2 * n;
            }
            err[k] += two_e[k];
        }
        memcpy(out + j * dim, v, sizeof(int64_t) * dim);
    }
}

static void answer(int dim, const int64_t *p, const int64_t *q)
{
    wide n = 0;
    int driving = 0;
    for (int k = 0; k < dim; k++) {
        wide d = (wide)q[k] - p[k];
        if (d < 0) d = -d;
        if (d > n) { n = d; driving = k; }
    }
    if (n > 100000000) { puts("overflow"); return; }
    int64_t *out = malloc(sizeof(int64_t) * dim * (size_t)(n + 1));
    if (out == NULL) { puts("error out of memory"); return; }
    int swap = sorted && q[driving] < p[driving];
    draw(dim, swap ? q : p, swap ? p : q, n, out);
    for (wide i = 0; i <= n; i++) {
        wide row = swap ? n - i : i;
        for (int k = 0; k < dim; k++)
            printf(i == 0 && k == 0 ? "%lld" : " %lld", (long long)out[row * dim + k]);
    }
    putchar('\n');
    free(out);
}

int main(int argc, char **argv)
{
    char text[MAX_LINE];
    int64_t values[2 * MAX_DIM];
    sorted = argc > 1 && strcmp(argv[1], "--sorted") == 0;
    while (fgets(text, sizeof text, stdin) != NULL) {
        int count = parse(text, values);
        if (count == -1) puts("overflow");
        else if (count <= 0 || count % 2) puts("error expected 2D integers");
        else answer(count / 2, values, values + count / 2);
        fflush(stdout);
    }
    return 0;
}
