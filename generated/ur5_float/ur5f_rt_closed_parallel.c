/* Part of the C runtime of tripgen 0.1.0, copied for ur5f.h with its prefix. Do not edit. */
/* ur5f_rt_closed_parallel.c: the closed-form families of parallel axes, each adding its branch
 * solutions in joint order (ur5f_rt_cf_branches_t) -- three parallel axes 2, 3, 4 with joint 6's
 * point on axis 5 (UR-type): q1 and q6 by subproblem 4, q5 by 1, the planar q2, q3, q4 by 3 and
 * 1, a straight wrist's free q6 where the elbow then reaches (ur5f_rt_cf_straight_ur); and planar
 * 2R/3R arms and SCARA (every axis parallel): the slide, the elbow (3), the shoulder (1), the last
 * turn (1). */
#include <math.h>

#include "ur5f_rt_closed_internal.h"

/* a - b */
static ur5f_rt_angle_t ur5f_rt_cf_difference(ur5f_rt_angle_t a, ur5f_rt_angle_t b)
{
    ur5f_rt_angle_t out;
    out.theta = a.theta - b.theta;
    out.s = (a.s * b.c) - (a.c * b.s);
    out.c = (a.c * b.c) + (a.s * b.s);
    return out;
}

/* sign a (sign = +-1), its angle in [-pi, pi) by whole turns */
static ur5f_rt_angle_t ur5f_rt_cf_signed(ur5f_rt_real_t sign, ur5f_rt_angle_t a)
{
    ur5f_rt_angle_t out;
    out.theta = ur5f_rt_cf_principal(sign * a.theta);
    out.s = sign * a.s;
    out.c = a.c;
    return out;
}

/* A straight wrist of three parallel axes' arm (axis 6 along axis 2, sigma = +-1 their relative
 * direction: q6 free, only q234 + sigma q6 counts): q6 pref (q_near's, else 0; a nearly
 * straight wrist's: its subproblem's, ill-conditioned) -- unless joint 4's
 * point, which q234 swings about joint 6's, then lies beyond the elbow's reach within its limits;
 * then the nearest q6 at which it is within. In the frame after joint 1 (z, p16_1 and x as
 * ur5f_rt_cf_three_parallel has them) the elbow needs |c - R(h2, q234) b| within the range of
 * |R3 p34 + p23| over q3's limits, for b = p45 + R5 p56 and c = R1^T p16 - p12:
 * c^T R(h2, q234) b within [lo, hi], with q234 = theta - sigma q6 for theta its value at
 * q6 = 0. */
static ur5f_rt_angle_t ur5f_rt_cf_straight_ur(const ur5f_rt_cf_branches_t *out, const ur5f_rt_closed_form_t *g,
                                        const ur5f_rt_real_t r1_r06[9], const ur5f_rt_real_t z[3],
                                        const ur5f_rt_real_t p16_1[3], const ur5f_rt_real_t x[3],
                                        ur5f_rt_real_t pref)
{
    ur5f_rt_angle_t q5, theta;
    ur5f_rt_real_t r5[9], v[3], u[3], b[3], c[3], p2[3], abc[3], lo, hi, low, high, both, sigma;
    int i;
    /* q5 and q234 at q6 = 0: R5 z = h2, R(h2, q234) x = R1^T R06 R5^T x */
    q5 = ur5f_rt_sp1(g, 4, z, g->h[1]);
    ur5f_rt_cf_rotation(g, 4, &q5, r5);
    ur5f_rt_cf_apply(r5, true, x, v);
    ur5f_rt_cf_apply(r1_r06, false, v, u);
    theta = ur5f_rt_sp1(g, 1, x, u);
    ur5f_rt_cf_apply(r5, false, g->p[4], b);
    for (i = 0; i < 3; ++i) {
        b[i] += g->p[3][i];
        c[i] = p16_1[i] - g->p[0][i];
        p2[i] = -g->p[1][i];
    }
    ur5f_rt_cf_apply(r5, false, g->h[5], v);
    sigma = (ur5f_rt_cf_dot(g->h[1], v) >= UR5F_RT_R(0.0)) ? UR5F_RT_R(1.0) : UR5F_RT_R(-1.0);
    /* |R3 p34 + p23|^2 = |p34|^2 + |p23|^2 - 2 (-p23)^T R3 p34, the last over q3's limits in
     * [low, high] */
    ur5f_rt_cf_harmonic(g, 2, p2, g->p[2], abc);
    ur5f_rt_cf_image(abc, out->lower[g->joint[2]], out->upper[g->joint[2]], &low, &high);
    both = (ur5f_rt_cf_dot(c, c) + ur5f_rt_cf_dot(b, b)) -
           (ur5f_rt_cf_dot(g->p[2], g->p[2]) + ur5f_rt_cf_dot(g->p[1], g->p[1]));
    lo = (UR5F_RT_R(0.5) * both) + low;
    hi = (UR5F_RT_R(0.5) * both) + high;
    ur5f_rt_cf_harmonic(g, 1, c, b, abc);
    /* q6 = sigma theta - sigma q234 */
    return ur5f_rt_cf_binding(out, g, 5, pref, sigma * theta.theta, -sigma, abc, lo, hi);
}

