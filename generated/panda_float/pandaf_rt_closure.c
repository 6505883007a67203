/* Part of the C runtime of tripgen 0.1.0, copied for pandaf.h with its prefix. Do not edit. */
/* pandaf_rt_closure.c: the closure solve of closed chains, one side of a closure group at a time --
 * damped Gauss-Newton in one assembly mode, inside the limits, with continuation and a fallback
 * to the group's build state. tripgen.model.closure.ClosureEquation runs the same algorithm in
 * Python, operation for operation (tripgen.linalg for the step). A chain's closures and the
 * tracked solve are in pandaf_rt_closure_chain.c. */
#include <math.h>

#include "pandaf_rt_closure_internal.h"

#define PANDAF_RT_CG (PANDAF_RT_MAX_EQUATIONS > 0 ? PANDAF_RT_MAX_EQUATIONS : 1)
#define PANDAF_RT_CM (PANDAF_RT_MAX_MODE > 0 ? PANDAF_RT_MAX_MODE : 1)

/* The closure equation at one x: one kernel call gives the residual, its Jacobian (for the
 * step at any damping), the assembly-mode signature and the Jacobian in fixed (for the slope
 * d x / d fixed at a solution). */
typedef struct {
    pandaf_rt_real_t g[PANDAF_RT_CG];
    pandaf_rt_real_t jac[PANDAF_RT_CG * PANDAF_RT_CX];   /* column-major: jac[i ng + r] = dg_r / dx_i */
    pandaf_rt_real_t signature[PANDAF_RT_CM];
    pandaf_rt_real_t jac_fixed[PANDAF_RT_CG * PANDAF_RT_CX];   /* jac_fixed[k ng + r] = dg_r / dfixed_k */
    pandaf_rt_real_t norm;                     /* |g| */
} pandaf_rt_closure_at_t;

static void pandaf_rt_evaluate(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *x,
                          const pandaf_rt_real_t *fixed, pandaf_rt_closure_at_t *at)
{
    const pandaf_rt_real_t *arg[2];
    pandaf_rt_real_t *res[4];
    arg[0] = x;
    arg[1] = fixed;
    res[0] = at->g;
    res[1] = at->jac;
    res[2] = at->signature;
    res[3] = at->jac_fixed;
    pandaf_rt_call(c->system, arg, res);
    at->norm = pandaf_rt_norm(c, at->g);
}

/* J^T J of the Jacobian in x, its lower triangle (all the Cholesky factor reads), row-major. */
static void pandaf_rt_normal_matrix(const pandaf_rt_closure_t *c, const pandaf_rt_closure_at_t *at,
                               pandaf_rt_real_t *a)
{
    int nx = c->nx, ng = c->ng, i, j, r;
    for (i = 0; i < nx; ++i) {
        for (j = 0; j <= i; ++j) {
            pandaf_rt_real_t s = PANDAF_RT_R(0.0);
            for (r = 0; r < ng; ++r) {
                s += at->jac[i * ng + r] * at->jac[j * ng + r];
            }
            a[i * nx + j] = s;
        }
    }
}

/* out = J^T v for the Jacobian in x and a vector v of ng entries. */
static void pandaf_rt_transposed_times(const pandaf_rt_closure_t *c, const pandaf_rt_closure_at_t *at,
                                  const pandaf_rt_real_t *v, pandaf_rt_real_t *out)
{
    int nx = c->nx, ng = c->ng, i, r;
    for (i = 0; i < nx; ++i) {
        pandaf_rt_real_t s = PANDAF_RT_R(0.0);
        for (r = 0; r < ng; ++r) {
            s += at->jac[i * ng + r] * v[r];
        }
        out[i] = s;
    }
}

/* The signs of the assembly-mode signature at one x. */
static void pandaf_rt_signs(const pandaf_rt_closure_t *c, const pandaf_rt_closure_at_t *at, pandaf_rt_real_t *signs)
{
    int i;
    for (i = 0; i < c->nm; ++i) {
        signs[i] = pandaf_rt_sign(at->signature[i]);
    }
}

/* The damped step's candidate x - (J^T J + damping s I)^-1 J^T g, s = max(1, max diag J^T J)
 * (the damping is relative to the problem's scale); false where that system is not numerically
 * positive definite. */
