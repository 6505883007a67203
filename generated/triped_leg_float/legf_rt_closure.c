/* Part of the C runtime of tripgen 0.1.0, copied for legf.h with its prefix. Do not edit. */
/* legf_rt_closure.c: the closure solve of closed chains -- damped Gauss-Newton in one assembly
 * mode, inside the limits, with continuation and a fallback to the group's build state.
 * tripgen.model.closure.ClosureEquation runs the same algorithm in Python. */
#include <math.h>

#include "legf_rt.h"

#define LEGF_RT_CX (LEGF_RT_MAX_CLOSURE > 0 ? LEGF_RT_MAX_CLOSURE : 1)
#define LEGF_RT_CM (LEGF_RT_MAX_MODE > 0 ? LEGF_RT_MAX_MODE : 1)

static legf_rt_real_t legf_rt_sign(legf_rt_real_t x)
{
    return x > LEGF_RT_R(0.0) ? LEGF_RT_R(1.0) : (x < LEGF_RT_R(0.0) ? LEGF_RT_R(-1.0) : LEGF_RT_R(0.0));
}

static int legf_rt_same(const legf_rt_real_t *a, const legf_rt_real_t *b, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (a[i] != b[i]) {
            return 0;
        }
    }
    return 1;
}

static legf_rt_real_t legf_rt_norm(const legf_rt_closure_t *c, const legf_rt_real_t *x,
                             const legf_rt_real_t *fixed)
{
    const legf_rt_real_t *arg[2];
    legf_rt_real_t *res[1], value;
    arg[0] = x;
    arg[1] = fixed;
    res[0] = &value;
    legf_rt_call(c->norm, arg, res);
    return value;
}

static void legf_rt_mode(const legf_rt_closure_t *c, const legf_rt_real_t *x, const legf_rt_real_t *fixed,
                      legf_rt_real_t *signature)
{
    const legf_rt_real_t *arg[2];
    legf_rt_real_t *res[1];
    arg[0] = x;
    arg[1] = fixed;
    res[0] = signature;
    legf_rt_call(c->mode, arg, res);
}

/* Damped Gauss-Newton from warm; 1 if it reaches the tolerance in the assembly mode 'mode'
 * (signs; 0 entries are not checked) inside the limits (clamped onto them within the slack). */
static int legf_rt_gauss_newton(const legf_rt_closure_t *c, const legf_rt_real_t *fixed,
                             const legf_rt_real_t *warm, const legf_rt_real_t *mode, int polish,
                             legf_rt_real_t *x)
{
    legf_rt_real_t value, value_new, damping = LEGF_RT_CLOSURE_DAMPING_START, candidate[LEGF_RT_CX];
    const legf_rt_real_t *arg[3];
    legf_rt_real_t *res[1];
    int iteration, i, clamped;
    legf_rt_copy(warm, x, c->nx);
    value = legf_rt_norm(c, x, fixed);
    for (iteration = 1; iteration <= c->max_iterations; ++iteration) {
        if (value <= c->tolerance) {
            if (polish == 0 || value == LEGF_RT_R(0.0)) {
                break;
            }
            --polish;
        }
        arg[0] = x;
        arg[1] = fixed;
        arg[2] = &damping;
        res[0] = candidate;
        legf_rt_call(c->step, arg, res);
        value_new = legf_rt_norm(c, candidate, fixed);
        if (isfinite(value_new) && value_new < value) {
            legf_rt_copy(candidate, x, c->nx);
            value = value_new;
            damping = damping * LEGF_RT_CLOSURE_DAMPING_DOWN > LEGF_RT_CLOSURE_DAMPING_MIN
                ? damping * LEGF_RT_CLOSURE_DAMPING_DOWN : LEGF_RT_CLOSURE_DAMPING_MIN;
        } else if (value <= c->tolerance) {
            break;
        } else {
            damping = damping * LEGF_RT_CLOSURE_DAMPING_UP < LEGF_RT_CLOSURE_DAMPING_MAX
                ? damping * LEGF_RT_CLOSURE_DAMPING_UP : LEGF_RT_CLOSURE_DAMPING_MAX;
        }
    }
    if (!(value <= c->tolerance) || !legf_rt_all_finite(x, c->nx)) {
        return 0;
    }
    if (c->nm > 0) {
        legf_rt_real_t found[LEGF_RT_CM];
        legf_rt_mode(c, x, fixed, found);
        for (i = 0; i < c->nm; ++i) {
            if (mode[i] != LEGF_RT_R(0.0) && legf_rt_sign(found[i]) != mode[i]) {
                return 0;
            }
        }
    }
    clamped = 0;
    for (i = 0; i < c->nx; ++i) {
        legf_rt_real_t lo = c->lower[i], hi = c->upper[i];
        if (x[i] < lo - LEGF_RT_LIMIT_SLACK * (LEGF_RT_R(1.0) + legf_rt_abs(lo)) ||
            x[i] > hi + LEGF_RT_LIMIT_SLACK * (LEGF_RT_R(1.0) + legf_rt_abs(hi))) {
            return 0;
        }
        if (x[i] < lo || x[i] > hi) {
            x[i] = x[i] < lo ? lo : hi;
            clamped = 1;
        }
    }
    if (clamped) {
        return legf_rt_norm(c, x, fixed) <= c->tolerance;
    }
    return 1;
}

/* Solve for fixed from warm (the solution at previous, if not 0), keeping warm's assembly mode;
 * on failure the change from previous is followed in 2, 4, then 8 sub-steps. */
