/* Part of the C runtime of tripgen 0.1.0, copied for excavator.h with its prefix. Do not edit. */
/* excavator_rt_closed_internal.h: internal to the closed-form IK (excavator_rt_ik_all; not part of the API) --
 * the constants and types its files share, the 3-vector, rotation, angle and check helpers their
 * loops call (static inline: gcc inlines them in each file as in one), and the one declaration of
 * each function that one of its files calls in another. The files:
 *
 *   excavator_rt_subproblems.c      subproblems 1, 3 and 4 on a joint's axis; the 3 x 3 products
 *   excavator_rt_closed_branches.c  a branch's check against the target; a free joint's representative
 *   excavator_rt_closed_parallel.c  the families of parallel axes: three parallel axes (UR-type), planar
 *   excavator_rt_closed_wrist.c     the families of a spherical wrist
 *   excavator_rt_closed.c           the method (its top comment), a 7R arm's given joint, the placement
 *                           into the limits, polish and rescue, and the entry point excavator_rt_ik_all */
#ifndef EXCAVATOR_RT_CLOSED_INTERNAL_H
#define EXCAVATOR_RT_CLOSED_INTERNAL_H

#include <math.h>

#include "excavator_rt.h"

#define EXCAVATOR_RT_CF_PI EXCAVATOR_RT_R(3.14159265358979323846)
/* below this a vector's length is no direction (its reciprocal stays finite in float) */
#define EXCAVATOR_RT_CF_TINY EXCAVATOR_RT_R(1e-30)

/* an angle with its sine and cosine */
typedef struct {
    excavator_rt_real_t theta, s, c;
} excavator_rt_angle_t;

/* A family's branch solutions, in joint order, and what it was solved with */
typedef struct {
    excavator_rt_angle_t q[EXCAVATOR_RT_CLOSED_MAX][6];
    bool exact[EXCAVATOR_RT_CLOSED_MAX];     /* its subproblems solved exactly */
    bool lands[EXCAVATOR_RT_CLOSED_MAX];     /* its product of exponentials reaches the target */
    int count;
    const excavator_rt_ik_settings_t *settings;   /* the tolerances of lands */
    const excavator_rt_real_t *lower, *upper;     /* the robot's q limits */
    const excavator_rt_real_t *near;              /* ik_nearest's q_near (a free joint's choice), or NULL */
    excavator_rt_real_t across6[3];               /* spherical wrists: a unit vector across axis 6 */
} excavator_rt_cf_branches_t;

/* The check of a branch: the arm's product of exponentials from the tip (Horner) down to a joint
 * f -- the tool's offset from joint f - 1's point (f = 0: the base's origin) and two columns of
 * the rotation, in the frame after the joints before f -- against the target in that frame. The
 * joints before f rotate it rigidly, so it is the whole check; the solvers share the tip's part
 * between branches that share those angles. |dx|^2 + |dy|^2 >= (2 sin(angle/2))^2 bounds the
 * rotation error's angle from above. */
typedef struct {
    excavator_rt_real_t point[3], x[3], y[3];
} excavator_rt_cf_frame_t;

/* ---- 3-vectors and rotations (row-major 3 x 3) ---------------------------------------------- */

static inline excavator_rt_real_t excavator_rt_cf_dot(const excavator_rt_real_t a[3], const excavator_rt_real_t b[3])
{
    return (a[0] * b[0]) + (a[1] * b[1]) + (a[2] * b[2]);
}

static inline void excavator_rt_cf_cross(const excavator_rt_real_t a[3], const excavator_rt_real_t b[3], excavator_rt_real_t out[3])
{
    out[0] = (a[1] * b[2]) - (a[2] * b[1]);
    out[1] = (a[2] * b[0]) - (a[0] * b[2]);
    out[2] = (a[0] * b[1]) - (a[1] * b[0]);
}

static inline excavator_rt_real_t excavator_rt_cf_norm(const excavator_rt_real_t a[3])
{
    return EXCAVATOR_RT_SQRT(excavator_rt_cf_dot(a, a));
}

/* out = m v (transpose: m^T v) */
static inline void excavator_rt_cf_apply(const excavator_rt_real_t m[9], bool transpose, const excavator_rt_real_t v[3],
                                 excavator_rt_real_t out[3])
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

