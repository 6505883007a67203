/* Part of the C runtime of tripgen 0.1.0, copied for pandaf.h with its prefix. Do not edit. */
/* pandaf_rt_closed.c: every inverse-kinematics solution of an arm in closed form, from the canonical
 * geometric subproblems (Paden-Kahan, numbered as IK-Geo's), for the decoupled cases most arms
 * have -- written once against a geometry descriptor (pandaf_rt_closed_form_t) that the generator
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
 * such a wrist), and for a 7R arm with one joint given (pandaf_rt_cf_hold turns the joints after it).
 * Each branch's first solution is the angle base + spread, its second base - spread; each angle
 * in [-pi, pi) where that lies within its limits, else the nearest turn of it within. Angles
 * travel with their sine and cosine, which the subproblems give algebraically, so rotations cost
 * no trigonometry; a joint whose axis is a coordinate axis (the descriptor's axis codes) turns in
 * its plane, and a branch whose angle has no turn within its joint's limits is left as soon as
 * that angle is known, with every branch below it. Every branch solution is checked by the arm's
 * product of exponentials against the target (pandaf_rt_cf_frame_t) and wrapped into the joint limits
 * by whole turns; one outside the IK's tolerances (a branch through a tangent, rounding at the
 * workspace's edge) is checked and polished with the chain's own kernels (pandaf_rt_polish, at most
 * PANDAF_RT_CLOSED_POLISH Newton steps, a given joint held) or dropped. tripgen.closed_form (solver.py)
 * is the Python reference, branch for branch.
 *
 * This file holds the entry point pandaf_rt_ik_all with what it does around the families: a 7R arm's
 * given joint, each branch's placement into the limits, its check, polish and rescue, and the
 * answer kept. The subproblems, a branch's check against the target, the free joints'
 * representatives and the families are in the files pandaf_rt_closed_internal.h lists.
 *
 * The edges. The angle returned is the angle checked: each carries the sine and cosine its
 * check used, its theta their atan2 (a subproblem 1 of two vectors on its axis gives 0, not the
 * atan2(+-0, -0) = +-pi of its zero components). Each subproblem 4 solves for the joint before
 * the axis whose alignment makes the branch singular (q6 before q5, q4 before q5, q1 before q2):
 * near the singularity it stays well conditioned, and at it (PANDAF_RT_CLOSED_FREE) that joint is free
 * -- a straight wrist, a wrist centre on axis 1 -- and takes a representative: q_near's
 * (ik_nearest), else 0, moved where the joints after it reach and fit their limits (a straight
 * wrist's two aligned joints both: pandaf_rt_cf_pair; three parallel axes' elbow:
 * pandaf_rt_cf_straight_ur; a singular shoulder's q5, or q4 along axis 1: pandaf_rt_cf_free_shoulder).
 * Two angles closer than rounding decides (PANDAF_RT_CLOSED_TANGENT) are the tangent's one. An angle
 * within PANDAF_RT_CLOSED_SLACK outside a limit (a state at its limit, computed with rounding) is
 * clamped onto it, and its solution checked by the kernels. Branches that miss by at most
 * PANDAF_RT_CLOSED_RESCUE_MISS get PANDAF_RT_CLOSED_RESCUE more steps: a tangent's
 * angle is good to the square root of the precision only, and a subproblem after it near its own
 * edge (a stretched elbow under a singular shoulder, in float) misses by as much. Every input is
 * read before an output is written. */
#include <math.h>

#include "pandaf_rt_closed_internal.h"

/* out = a b^T (row-major 3 x 3) */
static void pandaf_rt_cf_product_nt(const pandaf_rt_real_t a[9], const pandaf_rt_real_t b[9], pandaf_rt_real_t out[9])
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            out[(3 * i) + j] = (a[3 * i] * b[3 * j]) + (a[(3 * i) + 1] * b[(3 * j) + 1]) +
                               (a[(3 * i) + 2] * b[(3 * j) + 2]);
        }
    }
}

