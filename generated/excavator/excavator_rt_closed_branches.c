/* Part of the C runtime of tripgen 0.1.0, copied for excavator.h with its prefix. Do not edit. */
/* excavator_rt_closed_branches.c: what the closed-form families share about a branch solution -- its
 * check by the arm's product of exponentials against the target (excavator_rt_cf_frame_t: the tip's part
 * through the joints, the target in the frame after the joints before it, whether it lands) and,
 * where a subproblem leaves a joint free (a singular branch), the representative it takes:
 * q_near's, else 0, moved where the joints after it reach and fit their limits (excavator_rt_cf_pair,
 * excavator_rt_cf_binding). */
#include <math.h>

#include "excavator_rt_closed_internal.h"

/* t through joints last down to first: each rotates it (its point only, if point_only), then
 * its offset from the joint before */
void excavator_rt_cf_tail(const excavator_rt_closed_form_t *g, const excavator_rt_angle_t q[6], int last, int first,
                  bool point_only, excavator_rt_cf_frame_t *t)
{
    excavator_rt_real_t r[9];
    int i, j;
    for (i = last; i >= first; --i) {
        const excavator_rt_real_t *offset = (i > 0) ? g->p[i - 1] : g->p01;
        if (i == g->prismatic) {
            for (j = 0; j < 3; ++j) {
                t->point[j] += q[i].theta * g->h[i][j];   /* a slide along its axis */
            }
        } else if (g->axis[i] != 0) {
            excavator_rt_cf_axis_turn(g->axis[i], &q[i], t->point);
            if (!point_only) {
                excavator_rt_cf_axis_turn(g->axis[i], &q[i], t->x);
                excavator_rt_cf_axis_turn(g->axis[i], &q[i], t->y);
            }
        } else {
            excavator_rt_cf_rotation(g, i, &q[i], r);
            excavator_rt_cf_turn(r, t->point);
            if (!point_only) {
                excavator_rt_cf_turn(r, t->x);
                excavator_rt_cf_turn(r, t->y);
            }
        }
        for (j = 0; j < 3; ++j) {
            t->point[j] += offset[j];
        }
    }
}

/* the target in the frame after the joints before f: rotation rpre (row-major) of theirs, origin
 * joint f - 1's point */
void excavator_rt_cf_expect(const excavator_rt_real_t rpre[9], const excavator_rt_real_t origin[3],
                    const excavator_rt_real_t r06[9], const excavator_rt_real_t position[3], excavator_rt_cf_frame_t *want)
{
    excavator_rt_real_t d[3], cx[3], cy[3];
    int i;
    for (i = 0; i < 3; ++i) {
        d[i] = position[i] - origin[i];
        cx[i] = r06[3 * i];
        cy[i] = r06[(3 * i) + 1];
    }
    excavator_rt_cf_apply(rpre, true, d, want->point);
    excavator_rt_cf_apply(rpre, true, cx, want->x);
    excavator_rt_cf_apply(rpre, true, cy, want->y);
}

bool excavator_rt_cf_lands(const excavator_rt_cf_frame_t *got, const excavator_rt_cf_frame_t *want,
                   const excavator_rt_ik_settings_t *settings, bool position_only)
{
    return excavator_rt_cf_reaches(got, want, settings) &&
           (position_only || excavator_rt_cf_turns(got, want, settings));
}

/* ---- a free joint's representative ---------------------------------------------------------- */

/* The representative of joint i's angle where its subproblem leaves it free (a singular
 * branch: every value reaches the target): q_near's (ik_nearest: the state nearest it is then
 * on the branch), else 0, by whole turns within the joint's limits (else its lower limit). */
excavator_rt_angle_t excavator_rt_cf_preferred(const excavator_rt_cf_branches_t *out, const excavator_rt_closed_form_t *g, int i)
{
    int k = g->joint[i];
    excavator_rt_real_t x = (out->near != NULL) ? out->near[k] : EXCAVATOR_RT_R(0.0);
    if (!excavator_rt_cf_wrap(&x, out->lower[k], out->upper[k])) {
        x = out->lower[k];   /* (a range narrower than a turn: finite) */
    }
    return (x == EXCAVATOR_RT_R(0.0)) ? excavator_rt_cf_zero() : excavator_rt_cf_angle(x);
}

/* whether some turn of x lies within [lower, upper] widened by the slack (a free joint's choice
 * at a limit, computed with rounding, is then clamped onto it) */
static bool excavator_rt_cf_within(excavator_rt_real_t x, excavator_rt_real_t lower, excavator_rt_real_t upper)
{
    excavator_rt_real_t y = x, lo, hi;
    excavator_rt_cf_widen(lower, upper, &lo, &hi);
    return excavator_rt_cf_wrap(&y, lo, hi);
}

/* A straight wrist's free q4 (axes 4 and 6 aligned, sigma = +-1 their relative direction: only
 * q4 + sigma q6 counts, and q6 = b0 - sigma q4): the value nearest pref, up to whole turns,
 * within q4's limits [lo_a, hi_a] with q6 within [lo_b, hi_b] -- pref itself, else an end of
 * one range that lies in the other; pref where the ranges leave none (*found false). */
