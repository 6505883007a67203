/* Part of the C runtime of tripgen 0.1.0, copied for panda.h with its prefix. Do not edit. */
/* panda_rt_closed_internal.h: internal to the closed-form IK (panda_rt_ik_all; not part of the API) --
 * the constants and types its files share, the 3-vector, rotation, angle and check helpers their
 * loops call (static inline: gcc inlines them in each file as in one), and the one declaration of
 * each function that one of its files calls in another. The files:
 *
 *   panda_rt_subproblems.c      subproblems 1, 3 and 4 on a joint's axis; the 3 x 3 products
 *   panda_rt_closed_branches.c  a branch's check against the target; a free joint's representative
 *   panda_rt_closed_parallel.c  the families of parallel axes: three parallel axes (UR-type), planar
 *   panda_rt_closed_wrist.c     the families of a spherical wrist
 *   panda_rt_closed.c           the method (its top comment), a 7R arm's given joint, the placement
 *                           into the limits, polish and rescue, and the entry point panda_rt_ik_all */
#ifndef PANDA_RT_CLOSED_INTERNAL_H
#define PANDA_RT_CLOSED_INTERNAL_H

#include <math.h>

#include "panda_rt.h"

#define PANDA_RT_CF_PI PANDA_RT_R(3.14159265358979323846)
/* below this a vector's length is no direction (its reciprocal stays finite in float) */
#define PANDA_RT_CF_TINY PANDA_RT_R(1e-30)

/* an angle with its sine and cosine */
typedef struct {
    panda_rt_real_t theta, s, c;
} panda_rt_angle_t;

/* A family's branch solutions, in joint order, and what it was solved with */
typedef struct {
    panda_rt_angle_t q[PANDA_RT_CLOSED_MAX][6];
    bool exact[PANDA_RT_CLOSED_MAX];     /* its subproblems solved exactly */
    bool lands[PANDA_RT_CLOSED_MAX];     /* its product of exponentials reaches the target */
    int count;
    const panda_rt_ik_settings_t *settings;   /* the tolerances of lands */
    const panda_rt_real_t *lower, *upper;     /* the robot's q limits */
    const panda_rt_real_t *near;              /* ik_nearest's q_near (a free joint's choice), or NULL */
    panda_rt_real_t across6[3];               /* spherical wrists: a unit vector across axis 6 */
} panda_rt_cf_branches_t;

/* The check of a branch: the arm's product of exponentials from the tip (Horner) down to a joint
 * f -- the tool's offset from joint f - 1's point (f = 0: the base's origin) and two columns of
 * the rotation, in the frame after the joints before f -- against the target in that frame. The
 * joints before f rotate it rigidly, so it is the whole check; the solvers share the tip's part
 * between branches that share those angles. |dx|^2 + |dy|^2 >= (2 sin(angle/2))^2 bounds the
 * rotation error's angle from above. */
typedef struct {
    panda_rt_real_t point[3], x[3], y[3];
} panda_rt_cf_frame_t;

/* ---- 3-vectors and rotations (row-major 3 x 3) ---------------------------------------------- */

static inline panda_rt_real_t panda_rt_cf_dot(const panda_rt_real_t a[3], const panda_rt_real_t b[3])
{
    return (a[0] * b[0]) + (a[1] * b[1]) + (a[2] * b[2]);
}

static inline void panda_rt_cf_cross(const panda_rt_real_t a[3], const panda_rt_real_t b[3], panda_rt_real_t out[3])
{
    out[0] = (a[1] * b[2]) - (a[2] * b[1]);
    out[1] = (a[2] * b[0]) - (a[0] * b[2]);
    out[2] = (a[0] * b[1]) - (a[1] * b[0]);
}

static inline panda_rt_real_t panda_rt_cf_norm(const panda_rt_real_t a[3])
{
    return PANDA_RT_SQRT(panda_rt_cf_dot(a, a));
}

