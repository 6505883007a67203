/* Part of the C runtime of tripgen 0.1.0, copied for panda.h with its prefix. Do not edit. */
/* panda_rt_closed.c: every inverse-kinematics solution of an arm in closed form, from the canonical
 * geometric subproblems (Paden-Kahan, numbered as IK-Geo's), for the decoupled cases most arms
 * have -- written once against a geometry descriptor (panda_rt_closed_form_t) that the generator
 * fills with the arm's joint axes and offsets at the zero state:
 *
 *   three parallel axes 2, 3, 4 with joint 6's point on axis 5 (UR-type): q1 and q6 by
 *     subproblem 4, q5 by 1, the planar q2, q3, q4 by 3 and 1; order: q1, q6, q3 branches;
 *   a spherical wrist (axes 4, 5, 6 meet) after parallel axes 2 and 3: the wrist centre gives
 *     q1 (4), q3 (3), q2 (1); the orientation q4 (4), q5 and q6 (1); order: q1, q3, q4 branches;
 *   a spherical wrist after axes 1 and 2 that meet: q3 (3), q1 (4) and q2 (1), then the
 *     orientation; order: q3, q1, q4 branches;
 *   planar 2R/3R and SCARA (every axis parallel): the slide, the elbow (3), the shoulder (1),
 *     the last turn (1); order: the elbow's branches;
 *
 * each from either end of the arm (reversed: the joints tip to base with negated axes, whose
 * product of exponentials is the pose's inverse at the same angles -- a spherical shoulder is
 * such a wrist), and for a 7R arm with one joint given (panda_rt_cf_hold turns the joints after it).
 * Each branch's first solution is the angle base + spread, its second base - spread; each angle
 * in [-pi, pi) where that lies within its limits, else the nearest turn of it within. Angles
 * travel with their sine and cosine, which the subproblems give algebraically, so rotations cost
 * no trigonometry; a joint whose axis is a coordinate axis (the descriptor's axis codes) turns in
 * its plane, and a branch whose angle has no turn within its joint's limits is left as soon as
 * that angle is known, with every branch below it. Every branch solution is checked by the arm's
 * product of exponentials against the target (panda_rt_cf_frame_t) and wrapped into the joint limits
 * by whole turns; one outside the IK's tolerances (a branch through a tangent, rounding at the
 * workspace's edge) is checked and polished with the chain's own kernels (panda_rt_polish, at most
 * PANDA_RT_CLOSED_POLISH Newton steps, a given joint held) or dropped. tripgen.closed_form (solver.py)
 * is the Python reference, branch for branch.
 *
 * This file holds the entry point panda_rt_ik_all with what it does around the families: a 7R arm's
 * given joint, each branch's placement into the limits, its check, polish and rescue, and the
 * answer kept. The subproblems, a branch's check against the target, the free joints'
 * representatives and the families are in the files panda_rt_closed_internal.h lists.
 *
 * The edges. The angle returned is the angle checked: each carries the sine and cosine its
 * check used, its theta their atan2 (a subproblem 1 of two vectors on its axis gives 0, not the
 * atan2(+-0, -0) = +-pi of its zero components). Each subproblem 4 solves for the joint before
 * the axis whose alignment makes the branch singular (q6 before q5, q4 before q5, q1 before q2):
 * near the singularity it stays well conditioned, and at it (PANDA_RT_CLOSED_FREE) that joint is free
 * -- a straight wrist, a wrist centre on axis 1 -- and takes a representative: q_near's
 * (ik_nearest), else 0, moved where the joints after it reach and fit their limits (a straight
 * wrist's two aligned joints both: panda_rt_cf_pair; three parallel axes' elbow:
 * panda_rt_cf_straight_ur; a singular shoulder's q5, or q4 along axis 1: panda_rt_cf_free_shoulder).
 * Two angles closer than rounding decides (PANDA_RT_CLOSED_TANGENT) are the tangent's one. An angle
 * within PANDA_RT_CLOSED_SLACK outside a limit (a state at its limit, computed with rounding) is
 * clamped onto it, and its solution checked by the kernels. Branches that miss by at most
 * PANDA_RT_CLOSED_RESCUE_MISS get PANDA_RT_CLOSED_RESCUE more steps: a tangent's
 * angle is good to the square root of the precision only, and a subproblem after it near its own
 * edge (a stretched elbow under a singular shoulder, in float) misses by as much. Every input is
 * read before an output is written. */
