/* Part of the C runtime of tripgen 0.1.0, copied for excavator.h with its prefix. Do not edit. */
/* excavator_rt_closure.c: the closure solve of closed chains, one side of a closure group at a time --
 * damped Gauss-Newton in one assembly mode, inside the limits, with continuation and a fallback
 * to the group's build state. tripgen.model.closure.ClosureEquation runs the same algorithm in
 * Python, operation for operation (tripgen.linalg for the step). A chain's closures and the
 * tracked solve are in excavator_rt_closure_chain.c. */
#include <math.h>

#include "excavator_rt_closure_internal.h"

#define EXCAVATOR_RT_CG (EXCAVATOR_RT_MAX_EQUATIONS > 0 ? EXCAVATOR_RT_MAX_EQUATIONS : 1)
#define EXCAVATOR_RT_CM (EXCAVATOR_RT_MAX_MODE > 0 ? EXCAVATOR_RT_MAX_MODE : 1)

/* The closure equation at one x: one kernel call gives the residual, its Jacobian (for the
 * step at any damping), the assembly-mode signature and the Jacobian in fixed (for the slope
 * d x / d fixed at a solution). */
typedef struct {
    excavator_rt_real_t g[EXCAVATOR_RT_CG];
    excavator_rt_real_t jac[EXCAVATOR_RT_CG * EXCAVATOR_RT_CX];   /* column-major: jac[i ng + r] = dg_r / dx_i */
    excavator_rt_real_t signature[EXCAVATOR_RT_CM];
    excavator_rt_real_t jac_fixed[EXCAVATOR_RT_CG * EXCAVATOR_RT_CX];   /* jac_fixed[k ng + r] = dg_r / dfixed_k */
    excavator_rt_real_t norm;                     /* |g| */
} excavator_rt_closure_at_t;

static void excavator_rt_evaluate(const excavator_rt_closure_t *c, const excavator_rt_real_t *x,
                          const excavator_rt_real_t *fixed, excavator_rt_closure_at_t *at)
{
    const excavator_rt_real_t *arg[2];
    excavator_rt_real_t *res[4];
    arg[0] = x;
    arg[1] = fixed;
    res[0] = at->g;
    res[1] = at->jac;
    res[2] = at->signature;
    res[3] = at->jac_fixed;
    excavator_rt_call(c->system, arg, res);
    at->norm = excavator_rt_norm(c, at->g);
}

/* J^T J of the Jacobian in x, its lower triangle (all the Cholesky factor reads), row-major. */
static void excavator_rt_normal_matrix(const excavator_rt_closure_t *c, const excavator_rt_closure_at_t *at,
                               excavator_rt_real_t *a)
{
    int nx = c->nx, ng = c->ng, i, j, r;
    for (i = 0; i < nx; ++i) {
        for (j = 0; j <= i; ++j) {
            excavator_rt_real_t s = EXCAVATOR_RT_R(0.0);
            for (r = 0; r < ng; ++r) {
                s += at->jac[i * ng + r] * at->jac[j * ng + r];
            }
            a[i * nx + j] = s;
        }
    }
}

/* out = J^T v for the Jacobian in x and a vector v of ng entries. */
static void excavator_rt_transposed_times(const excavator_rt_closure_t *c, const excavator_rt_closure_at_t *at,
                                  const excavator_rt_real_t *v, excavator_rt_real_t *out)
{
    int nx = c->nx, ng = c->ng, i, r;
    for (i = 0; i < nx; ++i) {
        excavator_rt_real_t s = EXCAVATOR_RT_R(0.0);
        for (r = 0; r < ng; ++r) {
            s += at->jac[i * ng + r] * v[r];
        }
        out[i] = s;
    }
}

/* The signs of the assembly-mode signature at one x. */
static void excavator_rt_signs(const excavator_rt_closure_t *c, const excavator_rt_closure_at_t *at, excavator_rt_real_t *signs)
{
    int i;
    for (i = 0; i < c->nm; ++i) {
        signs[i] = excavator_rt_sign(at->signature[i]);
    }
}

