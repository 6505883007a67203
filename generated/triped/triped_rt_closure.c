/* Part of the C runtime of tripgen 0.1.0, copied for triped.h with its prefix. Do not edit. */
/* triped_rt_closure.c: the closure solve of closed chains, one side of a closure group at a time --
 * damped Gauss-Newton in one assembly mode, inside the limits, with continuation and a fallback
 * to the group's build state. tripgen.model.closure.ClosureEquation runs the same algorithm in
 * Python, operation for operation (tripgen.linalg for the step). A chain's closures and the
 * tracked solve are in triped_rt_closure_chain.c. */
#include <math.h>

#include "triped_rt_closure_internal.h"

#define TRIPED_RT_CG (TRIPED_RT_MAX_EQUATIONS > 0 ? TRIPED_RT_MAX_EQUATIONS : 1)
#define TRIPED_RT_CM (TRIPED_RT_MAX_MODE > 0 ? TRIPED_RT_MAX_MODE : 1)

/* The closure equation at one x: one kernel call gives the residual, its Jacobian (for the
 * step at any damping), the assembly-mode signature and the Jacobian in fixed (for the slope
 * d x / d fixed at a solution). */
typedef struct {
    triped_rt_real_t g[TRIPED_RT_CG];
    triped_rt_real_t jac[TRIPED_RT_CG * TRIPED_RT_CX];   /* column-major: jac[i ng + r] = dg_r / dx_i */
    triped_rt_real_t signature[TRIPED_RT_CM];
    triped_rt_real_t jac_fixed[TRIPED_RT_CG * TRIPED_RT_CX];   /* jac_fixed[k ng + r] = dg_r / dfixed_k */
    triped_rt_real_t norm;                     /* |g| */
} triped_rt_closure_at_t;

static void triped_rt_evaluate(const triped_rt_closure_t *c, const triped_rt_real_t *x,
                          const triped_rt_real_t *fixed, triped_rt_closure_at_t *at)
{
    const triped_rt_real_t *arg[2];
    triped_rt_real_t *res[4];
    arg[0] = x;
    arg[1] = fixed;
    res[0] = at->g;
    res[1] = at->jac;
    res[2] = at->signature;
    res[3] = at->jac_fixed;
    triped_rt_call(c->system, arg, res);
    at->norm = triped_rt_norm(c, at->g);
}

/* J^T J of the Jacobian in x, its lower triangle (all the Cholesky factor reads), row-major. */
static void triped_rt_normal_matrix(const triped_rt_closure_t *c, const triped_rt_closure_at_t *at,
                               triped_rt_real_t *a)
{
    int nx = c->nx, ng = c->ng, i, j, r;
    for (i = 0; i < nx; ++i) {
        for (j = 0; j <= i; ++j) {
            triped_rt_real_t s = TRIPED_RT_R(0.0);
            for (r = 0; r < ng; ++r) {
                s += at->jac[i * ng + r] * at->jac[j * ng + r];
            }
            a[i * nx + j] = s;
        }
    }
}

/* out = J^T v for the Jacobian in x and a vector v of ng entries. */
static void triped_rt_transposed_times(const triped_rt_closure_t *c, const triped_rt_closure_at_t *at,
                                  const triped_rt_real_t *v, triped_rt_real_t *out)
{
    int nx = c->nx, ng = c->ng, i, r;
    for (i = 0; i < nx; ++i) {
        triped_rt_real_t s = TRIPED_RT_R(0.0);
        for (r = 0; r < ng; ++r) {
            s += at->jac[i * ng + r] * v[r];
        }
        out[i] = s;
    }
}

/* The signs of the assembly-mode signature at one x. */
static void triped_rt_signs(const triped_rt_closure_t *c, const triped_rt_closure_at_t *at, triped_rt_real_t *signs)
{
    int i;
    for (i = 0; i < c->nm; ++i) {
        signs[i] = triped_rt_sign(at->signature[i]);
    }
}

