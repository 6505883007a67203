/* tgrt_closure.c: the closure solve of closed chains -- damped Gauss-Newton in one assembly
 * mode, inside the limits, with continuation and a fallback to the group's build state.
 * tripgen.model.closure.ClosureEquation runs the same algorithm in Python. */
#include <math.h>

#include "tgrt.h"

#define TGRT_CX (TGRT_MAX_CLOSURE > 0 ? TGRT_MAX_CLOSURE : 1)
#define TGRT_CM (TGRT_MAX_MODE > 0 ? TGRT_MAX_MODE : 1)

static tgrt_real_t tgrt_sign(tgrt_real_t x)
{
    return x > TGRT_R(0.0) ? TGRT_R(1.0) : (x < TGRT_R(0.0) ? TGRT_R(-1.0) : TGRT_R(0.0));
}

static int tgrt_same(const tgrt_real_t *a, const tgrt_real_t *b, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (a[i] != b[i]) {
            return 0;
        }
    }
    return 1;
}

static tgrt_real_t tgrt_norm(const tgrt_closure_t *c, const tgrt_real_t *x,
                             const tgrt_real_t *fixed)
{
    const tgrt_real_t *arg[2];
    tgrt_real_t *res[1], value;
    arg[0] = x;
    arg[1] = fixed;
    res[0] = &value;
    tgrt_call(c->norm, arg, res);
    return value;
}

static void tgrt_mode(const tgrt_closure_t *c, const tgrt_real_t *x, const tgrt_real_t *fixed,
                      tgrt_real_t *signature)
{
    const tgrt_real_t *arg[2];
    tgrt_real_t *res[1];
    arg[0] = x;
    arg[1] = fixed;
    res[0] = signature;
    tgrt_call(c->mode, arg, res);
}

/* Damped Gauss-Newton from warm; 1 if it reaches the tolerance in the assembly mode 'mode'
 * (signs; 0 entries are not checked) inside the limits (clamped onto them within the slack). */
static int tgrt_gauss_newton(const tgrt_closure_t *c, const tgrt_real_t *fixed,
                             const tgrt_real_t *warm, const tgrt_real_t *mode, int polish,
                             tgrt_real_t *x)
{
    tgrt_real_t value, value_new, damping = TGRT_CLOSURE_DAMPING_START, candidate[TGRT_CX];
    const tgrt_real_t *arg[3];
    tgrt_real_t *res[1];
    int iteration, i, clamped;
    tgrt_copy(warm, x, c->nx);
    value = tgrt_norm(c, x, fixed);
    for (iteration = 1; iteration <= c->max_iterations; ++iteration) {
        if (value <= c->tolerance) {
            if (polish == 0 || value == TGRT_R(0.0)) {
                break;
            }
            --polish;
        }
        arg[0] = x;
        arg[1] = fixed;
        arg[2] = &damping;
        res[0] = candidate;
        tgrt_call(c->step, arg, res);
        value_new = tgrt_norm(c, candidate, fixed);
        if (isfinite(value_new) && value_new < value) {
            tgrt_copy(candidate, x, c->nx);
            value = value_new;
            damping = damping * TGRT_CLOSURE_DAMPING_DOWN > TGRT_CLOSURE_DAMPING_MIN
                ? damping * TGRT_CLOSURE_DAMPING_DOWN : TGRT_CLOSURE_DAMPING_MIN;
        } else if (value <= c->tolerance) {
            break;
        } else {
            damping = damping * TGRT_CLOSURE_DAMPING_UP < TGRT_CLOSURE_DAMPING_MAX
                ? damping * TGRT_CLOSURE_DAMPING_UP : TGRT_CLOSURE_DAMPING_MAX;
        }
    }
    if (!(value <= c->tolerance) || !tgrt_all_finite(x, c->nx)) {
        return 0;
    }
    if (c->nm > 0) {
        tgrt_real_t found[TGRT_CM];
        tgrt_mode(c, x, fixed, found);
        for (i = 0; i < c->nm; ++i) {
            if (mode[i] != TGRT_R(0.0) && tgrt_sign(found[i]) != mode[i]) {
                return 0;
            }
        }
    }
    clamped = 0;
    for (i = 0; i < c->nx; ++i) {
        tgrt_real_t lo = c->lower[i], hi = c->upper[i];
        if (x[i] < lo - TGRT_LIMIT_SLACK * (TGRT_R(1.0) + tgrt_abs(lo)) ||
            x[i] > hi + TGRT_LIMIT_SLACK * (TGRT_R(1.0) + tgrt_abs(hi))) {
            return 0;
        }
        if (x[i] < lo || x[i] > hi) {
            x[i] = x[i] < lo ? lo : hi;
            clamped = 1;
        }
    }
    if (clamped) {
        return tgrt_norm(c, x, fixed) <= c->tolerance;
    }
    return 1;
}

