/* Part of the C runtime of tripgen 0.1.0, copied for ur5f.h with its prefix. Do not edit. */
/* ur5f_rt_closure.c: the closure solve of closed chains, one side of a closure group at a time --
 * damped Gauss-Newton in one assembly mode, inside the limits, with continuation and a fallback
 * to the group's build state. tripgen.model.closure.ClosureEquation runs the same algorithm in
 * Python, operation for operation (tripgen.linalg for the step). A chain's closures and the
 * tracked solve are in ur5f_rt_closure_chain.c. */
#include <math.h>

#include "ur5f_rt_closure_internal.h"

#define UR5F_RT_CG (UR5F_RT_MAX_EQUATIONS > 0 ? UR5F_RT_MAX_EQUATIONS : 1)
#define UR5F_RT_CM (UR5F_RT_MAX_MODE > 0 ? UR5F_RT_MAX_MODE : 1)

/* The closure equation at one x: one kernel call gives the residual, its Jacobian (for the
 * step at any damping), the assembly-mode signature and the Jacobian in fixed (for the slope
 * d x / d fixed at a solution). */
typedef struct {
    ur5f_rt_real_t g[UR5F_RT_CG];
    ur5f_rt_real_t jac[UR5F_RT_CG * UR5F_RT_CX];   /* column-major: jac[i ng + r] = dg_r / dx_i */
    ur5f_rt_real_t signature[UR5F_RT_CM];
    ur5f_rt_real_t jac_fixed[UR5F_RT_CG * UR5F_RT_CX];   /* jac_fixed[k ng + r] = dg_r / dfixed_k */
    ur5f_rt_real_t norm;                     /* |g| */
} ur5f_rt_closure_at_t;

static void ur5f_rt_evaluate(const ur5f_rt_closure_t *c, const ur5f_rt_real_t *x,
                          const ur5f_rt_real_t *fixed, ur5f_rt_closure_at_t *at)
{
    const ur5f_rt_real_t *arg[2];
    ur5f_rt_real_t *res[4];
    arg[0] = x;
    arg[1] = fixed;
    res[0] = at->g;
    res[1] = at->jac;
    res[2] = at->signature;
    res[3] = at->jac_fixed;
    ur5f_rt_call(c->system, arg, res);
    at->norm = ur5f_rt_norm(c, at->g);
}

/* J^T J of the Jacobian in x, its lower triangle (all the Cholesky factor reads), row-major. */
static void ur5f_rt_normal_matrix(const ur5f_rt_closure_t *c, const ur5f_rt_closure_at_t *at,
                               ur5f_rt_real_t *a)
{
    int nx = c->nx, ng = c->ng, i, j, r;
    for (i = 0; i < nx; ++i) {
        for (j = 0; j <= i; ++j) {
            ur5f_rt_real_t s = UR5F_RT_R(0.0);
            for (r = 0; r < ng; ++r) {
                s += at->jac[i * ng + r] * at->jac[j * ng + r];
            }
            a[i * nx + j] = s;
        }
    }
}

/* out = J^T v for the Jacobian in x and a vector v of ng entries. */
static void ur5f_rt_transposed_times(const ur5f_rt_closure_t *c, const ur5f_rt_closure_at_t *at,
                                  const ur5f_rt_real_t *v, ur5f_rt_real_t *out)
{
    int nx = c->nx, ng = c->ng, i, r;
    for (i = 0; i < nx; ++i) {
        ur5f_rt_real_t s = UR5F_RT_R(0.0);
        for (r = 0; r < ng; ++r) {
            s += at->jac[i * ng + r] * v[r];
        }
        out[i] = s;
    }
}

/* The signs of the assembly-mode signature at one x. */
static void ur5f_rt_signs(const ur5f_rt_closure_t *c, const ur5f_rt_closure_at_t *at, ur5f_rt_real_t *signs)
{
    int i;
    for (i = 0; i < c->nm; ++i) {
        signs[i] = ur5f_rt_sign(at->signature[i]);
    }
}

