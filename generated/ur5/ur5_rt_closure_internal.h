/* Part of the C runtime of tripgen 0.1.0, copied for ur5.h with its prefix. Do not edit. */
/* ur5_rt_closure_internal.h: internal to the closure solve (ur5_rt_closure.c, ur5_rt_closure_chain.c;
 * not part of the API) -- the bound and the outcomes both use, the small helpers both call
 * (static inline: gcc inlines them in each file as in one), and the one declaration of each
 * function of the solve that the chain's closures call. */
#ifndef UR5_RT_CLOSURE_INTERNAL_H
#define UR5_RT_CLOSURE_INTERNAL_H

#include "ur5_rt.h"

#define UR5_RT_CX (UR5_RT_MAX_CLOSURE > 0 ? UR5_RT_MAX_CLOSURE : 1)

/* the outcomes of a Gauss-Newton solve (ur5_rt_gauss_newton) */
#define UR5_RT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define UR5_RT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define UR5_RT_GN_AT_WARM 2                /* warm was a solution already */

static inline ur5_rt_real_t ur5_rt_sign(ur5_rt_real_t x)
{
    return x > UR5_RT_R(0.0) ? UR5_RT_R(1.0) : (x < UR5_RT_R(0.0) ? UR5_RT_R(-1.0) : UR5_RT_R(0.0));
}

static inline bool ur5_rt_same(const ur5_rt_real_t *a, const ur5_rt_real_t *b, int n)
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
static inline ur5_rt_real_t ur5_rt_norm(const ur5_rt_closure_t *c, const ur5_rt_real_t *g)
{
    ur5_rt_real_t sum = UR5_RT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return UR5_RT_SQRT(sum);
}

/* |a - b|^2 of two vectors of n entries */
static inline ur5_rt_real_t ur5_rt_distance2(const ur5_rt_real_t *a, const ur5_rt_real_t *b, int n)
{
    ur5_rt_real_t sum = UR5_RT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
}

/* ---- ur5_rt_closure.c ------------------------------------------------------------------------- */

int ur5_rt_gauss_newton(const ur5_rt_closure_t *c, const ur5_rt_real_t *fixed, const ur5_rt_real_t *warm,
                      const ur5_rt_real_t *mode, int polish, int max_iterations, ur5_rt_real_t radius2,
                      ur5_rt_real_t *x, ur5_rt_real_t *signs, ur5_rt_real_t *slope,
                      const ur5_rt_real_t *kept_slope);
int ur5_rt_solve(const ur5_rt_closure_t *c, const ur5_rt_real_t *fixed, const ur5_rt_real_t *warm,
               const ur5_rt_real_t *warm_signs, const ur5_rt_real_t *previous, int polish,
               ur5_rt_real_t *out, ur5_rt_real_t *signs, ur5_rt_real_t *slope);

#endif /* UR5_RT_CLOSURE_INTERNAL_H */