#include <math.h>

#include "panda_rt_closed_internal.h"

/* out = a b^T (row-major 3 x 3) */
static void panda_rt_cf_product_nt(const panda_rt_real_t a[9], const panda_rt_real_t b[9], panda_rt_real_t out[9])
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            out[(3 * i) + j] = (a[3 * i] * b[3 * j]) + (a[(3 * i) + 1] * b[(3 * j) + 1]) +
                               (a[(3 * i) + 2] * b[(3 * j) + 2]);
        }
    }
}

/* the code of g's axis h (panda_rt_closed_form_t.axis): +-(i + 1) where h is exactly +-e_i, else 0 */
static int panda_rt_cf_axis_code(const panda_rt_real_t h[3])
{
    int i, code = 0;
    for (i = 0; i < 3; ++i) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        if ((h[j] == PANDA_RT_R(0.0)) && (h[k] == PANDA_RT_R(0.0)) && (panda_rt_abs(h[i]) == PANDA_RT_R(1.0))) {
            code = (h[i] > PANDA_RT_R(0.0)) ? (i + 1) : -(i + 1);
        }
    }
    return code;
}

/* ---- a 7R arm's given joint; an arm seen from its tool -------------------------------------- */

/* x turned by r about the pivot point (in place) */
static void panda_rt_cf_turn_about(const panda_rt_real_t r[9], const panda_rt_real_t pivot[3], panda_rt_real_t x[3])
{
    int j;
    for (j = 0; j < 3; ++j) {
        x[j] -= pivot[j];
    }
    panda_rt_cf_turn(r, x);
    for (j = 0; j < 3; ++j) {
        x[j] += pivot[j];
    }
}

/* The 6R geometry of the 7R one g with its joint g->given at theta: the joints after it, the
 * points resting on them and the tool turned about its axis (through its point). */
static void panda_rt_cf_hold(const panda_rt_closed_form_t *g, panda_rt_real_t theta, panda_rt_closed_form_t *out)
{
    panda_rt_angle_t a;
    panda_rt_real_t r[9], points[8][3], kept[6][3];
    int k = g->given, i, j, n = 0;
    a = panda_rt_cf_angle(theta);
    panda_rt_cf_rotation(g, k, &a, r);
    /* the joints' points and the tool's origin, absolute; those after joint k turned */
    panda_rt_copy(g->p01, points[0], 3);
    for (i = 1; i < 8; ++i) {
        for (j = 0; j < 3; ++j) {
            points[i][j] = points[i - 1][j] + ((i < 7) ? g->p[i - 1][j] : g->p6t[j]);
        }
    }
    *out = *g;
    out->given = -1;
    out->n = 6;
    for (i = 0; i < 8; ++i) {
        if (i > k) {
            panda_rt_cf_turn_about(r, points[k], points[i]);
        }
        if ((i < 7) && (i != k)) {
            out->joint[n] = g->joint[i];
            if (i > k) {
                panda_rt_cf_apply(r, false, g->h[i], out->h[n]);
                out->axis[n] = panda_rt_cf_axis_code(out->h[n]);
            } else {
                panda_rt_copy(g->h[i], out->h[n], 3);
                out->axis[n] = g->axis[i];
            }
            panda_rt_copy(points[i], kept[n], 3);
            ++n;
        }
    }
    panda_rt_copy(kept[0], out->p01, 3);
    for (j = 0; j < 3; ++j) {
        for (i = 0; i < 5; ++i) {
            out->p[i][j] = kept[i + 1][j] - kept[i][j];
        }
        out->p6t[j] = points[7][j] - kept[5][j];
    }
    panda_rt_cf_product(r, g->tool_rotation, out->tool_rotation);
    if (g->centre_moves) {
        panda_rt_cf_turn_about(r, points[k], out->centre);
    }
    if (g->meet_moves) {
        panda_rt_cf_turn_about(r, points[k], out->meet);
    }
}

/* ---- limits, checks and the entry point ----------------------------------------------------- */

/* value moved by whole turns to the one nearest near within [lower, upper] (the nearest turn,
 * else the next one towards the range); false if none is */