/* The coordinate axis +-e_i of code +-(i + 1), by code + 3: a positive turn about it moves
 * component first towards second, by the angle's sine times sign (tables, not a switch: an
 * indirect jump per turn costs more than the turn; defined once, in excavator_rt_subproblems.c) */
extern const int excavator_rt_cf_first[7];
extern const int excavator_rt_cf_second[7];
extern const excavator_rt_real_t excavator_rt_cf_sign[7];

/* R(h_i, a) of joint i of g (row-major; Rodrigues: I + sin K + (1 - cos) K^2, or the plane
 * rotation of a coordinate axis) */
static inline void excavator_rt_cf_rotation(const excavator_rt_closed_form_t *g, int i, const excavator_rt_angle_t *a,
                                    excavator_rt_real_t r[9])
{
    const excavator_rt_real_t *k = g->h[i];
    excavator_rt_real_t s = a->s, c = a->c, v = EXCAVATOR_RT_R(1.0) - a->c;
    int code = g->axis[i];
    if (code != 0) {
        int j;
        s *= excavator_rt_cf_sign[code + 3];
        for (j = 0; j < 9; ++j) {
            r[j] = EXCAVATOR_RT_R(0.0);
        }
        switch ((code > 0) ? code : -code) {   /* (fixed places: r stays in registers) */
        case 1:
            r[0] = EXCAVATOR_RT_R(1.0);
            r[4] = c;
            r[5] = -s;
            r[7] = s;
            r[8] = c;
            break;
        case 2:
            r[0] = c;
            r[2] = s;
            r[4] = EXCAVATOR_RT_R(1.0);
            r[6] = -s;
            r[8] = c;
            break;
        default:
            r[0] = c;
            r[1] = -s;
            r[3] = s;
            r[4] = c;
            r[8] = EXCAVATOR_RT_R(1.0);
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

/* v turned by a about the coordinate axis of code (in place) */
static inline void excavator_rt_cf_axis_turn(int code, const excavator_rt_angle_t *a, excavator_rt_real_t v[3])
{
    int first = excavator_rt_cf_first[code + 3], second = excavator_rt_cf_second[code + 3];
    excavator_rt_real_t s = excavator_rt_cf_sign[code + 3] * a->s, c = a->c, x = v[first], y = v[second];
    v[first] = (c * x) - (s * y);
    v[second] = (s * x) + (c * y);
}

/* v rotated about joint i's axis k by a (in place): v c + (k x v) s + k (k.v)(1 - c) */
static inline void excavator_rt_cf_rotate(const excavator_rt_closed_form_t *g, int i, const excavator_rt_angle_t *a,
                                  excavator_rt_real_t v[3])
{
    const excavator_rt_real_t *k = g->h[i];
    excavator_rt_real_t kxv[3], along;
    int j;
    if (g->axis[i] != 0) {
        excavator_rt_cf_axis_turn(g->axis[i], a, v);
        return;
    }
    along = excavator_rt_cf_dot(k, v) * (EXCAVATOR_RT_R(1.0) - a->c);
    excavator_rt_cf_cross(k, v, kxv);
    for (j = 0; j < 3; ++j) {
        v[j] = (v[j] * a->c) + (kxv[j] * a->s) + (k[j] * along);
    }
}

/* v = r v in place */
static inline void excavator_rt_cf_turn(const excavator_rt_real_t r[9], excavator_rt_real_t v[3])
{
    excavator_rt_real_t a = v[0], b = v[1], c = v[2];
    v[0] = (r[0] * a) + (r[1] * b) + (r[2] * c);
    v[1] = (r[3] * a) + (r[4] * b) + (r[5] * c);
    v[2] = (r[6] * a) + (r[7] * b) + (r[8] * c);
}

static inline excavator_rt_angle_t excavator_rt_cf_negated(excavator_rt_angle_t a)
{
    excavator_rt_angle_t out;
    out.theta = -a.theta;
    out.s = -a.s;
    out.c = a.c;
    return out;
}

static inline excavator_rt_real_t excavator_rt_cf_max(excavator_rt_real_t a, excavator_rt_real_t b)
{
    return (a > b) ? a : b;
}

/* ---- angles and limits ---------------------------------------------------------------------- */

/* an angle from its sine and cosine (one libm call each, or the float kernels' sincos) */
static inline excavator_rt_angle_t excavator_rt_cf_angle(excavator_rt_real_t theta)
{
    excavator_rt_angle_t a;
    a.theta = theta;
#if EXCAVATOR_RT_FAST_TRIG
    excavator_rt_sincos(theta, &a.s, &a.c);
#else
    a.s = sin(theta);
    a.c = cos(theta);
#endif
    return a;
}

static inline excavator_rt_angle_t excavator_rt_cf_zero(void)
{
    excavator_rt_angle_t a;
    a.theta = EXCAVATOR_RT_R(0.0);
    a.s = EXCAVATOR_RT_R(0.0);
    a.c = EXCAVATOR_RT_R(1.0);
    return a;
}

/* x in [-pi, pi) by whole turns (one turn, the common case, without floor) */
static inline excavator_rt_real_t excavator_rt_cf_principal(excavator_rt_real_t x)
{
    const excavator_rt_real_t turn = EXCAVATOR_RT_R(2.0) * EXCAVATOR_RT_CF_PI;
    excavator_rt_real_t y = x;
    if (y >= EXCAVATOR_RT_CF_PI) {
        y -= turn;
    } else if (y < -EXCAVATOR_RT_CF_PI) {
        y += turn;
    } else {
        /* within */
    }
    if ((y < -EXCAVATOR_RT_CF_PI) || (y >= EXCAVATOR_RT_CF_PI)) {
        y = x - (turn * EXCAVATOR_RT_FLOOR((x + EXCAVATOR_RT_CF_PI) / turn));
    }
    return y;
}

/* value in [-pi, pi) if that lies within [lower, upper], else moved by whole turns to the
 * nearest value within them; false if no turn of it lies there. */
static inline bool excavator_rt_cf_wrap(excavator_rt_real_t *value, excavator_rt_real_t lower, excavator_rt_real_t upper)
{
    const excavator_rt_real_t turn = EXCAVATOR_RT_R(2.0) * EXCAVATOR_RT_CF_PI;
    excavator_rt_real_t x = excavator_rt_cf_principal(*value);
    if (x < lower) {
        x += turn * EXCAVATOR_RT_CEIL((lower - x) / turn);
    } else if (x > upper) {
        x -= turn * EXCAVATOR_RT_CEIL((x - upper) / turn);
    } else {
        /* within */
    }
    if ((x < lower) || (x > upper)) {
        return false;
    }
    *value = x;
    return true;
}

/* [lower, upper] widened by EXCAVATOR_RT_CLOSED_SLACK (relative to 1 + |limit|): an angle computed at a
 * limit lies within them by rounding, and is then clamped onto it (excavator_rt_cf_place) */
static inline void excavator_rt_cf_widen(excavator_rt_real_t lower, excavator_rt_real_t upper, excavator_rt_real_t *lo,
                                 excavator_rt_real_t *hi)
{
    *lo = lower - (EXCAVATOR_RT_CLOSED_SLACK * (EXCAVATOR_RT_R(1.0) + excavator_rt_abs(lower)));
    *hi = upper + (EXCAVATOR_RT_CLOSED_SLACK * (EXCAVATOR_RT_R(1.0) + excavator_rt_abs(upper)));
}

/* whether some turn of joint i's angle theta lies within its limits, widened by the slack (else
 * excavator_rt_cf_place drops every solution of the branch, which the solvers then skip) */
static inline bool excavator_rt_cf_fits(const excavator_rt_cf_branches_t *out, const excavator_rt_closed_form_t *g, int i,
                                excavator_rt_real_t theta)
{
    int k = g->joint[i];
    excavator_rt_real_t x = theta, lower = out->lower[k], upper = out->upper[k], lo, hi;
    bool fits;
    if (i == g->prismatic) {
        excavator_rt_cf_widen(lower, upper, &lo, &hi);
        fits = (x >= lo) && (x <= hi);
    } else if ((lower <= -EXCAVATOR_RT_CF_PI) && (upper >= EXCAVATOR_RT_CF_PI)) {
        fits = true;   /* [-pi, pi) lies within */
    } else {
        fits = excavator_rt_cf_wrap(&x, lower, upper);
        if (!fits) {
            excavator_rt_cf_widen(lower, upper, &lo, &hi);
            fits = excavator_rt_cf_wrap(&x, lo, hi);
        }
    }
    return fits;
}

/* ---- the check of a branch ------------------------------------------------------------------ */

static inline void excavator_rt_cf_tip(const excavator_rt_closed_form_t *g, excavator_rt_cf_frame_t *t)
{
    int i;
    for (i = 0; i < 3; ++i) {
        t->point[i] = g->p6t[i];
        t->x[i] = (i == 0) ? EXCAVATOR_RT_R(1.0) : EXCAVATOR_RT_R(0.0);
        t->y[i] = (i == 1) ? EXCAVATOR_RT_R(1.0) : EXCAVATOR_RT_R(0.0);
    }
}

/* whether got's point reaches want's, and its x and y columns turn to want's */
static inline bool excavator_rt_cf_reaches(const excavator_rt_cf_frame_t *got, const excavator_rt_cf_frame_t *want,
                                   const excavator_rt_ik_settings_t *settings)
{
    excavator_rt_real_t d = EXCAVATOR_RT_R(0.0);
    int j;
    for (j = 0; j < 3; ++j) {
        excavator_rt_real_t dp = got->point[j] - want->point[j];
        d += dp * dp;
    }
    return d <= (settings->tolerance_position * settings->tolerance_position);
}

static inline bool excavator_rt_cf_turns(const excavator_rt_cf_frame_t *got, const excavator_rt_cf_frame_t *want,
                                 const excavator_rt_ik_settings_t *settings)
{
    excavator_rt_real_t e = EXCAVATOR_RT_R(0.0);
    int j;
    for (j = 0; j < 3; ++j) {
        excavator_rt_real_t dx = got->x[j] - want->x[j], dy = got->y[j] - want->y[j];
        e += (dx * dx) + (dy * dy);
    }
    return e <= (settings->tolerance_orientation * settings->tolerance_orientation);
}

static inline void excavator_rt_cf_add(excavator_rt_cf_branches_t *out, const excavator_rt_angle_t q[6], bool exact,
                               bool lands)
{
    int i;
    if (out->count < EXCAVATOR_RT_CLOSED_MAX) {
        for (i = 0; i < 6; ++i) {
            out->q[out->count][i] = q[i];
        }
        out->exact[out->count] = exact;
        out->lands[out->count] = lands;
        ++out->count;
    }
}

/* ---- excavator_rt_subproblems.c --------------------------------------------------------------------- */

void excavator_rt_cf_product(const excavator_rt_real_t a[9], const excavator_rt_real_t b[9], excavator_rt_real_t out[9]);
void excavator_rt_cf_product_tn(const excavator_rt_real_t a[9], const excavator_rt_real_t b[9], excavator_rt_real_t out[9]);
void excavator_rt_cf_across(const excavator_rt_real_t k[3], excavator_rt_real_t x[3]);
excavator_rt_angle_t excavator_rt_sp1(const excavator_rt_closed_form_t *g, int i, const excavator_rt_real_t p1[3],
                      const excavator_rt_real_t p2[3]);
void excavator_rt_cf_harmonic(const excavator_rt_closed_form_t *g, int j, const excavator_rt_real_t h[3],
                      const excavator_rt_real_t p[3], excavator_rt_real_t abc[3]);
int excavator_rt_sp4(const excavator_rt_closed_form_t *g, int j, const excavator_rt_real_t h[3], const excavator_rt_real_t p[3],
             excavator_rt_real_t d, excavator_rt_real_t d_size, excavator_rt_angle_t theta[2], bool *exact, bool *singular);
int excavator_rt_sp3(const excavator_rt_closed_form_t *g, int j, const excavator_rt_real_t p1[3], const excavator_rt_real_t p2[3],
             excavator_rt_real_t d2, excavator_rt_angle_t theta[2], bool *exact);

/* a nearly straight wrist (excavator_rt_cf_three_parallel, excavator_rt_cf_wrist) */

/* The motion of joint j's subproblem 4, h^T R(k_j, theta) p (unit h and p), as theta turns: its
 * r = |(a, b)|. Where that is small but not free (a nearly straight wrist) the angle is
 * ill-conditioned, and moving it by delta turns the wrist by about r |delta| only: where r is
 * within sqrt(EXCAVATOR_RT_CLOSED_EXACT), a move of it with r |delta| within EXCAVATOR_RT_CLOSED_EXACT is tried
 * (excavator_rt_cf_moved), the check deciding. */
static inline excavator_rt_real_t excavator_rt_cf_motion(const excavator_rt_closed_form_t *g, int j, const excavator_rt_real_t h[3],
                                         const excavator_rt_real_t p[3])
{
    excavator_rt_real_t abc[3];
    excavator_rt_cf_harmonic(g, j, h, p, abc);
    return EXCAVATOR_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
}

static inline bool excavator_rt_cf_moved(excavator_rt_real_t r, excavator_rt_real_t from, excavator_rt_real_t to)
{
    return (r * excavator_rt_abs(excavator_rt_cf_principal(to - from))) <= EXCAVATOR_RT_CLOSED_EXACT;
}

/* ---- excavator_rt_closed_branches.c ----------------------------------------------------------------- */

void excavator_rt_cf_tail(const excavator_rt_closed_form_t *g, const excavator_rt_angle_t q[6], int last, int first,
                  bool point_only, excavator_rt_cf_frame_t *t);
void excavator_rt_cf_expect(const excavator_rt_real_t rpre[9], const excavator_rt_real_t origin[3],
                    const excavator_rt_real_t r06[9], const excavator_rt_real_t position[3], excavator_rt_cf_frame_t *want);
bool excavator_rt_cf_lands(const excavator_rt_cf_frame_t *got, const excavator_rt_cf_frame_t *want,
                   const excavator_rt_ik_settings_t *settings, bool position_only);
excavator_rt_angle_t excavator_rt_cf_preferred(const excavator_rt_cf_branches_t *out, const excavator_rt_closed_form_t *g, int i);
excavator_rt_real_t excavator_rt_cf_pair(excavator_rt_real_t pref, excavator_rt_real_t lo_a, excavator_rt_real_t hi_a, excavator_rt_real_t b0,
                         excavator_rt_real_t sigma, excavator_rt_real_t lo_b, excavator_rt_real_t hi_b, bool *found);
void excavator_rt_cf_image(const excavator_rt_real_t abc[3], excavator_rt_real_t lower, excavator_rt_real_t upper, excavator_rt_real_t *low,
                   excavator_rt_real_t *high);
excavator_rt_angle_t excavator_rt_cf_binding(const excavator_rt_cf_branches_t *out, const excavator_rt_closed_form_t *g, int i,
                             excavator_rt_real_t pref, excavator_rt_real_t offset, excavator_rt_real_t sign,
                             const excavator_rt_real_t abc[3], excavator_rt_real_t lo, excavator_rt_real_t hi);

/* ---- the families (excavator_rt_closed_parallel.c, excavator_rt_closed_wrist.c), for excavator_rt_ik_all ------------ */

void excavator_rt_cf_three_parallel(const excavator_rt_closed_form_t *g, const excavator_rt_real_t r06[9],
                            const excavator_rt_real_t p16[3], const excavator_rt_real_t p16_target[3],
                            excavator_rt_cf_branches_t *out);
void excavator_rt_cf_planar(const excavator_rt_closed_form_t *g, const excavator_rt_real_t r06[9],
                    const excavator_rt_real_t position[3], excavator_rt_cf_branches_t *out);
void excavator_rt_cf_spherical_wrist(const excavator_rt_closed_form_t *g, const excavator_rt_real_t r06[9],
                             const excavator_rt_real_t position[3], excavator_rt_cf_branches_t *out);
void excavator_rt_cf_spherical_wrist_meet(const excavator_rt_closed_form_t *g, const excavator_rt_real_t r06[9],
                                  const excavator_rt_real_t position[3], excavator_rt_cf_branches_t *out);

#endif /* EXCAVATOR_RT_CLOSED_INTERNAL_H */
