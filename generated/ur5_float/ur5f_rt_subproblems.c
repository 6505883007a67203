/* Part of the C runtime of tripgen 0.1.0, copied for ur5f.h with its prefix. Do not edit. */
/* ur5f_rt_subproblems.c: the canonical geometric subproblems of the closed-form IK (Paden-Kahan,
 * numbered as IK-Geo's) about joint i's axis of the geometry descriptor -- 1 (the angle that turns
 * p1 closest to p2), 3 (a distance) and 4 (a height), which reduce to a cos + b sin + c
 * (ur5f_rt_cf_harmonic) -- their angles with the sine and cosine they give algebraically; and the
 * 3 x 3 products and the unit vector across an axis that the families share (out of line).
 * tripgen.closed_form.subproblems is the Python reference. */
#include <math.h>

#include "ur5f_rt_closed_internal.h"

/* the coordinate-axis tables (ur5f_rt_closed_internal.h) */
const int ur5f_rt_cf_first[7] = { 0, 2, 1, 0, 1, 2, 0 };
const int ur5f_rt_cf_second[7] = { 1, 0, 2, 0, 2, 0, 1 };
const ur5f_rt_real_t ur5f_rt_cf_sign[7] = { UR5F_RT_R(-1.0), UR5F_RT_R(-1.0), UR5F_RT_R(-1.0), UR5F_RT_R(0.0),
                                      UR5F_RT_R(1.0), UR5F_RT_R(1.0), UR5F_RT_R(1.0) };

/* out = a b and a^T b (row-major 3 x 3) */
void ur5f_rt_cf_product(const ur5f_rt_real_t a[9], const ur5f_rt_real_t b[9], ur5f_rt_real_t out[9])
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            out[(3 * i) + j] = (a[3 * i] * b[j]) + (a[(3 * i) + 1] * b[3 + j]) +
                               (a[(3 * i) + 2] * b[6 + j]);
        }
    }
}

void ur5f_rt_cf_product_tn(const ur5f_rt_real_t a[9], const ur5f_rt_real_t b[9], ur5f_rt_real_t out[9])
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            out[(3 * i) + j] = (a[i] * b[j]) + (a[3 + i] * b[3 + j]) + (a[6 + i] * b[6 + j]);
        }
    }
}

/* a unit vector across the unit axis k */
void ur5f_rt_cf_across(const ur5f_rt_real_t k[3], ur5f_rt_real_t x[3])
{
    ur5f_rt_real_t d, n;
    int i;
    x[0] = (ur5f_rt_abs(k[0]) < UR5F_RT_R(0.9)) ? UR5F_RT_R(1.0) : UR5F_RT_R(0.0);
    x[1] = UR5F_RT_R(1.0) - x[0];
    x[2] = UR5F_RT_R(0.0);
    d = ur5f_rt_cf_dot(x, k);
    for (i = 0; i < 3; ++i) {
        x[i] -= d * k[i];
    }
    n = UR5F_RT_R(1.0) / ur5f_rt_cf_norm(x);
    for (i = 0; i < 3; ++i) {
        x[i] *= n;
    }
}

/* the angle of (c, s) = (x, y) / |(x, y)|, its theta atan2 of that very sine and cosine (so the
 * angle returned is the one a check by s and c passes); zero where (x, y) has no direction (p1
 * or p2 on the axis: every angle is as close) */
static ur5f_rt_angle_t ur5f_rt_cf_direction(ur5f_rt_real_t x, ur5f_rt_real_t y)
{
    ur5f_rt_angle_t out;
    ur5f_rt_real_t n = UR5F_RT_SQRT((x * x) + (y * y));
    if (n > UR5F_RT_CF_TINY) {
        ur5f_rt_real_t inverse = UR5F_RT_R(1.0) / n;
        out.s = y * inverse;
        out.c = x * inverse;
        out.theta = UR5F_RT_ATAN2(out.s, out.c);
    } else {
        out.theta = UR5F_RT_R(0.0);
        out.s = UR5F_RT_R(0.0);
        out.c = UR5F_RT_R(1.0);
    }
    return out;
}