/* Three parallel axes' wrist from q6 (in q[5]): q5 by subproblem 1 (R(h5, q5) R6 z = h2), the
 * wrist's frame from the tip down to joint 5 (*wrist, shared by the q3 branches), q234 (R(h2,
 * q234) = R1^T R06 R6^T R5^T), v = R1^T p16 - p12 - R234 (p45 + R5 p56), the point the elbow
 * reaches, and in *turns whether the tool's rotation after joint 1 reaches the target's (the
 * same whichever the q3 branch: axes 2, 3 and 4 parallel); false where q6 or q5 has no turn
 * within its limits. */
static inline bool ur5f_rt_cf_ur_wrist(const ur5f_rt_closed_form_t *g, const ur5f_rt_cf_branches_t *out,
                                    const ur5f_rt_real_t r1_r06[9], const ur5f_rt_real_t z[3],
                                    const ur5f_rt_real_t p16_1[3], const ur5f_rt_real_t x[3],
                                    const ur5f_rt_cf_frame_t *want, ur5f_rt_angle_t q[6],
                                    ur5f_rt_cf_frame_t *wrist, ur5f_rt_angle_t *q234, ur5f_rt_real_t v[3],
                                    bool *turns)
{
    ur5f_rt_real_t r5[9], r6[9], u[3], w[3], rx[3];
    ur5f_rt_cf_frame_t t;
    int i;
    if (!ur5f_rt_cf_fits(out, g, 5, q[5].theta)) {
        return false;
    }
    ur5f_rt_cf_rotation(g, 5, &q[5], r6);
    ur5f_rt_cf_apply(r6, false, z, v);
    q[4] = ur5f_rt_sp1(g, 4, v, g->h[1]);
    if (!ur5f_rt_cf_fits(out, g, 4, q[4].theta)) {
        return false;
    }
    ur5f_rt_cf_rotation(g, 4, &q[4], r5);
    ur5f_rt_cf_tip(g, wrist);
    ur5f_rt_cf_tail(g, q, 5, 4, false, wrist);
    ur5f_rt_cf_apply(r5, true, x, v);
    ur5f_rt_cf_apply(r6, true, v, u);
    ur5f_rt_cf_apply(r1_r06, false, u, rx);
    *q234 = ur5f_rt_sp1(g, 1, x, rx);
    /* (p45 + R5 p56 = R5 (p56 + R5^T p45)) */
    ur5f_rt_cf_apply(r5, true, g->p[3], v);
    for (i = 0; i < 3; ++i) {
        v[i] += g->p[4][i];
    }
    ur5f_rt_cf_apply(r6, true, v, u);
    ur5f_rt_cf_apply(r1_r06, false, u, w);
    for (i = 0; i < 3; ++i) {
        v[i] = p16_1[i] - (g->p[0][i] + w[i]);
    }
    t = *wrist;
    ur5f_rt_cf_rotate(g, 1, q234, t.x);
    ur5f_rt_cf_rotate(g, 1, q234, t.y);
    *turns = ur5f_rt_cf_turns(&t, want, out->settings);
    return true;
}

