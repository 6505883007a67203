/* tgrt_closure_internal.h: internal to the closure solve (tgrt_closure.c, tgrt_closure_chain.c;
 * not part of the API) -- the bound and the outcomes both use, the small helpers both call
 * (static inline: gcc inlines them in each file as in one), and the one declaration of each
 * function of the solve that the chain's closures call. */
#ifndef TGRT_CLOSURE_INTERNAL_H
#define TGRT_CLOSURE_INTERNAL_H

#include "tgrt.h"

#define TGRT_CX (TGRT_MAX_CLOSURE > 0 ? TGRT_MAX_CLOSURE : 1)

/* the outcomes of a Gauss-Newton solve (tgrt_gauss_newton) */
#define TGRT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define TGRT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define TGRT_GN_AT_WARM 2                /* warm was a solution already */

static inline tgrt_real_t tgrt_sign(tgrt_real_t x)
{
    return x > TGRT_R(0.0) ? TGRT_R(1.0) : (x < TGRT_R(0.0) ? TGRT_R(-1.0) : TGRT_R(0.0));
}

static inline bool tgrt_same(const tgrt_real_t *a, const tgrt_real_t *b, int n)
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
static inline tgrt_real_t tgrt_norm(const tgrt_closure_t *c, const tgrt_real_t *g)
{
    tgrt_real_t sum = TGRT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return TGRT_SQRT(sum);
}

/* |a - b|^2 of two vectors of n entries */
static inline tgrt_real_t tgrt_distance2(const tgrt_real_t *a, const tgrt_real_t *b, int n)
{
    tgrt_real_t sum = TGRT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
}

/* ---- tgrt_closure.c ------------------------------------------------------------------------- */

int tgrt_gauss_newton(const tgrt_closure_t *c, const tgrt_real_t *fixed, const tgrt_real_t *warm,
                      const tgrt_real_t *mode, int polish, int max_iterations, tgrt_real_t radius2,
                      tgrt_real_t *x, tgrt_real_t *signs, tgrt_real_t *slope,
                      const tgrt_real_t *kept_slope);
int tgrt_solve(const tgrt_closure_t *c, const tgrt_real_t *fixed, const tgrt_real_t *warm,
               const tgrt_real_t *warm_signs, const tgrt_real_t *previous, int polish,
               tgrt_real_t *out, tgrt_real_t *signs, tgrt_real_t *slope);

#endif /* TGRT_CLOSURE_INTERNAL_H */
