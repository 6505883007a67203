/* Part of the C runtime of tripgen 0.1.0, copied for excavator_closure.h with its prefix. Do not edit. */
/* excavator_closure_rt_closed.c: every inverse-kinematics solution of an arm in closed form, from the canonical
 * geometric subproblems (Paden-Kahan, numbered as IK-Geo's), for the decoupled cases most arms
 * have -- written once against a geometry descriptor (excavator_closure_rt_closed_form_t) that the generator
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
 * such a wrist), and for a 7R arm with one joint given (excavator_closure_rt_cf_hold turns the joints after it).
 * Each branch's first solution is the angle base + spread, its second base - spread; each angle
 * in [-pi, pi) where that lies within its limits, else the nearest turn of it within. Angles
 * travel with their sine and cosine, which the subproblems give algebraically, so rotations cost
 * no trigonometry; a joint whose axis is a coordinate axis (the descriptor's axis codes) turns in
 * its plane, and a branch whose angle has no turn within its joint's limits is left as soon as
 * that angle is known, with every branch below it. Every branch solution is checked by the arm's
 * product of exponentials against the target (excavator_closure_rt_cf_frame_t) and wrapped into the joint limits
 * by whole turns; one outside the IK's tolerances (a branch through a tangent, rounding at the
 * workspace's edge) is checked and polished with the chain's own kernels (excavator_closure_rt_polish, at most
 * EXCAVATOR_CLOSURE_RT_CLOSED_POLISH Newton steps, a given joint held) or dropped. tripgen.closed_form (solver.py)
 * is the Python reference, branch for branch.
 *
 * The edges. The angle returned is the angle checked: each carries the sine and cosine its
 * check used, its theta their atan2 (a subproblem 1 of two vectors on its axis gives 0, not the
 * atan2(+-0, -0) = +-pi of its zero components). Each subproblem 4 solves for the joint before
 * the axis whose alignment makes the branch singular (q6 before q5, q4 before q5, q1 before q2):
 * near the singularity it stays well conditioned, and at it (EXCAVATOR_CLOSURE_RT_CLOSED_FREE) that joint is free
 * -- a straight wrist, a wrist centre on axis 1 -- and takes a representative: q_near's
 * (ik_nearest), else 0, moved where the joints after it reach and fit their limits (a straight
 * wrist's two aligned joints both: excavator_closure_rt_cf_pair; three parallel axes' elbow:
 * excavator_closure_rt_cf_straight_ur; a singular shoulder's q5, or q4 along axis 1: excavator_closure_rt_cf_free_shoulder).
 * Two angles closer than rounding decides (EXCAVATOR_CLOSURE_RT_CLOSED_TANGENT) are the tangent's one. An angle
 * within EXCAVATOR_CLOSURE_RT_CLOSED_SLACK outside a limit (a state at its limit, computed with rounding) is
 * clamped onto it, and its solution checked by the kernels. Branches that miss by at most
 * EXCAVATOR_CLOSURE_RT_CLOSED_RESCUE_MISS get EXCAVATOR_CLOSURE_RT_CLOSED_RESCUE more steps: a tangent's
 * angle is good to the square root of the precision only, and a subproblem after it near its own
 * edge (a stretched elbow under a singular shoulder, in float) misses by as much. Every input is
 * read before an output is written. */
#include <math.h>

#include "excavator_closure_rt.h"

#define EXCAVATOR_CLOSURE_RT_CF_PI EXCAVATOR_CLOSURE_RT_R(3.14159265358979323846)
/* below this a vector's length is no direction (its reciprocal stays finite in float) */
#define EXCAVATOR_CLOSURE_RT_CF_TINY EXCAVATOR_CLOSURE_RT_R(1e-30)

/* an angle with its sine and cosine */
typedef struct {
    excavator_closure_rt_real_t theta, s, c;
} excavator_closure_rt_angle_t;

/* ---- 3-vectors and rotations (row-major 3 x 3) ---------------------------------------------- */

static inline excavator_closure_rt_real_t excavator_closure_rt_cf_dot(const excavator_closure_rt_real_t a[3], const excavator_closure_rt_real_t b[3])
{
    return (a[0] * b[0]) + (a[1] * b[1]) + (a[2] * b[2]);
}

static inline void excavator_closure_rt_cf_cross(const excavator_closure_rt_real_t a[3], const excavator_closure_rt_real_t b[3], excavator_closure_rt_real_t out[3])
{
    out[0] = (a[1] * b[2]) - (a[2] * b[1]);
    out[1] = (a[2] * b[0]) - (a[0] * b[2]);
    out[2] = (a[0] * b[1]) - (a[1] * b[0]);
}

static excavator_closure_rt_real_t excavator_closure_rt_cf_norm(const excavator_closure_rt_real_t a[3])
{
    return EXCAVATOR_CLOSURE_RT_SQRT(excavator_closure_rt_cf_dot(a, a));
}

/* out = m v (transpose: m^T v) */
static inline void excavator_closure_rt_cf_apply(const excavator_closure_rt_real_t m[9], bool transpose, const excavator_closure_rt_real_t v[3],
                                 excavator_closure_rt_real_t out[3])
{
    if (transpose) {
        out[0] = (m[0] * v[0]) + (m[3] * v[1]) + (m[6] * v[2]);
        out[1] = (m[1] * v[0]) + (m[4] * v[1]) + (m[7] * v[2]);
        out[2] = (m[2] * v[0]) + (m[5] * v[1]) + (m[8] * v[2]);
    } else {
        out[0] = (m[0] * v[0]) + (m[1] * v[1]) + (m[2] * v[2]);
        out[1] = (m[3] * v[0]) + (m[4] * v[1]) + (m[5] * v[2]);
        out[2] = (m[6] * v[0]) + (m[7] * v[1]) + (m[8] * v[2]);
    }
}

/* out = a b, a^T b and a b^T (row-major 3 x 3) */
static void excavator_closure_rt_cf_product(const excavator_closure_rt_real_t a[9], const excavator_closure_rt_real_t b[9], excavator_closure_rt_real_t out[9])
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            out[(3 * i) + j] = (a[3 * i] * b[j]) + (a[(3 * i) + 1] * b[3 + j]) +
                               (a[(3 * i) + 2] * b[6 + j]);
        }
    }
}

static void excavator_closure_rt_cf_product_tn(const excavator_closure_rt_real_t a[9], const excavator_closure_rt_real_t b[9], excavator_closure_rt_real_t out[9])
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            out[(3 * i) + j] = (a[i] * b[j]) + (a[3 + i] * b[3 + j]) + (a[6 + i] * b[6 + j]);
        }
    }
}

static void excavator_closure_rt_cf_product_nt(const excavator_closure_rt_real_t a[9], const excavator_closure_rt_real_t b[9], excavator_closure_rt_real_t out[9])
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            out[(3 * i) + j] = (a[3 * i] * b[3 * j]) + (a[(3 * i) + 1] * b[(3 * j) + 1]) +
                               (a[(3 * i) + 2] * b[(3 * j) + 2]);
        }
    }
}

/* The coordinate axis +-e_i of code +-(i + 1), by code + 3: a positive turn about it moves
 * component first towards second, by the angle's sine times sign (tables, not a switch: an
 * indirect jump per turn costs more than the turn) */
static const int excavator_closure_rt_cf_first[7] = { 0, 2, 1, 0, 1, 2, 0 };
static const int excavator_closure_rt_cf_second[7] = { 1, 0, 2, 0, 2, 0, 1 };
static const excavator_closure_rt_real_t excavator_closure_rt_cf_sign[7] = { EXCAVATOR_CLOSURE_RT_R(-1.0), EXCAVATOR_CLOSURE_RT_R(-1.0), EXCAVATOR_CLOSURE_RT_R(-1.0), EXCAVATOR_CLOSURE_RT_R(0.0),
                                             EXCAVATOR_CLOSURE_RT_R(1.0), EXCAVATOR_CLOSURE_RT_R(1.0), EXCAVATOR_CLOSURE_RT_R(1.0) };

/* R(h_i, a) of joint i of g (row-major; Rodrigues: I + sin K + (1 - cos) K^2, or the plane
 * rotation of a coordinate axis) */
static inline void excavator_closure_rt_cf_rotation(const excavator_closure_rt_closed_form_t *g, int i, const excavator_closure_rt_angle_t *a,
                                    excavator_closure_rt_real_t r[9])
{
    const excavator_closure_rt_real_t *k = g->h[i];
    excavator_closure_rt_real_t s = a->s, c = a->c, v = EXCAVATOR_CLOSURE_RT_R(1.0) - a->c;
    int code = g->axis[i];
    if (code != 0) {
        int j;
        s *= excavator_closure_rt_cf_sign[code + 3];
        for (j = 0; j < 9; ++j) {
            r[j] = EXCAVATOR_CLOSURE_RT_R(0.0);
        }
        switch ((code > 0) ? code : -code) {   /* (fixed places: r stays in registers) */
        case 1:
            r[0] = EXCAVATOR_CLOSURE_RT_R(1.0);
            r[4] = c;
            r[5] = -s;
            r[7] = s;
            r[8] = c;
            break;
        case 2:
            r[0] = c;
            r[2] = s;
            r[4] = EXCAVATOR_CLOSURE_RT_R(1.0);
            r[6] = -s;
            r[8] = c;
            break;
        default:
            r[0] = c;
            r[1] = -s;
            r[3] = s;
            r[4] = c;
            r[8] = EXCAVATOR_CLOSURE_RT_R(1.0);
            break;
        }
        return;
    }
    r[0] = c + (v * k[0] * k[0]);
    r[1] = (v * k[0] * k[1]) - (s * k[2]);
    r[2] = (v * k[0] * k[2]) + (s * k[1]);
    r[3] = (v * k[1] * k[0]) + (s * k[2]);
    r[4] = c + (v * k[1] * k[1]);
    r[5] = (v * k[1] * k[2]) - (s * k[0]);
    r[6] = (v * k[2] * k[0]) - (s * k[1]);
    r[7] = (v * k[2] * k[1]) + (s * k[0]);
    r[8] = c + (v * k[2] * k[2]);
}

/* the code of g's axis h (excavator_closure_rt_closed_form_t.axis): +-(i + 1) where h is exactly +-e_i, else 0 */
static int excavator_closure_rt_cf_axis_code(const excavator_closure_rt_real_t h[3])
{
    int i, code = 0;
    for (i = 0; i < 3; ++i) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        if ((h[j] == EXCAVATOR_CLOSURE_RT_R(0.0)) && (h[k] == EXCAVATOR_CLOSURE_RT_R(0.0)) && (excavator_closure_rt_abs(h[i]) == EXCAVATOR_CLOSURE_RT_R(1.0))) {
            code = (h[i] > EXCAVATOR_CLOSURE_RT_R(0.0)) ? (i + 1) : -(i + 1);
        }
    }
    return code;
}

static excavator_closure_rt_angle_t excavator_closure_rt_cf_negated(excavator_closure_rt_angle_t a)
{
    excavator_closure_rt_angle_t out;
    out.theta = -a.theta;
    out.s = -a.s;
    out.c = a.c;
    return out;
}

static excavator_closure_rt_real_t excavator_closure_rt_cf_max(excavator_closure_rt_real_t a, excavator_closure_rt_real_t b)
{
    return (a > b) ? a : b;
}

/* a unit vector across the unit axis k */
static void excavator_closure_rt_cf_across(const excavator_closure_rt_real_t k[3], excavator_closure_rt_real_t x[3])
{
    excavator_closure_rt_real_t d, n;
    int i;
    x[0] = (excavator_closure_rt_abs(k[0]) < EXCAVATOR_CLOSURE_RT_R(0.9)) ? EXCAVATOR_CLOSURE_RT_R(1.0) : EXCAVATOR_CLOSURE_RT_R(0.0);
    x[1] = EXCAVATOR_CLOSURE_RT_R(1.0) - x[0];
    x[2] = EXCAVATOR_CLOSURE_RT_R(0.0);
    d = excavator_closure_rt_cf_dot(x, k);
    for (i = 0; i < 3; ++i) {
        x[i] -= d * k[i];
    }
    n = EXCAVATOR_CLOSURE_RT_R(1.0) / excavator_closure_rt_cf_norm(x);
    for (i = 0; i < 3; ++i) {
        x[i] *= n;
    }
}

/* ---- the subproblems ------------------------------------------------------------------------ */

/* an angle from its sine and cosine (one libm call each, or the float kernels' sincos) */
static excavator_closure_rt_angle_t excavator_closure_rt_cf_angle(excavator_closure_rt_real_t theta)
{
    excavator_closure_rt_angle_t a;
    a.theta = theta;
#if EXCAVATOR_CLOSURE_RT_FAST_TRIG
    excavator_closure_rt_sincos(theta, &a.s, &a.c);
#else
    a.s = sin(theta);
    a.c = cos(theta);
#endif
    return a;
}

/* the angle of (c, s) = (x, y) / |(x, y)|, its theta atan2 of that very sine and cosine (so the
 * angle returned is the one a check by s and c passes); zero where (x, y) has no direction (p1
 * or p2 on the axis: every angle is as close) */