static bool panda_rt_cf_wrap_near(panda_rt_real_t *value, panda_rt_real_t lower, panda_rt_real_t upper,
                              panda_rt_real_t near)
{
    const panda_rt_real_t turn = PANDA_RT_R(2.0) * PANDA_RT_CF_PI;
    panda_rt_real_t x = *value + (turn * PANDA_RT_FLOOR(((near - *value) / turn) + PANDA_RT_R(0.5)));
    if (x > upper) {
        x -= turn;
    } else if (x < lower) {
        x += turn;
    } else {
        /* the nearest turn is within */
    }
    if ((x >= lower) && (x <= upper)) {
        *value = x;
        return true;
    }
    return panda_rt_cf_wrap(value, lower, upper);
}

static panda_rt_real_t panda_rt_cf_distance(const panda_rt_closed_form_t *g, const panda_rt_real_t *a,
                                    const panda_rt_real_t *b)
{
    panda_rt_real_t s = PANDA_RT_R(0.0);
    int i;
    for (i = 0; i < g->n; ++i) {
        panda_rt_real_t d = a[g->joint[i]] - b[g->joint[i]];
        s += d * d;
    }
    return s;
}

/* The rotation of the column-major pose t made exactly orthonormal (Gram-Schmidt on its first
 * two columns): a target within the rigid tolerance, rounded as float data is, then has
 * solutions that reach it to the IK's tolerances rather than none. */
static void panda_rt_cf_orthonormal(panda_rt_real_t t[16])
{
    panda_rt_real_t x[3], y[3], z[3], n, d;
    int i;
    n = PANDA_RT_R(1.0) / PANDA_RT_SQRT((t[0] * t[0]) + (t[1] * t[1]) + (t[2] * t[2]));
    for (i = 0; i < 3; ++i) {
        x[i] = t[i] * n;
    }
    d = (x[0] * t[4]) + (x[1] * t[5]) + (x[2] * t[6]);
    for (i = 0; i < 3; ++i) {
        y[i] = t[4 + i] - (d * x[i]);
    }
    n = PANDA_RT_R(1.0) / panda_rt_cf_norm(y);
    for (i = 0; i < 3; ++i) {
        y[i] *= n;
    }
    panda_rt_cf_cross(x, y, z);
    for (i = 0; i < 3; ++i) {
        t[i] = x[i];
        t[4 + i] = y[i];
        t[8 + i] = z[i];
    }
}

/* whether a and b hold the same angles (within PANDA_RT_CLOSED_EXACT each; every joint compared,
 * so the one branch is on the answer) */
static bool panda_rt_cf_same(const panda_rt_closed_form_t *g, const panda_rt_real_t *a, const panda_rt_real_t *b)
{
    panda_rt_real_t largest = PANDA_RT_R(0.0);
    int i;
    for (i = 0; i < g->n; ++i) {
        largest = panda_rt_cf_max(largest, panda_rt_abs(a[g->joint[i]] - b[g->joint[i]]));
    }
    return largest <= PANDA_RT_CLOSED_EXACT;
}

/* The solutions kept so far: ik_nearest's one nearest q_near, or ik_all's distinct ones. */
typedef struct {
    int nq, max, found;
    const panda_rt_real_t *near;          /* ik_nearest's q_near, or NULL */
    bool reachable;                   /* a solution landed (also past max) */
    panda_rt_real_t best_distance;        /* ik_nearest: the kept one's from q_near */
    panda_rt_real_t sums[PANDA_RT_CLOSED_MAX];
} panda_rt_cf_answer_t;

/* A solution q that lands into the answer: the nearest q_near, or one more where no kept one
 * holds the same angles (two branches that meet -- a tangent, a singular wrist -- give one
 * solution; angles within PANDA_RT_CLOSED_EXACT each have sums within n times it, which most pairs
 * fail: one test). */
