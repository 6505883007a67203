/* Part of the C runtime of tripgen 0.1.0, copied for panda.h with its prefix. Do not edit. */
/* panda_rt_closed_branches.c: what the closed-form families share about a branch solution -- its
 * check by the arm's product of exponentials against the target (panda_rt_cf_frame_t: the tip's part
 * through the joints, the target in the frame after the joints before it, whether it lands) and,
 * where a subproblem leaves a joint free (a singular branch), the representative it takes:
 * q_near's, else 0, moved where the joints after it reach and fit their limits (panda_rt_cf_pair,
 * panda_rt_cf_binding). */
#include <math.h>

#include "panda_rt_closed_internal.h"

/* t through joints last down to first: each rotates it (its point only, if point_only), then
 * its offset from the joint before */
void panda_rt_cf_tail(const panda_rt_closed_form_t *g, const panda_rt_angle_t q[6], int last, int first,
                  bool point_only, panda_rt_cf_frame_t *t)
{
    panda_rt_real_t r[9];
    int i, j;
    for (i = last; i >= first; --i) {
        const panda_rt_real_t *offset = (i > 0) ? g->p[i - 1] : g->p01;
        if (i == g->prismatic) {
            for (j = 0; j < 3; ++j) {
                t->point[j] += q[i].theta * g->h[i][j];   /* a slide along its axis */
            }
        } else if (g->axis[i] != 0) {
            panda_rt_cf_axis_turn(g->axis[i], &q[i], t->point);
            if (!point_only) {
                panda_rt_cf_axis_turn(g->axis[i], &q[i], t->x);
                panda_rt_cf_axis_turn(g->axis[i], &q[i], t->y);
            }
        } else {
            panda_rt_cf_rotation(g, i, &q[i], r);
            panda_rt_cf_turn(r, t->point);
            if (!point_only) {
                panda_rt_cf_turn(r, t->x);
                panda_rt_cf_turn(r, t->y);
            }
        }
        for (j = 0; j < 3; ++j) {
            t->point[j] += offset[j];
        }
    }
}

/* the target in the frame after the joints before f: rotation rpre (row-major) of theirs, origin
 * joint f - 1's point */
void panda_rt_cf_expect(const panda_rt_real_t rpre[9], const panda_rt_real_t origin[3],
                    const panda_rt_real_t r06[9], const panda_rt_real_t position[3], panda_rt_cf_frame_t *want)
{
    panda_rt_real_t d[3], cx[3], cy[3];
    int i;
    for (i = 0; i < 3; ++i) {
        d[i] = position[i] - origin[i];
        cx[i] = r06[3 * i];
        cy[i] = r06[(3 * i) + 1];
    }
    panda_rt_cf_apply(rpre, true, d, want->point);
    panda_rt_cf_apply(rpre, true, cx, want->x);
    panda_rt_cf_apply(rpre, true, cy, want->y);
}

bool panda_rt_cf_lands(const panda_rt_cf_frame_t *got, const panda_rt_cf_frame_t *want,
                   const panda_rt_ik_settings_t *settings, bool position_only)
{
    return panda_rt_cf_reaches(got, want, settings) &&
           (position_only || panda_rt_cf_turns(got, want, settings));
}

/* ---- a free joint's representative ---------------------------------------------------------- */

/* The representative of joint i's angle where its subproblem leaves it free (a singular
 * branch: every value reaches the target): q_near's (ik_nearest: the state nearest it is then
 * on the branch), else 0, by whole turns within the joint's limits (else its lower limit). */
panda_rt_angle_t panda_rt_cf_preferred(const panda_rt_cf_branches_t *out, const panda_rt_closed_form_t *g, int i)
{
    int k = g->joint[i];
    panda_rt_real_t x = (out->near != NULL) ? out->near[k] : PANDA_RT_R(0.0);
    if (!panda_rt_cf_wrap(&x, out->lower[k], out->upper[k])) {
        x = out->lower[k];   /* (a range narrower than a turn: finite) */
    }
    return (x == PANDA_RT_R(0.0)) ? panda_rt_cf_zero() : panda_rt_cf_angle(x);
}

/* whether some turn of x lies within [lower, upper] widened by the slack (a free joint's choice
 * at a limit, computed with rounding, is then clamped onto it) */
static bool panda_rt_cf_within(panda_rt_real_t x, panda_rt_real_t lower, panda_rt_real_t upper)
{
    panda_rt_real_t y = x, lo, hi;
    panda_rt_cf_widen(lower, upper, &lo, &hi);
    return panda_rt_cf_wrap(&y, lo, hi);
}

/* A straight wrist's free q4 (axes 4 and 6 aligned, sigma = +-1 their relative direction: only
 * q4 + sigma q6 counts, and q6 = b0 - sigma q4): the value nearest pref, up to whole turns,
 * within q4's limits [lo_a, hi_a] with q6 within [lo_b, hi_b] -- pref itself, else an end of
 * one range that lies in the other; pref where the ranges leave none (*found false). */