/* The damped step's candidate x - (J^T J + damping s I)^-1 J^T g, s = max(1, max diag J^T J)
 * (the damping is relative to the problem's scale); false where that system is not numerically
 * positive definite. */
static bool triped_rt_candidate(const triped_rt_closure_t *c, const triped_rt_real_t *x,
                          const triped_rt_closure_at_t *at, triped_rt_real_t damping, triped_rt_real_t *out)
{
    triped_rt_real_t a[TRIPED_RT_CX * TRIPED_RT_CX], b[TRIPED_RT_CX], scale = TRIPED_RT_R(1.0);
    int nx = c->nx, i;
    triped_rt_normal_matrix(c, at, a);
    for (i = 0; i < nx; ++i) {
        if (a[i * nx + i] > scale) {
            scale = a[i * nx + i];
        }
    }
    for (i = 0; i < nx; ++i) {
        a[i * nx + i] += damping * scale;
    }
    triped_rt_transposed_times(c, at, at->g, b);
    if (!triped_rt_cholesky_solve(a, b, nx)) {
        return false;
    }
    for (i = 0; i < nx; ++i) {
        out[i] = x[i] - b[i];
    }
    return true;
}

/* The slope d x / d fixed = -(J^T J)^-1 J^T J_fixed at a solution (the implicit function
 * theorem, least squares where there are more equations than unknowns), column-major nx x nf;
 * zeros where J^T J is singular (no prediction). */
static void triped_rt_slope(const triped_rt_closure_t *c, const triped_rt_closure_at_t *at, triped_rt_real_t *slope)
{
    triped_rt_real_t a[TRIPED_RT_CX * TRIPED_RT_CX];
    int nx = c->nx, i, k;
    bool factored;
    triped_rt_normal_matrix(c, at, a);
    factored = triped_rt_cholesky_factor(a, nx);
    for (k = 0; k < c->nf; ++k) {
        triped_rt_real_t *column = slope + k * nx;
        if (!factored) {
            for (i = 0; i < nx; ++i) {
                column[i] = TRIPED_RT_R(0.0);
            }
            continue;
        }
        triped_rt_transposed_times(c, at, at->jac_fixed + k * c->ng, column);
        for (i = 0; i < nx; ++i) {
            column[i] = -column[i];
        }
        triped_rt_cholesky_substitute(a, column, nx);
    }
}

/* Damped Gauss-Newton from warm, at most max_iterations iterations; TRIPED_RT_GN_STEPPED if it
 * reaches the tolerance in the assembly mode 'mode' (signs; 0 entries are not checked) inside the
 * limits (clamped onto them within the slack), TRIPED_RT_GN_AT_WARM if warm was such a solution
 * already (no step, no clamp), else TRIPED_RT_GN_FAILED. signs receives the signature's signs at the
 * solution, and slope (if not NULL) its slope -- or, where warm was a solution already and
 * kept_slope is given, kept_slope (a predictor's slope that predicted well enough is kept: a
 * control loop then pays one evaluation per solve). A step to farther than sqrt(radius2) from
 * warm fails it at once (the tracked solve's bound: TRIPED_RT_HUGE for every other solve). Python's
 * gauss_newton is this loop (kept_slope and radius2 serve the C's tracking only). */
