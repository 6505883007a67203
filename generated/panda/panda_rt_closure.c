/* Part of the C runtime of tripgen 0.1.0, copied for panda.h with its prefix. Do not edit. */
/* panda_rt_closure.c: the closure solve of closed chains -- damped Gauss-Newton in one assembly
 * mode, inside the limits, with continuation and a fallback to the group's build state.
 * tripgen.model.closure.ClosureEquation runs the same algorithm in Python, operation for
 * operation (tripgen.linalg for the step). The tracked solve (panda_rt_track_solve) and the
 * closures of a chain are C only: a tracked answer is the untracked one, which they are checked
 * against. */
#include <math.h>

#include "panda_rt.h"

#define PANDA_RT_CX (PANDA_RT_MAX_CLOSURE > 0 ? PANDA_RT_MAX_CLOSURE : 1)
#define PANDA_RT_CG (PANDA_RT_MAX_EQUATIONS > 0 ? PANDA_RT_MAX_EQUATIONS : 1)
#define PANDA_RT_CM (PANDA_RT_MAX_MODE > 0 ? PANDA_RT_MAX_MODE : 1)
#define PANDA_RT_CHAIN_G (PANDA_RT_MAX_CHAIN_EQUATIONS > 0 ? PANDA_RT_MAX_CHAIN_EQUATIONS : 1)

/* the outcomes of a Gauss-Newton solve (panda_rt_gauss_newton) */
#define PANDA_RT_GN_FAILED 0                 /* no solution in the mode, inside the limits */
#define PANDA_RT_GN_STEPPED 1                /* a solution, after steps or a clamp */
#define PANDA_RT_GN_AT_WARM 2                /* warm was a solution already */

/* The closure equation at one x: one kernel call gives the residual, its Jacobian (for the
 * step at any damping), the assembly-mode signature and the Jacobian in fixed (for the slope
 * d x / d fixed at a solution). */
typedef struct {
    panda_rt_real_t g[PANDA_RT_CG];
    panda_rt_real_t jac[PANDA_RT_CG * PANDA_RT_CX];   /* column-major: jac[i ng + r] = dg_r / dx_i */
    panda_rt_real_t signature[PANDA_RT_CM];
    panda_rt_real_t jac_fixed[PANDA_RT_CG * PANDA_RT_CX];   /* jac_fixed[k ng + r] = dg_r / dfixed_k */
    panda_rt_real_t norm;                     /* |g| */
} panda_rt_closure_at_t;

static panda_rt_real_t panda_rt_sign(panda_rt_real_t x)
{
    return x > PANDA_RT_R(0.0) ? PANDA_RT_R(1.0) : (x < PANDA_RT_R(0.0) ? PANDA_RT_R(-1.0) : PANDA_RT_R(0.0));
}

static bool panda_rt_same(const panda_rt_real_t *a, const panda_rt_real_t *b, int n)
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
static panda_rt_real_t panda_rt_norm(const panda_rt_closure_t *c, const panda_rt_real_t *g)
{
    panda_rt_real_t sum = PANDA_RT_R(0.0);
    int r;
    for (r = 0; r < c->ng; ++r) {
        sum += g[r] * g[r];
    }
    return PANDA_RT_SQRT(sum);
}

static void panda_rt_evaluate(const panda_rt_closure_t *c, const panda_rt_real_t *x,
                          const panda_rt_real_t *fixed, panda_rt_closure_at_t *at)
{
    const panda_rt_real_t *arg[2];
    panda_rt_real_t *res[4];
    arg[0] = x;
    arg[1] = fixed;
    res[0] = at->g;
    res[1] = at->jac;
    res[2] = at->signature;
    res[3] = at->jac_fixed;
    panda_rt_call(c->system, arg, res);
    at->norm = panda_rt_norm(c, at->g);
}

/* J^T J of the Jacobian in x, its lower triangle (all the Cholesky factor reads), row-major. */
static void panda_rt_normal_matrix(const panda_rt_closure_t *c, const panda_rt_closure_at_t *at,
                               panda_rt_real_t *a)
{
    int nx = c->nx, ng = c->ng, i, j, r;
    for (i = 0; i < nx; ++i) {
        for (j = 0; j <= i; ++j) {
            panda_rt_real_t s = PANDA_RT_R(0.0);
            for (r = 0; r < ng; ++r) {
                s += at->jac[i * ng + r] * at->jac[j * ng + r];
            }
            a[i * nx + j] = s;
        }
    }
}