static void panda_rt_cf_keep(panda_rt_cf_answer_t *a, const panda_rt_closed_form_t *g, const panda_rt_real_t *q,
                         panda_rt_real_t *solutions)
{
    panda_rt_real_t sum = PANDA_RT_R(0.0);
    bool duplicate = false;
    int j;
    if (a->near != NULL) {
        panda_rt_real_t d = panda_rt_cf_distance(g, q, a->near);
        if ((a->max > 0) && (!a->reachable || (d < a->best_distance))) {
            a->best_distance = d;
            panda_rt_copy(q, solutions, a->nq);
            a->found = 1;
        }
    } else {
        for (j = 0; j < g->n; ++j) {
            sum += q[g->joint[j]];
        }
        for (j = 0; (j < a->found) && !duplicate; ++j) {
            duplicate = (panda_rt_abs(sum - a->sums[j]) <= (PANDA_RT_R(2.0) * (panda_rt_real_t)g->n *
                                                        PANDA_RT_CLOSED_EXACT)) &&
                        panda_rt_cf_same(g, q, solutions + (j * a->nq));
        }
        if (!duplicate && (a->found < a->max)) {
            panda_rt_copy(q, solutions + (a->found * a->nq), a->nq);
            a->sums[a->found] = sum;
            ++a->found;
        }
    }
    a->reachable = true;
}

/* A branch solution's angles into the robot's q (its other coordinates stay), each moved by whole
 * turns into its limits widened by the slack (panda_rt_cf_widen; to the turn nearest q_near where
 * given) and then clamped into them; false if an angle has no turn within them or
 * is not finite. *clamped: an angle moved onto a limit (by more than whole turns: the branch's
 * check is no longer of the angles returned). */
static bool panda_rt_cf_place(const panda_rt_chain_t *chain, const panda_rt_closed_form_t *g,
                          const panda_rt_angle_t angles[6], const panda_rt_real_t *q_near, bool strict,
                          panda_rt_real_t *q, bool *clamped)
{
    bool inside = true;
    int i;
    *clamped = false;
    for (i = 0; (i < g->n) && inside; ++i) {
        int k = g->joint[i];
        panda_rt_real_t x = angles[i].theta, lower = chain->q_lower[k], upper = chain->q_upper[k];
        panda_rt_real_t lo, hi;
        if (i == g->prismatic) {
            /* a slide: within its limits as it is */
            panda_rt_cf_widen(lower, upper, &lo, &hi);
            inside = (x >= lo) && (x <= hi);
        } else if (q_near != NULL) {
            /* the turn nearest q_near within the limits widened by the slack (one just outside
             * a limit then clamped onto it); strict: within the limits, and only where none is
             * within the slack (as without q_near: no clamp off the angle checked) */
            inside = strict && panda_rt_cf_wrap_near(&x, lower, upper, q_near[k]);
            if (!inside) {
                x = angles[i].theta;
                panda_rt_cf_widen(lower, upper, &lo, &hi);
                inside = panda_rt_cf_wrap_near(&x, lo, hi, q_near[k]);
            }
        } else if ((lower <= -PANDA_RT_CF_PI) && (upper >= PANDA_RT_CF_PI)) {
            x = panda_rt_cf_principal(x);   /* [-pi, pi) lies within the limits */
        } else if (!panda_rt_cf_wrap(&x, lower, upper)) {
            panda_rt_cf_widen(lower, upper, &lo, &hi);
            inside = panda_rt_cf_wrap(&x, lo, hi);
        } else {
            /* within */
        }
        if (inside && ((x < lower) || (x > upper))) {
            x = (x < lower) ? lower : upper;
            *clamped = true;
        }
        inside = inside && (isfinite(x) != 0);
        q[k] = x;
    }
    return inside;
}

/* Branch b placed into q (panda_rt_cf_place; *placed false if it has no turn within the limits) and
 * checked: by the geometry (of the angles returned: their sines and cosines, unless one was
 * clamped onto a limit), else by the kernels with their polish; whether it lands. A branch that
 * misses is kept for an unreachable target's closest pose. */
static inline bool panda_rt_cf_settle(const panda_rt_chain_t *chain, const panda_rt_ik_kernels_t *kernels,
                                  panda_rt_eval_t fk, const panda_rt_real_t t[16],
                                  const panda_rt_ik_settings_t *settings, const panda_rt_closed_form_t *g,
                                  const panda_rt_cf_branches_t *branches, int b,
                                  const panda_rt_real_t *near, bool strict, int given,
                                  panda_rt_real_t *q, bool *placed, bool *clamped)
{
    panda_rt_real_t residuals[2];
    bool lands = false;
    *placed = panda_rt_cf_place(chain, g, branches->q[b], near, strict, q, clamped);
    if (*placed) {
        lands = branches->exact[b] && branches->lands[b] && !*clamped;
        if (branches->exact[b] && !lands) {
            lands = panda_rt_polish(chain, kernels, fk, t, settings, PANDA_RT_CLOSED_POLISH, given, q,
                                residuals);
        }
    }
    return lands;
}