panda_rt_real_t panda_rt_cf_pair(panda_rt_real_t pref, panda_rt_real_t lo_a, panda_rt_real_t hi_a, panda_rt_real_t b0,
                         panda_rt_real_t sigma, panda_rt_real_t lo_b, panda_rt_real_t hi_b, bool *found)
{
    panda_rt_real_t from, to, candidates[5], best = pref, nearest = PANDA_RT_HUGE;
    int i;
    /* q6 within [lo_b, hi_b] <=> q4 within sigma (b0 - [lo_b, hi_b]) = [from, to] */
    if (sigma > PANDA_RT_R(0.0)) {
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
        panda_rt_real_t x = candidates[i];
        if ((isfinite(x) != 0) && panda_rt_cf_within(x, lo_a, hi_a) && panda_rt_cf_within(x, from, to)) {
            panda_rt_real_t d = panda_rt_abs(panda_rt_cf_principal(x - pref));
            if (d < nearest) {
                nearest = d;
                best = x;
            }
        }
    }
    *found = nearest < PANDA_RT_HUGE;
    return best;
}

/* a cos(phi) + b sin(phi) + c (abc) */
static panda_rt_real_t panda_rt_cf_harmonic_at(const panda_rt_real_t abc[3], panda_rt_real_t phi)
{
    panda_rt_angle_t at = panda_rt_cf_angle(phi);
    return (abc[0] * at.c) + (abc[1] * at.s) + abc[2];
}

/* the range [*low, *high] of a cos + b sin + c (abc) over the angles within [lower, upper] (up to
 * whole turns): its ends', and c -+ r where the extremes lie within */
void panda_rt_cf_image(const panda_rt_real_t abc[3], panda_rt_real_t lower, panda_rt_real_t upper, panda_rt_real_t *low,
                   panda_rt_real_t *high)
{
    panda_rt_real_t r = PANDA_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    panda_rt_real_t top = PANDA_RT_ATAN2(abc[1], abc[0]), e1, e2;
    *low = abc[2] - r;
    *high = abc[2] + r;
    if ((upper - lower) < (PANDA_RT_R(2.0) * PANDA_RT_CF_PI)) {   /* (false where unbounded) */
        e1 = panda_rt_cf_harmonic_at(abc, lower);
        e2 = panda_rt_cf_harmonic_at(abc, upper);
        if (!panda_rt_cf_within(top, lower, upper)) {
            *high = panda_rt_cf_max(e1, e2);
        }
        if (!panda_rt_cf_within(top + PANDA_RT_CF_PI, lower, upper)) {
            *low = (e1 < e2) ? e1 : e2;
        }
    }
}

/* A free joint i's value theta = offset + sign phi (sign = +-1) nearest pref, up to whole turns,
 * within the joint's limits and with f(phi) = a cos(phi) + b sin(phi) + c (abc) within
 * [lo, hi] -- what the joints after it need to reach and to fit their limits: pref where it
 * keeps both, else the nearest of the angles at which f meets lo or hi and of the limits that
 * keep both; pref where none does (the branch then misses). */
panda_rt_angle_t panda_rt_cf_binding(const panda_rt_cf_branches_t *out, const panda_rt_closed_form_t *g, int i,
                             panda_rt_real_t pref, panda_rt_real_t offset, panda_rt_real_t sign,
                             const panda_rt_real_t abc[3], panda_rt_real_t lo, panda_rt_real_t hi)
{
    panda_rt_real_t candidates[7], bounds[2], r, base, margin, best = pref, nearest = PANDA_RT_HUGE;
    panda_rt_real_t lower = out->lower[g->joint[i]], upper = out->upper[g->joint[i]];
    int n = 0, j;
    r = PANDA_RT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    base = PANDA_RT_ATAN2(abc[1], abc[0]);
    margin = PANDA_RT_CLOSED_EXACT * panda_rt_cf_max(PANDA_RT_R(1.0), r + panda_rt_abs(abc[2]));
    bounds[0] = lo;
    bounds[1] = hi;
    candidates[n] = pref;
    ++n;
    candidates[n] = lower;
    ++n;
    candidates[n] = upper;
    ++n;
    for (j = 0; j < 2; ++j) {
        panda_rt_real_t x = bounds[j] - abc[2];
        if ((r > PANDA_RT_R(0.0)) && (panda_rt_abs(x) <= r)) {
            panda_rt_real_t spread = PANDA_RT_ATAN2(PANDA_RT_SQRT((r - x) * (r + x)), x);
            candidates[n] = offset + (sign * (base + spread));
            ++n;
            candidates[n] = offset + (sign * (base - spread));
            ++n;
        }
    }
    for (j = 0; j < n; ++j) {
        panda_rt_real_t t = candidates[j], f;
        if ((isfinite(t) != 0) && panda_rt_cf_within(t, lower, upper)) {
            f = panda_rt_cf_harmonic_at(abc, sign * (t - offset));
            if ((f >= (lo - margin)) && (f <= (hi + margin)) &&
                (panda_rt_abs(panda_rt_cf_principal(t - pref)) < nearest)) {
                nearest = panda_rt_abs(panda_rt_cf_principal(t - pref));
                best = t;
            }
        }
    }
    return (best == PANDA_RT_R(0.0)) ? panda_rt_cf_zero() : panda_rt_cf_angle(panda_rt_cf_principal(best));
}