int triped_rt_gauss_newton(const triped_rt_closure_t *c, const triped_rt_real_t *fixed, const triped_rt_real_t *warm,
                      const triped_rt_real_t *mode, int polish, int max_iterations, triped_rt_real_t radius2,
                      triped_rt_real_t *x, triped_rt_real_t *signs, triped_rt_real_t *slope,
                      const triped_rt_real_t *kept_slope)
{
    triped_rt_closure_at_t evaluations[2];
    triped_rt_closure_at_t *at = &evaluations[0], *next = &evaluations[1], *spare;
    triped_rt_real_t damping = TRIPED_RT_CLOSURE_DAMPING_START, candidate[TRIPED_RT_CX];
    int iteration, i, steps = 0;
    bool clamped, accepted, outside = false;
    triped_rt_copy(warm, x, c->nx);
    triped_rt_evaluate(c, x, fixed, at);
    for (iteration = 1; iteration <= max_iterations; ++iteration) {
        if (at->norm <= c->tolerance) {
            if ((polish == 0) || (at->norm == TRIPED_RT_R(0.0))) {
                break;
            }
            --polish;
        }
        accepted = false;
        if (triped_rt_candidate(c, x, at, damping, candidate)) {
            triped_rt_evaluate(c, candidate, fixed, next);
            accepted = (isfinite(next->norm) != 0) && (next->norm < at->norm);
        }
        if (accepted && (radius2 < TRIPED_RT_HUGE) &&
            !(triped_rt_distance2(candidate, warm, c->nx) <= radius2)) {
            outside = true;
            break;
        }
        if (accepted) {
            ++steps;
            triped_rt_copy(candidate, x, c->nx);
            spare = at;
            at = next;
            next = spare;
            damping = damping * TRIPED_RT_CLOSURE_DAMPING_DOWN > TRIPED_RT_CLOSURE_DAMPING_MIN
                ? damping * TRIPED_RT_CLOSURE_DAMPING_DOWN : TRIPED_RT_CLOSURE_DAMPING_MIN;
        } else if (at->norm <= c->tolerance) {
            break;
        } else {
            damping = damping * TRIPED_RT_CLOSURE_DAMPING_UP < TRIPED_RT_CLOSURE_DAMPING_MAX
                ? damping * TRIPED_RT_CLOSURE_DAMPING_UP : TRIPED_RT_CLOSURE_DAMPING_MAX;
        }
    }
    if (outside || !(at->norm <= c->tolerance) || !triped_rt_all_finite(x, c->nx)) {
        return TRIPED_RT_GN_FAILED;
    }
    for (i = 0; i < c->nm; ++i) {
        if ((mode[i] != TRIPED_RT_R(0.0)) && (triped_rt_sign(at->signature[i]) != mode[i])) {
            return TRIPED_RT_GN_FAILED;
        }
    }
    clamped = false;
    for (i = 0; i < c->nx; ++i) {
        triped_rt_real_t lo = c->lower[i], hi = c->upper[i];
        if (x[i] >= lo && x[i] <= hi) {
            continue;
        }
        if (x[i] < lo - TRIPED_RT_LIMIT_SLACK * (TRIPED_RT_R(1.0) + triped_rt_abs(lo)) ||
            x[i] > hi + TRIPED_RT_LIMIT_SLACK * (TRIPED_RT_R(1.0) + triped_rt_abs(hi))) {
            return TRIPED_RT_GN_FAILED;
        }
        x[i] = x[i] < lo ? lo : hi;
        clamped = true;
    }
    if (clamped) {
        ++steps;
        triped_rt_evaluate(c, x, fixed, at);
        if (!(at->norm <= c->tolerance)) {
            return TRIPED_RT_GN_FAILED;
        }
    }
    triped_rt_signs(c, at, signs);
    if ((slope != NULL) && (kept_slope != NULL) && (steps == 0)) {
        triped_rt_copy(kept_slope, slope, c->nx * c->nf);
    } else if (slope != NULL) {
        triped_rt_slope(c, at, slope);
    } else {
        /* no slope asked for */
    }
    return steps == 0 ? TRIPED_RT_GN_AT_WARM : TRIPED_RT_GN_STEPPED;
}

/* Solve for fixed from warm (the solution at previous, if not NULL), keeping warm's assembly mode
 * (warm_signs: its signs where known, else NULL); on failure the change from previous is followed
 * in 2, 4, then 8 sub-steps. A triped_rt_gauss_newton outcome. */
