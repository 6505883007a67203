/* Part of the C runtime of tripgen 0.1.0, copied for ur5f.h with its prefix. Do not edit. */
/* ur5f_rt_closed_branches.c: what the closed-form families share about a branch solution -- its
 * check by the arm's product of exponentials against the target (ur5f_rt_cf_frame_t: the tip's part
 * through the joints, the target in the frame after the joints before it, whether it lands) and,
 * where a subproblem leaves a joint free (a singular branch), the representative it takes:
 * q_near's, else 0, moved where the joints after it reach and fit their limits (ur5f_rt_cf_pair,
 * ur5f_rt_cf_binding). */
#include <math.h>

#include "ur5f_rt_closed_internal.h"

/* t through joints last down to first: each rotates it (its point only, if point_only), then
 * its offset from the joint before */
void ur5f_rt_cf_tail(const ur5f_rt_closed_form_t *g, const ur5f_rt_angle_t q[6], int last, int first,
                  bool point_only, ur5f_rt_cf_frame_t *t)
{
    ur5f_rt_real_t r[9];
    int i, j;
    for (i = last; i >= first; --i) {
        const ur5f_rt_real_t *offset = (i > 0) ? g->p[i - 1] : g->p01;
        if (i == g->prismatic) {
            for (j = 0; j < 3; ++j) {
                t->point[j] += q[i].theta * g->h[i][j];   /* a slide along its axis */
            }
        } else if (g->axis[i] != 0) {
            ur5f_rt_cf_axis_turn(g->axis[i], &q[i], t->point);
            if (!point_only) {
                ur5f_rt_cf_axis_turn(g->axis[i], &q[i], t->x);
                ur5f_rt_cf_axis_turn(g->axis[i], &q[i], t->y);
            }
        } else {
            ur5f_rt_cf_rotation(g, i, &q[i], r);
            ur5f_rt_cf_turn(r, t->point);
            if (!point_only) {
                ur5f_rt_cf_turn(r, t->x);
                ur5f_rt_cf_turn(r, t->y);
            }
        }
        for (j = 0; j < 3; ++j) {
            t->point[j] += offset[j];
        }
    }
}

/* the target in the frame after the joints before f: rotation rpre (row-major) of theirs, origin
 * joint f - 1's point */
void ur5f_rt_cf_expect(const ur5f_rt_real_t rpre[9], const ur5f_rt_real_t origin[3],
                    const ur5f_rt_real_t r06[9], const ur5f_rt_real_t position[3], ur5f_rt_cf_frame_t *want)
{
    ur5f_rt_real_t d[3], cx[3], cy[3];
    int i;
    for (i = 0; i < 3; ++i) {
        d[i] = position[i] - origin[i];
        cx[i] = r06[3 * i];
        cy[i] = r06[(3 * i) + 1];
    }
    ur5f_rt_cf_apply(rpre, true, d, want->point);
    ur5f_rt_cf_apply(rpre, true, cx, want->x);
    ur5f_rt_cf_apply(rpre, true, cy, want->y);
}

bool ur5f_rt_cf_lands(const ur5f_rt_cf_frame_t *got, const ur5f_rt_cf_frame_t *want,
                   const ur5f_rt_ik_settings_t *settings, bool position_only)
{
    return ur5f_rt_cf_reaches(got, want, settings) &&
           (position_only || ur5f_rt_cf_turns(got, want, settings));
}

/* ---- a free joint's representative ---------------------------------------------------------- */

/* The representative of joint i's angle where its subproblem leaves it free (a singular
 * branch: every value reaches the target): q_near's (ik_nearest: the state nearest it is then
 * on the branch), else 0, by whole turns within the joint's limits (else its lower limit). */
ur5f_rt_angle_t ur5f_rt_cf_preferred(const ur5f_rt_cf_branches_t *out, const ur5f_rt_closed_form_t *g, int i)
{
    int k = g->joint[i];
    ur5f_rt_real_t x = (out->near != NULL) ? out->near[k] : UR5F_RT_R(0.0);
    if (!ur5f_rt_cf_wrap(&x, out->lower[k], out->upper[k])) {
        x = out->lower[k];   /* (a range narrower than a turn: finite) */
    }
    return (x == UR5F_RT_R(0.0)) ? ur5f_rt_cf_zero() : ur5f_rt_cf_angle(x);
}

/* whether some turn of x lies within [lower, upper] widened by the slack (a free joint's choice
 * at a limit, computed with rounding, is then clamped onto it) */
static bool ur5f_rt_cf_within(ur5f_rt_real_t x, ur5f_rt_real_t lower, ur5f_rt_real_t upper)
{
    ur5f_rt_real_t y = x, lo, hi;
    ur5f_rt_cf_widen(lower, upper, &lo, &hi);
    return ur5f_rt_cf_wrap(&y, lo, hi);
}

/* A straight wrist's free q4 (axes 4 and 6 aligned, sigma = +-1 their relative direction: only
 * q4 + sigma q6 counts, and q6 = b0 - sigma q4): the value nearest pref, up to whole turns,
 * within q4's limits [lo_a, hi_a] with q6 within [lo_b, hi_b] -- pref itself, else an end of
 * one range that lies in the other; pref where the ranges leave none (*found false). */
