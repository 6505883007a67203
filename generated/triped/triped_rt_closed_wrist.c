/* Part of the C runtime of tripgen 0.1.0, copied for triped.h with its prefix. Do not edit. */
/* triped_rt_closed_wrist.c: the closed-form families of a spherical wrist (axes 4, 5, 6 meet), each
 * adding its branch solutions in joint order (triped_rt_cf_branches_t) -- after parallel axes 2 and 3
 * the wrist centre gives q1 (subproblem 4), q3 (3) and q2 (1); after axes 1 and 2 that meet, q3
 * (3), q1 (4) and q2 (1); then the orientation q4 (4), q5 and q6 (1). A straight wrist's free q4
 * and a singular shoulder's free q1 are moved where the other joints fit their limits
 * (triped_rt_cf_straight_wrist, triped_rt_cf_free_shoulder). */
#include <math.h>

#include "triped_rt_closed_internal.h"

/* A singular shoulder's q1 (the wrist centre, or the point from which the elbow reaches it, on
 * axis 1: q1 free, and q2, q3 do not depend on it): q_near's, else 0 -- unless the wrist's q5
 * then leaves its limits. q1 turns the target's axis 6, n = R06 h6, about axis 1 as the wrist
 * sees it: h4^T R(h5, q5) h6 = h4_1^T R(h1, -q1) n for h4_1 = R2 R3 h4, and q5's limits bound
 * the left side to its range over them. Where axis 4 lies along axis 1 (sigma = +-1 their
 * relative direction) q5 does not depend on q1 but q4 does, q4 = q4(0) - sigma q1: then q1
 * where q4 of one of the wrist's branches fits its limits (triped_rt_cf_pair). */
static triped_rt_angle_t triped_rt_cf_free_shoulder(const triped_rt_cf_branches_t *out,
                                          const triped_rt_closed_form_t *g, const triped_rt_real_t r2[9],
                                          const triped_rt_real_t r3[9], const triped_rt_real_t r06[9])
{
    triped_rt_angle_t t4[2];
    triped_rt_real_t r23[9], r36[9], h4_1[3], n[3], w[3], abc[3], low, high, pref, sigma, chosen;
    int k = g->joint[4], a = g->joint[0], b = g->joint[3], n4, i;
    bool exact, singular, found = false;
    triped_rt_cf_product(r2, r3, r23);
    triped_rt_cf_apply(r23, false, g->h[3], h4_1);
    triped_rt_cf_cross(h4_1, g->h[0], w);
    if (triped_rt_cf_dot(w, w) <= (TRIPED_RT_CLOSED_FREE * TRIPED_RT_CLOSED_FREE)) {
        pref = triped_rt_cf_preferred(out, g, 0).theta;
        sigma = (triped_rt_cf_dot(h4_1, g->h[0]) >= TRIPED_RT_R(0.0)) ? TRIPED_RT_R(1.0) : TRIPED_RT_R(-1.0);
        /* the wrist's q4 branches at q1 = 0 (R13 = R23) */
        triped_rt_cf_product_tn(r23, r06, r36);
        triped_rt_cf_apply(r36, false, g->h[5], w);
        n4 = triped_rt_sp4(g, 3, g->h[4], w, triped_rt_cf_dot(g->h[4], g->h[5]), TRIPED_RT_R(0.0), t4, &exact,
                      &singular);
        chosen = pref;
        for (i = 0; (i < n4) && !singular && !found; ++i) {
            chosen = triped_rt_cf_pair(pref, out->lower[a], out->upper[a], -t4[i].theta, sigma,
                                  out->lower[b], out->upper[b], &found);
        }
        return found ? triped_rt_cf_angle(chosen) : triped_rt_cf_preferred(out, g, 0);
    }
    triped_rt_cf_apply(r06, false, g->h[5], n);
    triped_rt_cf_harmonic(g, 4, g->h[3], g->h[5], abc);
    triped_rt_cf_image(abc, out->lower[k], out->upper[k], &low, &high);
    triped_rt_cf_harmonic(g, 0, h4_1, n, abc);
    return triped_rt_cf_binding(out, g, 0, triped_rt_cf_preferred(out, g, 0).theta, TRIPED_RT_R(0.0),
                           TRIPED_RT_R(-1.0), abc, low, high);
}

/* q5 and q6 of a spherical wrist from q4 (set in q[3]), for w = R36 h6 and m = R36 x (x a unit
 * vector across h6): R5 h6 = R4^T w (subproblem 1 about h5), then R6 x = R5^T R4^T m (1 about
 * h6) */
