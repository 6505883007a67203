/* tgrt_closed_internal.h: internal to the closed-form IK (tgrt_ik_all; not part of the API) --
 * the constants and types its files share, the 3-vector, rotation, angle and check helpers their
 * loops call (static inline: gcc inlines them in each file as in one), and the one declaration of
 * each function that one of its files calls in another. The files:
 *
 *   tgrt_subproblems.c      subproblems 1, 3 and 4 on a joint's axis; the 3 x 3 products
 *   tgrt_closed_branches.c  a branch's check against the target; a free joint's representative
 *   tgrt_closed_parallel.c  the families of parallel axes: three parallel axes (UR-type), planar
 *   tgrt_closed_wrist.c     the families of a spherical wrist
 *   tgrt_closed.c           the method (its top comment), a 7R arm's given joint, the placement
 *                           into the limits, polish and rescue, and the entry point tgrt_ik_all */
#ifndef TGRT_CLOSED_INTERNAL_H
#define TGRT_CLOSED_INTERNAL_H

#include <math.h>

#include "tgrt.h"

#define TGRT_CF_PI TGRT_R(3.14159265358979323846)
/* below this a vector's length is no direction (its reciprocal stays finite in float) */
#define TGRT_CF_TINY TGRT_R(1e-30)

/* an angle with its sine and cosine */
typedef struct {
    tgrt_real_t theta, s, c;
} tgrt_angle_t;

/* A family's branch solutions, in joint order, and what it was solved with */
typedef struct {
    tgrt_angle_t q[TGRT_CLOSED_MAX][6];
    bool exact[TGRT_CLOSED_MAX];     /* its subproblems solved exactly */
    bool lands[TGRT_CLOSED_MAX];     /* its product of exponentials reaches the target */
    int count;
    const tgrt_ik_settings_t *settings;   /* the tolerances of lands */
    const tgrt_real_t *lower, *upper;     /* the robot's q limits */
    const tgrt_real_t *near;              /* ik_nearest's q_near (a free joint's choice), or NULL */
    tgrt_real_t across6[3];               /* spherical wrists: a unit vector across axis 6 */
} tgrt_cf_branches_t;

/* The check of a branch: the arm's product of exponentials from the tip (Horner) down to a joint
 * f -- the tool's offset from joint f - 1's point (f = 0: the base's origin) and two columns of
 * the rotation, in the frame after the joints before f -- against the target in that frame. The
 * joints before f rotate it rigidly, so it is the whole check; the solvers share the tip's part
 * between branches that share those angles. |dx|^2 + |dy|^2 >= (2 sin(angle/2))^2 bounds the
 * rotation error's angle from above. */
typedef struct {
    tgrt_real_t point[3], x[3], y[3];
} tgrt_cf_frame_t;

/* ---- 3-vectors and rotations (row-major 3 x 3) ---------------------------------------------- */

static inline tgrt_real_t tgrt_cf_dot(const tgrt_real_t a[3], const tgrt_real_t b[3])
{
    return (a[0] * b[0]) + (a[1] * b[1]) + (a[2] * b[2]);
}

static inline void tgrt_cf_cross(const tgrt_real_t a[3], const tgrt_real_t b[3], tgrt_real_t out[3])
{
    out[0] = (a[1] * b[2]) - (a[2] * b[1]);
    out[1] = (a[2] * b[0]) - (a[0] * b[2]);
    out[2] = (a[0] * b[1]) - (a[1] * b[0]);
}

static inline tgrt_real_t tgrt_cf_norm(const tgrt_real_t a[3])
{
    return TGRT_SQRT(tgrt_cf_dot(a, a));
}

/* out = m v (transpose: m^T v) */
static inline void tgrt_cf_apply(const tgrt_real_t m[9], bool transpose, const tgrt_real_t v[3],
                                 tgrt_real_t out[3])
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
 * indirect jump per turn costs more than the turn; defined once, in tgrt_subproblems.c) */
extern const int tgrt_cf_first[7];
extern const int tgrt_cf_second[7];
extern const tgrt_real_t tgrt_cf_sign[7];

/* R(h_i, a) of joint i of g (row-major; Rodrigues: I + sin K + (1 - cos) K^2, or the plane
 * rotation of a coordinate axis) */