static excavator_closure_rt_angle_t excavator_closure_rt_cf_direction(excavator_closure_rt_real_t x, excavator_closure_rt_real_t y)
{
    excavator_closure_rt_angle_t out;
    excavator_closure_rt_real_t n = EXCAVATOR_CLOSURE_RT_SQRT((x * x) + (y * y));
    if (n > EXCAVATOR_CLOSURE_RT_CF_TINY) {
        excavator_closure_rt_real_t inverse = EXCAVATOR_CLOSURE_RT_R(1.0) / n;
        out.s = y * inverse;
        out.c = x * inverse;
        out.theta = EXCAVATOR_CLOSURE_RT_ATAN2(out.s, out.c);
    } else {
        out.theta = EXCAVATOR_CLOSURE_RT_R(0.0);
        out.s = EXCAVATOR_CLOSURE_RT_R(0.0);
        out.c = EXCAVATOR_CLOSURE_RT_R(1.0);
    }
    return out;
}

/* Subproblem 1: the angle with R(k, theta) p1 closest to p2, k joint i's axis: atan2 of
 * k.(a x b) and a.b for the parts a, b of p1, p2 across k (k.(a x b) = k.(p1 x p2), a.b = p1.p2 -
 * (k.p1)(k.p2)); about a coordinate axis, of the two components across it. */
static excavator_closure_rt_angle_t excavator_closure_rt_sp1(const excavator_closure_rt_closed_form_t *g, int i, const excavator_closure_rt_real_t p1[3],
                             const excavator_closure_rt_real_t p2[3])
{
    const excavator_closure_rt_real_t *k = g->h[i];
    excavator_closure_rt_real_t c[3], x, y;
    int code = g->axis[i];
    if (code != 0) {
        int first = excavator_closure_rt_cf_first[code + 3], second = excavator_closure_rt_cf_second[code + 3];
        y = excavator_closure_rt_cf_sign[code + 3] * ((p1[first] * p2[second]) - (p1[second] * p2[first]));
        x = (p1[first] * p2[first]) + (p1[second] * p2[second]);
    } else {
        excavator_closure_rt_cf_cross(p1, p2, c);
        y = excavator_closure_rt_cf_dot(k, c);
        x = excavator_closure_rt_cf_dot(p1, p2) - (excavator_closure_rt_cf_dot(k, p1) * excavator_closure_rt_cf_dot(k, p2));
    }
    return excavator_closure_rt_cf_direction(x, y);
}

/* h^T R(k, theta) p = a cos(theta) + b sin(theta) + c, k joint j's axis: a = h.(p across k),
 * b = h.(k x p), c = (h.k)(k.p) (about a coordinate axis, from the components across and
 * along it) */
static void excavator_closure_rt_cf_harmonic(const excavator_closure_rt_closed_form_t *g, int j, const excavator_closure_rt_real_t h[3],
                             const excavator_closure_rt_real_t p[3], excavator_closure_rt_real_t abc[3])
{
    const excavator_closure_rt_real_t *k = g->h[j];
    excavator_closure_rt_real_t kp, perpendicular[3], kxp[3];
    int i, code = g->axis[j];
    if (code != 0) {
        int first = excavator_closure_rt_cf_first[code + 3], second = excavator_closure_rt_cf_second[code + 3];
        int along = ((code > 0) ? code : -code) - 1;
        abc[0] = (h[first] * p[first]) + (h[second] * p[second]);
        abc[1] = excavator_closure_rt_cf_sign[code + 3] * ((h[second] * p[first]) - (h[first] * p[second]));
        abc[2] = h[along] * p[along];
    } else {
        kp = excavator_closure_rt_cf_dot(k, p);
        for (i = 0; i < 3; ++i) {
            perpendicular[i] = p[i] - (kp * k[i]);
        }
        excavator_closure_rt_cf_cross(k, p, kxp);
        abc[0] = excavator_closure_rt_cf_dot(h, perpendicular);
        abc[1] = excavator_closure_rt_cf_dot(h, kxp);
        abc[2] = excavator_closure_rt_cf_dot(h, k) * kp;
    }
}

/* |v| bounded cheaply from above (within sqrt(3)): the size of the terms a product with v rounds */
static excavator_closure_rt_real_t excavator_closure_rt_cf_size(const excavator_closure_rt_real_t v[3])
{
    return (excavator_closure_rt_abs(v[0]) + excavator_closure_rt_abs(v[1])) + excavator_closure_rt_abs(v[2]);
}

/* Subproblem 4: the angles (two, one at the tangent) with h^T R(k, theta) p = d, k joint j's
 * axis, d_size the size of the terms d was computed from (subproblem 3's squared lengths, else 0);
 * the count, in *exact whether they solve it (else the one angle nearest to it), and in
 * *singular whether the angle is free: h^T R p moves by less than EXCAVATOR_CLOSURE_RT_CLOSED_FREE (relative to the
 * arm) as theta turns, so that any angle solves it as well as another (a singular branch: the
 * caller picks its representative; theta[0] is 0). */
static int excavator_closure_rt_sp4(const excavator_closure_rt_closed_form_t *g, int j, const excavator_closure_rt_real_t h[3],
                    const excavator_closure_rt_real_t p[3], excavator_closure_rt_real_t d, excavator_closure_rt_real_t d_size,
                    excavator_closure_rt_angle_t theta[2], bool *exact, bool *singular)
{
    excavator_closure_rt_real_t abc[3], a, b, c, r, rest, base, scale, rounded;
    excavator_closure_rt_real_t cb, sb, cs, ss, spread, inverse;
    excavator_closure_rt_cf_harmonic(g, j, h, p, abc);
    a = abc[0];
    b = abc[1];
    c = abc[2];
    r = EXCAVATOR_CLOSURE_RT_SQRT((a * a) + (b * b));
    rest = d - c;
    scale = excavator_closure_rt_cf_max(EXCAVATOR_CLOSURE_RT_R(1.0), excavator_closure_rt_cf_max(excavator_closure_rt_abs(d), r + excavator_closure_rt_abs(c)));
    *singular = r <= (EXCAVATOR_CLOSURE_RT_CLOSED_FREE * scale);
    if (*singular) {
        theta[0].theta = EXCAVATOR_CLOSURE_RT_R(0.0);
        theta[0].s = EXCAVATOR_CLOSURE_RT_R(0.0);
        theta[0].c = EXCAVATOR_CLOSURE_RT_R(1.0);
        *exact = excavator_closure_rt_abs(rest) <= (EXCAVATOR_CLOSURE_RT_CLOSED_EXACT * scale);
        return 1;
    }
    inverse = EXCAVATOR_CLOSURE_RT_R(1.0) / r;
    cb = a * inverse;
    sb = b * inverse;
    base = EXCAVATOR_CLOSURE_RT_ATAN2(sb, cb);   /* (of the sine and cosine the angles carry) */
    /* at the tangent (the elbow stretched or folded) one angle, also where the two lie so close
     * that their middle's residual, r - |rest|, is within EXCAVATOR_CLOSURE_RT_CLOSED_TANGENT of the terms it was
     * rounded from (their rounding then decides the spread, of the order of its square root, not
     * the target; relative to the terms, not to the arm: an elbow's squared lengths are a tenth
     * of the arm's size, and a zone that wide merges two solutions float tells apart) */
    rounded = excavator_closure_rt_cf_max(excavator_closure_rt_cf_size(h) * excavator_closure_rt_cf_size(p), excavator_closure_rt_cf_max(excavator_closure_rt_abs(d), d_size));
    if ((r - excavator_closure_rt_abs(rest)) <= (EXCAVATOR_CLOSURE_RT_CLOSED_TANGENT * rounded)) {
        bool positive = rest > EXCAVATOR_CLOSURE_RT_R(0.0);
        theta[0].theta = positive ? base : (base + EXCAVATOR_CLOSURE_RT_CF_PI);
        theta[0].s = positive ? sb : -sb;
        theta[0].c = positive ? cb : -cb;
        *exact = (excavator_closure_rt_abs(rest) - r) <= (EXCAVATOR_CLOSURE_RT_CLOSED_EXACT * scale);
        return 1;
    }
    *exact = true;
    /* acos(rest / r) = atan2(sqrt(r^2 - rest^2), rest) */
    ss = EXCAVATOR_CLOSURE_RT_SQRT((r - rest) * (r + rest)) * inverse;
    cs = rest * inverse;
    spread = EXCAVATOR_CLOSURE_RT_ATAN2(ss, cs);
    theta[0].theta = base + spread;
    theta[0].s = (sb * cs) + (cb * ss);
    theta[0].c = (cb * cs) - (sb * ss);
    theta[1].theta = base - spread;
    theta[1].s = (sb * cs) - (cb * ss);
    theta[1].c = (cb * cs) + (sb * ss);
    return 2;
}

/* Subproblem 3: the angles with |R(k, theta) p1 - p2| = d, k joint j's axis, from d2 = d^2 (the
 * caller's squared norm: no square root), as subproblem 4 of p2^T R p1 = (|p1|^2 + |p2|^2 -
 * d^2) / 2. */
static int excavator_closure_rt_sp3(const excavator_closure_rt_closed_form_t *g, int j, const excavator_closure_rt_real_t p1[3],
                    const excavator_closure_rt_real_t p2[3], excavator_closure_rt_real_t d2, excavator_closure_rt_angle_t theta[2], bool *exact)
{
    bool singular;   /* (only where a link lies along its axis: no arm's elbow) */
    excavator_closure_rt_real_t squares = excavator_closure_rt_cf_dot(p1, p1) + excavator_closure_rt_cf_dot(p2, p2);
    return excavator_closure_rt_sp4(g, j, p2, p1, EXCAVATOR_CLOSURE_RT_R(0.5) * (squares - d2), EXCAVATOR_CLOSURE_RT_R(0.5) * (squares + d2),
                    theta, exact, &singular);
}

/* ---- the two decoupled cases: their branch solutions, in joint order ----------------------- */

typedef struct {
    excavator_closure_rt_angle_t q[EXCAVATOR_CLOSURE_RT_CLOSED_MAX][6];
    bool exact[EXCAVATOR_CLOSURE_RT_CLOSED_MAX];     /* its subproblems solved exactly */
    bool lands[EXCAVATOR_CLOSURE_RT_CLOSED_MAX];     /* its product of exponentials reaches the target */
    int count;
    const excavator_closure_rt_ik_settings_t *settings;   /* the tolerances of lands */
    const excavator_closure_rt_real_t *lower, *upper;     /* the robot's q limits */
    const excavator_closure_rt_real_t *near;              /* ik_nearest's q_near (a free joint's choice), or NULL */
    excavator_closure_rt_real_t across6[3];               /* spherical wrists: a unit vector across axis 6 */
} excavator_closure_rt_cf_branches_t;

/* The check of a branch: the arm's product of exponentials from the tip (Horner) down to a joint
 * f -- the tool's offset from joint f - 1's point (f = 0: the base's origin) and two columns of
 * the rotation, in the frame after the joints before f -- against the target in that frame. The
 * joints before f rotate it rigidly, so it is the whole check; the solvers share the tip's part
 * between branches that share those angles. |dx|^2 + |dy|^2 >= (2 sin(angle/2))^2 bounds the
 * rotation error's angle from above. */
typedef struct {
    excavator_closure_rt_real_t point[3], x[3], y[3];
} excavator_closure_rt_cf_frame_t;

static void excavator_closure_rt_cf_tip(const excavator_closure_rt_closed_form_t *g, excavator_closure_rt_cf_frame_t *t)
{
    int i;
    for (i = 0; i < 3; ++i) {
        t->point[i] = g->p6t[i];
        t->x[i] = (i == 0) ? EXCAVATOR_CLOSURE_RT_R(1.0) : EXCAVATOR_CLOSURE_RT_R(0.0);
        t->y[i] = (i == 1) ? EXCAVATOR_CLOSURE_RT_R(1.0) : EXCAVATOR_CLOSURE_RT_R(0.0);
    }
}

/* v turned by a about the coordinate axis of code (in place) */
static inline void excavator_closure_rt_cf_axis_turn(int code, const excavator_closure_rt_angle_t *a, excavator_closure_rt_real_t v[3])
{
    int first = excavator_closure_rt_cf_first[code + 3], second = excavator_closure_rt_cf_second[code + 3];
    excavator_closure_rt_real_t s = excavator_closure_rt_cf_sign[code + 3] * a->s, c = a->c, x = v[first], y = v[second];
    v[first] = (c * x) - (s * y);
    v[second] = (s * x) + (c * y);
}

/* v rotated about joint i's axis k by a (in place): v c + (k x v) s + k (k.v)(1 - c) */
static inline void excavator_closure_rt_cf_rotate(const excavator_closure_rt_closed_form_t *g, int i, const excavator_closure_rt_angle_t *a,
                                  excavator_closure_rt_real_t v[3])
{
    const excavator_closure_rt_real_t *k = g->h[i];
    excavator_closure_rt_real_t kxv[3], along;
    int j;
    if (g->axis[i] != 0) {
        excavator_closure_rt_cf_axis_turn(g->axis[i], a, v);
        return;
    }
    along = excavator_closure_rt_cf_dot(k, v) * (EXCAVATOR_CLOSURE_RT_R(1.0) - a->c);
    excavator_closure_rt_cf_cross(k, v, kxv);
    for (j = 0; j < 3; ++j) {
        v[j] = (v[j] * a->c) + (kxv[j] * a->s) + (k[j] * along);
    }
}

/* v = r v in place */
static inline void excavator_closure_rt_cf_turn(const excavator_closure_rt_real_t r[9], excavator_closure_rt_real_t v[3])
{
    excavator_closure_rt_real_t a = v[0], b = v[1], c = v[2];
    v[0] = (r[0] * a) + (r[1] * b) + (r[2] * c);
    v[1] = (r[3] * a) + (r[4] * b) + (r[5] * c);
    v[2] = (r[6] * a) + (r[7] * b) + (r[8] * c);
}

