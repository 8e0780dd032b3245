/*
 * The Frama-C/WP entry for the line kernels (make prove-c): the baseline variant of
 * fast/_kernels.h, exactly as fast/_native.c compiles it (same definitions, from
 * fast/_kernel_defs.h), and fast/_clip.h, with their ACSL contracts. Nothing is
 * restated here.
 *
 * Preprocessed without __GNUC__ (proofs/c/prove.py), so the lanes kernel takes its
 * one-lane form: the same recurrence on scalars (the vector form is tested equal to it).
 */
#include "_kernel_defs.h"

#define ISA(name) name##_baseline
#define RUN_BLOCK BASELINE_RUN_BLOCK
#define LANES BASELINE_LANES
#define STORE_BLOCK(d, v) BASELINE_STORE_BLOCK(d, v)
#define STORE_HALF_BLOCK(d, v) BASELINE_STORE_HALF_BLOCK(d, v)
#include "_kernels.h"

/* Clipping's first kept step (one copy, shared by _native.c and _raster.c). */
#include "_clip.h"
