/* Part of the C runtime of tripgen 0.1.0, copied for excavator_closure.h with its prefix. Do not edit. */
/* excavator_closure_rt_closure.c: the closure solve of closed chains -- damped Gauss-Newton in one assembly
 * mode, inside the limits, with continuation and a fallback to the group's build state.
 * tripgen.model.closure.ClosureEquation runs the same algorithm in Python. */
#include <math.h>

#include "excavator_closure_rt.h"

#define EXCAVATOR_CLOSURE_RT_CX (EXCAVATOR_CLOSURE_RT_MAX_CLOSURE > 0 ? EXCAVATOR_CLOSURE_RT_MAX_CLOSURE : 1)
#define EXCAVATOR_CLOSURE_RT_CM (EXCAVATOR_CLOSURE_RT_MAX_MODE > 0 ? EXCAVATOR_CLOSURE_RT_MAX_MODE : 1)

static excavator_closure_rt_real_t excavator_closure_rt_sign(excavator_closure_rt_real_t x)
{
    return x > EXCAVATOR_CLOSURE_RT_R(0.0) ? EXCAVATOR_CLOSURE_RT_R(1.0) : (x < EXCAVATOR_CLOSURE_RT_R(0.0) ? EXCAVATOR_CLOSURE_RT_R(-1.0) : EXCAVATOR_CLOSURE_RT_R(0.0));
}

static int excavator_closure_rt_same(const excavator_closure_rt_real_t *a, const excavator_closure_rt_real_t *b, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (a[i] != b[i]) {
            return 0;
        }
    }
    return 1;
}

static excavator_closure_rt_real_t excavator_closure_rt_norm(const excavator_closure_rt_closure_t *c, const excavator_closure_rt_real_t *x,
                             const excavator_closure_rt_real_t *fixed)
{
    const excavator_closure_rt_real_t *arg[2];
    excavator_closure_rt_real_t *res[1], value;
    arg[0] = x;
    arg[1] = fixed;
    res[0] = &value;
    excavator_closure_rt_call(c->norm, arg, res);
    return value;
}

static void excavator_closure_rt_mode(const excavator_closure_rt_closure_t *c, const excavator_closure_rt_real_t *x, const excavator_closure_rt_real_t *fixed,
                      excavator_closure_rt_real_t *signature)
{
    const excavator_closure_rt_real_t *arg[2];
    excavator_closure_rt_real_t *res[1];
    arg[0] = x;
    arg[1] = fixed;
    res[0] = signature;
    excavator_closure_rt_call(c->mode, arg, res);
}

/* Damped Gauss-Newton from warm; 1 if it reaches the tolerance in the assembly mode 'mode'
 * (signs; 0 entries are not checked) inside the limits (clamped onto them within the slack). */
