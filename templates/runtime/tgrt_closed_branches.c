/* tgrt_closed_branches.c: what the closed-form families share about a branch solution -- its
 * check by the arm's product of exponentials against the target (tgrt_cf_frame_t: the tip's part
 * through the joints, the target in the frame after the joints before it, whether it lands) and,
 * where a subproblem leaves a joint free (a singular branch), the representative it takes:
 * q_near's, else 0, moved where the joints after it reach and fit their limits (tgrt_cf_pair,
 * tgrt_cf_binding). */
#include <math.h>

#include "tgrt_closed_internal.h"

/* t through joints last down to first: each rotates it (its point only, if point_only), then
 * its offset from the joint before */
void tgrt_cf_tail(const tgrt_closed_form_t *g, const tgrt_angle_t q[6], int last, int first,
                  bool point_only, tgrt_cf_frame_t *t)
{
    tgrt_real_t r[9];
    int i, j;
    for (i = last; i >= first; --i) {
        const tgrt_real_t *offset = (i > 0) ? g->p[i - 1] : g->p01;
        if (i == g->prismatic) {
            for (j = 0; j < 3; ++j) {
                t->point[j] += q[i].theta * g->h[i][j];   /* a slide along its axis */
            }
        } else if (g->axis[i] != 0) {
            tgrt_cf_axis_turn(g->axis[i], &q[i], t->point);
            if (!point_only) {
                tgrt_cf_axis_turn(g->axis[i], &q[i], t->x);
                tgrt_cf_axis_turn(g->axis[i], &q[i], t->y);
            }
        } else {
            tgrt_cf_rotation(g, i, &q[i], r);
            tgrt_cf_turn(r, t->point);
            if (!point_only) {
                tgrt_cf_turn(r, t->x);
                tgrt_cf_turn(r, t->y);
            }
        }
        for (j = 0; j < 3; ++j) {
            t->point[j] += offset[j];
        }
    }
}

/* the target in the frame after the joints before f: rotation rpre (row-major) of theirs, origin
 * joint f - 1's point */
void tgrt_cf_expect(const tgrt_real_t rpre[9], const tgrt_real_t origin[3],
                    const tgrt_real_t r06[9], const tgrt_real_t position[3], tgrt_cf_frame_t *want)
{
    tgrt_real_t d[3], cx[3], cy[3];
    int i;
    for (i = 0; i < 3; ++i) {
        d[i] = position[i] - origin[i];
        cx[i] = r06[3 * i];
        cy[i] = r06[(3 * i) + 1];
    }
    tgrt_cf_apply(rpre, true, d, want->point);
    tgrt_cf_apply(rpre, true, cx, want->x);
    tgrt_cf_apply(rpre, true, cy, want->y);
}

bool tgrt_cf_lands(const tgrt_cf_frame_t *got, const tgrt_cf_frame_t *want,
                   const tgrt_ik_settings_t *settings, bool position_only)
{
    return tgrt_cf_reaches(got, want, settings) &&
           (position_only || tgrt_cf_turns(got, want, settings));
}

/* ---- a free joint's representative ---------------------------------------------------------- */

/* The representative of joint i's angle where its subproblem leaves it free (a singular
 * branch: every value reaches the target): q_near's (ik_nearest: the state nearest it is then
 * on the branch), else 0, by whole turns within the joint's limits (else its lower limit). */
tgrt_angle_t tgrt_cf_preferred(const tgrt_cf_branches_t *out, const tgrt_closed_form_t *g, int i)
{
    int k = g->joint[i];
    tgrt_real_t x = (out->near != NULL) ? out->near[k] : TGRT_R(0.0);
    if (!tgrt_cf_wrap(&x, out->lower[k], out->upper[k])) {
        x = out->lower[k];   /* (a range narrower than a turn: finite) */
    }
    return (x == TGRT_R(0.0)) ? tgrt_cf_zero() : tgrt_cf_angle(x);
}

/* whether some turn of x lies within [lower, upper] widened by the slack (a free joint's choice
 * at a limit, computed with rounding, is then clamped onto it) */
static bool tgrt_cf_within(tgrt_real_t x, tgrt_real_t lower, tgrt_real_t upper)
{
    tgrt_real_t y = x, lo, hi;
    tgrt_cf_widen(lower, upper, &lo, &hi);
    return tgrt_cf_wrap(&y, lo, hi);
}

/* A straight wrist's free q4 (axes 4 and 6 aligned, sigma = +-1 their relative direction: only
 * q4 + sigma q6 counts, and q6 = b0 - sigma q4): the value nearest pref, up to whole turns,
 * within q4's limits [lo_a, hi_a] with q6 within [lo_b, hi_b] -- pref itself, else an end of
 * one range that lies in the other; pref where the ranges leave none (*found false). */