excavator_rt_real_t excavator_rt_cf_pair(excavator_rt_real_t pref, excavator_rt_real_t lo_a, excavator_rt_real_t hi_a, excavator_rt_real_t b0,
                         excavator_rt_real_t sigma, excavator_rt_real_t lo_b, excavator_rt_real_t hi_b, bool *found)
{
    excavator_rt_real_t from, to, candidates[5], best = pref, nearest = EXCAVATOR_RT_HUGE;
    int i;
    /* q6 within [lo_b, hi_b] <=> q4 within sigma (b0 - [lo_b, hi_b]) = [from, to] */
    if (sigma > EXCAVATOR_RT_R(0.0)) {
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
        excavator_rt_real_t x = candidates[i];
        if ((isfinite(x) != 0) && excavator_rt_cf_within(x, lo_a, hi_a) && excavator_rt_cf_within(x, from, to)) {
            excavator_rt_real_t d = excavator_rt_abs(excavator_rt_cf_principal(x - pref));
            if (d < nearest) {
                nearest = d;
                best = x;
            }
        }
    }
    *found = nearest < EXCAVATOR_RT_HUGE;
    return best;
}

/* a cos(phi) + b sin(phi) + c (abc) */
static excavator_rt_real_t excavator_rt_cf_harmonic_at(const excavator_rt_real_t abc[3], excavator_rt_real_t phi)
{
    excavator_rt_angle_t at = excavator_rt_cf_angle(phi);
    return (abc[0] * at.c) + (abc[1] * at.s) + abc[2];
}

/* the range [*low, *high] of a cos + b sin + c (abc) over the angles within [lower, upper] (up to
 * whole turns): its ends', and c -+ r where the extremes lie within */
void excavator_rt_cf_image(const excavator_rt_real_t abc[3], excavator_rt_real_t lower, excavator_rt_real_t upper, excavator_rt_real_t *low,
                   excavator_rt_real_t *high)
{
    excavator_rt_real_t r = EXCAVATOR_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    excavator_rt_real_t top = EXCAVATOR_RT_ATAN2(abc[1], abc[0]), e1, e2;
    *low = abc[2] - r;
    *high = abc[2] + r;
    if ((upper - lower) < (EXCAVATOR_RT_R(2.0) * EXCAVATOR_RT_CF_PI)) {   /* (false where unbounded) */
        e1 = excavator_rt_cf_harmonic_at(abc, lower);
        e2 = excavator_rt_cf_harmonic_at(abc, upper);
        if (!excavator_rt_cf_within(top, lower, upper)) {
            *high = excavator_rt_cf_max(e1, e2);
        }
        if (!excavator_rt_cf_within(top + EXCAVATOR_RT_CF_PI, lower, upper)) {
            *low = (e1 < e2) ? e1 : e2;
        }
    }
}

/* A free joint i's value theta = offset + sign phi (sign = +-1) nearest pref, up to whole turns,
 * within the joint's limits and with f(phi) = a cos(phi) + b sin(phi) + c (abc) within
 * [lo, hi] -- what the joints after it need to reach and to fit their limits: pref where it
 * keeps both, else the nearest of the angles at which f meets lo or hi and of the limits that
 * keep both; pref where none does (the branch then misses). */
excavator_rt_angle_t excavator_rt_cf_binding(const excavator_rt_cf_branches_t *out, const excavator_rt_closed_form_t *g, int i,
                             excavator_rt_real_t pref, excavator_rt_real_t offset, excavator_rt_real_t sign,
                             const excavator_rt_real_t abc[3], excavator_rt_real_t lo, excavator_rt_real_t hi)
{
    excavator_rt_real_t candidates[7], bounds[2], r, base, margin, best = pref, nearest = EXCAVATOR_RT_HUGE;
    excavator_rt_real_t lower = out->lower[g->joint[i]], upper = out->upper[g->joint[i]];
    int n = 0, j;
    r = EXCAVATOR_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    base = EXCAVATOR_RT_ATAN2(abc[1], abc[0]);
    margin = EXCAVATOR_RT_CLOSED_EXACT * excavator_rt_cf_max(EXCAVATOR_RT_R(1.0), r + excavator_rt_abs(abc[2]));
    bounds[0] = lo;
    bounds[1] = hi;
    candidates[n] = pref;
    ++n;
    candidates[n] = lower;
    ++n;
    candidates[n] = upper;
    ++n;
    for (j = 0; j < 2; ++j) {
        excavator_rt_real_t x = bounds[j] - abc[2];
        if ((r > EXCAVATOR_RT_R(0.0)) && (excavator_rt_abs(x) <= r)) {
            excavator_rt_real_t spread = EXCAVATOR_RT_ATAN2(EXCAVATOR_RT_SQRT((r - x) * (r + x)), x);
            candidates[n] = offset + (sign * (base + spread));
            ++n;
            candidates[n] = offset + (sign * (base - spread));
            ++n;
        }
    }
    for (j = 0; j < n; ++j) {
        excavator_rt_real_t t = candidates[j], f;
        if ((isfinite(t) != 0) && excavator_rt_cf_within(t, lower, upper)) {
            f = excavator_rt_cf_harmonic_at(abc, sign * (t - offset));
            if ((f >= (lo - margin)) && (f <= (hi + margin)) &&
                (excavator_rt_abs(excavator_rt_cf_principal(t - pref)) < nearest)) {
                nearest = excavator_rt_abs(excavator_rt_cf_principal(t - pref));
                best = t;
            }
        }
    }
    return (best == EXCAVATOR_RT_R(0.0)) ? excavator_rt_cf_zero() : excavator_rt_cf_angle(excavator_rt_cf_principal(best));
}