static int legf_rt_follow(const legf_rt_closure_t *c, const legf_rt_real_t *fixed, const legf_rt_real_t *warm,
                       const legf_rt_real_t *previous, int polish, legf_rt_real_t *x)
{
    legf_rt_real_t start[LEGF_RT_CX], partial[LEGF_RT_CX], y[LEGF_RT_CX], mode[LEGF_RT_CM];
    int ok, pieces, k, i;
    for (i = 0; i < c->nf; ++i) {
        start[i] = previous != 0 ? previous[i] : fixed[i];
    }
    mode[0] = LEGF_RT_R(0.0);
    if (c->nm > 0) {
        legf_rt_mode(c, warm, start, mode);
        for (i = 0; i < c->nm; ++i) {
            mode[i] = legf_rt_sign(mode[i]);
        }
    }
    ok = legf_rt_gauss_newton(c, fixed, warm, mode, polish, x);
    for (pieces = 2; !ok && previous != 0 && pieces <= LEGF_RT_CLOSURE_MAX_PIECES; pieces *= 2) {
        legf_rt_copy(warm, x, c->nx);
        for (k = 1; k <= pieces; ++k) {
            for (i = 0; i < c->nf; ++i) {
                partial[i] = start[i] + (fixed[i] - start[i]) * (legf_rt_real_t)k / (legf_rt_real_t)pieces;
            }
            ok = legf_rt_gauss_newton(c, partial, x, mode, polish, y);
            if (!ok) {
                break;
            }
            legf_rt_copy(y, x, c->nx);
        }
    }
    return ok;
}

static int legf_rt_solve(const legf_rt_closure_t *c, const legf_rt_real_t *fixed, const legf_rt_real_t *warm,
                      const legf_rt_real_t *previous, int polish, legf_rt_real_t *out)
{
    legf_rt_real_t x[LEGF_RT_CX];
    int ok = legf_rt_follow(c, fixed, warm, previous, polish, x);
    if (!ok && !(legf_rt_same(warm, c->fallback_x, c->nx) && previous != 0 &&
                 legf_rt_same(previous, c->fallback_f, c->nf))) {
        ok = legf_rt_follow(c, fixed, c->fallback_x, c->fallback_f, polish, x);
    }
    if (!ok) {
        return LEGF_RT_ERR_NO_CLOSURE;
    }
    legf_rt_copy(x, out, c->nx);
    return LEGF_RT_OK;
}

int legf_rt_closure_solve(const legf_rt_closure_t *c, const legf_rt_real_t *fixed, const legf_rt_real_t *warm,
                       const legf_rt_real_t *previous, legf_rt_real_t *out)
{
    return legf_rt_solve(c, fixed, warm, previous, LEGF_RT_CLOSURE_POLISH, out);
}

/* ---- the closures of a chain ---------------------------------------------------------------- */

/* The chain's closure coordinates at its coordinates q: from vc_warm, the solution at
 * q_previous (chain-local vectors); each group instead from the tracking state where that has
 * it, and from the generation state where neither is given. */
int legf_rt_chain_closures(const legf_rt_chain_t *c, const legf_rt_real_t *q,
                        const legf_rt_real_t *vc_warm, const legf_rt_real_t *q_previous,
                        const legf_rt_track_t *track, legf_rt_real_t *vc)
{
    int u, i;
    for (u = 0; u < c->n_closures; ++u) {
        const legf_rt_closure_use_t *use = &c->closures[u];
        const legf_rt_closure_t *side = use->virtual_side;
        legf_rt_real_t a[LEGF_RT_VC + LEGF_RT_N], previous[LEGF_RT_VC + LEGF_RT_N];
        const legf_rt_real_t *warm;
        int tracked = 0;
        for (i = 0; i < side->nf; ++i) {
            a[i] = q[use->a_index[i]];
        }
        if (vc_warm != 0) {
            warm = vc_warm + use->vc_start;
            for (i = 0; i < side->nf; ++i) {
                previous[i] = q_previous[use->a_index[i]];
            }
        } else if (track != 0 && track->solved[side->group]) {
            tracked = 1;
            warm = track->vc + use->robot_vc_start;
            for (i = 0; i < side->nf; ++i) {
                previous[i] = track->q[c->index[use->a_index[i]]];
            }
        } else {
            warm = c->initial_vc + use->vc_start;
            for (i = 0; i < side->nf; ++i) {
                previous[i] = c->initial_q[use->a_index[i]];
            }
        }
        /* from a tracked state the solve stops at the tolerance: no polishing steps (a control
         * loop pays a Newton step or two) */
        if (legf_rt_solve(side, a, warm, previous, tracked ? 0 : LEGF_RT_CLOSURE_POLISH,
                       vc + use->vc_start) != LEGF_RT_OK) {
            return LEGF_RT_ERR_NO_CLOSURE;
        }
    }
    return LEGF_RT_OK;
}

/* Record the chain's solved closures in the tracking state. */
void legf_rt_chain_record(const legf_rt_chain_t *c, const legf_rt_real_t *q, const legf_rt_real_t *vc,
                       legf_rt_track_t *track)
{
    int u, i;
    if (track == 0) {
        return;
    }
    for (u = 0; u < c->n_closures; ++u) {
        const legf_rt_closure_use_t *use = &c->closures[u];
        const legf_rt_closure_t *side = use->virtual_side;
        for (i = 0; i < side->nf; ++i) {
            track->q[c->index[use->a_index[i]]] = q[use->a_index[i]];
        }
        legf_rt_copy(vc + use->vc_start, track->vc + use->robot_vc_start, side->nx);
        track->solved[side->group] = 1;
    }
}