/* out = J^T v for the Jacobian in x and a vector v of ng entries. */
static void panda_rt_transposed_times(const panda_rt_closure_t *c, const panda_rt_closure_at_t *at,
                                  const panda_rt_real_t *v, panda_rt_real_t *out)
{
    int nx = c->nx, ng = c->ng, i, r;
    for (i = 0; i < nx; ++i) {
        panda_rt_real_t s = PANDA_RT_R(0.0);
        for (r = 0; r < ng; ++r) {
            s += at->jac[i * ng + r] * v[r];
        }
        out[i] = s;
    }
}

/* The signs of the assembly-mode signature at one x. */
static void panda_rt_signs(const panda_rt_closure_t *c, const panda_rt_closure_at_t *at, panda_rt_real_t *signs)
{
    int i;
    for (i = 0; i < c->nm; ++i) {
        signs[i] = panda_rt_sign(at->signature[i]);
    }
}

/* The damped step's candidate x - (J^T J + damping s I)^-1 J^T g, s = max(1, max diag J^T J)
 * (the damping is relative to the problem's scale); false where that system is not numerically
 * positive definite. */
static bool panda_rt_candidate(const panda_rt_closure_t *c, const panda_rt_real_t *x,
                          const panda_rt_closure_at_t *at, panda_rt_real_t damping, panda_rt_real_t *out)
{
    panda_rt_real_t a[PANDA_RT_CX * PANDA_RT_CX], b[PANDA_RT_CX], scale = PANDA_RT_R(1.0);
    int nx = c->nx, i;
    panda_rt_normal_matrix(c, at, a);
    for (i = 0; i < nx; ++i) {
        if (a[i * nx + i] > scale) {
            scale = a[i * nx + i];
        }
    }
    for (i = 0; i < nx; ++i) {
        a[i * nx + i] += damping * scale;
    }
    panda_rt_transposed_times(c, at, at->g, b);
    if (!panda_rt_cholesky_solve(a, b, nx)) {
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
static void panda_rt_slope(const panda_rt_closure_t *c, const panda_rt_closure_at_t *at, panda_rt_real_t *slope)
{
    panda_rt_real_t a[PANDA_RT_CX * PANDA_RT_CX];
    int nx = c->nx, i, k;
    bool factored;
    panda_rt_normal_matrix(c, at, a);
    factored = panda_rt_cholesky_factor(a, nx);
    for (k = 0; k < c->nf; ++k) {
        panda_rt_real_t *column = slope + k * nx;
        if (!factored) {
            for (i = 0; i < nx; ++i) {
                column[i] = PANDA_RT_R(0.0);
            }
            continue;
        }
        panda_rt_transposed_times(c, at, at->jac_fixed + k * c->ng, column);
        for (i = 0; i < nx; ++i) {
            column[i] = -column[i];
        }
        panda_rt_cholesky_substitute(a, column, nx);
    }
}

/* |a - b|^2 of two vectors of n entries */
static panda_rt_real_t panda_rt_distance2(const panda_rt_real_t *a, const panda_rt_real_t *b, int n)
{
    panda_rt_real_t sum = PANDA_RT_R(0.0);
    int i;
    for (i = 0; i < n; ++i) {
        sum += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sum;
}

/* Damped Gauss-Newton from warm, at most max_iterations iterations; PANDA_RT_GN_STEPPED if it
 * reaches the tolerance in the assembly mode 'mode' (signs; 0 entries are not checked) inside the
 * limits (clamped onto them within the slack), PANDA_RT_GN_AT_WARM if warm was such a solution
 * already (no step, no clamp), else PANDA_RT_GN_FAILED. signs receives the signature's signs at the
 * solution, and slope (if not NULL) its slope -- or, where warm was a solution already and
 * kept_slope is given, kept_slope (a predictor's slope that predicted well enough is kept: a
 * control loop then pays one evaluation per solve). A step to farther than sqrt(radius2) from
 * warm fails it at once (the tracked solve's bound: PANDA_RT_HUGE for every other solve). Python's
 * gauss_newton is this loop (kept_slope and radius2 serve the C's tracking only). */
static int panda_rt_gauss_newton(const panda_rt_closure_t *c, const panda_rt_real_t *fixed,
                             const panda_rt_real_t *warm, const panda_rt_real_t *mode, int polish,
                             int max_iterations, panda_rt_real_t radius2, panda_rt_real_t *x,
                             panda_rt_real_t *signs, panda_rt_real_t *slope, const panda_rt_real_t *kept_slope)
{
    panda_rt_closure_at_t evaluations[2];
    panda_rt_closure_at_t *at = &evaluations[0], *next = &evaluations[1], *spare;
    panda_rt_real_t damping = PANDA_RT_CLOSURE_DAMPING_START, candidate[PANDA_RT_CX];
    int iteration, i, steps = 0;
    bool clamped, accepted, outside = false;
    panda_rt_copy(warm, x, c->nx);
    panda_rt_evaluate(c, x, fixed, at);
    for (iteration = 1; iteration <= max_iterations; ++iteration) {
        if (at->norm <= c->tolerance) {
            if ((polish == 0) || (at->norm == PANDA_RT_R(0.0))) {
                break;
            }
            --polish;
        }
        accepted = false;
        if (panda_rt_candidate(c, x, at, damping, candidate)) {
            panda_rt_evaluate(c, candidate, fixed, next);
            accepted = (isfinite(next->norm) != 0) && (next->norm < at->norm);
        }
        if (accepted && (radius2 < PANDA_RT_HUGE) &&
            !(panda_rt_distance2(candidate, warm, c->nx) <= radius2)) {
            outside = true;
            break;
        }
        if (accepted) {
            ++steps;
            panda_rt_copy(candidate, x, c->nx);
            spare = at;
            at = next;
            next = spare;
            damping = damping * PANDA_RT_CLOSURE_DAMPING_DOWN > PANDA_RT_CLOSURE_DAMPING_MIN
                ? damping * PANDA_RT_CLOSURE_DAMPING_DOWN : PANDA_RT_CLOSURE_DAMPING_MIN;
        } else if (at->norm <= c->tolerance) {
            break;
        } else {
            damping = damping * PANDA_RT_CLOSURE_DAMPING_UP < PANDA_RT_CLOSURE_DAMPING_MAX
                ? damping * PANDA_RT_CLOSURE_DAMPING_UP : PANDA_RT_CLOSURE_DAMPING_MAX;
        }
    }
    if (outside || !(at->norm <= c->tolerance) || !panda_rt_all_finite(x, c->nx)) {
        return PANDA_RT_GN_FAILED;
    }
    for (i = 0; i < c->nm; ++i) {
        if ((mode[i] != PANDA_RT_R(0.0)) && (panda_rt_sign(at->signature[i]) != mode[i])) {
            return PANDA_RT_GN_FAILED;
        }
    }
    clamped = false;
    for (i = 0; i < c->nx; ++i) {
        panda_rt_real_t lo = c->lower[i], hi = c->upper[i];
        if (x[i] >= lo && x[i] <= hi) {
            continue;
        }
        if (x[i] < lo - PANDA_RT_LIMIT_SLACK * (PANDA_RT_R(1.0) + panda_rt_abs(lo)) ||
            x[i] > hi + PANDA_RT_LIMIT_SLACK * (PANDA_RT_R(1.0) + panda_rt_abs(hi))) {
            return PANDA_RT_GN_FAILED;
        }
        x[i] = x[i] < lo ? lo : hi;
        clamped = true;
    }
    if (clamped) {
        ++steps;
        panda_rt_evaluate(c, x, fixed, at);
        if (!(at->norm <= c->tolerance)) {
            return PANDA_RT_GN_FAILED;
        }
    }
    panda_rt_signs(c, at, signs);
    if ((slope != NULL) && (kept_slope != NULL) && (steps == 0)) {
        panda_rt_copy(kept_slope, slope, c->nx * c->nf);
    } else if (slope != NULL) {
        panda_rt_slope(c, at, slope);
    } else {
        /* no slope asked for */
    }
    return steps == 0 ? PANDA_RT_GN_AT_WARM : PANDA_RT_GN_STEPPED;
}

/* true if x, where the residual is g and the signature 'signature', closes the equation as it is:
 * |g| within the tolerance, the signature's signs those of mode, inside the limits -- where
 * Gauss-Newton from x would stop without a step, a clamp or a new sign. */
static bool panda_rt_accepts(const panda_rt_closure_t *c, const panda_rt_real_t *x, const panda_rt_real_t *g,
                         const panda_rt_real_t *signature, const panda_rt_real_t *mode)
{
    int i;
    if (!(panda_rt_norm(c, g) <= c->tolerance)) {
        return false;
    }
    for (i = 0; i < c->nm; ++i) {
        if (panda_rt_sign(signature[i]) != mode[i]) {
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
static void panda_rt_predict(const panda_rt_closure_t *c, const panda_rt_real_t *warm,
                         const panda_rt_real_t *slope, const panda_rt_real_t *fixed,
                         const panda_rt_real_t *previous, panda_rt_real_t *x)
{
    int i, k;
    panda_rt_copy(warm, x, c->nx);
    for (k = 0; k < c->nf; ++k) {
        panda_rt_real_t change = fixed[k] - previous[k];
        for (i = 0; i < c->nx; ++i) {
            x[i] += slope[k * c->nx + i] * change;
        }
    }
}

/* Solve for fixed from warm (the solution at previous, if not NULL), keeping warm's assembly mode
 * (warm_signs: its signs where known, else NULL); on failure the change from previous is followed
 * in 2, 4, then 8 sub-steps. A panda_rt_gauss_newton outcome. */
static int panda_rt_follow(const panda_rt_closure_t *c, const panda_rt_real_t *fixed, const panda_rt_real_t *warm,
                       const panda_rt_real_t *warm_signs, const panda_rt_real_t *previous, int polish,
                       panda_rt_real_t *x, panda_rt_real_t *signs, panda_rt_real_t *slope)
{
    panda_rt_real_t start[PANDA_RT_CX], partial[PANDA_RT_CX], y[PANDA_RT_CX], mode[PANDA_RT_CM];
    int ok, pieces, k, i;
    for (i = 0; i < c->nf; ++i) {
        start[i] = (previous != NULL) ? previous[i] : fixed[i];
    }
    if (warm_signs != NULL) {
        panda_rt_copy(warm_signs, mode, c->nm);
    } else if (c->nm > 0) {
        panda_rt_closure_at_t at;
        panda_rt_evaluate(c, warm, start, &at);
        panda_rt_signs(c, &at, mode);
    } else {
        /* no assembly-mode signature */
    }
    ok = panda_rt_gauss_newton(c, fixed, warm, mode, polish, c->max_iterations, PANDA_RT_HUGE, x, signs,
                           slope, NULL);
    if (previous == NULL) {
        return ok;   /* no change to follow */
    }
    for (pieces = 2; (ok == PANDA_RT_GN_FAILED) && (pieces <= PANDA_RT_CLOSURE_MAX_PIECES); pieces *= 2) {
        panda_rt_copy(warm, x, c->nx);
        for (k = 1; k <= pieces; ++k) {
            for (i = 0; i < c->nf; ++i) {
                partial[i] = start[i] + (fixed[i] - start[i]) * (panda_rt_real_t)k / (panda_rt_real_t)pieces;
            }
            ok = panda_rt_gauss_newton(c, partial, x, mode, polish, c->max_iterations, PANDA_RT_HUGE,
                                   y, signs, slope, NULL);
            if (ok == PANDA_RT_GN_FAILED) {
                break;
            }
            panda_rt_copy(y, x, c->nx);
        }
    }
    return ok;
}

/* The solve from warm (see panda_rt_follow), then from the build state. */
static int panda_rt_solve(const panda_rt_closure_t *c, const panda_rt_real_t *fixed, const panda_rt_real_t *warm,
                      const panda_rt_real_t *warm_signs, const panda_rt_real_t *previous, int polish,
                      panda_rt_real_t *out, panda_rt_real_t *signs, panda_rt_real_t *slope)
{
    panda_rt_real_t x[PANDA_RT_CX], found[PANDA_RT_CM];
    int ok = panda_rt_follow(c, fixed, warm, warm_signs, previous, polish, x, found, slope);
    if ((ok == PANDA_RT_GN_FAILED) && !(panda_rt_same(warm, c->fallback_x, c->nx) && (previous != NULL) &&
                                    panda_rt_same(previous, c->fallback_f, c->nf))) {
        ok = panda_rt_follow(c, fixed, c->fallback_x, NULL, c->fallback_f, polish, x, found, slope);
    }
    if (ok == PANDA_RT_GN_FAILED) {
        return PANDA_RT_ERR_NO_CLOSURE;
    }
    panda_rt_copy(x, out, c->nx);
    if (signs != NULL) {
        panda_rt_copy(found, signs, c->nm);
    }
    return PANDA_RT_OK;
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
 * anchor_fixed), at most PANDA_RT_CLOSURE_TRACK_STEPS iterations, no polishing, and where it took
 * steps, the prediction right to PANDA_RT_CLOSURE_TRACK_ACCURACY of the move it predicted (no
 * iterate farther), and the answer's own slope pointing back to the anchor as closely (a smooth
 * branch between the two does both; a solution of another branch met by chance does not). A
 * control loop's step passes with one evaluation (the prediction closes as it is) or a Newton
 * step or two; a large jump does not -- mostly after its first step -- and costs the untracked
 * solve. *at_prediction: true where the prediction closed as it is (its slope is then kept in
 * slope). */
static bool panda_rt_track_solve(const panda_rt_closure_t *c, const panda_rt_real_t *fixed,
                             const panda_rt_real_t *anchor, const panda_rt_real_t *anchor_fixed,
                             const panda_rt_real_t *anchor_signs, const panda_rt_real_t *anchor_slope,
                             panda_rt_real_t *out, panda_rt_real_t *signs, panda_rt_real_t *slope,
                             bool *at_prediction)
{
    /* few locals: the caller's frame holds them also where it solves untracked; out, signs and
     * slope hold intermediate values (an untracked solve overwrites them after a false) */
    panda_rt_real_t predicted[PANDA_RT_CX], allowed2 = PANDA_RT_R(0.0);
    const panda_rt_real_t *s = anchor_slope;
    int ok = PANDA_RT_GN_AT_WARM;
    *at_prediction = false;
    if (s == NULL) {
        /* the slope at the anchor (no iteration: the anchor is a solution, else none) */
        ok = panda_rt_gauss_newton(c, anchor_fixed, anchor, anchor_signs, 0, 0, PANDA_RT_HUGE, out,
                               signs, slope, NULL);
        s = slope;
    }
    if (ok != PANDA_RT_GN_FAILED) {
        panda_rt_predict(c, anchor, s, fixed, anchor_fixed, predicted);
        allowed2 = PANDA_RT_CLOSURE_TRACK_ACCURACY * PANDA_RT_CLOSURE_TRACK_ACCURACY *
                   panda_rt_distance2(predicted, anchor, c->nx);
        ok = panda_rt_gauss_newton(c, fixed, predicted, anchor_signs, 0, PANDA_RT_CLOSURE_TRACK_STEPS,
                               allowed2, out, signs, slope, s);
        *at_prediction = (ok == PANDA_RT_GN_AT_WARM);
        if ((ok == PANDA_RT_GN_STEPPED) && !(panda_rt_distance2(out, predicted, c->nx) <= allowed2)) {
            ok = PANDA_RT_GN_FAILED;
        }
    }
    if (ok == PANDA_RT_GN_STEPPED) {
        panda_rt_predict(c, out, slope, anchor_fixed, fixed, predicted);   /* back to the anchor */
        if (!(panda_rt_distance2(predicted, anchor, c->nx) <= allowed2)) {
            ok = PANDA_RT_GN_FAILED;
        }
    }
    return ok != PANDA_RT_GN_FAILED;
}

int panda_rt_closure_solve(const panda_rt_closure_t *c, const panda_rt_real_t *fixed, const panda_rt_real_t *warm,
                       const panda_rt_real_t *previous, panda_rt_real_t *out, panda_rt_real_t *signs,
                       panda_rt_real_t *slope)
{
    return panda_rt_solve(c, fixed, warm, NULL, previous, PANDA_RT_CLOSURE_POLISH, out, signs, slope);
}

/* ---- the closures of a chain ---------------------------------------------------------------- */

/* A chain's closure state (see panda_rt_chain_t): vc, then the signs, the slopes and a flag per
 * closure group; where closure use u keeps its signs, its slope and its flag. */
static int panda_rt_signs_at(const panda_rt_chain_t *c, const panda_rt_closure_use_t *use)
{
    return c->nvc + use->mode_start;
}

static int panda_rt_slope_at(const panda_rt_chain_t *c, const panda_rt_closure_use_t *use)
{
    return c->nvc + c->nmode + use->slope_start;
}

static int panda_rt_flag_at(const panda_rt_chain_t *c, int u)
{
    return c->nvc + c->nmode + c->nslope + u;
}

/* The chain's closure state (vc, then the signs) at its coordinates q: from the closure state
 * vc_warm, the solution at q_previous (chain-local vectors); each group instead from the
 * tracking state where that has it (panda_rt_track_solve) and else, or where the tracked solve
 * cannot tell, as without either: from the generation state -- so a tracked answer is the
 * untracked one. */
int panda_rt_chain_closures(const panda_rt_chain_t *c, const panda_rt_real_t *q,
                        const panda_rt_real_t *vc_warm, const panda_rt_real_t *q_previous,
                        const panda_rt_track_t *track, panda_rt_real_t *vc)
{
    int u, i;
    for (u = 0; u < c->n_closures; ++u) {
        const panda_rt_closure_use_t *use = &c->closures[u];
        const panda_rt_closure_t *side = use->virtual_side;
        panda_rt_real_t a[PANDA_RT_VC + PANDA_RT_N], previous[PANDA_RT_VC + PANDA_RT_N];
        const panda_rt_real_t *warm, *warm_signs = NULL;
        bool solved = false, at_prediction = false;
        int state = PANDA_RT_TRACK_UNSOLVED;
        for (i = 0; i < side->nf; ++i) {
            a[i] = q[use->a_index[i]];
        }
        if (track != NULL) {
            state = track->solved[side->group];
        }
        if ((vc_warm == NULL) && (state != PANDA_RT_TRACK_UNSOLVED)) {
            /* stops at the tolerance: no polishing steps (a control loop pays one evaluation,
             * or a Newton step or two); the slopes go into the closure state, for the next */
            for (i = 0; i < side->nf; ++i) {
                previous[i] = track->anchor_q[c->index[use->a_index[i]]];
            }
            solved = panda_rt_track_solve(side, a, &track->anchor_vc[use->robot_vc_start], previous,
                                      track->mode + use->robot_mode_start,
                                      (state >= PANDA_RT_TRACK_SLOPED)
                                          ? (track->slope + use->robot_slope_start) : NULL,
                                      vc + use->vc_start, vc + panda_rt_signs_at(c, use),
                                      vc + panda_rt_slope_at(c, use), &at_prediction);
            /* whether predictions close: a solve at the anchor itself does not tell */
            if (solved && panda_rt_same(a, previous, side->nf)) {
                at_prediction = (state == PANDA_RT_TRACK_PREDICTED);
            }
        }
        if (vc_warm != NULL) {
            warm = vc_warm + use->vc_start;
            warm_signs = vc_warm + panda_rt_signs_at(c, use);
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
        if (!solved && (panda_rt_solve(side, a, warm, warm_signs, previous, PANDA_RT_CLOSURE_POLISH,
                                   vc + use->vc_start, vc + panda_rt_signs_at(c, use),
                                   (track != NULL) ? (vc + panda_rt_slope_at(c, use)) : NULL) !=
                        PANDA_RT_OK)) {
            return PANDA_RT_ERR_NO_CLOSURE;
        }
        if (track != NULL) {
            vc[panda_rt_flag_at(c, u)] = at_prediction ? PANDA_RT_R(1.0) : PANDA_RT_R(0.0);
        }
    }
    return PANDA_RT_OK;
}

/* The tracked FK's shortcut. A closed chain's fk_closing kernel returns, after the pose, each
 * closure group's residual and signature at (q, vc). Where the track holds every group with its
 * slope, and its last solve closed at its prediction (so this one likely does too; where
 * predictions need a Newton step, as at double's tolerance, the shortcut is not tried):
 * the closure state predicted from its anchors (what panda_rt_chain_closures would start from), the
 * pose there, and true if every group closes at its prediction as it is (panda_rt_accepts: what
 * panda_rt_chain_closures would then return, without a step); else false, and the caller solves. One
 * kernel call, sharing the trigonometry of the pose and the closures. */
bool panda_rt_chain_predicted_fk(const panda_rt_chain_t *c, panda_rt_eval_t fk_closing,
                             const panda_rt_real_t *q, const panda_rt_track_t *track, panda_rt_real_t *vc,
                             panda_rt_real_t pose[16])
{
    panda_rt_real_t g[PANDA_RT_CHAIN_G], signature[PANDA_RT_VC];
    const panda_rt_real_t *arg[2];
    panda_rt_real_t *res[3];
    int u, i, g_start;
    for (u = 0; u < c->n_closures; ++u) {
        const panda_rt_closure_use_t *use = &c->closures[u];
        const panda_rt_closure_t *side = use->virtual_side;
        panda_rt_real_t a[PANDA_RT_CX], previous[PANDA_RT_CX];
        if (track->solved[side->group] != PANDA_RT_TRACK_PREDICTED) {
            return false;
        }
        for (i = 0; i < side->nf; ++i) {
            a[i] = q[use->a_index[i]];
            previous[i] = track->anchor_q[c->index[use->a_index[i]]];
        }
        panda_rt_predict(side, &track->anchor_vc[use->robot_vc_start],
                     track->slope + use->robot_slope_start, a, previous, vc + use->vc_start);
        panda_rt_copy(track->mode + use->robot_mode_start, vc + panda_rt_signs_at(c, use), side->nm);
        panda_rt_copy(track->slope + use->robot_slope_start, vc + panda_rt_slope_at(c, use),
                  side->nx * side->nf);
        vc[panda_rt_flag_at(c, u)] = PANDA_RT_R(1.0);
    }
    arg[0] = q;
    arg[1] = vc;
    res[0] = pose;
    res[1] = g;
    res[2] = signature;
    panda_rt_call(fk_closing, arg, res);
    for (u = 0, g_start = 0; u < c->n_closures; ++u) {
        const panda_rt_closure_use_t *use = &c->closures[u];
        const panda_rt_closure_t *side = use->virtual_side;
        if (!panda_rt_accepts(side, vc + use->vc_start, g + g_start, signature + use->mode_start,
                          vc + panda_rt_signs_at(c, use))) {
            return false;
        }
        g_start += side->ng;
    }
    return true;
}

/* Record the chain's solved closure state in the tracking state: q, vc and the signs, and where
 * they were solved (not predicted: flag 0, or no slopes), the anchor of the next predictions. */
void panda_rt_chain_record(const panda_rt_chain_t *c, const panda_rt_real_t *q, const panda_rt_real_t *vc,
                       bool with_slopes, panda_rt_track_t *track)
{
    int u, i;
    if (track == NULL) {
        return;
    }
    for (u = 0; u < c->n_closures; ++u) {
        const panda_rt_closure_use_t *use = &c->closures[u];
        const panda_rt_closure_t *side = use->virtual_side;
        bool anchored = !with_slopes || (vc[panda_rt_flag_at(c, u)] == PANDA_RT_R(0.0));
        for (i = 0; i < side->nf; ++i) {
            int k = c->index[use->a_index[i]];
            track->q[k] = q[use->a_index[i]];
            if (anchored) {
                track->anchor_q[k] = q[use->a_index[i]];
            }
        }
        panda_rt_copy(vc + use->vc_start, track->vc + use->robot_vc_start, side->nx);
        if (anchored) {
            panda_rt_copy(vc + use->vc_start, &track->anchor_vc[use->robot_vc_start], side->nx);
        }
        panda_rt_copy(vc + panda_rt_signs_at(c, use), track->mode + use->robot_mode_start, side->nm);
        if (with_slopes) {
            panda_rt_copy(vc + panda_rt_slope_at(c, use), track->slope + use->robot_slope_start,
                      side->nx * side->nf);
        }
        if (!with_slopes) {
            track->solved[side->group] = PANDA_RT_TRACK_SOLVED;
        } else if (!anchored) {
            track->solved[side->group] = PANDA_RT_TRACK_PREDICTED;
        } else {
            track->solved[side->group] = PANDA_RT_TRACK_SLOPED;
        }
    }
}
