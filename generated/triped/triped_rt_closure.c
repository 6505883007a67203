/* Part of the C runtime of tripgen 0.1.0, copied for triped.h with its prefix. Do not edit. */
/* triped_rt_closure.c: the closure solve of closed chains -- damped Gauss-Newton in one assembly
 * mode, inside the limits, with continuation and a fallback to the group's build state.
 * tripgen.model.closure.ClosureEquation runs the same algorithm in Python, operation for
 * operation (tripgen.linalg for the step). The tracked solve (triped_rt_track_solve) and the
 * closures of a chain are C only: a tracked answer is the untracked one, which they are checked
 * against. */
#include <math.h>

#include "triped_rt.h"

#define TRIPED_RT_CX (TRIPED_RT_MAX_CLOSURE > 0 ? TRIPED_RT_MAX_CLOSURE : 1)
#define TRIPED_RT_CG (TRIPED_RT_MAX_EQUATIONS > 0 ? TRIPED_RT_MAX_EQUATIONS : 1)
#define TRIPED_RT_CM (TRIPED_RT_MAX_MODE > 0 ? TRIPED_RT_MAX_MODE : 1)
#define TRIPED_RT_CHAIN_G (TRIPED_RT_MAX_CHAIN_EQUATIONS > 0 ? TRIPED_RT_MAX_CHAIN_EQUATIONS : 1)

/* the outcomes of a Gauss-Newton solve (triped_rt_gauss_newton) */
#define TRIPED_RT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define TRIPED_RT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define TRIPED_RT_GN_AT_WARM 2                /* warm was a solution already */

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

static triped_rt_real_t triped_rt_sign(triped_rt_real_t x)
{
    return x > TRIPED_RT_R(0.0) ? TRIPED_RT_R(1.0) : (x < TRIPED_RT_R(0.0) ? TRIPED_RT_R(-1.0) : TRIPED_RT_R(0.0));
}

static bool triped_rt_same(const triped_rt_real_t *a, const triped_rt_real_t *b, int n)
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
static triped_rt_real_t triped_rt_norm(const triped_rt_closure_t *c, const triped_rt_real_t *g)
{
    triped_rt_real_t sum = TRIPED_RT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return TRIPED_RT_SQRT(sum);
}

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