/* The damped step's candidate x - (J^T J + damping s I)^-1 J^T g, s = max(1, max diag J^T J)
 * (the damping is relative to the problem's scale); false where that system is not numerically
 * positive definite. */
static bool excavator_rt_candidate(const excavator_rt_closure_t *c, const excavator_rt_real_t *x,
                          const excavator_rt_closure_at_t *at, excavator_rt_real_t damping, excavator_rt_real_t *out)
{
    excavator_rt_real_t a[EXCAVATOR_RT_CX * EXCAVATOR_RT_CX], b[EXCAVATOR_RT_CX], scale = EXCAVATOR_RT_R(1.0);
    int nx = c->nx, i;
    excavator_rt_normal_matrix(c, at, a);
    for (i = 0; i < nx; ++i) {
        if (a[i * nx + i] > scale) {
            scale = a[i * nx + i];
        }
    }
    for (i = 0; i < nx; ++i) {
        a[i * nx + i] += damping * scale;
    }
    excavator_rt_transposed_times(c, at, at->g, b);
    if (!excavator_rt_cholesky_solve(a, b, nx)) {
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
static void excavator_rt_slope(const excavator_rt_closure_t *c, const excavator_rt_closure_at_t *at, excavator_rt_real_t *slope)
{
    excavator_rt_real_t a[EXCAVATOR_RT_CX * EXCAVATOR_RT_CX];
    int nx = c->nx, i, k;
    bool factored;
    excavator_rt_normal_matrix(c, at, a);
    factored = excavator_rt_cholesky_factor(a, nx);
    for (k = 0; k < c->nf; ++k) {
        excavator_rt_real_t *column = slope + k * nx;
        if (!factored) {
            for (i = 0; i < nx; ++i) {
                column[i] = EXCAVATOR_RT_R(0.0);
            }
            continue;
        }
        excavator_rt_transposed_times(c, at, at->jac_fixed + k * c->ng, column);
        for (i = 0; i < nx; ++i) {
            column[i] = -column[i];
        }
        excavator_rt_cholesky_substitute(a, column, nx);
    }
}

/* Damped Gauss-Newton from warm, at most max_iterations iterations; EXCAVATOR_RT_GN_STEPPED if it
 * reaches the tolerance in the assembly mode 'mode' (signs; 0 entries are not checked) inside the
 * limits (clamped onto them within the slack), EXCAVATOR_RT_GN_AT_WARM if warm was such a solution
 * already (no step, no clamp), else EXCAVATOR_RT_GN_FAILED. signs receives the signature's signs at the
 * solution, and slope (if not NULL) its slope -- or, where warm was a solution already and
 * kept_slope is given, kept_slope (a predictor's slope that predicted well enough is kept: a
 * control loop then pays one evaluation per solve). A step to farther than sqrt(radius2) from
 * warm fails it at once (the tracked solve's bound: EXCAVATOR_RT_HUGE for every other solve). Python's
 * gauss_newton is this loop (kept_slope and radius2 serve the C's tracking only). */
int excavator_rt_gauss_newton(const excavator_rt_closure_t *c, const excavator_rt_real_t *fixed, const excavator_rt_real_t *warm,
                      const excavator_rt_real_t *mode, int polish, int max_iterations, excavator_rt_real_t radius2,
                      excavator_rt_real_t *x, excavator_rt_real_t *signs, excavator_rt_real_t *slope,
                      const excavator_rt_real_t *kept_slope)
{
    excavator_rt_closure_at_t evaluations[2];
    excavator_rt_closure_at_t *at = &evaluations[0], *next = &evaluations[1], *spare;
    excavator_rt_real_t damping = EXCAVATOR_RT_CLOSURE_DAMPING_START, candidate[EXCAVATOR_RT_CX];
    int iteration, i, steps = 0;
    bool clamped, accepted, outside = false;
    excavator_rt_copy(warm, x, c->nx);
    excavator_rt_evaluate(c, x, fixed, at);
    for (iteration = 1; iteration <= max_iterations; ++iteration) {
        if (at->norm <= c->tolerance) {
            if ((polish == 0) || (at->norm == EXCAVATOR_RT_R(0.0))) {
                break;
            }
            --polish;
        }
        accepted = false;
        if (excavator_rt_candidate(c, x, at, damping, candidate)) {
            excavator_rt_evaluate(c, candidate, fixed, next);
            accepted = (isfinite(next->norm) != 0) && (next->norm < at->norm);
        }
        if (accepted && (radius2 < EXCAVATOR_RT_HUGE) &&
            !(excavator_rt_distance2(candidate, warm, c->nx) <= radius2)) {
            outside = true;
            break;
        }
        if (accepted) {
            ++steps;
            excavator_rt_copy(candidate, x, c->nx);
            spare = at;
            at = next;
            next = spare;
            damping = damping * EXCAVATOR_RT_CLOSURE_DAMPING_DOWN > EXCAVATOR_RT_CLOSURE_DAMPING_MIN
                ? damping * EXCAVATOR_RT_CLOSURE_DAMPING_DOWN : EXCAVATOR_RT_CLOSURE_DAMPING_MIN;
        } else if (at->norm <= c->tolerance) {
            break;
        } else {
            damping = damping * EXCAVATOR_RT_CLOSURE_DAMPING_UP < EXCAVATOR_RT_CLOSURE_DAMPING_MAX
                ? damping * EXCAVATOR_RT_CLOSURE_DAMPING_UP : EXCAVATOR_RT_CLOSURE_DAMPING_MAX;
        }
    }
    if (outside || !(at->norm <= c->tolerance) || !excavator_rt_all_finite(x, c->nx)) {
        return EXCAVATOR_RT_GN_FAILED;
    }
    for (i = 0; i < c->nm; ++i) {
        if ((mode[i] != EXCAVATOR_RT_R(0.0)) && (excavator_rt_sign(at->signature[i]) != mode[i])) {
            return EXCAVATOR_RT_GN_FAILED;
        }
    }
    clamped = false;
    for (i = 0; i < c->nx; ++i) {
        excavator_rt_real_t lo = c->lower[i], hi = c->upper[i];
        if (x[i] >= lo && x[i] <= hi) {
            continue;
        }
        if (x[i] < lo - EXCAVATOR_RT_LIMIT_SLACK * (EXCAVATOR_RT_R(1.0) + excavator_rt_abs(lo)) ||
            x[i] > hi + EXCAVATOR_RT_LIMIT_SLACK * (EXCAVATOR_RT_R(1.0) + excavator_rt_abs(hi))) {
            return EXCAVATOR_RT_GN_FAILED;
        }
        x[i] = x[i] < lo ? lo : hi;
        clamped = true;
    }
    if (clamped) {
        ++steps;
        excavator_rt_evaluate(c, x, fixed, at);
        if (!(at->norm <= c->tolerance)) {
            return EXCAVATOR_RT_GN_FAILED;
        }
    }
    excavator_rt_signs(c, at, signs);
    if ((slope != NULL) && (kept_slope != NULL) && (steps == 0)) {
        excavator_rt_copy(kept_slope, slope, c->nx * c->nf);
    } else if (slope != NULL) {
        excavator_rt_slope(c, at, slope);
    } else {
        /* no slope asked for */
    }
    return steps == 0 ? EXCAVATOR_RT_GN_AT_WARM : EXCAVATOR_RT_GN_STEPPED;
}

/* Solve for fixed from warm (the solution at previous, if not NULL), keeping warm's assembly mode
 * (warm_signs: its signs where known, else NULL); on failure the change from previous is followed
 * in 2, 4, then 8 sub-steps. A excavator_rt_gauss_newton outcome. */
static int excavator_rt_follow(const excavator_rt_closure_t *c, const excavator_rt_real_t *fixed, const excavator_rt_real_t *warm,
                       const excavator_rt_real_t *warm_signs, const excavator_rt_real_t *previous, int polish,
                       excavator_rt_real_t *x, excavator_rt_real_t *signs, excavator_rt_real_t *slope)
{
    excavator_rt_real_t start[EXCAVATOR_RT_CX], partial[EXCAVATOR_RT_CX], y[EXCAVATOR_RT_CX], mode[EXCAVATOR_RT_CM];
    int ok, pieces, k, i;
    for (i = 0; i < c->nf; ++i) {
        start[i] = (previous != NULL) ? previous[i] : fixed[i];
    }
    if (warm_signs != NULL) {
        excavator_rt_copy(warm_signs, mode, c->nm);
    } else if (c->nm > 0) {
        excavator_rt_closure_at_t at;
        excavator_rt_evaluate(c, warm, start, &at);
        excavator_rt_signs(c, &at, mode);
    } else {
        /* no assembly-mode signature */
    }
    ok = excavator_rt_gauss_newton(c, fixed, warm, mode, polish, c->max_iterations, EXCAVATOR_RT_HUGE, x, signs,
                           slope, NULL);
    if (previous == NULL) {
        return ok;   /* no change to follow */
    }
    for (pieces = 2; (ok == EXCAVATOR_RT_GN_FAILED) && (pieces <= EXCAVATOR_RT_CLOSURE_MAX_PIECES); pieces *= 2) {
        excavator_rt_copy(warm, x, c->nx);
        for (k = 1; k <= pieces; ++k) {
            for (i = 0; i < c->nf; ++i) {
                partial[i] = start[i] + (fixed[i] - start[i]) * (excavator_rt_real_t)k / (excavator_rt_real_t)pieces;
            }
            ok = excavator_rt_gauss_newton(c, partial, x, mode, polish, c->max_iterations, EXCAVATOR_RT_HUGE,
                                   y, signs, slope, NULL);
            if (ok == EXCAVATOR_RT_GN_FAILED) {
                break;
            }
            excavator_rt_copy(y, x, c->nx);
        }
    }
    return ok;
}

/* The solve from warm (see excavator_rt_follow), then from the build state. */
int excavator_rt_solve(const excavator_rt_closure_t *c, const excavator_rt_real_t *fixed, const excavator_rt_real_t *warm,
               const excavator_rt_real_t *warm_signs, const excavator_rt_real_t *previous, int polish,
               excavator_rt_real_t *out, excavator_rt_real_t *signs, excavator_rt_real_t *slope)
{
    excavator_rt_real_t x[EXCAVATOR_RT_CX], found[EXCAVATOR_RT_CM];
    int ok = excavator_rt_follow(c, fixed, warm, warm_signs, previous, polish, x, found, slope);
    if ((ok == EXCAVATOR_RT_GN_FAILED) && !(excavator_rt_same(warm, c->fallback_x, c->nx) && (previous != NULL) &&
                                    excavator_rt_same(previous, c->fallback_f, c->nf))) {
        ok = excavator_rt_follow(c, fixed, c->fallback_x, NULL, c->fallback_f, polish, x, found, slope);
    }
    if (ok == EXCAVATOR_RT_GN_FAILED) {
        return EXCAVATOR_RT_ERR_NO_CLOSURE;
    }
    excavator_rt_copy(x, out, c->nx);
    if (signs != NULL) {
        excavator_rt_copy(found, signs, c->nm);
    }
    return EXCAVATOR_RT_OK;
}

int excavator_rt_closure_solve(const excavator_rt_closure_t *c, const excavator_rt_real_t *fixed, const excavator_rt_real_t *warm,
                       const excavator_rt_real_t *previous, excavator_rt_real_t *out, excavator_rt_real_t *signs,
                       excavator_rt_real_t *slope)
{
    return excavator_rt_solve(c, fixed, warm, NULL, previous, EXCAVATOR_RT_CLOSURE_POLISH, out, signs, slope);
}