/* t through joints last down to first: each rotates it (its point only, if point_only), then
 * its offset from the joint before */
static void excavator_closure_rt_cf_tail(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_angle_t q[6], int last, int first,
                         bool point_only, excavator_closure_rt_cf_frame_t *t)
{
    excavator_closure_rt_real_t r[9];
    int i, j;
    for (i = last; i >= first; --i) {
        const excavator_closure_rt_real_t *offset = (i > 0) ? g->p[i - 1] : g->p01;
        if (i == g->prismatic) {
            for (j = 0; j < 3; ++j) {
                t->point[j] += q[i].theta * g->h[i][j];   /* a slide along its axis */
            }
        } else if (g->axis[i] != 0) {
            excavator_closure_rt_cf_axis_turn(g->axis[i], &q[i], t->point);
            if (!point_only) {
                excavator_closure_rt_cf_axis_turn(g->axis[i], &q[i], t->x);
                excavator_closure_rt_cf_axis_turn(g->axis[i], &q[i], t->y);
            }
        } else {
            excavator_closure_rt_cf_rotation(g, i, &q[i], r);
            excavator_closure_rt_cf_turn(r, t->point);
            if (!point_only) {
                excavator_closure_rt_cf_turn(r, t->x);
                excavator_closure_rt_cf_turn(r, t->y);
            }
        }
        for (j = 0; j < 3; ++j) {
            t->point[j] += offset[j];
        }
    }
}

/* the target in the frame after the joints before f: rotation rpre (row-major) of theirs, origin
 * joint f - 1's point */
static void excavator_closure_rt_cf_expect(const excavator_closure_rt_real_t rpre[9], const excavator_closure_rt_real_t origin[3],
                           const excavator_closure_rt_real_t r06[9], const excavator_closure_rt_real_t position[3],
                           excavator_closure_rt_cf_frame_t *want)
{
    excavator_closure_rt_real_t d[3], cx[3], cy[3];
    int i;
    for (i = 0; i < 3; ++i) {
        d[i] = position[i] - origin[i];
        cx[i] = r06[3 * i];
        cy[i] = r06[(3 * i) + 1];
    }
    excavator_closure_rt_cf_apply(rpre, true, d, want->point);
    excavator_closure_rt_cf_apply(rpre, true, cx, want->x);
    excavator_closure_rt_cf_apply(rpre, true, cy, want->y);
}

/* whether got's point reaches want's, and its x and y columns turn to want's */
static bool excavator_closure_rt_cf_reaches(const excavator_closure_rt_cf_frame_t *got, const excavator_closure_rt_cf_frame_t *want,
                            const excavator_closure_rt_ik_settings_t *settings)
{
    excavator_closure_rt_real_t d = EXCAVATOR_CLOSURE_RT_R(0.0);
    int j;
    for (j = 0; j < 3; ++j) {
        excavator_closure_rt_real_t dp = got->point[j] - want->point[j];
        d += dp * dp;
    }
    return d <= (settings->tolerance_position * settings->tolerance_position);
}

static bool excavator_closure_rt_cf_turns(const excavator_closure_rt_cf_frame_t *got, const excavator_closure_rt_cf_frame_t *want,
                          const excavator_closure_rt_ik_settings_t *settings)
{
    excavator_closure_rt_real_t e = EXCAVATOR_CLOSURE_RT_R(0.0);
    int j;
    for (j = 0; j < 3; ++j) {
        excavator_closure_rt_real_t dx = got->x[j] - want->x[j], dy = got->y[j] - want->y[j];
        e += (dx * dx) + (dy * dy);
    }
    return e <= (settings->tolerance_orientation * settings->tolerance_orientation);
}

static bool excavator_closure_rt_cf_lands(const excavator_closure_rt_cf_frame_t *got, const excavator_closure_rt_cf_frame_t *want,
                          const excavator_closure_rt_ik_settings_t *settings, bool position_only)
{
    return excavator_closure_rt_cf_reaches(got, want, settings) &&
           (position_only || excavator_closure_rt_cf_turns(got, want, settings));
}

static void excavator_closure_rt_cf_add(excavator_closure_rt_cf_branches_t *out, const excavator_closure_rt_angle_t q[6], bool exact, bool lands)
{
    int i;
    if (out->count < EXCAVATOR_CLOSURE_RT_CLOSED_MAX) {
        for (i = 0; i < 6; ++i) {
            out->q[out->count][i] = q[i];
        }
        out->exact[out->count] = exact;
        out->lands[out->count] = lands;
        ++out->count;
    }
}

/* a - b */
static excavator_closure_rt_angle_t excavator_closure_rt_cf_difference(excavator_closure_rt_angle_t a, excavator_closure_rt_angle_t b)
{
    excavator_closure_rt_angle_t out;
    out.theta = a.theta - b.theta;
    out.s = (a.s * b.c) - (a.c * b.s);
    out.c = (a.c * b.c) + (a.s * b.s);
    return out;
}

/* x in [-pi, pi) by whole turns (one turn, the common case, without floor) */
static inline excavator_closure_rt_real_t excavator_closure_rt_cf_principal(excavator_closure_rt_real_t x)
{
    const excavator_closure_rt_real_t turn = EXCAVATOR_CLOSURE_RT_R(2.0) * EXCAVATOR_CLOSURE_RT_CF_PI;
    excavator_closure_rt_real_t y = x;
    if (y >= EXCAVATOR_CLOSURE_RT_CF_PI) {
        y -= turn;
    } else if (y < -EXCAVATOR_CLOSURE_RT_CF_PI) {
        y += turn;
    } else {
        /* within */
    }
    if ((y < -EXCAVATOR_CLOSURE_RT_CF_PI) || (y >= EXCAVATOR_CLOSURE_RT_CF_PI)) {
        y = x - (turn * EXCAVATOR_CLOSURE_RT_FLOOR((x + EXCAVATOR_CLOSURE_RT_CF_PI) / turn));
    }
    return y;
}

/* value in [-pi, pi) if that lies within [lower, upper], else moved by whole turns to the
 * nearest value within them; false if no turn of it lies there. */
static inline bool excavator_closure_rt_cf_wrap(excavator_closure_rt_real_t *value, excavator_closure_rt_real_t lower, excavator_closure_rt_real_t upper)
{
    const excavator_closure_rt_real_t turn = EXCAVATOR_CLOSURE_RT_R(2.0) * EXCAVATOR_CLOSURE_RT_CF_PI;
    excavator_closure_rt_real_t x = excavator_closure_rt_cf_principal(*value);
    if (x < lower) {
        x += turn * EXCAVATOR_CLOSURE_RT_CEIL((lower - x) / turn);
    } else if (x > upper) {
        x -= turn * EXCAVATOR_CLOSURE_RT_CEIL((x - upper) / turn);
    } else {
        /* within */
    }
    if ((x < lower) || (x > upper)) {
        return false;
    }
    *value = x;
    return true;
}

/* [lower, upper] widened by EXCAVATOR_CLOSURE_RT_CLOSED_SLACK (relative to 1 + |limit|): an angle computed at a
 * limit lies within them by rounding, and is then clamped onto it (excavator_closure_rt_cf_place) */
static void excavator_closure_rt_cf_widen(excavator_closure_rt_real_t lower, excavator_closure_rt_real_t upper, excavator_closure_rt_real_t *lo, excavator_closure_rt_real_t *hi)
{
    *lo = lower - (EXCAVATOR_CLOSURE_RT_CLOSED_SLACK * (EXCAVATOR_CLOSURE_RT_R(1.0) + excavator_closure_rt_abs(lower)));
    *hi = upper + (EXCAVATOR_CLOSURE_RT_CLOSED_SLACK * (EXCAVATOR_CLOSURE_RT_R(1.0) + excavator_closure_rt_abs(upper)));
}

/* whether some turn of joint i's angle theta lies within its limits, widened by the slack (else
 * excavator_closure_rt_cf_place drops every solution of the branch, which the solvers then skip) */
static bool excavator_closure_rt_cf_fits(const excavator_closure_rt_cf_branches_t *out, const excavator_closure_rt_closed_form_t *g, int i,
                         excavator_closure_rt_real_t theta)
{
    int k = g->joint[i];
    excavator_closure_rt_real_t x = theta, lower = out->lower[k], upper = out->upper[k], lo, hi;
    bool fits;
    if (i == g->prismatic) {
        excavator_closure_rt_cf_widen(lower, upper, &lo, &hi);
        fits = (x >= lo) && (x <= hi);
    } else if ((lower <= -EXCAVATOR_CLOSURE_RT_CF_PI) && (upper >= EXCAVATOR_CLOSURE_RT_CF_PI)) {
        fits = true;   /* [-pi, pi) lies within */
    } else {
        fits = excavator_closure_rt_cf_wrap(&x, lower, upper);
        if (!fits) {
            excavator_closure_rt_cf_widen(lower, upper, &lo, &hi);
            fits = excavator_closure_rt_cf_wrap(&x, lo, hi);
        }
    }
    return fits;
}

/* The motion of joint j's subproblem 4, h^T R(k_j, theta) p (unit h and p), as theta turns: its
 * r = |(a, b)|. Where that is small but not free (a nearly straight wrist) the angle is
 * ill-conditioned, and moving it by delta turns the wrist by about r |delta| only: where r is
 * within sqrt(EXCAVATOR_CLOSURE_RT_CLOSED_EXACT), a move of it with r |delta| within EXCAVATOR_CLOSURE_RT_CLOSED_EXACT is tried
 * (excavator_closure_rt_cf_moved), the check deciding. */
static excavator_closure_rt_real_t excavator_closure_rt_cf_motion(const excavator_closure_rt_closed_form_t *g, int j, const excavator_closure_rt_real_t h[3],
                                  const excavator_closure_rt_real_t p[3])
{
    excavator_closure_rt_real_t abc[3];
    excavator_closure_rt_cf_harmonic(g, j, h, p, abc);
    return EXCAVATOR_CLOSURE_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
}

static bool excavator_closure_rt_cf_moved(excavator_closure_rt_real_t r, excavator_closure_rt_real_t from, excavator_closure_rt_real_t to)
{
    return (r * excavator_closure_rt_abs(excavator_closure_rt_cf_principal(to - from))) <= EXCAVATOR_CLOSURE_RT_CLOSED_EXACT;
}

static excavator_closure_rt_angle_t excavator_closure_rt_cf_zero(void)
{
    excavator_closure_rt_angle_t a;
    a.theta = EXCAVATOR_CLOSURE_RT_R(0.0);
    a.s = EXCAVATOR_CLOSURE_RT_R(0.0);
    a.c = EXCAVATOR_CLOSURE_RT_R(1.0);
    return a;
}

/* The representative of joint i's angle where its subproblem leaves it free (a singular
 * branch: every value reaches the target): q_near's (ik_nearest: the state nearest it is then
 * on the branch), else 0, by whole turns within the joint's limits (else its lower limit). */
static excavator_closure_rt_angle_t excavator_closure_rt_cf_preferred(const excavator_closure_rt_cf_branches_t *out, const excavator_closure_rt_closed_form_t *g,
                                      int i)
{
    int k = g->joint[i];
    excavator_closure_rt_real_t x = (out->near != NULL) ? out->near[k] : EXCAVATOR_CLOSURE_RT_R(0.0);
    if (!excavator_closure_rt_cf_wrap(&x, out->lower[k], out->upper[k])) {
        x = out->lower[k];   /* (a range narrower than a turn: finite) */
    }
    return (x == EXCAVATOR_CLOSURE_RT_R(0.0)) ? excavator_closure_rt_cf_zero() : excavator_closure_rt_cf_angle(x);
}

/* whether some turn of x lies within [lower, upper] widened by the slack (a free joint's choice
 * at a limit, computed with rounding, is then clamped onto it) */
static bool excavator_closure_rt_cf_within(excavator_closure_rt_real_t x, excavator_closure_rt_real_t lower, excavator_closure_rt_real_t upper)
{
    excavator_closure_rt_real_t y = x, lo, hi;
    excavator_closure_rt_cf_widen(lower, upper, &lo, &hi);
    return excavator_closure_rt_cf_wrap(&y, lo, hi);
}

/* A straight wrist's free q4 (axes 4 and 6 aligned, sigma = +-1 their relative direction: only
 * q4 + sigma q6 counts, and q6 = b0 - sigma q4): the value nearest pref, up to whole turns,
 * within q4's limits [lo_a, hi_a] with q6 within [lo_b, hi_b] -- pref itself, else an end of
 * one range that lies in the other; pref where the ranges leave none (*found false). */
static excavator_closure_rt_real_t excavator_closure_rt_cf_pair(excavator_closure_rt_real_t pref, excavator_closure_rt_real_t lo_a, excavator_closure_rt_real_t hi_a,
                                excavator_closure_rt_real_t b0, excavator_closure_rt_real_t sigma, excavator_closure_rt_real_t lo_b,
                                excavator_closure_rt_real_t hi_b, bool *found)
{
    excavator_closure_rt_real_t from, to, candidates[5], best = pref, nearest = EXCAVATOR_CLOSURE_RT_HUGE;
    int i;
    /* q6 within [lo_b, hi_b] <=> q4 within sigma (b0 - [lo_b, hi_b]) = [from, to] */
    if (sigma > EXCAVATOR_CLOSURE_RT_R(0.0)) {
        from = b0 - hi_b;
        to = b0 - lo_b;
    } else {
        from = lo_b - b0;
        to = hi_b - b0;
    }
    candidates[0] = pref;
    candidates[1] = lo_a;
    candidates[2] = hi_a;
    candidates[3] = from;
    candidates[4] = to;
    for (i = 0; i < 5; ++i) {
        excavator_closure_rt_real_t x = candidates[i];
        if ((isfinite(x) != 0) && excavator_closure_rt_cf_within(x, lo_a, hi_a) && excavator_closure_rt_cf_within(x, from, to)) {
            excavator_closure_rt_real_t d = excavator_closure_rt_abs(excavator_closure_rt_cf_principal(x - pref));
            if (d < nearest) {
                nearest = d;
                best = x;
            }
        }
    }
    *found = nearest < EXCAVATOR_CLOSURE_RT_HUGE;
    return best;
}