/* Subproblem 1: the angle with R(k, theta) p1 closest to p2, k joint i's axis: atan2 of
 * k.(a x b) and a.b for the parts a, b of p1, p2 across k (k.(a x b) = k.(p1 x p2), a.b = p1.p2 -
 * (k.p1)(k.p2)); about a coordinate axis, of the two components across it. */
ur5f_rt_angle_t ur5f_rt_sp1(const ur5f_rt_closed_form_t *g, int i, const ur5f_rt_real_t p1[3],
                      const ur5f_rt_real_t p2[3])
{
    const ur5f_rt_real_t *k = g->h[i];
    ur5f_rt_real_t c[3], x, y;
    int code = g->axis[i];
    if (code != 0) {
        int first = ur5f_rt_cf_first[code + 3], second = ur5f_rt_cf_second[code + 3];
        y = ur5f_rt_cf_sign[code + 3] * ((p1[first] * p2[second]) - (p1[second] * p2[first]));
        x = (p1[first] * p2[first]) + (p1[second] * p2[second]);
    } else {
        ur5f_rt_cf_cross(p1, p2, c);
        y = ur5f_rt_cf_dot(k, c);
        x = ur5f_rt_cf_dot(p1, p2) - (ur5f_rt_cf_dot(k, p1) * ur5f_rt_cf_dot(k, p2));
    }
    return ur5f_rt_cf_direction(x, y);
}

/* h^T R(k, theta) p = a cos(theta) + b sin(theta) + c, k joint j's axis: a = h.(p across k),
 * b = h.(k x p), c = (h.k)(k.p) (about a coordinate axis, from the components across and
 * along it) */
void ur5f_rt_cf_harmonic(const ur5f_rt_closed_form_t *g, int j, const ur5f_rt_real_t h[3],
                      const ur5f_rt_real_t p[3], ur5f_rt_real_t abc[3])
{
    const ur5f_rt_real_t *k = g->h[j];
    ur5f_rt_real_t kp, perpendicular[3], kxp[3];
    int i, code = g->axis[j];
    if (code != 0) {
        int first = ur5f_rt_cf_first[code + 3], second = ur5f_rt_cf_second[code + 3];
        int along = ((code > 0) ? code : -code) - 1;
        abc[0] = (h[first] * p[first]) + (h[second] * p[second]);
        abc[1] = ur5f_rt_cf_sign[code + 3] * ((h[second] * p[first]) - (h[first] * p[second]));
        abc[2] = h[along] * p[along];
    } else {
        kp = ur5f_rt_cf_dot(k, p);
        for (i = 0; i < 3; ++i) {
            perpendicular[i] = p[i] - (kp * k[i]);
        }
        ur5f_rt_cf_cross(k, p, kxp);
        abc[0] = ur5f_rt_cf_dot(h, perpendicular);
        abc[1] = ur5f_rt_cf_dot(h, kxp);
        abc[2] = ur5f_rt_cf_dot(h, k) * kp;
    }
}

/* |v| bounded cheaply from above (within sqrt(3)): the size of the terms a product with v rounds */
static ur5f_rt_real_t ur5f_rt_cf_size(const ur5f_rt_real_t v[3])
{
    return (ur5f_rt_abs(v[0]) + ur5f_rt_abs(v[1])) + ur5f_rt_abs(v[2]);
}

/* Subproblem 4: the angles (two, one at the tangent) with h^T R(k, theta) p = d, k joint j's
 * axis, d_size the size of the terms d was computed from (subproblem 3's squared lengths, else 0);
 * the count, in *exact whether they solve it (else the one angle nearest to it), and in
 * *singular whether the angle is free: h^T R p moves by less than UR5F_RT_CLOSED_FREE (relative to the
 * arm) as theta turns, so that any angle solves it as well as another (a singular branch: the
 * caller picks its representative; theta[0] is 0). */
