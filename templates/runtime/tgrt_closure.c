/* tgrt_closure.c: the closure solve of closed chains, one side of a closure group at a time --
 * damped Gauss-Newton in one assembly mode, inside the limits, with continuation and a fallback
 * to the group's build state. tripgen.model.closure.ClosureEquation runs the same algorithm in
 * Python, operation for operation (tripgen.linalg for the step). A chain's closures and the
 * tracked solve are in tgrt_closure_chain.c. */
#include <math.h>

#include "tgrt_closure_internal.h"

#define TGRT_CG (TGRT_MAX_EQUATIONS > 0 ? TGRT_MAX_EQUATIONS : 1)
#define TGRT_CM (TGRT_MAX_MODE > 0 ? TGRT_MAX_MODE : 1)

/* The closure equation at one x: one kernel call gives the residual, its Jacobian (for the
 * step at any damping), the assembly-mode signature and the Jacobian in fixed (for the slope
 * d x / d fixed at a solution). */
typedef struct {
    tgrt_real_t g[TGRT_CG];
    tgrt_real_t jac[TGRT_CG * TGRT_CX];   /* column-major: jac[i ng + r] = dg_r / dx_i */
    tgrt_real_t signature[TGRT_CM];
    tgrt_real_t jac_fixed[TGRT_CG * TGRT_CX];   /* jac_fixed[k ng + r] = dg_r / dfixed_k */
    tgrt_real_t norm;                     /* |g| */
} tgrt_closure_at_t;

static void tgrt_evaluate(const tgrt_closure_t *c, const tgrt_real_t *x,
                          const tgrt_real_t *fixed, tgrt_closure_at_t *at)
{
    const tgrt_real_t *arg[2];
    tgrt_real_t *res[4];
    arg[0] = x;
    arg[1] = fixed;
    res[0] = at->g;
    res[1] = at->jac;
    res[2] = at->signature;
    res[3] = at->jac_fixed;
    tgrt_call(c->system, arg, res);
    at->norm = tgrt_norm(c, at->g);
}

/* J^T J of the Jacobian in x, its lower triangle (all the Cholesky factor reads), row-major. */
static void tgrt_normal_matrix(const tgrt_closure_t *c, const tgrt_closure_at_t *at,
                               tgrt_real_t *a)
{
    int nx = c->nx, ng = c->ng, i, j, r;
    for (i = 0; i < nx; ++i) {
        for (j = 0; j <= i; ++j) {
            tgrt_real_t s = TGRT_R(0.0);
            for (r = 0; r < ng; ++r) {
                s += at->jac[i * ng + r] * at->jac[j * ng + r];
            }
            a[i * nx + j] = s;
        }
    }
}

/* out = J^T v for the Jacobian in x and a vector v of ng entries. */
static void tgrt_transposed_times(const tgrt_closure_t *c, const tgrt_closure_at_t *at,
                                  const tgrt_real_t *v, tgrt_real_t *out)
{
    int nx = c->nx, ng = c->ng, i, r;
    for (i = 0; i < nx; ++i) {
        tgrt_real_t s = TGRT_R(0.0);
        for (r = 0; r < ng; ++r) {
            s += at->jac[i * ng + r] * v[r];
        }
        out[i] = s;
    }
}

/* The signs of the assembly-mode signature at one x. */
static void tgrt_signs(const tgrt_closure_t *c, const tgrt_closure_at_t *at, tgrt_real_t *signs)
{
    int i;
    for (i = 0; i < c->nm; ++i) {
        signs[i] = tgrt_sign(at->signature[i]);
    }
}

/* The damped step's candidate x - (J^T J + damping s I)^-1 J^T g, s = max(1, max diag J^T J)
 * (the damping is relative to the problem's scale); false where that system is not numerically
 * positive definite. */