/* sign a (sign = +-1), its angle in [-pi, pi) by whole turns */
static excavator_closure_rt_angle_t excavator_closure_rt_cf_signed(excavator_closure_rt_real_t sign, excavator_closure_rt_angle_t a)
{
    excavator_closure_rt_angle_t out;
    out.theta = excavator_closure_rt_cf_principal(sign * a.theta);
    out.s = sign * a.s;
    out.c = a.c;
    return out;
}

/* a cos(phi) + b sin(phi) + c (abc) */
static excavator_closure_rt_real_t excavator_closure_rt_cf_harmonic_at(const excavator_closure_rt_real_t abc[3], excavator_closure_rt_real_t phi)
{
    excavator_closure_rt_angle_t at = excavator_closure_rt_cf_angle(phi);
    return (abc[0] * at.c) + (abc[1] * at.s) + abc[2];
}

/* the range [*low, *high] of a cos + b sin + c (abc) over the angles within [lower, upper] (up to
 * whole turns): its ends', and c -+ r where the extremes lie within */
static void excavator_closure_rt_cf_image(const excavator_closure_rt_real_t abc[3], excavator_closure_rt_real_t lower, excavator_closure_rt_real_t upper,
                          excavator_closure_rt_real_t *low, excavator_closure_rt_real_t *high)
{
    excavator_closure_rt_real_t r = EXCAVATOR_CLOSURE_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    excavator_closure_rt_real_t top = EXCAVATOR_CLOSURE_RT_ATAN2(abc[1], abc[0]), e1, e2;
    *low = abc[2] - r;
    *high = abc[2] + r;
    if ((upper - lower) < (EXCAVATOR_CLOSURE_RT_R(2.0) * EXCAVATOR_CLOSURE_RT_CF_PI)) {   /* (false where unbounded) */
        e1 = excavator_closure_rt_cf_harmonic_at(abc, lower);
        e2 = excavator_closure_rt_cf_harmonic_at(abc, upper);
        if (!excavator_closure_rt_cf_within(top, lower, upper)) {
            *high = excavator_closure_rt_cf_max(e1, e2);
        }
        if (!excavator_closure_rt_cf_within(top + EXCAVATOR_CLOSURE_RT_CF_PI, lower, upper)) {
            *low = (e1 < e2) ? e1 : e2;
        }
    }
}

/* A free joint i's value theta = offset + sign phi (sign = +-1) nearest pref, up to whole turns,
 * within the joint's limits and with f(phi) = a cos(phi) + b sin(phi) + c (abc) within
 * [lo, hi] -- what the joints after it need to reach and to fit their limits: pref where it
 * keeps both, else the nearest of the angles at which f meets lo or hi and of the limits that
 * keep both; pref where none does (the branch then misses). */
static excavator_closure_rt_angle_t excavator_closure_rt_cf_binding(const excavator_closure_rt_cf_branches_t *out, const excavator_closure_rt_closed_form_t *g,
                                    int i, excavator_closure_rt_real_t pref, excavator_closure_rt_real_t offset,
                                    excavator_closure_rt_real_t sign, const excavator_closure_rt_real_t abc[3], excavator_closure_rt_real_t lo,
                                    excavator_closure_rt_real_t hi)
{
    excavator_closure_rt_real_t candidates[7], bounds[2], r, base, margin, best = pref, nearest = EXCAVATOR_CLOSURE_RT_HUGE;
    excavator_closure_rt_real_t lower = out->lower[g->joint[i]], upper = out->upper[g->joint[i]];
    int n = 0, j;
    r = EXCAVATOR_CLOSURE_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    base = EXCAVATOR_CLOSURE_RT_ATAN2(abc[1], abc[0]);
    margin = EXCAVATOR_CLOSURE_RT_CLOSED_EXACT * excavator_closure_rt_cf_max(EXCAVATOR_CLOSURE_RT_R(1.0), r + excavator_closure_rt_abs(abc[2]));
    bounds[0] = lo;
    bounds[1] = hi;
    candidates[n] = pref;
    ++n;
    candidates[n] = lower;
    ++n;
    candidates[n] = upper;
    ++n;
    for (j = 0; j < 2; ++j) {
        excavator_closure_rt_real_t x = bounds[j] - abc[2];
        if ((r > EXCAVATOR_CLOSURE_RT_R(0.0)) && (excavator_closure_rt_abs(x) <= r)) {
            excavator_closure_rt_real_t spread = EXCAVATOR_CLOSURE_RT_ATAN2(EXCAVATOR_CLOSURE_RT_SQRT((r - x) * (r + x)), x);
            candidates[n] = offset + (sign * (base + spread));
            ++n;
            candidates[n] = offset + (sign * (base - spread));
            ++n;
        }
    }
    for (j = 0; j < n; ++j) {
        excavator_closure_rt_real_t t = candidates[j], f;
        if ((isfinite(t) != 0) && excavator_closure_rt_cf_within(t, lower, upper)) {
            f = excavator_closure_rt_cf_harmonic_at(abc, sign * (t - offset));
            if ((f >= (lo - margin)) && (f <= (hi + margin)) &&
                (excavator_closure_rt_abs(excavator_closure_rt_cf_principal(t - pref)) < nearest)) {
                nearest = excavator_closure_rt_abs(excavator_closure_rt_cf_principal(t - pref));
                best = t;
            }
        }
    }
    return (best == EXCAVATOR_CLOSURE_RT_R(0.0)) ? excavator_closure_rt_cf_zero() : excavator_closure_rt_cf_angle(excavator_closure_rt_cf_principal(best));
}

/* A straight wrist of three parallel axes' arm (axis 6 along axis 2, sigma = +-1 their relative
 * direction: q6 free, only q234 + sigma q6 counts): q6 pref (q_near's, else 0; a nearly
 * straight wrist's: its subproblem's, ill-conditioned) -- unless joint 4's
 * point, which q234 swings about joint 6's, then lies beyond the elbow's reach within its limits;
 * then the nearest q6 at which it is within. In the frame after joint 1 (z, p16_1 and x as
 * excavator_closure_rt_cf_three_parallel has them) the elbow needs |c - R(h2, q234) b| within the range of
 * |R3 p34 + p23| over q3's limits, for b = p45 + R5 p56 and c = R1^T p16 - p12:
 * c^T R(h2, q234) b within [lo, hi], with q234 = theta - sigma q6 for theta its value at
 * q6 = 0. */
static excavator_closure_rt_angle_t excavator_closure_rt_cf_straight_ur(const excavator_closure_rt_cf_branches_t *out, const excavator_closure_rt_closed_form_t *g,
                                        const excavator_closure_rt_real_t r1_r06[9], const excavator_closure_rt_real_t z[3],
                                        const excavator_closure_rt_real_t p16_1[3], const excavator_closure_rt_real_t x[3],
                                        excavator_closure_rt_real_t pref)
{
    excavator_closure_rt_angle_t q5, theta;
    excavator_closure_rt_real_t r5[9], v[3], u[3], b[3], c[3], p2[3], abc[3], lo, hi, low, high, both, sigma;
    int i;
    /* q5 and q234 at q6 = 0: R5 z = h2, R(h2, q234) x = R1^T R06 R5^T x */
    q5 = excavator_closure_rt_sp1(g, 4, z, g->h[1]);
    excavator_closure_rt_cf_rotation(g, 4, &q5, r5);
    excavator_closure_rt_cf_apply(r5, true, x, v);
    excavator_closure_rt_cf_apply(r1_r06, false, v, u);
    theta = excavator_closure_rt_sp1(g, 1, x, u);
    excavator_closure_rt_cf_apply(r5, false, g->p[4], b);
    for (i = 0; i < 3; ++i) {
        b[i] += g->p[3][i];
        c[i] = p16_1[i] - g->p[0][i];
        p2[i] = -g->p[1][i];
    }
    excavator_closure_rt_cf_apply(r5, false, g->h[5], v);
    sigma = (excavator_closure_rt_cf_dot(g->h[1], v) >= EXCAVATOR_CLOSURE_RT_R(0.0)) ? EXCAVATOR_CLOSURE_RT_R(1.0) : EXCAVATOR_CLOSURE_RT_R(-1.0);
    /* |R3 p34 + p23|^2 = |p34|^2 + |p23|^2 - 2 (-p23)^T R3 p34, the last over q3's limits in
     * [low, high] */
    excavator_closure_rt_cf_harmonic(g, 2, p2, g->p[2], abc);
    excavator_closure_rt_cf_image(abc, out->lower[g->joint[2]], out->upper[g->joint[2]], &low, &high);
    both = (excavator_closure_rt_cf_dot(c, c) + excavator_closure_rt_cf_dot(b, b)) -
           (excavator_closure_rt_cf_dot(g->p[2], g->p[2]) + excavator_closure_rt_cf_dot(g->p[1], g->p[1]));
    lo = (EXCAVATOR_CLOSURE_RT_R(0.5) * both) + low;
    hi = (EXCAVATOR_CLOSURE_RT_R(0.5) * both) + high;
    excavator_closure_rt_cf_harmonic(g, 1, c, b, abc);
    /* q6 = sigma theta - sigma q234 */
    return excavator_closure_rt_cf_binding(out, g, 5, pref, sigma * theta.theta, -sigma, abc, lo, hi);
}

/* A singular shoulder's q1 (the wrist centre, or the point from which the elbow reaches it, on
 * axis 1: q1 free, and q2, q3 do not depend on it): q_near's, else 0 -- unless the wrist's q5
 * then leaves its limits. q1 turns the target's axis 6, n = R06 h6, about axis 1 as the wrist
 * sees it: h4^T R(h5, q5) h6 = h4_1^T R(h1, -q1) n for h4_1 = R2 R3 h4, and q5's limits bound
 * the left side to its range over them. Where axis 4 lies along axis 1 (sigma = +-1 their
 * relative direction) q5 does not depend on q1 but q4 does, q4 = q4(0) - sigma q1: then q1
 * where q4 of one of the wrist's branches fits its limits (excavator_closure_rt_cf_pair). */
static excavator_closure_rt_angle_t excavator_closure_rt_cf_free_shoulder(const excavator_closure_rt_cf_branches_t *out,
                                          const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t r2[9],
                                          const excavator_closure_rt_real_t r3[9], const excavator_closure_rt_real_t r06[9])
{
    excavator_closure_rt_angle_t t4[2];
    excavator_closure_rt_real_t r23[9], r36[9], h4_1[3], n[3], w[3], abc[3], low, high, pref, sigma, chosen;
    int k = g->joint[4], a = g->joint[0], b = g->joint[3], n4, i;
    bool exact, singular, found = false;
    excavator_closure_rt_cf_product(r2, r3, r23);
    excavator_closure_rt_cf_apply(r23, false, g->h[3], h4_1);
    excavator_closure_rt_cf_cross(h4_1, g->h[0], w);
    if (excavator_closure_rt_cf_dot(w, w) <= (EXCAVATOR_CLOSURE_RT_CLOSED_FREE * EXCAVATOR_CLOSURE_RT_CLOSED_FREE)) {
        pref = excavator_closure_rt_cf_preferred(out, g, 0).theta;
        sigma = (excavator_closure_rt_cf_dot(h4_1, g->h[0]) >= EXCAVATOR_CLOSURE_RT_R(0.0)) ? EXCAVATOR_CLOSURE_RT_R(1.0) : EXCAVATOR_CLOSURE_RT_R(-1.0);
        /* the wrist's q4 branches at q1 = 0 (R13 = R23) */
        excavator_closure_rt_cf_product_tn(r23, r06, r36);
        excavator_closure_rt_cf_apply(r36, false, g->h[5], w);
        n4 = excavator_closure_rt_sp4(g, 3, g->h[4], w, excavator_closure_rt_cf_dot(g->h[4], g->h[5]), EXCAVATOR_CLOSURE_RT_R(0.0), t4, &exact,
                      &singular);
        chosen = pref;
        for (i = 0; (i < n4) && !singular && !found; ++i) {
            chosen = excavator_closure_rt_cf_pair(pref, out->lower[a], out->upper[a], -t4[i].theta, sigma,
                                  out->lower[b], out->upper[b], &found);
        }
        return found ? excavator_closure_rt_cf_angle(chosen) : excavator_closure_rt_cf_preferred(out, g, 0);
    }
    excavator_closure_rt_cf_apply(r06, false, g->h[5], n);
    excavator_closure_rt_cf_harmonic(g, 4, g->h[3], g->h[5], abc);
    excavator_closure_rt_cf_image(abc, out->lower[k], out->upper[k], &low, &high);
    excavator_closure_rt_cf_harmonic(g, 0, h4_1, n, abc);
    return excavator_closure_rt_cf_binding(out, g, 0, excavator_closure_rt_cf_preferred(out, g, 0).theta, EXCAVATOR_CLOSURE_RT_R(0.0),
                           EXCAVATOR_CLOSURE_RT_R(-1.0), abc, low, high);
}