/* A branch that misses by rounding (a tangent's angle is good to the square root of the
 * precision, and a subproblem after it near its own edge -- a stretched elbow under a singular
 * shoulder or a nearly straight wrist -- misses by as much), placed as ik_all places it: where it
 * misses by at most bound (m and rad), PANDA_RT_CLOSED_RESCUE more steps, damped as the IK's are (a
 * stretched elbow's radial miss, which a nearly undamped float step cannot take), then, where
 * its placement clamped an angle onto a limit, as many from the branch again with light's
 * damping, nearly undamped (the clamp leaves the rest a weakly determined direction to move
 * along -- a near-singular shoulder's q1 -- that a damped step covers a fraction of). Whether
 * it lands; q where it ends, residuals its misses there. */
static bool panda_rt_cf_rescue(const panda_rt_chain_t *chain, const panda_rt_ik_kernels_t *kernels,
                           panda_rt_eval_t fk, const panda_rt_real_t t[16],
                           const panda_rt_ik_settings_t *settings, const panda_rt_ik_settings_t *light,
                           const panda_rt_closed_form_t *g, const panda_rt_angle_t angles[6],
                           panda_rt_real_t bound, int given, panda_rt_real_t *q, panda_rt_real_t residuals[2])
{
    bool clamped, lands;
    (void)panda_rt_cf_place(chain, g, angles, NULL, false, q, &clamped);
    lands = panda_rt_polish(chain, kernels, fk, t, settings, 0, given, q, residuals);
    if (!lands && (residuals[0] <= bound) && (residuals[1] <= bound)) {
        lands = panda_rt_polish(chain, kernels, fk, t, settings, PANDA_RT_CLOSED_RESCUE, given, q,
                            residuals);
        if (!lands && clamped) {
            (void)panda_rt_cf_place(chain, g, angles, NULL, false, q, &clamped);
            lands = panda_rt_polish(chain, kernels, fk, t, light, PANDA_RT_CLOSED_RESCUE, given, q,
                                residuals);
        }
    }
    return lands;
}

/* ik_nearest where ik_all's placement landed (its second pass, its rescue): each angle of q moved
 * by whole turns to the one nearest q_near within the limits, kept where the kernels' check still
 * lands there (in float a whole turn rounds). (Placed nearest q_near
 * first, a polish can start at a limit that blocks its way: a stretched elbow at -2 pi.) */
static void panda_rt_cf_turn_near(const panda_rt_chain_t *chain, const panda_rt_ik_kernels_t *kernels,
                              panda_rt_eval_t fk, const panda_rt_real_t t[16],
                              const panda_rt_ik_settings_t *settings, const panda_rt_closed_form_t *g,
                              const panda_rt_real_t *near, int given, panda_rt_real_t *q)
{
    panda_rt_real_t moved[PANDA_RT_NQ], residuals[2], x;
    bool any = false;
    int i;
    panda_rt_copy(q, moved, chain->nq);
    for (i = 0; i < g->n; ++i) {
        int k = g->joint[i];
        x = moved[k];
        /* (moved by whole turns, not by the rounding of a turn there and back) */
        if ((i != g->prismatic) &&
            panda_rt_cf_wrap_near(&x, chain->q_lower[k], chain->q_upper[k], near[k]) &&
            (panda_rt_abs(x - moved[k]) > PANDA_RT_CF_PI)) {
            moved[k] = x;
            any = true;
        }
    }
    if (any && panda_rt_polish(chain, kernels, fk, t, settings, 0, given, moved, residuals)) {
        panda_rt_copy(moved, q, chain->nq);
    }
}