static int triped_rt_follow(const triped_rt_closure_t *c, const triped_rt_real_t *fixed, const triped_rt_real_t *warm,
                       const triped_rt_real_t *warm_signs, const triped_rt_real_t *previous, int polish,
                       triped_rt_real_t *x, triped_rt_real_t *signs, triped_rt_real_t *slope)
{
    triped_rt_real_t start[TRIPED_RT_CX], partial[TRIPED_RT_CX], y[TRIPED_RT_CX], mode[TRIPED_RT_CM];
    int ok, pieces, k, i;
    for (i = 0; i < c->nf; ++i) {
        start[i] = (previous != NULL) ? previous[i] : fixed[i];
    }
    if (warm_signs != NULL) {
        triped_rt_copy(warm_signs, mode, c->nm);
    } else if (c->nm > 0) {
        triped_rt_closure_at_t at;
        triped_rt_evaluate(c, warm, start, &at);
        triped_rt_signs(c, &at, mode);
    } else {
        /* no assembly-mode signature */
    }
    ok = triped_rt_gauss_newton(c, fixed, warm, mode, polish, c->max_iterations, TRIPED_RT_HUGE, x, signs,
                           slope, NULL);
    if (previous == NULL) {
        return ok;   /* no change to follow */
    }
    for (pieces = 2; (ok == TRIPED_RT_GN_FAILED) && (pieces <= TRIPED_RT_CLOSURE_MAX_PIECES); pieces *= 2) {
        triped_rt_copy(warm, x, c->nx);
        for (k = 1; k <= pieces; ++k) {
            for (i = 0; i < c->nf; ++i) {
                partial[i] = start[i] + (fixed[i] - start[i]) * (triped_rt_real_t)k / (triped_rt_real_t)pieces;
            }
            ok = triped_rt_gauss_newton(c, partial, x, mode, polish, c->max_iterations, TRIPED_RT_HUGE,
                                   y, signs, slope, NULL);
            if (ok == TRIPED_RT_GN_FAILED) {
                break;
            }
            triped_rt_copy(y, x, c->nx);
        }
    }
    return ok;
}

/* The solve from warm (see triped_rt_follow), then from the build state. */
int triped_rt_solve(const triped_rt_closure_t *c, const triped_rt_real_t *fixed, const triped_rt_real_t *warm,
               const triped_rt_real_t *warm_signs, const triped_rt_real_t *previous, int polish,
               triped_rt_real_t *out, triped_rt_real_t *signs, triped_rt_real_t *slope)
{
    triped_rt_real_t x[TRIPED_RT_CX], found[TRIPED_RT_CM];
    int ok = triped_rt_follow(c, fixed, warm, warm_signs, previous, polish, x, found, slope);
    if ((ok == TRIPED_RT_GN_FAILED) && !(triped_rt_same(warm, c->fallback_x, c->nx) && (previous != NULL) &&
                                    triped_rt_same(previous, c->fallback_f, c->nf))) {
        ok = triped_rt_follow(c, fixed, c->fallback_x, NULL, c->fallback_f, polish, x, found, slope);
    }
    if (ok == TRIPED_RT_GN_FAILED) {
        return TRIPED_RT_ERR_NO_CLOSURE;
    }
    triped_rt_copy(x, out, c->nx);
    if (signs != NULL) {
        triped_rt_copy(found, signs, c->nm);
    }
    return TRIPED_RT_OK;
}

int triped_rt_closure_solve(const triped_rt_closure_t *c, const triped_rt_real_t *fixed, const triped_rt_real_t *warm,
                       const triped_rt_real_t *previous, triped_rt_real_t *out, triped_rt_real_t *signs,
                       triped_rt_real_t *slope)
{
    return triped_rt_solve(c, fixed, warm, NULL, previous, TRIPED_RT_CLOSURE_POLISH, out, signs, slope);
}