static bool tgrt_candidate(const tgrt_closure_t *c, const tgrt_real_t *x,
                          const tgrt_closure_at_t *at, tgrt_real_t damping, tgrt_real_t *out)
{
    tgrt_real_t a[TGRT_CX * TGRT_CX], b[TGRT_CX], scale = TGRT_R(1.0);
    int nx = c->nx, i;
    tgrt_normal_matrix(c, at, a);
    for (i = 0; i < nx; ++i) {
        if (a[i * nx + i] > scale) {
            scale = a[i * nx + i];
        }
    }
    for (i = 0; i < nx; ++i) {
        a[i * nx + i] += damping * scale;
    }
    tgrt_transposed_times(c, at, at->g, b);
    if (!tgrt_cholesky_solve(a, b, nx)) {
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
static void tgrt_slope(const tgrt_closure_t *c, const tgrt_closure_at_t *at, tgrt_real_t *slope)
{
    tgrt_real_t a[TGRT_CX * TGRT_CX];
    int nx = c->nx, i, k;
    bool factored;
    tgrt_normal_matrix(c, at, a);
    factored = tgrt_cholesky_factor(a, nx);
    for (k = 0; k < c->nf; ++k) {
        tgrt_real_t *column = slope + k * nx;
        if (!factored) {
            for (i = 0; i < nx; ++i) {
                column[i] = TGRT_R(0.0);
            }
            continue;
        }
        tgrt_transposed_times(c, at, at->jac_fixed + k * c->ng, column);
        for (i = 0; i < nx; ++i) {
            column[i] = -column[i];
        }
        tgrt_cholesky_substitute(a, column, nx);
    }
}

/* Damped Gauss-Newton from warm, at most max_iterations iterations; TGRT_GN_STEPPED if it
 * reaches the tolerance in the assembly mode 'mode' (signs; 0 entries are not checked) inside the
 * limits (clamped onto them within the slack), TGRT_GN_AT_WARM if warm was such a solution
 * already (no step, no clamp), else TGRT_GN_FAILED. signs receives the signature's signs at the
 * solution, and slope (if not NULL) its slope -- or, where warm was a solution already and
 * kept_slope is given, kept_slope (a predictor's slope that predicted well enough is kept: a
 * control loop then pays one evaluation per solve). A step to farther than sqrt(radius2) from
 * warm fails it at once (the tracked solve's bound: TGRT_HUGE for every other solve). Python's
 * gauss_newton is this loop (kept_slope and radius2 serve the C's tracking only). */
int tgrt_gauss_newton(const tgrt_closure_t *c, const tgrt_real_t *fixed, const tgrt_real_t *warm,
                      const tgrt_real_t *mode, int polish, int max_iterations, tgrt_real_t radius2,
                      tgrt_real_t *x, tgrt_real_t *signs, tgrt_real_t *slope,
                      const tgrt_real_t *kept_slope)
{
    tgrt_closure_at_t evaluations[2];
    tgrt_closure_at_t *at = &evaluations[0], *next = &evaluations[1], *spare;
    tgrt_real_t damping = TGRT_CLOSURE_DAMPING_START, candidate[TGRT_CX];
    int iteration, i, steps = 0;
    bool clamped, accepted, outside = false;
    tgrt_copy(warm, x, c->nx);
    tgrt_evaluate(c, x, fixed, at);
    for (iteration = 1; iteration <= max_iterations; ++iteration) {
        if (at->norm <= c->tolerance) {
            if ((polish == 0) || (at->norm == TGRT_R(0.0))) {
                break;
            }
            --polish;
        }
        accepted = false;
        if (tgrt_candidate(c, x, at, damping, candidate)) {
            tgrt_evaluate(c, candidate, fixed, next);
            accepted = (isfinite(next->norm) != 0) && (next->norm < at->norm);
        }
        if (accepted && (radius2 < TGRT_HUGE) &&
            !(tgrt_distance2(candidate, warm, c->nx) <= radius2)) {
            outside = true;
            break;
        }
        if (accepted) {
            ++steps;
            tgrt_copy(candidate, x, c->nx);
            spare = at;
            at = next;
            next = spare;
            damping = damping * TGRT_CLOSURE_DAMPING_DOWN > TGRT_CLOSURE_DAMPING_MIN
                ? damping * TGRT_CLOSURE_DAMPING_DOWN : TGRT_CLOSURE_DAMPING_MIN;
        } else if (at->norm <= c->tolerance) {
            break;
        } else {
            damping = damping * TGRT_CLOSURE_DAMPING_UP < TGRT_CLOSURE_DAMPING_MAX
                ? damping * TGRT_CLOSURE_DAMPING_UP : TGRT_CLOSURE_DAMPING_MAX;
        }
    }
    if (outside || !(at->norm <= c->tolerance) || !tgrt_all_finite(x, c->nx)) {
        return TGRT_GN_FAILED;
    }
    for (i = 0; i < c->nm; ++i) {
        if ((mode[i] != TGRT_R(0.0)) && (tgrt_sign(at->signature[i]) != mode[i])) {
            return TGRT_GN_FAILED;
        }
    }
    clamped = false;
    for (i = 0; i < c->nx; ++i) {
        tgrt_real_t lo = c->lower[i], hi = c->upper[i];
        if (x[i] >= lo && x[i] <= hi) {
            continue;
        }
        if (x[i] < lo - TGRT_LIMIT_SLACK * (TGRT_R(1.0) + tgrt_abs(lo)) ||
            x[i] > hi + TGRT_LIMIT_SLACK * (TGRT_R(1.0) + tgrt_abs(hi))) {
            return TGRT_GN_FAILED;
        }
        x[i] = x[i] < lo ? lo : hi;
        clamped = true;
    }
    if (clamped) {
        ++steps;
        tgrt_evaluate(c, x, fixed, at);
        if (!(at->norm <= c->tolerance)) {
            return TGRT_GN_FAILED;
        }
    }
    tgrt_signs(c, at, signs);
    if ((slope != NULL) && (kept_slope != NULL) && (steps == 0)) {
        tgrt_copy(kept_slope, slope, c->nx * c->nf);
    } else if (slope != NULL) {
        tgrt_slope(c, at, slope);
    } else {
        /* no slope asked for */
    }
    return steps == 0 ? TGRT_GN_AT_WARM : TGRT_GN_STEPPED;
}

/* Solve for fixed from warm (the solution at previous, if not NULL), keeping warm's assembly mode
 * (warm_signs: its signs where known, else NULL); on failure the change from previous is followed
 * in 2, 4, then 8 sub-steps. A tgrt_gauss_newton outcome. */
static int tgrt_follow(const tgrt_closure_t *c, const tgrt_real_t *fixed, const tgrt_real_t *warm,
                       const tgrt_real_t *warm_signs, const tgrt_real_t *previous, int polish,
                       tgrt_real_t *x, tgrt_real_t *signs, tgrt_real_t *slope)
{
    tgrt_real_t start[TGRT_CX], partial[TGRT_CX], y[TGRT_CX], mode[TGRT_CM];
    int ok, pieces, k, i;
    for (i = 0; i < c->nf; ++i) {
        start[i] = (previous != NULL) ? previous[i] : fixed[i];
    }
    if (warm_signs != NULL) {
        tgrt_copy(warm_signs, mode, c->nm);
    } else if (c->nm > 0) {
        tgrt_closure_at_t at;
        tgrt_evaluate(c, warm, start, &at);
        tgrt_signs(c, &at, mode);
    } else {
        /* no assembly-mode signature */
    }
    ok = tgrt_gauss_newton(c, fixed, warm, mode, polish, c->max_iterations, TGRT_HUGE, x, signs,
                           slope, NULL);
    if (previous == NULL) {
        return ok;   /* no change to follow */
    }
    for (pieces = 2; (ok == TGRT_GN_FAILED) && (pieces <= TGRT_CLOSURE_MAX_PIECES); pieces *= 2) {
        tgrt_copy(warm, x, c->nx);
        for (k = 1; k <= pieces; ++k) {
            for (i = 0; i < c->nf; ++i) {
                partial[i] = start[i] + (fixed[i] - start[i]) * (tgrt_real_t)k / (tgrt_real_t)pieces;
            }
            ok = tgrt_gauss_newton(c, partial, x, mode, polish, c->max_iterations, TGRT_HUGE,
                                   y, signs, slope, NULL);
            if (ok == TGRT_GN_FAILED) {
                break;
            }
            tgrt_copy(y, x, c->nx);
        }
    }
    return ok;
}

/* The solve from warm (see tgrt_follow), then from the build state. */
int tgrt_solve(const tgrt_closure_t *c, const tgrt_real_t *fixed, const tgrt_real_t *warm,
               const tgrt_real_t *warm_signs, const tgrt_real_t *previous, int polish,
               tgrt_real_t *out, tgrt_real_t *signs, tgrt_real_t *slope)
{
    tgrt_real_t x[TGRT_CX], found[TGRT_CM];
    int ok = tgrt_follow(c, fixed, warm, warm_signs, previous, polish, x, found, slope);
    if ((ok == TGRT_GN_FAILED) && !(tgrt_same(warm, c->fallback_x, c->nx) && (previous != NULL) &&
                                    tgrt_same(previous, c->fallback_f, c->nf))) {
        ok = tgrt_follow(c, fixed, c->fallback_x, NULL, c->fallback_f, polish, x, found, slope);
    }
    if (ok == TGRT_GN_FAILED) {
        return TGRT_ERR_NO_CLOSURE;
    }
    tgrt_copy(x, out, c->nx);
    if (signs != NULL) {
        tgrt_copy(found, signs, c->nm);
    }
    return TGRT_OK;
}

int tgrt_closure_solve(const tgrt_closure_t *c, const tgrt_real_t *fixed, const tgrt_real_t *warm,
                       const tgrt_real_t *previous, tgrt_real_t *out, tgrt_real_t *signs,
                       tgrt_real_t *slope)
{
    return tgrt_solve(c, fixed, warm, NULL, previous, TGRT_CLOSURE_POLISH, out, signs, slope);
}