/* Solve for fixed from warm (the solution at previous, if not 0), keeping warm's assembly mode;
 * on failure the change from previous is followed in 2, 4, then 8 sub-steps. */
static int tgrt_follow(const tgrt_closure_t *c, const tgrt_real_t *fixed, const tgrt_real_t *warm,
                       const tgrt_real_t *previous, int polish, tgrt_real_t *x)
{
    tgrt_real_t start[TGRT_CX], partial[TGRT_CX], y[TGRT_CX], mode[TGRT_CM];
    int ok, pieces, k, i;
    for (i = 0; i < c->nf; ++i) {
        start[i] = previous != 0 ? previous[i] : fixed[i];
    }
    mode[0] = TGRT_R(0.0);
    if (c->nm > 0) {
        tgrt_mode(c, warm, start, mode);
        for (i = 0; i < c->nm; ++i) {
            mode[i] = tgrt_sign(mode[i]);
        }
    }
    ok = tgrt_gauss_newton(c, fixed, warm, mode, polish, x);
    for (pieces = 2; !ok && previous != 0 && pieces <= TGRT_CLOSURE_MAX_PIECES; pieces *= 2) {
        tgrt_copy(warm, x, c->nx);
        for (k = 1; k <= pieces; ++k) {
            for (i = 0; i < c->nf; ++i) {
                partial[i] = start[i] + (fixed[i] - start[i]) * (tgrt_real_t)k / (tgrt_real_t)pieces;
            }
            ok = tgrt_gauss_newton(c, partial, x, mode, polish, y);
            if (!ok) {
                break;
            }
            tgrt_copy(y, x, c->nx);
        }
    }
    return ok;
}

static int tgrt_solve(const tgrt_closure_t *c, const tgrt_real_t *fixed, const tgrt_real_t *warm,
                      const tgrt_real_t *previous, int polish, tgrt_real_t *out)
{
    tgrt_real_t x[TGRT_CX];
    int ok = tgrt_follow(c, fixed, warm, previous, polish, x);
    if (!ok && !(tgrt_same(warm, c->fallback_x, c->nx) && previous != 0 &&
                 tgrt_same(previous, c->fallback_f, c->nf))) {
        ok = tgrt_follow(c, fixed, c->fallback_x, c->fallback_f, polish, x);
    }
    if (!ok) {
        return TGRT_ERR_NO_CLOSURE;
    }
    tgrt_copy(x, out, c->nx);
    return TGRT_OK;
}

int tgrt_closure_solve(const tgrt_closure_t *c, const tgrt_real_t *fixed, const tgrt_real_t *warm,
                       const tgrt_real_t *previous, tgrt_real_t *out)
{
    return tgrt_solve(c, fixed, warm, previous, TGRT_CLOSURE_POLISH, out);
}

/* ---- the closures of a chain ---------------------------------------------------------------- */

/* The chain's closure coordinates at its coordinates q: from vc_warm, the solution at
 * q_previous (chain-local vectors); each group instead from the tracking state where that has
 * it, and from the generation state where neither is given. */
int tgrt_chain_closures(const tgrt_chain_t *c, const tgrt_real_t *q,
                        const tgrt_real_t *vc_warm, const tgrt_real_t *q_previous,
                        const tgrt_track_t *track, tgrt_real_t *vc)
{
    int u, i;
    for (u = 0; u < c->n_closures; ++u) {
        const tgrt_closure_use_t *use = &c->closures[u];
        const tgrt_closure_t *side = use->virtual_side;
        tgrt_real_t a[TGRT_VC + TGRT_N], previous[TGRT_VC + TGRT_N];
        const tgrt_real_t *warm;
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
        if (tgrt_solve(side, a, warm, previous, tracked ? 0 : TGRT_CLOSURE_POLISH,
                       vc + use->vc_start) != TGRT_OK) {
            return TGRT_ERR_NO_CLOSURE;
        }
    }
    return TGRT_OK;
}

/* Record the chain's solved closures in the tracking state. */
void tgrt_chain_record(const tgrt_chain_t *c, const tgrt_real_t *q, const tgrt_real_t *vc,
                       tgrt_track_t *track)
{
    int u, i;
    if (track == 0) {
        return;
    }
    for (u = 0; u < c->n_closures; ++u) {
        const tgrt_closure_use_t *use = &c->closures[u];
        const tgrt_closure_t *side = use->virtual_side;
        for (i = 0; i < side->nf; ++i) {
            track->q[c->index[use->a_index[i]]] = q[use->a_index[i]];
        }
        tgrt_copy(vc + use->vc_start, track->vc + use->robot_vc_start, side->nx);
        track->solved[side->group] = 1;
    }
}
