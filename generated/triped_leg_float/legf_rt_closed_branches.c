/* Part of the C runtime of tripgen 0.1.0, copied for legf.h with its prefix. Do not edit. */
/* legf_rt_closed_branches.c: what the closed-form families share about a branch solution -- its
 * check by the arm's product of exponentials against the target (legf_rt_cf_frame_t: the tip's part
 * through the joints, the target in the frame after the joints before it, whether it lands) and,
 * where a subproblem leaves a joint free (a singular branch), the representative it takes:
 * q_near's, else 0, moved where the joints after it reach and fit their limits (legf_rt_cf_pair,
 * legf_rt_cf_binding). */
#include <math.h>

#include "legf_rt_closed_internal.h"

/* t through joints last down to first: each rotates it (its point only, if point_only), then
 * its offset from the joint before */
void legf_rt_cf_tail(const legf_rt_closed_form_t *g, const legf_rt_angle_t q[6], int last, int first,
                  bool point_only, legf_rt_cf_frame_t *t)
{
    legf_rt_real_t r[9];
    int i, j;
    for (i = last; i >= first; --i) {
        const legf_rt_real_t *offset = (i > 0) ? g->p[i - 1] : g->p01;
        if (i == g->prismatic) {
            for (j = 0; j < 3; ++j) {
                t->point[j] += q[i].theta * g->h[i][j];   /* a slide along its axis */
            }
        } else if (g->axis[i] != 0) {
            legf_rt_cf_axis_turn(g->axis[i], &q[i], t->point);
            if (!point_only) {
                legf_rt_cf_axis_turn(g->axis[i], &q[i], t->x);
                legf_rt_cf_axis_turn(g->axis[i], &q[i], t->y);
            }
        } else {
            legf_rt_cf_rotation(g, i, &q[i], r);
            legf_rt_cf_turn(r, t->point);
            if (!point_only) {
                legf_rt_cf_turn(r, t->x);
                legf_rt_cf_turn(r, t->y);
            }
        }
        for (j = 0; j < 3; ++j) {
            t->point[j] += offset[j];
        }
    }
}

/* the target in the frame after the joints before f: rotation rpre (row-major) of theirs, origin
 * joint f - 1's point */
void legf_rt_cf_expect(const legf_rt_real_t rpre[9], const legf_rt_real_t origin[3],
                    const legf_rt_real_t r06[9], const legf_rt_real_t position[3], legf_rt_cf_frame_t *want)
{
    legf_rt_real_t d[3], cx[3], cy[3];
    int i;
    for (i = 0; i < 3; ++i) {
        d[i] = position[i] - origin[i];
        cx[i] = r06[3 * i];
        cy[i] = r06[(3 * i) + 1];
    }
    legf_rt_cf_apply(rpre, true, d, want->point);
    legf_rt_cf_apply(rpre, true, cx, want->x);
    legf_rt_cf_apply(rpre, true, cy, want->y);
}

bool legf_rt_cf_lands(const legf_rt_cf_frame_t *got, const legf_rt_cf_frame_t *want,
                   const legf_rt_ik_settings_t *settings, bool position_only)
{
    return legf_rt_cf_reaches(got, want, settings) &&
           (position_only || legf_rt_cf_turns(got, want, settings));
}

/* ---- a free joint's representative ---------------------------------------------------------- */

/* The representative of joint i's angle where its subproblem leaves it free (a singular
 * branch: every value reaches the target): q_near's (ik_nearest: the state nearest it is then
 * on the branch), else 0, by whole turns within the joint's limits (else its lower limit). */
legf_rt_angle_t legf_rt_cf_preferred(const legf_rt_cf_branches_t *out, const legf_rt_closed_form_t *g, int i)
{
    int k = g->joint[i];
    legf_rt_real_t x = (out->near != NULL) ? out->near[k] : LEGF_RT_R(0.0);
    if (!legf_rt_cf_wrap(&x, out->lower[k], out->upper[k])) {
        x = out->lower[k];   /* (a range narrower than a turn: finite) */
    }
    return (x == LEGF_RT_R(0.0)) ? legf_rt_cf_zero() : legf_rt_cf_angle(x);
}

/* whether some turn of x lies within [lower, upper] widened by the slack (a free joint's choice
 * at a limit, computed with rounding, is then clamped onto it) */
static bool legf_rt_cf_within(legf_rt_real_t x, legf_rt_real_t lower, legf_rt_real_t upper)
{
    legf_rt_real_t y = x, lo, hi;
    legf_rt_cf_widen(lower, upper, &lo, &hi);
    return legf_rt_cf_wrap(&y, lo, hi);
}

/* A straight wrist's free q4 (axes 4 and 6 aligned, sigma = +-1 their relative direction: only
 * q4 + sigma q6 counts, and q6 = b0 - sigma q4): the value nearest pref, up to whole turns,
 * within q4's limits [lo_a, hi_a] with q6 within [lo_b, hi_b] -- pref itself, else an end of
 * one range that lies in the other; pref where the ranges leave none (*found false). */