static inline void tgrt_cf_rotation(const tgrt_closed_form_t *g, int i, const tgrt_angle_t *a,
                                    tgrt_real_t r[9])
{
    const tgrt_real_t *k = g->h[i];
    tgrt_real_t s = a->s, c = a->c, v = TGRT_R(1.0) - a->c;
    int code = g->axis[i];
    if (code != 0) {
        int j;
        s *= tgrt_cf_sign[code + 3];
        for (j = 0; j < 9; ++j) {
            r[j] = TGRT_R(0.0);
        }
        switch ((code > 0) ? code : -code) {   /* (fixed places: r stays in registers) */
        case 1:
            r[0] = TGRT_R(1.0);
            r[4] = c;
            r[5] = -s;
            r[7] = s;
            r[8] = c;
            break;
        case 2:
            r[0] = c;
            r[2] = s;
            r[4] = TGRT_R(1.0);
            r[6] = -s;
            r[8] = c;
            break;
        default:
            r[0] = c;
            r[1] = -s;
            r[3] = s;
            r[4] = c;
            r[8] = TGRT_R(1.0);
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
static inline void tgrt_cf_axis_turn(int code, const tgrt_angle_t *a, tgrt_real_t v[3])
{
    int first = tgrt_cf_first[code + 3], second = tgrt_cf_second[code + 3];
    tgrt_real_t s = tgrt_cf_sign[code + 3] * a->s, c = a->c, x = v[first], y = v[second];
    v[first] = (c * x) - (s * y);
    v[second] = (s * x) + (c * y);
}

/* v rotated about joint i's axis k by a (in place): v c + (k x v) s + k (k.v)(1 - c) */
static inline void tgrt_cf_rotate(const tgrt_closed_form_t *g, int i, const tgrt_angle_t *a,
                                  tgrt_real_t v[3])
{
    const tgrt_real_t *k = g->h[i];
    tgrt_real_t kxv[3], along;
    int j;
    if (g->axis[i] != 0) {
        tgrt_cf_axis_turn(g->axis[i], a, v);
        return;
    }
    along = tgrt_cf_dot(k, v) * (TGRT_R(1.0) - a->c);
    tgrt_cf_cross(k, v, kxv);
    for (j = 0; j < 3; ++j) {
        v[j] = (v[j] * a->c) + (kxv[j] * a->s) + (k[j] * along);
    }
}

/* v = r v in place */
static inline void tgrt_cf_turn(const tgrt_real_t r[9], tgrt_real_t v[3])
{
    tgrt_real_t a = v[0], b = v[1], c = v[2];
    v[0] = (r[0] * a) + (r[1] * b) + (r[2] * c);
    v[1] = (r[3] * a) + (r[4] * b) + (r[5] * c);
    v[2] = (r[6] * a) + (r[7] * b) + (r[8] * c);
}

static inline tgrt_angle_t tgrt_cf_negated(tgrt_angle_t a)
{
    tgrt_angle_t out;
    out.theta = -a.theta;
    out.s = -a.s;
    out.c = a.c;
    return out;
}

static inline tgrt_real_t tgrt_cf_max(tgrt_real_t a, tgrt_real_t b)
{
    return (a > b) ? a : b;
}

/* ---- angles and limits ---------------------------------------------------------------------- */

/* an angle from its sine and cosine (one libm call each, or the float kernels' sincos) */
static inline tgrt_angle_t tgrt_cf_angle(tgrt_real_t theta)
{
    tgrt_angle_t a;
    a.theta = theta;
#if TGRT_FAST_TRIG
    tgrt_sincos(theta, &a.s, &a.c);
#else
    a.s = sin(theta);
    a.c = cos(theta);
#endif
    return a;
}

static inline tgrt_angle_t tgrt_cf_zero(void)
{
    tgrt_angle_t a;
    a.theta = TGRT_R(0.0);
    a.s = TGRT_R(0.0);
    a.c = TGRT_R(1.0);
    return a;
}

/* x in [-pi, pi) by whole turns (one turn, the common case, without floor) */
static inline tgrt_real_t tgrt_cf_principal(tgrt_real_t x)
{
    const tgrt_real_t turn = TGRT_R(2.0) * TGRT_CF_PI;
    tgrt_real_t y = x;
    if (y >= TGRT_CF_PI) {
        y -= turn;
    } else if (y < -TGRT_CF_PI) {
        y += turn;
    } else {
        /* within */
    }
    if ((y < -TGRT_CF_PI) || (y >= TGRT_CF_PI)) {
        y = x - (turn * TGRT_FLOOR((x + TGRT_CF_PI) / turn));
    }
    return y;
}

/* value in [-pi, pi) if that lies within [lower, upper], else moved by whole turns to the
 * nearest value within them; false if no turn of it lies there. */
static inline bool tgrt_cf_wrap(tgrt_real_t *value, tgrt_real_t lower, tgrt_real_t upper)
{
    const tgrt_real_t turn = TGRT_R(2.0) * TGRT_CF_PI;
    tgrt_real_t x = tgrt_cf_principal(*value);
    if (x < lower) {
        x += turn * TGRT_CEIL((lower - x) / turn);
    } else if (x > upper) {
        x -= turn * TGRT_CEIL((x - upper) / turn);
    } else {
        /* within */
    }
    if ((x < lower) || (x > upper)) {
        return false;
    }
    *value = x;
    return true;
}

/* [lower, upper] widened by TGRT_CLOSED_SLACK (relative to 1 + |limit|): an angle computed at a
 * limit lies within them by rounding, and is then clamped onto it (tgrt_cf_place) */
static inline void tgrt_cf_widen(tgrt_real_t lower, tgrt_real_t upper, tgrt_real_t *lo,
                                 tgrt_real_t *hi)
{
    *lo = lower - (TGRT_CLOSED_SLACK * (TGRT_R(1.0) + tgrt_abs(lower)));
    *hi = upper + (TGRT_CLOSED_SLACK * (TGRT_R(1.0) + tgrt_abs(upper)));
}

/* whether some turn of joint i's angle theta lies within its limits, widened by the slack (else
 * tgrt_cf_place drops every solution of the branch, which the solvers then skip) */
static inline bool tgrt_cf_fits(const tgrt_cf_branches_t *out, const tgrt_closed_form_t *g, int i,
                                tgrt_real_t theta)
{
    int k = g->joint[i];
    tgrt_real_t x = theta, lower = out->lower[k], upper = out->upper[k], lo, hi;
    bool fits;
    if (i == g->prismatic) {
        tgrt_cf_widen(lower, upper, &lo, &hi);
        fits = (x >= lo) && (x <= hi);
    } else if ((lower <= -TGRT_CF_PI) && (upper >= TGRT_CF_PI)) {
        fits = true;   /* [-pi, pi) lies within */
    } else {
        fits = tgrt_cf_wrap(&x, lower, upper);
        if (!fits) {
            tgrt_cf_widen(lower, upper, &lo, &hi);
            fits = tgrt_cf_wrap(&x, lo, hi);
        }
    }
    return fits;
}

/* ---- the check of a branch ------------------------------------------------------------------ */

static inline void tgrt_cf_tip(const tgrt_closed_form_t *g, tgrt_cf_frame_t *t)
{
    int i;
    for (i = 0; i < 3; ++i) {
        t->point[i] = g->p6t[i];
        t->x[i] = (i == 0) ? TGRT_R(1.0) : TGRT_R(0.0);
        t->y[i] = (i == 1) ? TGRT_R(1.0) : TGRT_R(0.0);
    }
}

/* whether got's point reaches want's, and its x and y columns turn to want's */
static inline bool tgrt_cf_reaches(const tgrt_cf_frame_t *got, const tgrt_cf_frame_t *want,
                                   const tgrt_ik_settings_t *settings)
{
    tgrt_real_t d = TGRT_R(0.0);
    int j;
    for (j = 0; j < 3; ++j) {
        tgrt_real_t dp = got->point[j] - want->point[j];
        d += dp * dp;
    }
    return d <= (settings->tolerance_position * settings->tolerance_position);
}

static inline bool tgrt_cf_turns(const tgrt_cf_frame_t *got, const tgrt_cf_frame_t *want,
                                 const tgrt_ik_settings_t *settings)
{
    tgrt_real_t e = TGRT_R(0.0);
    int j;
    for (j = 0; j < 3; ++j) {
        tgrt_real_t dx = got->x[j] - want->x[j], dy = got->y[j] - want->y[j];
        e += (dx * dx) + (dy * dy);
    }
    return e <= (settings->tolerance_orientation * settings->tolerance_orientation);
}

static inline void tgrt_cf_add(tgrt_cf_branches_t *out, const tgrt_angle_t q[6], bool exact,
                               bool lands)
{
    int i;
    if (out->count < TGRT_CLOSED_MAX) {
        for (i = 0; i < 6; ++i) {
            out->q[out->count][i] = q[i];
        }
        out->exact[out->count] = exact;
        out->lands[out->count] = lands;
        ++out->count;
    }
}

/* ---- tgrt_subproblems.c --------------------------------------------------------------------- */

void tgrt_cf_product(const tgrt_real_t a[9], const tgrt_real_t b[9], tgrt_real_t out[9]);
void tgrt_cf_product_tn(const tgrt_real_t a[9], const tgrt_real_t b[9], tgrt_real_t out[9]);
void tgrt_cf_across(const tgrt_real_t k[3], tgrt_real_t x[3]);
tgrt_angle_t tgrt_sp1(const tgrt_closed_form_t *g, int i, const tgrt_real_t p1[3],
                      const tgrt_real_t p2[3]);
void tgrt_cf_harmonic(const tgrt_closed_form_t *g, int j, const tgrt_real_t h[3],
                      const tgrt_real_t p[3], tgrt_real_t abc[3]);
int tgrt_sp4(const tgrt_closed_form_t *g, int j, const tgrt_real_t h[3], const tgrt_real_t p[3],
             tgrt_real_t d, tgrt_real_t d_size, tgrt_angle_t theta[2], bool *exact, bool *singular);
int tgrt_sp3(const tgrt_closed_form_t *g, int j, const tgrt_real_t p1[3], const tgrt_real_t p2[3],
             tgrt_real_t d2, tgrt_angle_t theta[2], bool *exact);

/* a nearly straight wrist (tgrt_cf_three_parallel, tgrt_cf_wrist) */

/* The motion of joint j's subproblem 4, h^T R(k_j, theta) p (unit h and p), as theta turns: its
 * r = |(a, b)|. Where that is small but not free (a nearly straight wrist) the angle is
 * ill-conditioned, and moving it by delta turns the wrist by about r |delta| only: where r is
 * within sqrt(TGRT_CLOSED_EXACT), a move of it with r |delta| within TGRT_CLOSED_EXACT is tried
 * (tgrt_cf_moved), the check deciding. */
static inline tgrt_real_t tgrt_cf_motion(const tgrt_closed_form_t *g, int j, const tgrt_real_t h[3],
                                         const tgrt_real_t p[3])
{
    tgrt_real_t abc[3];
    tgrt_cf_harmonic(g, j, h, p, abc);
    return TGRT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
}

static inline bool tgrt_cf_moved(tgrt_real_t r, tgrt_real_t from, tgrt_real_t to)
{
    return (r * tgrt_abs(tgrt_cf_principal(to - from))) <= TGRT_CLOSED_EXACT;
}

/* ---- tgrt_closed_branches.c ----------------------------------------------------------------- */

void tgrt_cf_tail(const tgrt_closed_form_t *g, const tgrt_angle_t q[6], int last, int first,
                  bool point_only, tgrt_cf_frame_t *t);
void tgrt_cf_expect(const tgrt_real_t rpre[9], const tgrt_real_t origin[3],
                    const tgrt_real_t r06[9], const tgrt_real_t position[3], tgrt_cf_frame_t *want);
bool tgrt_cf_lands(const tgrt_cf_frame_t *got, const tgrt_cf_frame_t *want,
                   const tgrt_ik_settings_t *settings, bool position_only);
tgrt_angle_t tgrt_cf_preferred(const tgrt_cf_branches_t *out, const tgrt_closed_form_t *g, int i);
tgrt_real_t tgrt_cf_pair(tgrt_real_t pref, tgrt_real_t lo_a, tgrt_real_t hi_a, tgrt_real_t b0,
                         tgrt_real_t sigma, tgrt_real_t lo_b, tgrt_real_t hi_b, bool *found);
void tgrt_cf_image(const tgrt_real_t abc[3], tgrt_real_t lower, tgrt_real_t upper, tgrt_real_t *low,
                   tgrt_real_t *high);
tgrt_angle_t tgrt_cf_binding(const tgrt_cf_branches_t *out, const tgrt_closed_form_t *g, int i,
                             tgrt_real_t pref, tgrt_real_t offset, tgrt_real_t sign,
                             const tgrt_real_t abc[3], tgrt_real_t lo, tgrt_real_t hi);

/* ---- the families (tgrt_closed_parallel.c, tgrt_closed_wrist.c), for tgrt_ik_all ------------ */

void tgrt_cf_three_parallel(const tgrt_closed_form_t *g, const tgrt_real_t r06[9],
                            const tgrt_real_t p16[3], const tgrt_real_t p16_target[3],
                            tgrt_cf_branches_t *out);
void tgrt_cf_planar(const tgrt_closed_form_t *g, const tgrt_real_t r06[9],
                    const tgrt_real_t position[3], tgrt_cf_branches_t *out);
void tgrt_cf_spherical_wrist(const tgrt_closed_form_t *g, const tgrt_real_t r06[9],
                             const tgrt_real_t position[3], tgrt_cf_branches_t *out);
void tgrt_cf_spherical_wrist_meet(const tgrt_closed_form_t *g, const tgrt_real_t r06[9],
                                  const tgrt_real_t position[3], tgrt_cf_branches_t *out);

#endif /* TGRT_CLOSED_INTERNAL_H */
