/* tgrt_util.c: what the runtime's solvers share -- kernel calls, checks, restart seeds, a small
 * Cholesky solve. */
#include <math.h>

#include "tgrt.h"

void tgrt_call(const tgrt_eval_t kernel, const tgrt_real_t **arg, tgrt_real_t **res)
{
    int iw[TGRT_MAX_IW > 0 ? TGRT_MAX_IW : 1];
    tgrt_real_t w[TGRT_MAX_W > 0 ? TGRT_MAX_W : 1];
    (void)kernel(arg, res, iw, w, 0);
}

bool tgrt_is_rigid(const tgrt_real_t t[16])
{
    int i, j, k;
    tgrt_real_t dot, det;
    for (i = 0; i < 3; ++i) {
        if (tgrt_abs(t[4 * i + 3]) > TGRT_RIGID_TOLERANCE) {
            return false;
        }
    }
    if (tgrt_abs(t[15] - TGRT_R(1.0)) > TGRT_RIGID_TOLERANCE) {
        return false;
    }
    for (i = 0; i < 3; ++i) {
        for (j = i; j < 3; ++j) {
            dot = (i == j) ? TGRT_R(-1.0) : TGRT_R(0.0);
            for (k = 0; k < 3; ++k) {
                dot += t[4 * i + k] * t[4 * j + k];
            }
            if (!(tgrt_abs(dot) <= TGRT_RIGID_TOLERANCE)) {
                return false;
            }
        }
    }
    det = t[0] * (t[5] * t[10] - t[9] * t[6]) - t[4] * (t[1] * t[10] - t[9] * t[2])
        + t[8] * (t[1] * t[6] - t[5] * t[2]);
    return tgrt_abs(det - TGRT_R(1.0)) <= TGRT_RIGID_TOLERANCE;
}

int tgrt_ik_check(tgrt_ik_settings_t *o)
{
    int i;
    bool any = false;
    if (!isfinite(o->tolerance_position) || !isfinite(o->tolerance_orientation) ||
        !isfinite(o->damping) || !isfinite(o->stall_ratio) || !tgrt_all_finite(o->weights, 6)) {
        return TGRT_ERR_NONFINITE;
    }
    if (o->max_iterations < 0 || o->max_restarts < 0 || o->stall_iterations < 1 ||
        o->max_halvings < 0 || o->max_halvings > 30 ||
        o->tolerance_position < TGRT_R(0.0) || o->tolerance_orientation < TGRT_R(0.0) ||
        o->damping < TGRT_R(0.0) || o->damping > TGRT_MAX_WEIGHT ||
        o->stall_ratio < TGRT_R(0.0) || o->stall_ratio >= TGRT_R(1.0)) {
        return TGRT_ERR_OPTIONS;
    }
    for (i = 0; i < 6; ++i) {
        if (o->weights[i] < TGRT_R(0.0) || o->weights[i] > TGRT_MAX_WEIGHT) {
            return TGRT_ERR_OPTIONS;
        }
        if (o->weights[i] > TGRT_R(0.0)) {
            any = true;
        }
    }
    if (!any) {
        return TGRT_ERR_OPTIONS;
    }
    if (o->max_iterations > TGRT_MAX_ITERATIONS) {
        o->max_iterations = TGRT_MAX_ITERATIONS;
    }
    if (o->max_restarts > TGRT_MAX_RESTARTS) {
        o->max_restarts = TGRT_MAX_RESTARTS;
    }
    return TGRT_OK;
}

/* The first primes: Halton bases, one per coordinate (cycling beyond 20 coordinates, as the
 * Python reference does). */
static const int tgrt_primes[20] = {
    2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71
};

tgrt_real_t tgrt_halton(int index, int dimension)
{
    int base = tgrt_primes[dimension % 20];
    tgrt_real_t f = TGRT_R(1.0), r = TGRT_R(0.0);
    while (index > 0) {
        f /= (tgrt_real_t)base;
        int digit = index % base;
        r += f * (tgrt_real_t)digit;
        index /= base;
    }
    return r;
}

/* the two halves, static so that tgrt_cholesky_solve, the IK step's call, inlines them */
static inline bool tgrt_factor(tgrt_real_t *a, int k)
{
    int i, j, l;
    for (j = 0; j < k; ++j) {
        tgrt_real_t d = a[j * k + j];
        for (l = 0; l < j; ++l) {
            d -= a[j * k + l] * a[j * k + l];
        }
        if (!(d > TGRT_R(0.0)) || (isfinite(d) == 0)) {
            return false;
        }
        d = TGRT_SQRT(d);
        a[j * k + j] = d;
        for (i = j + 1; i < k; ++i) {
            tgrt_real_t s = a[i * k + j];
            for (l = 0; l < j; ++l) {
                s -= a[i * k + l] * a[j * k + l];
            }
            a[i * k + j] = s / d;
        }
    }
    return true;
}

static inline void tgrt_substitute(const tgrt_real_t *a, tgrt_real_t *b, int k)
{
    int i, l;
    for (i = 0; i < k; ++i) {
        tgrt_real_t s = b[i];
        for (l = 0; l < i; ++l) {
            s -= a[i * k + l] * b[l];
        }
        b[i] = s / a[i * k + i];
    }
    for (i = k - 1; i >= 0; --i) {
        tgrt_real_t s = b[i];
        for (l = i + 1; l < k; ++l) {
            s -= a[l * k + i] * b[l];
        }
        b[i] = s / a[i * k + i];
    }
}

bool tgrt_cholesky_factor(tgrt_real_t *a, int k)
{
    return tgrt_factor(a, k);
}

void tgrt_cholesky_substitute(const tgrt_real_t *a, tgrt_real_t *b, int k)
{
    tgrt_substitute(a, b, k);
}

bool tgrt_cholesky_solve(tgrt_real_t *a, tgrt_real_t *b, int k)
{
    if (!tgrt_factor(a, k)) {
        return false;
    }
    tgrt_substitute(a, b, k);
    return true;
}