legf_rt_real_t legf_rt_cf_pair(legf_rt_real_t pref, legf_rt_real_t lo_a, legf_rt_real_t hi_a, legf_rt_real_t b0,
                         legf_rt_real_t sigma, legf_rt_real_t lo_b, legf_rt_real_t hi_b, bool *found)
{
    legf_rt_real_t from, to, candidates[5], best = pref, nearest = LEGF_RT_HUGE;
    int i;
    /* q6 within [lo_b, hi_b] <=> q4 within sigma (b0 - [lo_b, hi_b]) = [from, to] */
    if (sigma > LEGF_RT_R(0.0)) {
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
        legf_rt_real_t x = candidates[i];
        if ((isfinite(x) != 0) && legf_rt_cf_within(x, lo_a, hi_a) && legf_rt_cf_within(x, from, to)) {
            legf_rt_real_t d = legf_rt_abs(legf_rt_cf_principal(x - pref));
            if (d < nearest) {
                nearest = d;
                best = x;
            }
        }
    }
    *found = nearest < LEGF_RT_HUGE;
    return best;
}

/* a cos(phi) + b sin(phi) + c (abc) */
static legf_rt_real_t legf_rt_cf_harmonic_at(const legf_rt_real_t abc[3], legf_rt_real_t phi)
{
    legf_rt_angle_t at = legf_rt_cf_angle(phi);
    return (abc[0] * at.c) + (abc[1] * at.s) + abc[2];
}

/* the range [*low, *high] of a cos + b sin + c (abc) over the angles within [lower, upper] (up to
 * whole turns): its ends', and c -+ r where the extremes lie within */
void legf_rt_cf_image(const legf_rt_real_t abc[3], legf_rt_real_t lower, legf_rt_real_t upper, legf_rt_real_t *low,
                   legf_rt_real_t *high)
{
    legf_rt_real_t r = LEGF_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    legf_rt_real_t top = LEGF_RT_ATAN2(abc[1], abc[0]), e1, e2;
    *low = abc[2] - r;
    *high = abc[2] + r;
    if ((upper - lower) < (LEGF_RT_R(2.0) * LEGF_RT_CF_PI)) {   /* (false where unbounded) */
        e1 = legf_rt_cf_harmonic_at(abc, lower);
        e2 = legf_rt_cf_harmonic_at(abc, upper);
        if (!legf_rt_cf_within(top, lower, upper)) {
            *high = legf_rt_cf_max(e1, e2);
        }
        if (!legf_rt_cf_within(top + LEGF_RT_CF_PI, lower, upper)) {
            *low = (e1 < e2) ? e1 : e2;
        }
    }
}

/* A free joint i's value theta = offset + sign phi (sign = +-1) nearest pref, up to whole turns,
 * within the joint's limits and with f(phi) = a cos(phi) + b sin(phi) + c (abc) within
 * [lo, hi] -- what the joints after it need to reach and to fit their limits: pref where it
 * keeps both, else the nearest of the angles at which f meets lo or hi and of the limits that
 * keep both; pref where none does (the branch then misses). */
legf_rt_angle_t legf_rt_cf_binding(const legf_rt_cf_branches_t *out, const legf_rt_closed_form_t *g, int i,
                             legf_rt_real_t pref, legf_rt_real_t offset, legf_rt_real_t sign,
                             const legf_rt_real_t abc[3], legf_rt_real_t lo, legf_rt_real_t hi)
{
    legf_rt_real_t candidates[7], bounds[2], r, base, margin, best = pref, nearest = LEGF_RT_HUGE;
    legf_rt_real_t lower = out->lower[g->joint[i]], upper = out->upper[g->joint[i]];
    int n = 0, j;
    r = LEGF_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    base = LEGF_RT_ATAN2(abc[1], abc[0]);
    margin = LEGF_RT_CLOSED_EXACT * legf_rt_cf_max(LEGF_RT_R(1.0), r + legf_rt_abs(abc[2]));
    bounds[0] = lo;
    bounds[1] = hi;
    candidates[n] = pref;
    ++n;
    candidates[n] = lower;
    ++n;
    candidates[n] = upper;
    ++n;
    for (j = 0; j < 2; ++j) {
        legf_rt_real_t x = bounds[j] - abc[2];
        if ((r > LEGF_RT_R(0.0)) && (legf_rt_abs(x) <= r)) {
            legf_rt_real_t spread = LEGF_RT_ATAN2(LEGF_RT_SQRT((r - x) * (r + x)), x);
            candidates[n] = offset + (sign * (base + spread));
            ++n;
            candidates[n] = offset + (sign * (base - spread));
            ++n;
        }
    }
    for (j = 0; j < n; ++j) {
        legf_rt_real_t t = candidates[j], f;
        if ((isfinite(t) != 0) && legf_rt_cf_within(t, lower, upper)) {
            f = legf_rt_cf_harmonic_at(abc, sign * (t - offset));
            if ((f >= (lo - margin)) && (f <= (hi + margin)) &&
                (legf_rt_abs(legf_rt_cf_principal(t - pref)) < nearest)) {
                nearest = legf_rt_abs(legf_rt_cf_principal(t - pref));
                best = t;
            }
        }
    }
    return (best == LEGF_RT_R(0.0)) ? legf_rt_cf_zero() : legf_rt_cf_angle(legf_rt_cf_principal(best));
}