static int excavator_closure_rt_gauss_newton(const excavator_closure_rt_closure_t *c, const excavator_closure_rt_real_t *fixed,
                             const excavator_closure_rt_real_t *warm, const excavator_closure_rt_real_t *mode, int polish,
                             excavator_closure_rt_real_t *x)
{
    excavator_closure_rt_real_t value, value_new, damping = EXCAVATOR_CLOSURE_RT_CLOSURE_DAMPING_START, candidate[EXCAVATOR_CLOSURE_RT_CX];
    const excavator_closure_rt_real_t *arg[3];
    excavator_closure_rt_real_t *res[1];
    int iteration, i, clamped;
    excavator_closure_rt_copy(warm, x, c->nx);
    value = excavator_closure_rt_norm(c, x, fixed);
    for (iteration = 1; iteration <= c->max_iterations; ++iteration) {
        if (value <= c->tolerance) {
            if (polish == 0 || value == EXCAVATOR_CLOSURE_RT_R(0.0)) {
                break;
            }
            --polish;
        }
        arg[0] = x;
        arg[1] = fixed;
        arg[2] = &damping;
        res[0] = candidate;
        excavator_closure_rt_call(c->step, arg, res);
        value_new = excavator_closure_rt_norm(c, candidate, fixed);
        if (isfinite(value_new) && value_new < value) {
            excavator_closure_rt_copy(candidate, x, c->nx);
            value = value_new;
            damping = damping * EXCAVATOR_CLOSURE_RT_CLOSURE_DAMPING_DOWN > EXCAVATOR_CLOSURE_RT_CLOSURE_DAMPING_MIN
                ? damping * EXCAVATOR_CLOSURE_RT_CLOSURE_DAMPING_DOWN : EXCAVATOR_CLOSURE_RT_CLOSURE_DAMPING_MIN;
        } else if (value <= c->tolerance) {
            break;
        } else {
            damping = damping * EXCAVATOR_CLOSURE_RT_CLOSURE_DAMPING_UP < EXCAVATOR_CLOSURE_RT_CLOSURE_DAMPING_MAX
                ? damping * EXCAVATOR_CLOSURE_RT_CLOSURE_DAMPING_UP : EXCAVATOR_CLOSURE_RT_CLOSURE_DAMPING_MAX;
        }
    }
    if (!(value <= c->tolerance) || !excavator_closure_rt_all_finite(x, c->nx)) {
        return 0;
    }
    if (c->nm > 0) {
        excavator_closure_rt_real_t found[EXCAVATOR_CLOSURE_RT_CM];
        excavator_closure_rt_mode(c, x, fixed, found);
        for (i = 0; i < c->nm; ++i) {
            if (mode[i] != EXCAVATOR_CLOSURE_RT_R(0.0) && excavator_closure_rt_sign(found[i]) != mode[i]) {
                return 0;
            }
        }
    }
    clamped = 0;
    for (i = 0; i < c->nx; ++i) {
        excavator_closure_rt_real_t lo = c->lower[i], hi = c->upper[i];
        if (x[i] < lo - EXCAVATOR_CLOSURE_RT_LIMIT_SLACK * (EXCAVATOR_CLOSURE_RT_R(1.0) + excavator_closure_rt_abs(lo)) ||
            x[i] > hi + EXCAVATOR_CLOSURE_RT_LIMIT_SLACK * (EXCAVATOR_CLOSURE_RT_R(1.0) + excavator_closure_rt_abs(hi))) {
            return 0;
        }
        if (x[i] < lo || x[i] > hi) {
            x[i] = x[i] < lo ? lo : hi;
            clamped = 1;
        }
    }
    if (clamped) {
        return excavator_closure_rt_norm(c, x, fixed) <= c->tolerance;
    }
    return 1;
}

/* Solve for fixed from warm (the solution at previous, if not 0), keeping warm's assembly mode;
 * on failure the change from previous is followed in 2, 4, then 8 sub-steps. */
static int excavator_closure_rt_follow(const excavator_closure_rt_closure_t *c, const excavator_closure_rt_real_t *fixed, const excavator_closure_rt_real_t *warm,
                       const excavator_closure_rt_real_t *previous, int polish, excavator_closure_rt_real_t *x)
{
    excavator_closure_rt_real_t start[EXCAVATOR_CLOSURE_RT_CX], partial[EXCAVATOR_CLOSURE_RT_CX], y[EXCAVATOR_CLOSURE_RT_CX], mode[EXCAVATOR_CLOSURE_RT_CM];
    int ok, pieces, k, i;
    for (i = 0; i < c->nf; ++i) {
        start[i] = previous != 0 ? previous[i] : fixed[i];
    }
    mode[0] = EXCAVATOR_CLOSURE_RT_R(0.0);
    if (c->nm > 0) {
        excavator_closure_rt_mode(c, warm, start, mode);
        for (i = 0; i < c->nm; ++i) {
            mode[i] = excavator_closure_rt_sign(mode[i]);
        }
    }
    ok = excavator_closure_rt_gauss_newton(c, fixed, warm, mode, polish, x);
    for (pieces = 2; !ok && previous != 0 && pieces <= EXCAVATOR_CLOSURE_RT_CLOSURE_MAX_PIECES; pieces *= 2) {
        excavator_closure_rt_copy(warm, x, c->nx);
        for (k = 1; k <= pieces; ++k) {
            for (i = 0; i < c->nf; ++i) {
                partial[i] = start[i] + (fixed[i] - start[i]) * (excavator_closure_rt_real_t)k / (excavator_closure_rt_real_t)pieces;
            }
            ok = excavator_closure_rt_gauss_newton(c, partial, x, mode, polish, y);
            if (!ok) {
                break;
            }
            excavator_closure_rt_copy(y, x, c->nx);
        }
    }
    return ok;
}

