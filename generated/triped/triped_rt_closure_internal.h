/* Part of the C runtime of tripgen 0.1.0, copied for triped.h with its prefix. Do not edit. */
/* triped_rt_closure_internal.h: internal to the closure solve (triped_rt_closure.c, triped_rt_closure_chain.c;
 * not part of the API) -- the bound and the outcomes both use, the small helpers both call
 * (static inline: gcc inlines them in each file as in one), and the one declaration of each
 * function of the solve that the chain's closures call. */
#ifndef TRIPED_RT_CLOSURE_INTERNAL_H
#define TRIPED_RT_CLOSURE_INTERNAL_H

#include "triped_rt.h"

#define TRIPED_RT_CX (TRIPED_RT_MAX_CLOSURE > 0 ? TRIPED_RT_MAX_CLOSURE : 1)

/* the outcomes of a Gauss-Newton solve (triped_rt_gauss_newton) */
#define TRIPED_RT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define TRIPED_RT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define TRIPED_RT_GN_AT_WARM 2                /* warm was a solution already */

static inline triped_rt_real_t triped_rt_sign(triped_rt_real_t x)
{
    return x > TRIPED_RT_R(0.0) ? TRIPED_RT_R(1.0) : (x < TRIPED_RT_R(0.0) ? TRIPED_RT_R(-1.0) : TRIPED_RT_R(0.0));
}

static inline bool triped_rt_same(const triped_rt_real_t *a, const triped_rt_real_t *b, int n)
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
static inline triped_rt_real_t triped_rt_norm(const triped_rt_closure_t *c, const triped_rt_real_t *g)
{
    triped_rt_real_t sum = TRIPED_RT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return TRIPED_RT_SQRT(sum);
}

/* |a - b|^2 of two vectors of n entries */
static inline triped_rt_real_t triped_rt_distance2(const triped_rt_real_t *a, const triped_rt_real_t *b, int n)
{
    triped_rt_real_t sum = TRIPED_RT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
}

/* ---- triped_rt_closure.c ------------------------------------------------------------------------- */

int triped_rt_gauss_newton(const triped_rt_closure_t *c, const triped_rt_real_t *fixed, const triped_rt_real_t *warm,
                      const triped_rt_real_t *mode, int polish, int max_iterations, triped_rt_real_t radius2,
                      triped_rt_real_t *x, triped_rt_real_t *signs, triped_rt_real_t *slope,
                      const triped_rt_real_t *kept_slope);
int triped_rt_solve(const triped_rt_closure_t *c, const triped_rt_real_t *fixed, const triped_rt_real_t *warm,
               const triped_rt_real_t *warm_signs, const triped_rt_real_t *previous, int polish,
               triped_rt_real_t *out, triped_rt_real_t *signs, triped_rt_real_t *slope);

#endif /* TRIPED_RT_CLOSURE_INTERNAL_H */