/* Three parallel axes' wrist from q6 (in q[5]): q5 by subproblem 1 (R(h5, q5) R6 z = h2), the
 * wrist's frame from the tip down to joint 5 (*wrist, shared by the q3 branches), q234 (R(h2,
 * q234) = R1^T R06 R6^T R5^T), v = R1^T p16 - p12 - R234 (p45 + R5 p56), the point the elbow
 * reaches, and in *turns whether the tool's rotation after joint 1 reaches the target's (the
 * same whichever the q3 branch: axes 2, 3 and 4 parallel); false where q6 or q5 has no turn
 * within its limits. */
static inline bool excavator_closure_rt_cf_ur_wrist(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_cf_branches_t *out,
                                    const excavator_closure_rt_real_t r1_r06[9], const excavator_closure_rt_real_t z[3],
                                    const excavator_closure_rt_real_t p16_1[3], const excavator_closure_rt_real_t x[3],
                                    const excavator_closure_rt_cf_frame_t *want, excavator_closure_rt_angle_t q[6],
                                    excavator_closure_rt_cf_frame_t *wrist, excavator_closure_rt_angle_t *q234, excavator_closure_rt_real_t v[3],
                                    bool *turns)
{
    excavator_closure_rt_real_t r5[9], r6[9], u[3], w[3], rx[3];
    excavator_closure_rt_cf_frame_t t;
    int i;
    if (!excavator_closure_rt_cf_fits(out, g, 5, q[5].theta)) {
        return false;
    }
    excavator_closure_rt_cf_rotation(g, 5, &q[5], r6);
    excavator_closure_rt_cf_apply(r6, false, z, v);
    q[4] = excavator_closure_rt_sp1(g, 4, v, g->h[1]);
    if (!excavator_closure_rt_cf_fits(out, g, 4, q[4].theta)) {
        return false;
    }
    excavator_closure_rt_cf_rotation(g, 4, &q[4], r5);
    excavator_closure_rt_cf_tip(g, wrist);
    excavator_closure_rt_cf_tail(g, q, 5, 4, false, wrist);
    excavator_closure_rt_cf_apply(r5, true, x, v);
    excavator_closure_rt_cf_apply(r6, true, v, u);
    excavator_closure_rt_cf_apply(r1_r06, false, u, rx);
    *q234 = excavator_closure_rt_sp1(g, 1, x, rx);
    /* (p45 + R5 p56 = R5 (p56 + R5^T p45)) */
    excavator_closure_rt_cf_apply(r5, true, g->p[3], v);
    for (i = 0; i < 3; ++i) {
        v[i] += g->p[4][i];
    }
    excavator_closure_rt_cf_apply(r6, true, v, u);
    excavator_closure_rt_cf_apply(r1_r06, false, u, w);
    for (i = 0; i < 3; ++i) {
        v[i] = p16_1[i] - (g->p[0][i] + w[i]);
    }
    t = *wrist;
    excavator_closure_rt_cf_rotate(g, 1, q234, t.x);
    excavator_closure_rt_cf_rotate(g, 1, q234, t.y);
    *turns = excavator_closure_rt_cf_turns(&t, want, out->settings);
    return true;
}


static void excavator_closure_rt_cf_three_parallel(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t r06[9],
                                   const excavator_closure_rt_real_t p16[3], const excavator_closure_rt_real_t p16_target[3],
                                   excavator_closure_rt_cf_branches_t *out)
{
    excavator_closure_rt_angle_t t1[2], t6[2], t3[2], q[6], q234;
    excavator_closure_rt_real_t r1[9], r1_r06[9], v[3], x[3];
    excavator_closure_rt_real_t sum[3], p2[3], h2_6[3], p16_1[3], along, motion;
    excavator_closure_rt_cf_frame_t want, wrist, t;
    bool e1, e6, e3, free1, free6, turns;
    int i, n1, n6, n3, b1, b6, b3;
    for (i = 0; i < 3; ++i) {
        sum[i] = g->p[0][i] + g->p[1][i] + g->p[2][i] + g->p[3][i] + g->p[4][i];
        p2[i] = -g->p[1][i];
    }
    along = excavator_closure_rt_cf_dot(g->h[1], sum);
    excavator_closure_rt_cf_across(g->h[1], x);
    /* h2^T R(h1, -q1) p16 = h2^T (p12 + ... + p56) */
    n1 = excavator_closure_rt_sp4(g, 0, g->h[1], p16, along, EXCAVATOR_CLOSURE_RT_R(0.0), t1, &e1, &free1);
    for (b1 = 0; b1 < n1; ++b1) {
        q[0] = free1 ? excavator_closure_rt_cf_preferred(out, g, 0) : excavator_closure_rt_cf_negated(t1[b1]);
        if (!excavator_closure_rt_cf_fits(out, g, 0, q[0].theta)) {
            continue;
        }
        excavator_closure_rt_cf_rotation(g, 0, &q[0], r1);
        excavator_closure_rt_cf_product_tn(r1, r06, r1_r06);
        excavator_closure_rt_cf_expect(r1, g->p01, r06, p16_target, &want);
        /* z = (R1^T R06)^T h2 = R6^T R5^T h2 (R234 turns about h2), so h5^T R(h6, q6) z =
         * h5^T R5^T h2 = h5.h2: q6 by subproblem 4 -- well conditioned where the wrist is
         * nearly straight (axis 6 along axis 2), where q6 is free and q5 follows it */
        excavator_closure_rt_cf_apply(r1_r06, true, g->h[1], h2_6);
        excavator_closure_rt_cf_apply(r1, true, p16, p16_1);
        n6 = excavator_closure_rt_sp4(g, 5, g->h[4], h2_6, excavator_closure_rt_cf_dot(g->h[4], g->h[1]), EXCAVATOR_CLOSURE_RT_R(0.0), t6, &e6,
                      &free6);
        for (b6 = 0; b6 < n6; ++b6) {
            q[5] = free6 ? excavator_closure_rt_cf_straight_ur(out, g, r1_r06, h2_6, p16_1, x,
                                               excavator_closure_rt_cf_preferred(out, g, 5).theta)
                         : t6[b6];
            if (!excavator_closure_rt_cf_ur_wrist(g, out, r1_r06, h2_6, p16_1, x, &want, q, &wrist, &q234, v,
                                  &turns)) {
                continue;
            }
            n3 = excavator_closure_rt_sp3(g, 2, g->p[2], p2, excavator_closure_rt_cf_dot(v, v), t3, &e3);
            /* a nearly straight wrist's q6 is ill-conditioned (rounding over its subproblem's
             * motion), and so is joint 4's point it swings: where the elbow, nearly stretched
             * too, then misses it, q6 moved the least that brings it within reach, if the wrist
             * then turns by little (excavator_closure_rt_cf_motion; the check below decides) */
            motion = (!e3 && !free6) ? excavator_closure_rt_cf_motion(g, 5, g->h[4], h2_6) : EXCAVATOR_CLOSURE_RT_HUGE;
            if ((motion * motion) <= EXCAVATOR_CLOSURE_RT_CLOSED_EXACT) {
                q[5] = excavator_closure_rt_cf_straight_ur(out, g, r1_r06, h2_6, p16_1, x, t6[b6].theta);
                if (!excavator_closure_rt_cf_moved(motion, t6[b6].theta, q[5].theta) ||
                    !excavator_closure_rt_cf_ur_wrist(g, out, r1_r06, h2_6, p16_1, x, &want, q, &wrist, &q234,
                                      v, &turns)) {
                    continue;
                }
                n3 = excavator_closure_rt_sp3(g, 2, g->p[2], p2, excavator_closure_rt_cf_dot(v, v), t3, &e3);
            }
            for (b3 = 0; b3 < n3; ++b3) {
                excavator_closure_rt_real_t a[3];
                q[2] = t3[b3];
                if (!excavator_closure_rt_cf_fits(out, g, 2, q[2].theta)) {
                    continue;
                }
                excavator_closure_rt_copy(g->p[2], a, 3);
                excavator_closure_rt_cf_rotate(g, 2, &q[2], a);
                for (i = 0; i < 3; ++i) {
                    a[i] += g->p[1][i];
                }
                q[1] = excavator_closure_rt_sp1(g, 1, a, v);
                /* axes 3 and 4 parallel to axis 2, maybe opposite: q234 = q2 + s3 q3 + s4 q4 */
                q[3] = excavator_closure_rt_cf_signed(g->sign4,
                                      excavator_closure_rt_cf_difference(excavator_closure_rt_cf_difference(q234, q[1]),
                                                         excavator_closure_rt_cf_signed(g->sign3, q[2])));
                /* (the s3 q3 above wraps q3 by turns: sine and cosine, which carry the angle,
                 * are the same) */
                t = wrist;
                excavator_closure_rt_cf_tail(g, q, 3, 1, true, &t);
                excavator_closure_rt_cf_add(out, q, e1 && e6 && e3,
                            turns && excavator_closure_rt_cf_reaches(&t, &want, out->settings));
            }
        }
    }
}

/* q5 and q6 of a spherical wrist from q4 (set in q[3]), for w = R36 h6 and m = R36 x (x a unit
 * vector across h6): R5 h6 = R4^T w (subproblem 1 about h5), then R6 x = R5^T R4^T m (1 about
 * h6) */
static inline void excavator_closure_rt_cf_wrist_rest(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t w[3],
                                      const excavator_closure_rt_real_t x[3], const excavator_closure_rt_real_t m[3],
                                      excavator_closure_rt_angle_t q[6])
{
    excavator_closure_rt_angle_t back4 = excavator_closure_rt_cf_negated(q[3]), back5;
    excavator_closure_rt_real_t y[3], z[3];
    excavator_closure_rt_copy(w, y, 3);
    excavator_closure_rt_cf_rotate(g, 3, &back4, y);
    q[4] = excavator_closure_rt_sp1(g, 4, g->h[5], y);
    back5 = excavator_closure_rt_cf_negated(q[4]);
    excavator_closure_rt_copy(m, z, 3);
    excavator_closure_rt_cf_rotate(g, 3, &back4, z);
    excavator_closure_rt_cf_rotate(g, 4, &back5, z);
    q[5] = excavator_closure_rt_sp1(g, 5, x, z);
}

/* A straight wrist's q4 (w along axis 4: q4 free, only q4 + sigma q6 counts): pref (q_near's,
 * else 0; a nearly straight wrist's: its subproblem's, ill-conditioned),
 * moved where q6 then fits its limits too (excavator_closure_rt_cf_pair); q6 at q4 = 0 tells where that is. */
static excavator_closure_rt_angle_t excavator_closure_rt_cf_straight_wrist(const excavator_closure_rt_cf_branches_t *out,
                                           const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t w[3],
                                           const excavator_closure_rt_real_t x[3], const excavator_closure_rt_real_t m[3],
                                           excavator_closure_rt_real_t pref, excavator_closure_rt_angle_t q[6])
{
    int a = g->joint[3], b = g->joint[5];
    excavator_closure_rt_real_t chosen;
    bool found;
    q[3] = excavator_closure_rt_cf_zero();
    excavator_closure_rt_cf_wrist_rest(g, w, x, m, q);
    chosen = excavator_closure_rt_cf_pair(pref, out->lower[a], out->upper[a], q[5].theta,
                          (excavator_closure_rt_cf_dot(g->h[3], w) >= EXCAVATOR_CLOSURE_RT_R(0.0)) ? EXCAVATOR_CLOSURE_RT_R(1.0) : EXCAVATOR_CLOSURE_RT_R(-1.0),
                          out->lower[b], out->upper[b], &found);
    return (chosen == EXCAVATOR_CLOSURE_RT_R(0.0)) ? excavator_closure_rt_cf_zero() : excavator_closure_rt_cf_angle(chosen);
}

/* q4, q5, q6 of a spherical wrist after the first three joints' rotation r13 (q[0..2] set):
 * R36 = R13^T R06 = R4 R5 R6 carries axis 6 to w = R36 h6 = R4 R5 h6, so h5^T R4^T w = h5.h6:
 * q4 by subproblem 4 -- well conditioned where the wrist is nearly straight (w along axis 4),
 * where q4 is free -- then q5 and q6 by 1; each branch added. */