/* The damped step's candidate x - (J^T J + damping s I)^-1 J^T g, s = max(1, max diag J^T J)
 * (the damping is relative to the problem's scale); false where that system is not numerically
 * positive definite. */
static bool ur5f_rt_candidate(const ur5f_rt_closure_t *c, const ur5f_rt_real_t *x,
                          const ur5f_rt_closure_at_t *at, ur5f_rt_real_t damping, ur5f_rt_real_t *out)
{
    ur5f_rt_real_t a[UR5F_RT_CX * UR5F_RT_CX], b[UR5F_RT_CX], scale = UR5F_RT_R(1.0);
    int nx = c->nx, i;
    ur5f_rt_normal_matrix(c, at, a);
    for (i = 0; i < nx; ++i) {
        if (a[i * nx + i] > scale) {
            scale = a[i * nx + i];
        }
    }
    for (i = 0; i < nx; ++i) {
        a[i * nx + i] += damping * scale;
    }
    ur5f_rt_transposed_times(c, at, at->g, b);
    if (!ur5f_rt_cholesky_solve(a, b, nx)) {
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
static void ur5f_rt_slope(const ur5f_rt_closure_t *c, const ur5f_rt_closure_at_t *at, ur5f_rt_real_t *slope)
{
    ur5f_rt_real_t a[UR5F_RT_CX * UR5F_RT_CX];
    int nx = c->nx, i, k;
    bool factored;
    ur5f_rt_normal_matrix(c, at, a);
    factored = ur5f_rt_cholesky_factor(a, nx);
    for (k = 0; k < c->nf; ++k) {
        ur5f_rt_real_t *column = slope + k * nx;
        if (!factored) {
            for (i = 0; i < nx; ++i) {
                column[i] = UR5F_RT_R(0.0);
            }
            continue;
        }
        ur5f_rt_transposed_times(c, at, at->jac_fixed + k * c->ng, column);
        for (i = 0; i < nx; ++i) {
            column[i] = -column[i];
        }
        ur5f_rt_cholesky_substitute(a, column, nx);
    }
}

/* Damped Gauss-Newton from warm, at most max_iterations iterations; UR5F_RT_GN_STEPPED if it
 * reaches the tolerance in the assembly mode 'mode' (signs; 0 entries are not checked) inside the
 * limits (clamped onto them within the slack), UR5F_RT_GN_AT_WARM if warm was such a solution
 * already (no step, no clamp), else UR5F_RT_GN_FAILED. signs receives the signature's signs at the
 * solution, and slope (if not NULL) its slope -- or, where warm was a solution already and
 * kept_slope is given, kept_slope (a predictor's slope that predicted well enough is kept: a
 * control loop then pays one evaluation per solve). A step to farther than sqrt(radius2) from
 * warm fails it at once (the tracked solve's bound: UR5F_RT_HUGE for every other solve). Python's
 * gauss_newton is this loop (kept_slope and radius2 serve the C's tracking only). */
int ur5f_rt_gauss_newton(const ur5f_rt_closure_t *c, const ur5f_rt_real_t *fixed, const ur5f_rt_real_t *warm,
                      const ur5f_rt_real_t *mode, int polish, int max_iterations, ur5f_rt_real_t radius2,
                      ur5f_rt_real_t *x, ur5f_rt_real_t *signs, ur5f_rt_real_t *slope,
                      const ur5f_rt_real_t *kept_slope)
{
    ur5f_rt_closure_at_t evaluations[2];
    ur5f_rt_closure_at_t *at = &evaluations[0], *next = &evaluations[1], *spare;
    ur5f_rt_real_t damping = UR5F_RT_CLOSURE_DAMPING_START, candidate[UR5F_RT_CX];
    int iteration, i, steps = 0;
    bool clamped, accepted, outside = false;
    ur5f_rt_copy(warm, x, c->nx);
    ur5f_rt_evaluate(c, x, fixed, at);
    for (iteration = 1; iteration <= max_iterations; ++iteration) {
        if (at->norm <= c->tolerance) {
            if ((polish == 0) || (at->norm == UR5F_RT_R(0.0))) {
                break;
            }
            --polish;
        }
        accepted = false;
        if (ur5f_rt_candidate(c, x, at, damping, candidate)) {
            ur5f_rt_evaluate(c, candidate, fixed, next);
            accepted = (isfinite(next->norm) != 0) && (next->norm < at->norm);
        }
        if (accepted && (radius2 < UR5F_RT_HUGE) &&
            !(ur5f_rt_distance2(candidate, warm, c->nx) <= radius2)) {
            outside = true;
            break;
        }
        if (accepted) {
            ++steps;
            ur5f_rt_copy(candidate, x, c->nx);
            spare = at;
            at = next;
            next = spare;
            damping = damping * UR5F_RT_CLOSURE_DAMPING_DOWN > UR5F_RT_CLOSURE_DAMPING_MIN
                ? damping * UR5F_RT_CLOSURE_DAMPING_DOWN : UR5F_RT_CLOSURE_DAMPING_MIN;
        } else if (at->norm <= c->tolerance) {
            break;
        } else {
            damping = damping * UR5F_RT_CLOSURE_DAMPING_UP < UR5F_RT_CLOSURE_DAMPING_MAX
                ? damping * UR5F_RT_CLOSURE_DAMPING_UP : UR5F_RT_CLOSURE_DAMPING_MAX;
        }
    }
    if (outside || !(at->norm <= c->tolerance) || !ur5f_rt_all_finite(x, c->nx)) {
        return UR5F_RT_GN_FAILED;
    }
    for (i = 0; i < c->nm; ++i) {
        if ((mode[i] != UR5F_RT_R(0.0)) && (ur5f_rt_sign(at->signature[i]) != mode[i])) {
            return UR5F_RT_GN_FAILED;
        }
    }
    clamped = false;
    for (i = 0; i < c->nx; ++i) {
        ur5f_rt_real_t lo = c->lower[i], hi = c->upper[i];
        if (x[i] >= lo && x[i] <= hi) {
            continue;
        }
        if (x[i] < lo - UR5F_RT_LIMIT_SLACK * (UR5F_RT_R(1.0) + ur5f_rt_abs(lo)) ||
            x[i] > hi + UR5F_RT_LIMIT_SLACK * (UR5F_RT_R(1.0) + ur5f_rt_abs(hi))) {
            return UR5F_RT_GN_FAILED;
        }
        x[i] = x[i] < lo ? lo : hi;
        clamped = true;
    }
    if (clamped) {
        ++steps;
        ur5f_rt_evaluate(c, x, fixed, at);
        if (!(at->norm <= c->tolerance)) {
            return UR5F_RT_GN_FAILED;
        }
    }
    ur5f_rt_signs(c, at, signs);
    if ((slope != NULL) && (kept_slope != NULL) && (steps == 0)) {
        ur5f_rt_copy(kept_slope, slope, c->nx * c->nf);
    } else if (slope != NULL) {
        ur5f_rt_slope(c, at, slope);
    } else {
        /* no slope asked for */
    }
    return steps == 0 ? UR5F_RT_GN_AT_WARM : UR5F_RT_GN_STEPPED;
}

/* Solve for fixed from warm (the solution at previous, if not NULL), keeping warm's assembly mode
 * (warm_signs: its signs where known, else NULL); on failure the change from previous is followed
 * in 2, 4, then 8 sub-steps. A ur5f_rt_gauss_newton outcome. */
static int ur5f_rt_follow(const ur5f_rt_closure_t *c, const ur5f_rt_real_t *fixed, const ur5f_rt_real_t *warm,
                       const ur5f_rt_real_t *warm_signs, const ur5f_rt_real_t *previous, int polish,
                       ur5f_rt_real_t *x, ur5f_rt_real_t *signs, ur5f_rt_real_t *slope)
{
    ur5f_rt_real_t start[UR5F_RT_CX], partial[UR5F_RT_CX], y[UR5F_RT_CX], mode[UR5F_RT_CM];
    int ok, pieces, k, i;
    for (i = 0; i < c->nf; ++i) {
        start[i] = (previous != NULL) ? previous[i] : fixed[i];
    }
    if (warm_signs != NULL) {
        ur5f_rt_copy(warm_signs, mode, c->nm);
    } else if (c->nm > 0) {
        ur5f_rt_closure_at_t at;
        ur5f_rt_evaluate(c, warm, start, &at);
        ur5f_rt_signs(c, &at, mode);
    } else {
        /* no assembly-mode signature */
    }
    ok = ur5f_rt_gauss_newton(c, fixed, warm, mode, polish, c->max_iterations, UR5F_RT_HUGE, x, signs,
                           slope, NULL);
    if (previous == NULL) {
        return ok;   /* no change to follow */
    }
    for (pieces = 2; (ok == UR5F_RT_GN_FAILED) && (pieces <= UR5F_RT_CLOSURE_MAX_PIECES); pieces *= 2) {
        ur5f_rt_copy(warm, x, c->nx);
        for (k = 1; k <= pieces; ++k) {
            for (i = 0; i < c->nf; ++i) {
                partial[i] = start[i] + (fixed[i] - start[i]) * (ur5f_rt_real_t)k / (ur5f_rt_real_t)pieces;
            }
            ok = ur5f_rt_gauss_newton(c, partial, x, mode, polish, c->max_iterations, UR5F_RT_HUGE,
                                   y, signs, slope, NULL);
            if (ok == UR5F_RT_GN_FAILED) {
                break;
            }
            ur5f_rt_copy(y, x, c->nx);
        }
    }
    return ok;
}

/* The solve from warm (see ur5f_rt_follow), then from the build state. */
int ur5f_rt_solve(const ur5f_rt_closure_t *c, const ur5f_rt_real_t *fixed, const ur5f_rt_real_t *warm,
               const ur5f_rt_real_t *warm_signs, const ur5f_rt_real_t *previous, int polish,
               ur5f_rt_real_t *out, ur5f_rt_real_t *signs, ur5f_rt_real_t *slope)
{
    ur5f_rt_real_t x[UR5F_RT_CX], found[UR5F_RT_CM];
    int ok = ur5f_rt_follow(c, fixed, warm, warm_signs, previous, polish, x, found, slope);
    if ((ok == UR5F_RT_GN_FAILED) && !(ur5f_rt_same(warm, c->fallback_x, c->nx) && (previous != NULL) &&
                                    ur5f_rt_same(previous, c->fallback_f, c->nf))) {
        ok = ur5f_rt_follow(c, fixed, c->fallback_x, NULL, c->fallback_f, polish, x, found, slope);
    }
    if (ok == UR5F_RT_GN_FAILED) {
        return UR5F_RT_ERR_NO_CLOSURE;
    }
    ur5f_rt_copy(x, out, c->nx);
    if (signs != NULL) {
        ur5f_rt_copy(found, signs, c->nm);
    }
    return UR5F_RT_OK;
}

int ur5f_rt_closure_solve(const ur5f_rt_closure_t *c, const ur5f_rt_real_t *fixed, const ur5f_rt_real_t *warm,
                       const ur5f_rt_real_t *previous, ur5f_rt_real_t *out, ur5f_rt_real_t *signs,
                       ur5f_rt_real_t *slope)
{
    return ur5f_rt_solve(c, fixed, warm, NULL, previous, UR5F_RT_CLOSURE_POLISH, out, signs, slope);
}
