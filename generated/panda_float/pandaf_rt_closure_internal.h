/* Part of the C runtime of tripgen 0.1.0, copied for pandaf.h with its prefix. Do not edit. */
/* pandaf_rt_closure_internal.h: internal to the closure solve (pandaf_rt_closure.c, pandaf_rt_closure_chain.c;
 * not part of the API) -- the bound and the outcomes both use, the small helpers both call
 * (static inline: gcc inlines them in each file as in one), and the one declaration of each
 * function of the solve that the chain's closures call. */
#ifndef PANDAF_RT_CLOSURE_INTERNAL_H
#define PANDAF_RT_CLOSURE_INTERNAL_H

#include "pandaf_rt.h"

#define PANDAF_RT_CX (PANDAF_RT_MAX_CLOSURE > 0 ? PANDAF_RT_MAX_CLOSURE : 1)

/* the outcomes of a Gauss-Newton solve (pandaf_rt_gauss_newton) */
#define PANDAF_RT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define PANDAF_RT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define PANDAF_RT_GN_AT_WARM 2                /* warm was a solution already */

static inline pandaf_rt_real_t pandaf_rt_sign(pandaf_rt_real_t x)
{
    return x > PANDAF_RT_R(0.0) ? PANDAF_RT_R(1.0) : (x < PANDAF_RT_R(0.0) ? PANDAF_RT_R(-1.0) : PANDAF_RT_R(0.0));
}

static inline bool pandaf_rt_same(const pandaf_rt_real_t *a, const pandaf_rt_real_t *b, int n)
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
static inline pandaf_rt_real_t pandaf_rt_norm(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *g)
{
    pandaf_rt_real_t sum = PANDAF_RT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return PANDAF_RT_SQRT(sum);
}

/* |a - b|^2 of two vectors of n entries */
static inline pandaf_rt_real_t pandaf_rt_distance2(const pandaf_rt_real_t *a, const pandaf_rt_real_t *b, int n)
{
    pandaf_rt_real_t sum = PANDAF_RT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
}

/* ---- pandaf_rt_closure.c ------------------------------------------------------------------------- */

int pandaf_rt_gauss_newton(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *fixed, const pandaf_rt_real_t *warm,
                      const pandaf_rt_real_t *mode, int polish, int max_iterations, pandaf_rt_real_t radius2,
                      pandaf_rt_real_t *x, pandaf_rt_real_t *signs, pandaf_rt_real_t *slope,
                      const pandaf_rt_real_t *kept_slope);
int pandaf_rt_solve(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *fixed, const pandaf_rt_real_t *warm,
               const pandaf_rt_real_t *warm_signs, const pandaf_rt_real_t *previous, int polish,
               pandaf_rt_real_t *out, pandaf_rt_real_t *signs, pandaf_rt_real_t *slope);

#endif /* PANDAF_RT_CLOSURE_INTERNAL_H */