static inline void triped_rt_cf_wrist_rest(const triped_rt_closed_form_t *g, const triped_rt_real_t w[3],
                                      const triped_rt_real_t x[3], const triped_rt_real_t m[3],
                                      triped_rt_angle_t q[6])
{
    triped_rt_angle_t back4 = triped_rt_cf_negated(q[3]), back5;
    triped_rt_real_t y[3], z[3];
    triped_rt_copy(w, y, 3);
    triped_rt_cf_rotate(g, 3, &back4, y);
    q[4] = triped_rt_sp1(g, 4, g->h[5], y);
    back5 = triped_rt_cf_negated(q[4]);
    triped_rt_copy(m, z, 3);
    triped_rt_cf_rotate(g, 3, &back4, z);
    triped_rt_cf_rotate(g, 4, &back5, z);
    q[5] = triped_rt_sp1(g, 5, x, z);
}

/* A straight wrist's q4 (w along axis 4: q4 free, only q4 + sigma q6 counts): pref (q_near's,
 * else 0; a nearly straight wrist's: its subproblem's, ill-conditioned),
 * moved where q6 then fits its limits too (triped_rt_cf_pair); q6 at q4 = 0 tells where that is. */
static triped_rt_angle_t triped_rt_cf_straight_wrist(const triped_rt_cf_branches_t *out,
                                           const triped_rt_closed_form_t *g, const triped_rt_real_t w[3],
                                           const triped_rt_real_t x[3], const triped_rt_real_t m[3],
                                           triped_rt_real_t pref, triped_rt_angle_t q[6])
{
    int a = g->joint[3], b = g->joint[5];
    triped_rt_real_t chosen;
    bool found;
    q[3] = triped_rt_cf_zero();
    triped_rt_cf_wrist_rest(g, w, x, m, q);
    chosen = triped_rt_cf_pair(pref, out->lower[a], out->upper[a], q[5].theta,
                          (triped_rt_cf_dot(g->h[3], w) >= TRIPED_RT_R(0.0)) ? TRIPED_RT_R(1.0) : TRIPED_RT_R(-1.0),
                          out->lower[b], out->upper[b], &found);
    return (chosen == TRIPED_RT_R(0.0)) ? triped_rt_cf_zero() : triped_rt_cf_angle(chosen);
}

/* q4, q5, q6 of a spherical wrist after the first three joints' rotation r13 (q[0..2] set):
 * R36 = R13^T R06 = R4 R5 R6 carries axis 6 to w = R36 h6 = R4 R5 h6, so h5^T R4^T w = h5.h6:
 * q4 by subproblem 4 -- well conditioned where the wrist is nearly straight (w along axis 4),
 * where q4 is free -- then q5 and q6 by 1; each branch added. */