/* the code of g's axis h (pandaf_rt_closed_form_t.axis): +-(i + 1) where h is exactly +-e_i, else 0 */
static int pandaf_rt_cf_axis_code(const pandaf_rt_real_t h[3])
{
    int i, code = 0;
    for (i = 0; i < 3; ++i) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        if ((h[j] == PANDAF_RT_R(0.0)) && (h[k] == PANDAF_RT_R(0.0)) && (pandaf_rt_abs(h[i]) == PANDAF_RT_R(1.0))) {
            code = (h[i] > PANDAF_RT_R(0.0)) ? (i + 1) : -(i + 1);
        }
    }
    return code;
}

/* ---- a 7R arm's given joint; an arm seen from its tool -------------------------------------- */

/* x turned by r about the pivot point (in place) */
static void pandaf_rt_cf_turn_about(const pandaf_rt_real_t r[9], const pandaf_rt_real_t pivot[3], pandaf_rt_real_t x[3])
{
    int j;
    for (j = 0; j < 3; ++j) {
        x[j] -= pivot[j];
    }
    pandaf_rt_cf_turn(r, x);
    for (j = 0; j < 3; ++j) {
        x[j] += pivot[j];
    }
}

/* The 6R geometry of the 7R one g with its joint g->given at theta: the joints after it, the
 * points resting on them and the tool turned about its axis (through its point). */
static void pandaf_rt_cf_hold(const pandaf_rt_closed_form_t *g, pandaf_rt_real_t theta, pandaf_rt_closed_form_t *out)
{
    pandaf_rt_angle_t a;
    pandaf_rt_real_t r[9], points[8][3], kept[6][3];
    int k = g->given, i, j, n = 0;
    a = pandaf_rt_cf_angle(theta);
    pandaf_rt_cf_rotation(g, k, &a, r);
    /* the joints' points and the tool's origin, absolute; those after joint k turned */
    pandaf_rt_copy(g->p01, points[0], 3);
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
            pandaf_rt_cf_turn_about(r, points[k], points[i]);
        }
        if ((i < 7) && (i != k)) {
            out->joint[n] = g->joint[i];
            if (i > k) {
                pandaf_rt_cf_apply(r, false, g->h[i], out->h[n]);
                out->axis[n] = pandaf_rt_cf_axis_code(out->h[n]);
            } else {
                pandaf_rt_copy(g->h[i], out->h[n], 3);
                out->axis[n] = g->axis[i];
            }
            pandaf_rt_copy(points[i], kept[n], 3);
            ++n;
        }
    }
    pandaf_rt_copy(kept[0], out->p01, 3);
    for (j = 0; j < 3; ++j) {
        for (i = 0; i < 5; ++i) {
            out->p[i][j] = kept[i + 1][j] - kept[i][j];
        }
        out->p6t[j] = points[7][j] - kept[5][j];
    }
    pandaf_rt_cf_product(r, g->tool_rotation, out->tool_rotation);
    if (g->centre_moves) {
        pandaf_rt_cf_turn_about(r, points[k], out->centre);
    }
    if (g->meet_moves) {
        pandaf_rt_cf_turn_about(r, points[k], out->meet);
    }
}

/* ---- limits, checks and the entry point ----------------------------------------------------- */

/* value moved by whole turns to the one nearest near within [lower, upper] (the nearest turn,
 * else the next one towards the range); false if none is */
static bool pandaf_rt_cf_wrap_near(pandaf_rt_real_t *value, pandaf_rt_real_t lower, pandaf_rt_real_t upper,
                              pandaf_rt_real_t near)
{
    const pandaf_rt_real_t turn = PANDAF_RT_R(2.0) * PANDAF_RT_CF_PI;
    pandaf_rt_real_t x = *value + (turn * PANDAF_RT_FLOOR(((near - *value) / turn) + PANDAF_RT_R(0.5)));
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
    return pandaf_rt_cf_wrap(value, lower, upper);
}