static void excavator_closure_rt_cf_wrist(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t r1[9],
                          const excavator_closure_rt_real_t r12[9], const excavator_closure_rt_real_t r13[9],
                          const excavator_closure_rt_real_t r06[9], const excavator_closure_rt_real_t position[3],
                          excavator_closure_rt_angle_t q[6], bool exact, excavator_closure_rt_cf_branches_t *out)
{
    excavator_closure_rt_angle_t t4[2];
    excavator_closure_rt_real_t r36[9], w[3], x[3], m[3], joint3[3], a[3], c[3];
    excavator_closure_rt_cf_frame_t want, t;
    excavator_closure_rt_real_t motion;
    bool e4, free4;
    int i, n4, b4;
    /* joint 3's point at these angles, and the target in the frame after joint 3 */
    excavator_closure_rt_cf_apply(r1, false, g->p[0], a);
    excavator_closure_rt_cf_apply(r12, false, g->p[1], c);
    for (i = 0; i < 3; ++i) {
        joint3[i] = g->p01[i] + a[i] + c[i];
    }
    excavator_closure_rt_cf_expect(r13, joint3, r06, position, &want);
    excavator_closure_rt_cf_product_tn(r13, r06, r36);
    excavator_closure_rt_cf_apply(r36, false, g->h[5], w);
    excavator_closure_rt_copy(out->across6, x, 3);
    excavator_closure_rt_cf_apply(r36, false, x, m);
    /* R(h4, -q4) w = R5 h6 */
    n4 = excavator_closure_rt_sp4(g, 3, g->h[4], w, excavator_closure_rt_cf_dot(g->h[4], g->h[5]), EXCAVATOR_CLOSURE_RT_R(0.0), t4, &e4, &free4);
    for (b4 = 0; b4 < n4; ++b4) {
        bool fit;
        q[3] = free4 ? excavator_closure_rt_cf_straight_wrist(out, g, w, x, m,
                                              excavator_closure_rt_cf_preferred(out, g, 3).theta, q)
                     : excavator_closure_rt_cf_negated(t4[b4]);
        fit = excavator_closure_rt_cf_fits(out, g, 3, q[3].theta);
        if (fit) {
            excavator_closure_rt_cf_wrist_rest(g, w, x, m, q);
            fit = excavator_closure_rt_cf_fits(out, g, 4, q[4].theta) && excavator_closure_rt_cf_fits(out, g, 5, q[5].theta);
        }
        /* a nearly straight wrist's q4 is ill-conditioned (rounding over its subproblem's
         * motion), and so is q6, which follows it: where either then leaves its limits, q4
         * moved the least that keeps both within, if the wrist then turns by little
         * (excavator_closure_rt_cf_motion; the check decides) */
        motion = (!fit && !free4) ? excavator_closure_rt_cf_motion(g, 3, g->h[4], w) : EXCAVATOR_CLOSURE_RT_HUGE;
        if ((motion * motion) <= EXCAVATOR_CLOSURE_RT_CLOSED_EXACT) {
            excavator_closure_rt_real_t from = excavator_closure_rt_cf_negated(t4[b4]).theta;
            q[3] = excavator_closure_rt_cf_straight_wrist(out, g, w, x, m, from, q);
            fit = excavator_closure_rt_cf_moved(motion, from, q[3].theta) && excavator_closure_rt_cf_fits(out, g, 3, q[3].theta);
            if (fit) {
                excavator_closure_rt_cf_wrist_rest(g, w, x, m, q);
                fit = excavator_closure_rt_cf_fits(out, g, 4, q[4].theta);
            }
        }
        if (!fit) {
            continue;
        }
        excavator_closure_rt_cf_tip(g, &t);
        excavator_closure_rt_cf_tail(g, q, 5, 3, false, &t);
        excavator_closure_rt_cf_add(out, q, exact && e4, excavator_closure_rt_cf_lands(&t, &want, out->settings, false));
    }
}

/* the wrist centre at the target: position - R06 (the tool's offset from the centre) */
static void excavator_closure_rt_cf_centre(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t r06[9],
                           const excavator_closure_rt_real_t position[3], excavator_closure_rt_real_t wc[3])
{
    excavator_closure_rt_real_t tool[3], v[3];
    int i;
    for (i = 0; i < 3; ++i) {
        tool[i] = (g->p6t[i] + g->p01[i] + g->p[0][i] + g->p[1][i] + g->p[2][i] + g->p[3][i] +
                   g->p[4][i]) - g->centre[i];
    }
    excavator_closure_rt_cf_apply(r06, false, tool, v);
    for (i = 0; i < 3; ++i) {
        wc[i] = position[i] - v[i];
    }
}

static void excavator_closure_rt_cf_spherical_wrist(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t r06[9],
                                    const excavator_closure_rt_real_t position[3], excavator_closure_rt_cf_branches_t *out)
{
    excavator_closure_rt_angle_t t1[2], t3[2], q[6];
    excavator_closure_rt_real_t r1[9], r2[9], r3[9], r12[9], r13[9];
    excavator_closure_rt_real_t p3w[3], wc[3], v[3], a[3], p2[3], along;
    bool e1, e3, free1;
    int i, n1, n3, b1, b3;
    excavator_closure_rt_cf_centre(g, r06, position, wc);
    for (i = 0; i < 3; ++i) {
        /* from joint 3 to the centre */
        p3w[i] = g->centre[i] - (g->p01[i] + g->p[0][i] + g->p[1][i]);
        p2[i] = -g->p[1][i];
        wc[i] -= g->p01[i];
        a[i] = g->p[0][i] + g->p[1][i] + p3w[i];
    }
    along = excavator_closure_rt_cf_dot(g->h[1], a);
    n1 = excavator_closure_rt_sp4(g, 0, g->h[1], wc, along, EXCAVATOR_CLOSURE_RT_R(0.0), t1, &e1, &free1);
    for (b1 = 0; b1 < n1; ++b1) {
        /* (free: the centre on axis 1, a singular shoulder) */
        q[0] = free1 ? excavator_closure_rt_cf_preferred(out, g, 0) : excavator_closure_rt_cf_negated(t1[b1]);
        if (!excavator_closure_rt_cf_fits(out, g, 0, q[0].theta)) {
            continue;
        }
        excavator_closure_rt_cf_rotation(g, 0, &q[0], r1);
        excavator_closure_rt_cf_apply(r1, true, wc, v);
        for (i = 0; i < 3; ++i) {
            v[i] -= g->p[0][i];
        }
        n3 = excavator_closure_rt_sp3(g, 2, p3w, p2, excavator_closure_rt_cf_dot(v, v), t3, &e3);
        for (b3 = 0; b3 < n3; ++b3) {
            q[2] = t3[b3];
            if (!excavator_closure_rt_cf_fits(out, g, 2, q[2].theta)) {
                continue;
            }
            excavator_closure_rt_cf_rotation(g, 2, &q[2], r3);
            excavator_closure_rt_cf_apply(r3, false, p3w, a);
            for (i = 0; i < 3; ++i) {
                a[i] += g->p[1][i];
            }
            q[1] = excavator_closure_rt_sp1(g, 1, a, v);
            if (!excavator_closure_rt_cf_fits(out, g, 1, q[1].theta)) {
                continue;
            }
            excavator_closure_rt_cf_rotation(g, 1, &q[1], r2);
            if (free1) {
                q[0] = excavator_closure_rt_cf_free_shoulder(out, g, r2, r3, r06);
                excavator_closure_rt_cf_rotation(g, 0, &q[0], r1);
            }
            excavator_closure_rt_cf_product(r1, r2, r12);
            excavator_closure_rt_cf_product(r12, r3, r13);
            excavator_closure_rt_cf_wrist(g, r1, r12, r13, r06, position, q, e1 && e3, out);
        }
    }
}

/* Axes 1 and 2 meet in a point o: |centre - o| gives q3 (subproblem 3); the direction to the
 * centre q1 (4) and q2 (1), subproblem 2; then the wrist. Order: q3, q1, q4 branches. */
static void excavator_closure_rt_cf_spherical_wrist_meet(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t r06[9],
                                         const excavator_closure_rt_real_t position[3], excavator_closure_rt_cf_branches_t *out)
{
    excavator_closure_rt_angle_t t3[2], t1[2], q[6];
    excavator_closure_rt_real_t r1[9], r2[9], r3[9], r12[9], r13[9];
    excavator_closure_rt_real_t u[3], v[3], w[3], to_centre[3], to_meet[3];
    bool e3, e1, free1;
    int i, n3, n1, b3, b1;
    excavator_closure_rt_cf_centre(g, r06, position, u);
    for (i = 0; i < 3; ++i) {
        excavator_closure_rt_real_t joint3 = g->p01[i] + g->p[0][i] + g->p[1][i];
        u[i] -= g->meet[i];      /* R1 R2 (joint 3 - o + R3 (centre - joint 3)) */
        to_centre[i] = g->centre[i] - joint3;
        to_meet[i] = g->meet[i] - joint3;
    }
    n3 = excavator_closure_rt_sp3(g, 2, to_centre, to_meet, excavator_closure_rt_cf_dot(u, u), t3, &e3);
    for (b3 = 0; b3 < n3; ++b3) {
        q[2] = t3[b3];
        if (!excavator_closure_rt_cf_fits(out, g, 2, q[2].theta)) {
            continue;
        }
        excavator_closure_rt_cf_rotation(g, 2, &q[2], r3);
        excavator_closure_rt_cf_apply(r3, false, to_centre, v);
        for (i = 0; i < 3; ++i) {
            v[i] -= to_meet[i];
        }
        /* R1 R2 v = u: h2^T R1^T u = h2^T v (subproblem 4 -- well conditioned where u lies
         * nearly along axis 1, where q1 is free), then R2 v = R1^T u (1) */
        n1 = excavator_closure_rt_sp4(g, 0, g->h[1], u, excavator_closure_rt_cf_dot(g->h[1], v), EXCAVATOR_CLOSURE_RT_R(0.0), t1, &e1, &free1);
        for (b1 = 0; b1 < n1; ++b1) {
            q[0] = free1 ? excavator_closure_rt_cf_preferred(out, g, 0) : excavator_closure_rt_cf_negated(t1[b1]);
            if (!excavator_closure_rt_cf_fits(out, g, 0, q[0].theta)) {
                continue;
            }
            excavator_closure_rt_cf_rotation(g, 0, &q[0], r1);
            excavator_closure_rt_cf_apply(r1, true, u, w);
            q[1] = excavator_closure_rt_sp1(g, 1, v, w);
            if (!excavator_closure_rt_cf_fits(out, g, 1, q[1].theta)) {
                continue;
            }
            excavator_closure_rt_cf_rotation(g, 1, &q[1], r2);
            if (free1) {
                q[0] = excavator_closure_rt_cf_free_shoulder(out, g, r2, r3, r06);
                excavator_closure_rt_cf_rotation(g, 0, &q[0], r1);
            }
            excavator_closure_rt_cf_product(r1, r2, r12);
            excavator_closure_rt_cf_product(r12, r3, r13);
            excavator_closure_rt_cf_wrist(g, r1, r12, r13, r06, position, q, e3 && e1, out);
        }
    }
}

/* Planar 2R/3R and SCARA: every axis parallel to h. A prismatic joint moves the tool along h
 * (its translation commutes with the rotations): its value is the target's height over the zero
 * state's. The revolute joints a, b (, c): |u| = |(P_b - P_a) + R_b (P_c - P_b)| gives q_b
 * (subproblem 3), u's direction q_a (1), the remaining turn q_c (1); a 2R chain reaches the
 * position alone. Order: q_b's branches. */
static void excavator_closure_rt_cf_planar(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t r06[9],
                           const excavator_closure_rt_real_t position[3], excavator_closure_rt_cf_branches_t *out)
{
    static const excavator_closure_rt_real_t identity[9] = {EXCAVATOR_CLOSURE_RT_R(1.0), EXCAVATOR_CLOSURE_RT_R(0.0), EXCAVATOR_CLOSURE_RT_R(0.0),
                                            EXCAVATOR_CLOSURE_RT_R(0.0), EXCAVATOR_CLOSURE_RT_R(1.0), EXCAVATOR_CLOSURE_RT_R(0.0),
                                            EXCAVATOR_CLOSURE_RT_R(0.0), EXCAVATOR_CLOSURE_RT_R(0.0), EXCAVATOR_CLOSURE_RT_R(1.0)};
    static const excavator_closure_rt_real_t origin[3] = {EXCAVATOR_CLOSURE_RT_R(0.0), EXCAVATOR_CLOSURE_RT_R(0.0), EXCAVATOR_CLOSURE_RT_R(0.0)};
    excavator_closure_rt_angle_t tb[2], q[6];
    excavator_closure_rt_real_t points[8][3], tool[3], target[3], u[3], w[3], v_ab[3], v_b[3], a[3], x[3];
    excavator_closure_rt_real_t ra[9], rb[9], rab[9], d = EXCAVATOR_CLOSURE_RT_R(0.0);
    excavator_closure_rt_cf_frame_t want, t;
    int revolute[3], nr = 0, i, j, nb, bb, ja, jb, jc;
    bool eb;
    for (i = 0; i < 6; ++i) {
        q[i].theta = EXCAVATOR_CLOSURE_RT_R(0.0);
        q[i].s = EXCAVATOR_CLOSURE_RT_R(0.0);
        q[i].c = EXCAVATOR_CLOSURE_RT_R(1.0);
    }
    excavator_closure_rt_copy(g->p01, points[0], 3);
    for (i = 1; i < g->n; ++i) {
        for (j = 0; j < 3; ++j) {
            points[i][j] = points[i - 1][j] + g->p[i - 1][j];
        }
    }
    for (i = 0; i < g->n; ++i) {
        if ((i != g->prismatic) && (nr < 3)) {
            revolute[nr] = i;
            ++nr;
        }
    }
    for (j = 0; j < 3; ++j) {
        tool[j] = points[g->n - 1][j] + g->p6t[j];
        target[j] = position[j];
    }
    if (g->prismatic >= 0) {
        excavator_closure_rt_real_t h[3];
        excavator_closure_rt_copy(g->h[g->prismatic], h, 3);
        for (j = 0; j < 3; ++j) {
            a[j] = position[j] - tool[j];
        }
        d = excavator_closure_rt_cf_dot(h, a);
        for (j = 0; j < 3; ++j) {
            target[j] -= d * h[j];
        }
        q[g->prismatic].theta = d;
    }
    ja = revolute[0];
    jb = revolute[1];
    jc = (nr == 3) ? revolute[2] : -1;
    /* u = target - P_a - R06 (tool - P_c): R_a ((P_b - P_a) + R_b (P_c - P_b)) */
    for (j = 0; j < 3; ++j) {
        a[j] = (jc >= 0) ? (tool[j] - points[jc][j]) : EXCAVATOR_CLOSURE_RT_R(0.0);
        v_ab[j] = points[jb][j] - points[ja][j];
        v_b[j] = ((jc >= 0) ? points[jc][j] : tool[j]) - points[jb][j];
    }
    excavator_closure_rt_cf_apply(r06, false, a, w);
    for (j = 0; j < 3; ++j) {
        u[j] = target[j] - points[ja][j] - w[j];
        a[j] = -v_ab[j];
    }
    excavator_closure_rt_cf_expect(identity, origin, r06, position, &want);
    nb = excavator_closure_rt_sp3(g, jb, v_b, a, excavator_closure_rt_cf_dot(u, u), tb, &eb);
    for (bb = 0; bb < nb; ++bb) {
        q[jb] = tb[bb];
        excavator_closure_rt_cf_rotation(g, jb, &q[jb], rb);
        excavator_closure_rt_cf_apply(rb, false, v_b, w);
        for (j = 0; j < 3; ++j) {
            w[j] += v_ab[j];
        }
        q[ja] = excavator_closure_rt_sp1(g, ja, w, u);
        if (jc >= 0) {
            /* R_c = (R_a R_b)^T R06 */
            excavator_closure_rt_cf_rotation(g, ja, &q[ja], ra);
            excavator_closure_rt_cf_product(ra, rb, rab);
            excavator_closure_rt_cf_across(g->h[jc], x);
            excavator_closure_rt_cf_apply(r06, false, x, a);
            excavator_closure_rt_cf_apply(rab, true, a, w);
            q[jc] = excavator_closure_rt_sp1(g, jc, x, w);
        }
        excavator_closure_rt_cf_tip(g, &t);
        excavator_closure_rt_cf_tail(g, q, g->n - 1, 0, g->position_only, &t);
        excavator_closure_rt_cf_add(out, q, eb, excavator_closure_rt_cf_lands(&t, &want, out->settings, g->position_only));
    }
}