/* |a - b|^2 of two vectors of n entries */
static triped_rt_real_t triped_rt_distance2(const triped_rt_real_t *a, const triped_rt_real_t *b, int n)
{
    triped_rt_real_t sum = TRIPED_RT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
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
static int triped_rt_gauss_newton(const triped_rt_closure_t *c, const triped_rt_real_t *fixed,
                             const triped_rt_real_t *warm, const triped_rt_real_t *mode, int polish,
                             int max_iterations, triped_rt_real_t radius2, triped_rt_real_t *x,
                             triped_rt_real_t *signs, triped_rt_real_t *slope, const triped_rt_real_t *kept_slope)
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

/* true if x, where the residual is g and the signature 'signature', closes the equation as it is:
 * |g| within the tolerance, the signature's signs those of mode, inside the limits -- where
 * Gauss-Newton from x would stop without a step, a clamp or a new sign. */
static bool triped_rt_accepts(const triped_rt_closure_t *c, const triped_rt_real_t *x, const triped_rt_real_t *g,
                         const triped_rt_real_t *signature, const triped_rt_real_t *mode)
{
    int i;
    if (!(triped_rt_norm(c, g) <= c->tolerance)) {
        return false;
    }
    for (i = 0; i < c->nm; ++i) {
        if (triped_rt_sign(signature[i]) != mode[i]) {
            return false;
        }
    }
    for (i = 0; i < c->nx; ++i) {
        if (!((isfinite(x[i]) != 0) && (x[i] >= c->lower[i]) && (x[i] <= c->upper[i]))) {
            return false;
        }
    }
    return true;
}

/* The first-order prediction at fixed of the solution warm at previous whose slope d x / d fixed
 * (nx nf, column-major) is 'slope'. */
static void triped_rt_predict(const triped_rt_closure_t *c, const triped_rt_real_t *warm,
                         const triped_rt_real_t *slope, const triped_rt_real_t *fixed,
                         const triped_rt_real_t *previous, triped_rt_real_t *x)
{
    int i, k;
    triped_rt_copy(warm, x, c->nx);
    for (k = 0; k < c->nf; ++k) {
        triped_rt_real_t change = fixed[k] - previous[k];
        for (i = 0; i < c->nx; ++i) {
            x[i] += slope[k * c->nx + i] * change;
        }
    }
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
static int triped_rt_solve(const triped_rt_closure_t *c, const triped_rt_real_t *fixed, const triped_rt_real_t *warm,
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

/* The tracked solve: true and in out, signs and slope the solution at fixed on the branch of
 * the anchor, a solution at anchor_fixed with the signs anchor_signs and the slope anchor_slope
 * (NULL: not known, found there first); or false: then only the untracked solve knows the
 * answer.
 *
 * The assembly-mode signs do not tell the mechanism's branches apart: other solutions with the
 * same signs exist (the TriPed's gimbal tipped over), and Gauss-Newton from a start far from
 * the branch may land on one. So the answer is taken only where it follows from the anchor as a
 * continuation does: Gauss-Newton from the first-order prediction anchor + slope (fixed -
 * anchor_fixed), at most TRIPED_RT_CLOSURE_TRACK_STEPS iterations, no polishing, and where it took
 * steps, the prediction right to TRIPED_RT_CLOSURE_TRACK_ACCURACY of the move it predicted (no
 * iterate farther), and the answer's own slope pointing back to the anchor as closely (a smooth
 * branch between the two does both; a solution of another branch met by chance does not). A
 * control loop's step passes with one evaluation (the prediction closes as it is) or a Newton
 * step or two; a large jump does not -- mostly after its first step -- and costs the untracked
 * solve. *at_prediction: true where the prediction closed as it is (its slope is then kept in
 * slope). */
static bool triped_rt_track_solve(const triped_rt_closure_t *c, const triped_rt_real_t *fixed,
                             const triped_rt_real_t *anchor, const triped_rt_real_t *anchor_fixed,
                             const triped_rt_real_t *anchor_signs, const triped_rt_real_t *anchor_slope,
                             triped_rt_real_t *out, triped_rt_real_t *signs, triped_rt_real_t *slope,
                             bool *at_prediction)
{
    /* few locals: the caller's frame holds them also where it solves untracked; out, signs and
     * slope hold intermediate values (an untracked solve overwrites them after a false) */
    triped_rt_real_t predicted[TRIPED_RT_CX], allowed2 = TRIPED_RT_R(0.0);
    const triped_rt_real_t *s = anchor_slope;
    int ok = TRIPED_RT_GN_AT_WARM;
    *at_prediction = false;
    if (s == NULL) {
        /* the slope at the anchor (no iteration: the anchor is a solution, else none) */
        ok = triped_rt_gauss_newton(c, anchor_fixed, anchor, anchor_signs, 0, 0, TRIPED_RT_HUGE, out,
                               signs, slope, NULL);
        s = slope;
    }
    if (ok != TRIPED_RT_GN_FAILED) {
        triped_rt_predict(c, anchor, s, fixed, anchor_fixed, predicted);
        allowed2 = TRIPED_RT_CLOSURE_TRACK_ACCURACY * TRIPED_RT_CLOSURE_TRACK_ACCURACY *
                   triped_rt_distance2(predicted, anchor, c->nx);
        ok = triped_rt_gauss_newton(c, fixed, predicted, anchor_signs, 0, TRIPED_RT_CLOSURE_TRACK_STEPS,
                               allowed2, out, signs, slope, s);
        *at_prediction = (ok == TRIPED_RT_GN_AT_WARM);
        if ((ok == TRIPED_RT_GN_STEPPED) && !(triped_rt_distance2(out, predicted, c->nx) <= allowed2)) {
            ok = TRIPED_RT_GN_FAILED;
        }
    }
    if (ok == TRIPED_RT_GN_STEPPED) {
        triped_rt_predict(c, out, slope, anchor_fixed, fixed, predicted);   /* back to the anchor */
        if (!(triped_rt_distance2(predicted, anchor, c->nx) <= allowed2)) {
            ok = TRIPED_RT_GN_FAILED;
        }
    }
    return ok != TRIPED_RT_GN_FAILED;
}

int triped_rt_closure_solve(const triped_rt_closure_t *c, const triped_rt_real_t *fixed, const triped_rt_real_t *warm,
                       const triped_rt_real_t *previous, triped_rt_real_t *out, triped_rt_real_t *signs,
                       triped_rt_real_t *slope)
{
    return triped_rt_solve(c, fixed, warm, NULL, previous, TRIPED_RT_CLOSURE_POLISH, out, signs, slope);
}

/* ---- the closures of a chain ---------------------------------------------------------------- */

/* A chain's closure state (see triped_rt_chain_t): vc, then the signs, the slopes and a flag per
 * closure group; where closure use u keeps its signs, its slope and its flag. */
static int triped_rt_signs_at(const triped_rt_chain_t *c, const triped_rt_closure_use_t *use)
{
    return c->nvc + use->mode_start;
}

static int triped_rt_slope_at(const triped_rt_chain_t *c, const triped_rt_closure_use_t *use)
{
    return c->nvc + c->nmode + use->slope_start;
}

static int triped_rt_flag_at(const triped_rt_chain_t *c, int u)
{
    return c->nvc + c->nmode + c->nslope + u;
}

/* The chain's closure state (vc, then the signs) at its coordinates q: from the closure state
 * vc_warm, the solution at q_previous (chain-local vectors); each group instead from the
 * tracking state where that has it (triped_rt_track_solve) and else, or where the tracked solve
 * cannot tell, as without either: from the generation state -- so a tracked answer is the
 * untracked one. */
int triped_rt_chain_closures(const triped_rt_chain_t *c, const triped_rt_real_t *q,
                        const triped_rt_real_t *vc_warm, const triped_rt_real_t *q_previous,
                        const triped_rt_track_t *track, triped_rt_real_t *vc)
{
    int u, i;
    for (u = 0; u < c->n_closures; ++u) {
        const triped_rt_closure_use_t *use = &c->closures[u];
        const triped_rt_closure_t *side = use->virtual_side;
        triped_rt_real_t a[TRIPED_RT_VC + TRIPED_RT_N], previous[TRIPED_RT_VC + TRIPED_RT_N];
        const triped_rt_real_t *warm, *warm_signs = NULL;
        bool solved = false, at_prediction = false;
        int state = TRIPED_RT_TRACK_UNSOLVED;
        for (i = 0; i < side->nf; ++i) {
            a[i] = q[use->a_index[i]];
        }
        if (track != NULL) {
            state = track->solved[side->group];
        }
        if ((vc_warm == NULL) && (state != TRIPED_RT_TRACK_UNSOLVED)) {
            /* stops at the tolerance: no polishing steps (a control loop pays one evaluation,
             * or a Newton step or two); the slopes go into the closure state, for the next */
            for (i = 0; i < side->nf; ++i) {
                previous[i] = track->anchor_q[c->index[use->a_index[i]]];
            }
            solved = triped_rt_track_solve(side, a, &track->anchor_vc[use->robot_vc_start], previous,
                                      track->mode + use->robot_mode_start,
                                      (state >= TRIPED_RT_TRACK_SLOPED)
                                          ? (track->slope + use->robot_slope_start) : NULL,
                                      vc + use->vc_start, vc + triped_rt_signs_at(c, use),
                                      vc + triped_rt_slope_at(c, use), &at_prediction);
            /* whether predictions close: a solve at the anchor itself does not tell */
            if (solved && triped_rt_same(a, previous, side->nf)) {
                at_prediction = (state == TRIPED_RT_TRACK_PREDICTED);
            }
        }
        if (vc_warm != NULL) {
            warm = vc_warm + use->vc_start;
            warm_signs = vc_warm + triped_rt_signs_at(c, use);
            for (i = 0; i < side->nf; ++i) {
                previous[i] = q_previous[use->a_index[i]];
            }
        } else {
            warm = c->initial_vc + use->vc_start;
            for (i = 0; i < side->nf; ++i) {
                previous[i] = c->initial_q[use->a_index[i]];
            }
        }
        /* with a track the slopes go into the closure state, for the next tracked solve */
        if (!solved && (triped_rt_solve(side, a, warm, warm_signs, previous, TRIPED_RT_CLOSURE_POLISH,
                                   vc + use->vc_start, vc + triped_rt_signs_at(c, use),
                                   (track != NULL) ? (vc + triped_rt_slope_at(c, use)) : NULL) !=
                        TRIPED_RT_OK)) {
            return TRIPED_RT_ERR_NO_CLOSURE;
        }
        if (track != NULL) {
            vc[triped_rt_flag_at(c, u)] = at_prediction ? TRIPED_RT_R(1.0) : TRIPED_RT_R(0.0);
        }
    }
    return TRIPED_RT_OK;
}

/* The tracked FK's shortcut. A closed chain's fk_closing kernel returns, after the pose, each
 * closure group's residual and signature at (q, vc). Where the track holds every group with its
 * slope, and its last solve closed at its prediction (so this one likely does too; where
 * predictions need a Newton step, as at double's tolerance, the shortcut is not tried):
 * the closure state predicted from its anchors (what triped_rt_chain_closures would start from), the
 * pose there, and true if every group closes at its prediction as it is (triped_rt_accepts: what
 * triped_rt_chain_closures would then return, without a step); else false, and the caller solves. One
 * kernel call, sharing the trigonometry of the pose and the closures. */
bool triped_rt_chain_predicted_fk(const triped_rt_chain_t *c, triped_rt_eval_t fk_closing,
                             const triped_rt_real_t *q, const triped_rt_track_t *track, triped_rt_real_t *vc,
                             triped_rt_real_t pose[16])
{
    triped_rt_real_t g[TRIPED_RT_CHAIN_G], signature[TRIPED_RT_VC];
    const triped_rt_real_t *arg[2];
    triped_rt_real_t *res[3];
    int u, i, g_start;
    for (u = 0; u < c->n_closures; ++u) {
        const triped_rt_closure_use_t *use = &c->closures[u];
        const triped_rt_closure_t *side = use->virtual_side;
        triped_rt_real_t a[TRIPED_RT_CX], previous[TRIPED_RT_CX];
        if (track->solved[side->group] != TRIPED_RT_TRACK_PREDICTED) {
            return false;
        }
        for (i = 0; i < side->nf; ++i) {
            a[i] = q[use->a_index[i]];
            previous[i] = track->anchor_q[c->index[use->a_index[i]]];
        }
        triped_rt_predict(side, &track->anchor_vc[use->robot_vc_start],
                     track->slope + use->robot_slope_start, a, previous, vc + use->vc_start);
        triped_rt_copy(track->mode + use->robot_mode_start, vc + triped_rt_signs_at(c, use), side->nm);
        triped_rt_copy(track->slope + use->robot_slope_start, vc + triped_rt_slope_at(c, use),
                  side->nx * side->nf);
        vc[triped_rt_flag_at(c, u)] = TRIPED_RT_R(1.0);
    }
    arg[0] = q;
    arg[1] = vc;
    res[0] = pose;
    res[1] = g;
    res[2] = signature;
    triped_rt_call(fk_closing, arg, res);
    for (u = 0, g_start = 0; u < c->n_closures; ++u) {
        const triped_rt_closure_use_t *use = &c->closures[u];
        const triped_rt_closure_t *side = use->virtual_side;
        if (!triped_rt_accepts(side, vc + use->vc_start, g + g_start, signature + use->mode_start,
                          vc + triped_rt_signs_at(c, use))) {
            return false;
        }
        g_start += side->ng;
    }
    return true;
}

/* Record the chain's solved closure state in the tracking state: q, vc and the signs, and where
 * they were solved (not predicted: flag 0, or no slopes), the anchor of the next predictions. */
void triped_rt_chain_record(const triped_rt_chain_t *c, const triped_rt_real_t *q, const triped_rt_real_t *vc,
                       bool with_slopes, triped_rt_track_t *track)
{
    int u, i;
    if (track == NULL) {
        return;
    }
    for (u = 0; u < c->n_closures; ++u) {
        const triped_rt_closure_use_t *use = &c->closures[u];
        const triped_rt_closure_t *side = use->virtual_side;
        bool anchored = !with_slopes || (vc[triped_rt_flag_at(c, u)] == TRIPED_RT_R(0.0));
        for (i = 0; i < side->nf; ++i) {
            int k = c->index[use->a_index[i]];
            track->q[k] = q[use->a_index[i]];
            if (anchored) {
                track->anchor_q[k] = q[use->a_index[i]];
            }
        }
        triped_rt_copy(vc + use->vc_start, track->vc + use->robot_vc_start, side->nx);
        if (anchored) {
            triped_rt_copy(vc + use->vc_start, &track->anchor_vc[use->robot_vc_start], side->nx);
        }
        triped_rt_copy(vc + triped_rt_signs_at(c, use), track->mode + use->robot_mode_start, side->nm);
        if (with_slopes) {
            triped_rt_copy(vc + triped_rt_slope_at(c, use), track->slope + use->robot_slope_start,
                      side->nx * side->nf);
        }
        if (!with_slopes) {
            track->solved[side->group] = TRIPED_RT_TRACK_SOLVED;
        } else if (!anchored) {
            track->solved[side->group] = TRIPED_RT_TRACK_PREDICTED;
        } else {
            track->solved[side->group] = TRIPED_RT_TRACK_SLOPED;
        }
    }
}