static pandaf_rt_real_t pandaf_rt_cf_distance(const pandaf_rt_closed_form_t *g, const pandaf_rt_real_t *a,
                                    const pandaf_rt_real_t *b)
{
    pandaf_rt_real_t s = PANDAF_RT_R(0.0);
    int i;
    for (i = 0; i < g->n; ++i) {
        pandaf_rt_real_t d = a[g->joint[i]] - b[g->joint[i]];
        s += d * d;
    }
    return s;
}

/* The rotation of the column-major pose t made exactly orthonormal (Gram-Schmidt on its first
 * two columns): a target within the rigid tolerance, rounded as float data is, then has
 * solutions that reach it to the IK's tolerances rather than none. */
static void pandaf_rt_cf_orthonormal(pandaf_rt_real_t t[16])
{
    pandaf_rt_real_t x[3], y[3], z[3], n, d;
    int i;
    n = PANDAF_RT_R(1.0) / PANDAF_RT_SQRT((t[0] * t[0]) + (t[1] * t[1]) + (t[2] * t[2]));
    for (i = 0; i < 3; ++i) {
        x[i] = t[i] * n;
    }
    d = (x[0] * t[4]) + (x[1] * t[5]) + (x[2] * t[6]);
    for (i = 0; i < 3; ++i) {
        y[i] = t[4 + i] - (d * x[i]);
    }
    n = PANDAF_RT_R(1.0) / pandaf_rt_cf_norm(y);
    for (i = 0; i < 3; ++i) {
        y[i] *= n;
    }
    pandaf_rt_cf_cross(x, y, z);
    for (i = 0; i < 3; ++i) {
        t[i] = x[i];
        t[4 + i] = y[i];
        t[8 + i] = z[i];
    }
}

/* whether a and b hold the same angles (within PANDAF_RT_CLOSED_EXACT each; every joint compared,
 * so the one branch is on the answer) */
static bool pandaf_rt_cf_same(const pandaf_rt_closed_form_t *g, const pandaf_rt_real_t *a, const pandaf_rt_real_t *b)
{
    pandaf_rt_real_t largest = PANDAF_RT_R(0.0);
    int i;
    for (i = 0; i < g->n; ++i) {
        largest = pandaf_rt_cf_max(largest, pandaf_rt_abs(a[g->joint[i]] - b[g->joint[i]]));
    }
    return largest <= PANDAF_RT_CLOSED_EXACT;
}

/* The solutions kept so far: ik_nearest's one nearest q_near, or ik_all's distinct ones. */
typedef struct {
    int nq, max, found;
    const pandaf_rt_real_t *near;          /* ik_nearest's q_near, or NULL */
    bool reachable;                   /* a solution landed (also past max) */
    pandaf_rt_real_t best_distance;        /* ik_nearest: the kept one's from q_near */
    pandaf_rt_real_t sums[PANDAF_RT_CLOSED_MAX];
} pandaf_rt_cf_answer_t;

/* A solution q that lands into the answer: the nearest q_near, or one more where no kept one
 * holds the same angles (two branches that meet -- a tangent, a singular wrist -- give one
 * solution; angles within PANDAF_RT_CLOSED_EXACT each have sums within n times it, which most pairs
 * fail: one test). */
static void pandaf_rt_cf_keep(pandaf_rt_cf_answer_t *a, const pandaf_rt_closed_form_t *g, const pandaf_rt_real_t *q,
                         pandaf_rt_real_t *solutions)
{
    pandaf_rt_real_t sum = PANDAF_RT_R(0.0);
    bool duplicate = false;
    int j;
    if (a->near != NULL) {
        pandaf_rt_real_t d = pandaf_rt_cf_distance(g, q, a->near);
        if ((a->max > 0) && (!a->reachable || (d < a->best_distance))) {
            a->best_distance = d;
            pandaf_rt_copy(q, solutions, a->nq);
            a->found = 1;
        }
    } else {
        for (j = 0; j < g->n; ++j) {
            sum += q[g->joint[j]];
        }
        for (j = 0; (j < a->found) && !duplicate; ++j) {
            duplicate = (pandaf_rt_abs(sum - a->sums[j]) <= (PANDAF_RT_R(2.0) * (pandaf_rt_real_t)g->n *
                                                        PANDAF_RT_CLOSED_EXACT)) &&
                        pandaf_rt_cf_same(g, q, solutions + (j * a->nq));
        }
        if (!duplicate && (a->found < a->max)) {
            pandaf_rt_copy(q, solutions + (a->found * a->nq), a->nq);
            a->sums[a->found] = sum;
            ++a->found;
        }
    }
    a->reachable = true;
}