int ur5f_rt_sp4(const ur5f_rt_closed_form_t *g, int j, const ur5f_rt_real_t h[3], const ur5f_rt_real_t p[3],
             ur5f_rt_real_t d, ur5f_rt_real_t d_size, ur5f_rt_angle_t theta[2], bool *exact, bool *singular)
{
    ur5f_rt_real_t abc[3], a, b, c, r, rest, base, scale, rounded;
    ur5f_rt_real_t cb, sb, cs, ss, spread, inverse;
    ur5f_rt_cf_harmonic(g, j, h, p, abc);
    a = abc[0];
    b = abc[1];
    c = abc[2];
    r = UR5F_RT_SQRT((a * a) + (b * b));
    rest = d - c;
    scale = ur5f_rt_cf_max(UR5F_RT_R(1.0), ur5f_rt_cf_max(ur5f_rt_abs(d), r + ur5f_rt_abs(c)));
    *singular = r <= (UR5F_RT_CLOSED_FREE * scale);
    if (*singular) {
        theta[0].theta = UR5F_RT_R(0.0);
        theta[0].s = UR5F_RT_R(0.0);
        theta[0].c = UR5F_RT_R(1.0);
        *exact = ur5f_rt_abs(rest) <= (UR5F_RT_CLOSED_EXACT * scale);
        return 1;
    }
    inverse = UR5F_RT_R(1.0) / r;
    cb = a * inverse;
    sb = b * inverse;
    base = UR5F_RT_ATAN2(sb, cb);   /* (of the sine and cosine the angles carry) */
    /* at the tangent (the elbow stretched or folded) one angle, also where the two lie so close
     * that their middle's residual, r - |rest|, is within UR5F_RT_CLOSED_TANGENT of the terms it was
     * rounded from (their rounding then decides the spread, of the order of its square root, not
     * the target; relative to the terms, not to the arm: an elbow's squared lengths are a tenth
     * of the arm's size, and a zone that wide merges two solutions float tells apart) */
    rounded = ur5f_rt_cf_max(ur5f_rt_cf_size(h) * ur5f_rt_cf_size(p), ur5f_rt_cf_max(ur5f_rt_abs(d), d_size));
    if ((r - ur5f_rt_abs(rest)) <= (UR5F_RT_CLOSED_TANGENT * rounded)) {
        bool positive = rest > UR5F_RT_R(0.0);
        theta[0].theta = positive ? base : (base + UR5F_RT_CF_PI);
        theta[0].s = positive ? sb : -sb;
        theta[0].c = positive ? cb : -cb;
        *exact = (ur5f_rt_abs(rest) - r) <= (UR5F_RT_CLOSED_EXACT * scale);
        return 1;
    }
    *exact = true;
    /* acos(rest / r) = atan2(sqrt(r^2 - rest^2), rest) */
    ss = UR5F_RT_SQRT((r - rest) * (r + rest)) * inverse;
    cs = rest * inverse;
    spread = UR5F_RT_ATAN2(ss, cs);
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
int ur5f_rt_sp3(const ur5f_rt_closed_form_t *g, int j, const ur5f_rt_real_t p1[3], const ur5f_rt_real_t p2[3],
             ur5f_rt_real_t d2, ur5f_rt_angle_t theta[2], bool *exact)
{
    bool singular;   /* (only where a link lies along its axis: no arm's elbow) */
    ur5f_rt_real_t squares = ur5f_rt_cf_dot(p1, p1) + ur5f_rt_cf_dot(p2, p2);
    return ur5f_rt_sp4(g, j, p2, p1, UR5F_RT_R(0.5) * (squares - d2), UR5F_RT_R(0.5) * (squares + d2),
                    theta, exact, &singular);
}
