/* Part of the C runtime of tripgen 0.1.0, copied for panda.h with its prefix. Do not edit. */
/* panda_rt_closure_internal.h: internal to the closure solve (panda_rt_closure.c, panda_rt_closure_chain.c;
 * not part of the API) -- the bound and the outcomes both use, the small helpers both call
 * (static inline: gcc inlines them in each file as in one), and the one declaration of each
 * function of the solve that the chain's closures call. */
#ifndef PANDA_RT_CLOSURE_INTERNAL_H
#define PANDA_RT_CLOSURE_INTERNAL_H

#include "panda_rt.h"

#define PANDA_RT_CX (PANDA_RT_MAX_CLOSURE > 0 ? PANDA_RT_MAX_CLOSURE : 1)

/* the outcomes of a Gauss-Newton solve (panda_rt_gauss_newton) */
#define PANDA_RT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define PANDA_RT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define PANDA_RT_GN_AT_WARM 2                /* warm was a solution already */

static inline panda_rt_real_t panda_rt_sign(panda_rt_real_t x)
{
    return x > PANDA_RT_R(0.0) ? PANDA_RT_R(1.0) : (x < PANDA_RT_R(0.0) ? PANDA_RT_R(-1.0) : PANDA_RT_R(0.0));
}

static inline bool panda_rt_same(const panda_rt_real_t *a, const panda_rt_real_t *b, int n)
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
static inline panda_rt_real_t panda_rt_norm(const panda_rt_closure_t *c, const panda_rt_real_t *g)
{
    panda_rt_real_t sum = PANDA_RT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return PANDA_RT_SQRT(sum);
}

/* |a - b|^2 of two vectors of n entries */
static inline panda_rt_real_t panda_rt_distance2(const panda_rt_real_t *a, const panda_rt_real_t *b, int n)
{
    panda_rt_real_t sum = PANDA_RT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
}

/* ---- panda_rt_closure.c ------------------------------------------------------------------------- */

int panda_rt_gauss_newton(const panda_rt_closure_t *c, const panda_rt_real_t *fixed, const panda_rt_real_t *warm,
                      const panda_rt_real_t *mode, int polish, int max_iterations, panda_rt_real_t radius2,
                      panda_rt_real_t *x, panda_rt_real_t *signs, panda_rt_real_t *slope,
                      const panda_rt_real_t *kept_slope);
int panda_rt_solve(const panda_rt_closure_t *c, const panda_rt_real_t *fixed, const panda_rt_real_t *warm,
               const panda_rt_real_t *warm_signs, const panda_rt_real_t *previous, int polish,
               panda_rt_real_t *out, panda_rt_real_t *signs, panda_rt_real_t *slope);

#endif /* PANDA_RT_CLOSURE_INTERNAL_H */