static void triped_rt_cf_wrist(const triped_rt_closed_form_t *g, const triped_rt_real_t r1[9],
                          const triped_rt_real_t r12[9], const triped_rt_real_t r13[9],
                          const triped_rt_real_t r06[9], const triped_rt_real_t position[3],
                          triped_rt_angle_t q[6], bool exact, triped_rt_cf_branches_t *out)
{
    triped_rt_angle_t t4[2];
    triped_rt_real_t r36[9], w[3], x[3], m[3], joint3[3], a[3], c[3];
    triped_rt_cf_frame_t want, t;
    triped_rt_real_t motion;
    bool e4, free4;
    int i, n4, b4;
    /* joint 3's point at these angles, and the target in the frame after joint 3 */
    triped_rt_cf_apply(r1, false, g->p[0], a);
    triped_rt_cf_apply(r12, false, g->p[1], c);
    for (i = 0; i < 3; ++i) {
        joint3[i] = g->p01[i] + a[i] + c[i];
    }
    triped_rt_cf_expect(r13, joint3, r06, position, &want);
    triped_rt_cf_product_tn(r13, r06, r36);
    triped_rt_cf_apply(r36, false, g->h[5], w);
    triped_rt_copy(out->across6, x, 3);
    triped_rt_cf_apply(r36, false, x, m);
    /* R(h4, -q4) w = R5 h6 */
    n4 = triped_rt_sp4(g, 3, g->h[4], w, triped_rt_cf_dot(g->h[4], g->h[5]), TRIPED_RT_R(0.0), t4, &e4, &free4);
    for (b4 = 0; b4 < n4; ++b4) {
        bool fit;
        q[3] = free4 ? triped_rt_cf_straight_wrist(out, g, w, x, m,
                                              triped_rt_cf_preferred(out, g, 3).theta, q)
                     : triped_rt_cf_negated(t4[b4]);
        fit = triped_rt_cf_fits(out, g, 3, q[3].theta);
        if (fit) {
            triped_rt_cf_wrist_rest(g, w, x, m, q);
            fit = triped_rt_cf_fits(out, g, 4, q[4].theta) && triped_rt_cf_fits(out, g, 5, q[5].theta);
        }
        /* a nearly straight wrist's q4 is ill-conditioned (rounding over its subproblem's
         * motion), and so is q6, which follows it: where either then leaves its limits, q4
         * moved the least that keeps both within, if the wrist then turns by little
         * (triped_rt_cf_motion; the check decides) */
        motion = (!fit && !free4) ? triped_rt_cf_motion(g, 3, g->h[4], w) : TRIPED_RT_HUGE;
        if ((motion * motion) <= TRIPED_RT_CLOSED_EXACT) {
            triped_rt_real_t from = triped_rt_cf_negated(t4[b4]).theta;
            q[3] = triped_rt_cf_straight_wrist(out, g, w, x, m, from, q);
            fit = triped_rt_cf_moved(motion, from, q[3].theta) && triped_rt_cf_fits(out, g, 3, q[3].theta);
            if (fit) {
                triped_rt_cf_wrist_rest(g, w, x, m, q);
                fit = triped_rt_cf_fits(out, g, 4, q[4].theta);
            }
        }
        if (!fit) {
            continue;
        }
        triped_rt_cf_tip(g, &t);
        triped_rt_cf_tail(g, q, 5, 3, false, &t);
        triped_rt_cf_add(out, q, exact && e4, triped_rt_cf_lands(&t, &want, out->settings, false));
    }
}

/* the wrist centre at the target: position - R06 (the tool's offset from the centre) */
static void triped_rt_cf_centre(const triped_rt_closed_form_t *g, const triped_rt_real_t r06[9],
                           const triped_rt_real_t position[3], triped_rt_real_t wc[3])
{
    triped_rt_real_t tool[3], v[3];
    int i;
    for (i = 0; i < 3; ++i) {
        tool[i] = (g->p6t[i] + g->p01[i] + g->p[0][i] + g->p[1][i] + g->p[2][i] + g->p[3][i] +
                   g->p[4][i]) - g->centre[i];
    }
    triped_rt_cf_apply(r06, false, tool, v);
    for (i = 0; i < 3; ++i) {
        wc[i] = position[i] - v[i];
    }
}

/* A spherical wrist's solutions once q1 to q3 are placed (r1, r3 their rotations): a free q1
 * (the centre on axis 1) takes its representative, r1 turning with it; then the wrist */
static void triped_rt_cf_below_elbow(const triped_rt_closed_form_t *g, bool free1, triped_rt_real_t r1[9],
                                const triped_rt_real_t r3[9], const triped_rt_real_t r06[9],
                                const triped_rt_real_t position[3], bool exact, triped_rt_angle_t q[6],
                                triped_rt_cf_branches_t *out)
{
    triped_rt_real_t r2[9], r12[9], r13[9];
    triped_rt_cf_rotation(g, 1, &q[1], r2);
    if (free1) {
        q[0] = triped_rt_cf_free_shoulder(out, g, r2, r3, r06);
        triped_rt_cf_rotation(g, 0, &q[0], r1);
    }
    triped_rt_cf_product(r1, r2, r12);
    triped_rt_cf_product(r12, r3, r13);
    triped_rt_cf_wrist(g, r1, r12, r13, r06, position, q, exact, out);
}

