/* Part of the C runtime of tripgen 0.1.0, copied for leg.h with its prefix. Do not edit. */
/* leg_rt_closure_internal.h: internal to the closure solve (leg_rt_closure.c, leg_rt_closure_chain.c;
 * not part of the API) -- the bound and the outcomes both use, the small helpers both call
 * (static inline: gcc inlines them in each file as in one), and the one declaration of each
 * function of the solve that the chain's closures call. */
#ifndef LEG_RT_CLOSURE_INTERNAL_H
#define LEG_RT_CLOSURE_INTERNAL_H

#include "leg_rt.h"

#define LEG_RT_CX (LEG_RT_MAX_CLOSURE > 0 ? LEG_RT_MAX_CLOSURE : 1)

/* the outcomes of a Gauss-Newton solve (leg_rt_gauss_newton) */
#define LEG_RT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define LEG_RT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define LEG_RT_GN_AT_WARM 2                /* warm was a solution already */

static inline leg_rt_real_t leg_rt_sign(leg_rt_real_t x)
{
    return x > LEG_RT_R(0.0) ? LEG_RT_R(1.0) : (x < LEG_RT_R(0.0) ? LEG_RT_R(-1.0) : LEG_RT_R(0.0));
}

static inline bool leg_rt_same(const leg_rt_real_t *a, const leg_rt_real_t *b, int n)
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
static inline leg_rt_real_t leg_rt_norm(const leg_rt_closure_t *c, const leg_rt_real_t *g)
{
    leg_rt_real_t sum = LEG_RT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return LEG_RT_SQRT(sum);
}

/* |a - b|^2 of two vectors of n entries */
static inline leg_rt_real_t leg_rt_distance2(const leg_rt_real_t *a, const leg_rt_real_t *b, int n)
{
    leg_rt_real_t sum = LEG_RT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
}

/* ---- leg_rt_closure.c ------------------------------------------------------------------------- */

int leg_rt_gauss_newton(const leg_rt_closure_t *c, const leg_rt_real_t *fixed, const leg_rt_real_t *warm,
                      const leg_rt_real_t *mode, int polish, int max_iterations, leg_rt_real_t radius2,
                      leg_rt_real_t *x, leg_rt_real_t *signs, leg_rt_real_t *slope,
                      const leg_rt_real_t *kept_slope);
int leg_rt_solve(const leg_rt_closure_t *c, const leg_rt_real_t *fixed, const leg_rt_real_t *warm,
               const leg_rt_real_t *warm_signs, const leg_rt_real_t *previous, int polish,
               leg_rt_real_t *out, leg_rt_real_t *signs, leg_rt_real_t *slope);

#endif /* LEG_RT_CLOSURE_INTERNAL_H */
