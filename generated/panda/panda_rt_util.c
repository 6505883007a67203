/* Part of the C runtime of tripgen 0.1.0, copied for panda.h with its prefix. Do not edit. */
/* panda_rt_util.c: what the runtime's solvers share -- kernel calls, checks, restart seeds, a small
 * Cholesky solve. */
#include <math.h>

#include "panda_rt.h"

void panda_rt_call(const panda_rt_eval_t kernel, const panda_rt_real_t **arg, panda_rt_real_t **res)
{
    int iw[PANDA_RT_MAX_IW > 0 ? PANDA_RT_MAX_IW : 1];
    panda_rt_real_t w[PANDA_RT_MAX_W > 0 ? PANDA_RT_MAX_W : 1];
    (void)kernel(arg, res, iw, w, 0);
}

bool panda_rt_is_rigid(const panda_rt_real_t t[16])
{
    int i, j, k;
    panda_rt_real_t dot, det;
    for (i = 0; i < 3; ++i) {
        if (panda_rt_abs(t[4 * i + 3]) > PANDA_RT_RIGID_TOLERANCE) {
            return false;
        }
    }
    if (panda_rt_abs(t[15] - PANDA_RT_R(1.0)) > PANDA_RT_RIGID_TOLERANCE) {
        return false;
    }
    for (i = 0; i < 3; ++i) {
        for (j = i; j < 3; ++j) {
            dot = (i == j) ? PANDA_RT_R(-1.0) : PANDA_RT_R(0.0);
            for (k = 0; k < 3; ++k) {
                dot += t[4 * i + k] * t[4 * j + k];
            }
            if (!(panda_rt_abs(dot) <= PANDA_RT_RIGID_TOLERANCE)) {
                return false;
            }
        }
    }
    det = t[0] * (t[5] * t[10] - t[9] * t[6]) - t[4] * (t[1] * t[10] - t[9] * t[2])
        + t[8] * (t[1] * t[6] - t[5] * t[2]);
    return panda_rt_abs(det - PANDA_RT_R(1.0)) <= PANDA_RT_RIGID_TOLERANCE;
}

int panda_rt_ik_check(panda_rt_ik_settings_t *o)
{
    int i;
    bool any = false;
    if (!isfinite(o->tolerance_position) || !isfinite(o->tolerance_orientation) ||
        !isfinite(o->damping) || !isfinite(o->stall_ratio) || !panda_rt_all_finite(o->weights, 6)) {
        return PANDA_RT_ERR_NONFINITE;
    }
    if (o->max_iterations < 0 || o->max_restarts < 0 || o->stall_iterations < 1 ||
        o->max_halvings < 0 || o->max_halvings > 30 ||
        o->tolerance_position < PANDA_RT_R(0.0) || o->tolerance_orientation < PANDA_RT_R(0.0) ||
        o->damping < PANDA_RT_R(0.0) || o->damping > PANDA_RT_MAX_WEIGHT ||
        o->stall_ratio < PANDA_RT_R(0.0) || o->stall_ratio >= PANDA_RT_R(1.0)) {
        return PANDA_RT_ERR_OPTIONS;
    }
    for (i = 0; i < 6; ++i) {
        if (o->weights[i] < PANDA_RT_R(0.0) || o->weights[i] > PANDA_RT_MAX_WEIGHT) {
            return PANDA_RT_ERR_OPTIONS;
        }
        if (o->weights[i] > PANDA_RT_R(0.0)) {
            any = true;
        }
    }
    if (!any) {
        return PANDA_RT_ERR_OPTIONS;
    }
    if (o->max_iterations > PANDA_RT_MAX_ITERATIONS) {
        o->max_iterations = PANDA_RT_MAX_ITERATIONS;
    }
    if (o->max_restarts > PANDA_RT_MAX_RESTARTS) {
        o->max_restarts = PANDA_RT_MAX_RESTARTS;
    }
    return PANDA_RT_OK;
}

/* The first primes: Halton bases, one per coordinate (cycling beyond 20 coordinates, as the
 * Python reference does). */
static const int panda_rt_primes[20] = {
    2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71
};

panda_rt_real_t panda_rt_halton(int index, int dimension)
{
    int base = panda_rt_primes[dimension % 20];
    panda_rt_real_t f = PANDA_RT_R(1.0), r = PANDA_RT_R(0.0);
    while (index > 0) {
        f /= (panda_rt_real_t)base;
        int digit = index % base;
        r += f * (panda_rt_real_t)digit;
        index /= base;
    }
    return r;
}

/* the two halves, static so that panda_rt_cholesky_solve, the IK step's call, inlines them */
static inline bool panda_rt_factor(panda_rt_real_t *a, int k)
{
    int i, j, l;
    for (j = 0; j < k; ++j) {
        panda_rt_real_t d = a[j * k + j];
        for (l = 0; l < j; ++l) {
            d -= a[j * k + l] * a[j * k + l];
        }
        if (!(d > PANDA_RT_R(0.0)) || (isfinite(d) == 0)) {
            return false;
        }
        d = PANDA_RT_SQRT(d);
        a[j * k + j] = d;
        for (i = j + 1; i < k; ++i) {
            panda_rt_real_t s = a[i * k + j];
            for (l = 0; l < j; ++l) {
                s -= a[i * k + l] * a[j * k + l];
            }
            a[i * k + j] = s / d;
        }
    }
    return true;
}

static inline void panda_rt_substitute(const panda_rt_real_t *a, panda_rt_real_t *b, int k)
{
    int i, l;
    for (i = 0; i < k; ++i) {
        panda_rt_real_t s = b[i];
        for (l = 0; l < i; ++l) {
            s -= a[i * k + l] * b[l];
        }
        b[i] = s / a[i * k + i];
    }
    for (i = k - 1; i >= 0; --i) {
        panda_rt_real_t s = b[i];
        for (l = i + 1; l < k; ++l) {
            s -= a[l * k + i] * b[l];
        }
        b[i] = s / a[i * k + i];
    }
}

bool panda_rt_cholesky_factor(panda_rt_real_t *a, int k)
{
    return panda_rt_factor(a, k);
}

void panda_rt_cholesky_substitute(const panda_rt_real_t *a, panda_rt_real_t *b, int k)
{
    panda_rt_substitute(a, b, k);
}

bool panda_rt_cholesky_solve(panda_rt_real_t *a, panda_rt_real_t *b, int k)
{
    if (!panda_rt_factor(a, k)) {
        return false;
    }
    panda_rt_substitute(a, b, k);
    return true;
}