static bool pandaf_rt_candidate(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *x,
                          const pandaf_rt_closure_at_t *at, pandaf_rt_real_t damping, pandaf_rt_real_t *out)
{
    pandaf_rt_real_t a[PANDAF_RT_CX * PANDAF_RT_CX], b[PANDAF_RT_CX], scale = PANDAF_RT_R(1.0);
    int nx = c->nx, i;
    pandaf_rt_normal_matrix(c, at, a);
    for (i = 0; i < nx; ++i) {
        if (a[i * nx + i] > scale) {
            scale = a[i * nx + i];
        }
    }
    for (i = 0; i < nx; ++i) {
        a[i * nx + i] += damping * scale;
    }
    pandaf_rt_transposed_times(c, at, at->g, b);
    if (!pandaf_rt_cholesky_solve(a, b, nx)) {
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
static void pandaf_rt_slope(const pandaf_rt_closure_t *c, const pandaf_rt_closure_at_t *at, pandaf_rt_real_t *slope)
{
    pandaf_rt_real_t a[PANDAF_RT_CX * PANDAF_RT_CX];
    int nx = c->nx, i, k;
    bool factored;
    pandaf_rt_normal_matrix(c, at, a);
    factored = pandaf_rt_cholesky_factor(a, nx);
    for (k = 0; k < c->nf; ++k) {
        pandaf_rt_real_t *column = slope + k * nx;
        if (!factored) {
            for (i = 0; i < nx; ++i) {
                column[i] = PANDAF_RT_R(0.0);
            }
            continue;
        }
        pandaf_rt_transposed_times(c, at, at->jac_fixed + k * c->ng, column);
        for (i = 0; i < nx; ++i) {
            column[i] = -column[i];
        }
        pandaf_rt_cholesky_substitute(a, column, nx);
    }
}

/* Damped Gauss-Newton from warm, at most max_iterations iterations; PANDAF_RT_GN_STEPPED if it
 * reaches the tolerance in the assembly mode 'mode' (signs; 0 entries are not checked) inside the
 * limits (clamped onto them within the slack), PANDAF_RT_GN_AT_WARM if warm was such a solution
 * already (no step, no clamp), else PANDAF_RT_GN_FAILED. signs receives the signature's signs at the
 * solution, and slope (if not NULL) its slope -- or, where warm was a solution already and
 * kept_slope is given, kept_slope (a predictor's slope that predicted well enough is kept: a
 * control loop then pays one evaluation per solve). A step to farther than sqrt(radius2) from
 * warm fails it at once (the tracked solve's bound: PANDAF_RT_HUGE for every other solve). Python's
 * gauss_newton is this loop (kept_slope and radius2 serve the C's tracking only). */
int pandaf_rt_gauss_newton(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *fixed, const pandaf_rt_real_t *warm,
                      const pandaf_rt_real_t *mode, int polish, int max_iterations, pandaf_rt_real_t radius2,
                      pandaf_rt_real_t *x, pandaf_rt_real_t *signs, pandaf_rt_real_t *slope,
                      const pandaf_rt_real_t *kept_slope)
{
    pandaf_rt_closure_at_t evaluations[2];
    pandaf_rt_closure_at_t *at = &evaluations[0], *next = &evaluations[1], *spare;
    pandaf_rt_real_t damping = PANDAF_RT_CLOSURE_DAMPING_START, candidate[PANDAF_RT_CX];
    int iteration, i, steps = 0;
    bool clamped, accepted, outside = false;
    pandaf_rt_copy(warm, x, c->nx);
    pandaf_rt_evaluate(c, x, fixed, at);
    for (iteration = 1; iteration <= max_iterations; ++iteration) {
        if (at->norm <= c->tolerance) {
            if ((polish == 0) || (at->norm == PANDAF_RT_R(0.0))) {
                break;
            }
            --polish;
        }
        accepted = false;
        if (pandaf_rt_candidate(c, x, at, damping, candidate)) {
            pandaf_rt_evaluate(c, candidate, fixed, next);
            accepted = (isfinite(next->norm) != 0) && (next->norm < at->norm);
        }
        if (accepted && (radius2 < PANDAF_RT_HUGE) &&
            !(pandaf_rt_distance2(candidate, warm, c->nx) <= radius2)) {
            outside = true;
            break;
        }
        if (accepted) {
            ++steps;
            pandaf_rt_copy(candidate, x, c->nx);
            spare = at;
            at = next;
            next = spare;
            damping = damping * PANDAF_RT_CLOSURE_DAMPING_DOWN > PANDAF_RT_CLOSURE_DAMPING_MIN
                ? damping * PANDAF_RT_CLOSURE_DAMPING_DOWN : PANDAF_RT_CLOSURE_DAMPING_MIN;
        } else if (at->norm <= c->tolerance) {
            break;
        } else {
            damping = damping * PANDAF_RT_CLOSURE_DAMPING_UP < PANDAF_RT_CLOSURE_DAMPING_MAX
                ? damping * PANDAF_RT_CLOSURE_DAMPING_UP : PANDAF_RT_CLOSURE_DAMPING_MAX;
        }
    }
    if (outside || !(at->norm <= c->tolerance) || !pandaf_rt_all_finite(x, c->nx)) {
        return PANDAF_RT_GN_FAILED;
    }
    for (i = 0; i < c->nm; ++i) {
        if ((mode[i] != PANDAF_RT_R(0.0)) && (pandaf_rt_sign(at->signature[i]) != mode[i])) {
            return PANDAF_RT_GN_FAILED;
        }
    }
    clamped = false;
    for (i = 0; i < c->nx; ++i) {
        pandaf_rt_real_t lo = c->lower[i], hi = c->upper[i];
        if (x[i] >= lo && x[i] <= hi) {
            continue;
        }
        if (x[i] < lo - PANDAF_RT_LIMIT_SLACK * (PANDAF_RT_R(1.0) + pandaf_rt_abs(lo)) ||
            x[i] > hi + PANDAF_RT_LIMIT_SLACK * (PANDAF_RT_R(1.0) + pandaf_rt_abs(hi))) {
            return PANDAF_RT_GN_FAILED;
        }
        x[i] = x[i] < lo ? lo : hi;
        clamped = true;
    }
    if (clamped) {
        ++steps;
        pandaf_rt_evaluate(c, x, fixed, at);
        if (!(at->norm <= c->tolerance)) {
            return PANDAF_RT_GN_FAILED;
        }
    }
    pandaf_rt_signs(c, at, signs);
    if ((slope != NULL) && (kept_slope != NULL) && (steps == 0)) {
        pandaf_rt_copy(kept_slope, slope, c->nx * c->nf);
    } else if (slope != NULL) {
        pandaf_rt_slope(c, at, slope);
    } else {
        /* no slope asked for */
    }
    return steps == 0 ? PANDAF_RT_GN_AT_WARM : PANDAF_RT_GN_STEPPED;
}

/* Solve for fixed from warm (the solution at previous, if not NULL), keeping warm's assembly mode
 * (warm_signs: its signs where known, else NULL); on failure the change from previous is followed
 * in 2, 4, then 8 sub-steps. A pandaf_rt_gauss_newton outcome. */
static int pandaf_rt_follow(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *fixed, const pandaf_rt_real_t *warm,
                       const pandaf_rt_real_t *warm_signs, const pandaf_rt_real_t *previous, int polish,
                       pandaf_rt_real_t *x, pandaf_rt_real_t *signs, pandaf_rt_real_t *slope)
{
    pandaf_rt_real_t start[PANDAF_RT_CX], partial[PANDAF_RT_CX], y[PANDAF_RT_CX], mode[PANDAF_RT_CM];
    int ok, pieces, k, i;
    for (i = 0; i < c->nf; ++i) {
        start[i] = (previous != NULL) ? previous[i] : fixed[i];
    }
    if (warm_signs != NULL) {
        pandaf_rt_copy(warm_signs, mode, c->nm);
    } else if (c->nm > 0) {
        pandaf_rt_closure_at_t at;
        pandaf_rt_evaluate(c, warm, start, &at);
        pandaf_rt_signs(c, &at, mode);
    } else {
        /* no assembly-mode signature */
    }
    ok = pandaf_rt_gauss_newton(c, fixed, warm, mode, polish, c->max_iterations, PANDAF_RT_HUGE, x, signs,
                           slope, NULL);
    if (previous == NULL) {
        return ok;   /* no change to follow */
    }
    for (pieces = 2; (ok == PANDAF_RT_GN_FAILED) && (pieces <= PANDAF_RT_CLOSURE_MAX_PIECES); pieces *= 2) {
        pandaf_rt_copy(warm, x, c->nx);
        for (k = 1; k <= pieces; ++k) {
            for (i = 0; i < c->nf; ++i) {
                partial[i] = start[i] + (fixed[i] - start[i]) * (pandaf_rt_real_t)k / (pandaf_rt_real_t)pieces;
            }
            ok = pandaf_rt_gauss_newton(c, partial, x, mode, polish, c->max_iterations, PANDAF_RT_HUGE,
                                   y, signs, slope, NULL);
            if (ok == PANDAF_RT_GN_FAILED) {
                break;
            }
            pandaf_rt_copy(y, x, c->nx);
        }
    }
    return ok;
}

/* The solve from warm (see pandaf_rt_follow), then from the build state. */
int pandaf_rt_solve(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *fixed, const pandaf_rt_real_t *warm,
               const pandaf_rt_real_t *warm_signs, const pandaf_rt_real_t *previous, int polish,
               pandaf_rt_real_t *out, pandaf_rt_real_t *signs, pandaf_rt_real_t *slope)
{
    pandaf_rt_real_t x[PANDAF_RT_CX], found[PANDAF_RT_CM];
    int ok = pandaf_rt_follow(c, fixed, warm, warm_signs, previous, polish, x, found, slope);
    if ((ok == PANDAF_RT_GN_FAILED) && !(pandaf_rt_same(warm, c->fallback_x, c->nx) && (previous != NULL) &&
                                    pandaf_rt_same(previous, c->fallback_f, c->nf))) {
        ok = pandaf_rt_follow(c, fixed, c->fallback_x, NULL, c->fallback_f, polish, x, found, slope);
    }
    if (ok == PANDAF_RT_GN_FAILED) {
        return PANDAF_RT_ERR_NO_CLOSURE;
    }
    pandaf_rt_copy(x, out, c->nx);
    if (signs != NULL) {
        pandaf_rt_copy(found, signs, c->nm);
    }
    return PANDAF_RT_OK;
}

int pandaf_rt_closure_solve(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *fixed, const pandaf_rt_real_t *warm,
                       const pandaf_rt_real_t *previous, pandaf_rt_real_t *out, pandaf_rt_real_t *signs,
                       pandaf_rt_real_t *slope)
{
    return pandaf_rt_solve(c, fixed, warm, NULL, previous, PANDAF_RT_CLOSURE_POLISH, out, signs, slope);
}
