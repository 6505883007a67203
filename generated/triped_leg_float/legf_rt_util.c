/* Part of the C runtime of tripgen 0.1.0, copied for legf.h with its prefix. Do not edit. */
/* legf_rt_util.c: what the runtime's solvers share -- kernel calls, checks, restart seeds, a small
 * Cholesky solve. */
#include <math.h>

#include "legf_rt.h"

void legf_rt_call(const legf_rt_eval_t kernel, const legf_rt_real_t **arg, legf_rt_real_t **res)
{
    int iw[LEGF_RT_MAX_IW > 0 ? LEGF_RT_MAX_IW : 1];
    legf_rt_real_t w[LEGF_RT_MAX_W > 0 ? LEGF_RT_MAX_W : 1];
    (void)kernel(arg, res, iw, w, 0);
}

bool legf_rt_is_rigid(const legf_rt_real_t t[16])
{
    int i, j, k;
    legf_rt_real_t dot, det;
    for (i = 0; i < 3; ++i) {
        if (legf_rt_abs(t[4 * i + 3]) > LEGF_RT_RIGID_TOLERANCE) {
            return false;
        }
    }
    if (legf_rt_abs(t[15] - LEGF_RT_R(1.0)) > LEGF_RT_RIGID_TOLERANCE) {
        return false;
    }
    for (i = 0; i < 3; ++i) {
        for (j = i; j < 3; ++j) {
            dot = (i == j) ? LEGF_RT_R(-1.0) : LEGF_RT_R(0.0);
            for (k = 0; k < 3; ++k) {
                dot += t[4 * i + k] * t[4 * j + k];
            }
            if (!(legf_rt_abs(dot) <= LEGF_RT_RIGID_TOLERANCE)) {
                return false;
            }
        }
    }
    det = t[0] * (t[5] * t[10] - t[9] * t[6]) - t[4] * (t[1] * t[10] - t[9] * t[2])
        + t[8] * (t[1] * t[6] - t[5] * t[2]);
    return legf_rt_abs(det - LEGF_RT_R(1.0)) <= LEGF_RT_RIGID_TOLERANCE;
}

int legf_rt_ik_check(legf_rt_ik_settings_t *o)
{
    int i;
    bool any = false;
    if (!isfinite(o->tolerance_position) || !isfinite(o->tolerance_orientation) ||
        !isfinite(o->damping) || !isfinite(o->stall_ratio) || !legf_rt_all_finite(o->weights, 6)) {
        return LEGF_RT_ERR_NONFINITE;
    }
    if (o->max_iterations < 0 || o->max_restarts < 0 || o->stall_iterations < 1 ||
        o->max_halvings < 0 || o->max_halvings > 30 ||
        o->tolerance_position < LEGF_RT_R(0.0) || o->tolerance_orientation < LEGF_RT_R(0.0) ||
        o->damping < LEGF_RT_R(0.0) || o->damping > LEGF_RT_MAX_WEIGHT ||
        o->stall_ratio < LEGF_RT_R(0.0) || o->stall_ratio >= LEGF_RT_R(1.0)) {
        return LEGF_RT_ERR_OPTIONS;
    }
    for (i = 0; i < 6; ++i) {
        if (o->weights[i] < LEGF_RT_R(0.0) || o->weights[i] > LEGF_RT_MAX_WEIGHT) {
            return LEGF_RT_ERR_OPTIONS;
        }
        if (o->weights[i] > LEGF_RT_R(0.0)) {
            any = true;
        }
    }
    if (!any) {
        return LEGF_RT_ERR_OPTIONS;
    }
    if (o->max_iterations > LEGF_RT_MAX_ITERATIONS) {
        o->max_iterations = LEGF_RT_MAX_ITERATIONS;
    }
    if (o->max_restarts > LEGF_RT_MAX_RESTARTS) {
        o->max_restarts = LEGF_RT_MAX_RESTARTS;
    }
    return LEGF_RT_OK;
}

/* The first primes: Halton bases, one per coordinate (cycling beyond 20 coordinates, as the
 * Python reference does). */
static const int legf_rt_primes[20] = {
    2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71
};

legf_rt_real_t legf_rt_halton(int index, int dimension)
{
    int base = legf_rt_primes[dimension % 20];
    legf_rt_real_t f = LEGF_RT_R(1.0), r = LEGF_RT_R(0.0);
    while (index > 0) {
        f /= (legf_rt_real_t)base;
        int digit = index % base;
        r += f * (legf_rt_real_t)digit;
        index /= base;
    }
    return r;
}

/* the two halves, static so that legf_rt_cholesky_solve, the IK step's call, inlines them */
static inline bool legf_rt_factor(legf_rt_real_t *a, int k)
{
    int i, j, l;
    for (j = 0; j < k; ++j) {
        legf_rt_real_t d = a[j * k + j];
        for (l = 0; l < j; ++l) {
            d -= a[j * k + l] * a[j * k + l];
        }
        if (!(d > LEGF_RT_R(0.0)) || (isfinite(d) == 0)) {
            return false;
        }
        d = LEGF_RT_SQRT(d);
        a[j * k + j] = d;
        for (i = j + 1; i < k; ++i) {
            legf_rt_real_t s = a[i * k + j];
            for (l = 0; l < j; ++l) {
                s -= a[i * k + l] * a[j * k + l];
            }
            a[i * k + j] = s / d;
        }
    }
    return true;
}

static inline void legf_rt_substitute(const legf_rt_real_t *a, legf_rt_real_t *b, int k)
{
    int i, l;
    for (i = 0; i < k; ++i) {
        legf_rt_real_t s = b[i];
        for (l = 0; l < i; ++l) {
            s -= a[i * k + l] * b[l];
        }
        b[i] = s / a[i * k + i];
    }
    for (i = k - 1; i >= 0; --i) {
        legf_rt_real_t s = b[i];
        for (l = i + 1; l < k; ++l) {
            s -= a[l * k + i] * b[l];
        }
        b[i] = s / a[i * k + i];
    }
}

bool legf_rt_cholesky_factor(legf_rt_real_t *a, int k)
{
    return legf_rt_factor(a, k);
}

void legf_rt_cholesky_substitute(const legf_rt_real_t *a, legf_rt_real_t *b, int k)
{
    legf_rt_substitute(a, b, k);
}

bool legf_rt_cholesky_solve(legf_rt_real_t *a, legf_rt_real_t *b, int k)
{
    if (!legf_rt_factor(a, k)) {
        return false;
    }
    legf_rt_substitute(a, b, k);
    return true;
}