tgrt_real_t tgrt_cf_pair(tgrt_real_t pref, tgrt_real_t lo_a, tgrt_real_t hi_a, tgrt_real_t b0,
                         tgrt_real_t sigma, tgrt_real_t lo_b, tgrt_real_t hi_b, bool *found)
{
    tgrt_real_t from, to, candidates[5], best = pref, nearest = TGRT_HUGE;
    int i;
    /* q6 within [lo_b, hi_b] <=> q4 within sigma (b0 - [lo_b, hi_b]) = [from, to] */
    if (sigma > TGRT_R(0.0)) {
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
        tgrt_real_t x = candidates[i];
        if ((isfinite(x) != 0) && tgrt_cf_within(x, lo_a, hi_a) && tgrt_cf_within(x, from, to)) {
            tgrt_real_t d = tgrt_abs(tgrt_cf_principal(x - pref));
            if (d < nearest) {
                nearest = d;
                best = x;
            }
        }
    }
    *found = nearest < TGRT_HUGE;
    return best;
}

/* a cos(phi) + b sin(phi) + c (abc) */
static tgrt_real_t tgrt_cf_harmonic_at(const tgrt_real_t abc[3], tgrt_real_t phi)
{
    tgrt_angle_t at = tgrt_cf_angle(phi);
    return (abc[0] * at.c) + (abc[1] * at.s) + abc[2];
}

/* the range [*low, *high] of a cos + b sin + c (abc) over the angles within [lower, upper] (up to
 * whole turns): its ends', and c -+ r where the extremes lie within */
void tgrt_cf_image(const tgrt_real_t abc[3], tgrt_real_t lower, tgrt_real_t upper, tgrt_real_t *low,
                   tgrt_real_t *high)
{
    tgrt_real_t r = TGRT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    tgrt_real_t top = TGRT_ATAN2(abc[1], abc[0]), e1, e2;
    *low = abc[2] - r;
    *high = abc[2] + r;
    if ((upper - lower) < (TGRT_R(2.0) * TGRT_CF_PI)) {   /* (false where unbounded) */
        e1 = tgrt_cf_harmonic_at(abc, lower);
        e2 = tgrt_cf_harmonic_at(abc, upper);
        if (!tgrt_cf_within(top, lower, upper)) {
            *high = tgrt_cf_max(e1, e2);
        }
        if (!tgrt_cf_within(top + TGRT_CF_PI, lower, upper)) {
            *low = (e1 < e2) ? e1 : e2;
        }
    }
}

/* A free joint i's value theta = offset + sign phi (sign = +-1) nearest pref, up to whole turns,
 * within the joint's limits and with f(phi) = a cos(phi) + b sin(phi) + c (abc) within
 * [lo, hi] -- what the joints after it need to reach and to fit their limits: pref where it
 * keeps both, else the nearest of the angles at which f meets lo or hi and of the limits that
 * keep both; pref where none does (the branch then misses). */
tgrt_angle_t tgrt_cf_binding(const tgrt_cf_branches_t *out, const tgrt_closed_form_t *g, int i,
                             tgrt_real_t pref, tgrt_real_t offset, tgrt_real_t sign,
                             const tgrt_real_t abc[3], tgrt_real_t lo, tgrt_real_t hi)
{
    tgrt_real_t candidates[7], bounds[2], r, base, margin, best = pref, nearest = TGRT_HUGE;
    tgrt_real_t lower = out->lower[g->joint[i]], upper = out->upper[g->joint[i]];
    int n = 0, j;
    r = TGRT_SQRT((abc[0] * abc[0]) + (abc[1] * abc[1]));
    base = TGRT_ATAN2(abc[1], abc[0]);
    margin = TGRT_CLOSED_EXACT * tgrt_cf_max(TGRT_R(1.0), r + tgrt_abs(abc[2]));
    bounds[0] = lo;
    bounds[1] = hi;
    candidates[n] = pref;
    ++n;
    candidates[n] = lower;
    ++n;
    candidates[n] = upper;
    ++n;
    for (j = 0; j < 2; ++j) {
        tgrt_real_t x = bounds[j] - abc[2];
        if ((r > TGRT_R(0.0)) && (tgrt_abs(x) <= r)) {
            tgrt_real_t spread = TGRT_ATAN2(TGRT_SQRT((r - x) * (r + x)), x);
            candidates[n] = offset + (sign * (base + spread));
            ++n;
            candidates[n] = offset + (sign * (base - spread));
            ++n;
        }
    }
    for (j = 0; j < n; ++j) {
        tgrt_real_t t = candidates[j], f;
        if ((isfinite(t) != 0) && tgrt_cf_within(t, lower, upper)) {
            f = tgrt_cf_harmonic_at(abc, sign * (t - offset));
            if ((f >= (lo - margin)) && (f <= (hi + margin)) &&
                (tgrt_abs(tgrt_cf_principal(t - pref)) < nearest)) {
                nearest = tgrt_abs(tgrt_cf_principal(t - pref));
                best = t;
            }
        }
    }
    return (best == TGRT_R(0.0)) ? tgrt_cf_zero() : tgrt_cf_angle(tgrt_cf_principal(best));
}