void ur5f_rt_cf_three_parallel(const ur5f_rt_closed_form_t *g, const ur5f_rt_real_t r06[9],
                            const ur5f_rt_real_t p16[3], const ur5f_rt_real_t p16_target[3],
                            ur5f_rt_cf_branches_t *out)
{
    ur5f_rt_angle_t t1[2], t6[2], t3[2], q[6], q234;
    ur5f_rt_real_t r1[9], r1_r06[9], v[3], x[3];
    ur5f_rt_real_t sum[3], p2[3], h2_6[3], p16_1[3], along, motion;
    ur5f_rt_cf_frame_t want, wrist, t;
    bool e1, e6, e3, free1, free6, turns;
    int i, n1, n6, n3, b1, b6, b3;
    for (i = 0; i < 3; ++i) {
        sum[i] = g->p[0][i] + g->p[1][i] + g->p[2][i] + g->p[3][i] + g->p[4][i];
        p2[i] = -g->p[1][i];
    }
    along = ur5f_rt_cf_dot(g->h[1], sum);
    ur5f_rt_cf_across(g->h[1], x);
    /* h2^T R(h1, -q1) p16 = h2^T (p12 + ... + p56) */
    n1 = ur5f_rt_sp4(g, 0, g->h[1], p16, along, UR5F_RT_R(0.0), t1, &e1, &free1);
    for (b1 = 0; b1 < n1; ++b1) {
        q[0] = free1 ? ur5f_rt_cf_preferred(out, g, 0) : ur5f_rt_cf_negated(t1[b1]);
        if (!ur5f_rt_cf_fits(out, g, 0, q[0].theta)) {
            continue;
        }
        ur5f_rt_cf_rotation(g, 0, &q[0], r1);
        ur5f_rt_cf_product_tn(r1, r06, r1_r06);
        ur5f_rt_cf_expect(r1, g->p01, r06, p16_target, &want);
        /* z = (R1^T R06)^T h2 = R6^T R5^T h2 (R234 turns about h2), so h5^T R(h6, q6) z =
         * h5^T R5^T h2 = h5.h2: q6 by subproblem 4 -- well conditioned where the wrist is
         * nearly straight (axis 6 along axis 2), where q6 is free and q5 follows it */
        ur5f_rt_cf_apply(r1_r06, true, g->h[1], h2_6);
        ur5f_rt_cf_apply(r1, true, p16, p16_1);
        n6 = ur5f_rt_sp4(g, 5, g->h[4], h2_6, ur5f_rt_cf_dot(g->h[4], g->h[1]), UR5F_RT_R(0.0), t6, &e6,
                      &free6);
        for (b6 = 0; b6 < n6; ++b6) {
            q[5] = free6 ? ur5f_rt_cf_straight_ur(out, g, r1_r06, h2_6, p16_1, x,
                                               ur5f_rt_cf_preferred(out, g, 5).theta)
                         : t6[b6];
            if (!ur5f_rt_cf_ur_wrist(g, out, r1_r06, h2_6, p16_1, x, &want, q, &wrist, &q234, v,
                                  &turns)) {
                continue;
            }
            n3 = ur5f_rt_sp3(g, 2, g->p[2], p2, ur5f_rt_cf_dot(v, v), t3, &e3);
            /* a nearly straight wrist's q6 is ill-conditioned (rounding over its subproblem's
             * motion), and so is joint 4's point it swings: where the elbow, nearly stretched
             * too, then misses it, q6 moved the least that brings it within reach, if the wrist
             * then turns by little (ur5f_rt_cf_motion; the check below decides) */
            motion = (!e3 && !free6) ? ur5f_rt_cf_motion(g, 5, g->h[4], h2_6) : UR5F_RT_HUGE;
            if ((motion * motion) <= UR5F_RT_CLOSED_EXACT) {
                q[5] = ur5f_rt_cf_straight_ur(out, g, r1_r06, h2_6, p16_1, x, t6[b6].theta);
                if (!ur5f_rt_cf_moved(motion, t6[b6].theta, q[5].theta) ||
                    !ur5f_rt_cf_ur_wrist(g, out, r1_r06, h2_6, p16_1, x, &want, q, &wrist, &q234,
                                      v, &turns)) {
                    continue;
                }
                n3 = ur5f_rt_sp3(g, 2, g->p[2], p2, ur5f_rt_cf_dot(v, v), t3, &e3);
            }
            for (b3 = 0; b3 < n3; ++b3) {
                ur5f_rt_real_t a[3];
                q[2] = t3[b3];
                if (!ur5f_rt_cf_fits(out, g, 2, q[2].theta)) {
                    continue;
                }
                ur5f_rt_copy(g->p[2], a, 3);
                ur5f_rt_cf_rotate(g, 2, &q[2], a);
                for (i = 0; i < 3; ++i) {
                    a[i] += g->p[1][i];
                }
                q[1] = ur5f_rt_sp1(g, 1, a, v);
                /* axes 3 and 4 parallel to axis 2, maybe opposite: q234 = q2 + s3 q3 + s4 q4 */
                q[3] = ur5f_rt_cf_signed(g->sign4,
                                      ur5f_rt_cf_difference(ur5f_rt_cf_difference(q234, q[1]),
                                                         ur5f_rt_cf_signed(g->sign3, q[2])));
                /* (the s3 q3 above wraps q3 by turns: sine and cosine, which carry the angle,
                 * are the same) */
                t = wrist;
                ur5f_rt_cf_tail(g, q, 3, 1, true, &t);
                ur5f_rt_cf_add(out, q, e1 && e6 && e3,
                            turns && ur5f_rt_cf_reaches(&t, &want, out->settings));
            }
        }
    }
}