ur5f_rt_real_t ur5f_rt_cf_pair(ur5f_rt_real_t pref, ur5f_rt_real_t lo_a, ur5f_rt_real_t hi_a, ur5f_rt_real_t b0,
                         ur5f_rt_real_t sigma, ur5f_rt_real_t lo_b, ur5f_rt_real_t hi_b, bool *found)
{
    ur5f_rt_real_t from, to, candidates[5], best = pref, nearest = UR5F_RT_HUGE;
    int i;
    /* q6 within [lo_b, hi_b] <=> q4 within sigma (b0 - [lo_b, hi_b]) = [from, to] */
    if (sigma > UR5F_RT_R(0.0)) {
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
        ur5f_rt_real_t x = candidates[i];
        if ((isfinite(x) != 0) && ur5f_rt_cf_within(x, lo_a, hi_a) && ur5f_rt_cf_within(x, from, to)) {
            ur5f_rt_real_t d = ur5f_rt_abs(ur5f_rt_cf_principal(x - pref));
            if (d < nearest) {
                nearest = d;
                best = x;
            }
        }
    }
    *found = nearest < UR5F_RT_HUGE;
    return best;
}

/* a cos(phi) + b sin(phi) + c (abc) */
static ur5f_rt_real_t ur5f_rt_cf_harmonic_at(const ur5f_rt_real_t abc[3], ur5f_rt_real_t phi)
{
    ur5f_rt_angle_t at = ur5f_rt_cf_angle(phi);
    return (abc[0] * at.c) + (abc[1] * at.s) + abc[2];
}

/* the range [*low, *high] of a cos + b sin + c (abc) over the angles within [lower, upper] (up to
 * whole turns): its ends', and c -+ r where the extremes lie within */
void ur5f_rt_cf_image(const ur5f_rt_real_t abc[3], ur5f_rt_real_t lower, ur5f_rt_real_t upper, ur5f_rt_real_t *low,
                   ur5f_rt_real_t *high)
{
    ur5f_rt_real_t r = UR5F_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    ur5f_rt_real_t top = UR5F_RT_ATAN2(abc[1], abc[0]), e1, e2;
    *low = abc[2] - r;
    *high = abc[2] + r;
    if ((upper - lower) < (UR5F_RT_R(2.0) * UR5F_RT_CF_PI)) {   /* (false where unbounded) */
        e1 = ur5f_rt_cf_harmonic_at(abc, lower);
        e2 = ur5f_rt_cf_harmonic_at(abc, upper);
        if (!ur5f_rt_cf_within(top, lower, upper)) {
            *high = ur5f_rt_cf_max(e1, e2);
        }
        if (!ur5f_rt_cf_within(top + UR5F_RT_CF_PI, lower, upper)) {
            *low = (e1 < e2) ? e1 : e2;
        }
    }
}

/* A free joint i's value theta = offset + sign phi (sign = +-1) nearest pref, up to whole turns,
 * within the joint's limits and with f(phi) = a cos(phi) + b sin(phi) + c (abc) within
 * [lo, hi] -- what the joints after it need to reach and to fit their limits: pref where it
 * keeps both, else the nearest of the angles at which f meets lo or hi and of the limits that
 * keep both; pref where none does (the branch then misses). */
ur5f_rt_angle_t ur5f_rt_cf_binding(const ur5f_rt_cf_branches_t *out, const ur5f_rt_closed_form_t *g, int i,
                             ur5f_rt_real_t pref, ur5f_rt_real_t offset, ur5f_rt_real_t sign,
                             const ur5f_rt_real_t abc[3], ur5f_rt_real_t lo, ur5f_rt_real_t hi)
{
    ur5f_rt_real_t candidates[7], bounds[2], r, base, margin, best = pref, nearest = UR5F_RT_HUGE;
    ur5f_rt_real_t lower = out->lower[g->joint[i]], upper = out->upper[g->joint[i]];
    int n = 0, j;
    r = UR5F_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    base = UR5F_RT_ATAN2(abc[1], abc[0]);
    margin = UR5F_RT_CLOSED_EXACT * ur5f_rt_cf_max(UR5F_RT_R(1.0), r + ur5f_rt_abs(abc[2]));
    bounds[0] = lo;
    bounds[1] = hi;
    candidates[n] = pref;
    ++n;
    candidates[n] = lower;
    ++n;
    candidates[n] = upper;
    ++n;
    for (j = 0; j < 2; ++j) {
        ur5f_rt_real_t x = bounds[j] - abc[2];
        if ((r > UR5F_RT_R(0.0)) && (ur5f_rt_abs(x) <= r)) {
            ur5f_rt_real_t spread = UR5F_RT_ATAN2(UR5F_RT_SQRT((r - x) * (r + x)), x);
            candidates[n] = offset + (sign * (base + spread));
            ++n;
            candidates[n] = offset + (sign * (base - spread));
            ++n;
        }
    }
    for (j = 0; j < n; ++j) {
        ur5f_rt_real_t t = candidates[j], f;
        if ((isfinite(t) != 0) && ur5f_rt_cf_within(t, lower, upper)) {
            f = ur5f_rt_cf_harmonic_at(abc, sign * (t - offset));
            if ((f >= (lo - margin)) && (f <= (hi + margin)) &&
                (ur5f_rt_abs(ur5f_rt_cf_principal(t - pref)) < nearest)) {
                nearest = ur5f_rt_abs(ur5f_rt_cf_principal(t - pref));
                best = t;
            }
        }
    }
    return (best == UR5F_RT_R(0.0)) ? ur5f_rt_cf_zero() : ur5f_rt_cf_angle(ur5f_rt_cf_principal(best));
}