int panda_rt_ik_all(const panda_rt_chain_t *chain, const panda_rt_ik_kernels_t *kernels, panda_rt_eval_t fk,
                const panda_rt_closed_form_t *geometry, const panda_rt_ik_settings_t *settings,
                const panda_rt_real_t target[16], const panda_rt_real_t *q_rest,
                const panda_rt_real_t *q_near, panda_rt_real_t *solutions, int max_solutions, int *count)
{
    panda_rt_cf_branches_t branches;
    panda_rt_cf_answer_t answer;
    panda_rt_ik_settings_t own, rescue;
    panda_rt_closed_form_t held;
    const panda_rt_closed_form_t *g = geometry;
    panda_rt_real_t t[16], rt[9], r06[9], position[3], v[3], residuals[2];
    panda_rt_real_t q[PANDA_RT_NQ], near_copy[PANDA_RT_NQ];
    const panda_rt_real_t *near = NULL;   /* q_near's copy */
    panda_rt_real_t best_error = PANDA_RT_HUGE, bound;
    int i, j, b, pass, nq = chain->nq;
    int given = -1;
    bool keep_nearest = q_near != NULL;
    if ((target == NULL) || (count == NULL) || ((solutions == NULL) && (max_solutions > 0)) ||
        ((geometry->given >= 0) && (q_rest == NULL))) {
        return PANDA_RT_ERR_NULL;
    }
    *count = 0;
    if (max_solutions < 0) {
        return PANDA_RT_ERR_OPTIONS;
    }
    if (!panda_rt_all_finite(target, 16) || ((q_rest != NULL) && !panda_rt_all_finite(q_rest, nq)) ||
        (keep_nearest && !panda_rt_all_finite(q_near, nq))) {
        return PANDA_RT_ERR_NONFINITE;
    }
    if (!panda_rt_is_rigid(target)) {
        return PANDA_RT_ERR_NOT_RIGID;
    }
    if (geometry->given >= 0) {
        given = geometry->joint[geometry->given];
        if ((q_rest[given] < chain->q_lower[given]) || (q_rest[given] > chain->q_upper[given])) {
            return PANDA_RT_ERR_LIMITS;
        }
        panda_rt_cf_hold(geometry, q_rest[given], &held);
        g = &held;
    }
    /* the caller's settings, their tolerances no looser than PANDA_RT_CLOSED_CHECK (below
     * PANDA_RT_CLOSED_TOLERANCE by the FK kernels' own rounding: an answer within it by their FK is
     * within PANDA_RT_CLOSED_TOLERANCE by the exact one) */
    own = *settings;
    own.tolerance_position = (own.tolerance_position < PANDA_RT_CLOSED_CHECK)
                                 ? own.tolerance_position : PANDA_RT_CLOSED_CHECK;
    own.tolerance_orientation = (own.tolerance_orientation < PANDA_RT_CLOSED_CHECK)
                                    ? own.tolerance_orientation : PANDA_RT_CLOSED_CHECK;
    settings = &own;
    /* every input read before solutions is written (they may alias it) */
    panda_rt_copy(target, t, 16);
    panda_rt_cf_orthonormal(t);
    if (keep_nearest) {
        panda_rt_copy(q_near, near_copy, nq);
        near = near_copy;
    }
    /* the other coordinates: q_rest's, else zero, clamped into the limits (place writes the
     * arm's) */
    for (i = 0; i < nq; ++i) {
        panda_rt_real_t x = (q_rest != NULL) ? q_rest[i] : PANDA_RT_R(0.0);
        panda_rt_real_t lo = chain->q_lower[i], hi = chain->q_upper[i];
        q[i] = (x < lo) ? lo : ((x > hi) ? hi : x);
    }
    /* the rotation (row-major; t is column-major) and position solved for: the target's, or
     * its inverse's (R^T, -R^T p) */
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            rt[(3 * i) + j] = g->reversed ? t[(4 * i) + j] : t[(4 * j) + i];
        }
    }
    for (i = 0; i < 3; ++i) {
        position[i] = g->reversed ? -((rt[(3 * i)] * t[12]) + (rt[(3 * i) + 1] * t[13]) +
                                      (rt[(3 * i) + 2] * t[14]))
                                  : t[12 + i];
    }
    /* R(h1, q1) ... R(h6, q6) = R_target R_tool^T, the zero state's tool rotation taken off */
    panda_rt_cf_product_nt(rt, g->tool_rotation, r06);
    /* ik_nearest: a free joint at q_near's value, each angle at its turn nearest q_near's
     * (within the slack of a limit) first; where no branch then reaches (q_near's
     * representative leaves the joints after it no solution, an angle clamped off its check
     * at a singularity the polish cannot mend), ik_all's representatives, placement and polish,
     * each angle then turned nearest q_near's (panda_rt_cf_turn_near), so that ik_nearest reaches
     * exactly where ik_all does */
    /* a branch that misses by rounding is rescued (panda_rt_cf_rescue), also where other branches
     * landed: it is a solution of its own (the own state's branch; another's landing says
     * nothing of it) */
    bound = PANDA_RT_CLOSED_RESCUE_MISS * (PANDA_RT_R(1.0) + panda_rt_cf_norm(t + 12));
    rescue = own;
    rescue.damping = (own.damping < PANDA_RT_CLOSED_RESCUE_DAMPING) ? own.damping
                                                                 : PANDA_RT_CLOSED_RESCUE_DAMPING;
    answer.nq = nq;
    answer.max = max_solutions;
    answer.near = near;
    answer.found = 0;
    answer.reachable = false;
    answer.best_distance = PANDA_RT_HUGE;
    for (pass = 0; (pass < (keep_nearest ? 2 : 1)) && !answer.reachable; ++pass) {
        branches.count = 0;
        branches.settings = settings;
        branches.lower = chain->q_lower;
        branches.upper = chain->q_upper;
        branches.near = (pass == 0) ? near : NULL;
        if (g->method == PANDA_RT_CLOSED_THREE_PARALLEL) {
            panda_rt_cf_apply(r06, false, g->p6t, v);
            for (i = 0; i < 3; ++i) {
                v[i] = position[i] - g->p01[i] - v[i];
            }
            panda_rt_cf_three_parallel(g, r06, v, position, &branches);
        } else if (g->method == PANDA_RT_CLOSED_SPHERICAL_WRIST) {
            panda_rt_cf_across(g->h[5], branches.across6);
            panda_rt_cf_spherical_wrist(g, r06, position, &branches);
        } else if (g->method == PANDA_RT_CLOSED_SPHERICAL_WRIST_MEET) {
            panda_rt_cf_across(g->h[5], branches.across6);
            panda_rt_cf_spherical_wrist_meet(g, r06, position, &branches);
        } else {
            panda_rt_cf_planar(g, r06, position, &branches);
        }
        for (b = 0; b < branches.count; ++b) {
            bool lands, placed, clamped;
            /* (the second pass places and polishes as ik_all does, then turns nearest q_near) */
            lands = panda_rt_cf_settle(chain, kernels, fk, t, settings, g, &branches, b,
                                   (pass == 0) ? near : NULL, false, given, q, &placed, &clamped);
            /* a turn within the slack beyond a limit, nearest q_near, that the polish does not
             * bring back from its clamp: the turn within the limits */
            if (placed && !lands && clamped && (pass == 0) && keep_nearest) {
                lands = panda_rt_cf_settle(chain, kernels, fk, t, settings, g, &branches, b, near,
                                       true, given, q, &placed, &clamped);
            }
            if (lands && (pass > 0)) {
                panda_rt_cf_turn_near(chain, kernels, fk, t, settings, g, near, given, q);
            }
            if (!placed) {
                continue;
            }
            if (!lands) {
                /* in its place in the branch order (ik_nearest then turns it nearest q_near) */
                lands = panda_rt_cf_rescue(chain, kernels, fk, t, settings, &rescue, g,
                                       branches.q[b], bound, given, q, residuals);
                if (lands && keep_nearest) {
                    panda_rt_cf_turn_near(chain, kernels, fk, t, settings, g, near, given, q);
                }
            }
            if (lands) {
                panda_rt_cf_keep(&answer, g, q, solutions);
            } else if (!answer.reachable && (max_solutions > 0) && (residuals[0] < best_error)) {
                /* none landed so far: the least-squares closest, by its position error (a
                 * solution landing later is written over it) */
                best_error = residuals[0];
                panda_rt_copy(q, solutions, nq);
            } else {
                /* neither */
            }
        }
    }
    *count = answer.found;
    return answer.reachable ? PANDA_RT_OK : PANDA_RT_ERR_UNREACHABLE;
}