/* Planar 2R/3R and SCARA: every axis parallel to h. A prismatic joint moves the tool along h
 * (its translation commutes with the rotations): its value is the target's height over the zero
 * state's. The revolute joints a, b (, c): |u| = |(P_b - P_a) + R_b (P_c - P_b)| gives q_b
 * (subproblem 3), u's direction q_a (1), the remaining turn q_c (1); a 2R chain reaches the
 * position alone. Order: q_b's branches. */
void ur5f_rt_cf_planar(const ur5f_rt_closed_form_t *g, const ur5f_rt_real_t r06[9],
                    const ur5f_rt_real_t position[3], ur5f_rt_cf_branches_t *out)
{
    static const ur5f_rt_real_t identity[9] = {UR5F_RT_R(1.0), UR5F_RT_R(0.0), UR5F_RT_R(0.0),
                                            UR5F_RT_R(0.0), UR5F_RT_R(1.0), UR5F_RT_R(0.0),
                                            UR5F_RT_R(0.0), UR5F_RT_R(0.0), UR5F_RT_R(1.0)};
    static const ur5f_rt_real_t origin[3] = {UR5F_RT_R(0.0), UR5F_RT_R(0.0), UR5F_RT_R(0.0)};
    ur5f_rt_angle_t tb[2], q[6];
    ur5f_rt_real_t points[8][3], tool[3], target[3], u[3], w[3], v_ab[3], v_b[3], a[3], x[3];
    ur5f_rt_real_t ra[9], rb[9], rab[9], d = UR5F_RT_R(0.0);
    ur5f_rt_cf_frame_t want, t;
    int revolute[3], nr = 0, i, j, nb, bb, ja, jb, jc;
    bool eb;
    for (i = 0; i < 6; ++i) {
        q[i].theta = UR5F_RT_R(0.0);
        q[i].s = UR5F_RT_R(0.0);
        q[i].c = UR5F_RT_R(1.0);
    }
    ur5f_rt_copy(g->p01, points[0], 3);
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
        ur5f_rt_real_t h[3];
        ur5f_rt_copy(g->h[g->prismatic], h, 3);
        for (j = 0; j < 3; ++j) {
            a[j] = position[j] - tool[j];
        }
        d = ur5f_rt_cf_dot(h, a);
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
        a[j] = (jc >= 0) ? (tool[j] - points[jc][j]) : UR5F_RT_R(0.0);
        v_ab[j] = points[jb][j] - points[ja][j];
        v_b[j] = ((jc >= 0) ? points[jc][j] : tool[j]) - points[jb][j];
    }
    ur5f_rt_cf_apply(r06, false, a, w);
    for (j = 0; j < 3; ++j) {
        u[j] = target[j] - points[ja][j] - w[j];
        a[j] = -v_ab[j];
    }
    ur5f_rt_cf_expect(identity, origin, r06, position, &want);
    nb = ur5f_rt_sp3(g, jb, v_b, a, ur5f_rt_cf_dot(u, u), tb, &eb);
    for (bb = 0; bb < nb; ++bb) {
        q[jb] = tb[bb];
        ur5f_rt_cf_rotation(g, jb, &q[jb], rb);
        ur5f_rt_cf_apply(rb, false, v_b, w);
        for (j = 0; j < 3; ++j) {
            w[j] += v_ab[j];
        }
        q[ja] = ur5f_rt_sp1(g, ja, w, u);
        if (jc >= 0) {
            /* R_c = (R_a R_b)^T R06 */
            ur5f_rt_cf_rotation(g, ja, &q[ja], ra);
            ur5f_rt_cf_product(ra, rb, rab);
            ur5f_rt_cf_across(g->h[jc], x);
            ur5f_rt_cf_apply(r06, false, x, a);
            ur5f_rt_cf_apply(rab, true, a, w);
            q[jc] = ur5f_rt_sp1(g, jc, x, w);
        }
        ur5f_rt_cf_tip(g, &t);
        ur5f_rt_cf_tail(g, q, g->n - 1, 0, g->position_only, &t);
        ur5f_rt_cf_add(out, q, eb, ur5f_rt_cf_lands(&t, &want, out->settings, g->position_only));
    }
}