/* out = m v (transpose: m^T v) */
static inline void panda_rt_cf_apply(const panda_rt_real_t m[9], bool transpose, const panda_rt_real_t v[3],
                                 panda_rt_real_t out[3])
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
 * indirect jump per turn costs more than the turn; defined once, in panda_rt_subproblems.c) */
extern const int panda_rt_cf_first[7];
extern const int panda_rt_cf_second[7];
extern const panda_rt_real_t panda_rt_cf_sign[7];

/* R(h_i, a) of joint i of g (row-major; Rodrigues: I + sin K + (1 - cos) K^2, or the plane
 * rotation of a coordinate axis) */
static inline void panda_rt_cf_rotation(const panda_rt_closed_form_t *g, int i, const panda_rt_angle_t *a,
                                    panda_rt_real_t r[9])
{
    const panda_rt_real_t *k = g->h[i];
    panda_rt_real_t s = a->s, c = a->c, v = PANDA_RT_R(1.0) - a->c;
    int code = g->axis[i];
    if (code != 0) {
        int j;
        s *= panda_rt_cf_sign[code + 3];
        for (j = 0; j < 9; ++j) {
            r[j] = PANDA_RT_R(0.0);
        }
        switch ((code > 0) ? code : -code) {   /* (fixed places: r stays in registers) */
        case 1:
            r[0] = PANDA_RT_R(1.0);
            r[4] = c;
            r[5] = -s;
            r[7] = s;
            r[8] = c;
            break;
        case 2:
            r[0] = c;
            r[2] = s;
            r[4] = PANDA_RT_R(1.0);
            r[6] = -s;
            r[8] = c;
            break;
        default:
            r[0] = c;
            r[1] = -s;
            r[3] = s;
            r[4] = c;
            r[8] = PANDA_RT_R(1.0);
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
static inline void panda_rt_cf_axis_turn(int code, const panda_rt_angle_t *a, panda_rt_real_t v[3])
{
    int first = panda_rt_cf_first[code + 3], second = panda_rt_cf_second[code + 3];
    panda_rt_real_t s = panda_rt_cf_sign[code + 3] * a->s, c = a->c, x = v[first], y = v[second];
    v[first] = (c * x) - (s * y);
    v[second] = (s * x) + (c * y);
}

/* v rotated about joint i's axis k by a (in place): v c + (k x v) s + k (k.v)(1 - c) */
static inline void panda_rt_cf_rotate(const panda_rt_closed_form_t *g, int i, const panda_rt_angle_t *a,
                                  panda_rt_real_t v[3])
{
    const panda_rt_real_t *k = g->h[i];
    panda_rt_real_t kxv[3], along;
    int j;
    if (g->axis[i] != 0) {
        panda_rt_cf_axis_turn(g->axis[i], a, v);
        return;
    }
    along = panda_rt_cf_dot(k, v) * (PANDA_RT_R(1.0) - a->c);
    panda_rt_cf_cross(k, v, kxv);
    for (j = 0; j < 3; ++j) {
        v[j] = (v[j] * a->c) + (kxv[j] * a->s) + (k[j] * along);
    }
}

/* v = r v in place */
static inline void panda_rt_cf_turn(const panda_rt_real_t r[9], panda_rt_real_t v[3])
{
    panda_rt_real_t a = v[0], b = v[1], c = v[2];
    v[0] = (r[0] * a) + (r[1] * b) + (r[2] * c);
    v[1] = (r[3] * a) + (r[4] * b) + (r[5] * c);
    v[2] = (r[6] * a) + (r[7] * b) + (r[8] * c);
}

static inline panda_rt_angle_t panda_rt_cf_negated(panda_rt_angle_t a)
{
    panda_rt_angle_t out;
    out.theta = -a.theta;
    out.s = -a.s;
    out.c = a.c;
    return out;
}

static inline panda_rt_real_t panda_rt_cf_max(panda_rt_real_t a, panda_rt_real_t b)
{
    return (a > b) ? a : b;
}

/* ---- angles and limits ---------------------------------------------------------------------- */

/* an angle from its sine and cosine (one libm call each, or the float kernels' sincos) */
static inline panda_rt_angle_t panda_rt_cf_angle(panda_rt_real_t theta)
{
    panda_rt_angle_t a;
    a.theta = theta;
#if PANDA_RT_FAST_TRIG
    panda_rt_sincos(theta, &a.s, &a.c);
#else
    a.s = sin(theta);
    a.c = cos(theta);
#endif
    return a;
}

static inline panda_rt_angle_t panda_rt_cf_zero(void)
{
    panda_rt_angle_t a;
    a.theta = PANDA_RT_R(0.0);
    a.s = PANDA_RT_R(0.0);
    a.c = PANDA_RT_R(1.0);
    return a;
}

/* x in [-pi, pi) by whole turns (one turn, the common case, without floor) */
static inline panda_rt_real_t panda_rt_cf_principal(panda_rt_real_t x)
{
    const panda_rt_real_t turn = PANDA_RT_R(2.0) * PANDA_RT_CF_PI;
    panda_rt_real_t y = x;
    if (y >= PANDA_RT_CF_PI) {
        y -= turn;
    } else if (y < -PANDA_RT_CF_PI) {
        y += turn;
    } else {
        /* within */
    }
    if ((y < -PANDA_RT_CF_PI) || (y >= PANDA_RT_CF_PI)) {
        y = x - (turn * PANDA_RT_FLOOR((x + PANDA_RT_CF_PI) / turn));
    }
    return y;
}

/* value in [-pi, pi) if that lies within [lower, upper], else moved by whole turns to the
 * nearest value within them; false if no turn of it lies there. */
static inline bool panda_rt_cf_wrap(panda_rt_real_t *value, panda_rt_real_t lower, panda_rt_real_t upper)
{
    const panda_rt_real_t turn = PANDA_RT_R(2.0) * PANDA_RT_CF_PI;
    panda_rt_real_t x = panda_rt_cf_principal(*value);
    if (x < lower) {
        x += turn * PANDA_RT_CEIL((lower - x) / turn);
    } else if (x > upper) {
        x -= turn * PANDA_RT_CEIL((x - upper) / turn);
    } else {
        /* within */
    }
    if ((x < lower) || (x > upper)) {
        return false;
    }
    *value = x;
    return true;
}

/* [lower, upper] widened by PANDA_RT_CLOSED_SLACK (relative to 1 + |limit|): an angle computed at a
 * limit lies within them by rounding, and is then clamped onto it (panda_rt_cf_place) */
static inline void panda_rt_cf_widen(panda_rt_real_t lower, panda_rt_real_t upper, panda_rt_real_t *lo,
                                 panda_rt_real_t *hi)
{
    *lo = lower - (PANDA_RT_CLOSED_SLACK * (PANDA_RT_R(1.0) + panda_rt_abs(lower)));
    *hi = upper + (PANDA_RT_CLOSED_SLACK * (PANDA_RT_R(1.0) + panda_rt_abs(upper)));
}

/* whether some turn of joint i's angle theta lies within its limits, widened by the slack (else
 * panda_rt_cf_place drops every solution of the branch, which the solvers then skip) */
static inline bool panda_rt_cf_fits(const panda_rt_cf_branches_t *out, const panda_rt_closed_form_t *g, int i,
                                panda_rt_real_t theta)
{
    int k = g->joint[i];
    panda_rt_real_t x = theta, lower = out->lower[k], upper = out->upper[k], lo, hi;
    bool fits;
    if (i == g->prismatic) {
        panda_rt_cf_widen(lower, upper, &lo, &hi);
        fits = (x >= lo) && (x <= hi);
    } else if ((lower <= -PANDA_RT_CF_PI) && (upper >= PANDA_RT_CF_PI)) {
        fits = true;   /* [-pi, pi) lies within */
    } else {
        fits = panda_rt_cf_wrap(&x, lower, upper);
        if (!fits) {
            panda_rt_cf_widen(lower, upper, &lo, &hi);
            fits = panda_rt_cf_wrap(&x, lo, hi);
        }
    }
    return fits;
}

/* ---- the check of a branch ------------------------------------------------------------------ */

static inline void panda_rt_cf_tip(const panda_rt_closed_form_t *g, panda_rt_cf_frame_t *t)
{
    int i;
    for (i = 0; i < 3; ++i) {
        t->point[i] = g->p6t[i];
        t->x[i] = (i == 0) ? PANDA_RT_R(1.0) : PANDA_RT_R(0.0);
        t->y[i] = (i == 1) ? PANDA_RT_R(1.0) : PANDA_RT_R(0.0);
    }
}

/* whether got's point reaches want's, and its x and y columns turn to want's */
static inline bool panda_rt_cf_reaches(const panda_rt_cf_frame_t *got, const panda_rt_cf_frame_t *want,
                                   const panda_rt_ik_settings_t *settings)
{
    panda_rt_real_t d = PANDA_RT_R(0.0);
    int j;
    for (j = 0; j < 3; ++j) {
        panda_rt_real_t dp = got->point[j] - want->point[j];
        d += dp * dp;
    }
    return d <= (settings->tolerance_position * settings->tolerance_position);
}

static inline bool panda_rt_cf_turns(const panda_rt_cf_frame_t *got, const panda_rt_cf_frame_t *want,
                                 const panda_rt_ik_settings_t *settings)
{
    panda_rt_real_t e = PANDA_RT_R(0.0);
    int j;
    for (j = 0; j < 3; ++j) {
        panda_rt_real_t dx = got->x[j] - want->x[j], dy = got->y[j] - want->y[j];
        e += (dx * dx) + (dy * dy);
    }
    return e <= (settings->tolerance_orientation * settings->tolerance_orientation);
}

static inline void panda_rt_cf_add(panda_rt_cf_branches_t *out, const panda_rt_angle_t q[6], bool exact,
                               bool lands)
{
    int i;
    if (out->count < PANDA_RT_CLOSED_MAX) {
        for (i = 0; i < 6; ++i) {
            out->q[out->count][i] = q[i];
        }
        out->exact[out->count] = exact;
        out->lands[out->count] = lands;
        ++out->count;
    }
}

/* ---- panda_rt_subproblems.c --------------------------------------------------------------------- */

void panda_rt_cf_product(const panda_rt_real_t a[9], const panda_rt_real_t b[9], panda_rt_real_t out[9]);
void panda_rt_cf_product_tn(const panda_rt_real_t a[9], const panda_rt_real_t b[9], panda_rt_real_t out[9]);
void panda_rt_cf_across(const panda_rt_real_t k[3], panda_rt_real_t x[3]);
panda_rt_angle_t panda_rt_sp1(const panda_rt_closed_form_t *g, int i, const panda_rt_real_t p1[3],
                      const panda_rt_real_t p2[3]);
void panda_rt_cf_harmonic(const panda_rt_closed_form_t *g, int j, const panda_rt_real_t h[3],
                      const panda_rt_real_t p[3], panda_rt_real_t abc[3]);
int panda_rt_sp4(const panda_rt_closed_form_t *g, int j, const panda_rt_real_t h[3], const panda_rt_real_t p[3],
             panda_rt_real_t d, panda_rt_real_t d_size, panda_rt_angle_t theta[2], bool *exact, bool *singular);
int panda_rt_sp3(const panda_rt_closed_form_t *g, int j, const panda_rt_real_t p1[3], const panda_rt_real_t p2[3],
             panda_rt_real_t d2, panda_rt_angle_t theta[2], bool *exact);

/* a nearly straight wrist (panda_rt_cf_three_parallel, panda_rt_cf_wrist) */

/* The motion of joint j's subproblem 4, h^T R(k_j, theta) p (unit h and p), as theta turns: its
 * r = |(a, b)|. Where that is small but not free (a nearly straight wrist) the angle is
 * ill-conditioned, and moving it by delta turns the wrist by about r |delta| only: where r is
 * within sqrt(PANDA_RT_CLOSED_EXACT), a move of it with r |delta| within PANDA_RT_CLOSED_EXACT is tried
 * (panda_rt_cf_moved), the check deciding. */
static inline panda_rt_real_t panda_rt_cf_motion(const panda_rt_closed_form_t *g, int j, const panda_rt_real_t h[3],
                                         const panda_rt_real_t p[3])
{
    panda_rt_real_t abc[3];
    panda_rt_cf_harmonic(g, j, h, p, abc);
    return PANDA_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
}

static inline bool panda_rt_cf_moved(panda_rt_real_t r, panda_rt_real_t from, panda_rt_real_t to)
{
    return (r * panda_rt_abs(panda_rt_cf_principal(to - from))) <= PANDA_RT_CLOSED_EXACT;
}

/* ---- panda_rt_closed_branches.c ----------------------------------------------------------------- */

void panda_rt_cf_tail(const panda_rt_closed_form_t *g, const panda_rt_angle_t q[6], int last, int first,
                  bool point_only, panda_rt_cf_frame_t *t);
void panda_rt_cf_expect(const panda_rt_real_t rpre[9], const panda_rt_real_t origin[3],
                    const panda_rt_real_t r06[9], const panda_rt_real_t position[3], panda_rt_cf_frame_t *want);
bool panda_rt_cf_lands(const panda_rt_cf_frame_t *got, const panda_rt_cf_frame_t *want,
                   const panda_rt_ik_settings_t *settings, bool position_only);
panda_rt_angle_t panda_rt_cf_preferred(const panda_rt_cf_branches_t *out, const panda_rt_closed_form_t *g, int i);
panda_rt_real_t panda_rt_cf_pair(panda_rt_real_t pref, panda_rt_real_t lo_a, panda_rt_real_t hi_a, panda_rt_real_t b0,
                         panda_rt_real_t sigma, panda_rt_real_t lo_b, panda_rt_real_t hi_b, bool *found);
void panda_rt_cf_image(const panda_rt_real_t abc[3], panda_rt_real_t lower, panda_rt_real_t upper, panda_rt_real_t *low,
                   panda_rt_real_t *high);
panda_rt_angle_t panda_rt_cf_binding(const panda_rt_cf_branches_t *out, const panda_rt_closed_form_t *g, int i,
                             panda_rt_real_t pref, panda_rt_real_t offset, panda_rt_real_t sign,
                             const panda_rt_real_t abc[3], panda_rt_real_t lo, panda_rt_real_t hi);

/* ---- the families (panda_rt_closed_parallel.c, panda_rt_closed_wrist.c), for panda_rt_ik_all ------------ */

void panda_rt_cf_three_parallel(const panda_rt_closed_form_t *g, const panda_rt_real_t r06[9],
                            const panda_rt_real_t p16[3], const panda_rt_real_t p16_target[3],
                            panda_rt_cf_branches_t *out);
void panda_rt_cf_planar(const panda_rt_closed_form_t *g, const panda_rt_real_t r06[9],
                    const panda_rt_real_t position[3], panda_rt_cf_branches_t *out);
void panda_rt_cf_spherical_wrist(const panda_rt_closed_form_t *g, const panda_rt_real_t r06[9],
                             const panda_rt_real_t position[3], panda_rt_cf_branches_t *out);
void panda_rt_cf_spherical_wrist_meet(const panda_rt_closed_form_t *g, const panda_rt_real_t r06[9],
                                  const panda_rt_real_t position[3], panda_rt_cf_branches_t *out);

#endif /* PANDA_RT_CLOSED_INTERNAL_H */