/* ---- a 7R arm's given joint; an arm seen from its tool -------------------------------------- */

/* x turned by r about the pivot point (in place) */
static void excavator_closure_rt_cf_turn_about(const excavator_closure_rt_real_t r[9], const excavator_closure_rt_real_t pivot[3], excavator_closure_rt_real_t x[3])
{
    int j;
    for (j = 0; j < 3; ++j) {
        x[j] -= pivot[j];
    }
    excavator_closure_rt_cf_turn(r, x);
    for (j = 0; j < 3; ++j) {
        x[j] += pivot[j];
    }
}

/* The 6R geometry of the 7R one g with its joint g->given at theta: the joints after it, the
 * points resting on them and the tool turned about its axis (through its point). */
static void excavator_closure_rt_cf_hold(const excavator_closure_rt_closed_form_t *g, excavator_closure_rt_real_t theta, excavator_closure_rt_closed_form_t *out)
{
    excavator_closure_rt_angle_t a;
    excavator_closure_rt_real_t r[9], points[8][3], kept[6][3];
    int k = g->given, i, j, n = 0;
    a = excavator_closure_rt_cf_angle(theta);
    excavator_closure_rt_cf_rotation(g, k, &a, r);
    /* the joints' points and the tool's origin, absolute; those after joint k turned */
    excavator_closure_rt_copy(g->p01, points[0], 3);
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
            excavator_closure_rt_cf_turn_about(r, points[k], points[i]);
        }
        if ((i < 7) && (i != k)) {
            out->joint[n] = g->joint[i];
            if (i > k) {
                excavator_closure_rt_cf_apply(r, false, g->h[i], out->h[n]);
                out->axis[n] = excavator_closure_rt_cf_axis_code(out->h[n]);
            } else {
                excavator_closure_rt_copy(g->h[i], out->h[n], 3);
                out->axis[n] = g->axis[i];
            }
            excavator_closure_rt_copy(points[i], kept[n], 3);
            ++n;
        }
    }
    excavator_closure_rt_copy(kept[0], out->p01, 3);
    for (j = 0; j < 3; ++j) {
        for (i = 0; i < 5; ++i) {
            out->p[i][j] = kept[i + 1][j] - kept[i][j];
        }
        out->p6t[j] = points[7][j] - kept[5][j];
    }
    excavator_closure_rt_cf_product(r, g->tool_rotation, out->tool_rotation);
    if (g->centre_moves) {
        excavator_closure_rt_cf_turn_about(r, points[k], out->centre);
    }
    if (g->meet_moves) {
        excavator_closure_rt_cf_turn_about(r, points[k], out->meet);
    }
}

/* ---- limits, checks and the entry point ----------------------------------------------------- */

/* value moved by whole turns to the one nearest near within [lower, upper] (the nearest turn,
 * else the next one towards the range); false if none is */
static bool excavator_closure_rt_cf_wrap_near(excavator_closure_rt_real_t *value, excavator_closure_rt_real_t lower, excavator_closure_rt_real_t upper,
                              excavator_closure_rt_real_t near)
{
    const excavator_closure_rt_real_t turn = EXCAVATOR_CLOSURE_RT_R(2.0) * EXCAVATOR_CLOSURE_RT_CF_PI;
    excavator_closure_rt_real_t x = *value + (turn * EXCAVATOR_CLOSURE_RT_FLOOR(((near - *value) / turn) + EXCAVATOR_CLOSURE_RT_R(0.5)));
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
    return excavator_closure_rt_cf_wrap(value, lower, upper);
}

static excavator_closure_rt_real_t excavator_closure_rt_cf_distance(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t *a,
                                    const excavator_closure_rt_real_t *b)
{
    excavator_closure_rt_real_t s = EXCAVATOR_CLOSURE_RT_R(0.0);
    int i;
    for (i = 0; i < g->n; ++i) {
        excavator_closure_rt_real_t d = a[g->joint[i]] - b[g->joint[i]];
        s += d * d;
    }
    return s;
}

/* The rotation of the column-major pose t made exactly orthonormal (Gram-Schmidt on its first
 * two columns): a target within the rigid tolerance, rounded as float data is, then has
 * solutions that reach it to the IK's tolerances rather than none. */
static void excavator_closure_rt_cf_orthonormal(excavator_closure_rt_real_t t[16])
{
    excavator_closure_rt_real_t x[3], y[3], z[3], n, d;
    int i;
    n = EXCAVATOR_CLOSURE_RT_R(1.0) / EXCAVATOR_CLOSURE_RT_SQRT((t[0] * t[0]) + (t[1] * t[1]) + (t[2] * t[2]));
    for (i = 0; i < 3; ++i) {
        x[i] = t[i] * n;
    }
    d = (x[0] * t[4]) + (x[1] * t[5]) + (x[2] * t[6]);
    for (i = 0; i < 3; ++i) {
        y[i] = t[4 + i] - (d * x[i]);
    }
    n = EXCAVATOR_CLOSURE_RT_R(1.0) / excavator_closure_rt_cf_norm(y);
    for (i = 0; i < 3; ++i) {
        y[i] *= n;
    }
    excavator_closure_rt_cf_cross(x, y, z);
    for (i = 0; i < 3; ++i) {
        t[i] = x[i];
        t[4 + i] = y[i];
        t[8 + i] = z[i];
    }
}

/* whether a and b hold the same angles (within EXCAVATOR_CLOSURE_RT_CLOSED_EXACT each; every joint compared,
 * so the one branch is on the answer) */
static bool excavator_closure_rt_cf_same(const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t *a, const excavator_closure_rt_real_t *b)
{
    excavator_closure_rt_real_t largest = EXCAVATOR_CLOSURE_RT_R(0.0);
    int i;
    for (i = 0; i < g->n; ++i) {
        largest = excavator_closure_rt_cf_max(largest, excavator_closure_rt_abs(a[g->joint[i]] - b[g->joint[i]]));
    }
    return largest <= EXCAVATOR_CLOSURE_RT_CLOSED_EXACT;
}

/* The solutions kept so far: ik_nearest's one nearest q_near, or ik_all's distinct ones. */
typedef struct {
    int nq, max, found;
    const excavator_closure_rt_real_t *near;          /* ik_nearest's q_near, or NULL */
    bool reachable;                   /* a solution landed (also past max) */
    excavator_closure_rt_real_t best_distance;        /* ik_nearest: the kept one's from q_near */
    excavator_closure_rt_real_t sums[EXCAVATOR_CLOSURE_RT_CLOSED_MAX];
} excavator_closure_rt_cf_answer_t;

/* A solution q that lands into the answer: the nearest q_near, or one more where no kept one
 * holds the same angles (two branches that meet -- a tangent, a singular wrist -- give one
 * solution; angles within EXCAVATOR_CLOSURE_RT_CLOSED_EXACT each have sums within n times it, which most pairs
 * fail: one test). */
static void excavator_closure_rt_cf_keep(excavator_closure_rt_cf_answer_t *a, const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_real_t *q,
                         excavator_closure_rt_real_t *solutions)
{
    excavator_closure_rt_real_t sum = EXCAVATOR_CLOSURE_RT_R(0.0);
    bool duplicate = false;
    int j;
    if (a->near != NULL) {
        excavator_closure_rt_real_t d = excavator_closure_rt_cf_distance(g, q, a->near);
        if ((a->max > 0) && (!a->reachable || (d < a->best_distance))) {
            a->best_distance = d;
            excavator_closure_rt_copy(q, solutions, a->nq);
            a->found = 1;
        }
    } else {
        for (j = 0; j < g->n; ++j) {
            sum += q[g->joint[j]];
        }
        for (j = 0; (j < a->found) && !duplicate; ++j) {
            duplicate = (excavator_closure_rt_abs(sum - a->sums[j]) <= (EXCAVATOR_CLOSURE_RT_R(2.0) * (excavator_closure_rt_real_t)g->n *
                                                        EXCAVATOR_CLOSURE_RT_CLOSED_EXACT)) &&
                        excavator_closure_rt_cf_same(g, q, solutions + (j * a->nq));
        }
        if (!duplicate && (a->found < a->max)) {
            excavator_closure_rt_copy(q, solutions + (a->found * a->nq), a->nq);
            a->sums[a->found] = sum;
            ++a->found;
        }
    }
    a->reachable = true;
}

/* A branch solution's angles into the robot's q (its other coordinates stay), each moved by whole
 * turns into its limits widened by the slack (excavator_closure_rt_cf_widen; to the turn nearest q_near where
 * given) and then clamped into them; false if an angle has no turn within them or
 * is not finite. *clamped: an angle moved onto a limit (by more than whole turns: the branch's
 * check is no longer of the angles returned). */