static int excavator_closure_rt_solve(const excavator_closure_rt_closure_t *c, const excavator_closure_rt_real_t *fixed, const excavator_closure_rt_real_t *warm,
                      const excavator_closure_rt_real_t *previous, int polish, excavator_closure_rt_real_t *out)
{
    excavator_closure_rt_real_t x[EXCAVATOR_CLOSURE_RT_CX];
    int ok = excavator_closure_rt_follow(c, fixed, warm, previous, polish, x);
    if (!ok && !(excavator_closure_rt_same(warm, c->fallback_x, c->nx) && previous != 0 &&
                 excavator_closure_rt_same(previous, c->fallback_f, c->nf))) {
        ok = excavator_closure_rt_follow(c, fixed, c->fallback_x, c->fallback_f, polish, x);
    }
    if (!ok) {
        return EXCAVATOR_CLOSURE_RT_ERR_NO_CLOSURE;
    }
    excavator_closure_rt_copy(x, out, c->nx);
    return EXCAVATOR_CLOSURE_RT_OK;
}

int excavator_closure_rt_closure_solve(const excavator_closure_rt_closure_t *c, const excavator_closure_rt_real_t *fixed, const excavator_closure_rt_real_t *warm,
                       const excavator_closure_rt_real_t *previous, excavator_closure_rt_real_t *out)
{
    return excavator_closure_rt_solve(c, fixed, warm, previous, EXCAVATOR_CLOSURE_RT_CLOSURE_POLISH, out);
}

/* ---- the closures of a chain ---------------------------------------------------------------- */

/* The chain's closure coordinates at its coordinates q: from vc_warm, the solution at
 * q_previous (chain-local vectors); each group instead from the tracking state where that has
 * it, and from the generation state where neither is given. */
int excavator_closure_rt_chain_closures(const excavator_closure_rt_chain_t *c, const excavator_closure_rt_real_t *q,
                        const excavator_closure_rt_real_t *vc_warm, const excavator_closure_rt_real_t *q_previous,
                        const excavator_closure_rt_track_t *track, excavator_closure_rt_real_t *vc)
{
    int u, i;
    for (u = 0; u < c->n_closures; ++u) {
        const excavator_closure_rt_closure_use_t *use = &c->closures[u];
        const excavator_closure_rt_closure_t *side = use->virtual_side;
        excavator_closure_rt_real_t a[EXCAVATOR_CLOSURE_RT_VC + EXCAVATOR_CLOSURE_RT_N], previous[EXCAVATOR_CLOSURE_RT_VC + EXCAVATOR_CLOSURE_RT_N];
        const excavator_closure_rt_real_t *warm;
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
        if (excavator_closure_rt_solve(side, a, warm, previous, tracked ? 0 : EXCAVATOR_CLOSURE_RT_CLOSURE_POLISH,
                       vc + use->vc_start) != EXCAVATOR_CLOSURE_RT_OK) {
            return EXCAVATOR_CLOSURE_RT_ERR_NO_CLOSURE;
        }
    }
    return EXCAVATOR_CLOSURE_RT_OK;
}

/* Record the chain's solved closures in the tracking state. */
void excavator_closure_rt_chain_record(const excavator_closure_rt_chain_t *c, const excavator_closure_rt_real_t *q, const excavator_closure_rt_real_t *vc,
                       excavator_closure_rt_track_t *track)
{
    int u, i;
    if (track == 0) {
        return;
    }
    for (u = 0; u < c->n_closures; ++u) {
        const excavator_closure_rt_closure_use_t *use = &c->closures[u];
        const excavator_closure_rt_closure_t *side = use->virtual_side;
        for (i = 0; i < side->nf; ++i) {
            track->q[c->index[use->a_index[i]]] = q[use->a_index[i]];
        }
        excavator_closure_rt_copy(vc + use->vc_start, track->vc + use->robot_vc_start, side->nx);
        track->solved[side->group] = 1;
    }
}
