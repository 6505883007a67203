/* Part of the C runtime of tripgen 0.1.0, copied for excavator.h with its prefix. Do not edit. */
/* excavator_rt_closure_internal.h: internal to the closure solve (excavator_rt_closure.c, excavator_rt_closure_chain.c;
 * not part of the API) -- the bound and the outcomes both use, the small helpers both call
 * (static inline: gcc inlines them in each file as in one), and the one declaration of each
 * function of the solve that the chain's closures call. */
#ifndef EXCAVATOR_RT_CLOSURE_INTERNAL_H
#define EXCAVATOR_RT_CLOSURE_INTERNAL_H

#include "excavator_rt.h"

#define EXCAVATOR_RT_CX (EXCAVATOR_RT_MAX_CLOSURE > 0 ? EXCAVATOR_RT_MAX_CLOSURE : 1)

/* the outcomes of a Gauss-Newton solve (excavator_rt_gauss_newton) */
#define EXCAVATOR_RT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define EXCAVATOR_RT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define EXCAVATOR_RT_GN_AT_WARM 2                /* warm was a solution already */

static inline excavator_rt_real_t excavator_rt_sign(excavator_rt_real_t x)
{
    return x > EXCAVATOR_RT_R(0.0) ? EXCAVATOR_RT_R(1.0) : (x < EXCAVATOR_RT_R(0.0) ? EXCAVATOR_RT_R(-1.0) : EXCAVATOR_RT_R(0.0));
}

static inline bool excavator_rt_same(const excavator_rt_real_t *a, const excavator_rt_real_t *b, int n)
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
static inline excavator_rt_real_t excavator_rt_norm(const excavator_rt_closure_t *c, const excavator_rt_real_t *g)
{
    excavator_rt_real_t sum = EXCAVATOR_RT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return EXCAVATOR_RT_SQRT(sum);
}

/* |a - b|^2 of two vectors of n entries */
static inline excavator_rt_real_t excavator_rt_distance2(const excavator_rt_real_t *a, const excavator_rt_real_t *b, int n)
{
    excavator_rt_real_t sum = EXCAVATOR_RT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
}

/* ---- excavator_rt_closure.c ------------------------------------------------------------------------- */

int excavator_rt_gauss_newton(const excavator_rt_closure_t *c, const excavator_rt_real_t *fixed, const excavator_rt_real_t *warm,
                      const excavator_rt_real_t *mode, int polish, int max_iterations, excavator_rt_real_t radius2,
                      excavator_rt_real_t *x, excavator_rt_real_t *signs, excavator_rt_real_t *slope,
                      const excavator_rt_real_t *kept_slope);
int excavator_rt_solve(const excavator_rt_closure_t *c, const excavator_rt_real_t *fixed, const excavator_rt_real_t *warm,
               const excavator_rt_real_t *warm_signs, const excavator_rt_real_t *previous, int polish,
               excavator_rt_real_t *out, excavator_rt_real_t *signs, excavator_rt_real_t *slope);

#endif /* EXCAVATOR_RT_CLOSURE_INTERNAL_H */