static bool excavator_closure_rt_cf_place(const excavator_closure_rt_chain_t *chain, const excavator_closure_rt_closed_form_t *g,
                          const excavator_closure_rt_angle_t angles[6], const excavator_closure_rt_real_t *q_near, bool strict,
                          excavator_closure_rt_real_t *q, bool *clamped)
{
    bool inside = true;
    int i;
    *clamped = false;
    for (i = 0; (i < g->n) && inside; ++i) {
        int k = g->joint[i];
        excavator_closure_rt_real_t x = angles[i].theta, lower = chain->q_lower[k], upper = chain->q_upper[k];
        excavator_closure_rt_real_t lo, hi;
        if (i == g->prismatic) {
            /* a slide: within its limits as it is */
            excavator_closure_rt_cf_widen(lower, upper, &lo, &hi);
            inside = (x >= lo) && (x <= hi);
        } else if (q_near != NULL) {
            /* the turn nearest q_near within the limits widened by the slack (one just outside
             * a limit then clamped onto it); strict: within the limits, and only where none is
             * within the slack (as without q_near: no clamp off the angle checked) */
            inside = strict && excavator_closure_rt_cf_wrap_near(&x, lower, upper, q_near[k]);
            if (!inside) {
                x = angles[i].theta;
                excavator_closure_rt_cf_widen(lower, upper, &lo, &hi);
                inside = excavator_closure_rt_cf_wrap_near(&x, lo, hi, q_near[k]);
            }
        } else if ((lower <= -EXCAVATOR_CLOSURE_RT_CF_PI) && (upper >= EXCAVATOR_CLOSURE_RT_CF_PI)) {
            x = excavator_closure_rt_cf_principal(x);   /* [-pi, pi) lies within the limits */
        } else if (!excavator_closure_rt_cf_wrap(&x, lower, upper)) {
            excavator_closure_rt_cf_widen(lower, upper, &lo, &hi);
            inside = excavator_closure_rt_cf_wrap(&x, lo, hi);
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

/* Branch b placed into q (excavator_closure_rt_cf_place; *placed false if it has no turn within the limits) and
 * checked: by the geometry (of the angles returned: their sines and cosines, unless one was
 * clamped onto a limit), else by the kernels with their polish; whether it lands. A branch that
 * misses is kept for an unreachable target's closest pose. */
static inline bool excavator_closure_rt_cf_settle(const excavator_closure_rt_chain_t *chain, const excavator_closure_rt_ik_kernels_t *kernels,
                                  excavator_closure_rt_eval_t fk, const excavator_closure_rt_real_t t[16],
                                  const excavator_closure_rt_ik_settings_t *settings, const excavator_closure_rt_closed_form_t *g,
                                  const excavator_closure_rt_cf_branches_t *branches, int b,
                                  const excavator_closure_rt_real_t *near, bool strict, int given,
                                  excavator_closure_rt_real_t *q, bool *placed, bool *clamped)
{
    excavator_closure_rt_real_t residuals[2];
    bool lands = false;
    *placed = excavator_closure_rt_cf_place(chain, g, branches->q[b], near, strict, q, clamped);
    if (*placed) {
        lands = branches->exact[b] && branches->lands[b] && !*clamped;
        if (branches->exact[b] && !lands) {
            lands = excavator_closure_rt_polish(chain, kernels, fk, t, settings, EXCAVATOR_CLOSURE_RT_CLOSED_POLISH, given, q,
                                residuals);
        }
    }
    return lands;
}

/* A branch that misses by rounding (a tangent's angle is good to the square root of the
 * precision, and a subproblem after it near its own edge -- a stretched elbow under a singular
 * shoulder or a nearly straight wrist -- misses by as much), placed as ik_all places it: where it
 * misses by at most bound (m and rad), EXCAVATOR_CLOSURE_RT_CLOSED_RESCUE more steps, damped as the IK's are (a
 * stretched elbow's radial miss, which a nearly undamped float step cannot take), then, where
 * its placement clamped an angle onto a limit, as many from the branch again with light's
 * damping, nearly undamped (the clamp leaves the rest a weakly determined direction to move
 * along -- a near-singular shoulder's q1 -- that a damped step covers a fraction of). Whether
 * it lands; q where it ends, residuals its misses there. */
static bool excavator_closure_rt_cf_rescue(const excavator_closure_rt_chain_t *chain, const excavator_closure_rt_ik_kernels_t *kernels,
                           excavator_closure_rt_eval_t fk, const excavator_closure_rt_real_t t[16],
                           const excavator_closure_rt_ik_settings_t *settings, const excavator_closure_rt_ik_settings_t *light,
                           const excavator_closure_rt_closed_form_t *g, const excavator_closure_rt_angle_t angles[6],
                           excavator_closure_rt_real_t bound, int given, excavator_closure_rt_real_t *q, excavator_closure_rt_real_t residuals[2])
{
    bool clamped, lands;
    (void)excavator_closure_rt_cf_place(chain, g, angles, NULL, false, q, &clamped);
    lands = excavator_closure_rt_polish(chain, kernels, fk, t, settings, 0, given, q, residuals);
    if (!lands && (residuals[0] <= bound) && (residuals[1] <= bound)) {
        lands = excavator_closure_rt_polish(chain, kernels, fk, t, settings, EXCAVATOR_CLOSURE_RT_CLOSED_RESCUE, given, q,
                            residuals);
        if (!lands && clamped) {
            (void)excavator_closure_rt_cf_place(chain, g, angles, NULL, false, q, &clamped);
            lands = excavator_closure_rt_polish(chain, kernels, fk, t, light, EXCAVATOR_CLOSURE_RT_CLOSED_RESCUE, given, q,
                                residuals);
        }
    }
    return lands;
}

/* ik_nearest where ik_all's placement landed (its second pass, its rescue): each angle of q moved
 * by whole turns to the one nearest q_near within the limits, kept where the kernels' check still
 * lands there (in float a whole turn rounds). (Placed nearest q_near
 * first, a polish can start at a limit that blocks its way: a stretched elbow at -2 pi.) */
static void excavator_closure_rt_cf_turn_near(const excavator_closure_rt_chain_t *chain, const excavator_closure_rt_ik_kernels_t *kernels,
                              excavator_closure_rt_eval_t fk, const excavator_closure_rt_real_t t[16],
                              const excavator_closure_rt_ik_settings_t *settings, const excavator_closure_rt_closed_form_t *g,
                              const excavator_closure_rt_real_t *near, int given, excavator_closure_rt_real_t *q)
{
    excavator_closure_rt_real_t moved[EXCAVATOR_CLOSURE_RT_NQ], residuals[2], x;
    bool any = false;
    int i;
    excavator_closure_rt_copy(q, moved, chain->nq);
    for (i = 0; i < g->n; ++i) {
        int k = g->joint[i];
        x = moved[k];
        /* (moved by whole turns, not by the rounding of a turn there and back) */
        if ((i != g->prismatic) &&
            excavator_closure_rt_cf_wrap_near(&x, chain->q_lower[k], chain->q_upper[k], near[k]) &&
            (excavator_closure_rt_abs(x - moved[k]) > EXCAVATOR_CLOSURE_RT_CF_PI)) {
            moved[k] = x;
            any = true;
        }
    }
    if (any && excavator_closure_rt_polish(chain, kernels, fk, t, settings, 0, given, moved, residuals)) {
        excavator_closure_rt_copy(moved, q, chain->nq);
    }
}

int excavator_closure_rt_ik_all(const excavator_closure_rt_chain_t *chain, const excavator_closure_rt_ik_kernels_t *kernels, excavator_closure_rt_eval_t fk,
                const excavator_closure_rt_closed_form_t *geometry, const excavator_closure_rt_ik_settings_t *settings,
                const excavator_closure_rt_real_t target[16], const excavator_closure_rt_real_t *q_rest,
                const excavator_closure_rt_real_t *q_near, excavator_closure_rt_real_t *solutions, int max_solutions, int *count)
{
    excavator_closure_rt_cf_branches_t branches;
    excavator_closure_rt_cf_answer_t answer;
    excavator_closure_rt_ik_settings_t own, rescue;
    excavator_closure_rt_closed_form_t held;
    const excavator_closure_rt_closed_form_t *g = geometry;
    excavator_closure_rt_real_t t[16], rt[9], r06[9], position[3], v[3], residuals[2];
    excavator_closure_rt_real_t q[EXCAVATOR_CLOSURE_RT_NQ], near_copy[EXCAVATOR_CLOSURE_RT_NQ];
    const excavator_closure_rt_real_t *near = NULL;   /* q_near's copy */
    excavator_closure_rt_real_t best_error = EXCAVATOR_CLOSURE_RT_HUGE, bound;
    int i, j, b, pass, nq = chain->nq;
    int given = -1;
    bool keep_nearest = q_near != NULL;
    if ((target == NULL) || (count == NULL) || ((solutions == NULL) && (max_solutions > 0)) ||
        ((geometry->given >= 0) && (q_rest == NULL))) {
        return EXCAVATOR_CLOSURE_RT_ERR_NULL;
    }
    *count = 0;
    if (max_solutions < 0) {
        return EXCAVATOR_CLOSURE_RT_ERR_OPTIONS;
    }
    if (!excavator_closure_rt_all_finite(target, 16) || ((q_rest != NULL) && !excavator_closure_rt_all_finite(q_rest, nq)) ||
        (keep_nearest && !excavator_closure_rt_all_finite(q_near, nq))) {
        return EXCAVATOR_CLOSURE_RT_ERR_NONFINITE;
    }
    if (!excavator_closure_rt_is_rigid(target)) {
        return EXCAVATOR_CLOSURE_RT_ERR_NOT_RIGID;
    }
    if (geometry->given >= 0) {
        given = geometry->joint[geometry->given];
        if ((q_rest[given] < chain->q_lower[given]) || (q_rest[given] > chain->q_upper[given])) {
            return EXCAVATOR_CLOSURE_RT_ERR_LIMITS;
        }
        excavator_closure_rt_cf_hold(geometry, q_rest[given], &held);
        g = &held;
    }
    /* the caller's settings, their tolerances no looser than EXCAVATOR_CLOSURE_RT_CLOSED_CHECK (below
     * EXCAVATOR_CLOSURE_RT_CLOSED_TOLERANCE by the FK kernels' own rounding: an answer within it by their FK is
     * within EXCAVATOR_CLOSURE_RT_CLOSED_TOLERANCE by the exact one) */
    own = *settings;
    own.tolerance_position = (own.tolerance_position < EXCAVATOR_CLOSURE_RT_CLOSED_CHECK)
                                 ? own.tolerance_position : EXCAVATOR_CLOSURE_RT_CLOSED_CHECK;
    own.tolerance_orientation = (own.tolerance_orientation < EXCAVATOR_CLOSURE_RT_CLOSED_CHECK)
                                    ? own.tolerance_orientation : EXCAVATOR_CLOSURE_RT_CLOSED_CHECK;
    settings = &own;
    /* every input read before solutions is written (they may alias it) */
    excavator_closure_rt_copy(target, t, 16);
    excavator_closure_rt_cf_orthonormal(t);
    if (keep_nearest) {
        excavator_closure_rt_copy(q_near, near_copy, nq);
        near = near_copy;
    }
    /* the other coordinates: q_rest's, else zero, clamped into the limits (place writes the
     * arm's) */
    for (i = 0; i < nq; ++i) {
        excavator_closure_rt_real_t x = (q_rest != NULL) ? q_rest[i] : EXCAVATOR_CLOSURE_RT_R(0.0);
        excavator_closure_rt_real_t lo = chain->q_lower[i], hi = chain->q_upper[i];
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
    excavator_closure_rt_cf_product_nt(rt, g->tool_rotation, r06);
    /* ik_nearest: a free joint at q_near's value, each angle at its turn nearest q_near's
     * (within the slack of a limit) first; where no branch then reaches (q_near's
     * representative leaves the joints after it no solution, an angle clamped off its check
     * at a singularity the polish cannot mend), ik_all's representatives, placement and polish,
     * each angle then turned nearest q_near's (excavator_closure_rt_cf_turn_near), so that ik_nearest reaches
     * exactly where ik_all does */
    /* a branch that misses by rounding is rescued (excavator_closure_rt_cf_rescue), also where other branches
     * landed: it is a solution of its own (the own state's branch; another's landing says
     * nothing of it) */
    bound = EXCAVATOR_CLOSURE_RT_CLOSED_RESCUE_MISS * (EXCAVATOR_CLOSURE_RT_R(1.0) + excavator_closure_rt_cf_norm(t + 12));
    rescue = own;
    rescue.damping = (own.damping < EXCAVATOR_CLOSURE_RT_CLOSED_RESCUE_DAMPING) ? own.damping
                                                                 : EXCAVATOR_CLOSURE_RT_CLOSED_RESCUE_DAMPING;
    answer.nq = nq;
    answer.max = max_solutions;
    answer.near = near;
    answer.found = 0;
    answer.reachable = false;
    answer.best_distance = EXCAVATOR_CLOSURE_RT_HUGE;
    for (pass = 0; (pass < (keep_nearest ? 2 : 1)) && !answer.reachable; ++pass) {
        branches.count = 0;
        branches.settings = settings;
        branches.lower = chain->q_lower;
        branches.upper = chain->q_upper;
        branches.near = (pass == 0) ? near : NULL;
        if (g->method == EXCAVATOR_CLOSURE_RT_CLOSED_THREE_PARALLEL) {
            excavator_closure_rt_cf_apply(r06, false, g->p6t, v);
            for (i = 0; i < 3; ++i) {
                v[i] = position[i] - g->p01[i] - v[i];
            }
            excavator_closure_rt_cf_three_parallel(g, r06, v, position, &branches);
        } else if (g->method == EXCAVATOR_CLOSURE_RT_CLOSED_SPHERICAL_WRIST) {
            excavator_closure_rt_cf_across(g->h[5], branches.across6);
            excavator_closure_rt_cf_spherical_wrist(g, r06, position, &branches);
        } else if (g->method == EXCAVATOR_CLOSURE_RT_CLOSED_SPHERICAL_WRIST_MEET) {
            excavator_closure_rt_cf_across(g->h[5], branches.across6);
            excavator_closure_rt_cf_spherical_wrist_meet(g, r06, position, &branches);
        } else {
            excavator_closure_rt_cf_planar(g, r06, position, &branches);
        }
        for (b = 0; b < branches.count; ++b) {
            bool lands, placed, clamped;
            /* (the second pass places and polishes as ik_all does, then turns nearest q_near) */
            lands = excavator_closure_rt_cf_settle(chain, kernels, fk, t, settings, g, &branches, b,
                                   (pass == 0) ? near : NULL, false, given, q, &placed, &clamped);
            /* a turn within the slack beyond a limit, nearest q_near, that the polish does not
             * bring back from its clamp: the turn within the limits */
            if (placed && !lands && clamped && (pass == 0) && keep_nearest) {
                lands = excavator_closure_rt_cf_settle(chain, kernels, fk, t, settings, g, &branches, b, near,
                                       true, given, q, &placed, &clamped);
            }
            if (lands && (pass > 0)) {
                excavator_closure_rt_cf_turn_near(chain, kernels, fk, t, settings, g, near, given, q);
            }
            if (!placed) {
                continue;
            }
            if (!lands) {
                /* in its place in the branch order (ik_nearest then turns it nearest q_near) */
                lands = excavator_closure_rt_cf_rescue(chain, kernels, fk, t, settings, &rescue, g,
                                       branches.q[b], bound, given, q, residuals);
                if (lands && keep_nearest) {
                    excavator_closure_rt_cf_turn_near(chain, kernels, fk, t, settings, g, near, given, q);
                }
            }
            if (lands) {
                excavator_closure_rt_cf_keep(&answer, g, q, solutions);
            } else if (!answer.reachable && (max_solutions > 0) && (residuals[0] < best_error)) {
                /* none landed so far: the least-squares closest, by its position error (a
                 * solution landing later is written over it) */
                best_error = residuals[0];
                excavator_closure_rt_copy(q, solutions, nq);
            } else {
                /* neither */
            }
        }
    }
    *count = answer.found;
    return answer.reachable ? EXCAVATOR_CLOSURE_RT_OK : EXCAVATOR_CLOSURE_RT_ERR_UNREACHABLE;
}
