/* Part of the C runtime of tripgen 0.1.0, copied for legf.h with its prefix. Do not edit. */
/* legf_rt_closure_internal.h: internal to the closure solve (legf_rt_closure.c, legf_rt_closure_chain.c;
 * not part of the API) -- the bound and the outcomes both use, the small helpers both call
 * (static inline: gcc inlines them in each file as in one), and the one declaration of each
 * function of the solve that the chain's closures call. */
#ifndef LEGF_RT_CLOSURE_INTERNAL_H
#define LEGF_RT_CLOSURE_INTERNAL_H

#include "legf_rt.h"

#define LEGF_RT_CX (LEGF_RT_MAX_CLOSURE > 0 ? LEGF_RT_MAX_CLOSURE : 1)

/* the outcomes of a Gauss-Newton solve (legf_rt_gauss_newton) */
#define LEGF_RT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define LEGF_RT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define LEGF_RT_GN_AT_WARM 2                /* warm was a solution already */

static inline legf_rt_real_t legf_rt_sign(legf_rt_real_t x)
{
    return x > LEGF_RT_R(0.0) ? LEGF_RT_R(1.0) : (x < LEGF_RT_R(0.0) ? LEGF_RT_R(-1.0) : LEGF_RT_R(0.0));
}

static inline bool legf_rt_same(const legf_rt_real_t *a, const legf_rt_real_t *b, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (a[i] != b[i]) {
            return false;
        }
    }
    return true;
}

/* |g| of a residual of ng entries */
static inline legf_rt_real_t legf_rt_norm(const legf_rt_closure_t *c, const legf_rt_real_t *g)
{
    legf_rt_real_t sum = LEGF_RT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return LEGF_RT_SQRT(sum);
}

/* |a - b|^2 of two vectors of n entries */
static inline legf_rt_real_t legf_rt_distance2(const legf_rt_real_t *a, const legf_rt_real_t *b, int n)
{
    legf_rt_real_t sum = LEGF_RT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
}

/* ---- legf_rt_closure.c ------------------------------------------------------------------------- */

int legf_rt_gauss_newton(const legf_rt_closure_t *c, const legf_rt_real_t *fixed, const legf_rt_real_t *warm,
                      const legf_rt_real_t *mode, int polish, int max_iterations, legf_rt_real_t radius2,
                      legf_rt_real_t *x, legf_rt_real_t *signs, legf_rt_real_t *slope,
                      const legf_rt_real_t *kept_slope);
int legf_rt_solve(const legf_rt_closure_t *c, const legf_rt_real_t *fixed, const legf_rt_real_t *warm,
               const legf_rt_real_t *warm_signs, const legf_rt_real_t *previous, int polish,
               legf_rt_real_t *out, legf_rt_real_t *signs, legf_rt_real_t *slope);

#endif /* LEGF_RT_CLOSURE_INTERNAL_H */
