/* Part of the C runtime of tripgen 0.1.0, copied for leg.h with its prefix. Do not edit. */
/* leg_rt_util.c: what the runtime's solvers share -- kernel calls, checks, restart seeds, a small
 * Cholesky solve. */
#include <math.h>

#include "leg_rt.h"

void leg_rt_call(const leg_rt_eval_t kernel, const leg_rt_real_t **arg, leg_rt_real_t **res)
{
    int iw[LEG_RT_MAX_IW > 0 ? LEG_RT_MAX_IW : 1];
    leg_rt_real_t w[LEG_RT_MAX_W > 0 ? LEG_RT_MAX_W : 1];
    (void)kernel(arg, res, iw, w, 0);
}

bool leg_rt_is_rigid(const leg_rt_real_t t[16])
{
    int i, j, k;
    leg_rt_real_t dot, det;
    for (i = 0; i < 3; ++i) {
        if (leg_rt_abs(t[4 * i + 3]) > LEG_RT_RIGID_TOLERANCE) {
            return false;
        }
    }
    if (leg_rt_abs(t[15] - LEG_RT_R(1.0)) > LEG_RT_RIGID_TOLERANCE) {
        return false;
    }
    for (i = 0; i < 3; ++i) {
        for (j = i; j < 3; ++j) {
            dot = (i == j) ? LEG_RT_R(-1.0) : LEG_RT_R(0.0);
            for (k = 0; k < 3; ++k) {
                dot += t[4 * i + k] * t[4 * j + k];
            }
            if (!(leg_rt_abs(dot) <= LEG_RT_RIGID_TOLERANCE)) {
                return false;
            }
        }
    }
    det = t[0] * (t[5] * t[10] - t[9] * t[6]) - t[4] * (t[1] * t[10] - t[9] * t[2])
        + t[8] * (t[1] * t[6] - t[5] * t[2]);
    return leg_rt_abs(det - LEG_RT_R(1.0)) <= LEG_RT_RIGID_TOLERANCE;
}

int leg_rt_ik_check(leg_rt_ik_settings_t *o)
{
    int i;
    bool any = false;
    if (!isfinite(o->tolerance_position) || !isfinite(o->tolerance_orientation) ||
        !isfinite(o->damping) || !isfinite(o->stall_ratio) || !leg_rt_all_finite(o->weights, 6)) {
        return LEG_RT_ERR_NONFINITE;
    }
    if (o->max_iterations < 0 || o->max_restarts < 0 || o->stall_iterations < 1 ||
        o->max_halvings < 0 || o->max_halvings > 30 ||
        o->tolerance_position < LEG_RT_R(0.0) || o->tolerance_orientation < LEG_RT_R(0.0) ||
        o->damping < LEG_RT_R(0.0) || o->damping > LEG_RT_MAX_WEIGHT ||
        o->stall_ratio < LEG_RT_R(0.0) || o->stall_ratio >= LEG_RT_R(1.0)) {
        return LEG_RT_ERR_OPTIONS;
    }
    for (i = 0; i < 6; ++i) {
        if (o->weights[i] < LEG_RT_R(0.0) || o->weights[i] > LEG_RT_MAX_WEIGHT) {
            return LEG_RT_ERR_OPTIONS;
        }
        if (o->weights[i] > LEG_RT_R(0.0)) {
            any = true;
        }
    }
    if (!any) {
        return LEG_RT_ERR_OPTIONS;
    }
    if (o->max_iterations > LEG_RT_MAX_ITERATIONS) {
        o->max_iterations = LEG_RT_MAX_ITERATIONS;
    }
    if (o->max_restarts > LEG_RT_MAX_RESTARTS) {
        o->max_restarts = LEG_RT_MAX_RESTARTS;
    }
    return LEG_RT_OK;
}

/* The first primes: Halton bases, one per coordinate (cycling beyond 20 coordinates, as the
 * Python reference does). */
static const int leg_rt_primes[20] = {
    2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71
};

leg_rt_real_t leg_rt_halton(int index, int dimension)
{
    int base = leg_rt_primes[dimension % 20];
    leg_rt_real_t f = LEG_RT_R(1.0), r = LEG_RT_R(0.0);
    while (index > 0) {
        f /= (leg_rt_real_t)base;
        int digit = index % base;
        r += f * (leg_rt_real_t)digit;
        index /= base;
    }
    return r;
}

/* the two halves, static so that leg_rt_cholesky_solve, the IK step's call, inlines them */
static inline bool leg_rt_factor(leg_rt_real_t *a, int k)
{
    int i, j, l;
    for (j = 0; j < k; ++j) {
        leg_rt_real_t d = a[j * k + j];
        for (l = 0; l < j; ++l) {
            d -= a[j * k + l] * a[j * k + l];
        }
        if (!(d > LEG_RT_R(0.0)) || (isfinite(d) == 0)) {
            return false;
        }
        d = LEG_RT_SQRT(d);
        a[j * k + j] = d;
        for (i = j + 1; i < k; ++i) {
            leg_rt_real_t s = a[i * k + j];
            for (l = 0; l < j; ++l) {
                s -= a[i * k + l] * a[j * k + l];
            }
            a[i * k + j] = s / d;
        }
    }
    return true;
}

static inline void leg_rt_substitute(const leg_rt_real_t *a, leg_rt_real_t *b, int k)
{
    int i, l;
    for (i = 0; i < k; ++i) {
        leg_rt_real_t s = b[i];
        for (l = 0; l < i; ++l) {
            s -= a[i * k + l] * b[l];
        }
        b[i] = s / a[i * k + i];
    }
    for (i = k - 1; i >= 0; --i) {
        leg_rt_real_t s = b[i];
        for (l = i + 1; l < k; ++l) {
            s -= a[l * k + i] * b[l];
        }
        b[i] = s / a[i * k + i];
    }
}

bool leg_rt_cholesky_factor(leg_rt_real_t *a, int k)
{
    return leg_rt_factor(a, k);
}

void leg_rt_cholesky_substitute(const leg_rt_real_t *a, leg_rt_real_t *b, int k)
{
    leg_rt_substitute(a, b, k);
}

bool leg_rt_cholesky_solve(leg_rt_real_t *a, leg_rt_real_t *b, int k)
{
    if (!leg_rt_factor(a, k)) {
        return false;
    }
    leg_rt_substitute(a, b, k);
    return true;
}