void triped_rt_cf_spherical_wrist(const triped_rt_closed_form_t *g, const triped_rt_real_t r06[9],
                             const triped_rt_real_t position[3], triped_rt_cf_branches_t *out)
{
    triped_rt_angle_t t1[2], t3[2], q[6];
    triped_rt_real_t r1[9], r3[9];
    triped_rt_real_t p3w[3], wc[3], v[3], a[3], p2[3], along;
    bool e1, e3, free1;
    int i, n1, n3, b1, b3;
    triped_rt_cf_centre(g, r06, position, wc);
    for (i = 0; i < 3; ++i) {
        /* from joint 3 to the centre */
        p3w[i] = g->centre[i] - (g->p01[i] + g->p[0][i] + g->p[1][i]);
        p2[i] = -g->p[1][i];
        wc[i] -= g->p01[i];
        a[i] = g->p[0][i] + g->p[1][i] + p3w[i];
    }
    along = triped_rt_cf_dot(g->h[1], a);
    n1 = triped_rt_sp4(g, 0, g->h[1], wc, along, TRIPED_RT_R(0.0), t1, &e1, &free1);
    for (b1 = 0; b1 < n1; ++b1) {
        /* (free: the centre on axis 1, a singular shoulder) */
        q[0] = free1 ? triped_rt_cf_preferred(out, g, 0) : triped_rt_cf_negated(t1[b1]);
        if (!triped_rt_cf_fits(out, g, 0, q[0].theta)) {
            continue;
        }
        triped_rt_cf_rotation(g, 0, &q[0], r1);
        triped_rt_cf_apply(r1, true, wc, v);
        for (i = 0; i < 3; ++i) {
            v[i] -= g->p[0][i];
        }
        n3 = triped_rt_sp3(g, 2, p3w, p2, triped_rt_cf_dot(v, v), t3, &e3);
        for (b3 = 0; b3 < n3; ++b3) {
            q[2] = t3[b3];
            if (!triped_rt_cf_fits(out, g, 2, q[2].theta)) {
                continue;
            }
            triped_rt_cf_rotation(g, 2, &q[2], r3);
            triped_rt_cf_apply(r3, false, p3w, a);
            for (i = 0; i < 3; ++i) {
                a[i] += g->p[1][i];
            }
            q[1] = triped_rt_sp1(g, 1, a, v);
            if (!triped_rt_cf_fits(out, g, 1, q[1].theta)) {
                continue;
            }
            triped_rt_cf_below_elbow(g, free1, r1, r3, r06, position, e1 && e3, q, out);
        }
    }
}

/* Axes 1 and 2 meet in a point o: |centre - o| gives q3 (subproblem 3); the direction to the
 * centre q1 (4) and q2 (1), subproblem 2; then the wrist. Order: q3, q1, q4 branches. */
void triped_rt_cf_spherical_wrist_meet(const triped_rt_closed_form_t *g, const triped_rt_real_t r06[9],
                                  const triped_rt_real_t position[3], triped_rt_cf_branches_t *out)
{
    triped_rt_angle_t t3[2], t1[2], q[6];
    triped_rt_real_t r1[9], r3[9];
    triped_rt_real_t u[3], v[3], w[3], to_centre[3], to_meet[3];
    bool e3, e1, free1;
    int i, n3, n1, b3, b1;
    triped_rt_cf_centre(g, r06, position, u);
    for (i = 0; i < 3; ++i) {
        triped_rt_real_t joint3 = g->p01[i] + g->p[0][i] + g->p[1][i];
        u[i] -= g->meet[i];      /* R1 R2 (joint 3 - o + R3 (centre - joint 3)) */
        to_centre[i] = g->centre[i] - joint3;
        to_meet[i] = g->meet[i] - joint3;
    }
    n3 = triped_rt_sp3(g, 2, to_centre, to_meet, triped_rt_cf_dot(u, u), t3, &e3);
    for (b3 = 0; b3 < n3; ++b3) {
        q[2] = t3[b3];
        if (!triped_rt_cf_fits(out, g, 2, q[2].theta)) {
            continue;
        }
        triped_rt_cf_rotation(g, 2, &q[2], r3);
        triped_rt_cf_apply(r3, false, to_centre, v);
        for (i = 0; i < 3; ++i) {
            v[i] -= to_meet[i];
        }
        /* R1 R2 v = u: h2^T R1^T u = h2^T v (subproblem 4 -- well conditioned where u lies
         * nearly along axis 1, where q1 is free), then R2 v = R1^T u (1) */
        n1 = triped_rt_sp4(g, 0, g->h[1], u, triped_rt_cf_dot(g->h[1], v), TRIPED_RT_R(0.0), t1, &e1, &free1);
        for (b1 = 0; b1 < n1; ++b1) {
            q[0] = free1 ? triped_rt_cf_preferred(out, g, 0) : triped_rt_cf_negated(t1[b1]);
            if (!triped_rt_cf_fits(out, g, 0, q[0].theta)) {
                continue;
            }
            triped_rt_cf_rotation(g, 0, &q[0], r1);
            triped_rt_cf_apply(r1, true, u, w);
            q[1] = triped_rt_sp1(g, 1, v, w);
            if (!triped_rt_cf_fits(out, g, 1, q[1].theta)) {
                continue;
            }
            triped_rt_cf_below_elbow(g, free1, r1, r3, r06, position, e3 && e1, q, out);
        }
    }
}