/* A branch solution's angles into the robot's q (its other coordinates stay), each moved by whole
 * turns into its limits widened by the slack (pandaf_rt_cf_widen; to the turn nearest q_near where
 * given) and then clamped into them; false if an angle has no turn within them or
 * is not finite. *clamped: an angle moved onto a limit (by more than whole turns: the branch's
 * check is no longer of the angles returned). */
static bool pandaf_rt_cf_place(const pandaf_rt_chain_t *chain, const pandaf_rt_closed_form_t *g,
                          const pandaf_rt_angle_t angles[6], const pandaf_rt_real_t *q_near, bool strict,
                          pandaf_rt_real_t *q, bool *clamped)
{
    bool inside = true;
    int i;
    *clamped = false;
    for (i = 0; (i < g->n) && inside; ++i) {
        int k = g->joint[i];
        pandaf_rt_real_t x = angles[i].theta, lower = chain->q_lower[k], upper = chain->q_upper[k];
        pandaf_rt_real_t lo, hi;
        if (i == g->prismatic) {
            /* a slide: within its limits as it is */
            pandaf_rt_cf_widen(lower, upper, &lo, &hi);
            inside = (x >= lo) && (x <= hi);
        } else if (q_near != NULL) {
            /* the turn nearest q_near within the limits widened by the slack (one just outside
             * a limit then clamped onto it); strict: within the limits, and only where none is
             * within the slack (as without q_near: no clamp off the angle checked) */
            inside = strict && pandaf_rt_cf_wrap_near(&x, lower, upper, q_near[k]);
            if (!inside) {
                x = angles[i].theta;
                pandaf_rt_cf_widen(lower, upper, &lo, &hi);
                inside = pandaf_rt_cf_wrap_near(&x, lo, hi, q_near[k]);
            }
        } else if ((lower <= -PANDAF_RT_CF_PI) && (upper >= PANDAF_RT_CF_PI)) {
            x = pandaf_rt_cf_principal(x);   /* [-pi, pi) lies within the limits */
        } else if (!pandaf_rt_cf_wrap(&x, lower, upper)) {
            pandaf_rt_cf_widen(lower, upper, &lo, &hi);
            inside = pandaf_rt_cf_wrap(&x, lo, hi);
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

/* Branch b placed into q (pandaf_rt_cf_place; *placed false if it has no turn within the limits) and
 * checked: by the geometry (of the angles returned: their sines and cosines, unless one was
 * clamped onto a limit), else by the kernels with their polish; whether it lands. A branch that
 * misses is kept for an unreachable target's closest pose. */
static inline bool pandaf_rt_cf_settle(const pandaf_rt_chain_t *chain, const pandaf_rt_ik_kernels_t *kernels,
                                  pandaf_rt_eval_t fk, const pandaf_rt_real_t t[16],
                                  const pandaf_rt_ik_settings_t *settings, const pandaf_rt_closed_form_t *g,
                                  const pandaf_rt_cf_branches_t *branches, int b,
                                  const pandaf_rt_real_t *near, bool strict, int given,
                                  pandaf_rt_real_t *q, bool *placed, bool *clamped)
{
    pandaf_rt_real_t residuals[2];
    bool lands = false;
    *placed = pandaf_rt_cf_place(chain, g, branches->q[b], near, strict, q, clamped);
    if (*placed) {
        lands = branches->exact[b] && branches->lands[b] && !*clamped;
        if (branches->exact[b] && !lands) {
            lands = pandaf_rt_polish(chain, kernels, fk, t, settings, PANDAF_RT_CLOSED_POLISH, given, q,
                                residuals);
        }
    }
    return lands;
}

/* A branch that misses by rounding (a tangent's angle is good to the square root of the
 * precision, and a subproblem after it near its own edge -- a stretched elbow under a singular
 * shoulder or a nearly straight wrist -- misses by as much), placed as ik_all places it: where it
 * misses by at most bound (m and rad), PANDAF_RT_CLOSED_RESCUE more steps, damped as the IK's are (a
 * stretched elbow's radial miss, which a nearly undamped float step cannot take), then, where
 * its placement clamped an angle onto a limit, as many from the branch again with light's
 * damping, nearly undamped (the clamp leaves the rest a weakly determined direction to move
 * along -- a near-singular shoulder's q1 -- that a damped step covers a fraction of). Whether
 * it lands; q where it ends, residuals its misses there. */
static bool pandaf_rt_cf_rescue(const pandaf_rt_chain_t *chain, const pandaf_rt_ik_kernels_t *kernels,
                           pandaf_rt_eval_t fk, const pandaf_rt_real_t t[16],
                           const pandaf_rt_ik_settings_t *settings, const pandaf_rt_ik_settings_t *light,
                           const pandaf_rt_closed_form_t *g, const pandaf_rt_angle_t angles[6],
                           pandaf_rt_real_t bound, int given, pandaf_rt_real_t *q, pandaf_rt_real_t residuals[2])
{
    bool clamped, lands;
    (void)pandaf_rt_cf_place(chain, g, angles, NULL, false, q, &clamped);
    lands = pandaf_rt_polish(chain, kernels, fk, t, settings, 0, given, q, residuals);
    if (!lands && (residuals[0] <= bound) && (residuals[1] <= bound)) {
        lands = pandaf_rt_polish(chain, kernels, fk, t, settings, PANDAF_RT_CLOSED_RESCUE, given, q,
                            residuals);
        if (!lands && clamped) {
            (void)pandaf_rt_cf_place(chain, g, angles, NULL, false, q, &clamped);
            lands = pandaf_rt_polish(chain, kernels, fk, t, light, PANDAF_RT_CLOSED_RESCUE, given, q,
                                residuals);
        }
    }
    return lands;
}

/* ik_nearest where ik_all's placement landed (its second pass, its rescue): each angle of q moved
 * by whole turns to the one nearest q_near within the limits, kept where the kernels' check still
 * lands there (in float a whole turn rounds). (Placed nearest q_near
 * first, a polish can start at a limit that blocks its way: a stretched elbow at -2 pi.) */
static void pandaf_rt_cf_turn_near(const pandaf_rt_chain_t *chain, const pandaf_rt_ik_kernels_t *kernels,
                              pandaf_rt_eval_t fk, const pandaf_rt_real_t t[16],
                              const pandaf_rt_ik_settings_t *settings, const pandaf_rt_closed_form_t *g,
                              const pandaf_rt_real_t *near, int given, pandaf_rt_real_t *q)
{
    pandaf_rt_real_t moved[PANDAF_RT_NQ], residuals[2], x;
    bool any = false;
    int i;
    pandaf_rt_copy(q, moved, chain->nq);
    for (i = 0; i < g->n; ++i) {
        int k = g->joint[i];
        x = moved[k];
        /* (moved by whole turns, not by the rounding of a turn there and back) */
        if ((i != g->prismatic) &&
            pandaf_rt_cf_wrap_near(&x, chain->q_lower[k], chain->q_upper[k], near[k]) &&
            (pandaf_rt_abs(x - moved[k]) > PANDAF_RT_CF_PI)) {
            moved[k] = x;
            any = true;
        }
    }
    if (any && pandaf_rt_polish(chain, kernels, fk, t, settings, 0, given, moved, residuals)) {
        pandaf_rt_copy(moved, q, chain->nq);
    }
}

int pandaf_rt_ik_all(const pandaf_rt_chain_t *chain, const pandaf_rt_ik_kernels_t *kernels, pandaf_rt_eval_t fk,
                const pandaf_rt_closed_form_t *geometry, const pandaf_rt_ik_settings_t *settings,
                const pandaf_rt_real_t target[16], const pandaf_rt_real_t *q_rest,
                const pandaf_rt_real_t *q_near, pandaf_rt_real_t *solutions, int max_solutions, int *count)
{
    pandaf_rt_cf_branches_t branches;
    pandaf_rt_cf_answer_t answer;
    pandaf_rt_ik_settings_t own, rescue;
    pandaf_rt_closed_form_t held;
    const pandaf_rt_closed_form_t *g = geometry;
    pandaf_rt_real_t t[16], rt[9], r06[9], position[3], v[3], residuals[2];
    pandaf_rt_real_t q[PANDAF_RT_NQ], near_copy[PANDAF_RT_NQ];
    const pandaf_rt_real_t *near = NULL;   /* q_near's copy */
    pandaf_rt_real_t best_error = PANDAF_RT_HUGE, bound;
    int i, j, b, pass, nq = chain->nq;
    int given = -1;
    bool keep_nearest = q_near != NULL;
    if ((target == NULL) || (count == NULL) || ((solutions == NULL) && (max_solutions > 0)) ||
        ((geometry->given >= 0) && (q_rest == NULL))) {
        return PANDAF_RT_ERR_NULL;
    }
    *count = 0;
    if (max_solutions < 0) {
        return PANDAF_RT_ERR_OPTIONS;
    }
    if (!pandaf_rt_all_finite(target, 16) || ((q_rest != NULL) && !pandaf_rt_all_finite(q_rest, nq)) ||
        (keep_nearest && !pandaf_rt_all_finite(q_near, nq))) {
        return PANDAF_RT_ERR_NONFINITE;
    }
    if (!pandaf_rt_is_rigid(target)) {
        return PANDAF_RT_ERR_NOT_RIGID;
    }
    if (geometry->given >= 0) {
        given = geometry->joint[geometry->given];
        if ((q_rest[given] < chain->q_lower[given]) || (q_rest[given] > chain->q_upper[given])) {
            return PANDAF_RT_ERR_LIMITS;
        }
        pandaf_rt_cf_hold(geometry, q_rest[given], &held);
        g = &held;
    }
    /* the caller's settings, their tolerances no looser than PANDAF_RT_CLOSED_CHECK (below
     * PANDAF_RT_CLOSED_TOLERANCE by the FK kernels' own rounding: an answer within it by their FK is
     * within PANDAF_RT_CLOSED_TOLERANCE by the exact one) */
    own = *settings;
    own.tolerance_position = (own.tolerance_position < PANDAF_RT_CLOSED_CHECK)
                                 ? own.tolerance_position : PANDAF_RT_CLOSED_CHECK;
    own.tolerance_orientation = (own.tolerance_orientation < PANDAF_RT_CLOSED_CHECK)
                                    ? own.tolerance_orientation : PANDAF_RT_CLOSED_CHECK;
    settings = &own;
    /* every input read before solutions is written (they may alias it) */
    pandaf_rt_copy(target, t, 16);
    pandaf_rt_cf_orthonormal(t);
    if (keep_nearest) {
        pandaf_rt_copy(q_near, near_copy, nq);
        near = near_copy;
    }
    /* the other coordinates: q_rest's, else zero, clamped into the limits (place writes the
     * arm's) */
    for (i = 0; i < nq; ++i) {
        pandaf_rt_real_t x = (q_rest != NULL) ? q_rest[i] : PANDAF_RT_R(0.0);
        pandaf_rt_real_t lo = chain->q_lower[i], hi = chain->q_upper[i];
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
    pandaf_rt_cf_product_nt(rt, g->tool_rotation, r06);
    /* ik_nearest: a free joint at q_near's value, each angle at its turn nearest q_near's
     * (within the slack of a limit) first; where no branch then reaches (q_near's
     * representative leaves the joints after it no solution, an angle clamped off its check
     * at a singularity the polish cannot mend), ik_all's representatives, placement and polish,
     * each angle then turned nearest q_near's (pandaf_rt_cf_turn_near), so that ik_nearest reaches
     * exactly where ik_all does */
    /* a branch that misses by rounding is rescued (pandaf_rt_cf_rescue), also where other branches
     * landed: it is a solution of its own (the own state's branch; another's landing says
     * nothing of it) */
    bound = PANDAF_RT_CLOSED_RESCUE_MISS * (PANDAF_RT_R(1.0) + pandaf_rt_cf_norm(t + 12));
    rescue = own;
    rescue.damping = (own.damping < PANDAF_RT_CLOSED_RESCUE_DAMPING) ? own.damping
                                                                 : PANDAF_RT_CLOSED_RESCUE_DAMPING;
    answer.nq = nq;
    answer.max = max_solutions;
    answer.near = near;
    answer.found = 0;
    answer.reachable = false;
    answer.best_distance = PANDAF_RT_HUGE;
    for (pass = 0; (pass < (keep_nearest ? 2 : 1)) && !answer.reachable; ++pass) {
        branches.count = 0;
        branches.settings = settings;
        branches.lower = chain->q_lower;
        branches.upper = chain->q_upper;
        branches.near = (pass == 0) ? near : NULL;
        if (g->method == PANDAF_RT_CLOSED_THREE_PARALLEL) {
            pandaf_rt_cf_apply(r06, false, g->p6t, v);
            for (i = 0; i < 3; ++i) {
                v[i] = position[i] - g->p01[i] - v[i];
            }
            pandaf_rt_cf_three_parallel(g, r06, v, position, &branches);
        } else if (g->method == PANDAF_RT_CLOSED_SPHERICAL_WRIST) {
            pandaf_rt_cf_across(g->h[5], branches.across6);
            pandaf_rt_cf_spherical_wrist(g, r06, position, &branches);
        } else if (g->method == PANDAF_RT_CLOSED_SPHERICAL_WRIST_MEET) {
            pandaf_rt_cf_across(g->h[5], branches.across6);
            pandaf_rt_cf_spherical_wrist_meet(g, r06, position, &branches);
        } else {
            pandaf_rt_cf_planar(g, r06, position, &branches);
        }
        for (b = 0; b < branches.count; ++b) {
            bool lands, placed, clamped;
            /* (the second pass places and polishes as ik_all does, then turns nearest q_near) */
            lands = pandaf_rt_cf_settle(chain, kernels, fk, t, settings, g, &branches, b,
                                   (pass == 0) ? near : NULL, false, given, q, &placed, &clamped);
            /* a turn within the slack beyond a limit, nearest q_near, that the polish does not
             * bring back from its clamp: the turn within the limits */
            if (placed && !lands && clamped && (pass == 0) && keep_nearest) {
                lands = pandaf_rt_cf_settle(chain, kernels, fk, t, settings, g, &branches, b, near,
                                       true, given, q, &placed, &clamped);
            }
            if (lands && (pass > 0)) {
                pandaf_rt_cf_turn_near(chain, kernels, fk, t, settings, g, near, given, q);
            }
            if (!placed) {
                continue;
            }
            if (!lands) {
                /* in its place in the branch order (ik_nearest then turns it nearest q_near) */
                lands = pandaf_rt_cf_rescue(chain, kernels, fk, t, settings, &rescue, g,
                                       branches.q[b], bound, given, q, residuals);
                if (lands && keep_nearest) {
                    pandaf_rt_cf_turn_near(chain, kernels, fk, t, settings, g, near, given, q);
                }
            }
            if (lands) {
                pandaf_rt_cf_keep(&answer, g, q, solutions);
            } else if (!answer.reachable && (max_solutions > 0) && (residuals[0] < best_error)) {
                /* none landed so far: the least-squares closest, by its position error (a
                 * solution landing later is written over it) */
                best_error = residuals[0];
                pandaf_rt_copy(q, solutions, nq);
            } else {
                /* neither */
            }
        }
    }
    *count = answer.found;
    return answer.reachable ? PANDAF_RT_OK : PANDAF_RT_ERR_UNREACHABLE;
}
