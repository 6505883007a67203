/* Part of the C runtime of tripgen 0.1.0, copied for excavator_closure.h with its prefix. Do not edit. */
/* excavator_closure_rt_ik.c: the damped Newton IK of one chain -- one step (excavator_closure_rt_ik_step), the polish of a given
 * state towards a target (excavator_closure_rt_polish: the closed-form IK's check and polish) and the solve
 * (excavator_closure_rt_ik): from the clamped seed, then from deterministic restart seeds (Halton points of the
 * limits box), iterations of the step of excavator_closure_rt_dls.c until the tolerances are reached or the
 * weighted error stalls. A step is taken only where it lowers the weighted error, and the
 * damping's scale then falls, else it rises and the step is tried again from the same state
 * (Levenberg-Marquardt); an attempt also ends where by the step's linear model the error would
 * not fall (a stationary point). On a closed chain each step's closures are solved again, the
 * step halved until the mechanism closes; the best state over all attempts is returned.
 * tripgen.solvers.newton runs the same loop in Python. */
#include <math.h>

#include "excavator_closure_rt_ik_internal.h"

#define EXCAVATOR_CLOSURE_RT_PI EXCAVATOR_CLOSURE_RT_R(3.14159265358979323846)

/* ---- the step ------------------------------------------------------------------------------- */

static void excavator_closure_rt_project(const excavator_closure_rt_chain_t *c, const excavator_closure_rt_ik_kernels_t *kernels, excavator_closure_rt_real_t *q)
{
    excavator_closure_rt_real_t projected[EXCAVATOR_CLOSURE_RT_N];
    const excavator_closure_rt_real_t *arg[1];
    excavator_closure_rt_real_t *res[1];
    if (kernels->project == NULL) {
        return;
    }
    arg[0] = q;
    res[0] = projected;
    excavator_closure_rt_call(kernels->project, arg, res);
    excavator_closure_rt_copy(projected, q, c->n);
}

/* The damping scale's start and floor: on a chain with closures never below Sugihara's (1), where a
 * longer step costs its closures' solve more than it saves in steps. */
static excavator_closure_rt_real_t excavator_closure_rt_scale_floor(const excavator_closure_rt_chain_t *c)
{
    return (c->nvc > 0) ? EXCAVATOR_CLOSURE_RT_DAMPING_SCALE_CLOSED : EXCAVATOR_CLOSURE_RT_DAMPING_SCALE_MIN;
}

static excavator_closure_rt_real_t excavator_closure_rt_scale_start(const excavator_closure_rt_chain_t *c)
{
    return (c->nvc > 0) ? EXCAVATOR_CLOSURE_RT_DAMPING_SCALE_CLOSED : EXCAVATOR_CLOSURE_RT_DAMPING_SCALE_START;
}

/* The chain's limits (local). */
static void excavator_closure_rt_limits(const excavator_closure_rt_chain_t *c, excavator_closure_rt_real_t *lower, excavator_closure_rt_real_t *upper)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        lower[i] = c->q_lower[c->index[i]];
        upper[i] = c->q_upper[c->index[i]];
    }
}

/* The pose error err (6) and the Jacobian (6 x n) at the chain-local q with solved closures vc,
 * and the residuals there. With no weight on orientation only the position error is needed,
 * and the orientation error (not computed) counts as 0. */
static void excavator_closure_rt_terms(const excavator_closure_rt_chain_t *c, const excavator_closure_rt_ik_kernels_t *kernels, const excavator_closure_rt_real_t *q,
                       const excavator_closure_rt_real_t *vc, const excavator_closure_rt_real_t target[16], const excavator_closure_rt_real_t w[6],
                       excavator_closure_rt_real_t err[6], excavator_closure_rt_real_t *jac, excavator_closure_rt_real_t residuals[3])
{
    excavator_closure_rt_real_t pose[16];
    excavator_closure_rt_kernel(kernels->jacobian, c, q, vc, NULL, jac, pose);
    excavator_closure_rt_apply_tool(c, pose, jac);
    if (w[3] > EXCAVATOR_CLOSURE_RT_R(0.0) || w[4] > EXCAVATOR_CLOSURE_RT_R(0.0) || w[5] > EXCAVATOR_CLOSURE_RT_R(0.0)) {
        excavator_closure_rt_pose_error(pose, target, err);
    } else {
        int r;
        for (r = 0; r < 3; ++r) {
            err[r] = target[12 + r] - pose[12 + r];
            err[3 + r] = EXCAVATOR_CLOSURE_RT_R(0.0);
        }
    }
    excavator_closure_rt_residuals(err, w, residuals);
}

static int excavator_closure_rt_ik_inputs(const excavator_closure_rt_real_t *target, const excavator_closure_rt_real_t *q, int nq,
                          excavator_closure_rt_ik_settings_t *s)
{
    int status;
    if (!excavator_closure_rt_all_finite(target, 16) || !excavator_closure_rt_all_finite(q, nq)) {
        return EXCAVATOR_CLOSURE_RT_ERR_NONFINITE;
    }
    status = excavator_closure_rt_ik_check(s);
    if (status != EXCAVATOR_CLOSURE_RT_OK) {
        return status;
    }
    return excavator_closure_rt_is_rigid(target) ? EXCAVATOR_CLOSURE_RT_OK : EXCAVATOR_CLOSURE_RT_ERR_NOT_RIGID;
}

int excavator_closure_rt_ik_step(const excavator_closure_rt_chain_t *c, const excavator_closure_rt_ik_kernels_t *kernels, const excavator_closure_rt_real_t *q,
                 const excavator_closure_rt_real_t target[16],
                 const excavator_closure_rt_ik_settings_t *settings, excavator_closure_rt_real_t *q_next,
                 excavator_closure_rt_real_t residuals[3])
{
    excavator_closure_rt_ik_settings_t s;
    excavator_closure_rt_real_t local[EXCAVATOR_CLOSURE_RT_N], next[EXCAVATOR_CLOSURE_RT_N], lower[EXCAVATOR_CLOSURE_RT_N], upper[EXCAVATOR_CLOSURE_RT_N], vc[EXCAVATOR_CLOSURE_RT_VC];
    excavator_closure_rt_real_t t[16], res[3];
    int i, status;
    if ((q == NULL) || (target == NULL) || (q_next == NULL) || (residuals == NULL)) {
        return EXCAVATOR_CLOSURE_RT_ERR_NULL;
    }
    s = *settings;
    status = excavator_closure_rt_ik_inputs(target, q, c->nq, &s);
    if (status != EXCAVATOR_CLOSURE_RT_OK) {
        return status;
    }
    excavator_closure_rt_copy(target, t, 16);   /* the outputs may alias the inputs */
    excavator_closure_rt_gather(c, q, local);
    excavator_closure_rt_limits(c, lower, upper);
    if (excavator_closure_rt_closures(c, local, NULL, NULL, NULL, vc) != EXCAVATOR_CLOSURE_RT_OK) {
        return EXCAVATOR_CLOSURE_RT_ERR_NO_CLOSURE;
    }
    {
        excavator_closure_rt_real_t err[6], jac[6 * EXCAVATOR_CLOSURE_RT_N];
        excavator_closure_rt_terms(c, kernels, local, vc, t, s.weights, err, jac, res);
        (void)excavator_closure_rt_dls_step(c->n, local, err, jac, s.weights, lower, upper, excavator_closure_rt_scale_start(c),
                            s.damping, next);
    }
    excavator_closure_rt_project(c, kernels, next);
    if (!excavator_closure_rt_all_finite(res, 3) || !excavator_closure_rt_all_finite(next, c->n)) {
        return excavator_closure_rt_nonfinite(c, q);   /* outside a mapping's domain, or an overflow */
    }
    for (i = 0; i < c->nq; ++i) {
        q_next[i] = q[i];
    }
    for (i = 0; i < c->n; ++i) {
        q_next[c->index[i]] = next[i];
    }
    excavator_closure_rt_copy(res, residuals, 3);
    return EXCAVATOR_CLOSURE_RT_OK;
}

/* (position error, orientation error) of pose from target over the axes of weight */
static void excavator_closure_rt_pose_residuals(const excavator_closure_rt_real_t pose[16], const excavator_closure_rt_real_t target[16],
                                const excavator_closure_rt_real_t w[6], excavator_closure_rt_real_t res[3])
{
    excavator_closure_rt_real_t err[6];
    excavator_closure_rt_pose_error(pose, target, err);
    excavator_closure_rt_residuals(err, w, res);
}

bool excavator_closure_rt_polish(const excavator_closure_rt_chain_t *c, const excavator_closure_rt_ik_kernels_t *kernels, excavator_closure_rt_eval_t fk,
                 const excavator_closure_rt_real_t target[16], const excavator_closure_rt_ik_settings_t *settings, int max_steps,
                 int held, excavator_closure_rt_real_t *q, excavator_closure_rt_real_t residuals[2])
{
    excavator_closure_rt_real_t local[EXCAVATOR_CLOSURE_RT_N], next[EXCAVATOR_CLOSURE_RT_N], lower[EXCAVATOR_CLOSURE_RT_N], upper[EXCAVATOR_CLOSURE_RT_N], vc[EXCAVATOR_CLOSURE_RT_VC];
    excavator_closure_rt_real_t err[6], jac[6 * EXCAVATOR_CLOSURE_RT_N], res[3], pose[16];
    int i, step;
    bool reached;
    excavator_closure_rt_gather(c, q, local);
    vc[0] = EXCAVATOR_CLOSURE_RT_R(0.0);
    /* first the check alone (the FK kernel): a closed-form solution mostly needs no step */
    excavator_closure_rt_kernel(fk, c, local, vc, NULL, pose, NULL);
    excavator_closure_rt_apply_tool(c, pose, NULL);
    excavator_closure_rt_pose_residuals(pose, target, settings->weights, res);
    reached = excavator_closure_rt_all_finite(res, 2) && (res[0] <= settings->tolerance_position) &&
              (res[1] <= settings->tolerance_orientation);
    excavator_closure_rt_limits(c, lower, upper);
    for (step = 0; !reached && (step < max_steps); ++step) {
        excavator_closure_rt_terms(c, kernels, local, vc, target, settings->weights, err, jac, res);
        for (i = 0; i < c->n; ++i) {
            if (c->index[i] == held) {
                int r;
                for (r = 0; r < 6; ++r) {
                    jac[(6 * i) + r] = EXCAVATOR_CLOSURE_RT_R(0.0);   /* its column: it takes no step */
                }
            }
        }
        (void)excavator_closure_rt_dls_step(c->n, local, err, jac, settings->weights, lower, upper, EXCAVATOR_CLOSURE_RT_R(1.0),
                            settings->damping, next);
        excavator_closure_rt_project(c, kernels, next);
        excavator_closure_rt_copy(next, local, c->n);
        excavator_closure_rt_kernel(fk, c, local, vc, NULL, pose, NULL);
        excavator_closure_rt_apply_tool(c, pose, NULL);
        excavator_closure_rt_pose_residuals(pose, target, settings->weights, res);
        reached = excavator_closure_rt_all_finite(res, 2) && (res[0] <= settings->tolerance_position) &&
                  (res[1] <= settings->tolerance_orientation);
    }
    for (i = 0; i < c->n; ++i) {
        if (c->index[i] != held) {   /* (the held one as given, bit for bit: -0 stays -0) */
            q[c->index[i]] = local[i];
        }
    }
    residuals[0] = res[0];
    residuals[1] = res[1];
    return reached;
}

/* ---- the IK loop ---------------------------------------------------------------------------- */

static void excavator_closure_rt_report_error(excavator_closure_rt_ik_report_t *report, int status)
{
    report->status = status;
    report->iterations = 0;
    report->restarts = 0;
    report->position_error = EXCAVATOR_CLOSURE_RT_HUGE;
    report->orientation_error = EXCAVATOR_CLOSURE_RT_HUGE;
    report->active_limits = 0UL;
}

/* Restart seed 'attempt' (>= 1): the Halton point of the limits box, [-pi, pi] where a bound is
 * missing or beyond EXCAVATOR_CLOSURE_RT_SAMPLING_BOUND (as tripgen.solvers.targets.sampling_box). */
static void excavator_closure_rt_restart_seed(int n, int attempt, const excavator_closure_rt_real_t *lower,
                              const excavator_closure_rt_real_t *upper, excavator_closure_rt_real_t *q)
{
    int i;
    for (i = 0; i < n; ++i) {
        excavator_closure_rt_real_t lo = excavator_closure_rt_abs(lower[i]) <= EXCAVATOR_CLOSURE_RT_SAMPLING_BOUND ? lower[i] : -EXCAVATOR_CLOSURE_RT_PI;
        excavator_closure_rt_real_t hi = excavator_closure_rt_abs(upper[i]) <= EXCAVATOR_CLOSURE_RT_SAMPLING_BOUND ? upper[i] : EXCAVATOR_CLOSURE_RT_PI;
        lo = lo > lower[i] ? lo : lower[i];
        lo = lo < upper[i] ? lo : upper[i];
        hi = hi < upper[i] ? hi : upper[i];
        hi = hi > lo ? hi : lo;
        q[i] = lo + excavator_closure_rt_halton(attempt, i) * (hi - lo);
    }
}

int excavator_closure_rt_ik(const excavator_closure_rt_chain_t *c, const excavator_closure_rt_ik_kernels_t *kernels, const excavator_closure_rt_real_t target[16],
            const excavator_closure_rt_real_t *q_seed,
            const excavator_closure_rt_ik_settings_t *settings, excavator_closure_rt_track_t *track, excavator_closure_rt_real_t *q_out,
            excavator_closure_rt_ik_report_t *report)
{
    excavator_closure_rt_ik_settings_t o;
    excavator_closure_rt_real_t state[3][EXCAVATOR_CLOSURE_RT_N], lower[EXCAVATOR_CLOSURE_RT_N], upper[EXCAVATOR_CLOSURE_RT_N];
    /* the current, next and best states rotate through three buffers instead of being copied */
    excavator_closure_rt_real_t *q = state[0], *next = state[1], *best = state[2], *spare;
    /* the pose error and Jacobian at q and at the trial state: two buffers, swapped */
    excavator_closure_rt_real_t err_of[2][6], jac_of[2][6 * EXCAVATOR_CLOSURE_RT_N];
    excavator_closure_rt_real_t *err = err_of[0], *jac = jac_of[0], *trial_err = err_of[1];
    excavator_closure_rt_real_t *trial_jac = jac_of[1], *swap;
    excavator_closure_rt_real_t residuals[3], trial[3], best_residuals[3], stall_best, t[16], scale, remaining;
    const excavator_closure_rt_real_t scale_floor = excavator_closure_rt_scale_floor(c);
    excavator_closure_rt_real_t vc[EXCAVATOR_CLOSURE_RT_VC], vc_next[EXCAVATOR_CLOSURE_RT_VC], best_vc[EXCAVATOR_CLOSURE_RT_VC];
    int i, attempt, iteration, status, stall_count, iterations = 0, restarts = 0, halving;
    bool have_best = false, best_is_q = false, converged = false, overflow = false, closed;
    if ((target == NULL) || (q_seed == NULL) || (q_out == NULL)) {
        excavator_closure_rt_report_error(report, EXCAVATOR_CLOSURE_RT_ERR_NULL);
        return EXCAVATOR_CLOSURE_RT_ERR_NULL;
    }
    o = *settings;
    status = excavator_closure_rt_ik_inputs(target, q_seed, c->nq, &o);
    if (status != EXCAVATOR_CLOSURE_RT_OK) {
        excavator_closure_rt_report_error(report, status);
        return status;
    }
    excavator_closure_rt_copy(target, t, 16);   /* q_out may alias target */
    for (i = 0; i < c->nq; ++i) {
        excavator_closure_rt_real_t x = q_seed[i], lo = c->q_lower[i], hi = c->q_upper[i];
        q_out[i] = x < lo ? lo : (x > hi ? hi : x);
    }
    excavator_closure_rt_gather(c, q_out, q);
    excavator_closure_rt_limits(c, lower, upper);
    best_residuals[0] = best_residuals[1] = best_residuals[2] = EXCAVATOR_CLOSURE_RT_HUGE;
    residuals[0] = residuals[1] = residuals[2] = EXCAVATOR_CLOSURE_RT_HUGE;
    for (attempt = 0; (attempt <= o.max_restarts) && !converged; ++attempt) {
        if (attempt > 0) {
            ++restarts;
            if (best_is_q) {   /* keep the best state: the seed goes into another buffer */
                spare = best;
                best = q;
                q = spare;
                best_is_q = false;
            }
            excavator_closure_rt_restart_seed(c->n, attempt, lower, upper, q);
        }
        excavator_closure_rt_project(c, kernels, q);
        /* the first attempt starts from the tracking state where there is one */
        if (excavator_closure_rt_closures(c, q, NULL, NULL, (attempt == 0) ? track : NULL, vc) != EXCAVATOR_CLOSURE_RT_OK) {
            continue;
        }
        excavator_closure_rt_terms(c, kernels, q, vc, t, o.weights, err, jac, residuals);
        if (isfinite(residuals[2]) == 0) {
            /* an overflow if the mechanism takes q, else outside a mapping's domain */
            if (!overflow) {
                excavator_closure_rt_real_t full[EXCAVATOR_CLOSURE_RT_NQ];
                excavator_closure_rt_copy(q_out, full, c->nq);
                for (i = 0; i < c->n; ++i) {
                    full[c->index[i]] = q[i];
                }
                overflow = (excavator_closure_rt_nonfinite(c, full) == EXCAVATOR_CLOSURE_RT_ERR_NONFINITE);
            }
            continue;
        }
        scale = excavator_closure_rt_scale_start(c);
        stall_best = residuals[2];
        stall_count = 0;
        for (iteration = 0; iteration <= o.max_iterations; ++iteration) {
            /* q is the attempt's best state so far: the best of all where it is better */
            if (!have_best || (residuals[2] < best_residuals[2])) {
                have_best = true;
                best_is_q = true;
                excavator_closure_rt_copy(vc, best_vc, c->nvc + c->nmode);
                excavator_closure_rt_copy(residuals, best_residuals, 3);
            }
            if ((residuals[0] <= o.tolerance_position) &&
                (residuals[1] <= o.tolerance_orientation)) {
                converged = true;
                break;
            }
            /* the attempt stalls where the weighted error has not fallen by the stall ratio in
             * stall_iterations steps, taken or not */
            if (iteration > 0) {
                if (residuals[2] < (EXCAVATOR_CLOSURE_RT_R(1.0) - o.stall_ratio) * stall_best) {
                    stall_best = residuals[2];
                    stall_count = 0;
                } else {
                    ++stall_count;
                    if (stall_count >= o.stall_iterations) {
                        break;
                    }
                }
            }
            if (iteration == o.max_iterations) {
                break;
            }
            /* a trial step from q; taken where it lowers the weighted error (the damping then
             * falls), else q stays and the damping rises (a step that overflows, too). Where by
             * the linear model it would not lower the error by the stall ratio, q is a
             * stationary point of the error (a local minimum, or a limit holds it): it stalls */
            remaining = excavator_closure_rt_dls_step(c->n, q, err, jac, o.weights, lower, upper, scale, o.damping,
                                      next);
            if ((iteration > 0) &&
                (remaining > (EXCAVATOR_CLOSURE_RT_R(1.0) - o.stall_ratio) * (EXCAVATOR_CLOSURE_RT_R(1.0) - o.stall_ratio))) {
                break;
            }
            ++iterations;
            excavator_closure_rt_project(c, kernels, next);
            closed = true;
            if (c->nvc > 0) {
                /* the mechanism must close at the new state: halve the step until it does */
                closed = false;
                for (halving = 0; halving <= o.max_halvings; ++halving) {
                    if (excavator_closure_rt_closures(c, next, vc, q, NULL, vc_next) == EXCAVATOR_CLOSURE_RT_OK) {
                        closed = true;
                        break;
                    }
                    for (i = 0; i < c->n; ++i) {
                        next[i] = EXCAVATOR_CLOSURE_RT_R(0.5) * (q[i] + next[i]);
                    }
                }
                if (!closed) {
                    break;
                }
            }
            excavator_closure_rt_terms(c, kernels, next, (c->nvc > 0) ? vc_next : vc, t, o.weights, trial_err,
                       trial_jac, trial);
            if (isfinite(trial[2]) && (trial[2] < residuals[2])) {
                excavator_closure_rt_copy(trial, residuals, 3);
                if (c->nvc > 0) {
                    excavator_closure_rt_copy(vc_next, vc, c->nvc + c->nmode);
                }
                swap = err;
                err = trial_err;
                trial_err = swap;
                swap = jac;
                jac = trial_jac;
                trial_jac = swap;
                spare = best_is_q ? best : q;
                if (best_is_q) {
                    best = q;
                    best_is_q = false;
                }
                q = next;
                next = spare;
                scale = scale * EXCAVATOR_CLOSURE_RT_DAMPING_SCALE_DOWN;
                scale = (scale > scale_floor) ? scale : scale_floor;
            } else {
                scale = scale * EXCAVATOR_CLOSURE_RT_DAMPING_SCALE_UP;
                scale = (scale < EXCAVATOR_CLOSURE_RT_DAMPING_SCALE_MAX) ? scale : EXCAVATOR_CLOSURE_RT_DAMPING_SCALE_MAX;
            }
        }
    }
    if (!have_best) {
        /* the weighted error overflows, or no seed the mechanism can take: q_out holds the
         * clamped seed */
        if (overflow) {
            status = EXCAVATOR_CLOSURE_RT_ERR_NONFINITE;
        } else {
            status = EXCAVATOR_CLOSURE_RT_ERR_NO_CLOSURE;
        }
        excavator_closure_rt_report_error(report, status);
        return status;
    }
    if (converged) {
        best = q;
        excavator_closure_rt_copy(vc, best_vc, c->nvc + c->nmode);
        excavator_closure_rt_copy(residuals, best_residuals, 3);
    } else if (best_is_q) {
        best = q;
    } else {
        /* best is the best state already */
    }
    for (i = 0; i < c->n; ++i) {
        q_out[c->index[i]] = best[i];
    }
    /* an IK's closure state holds no slopes: the next tracked solve finds them */
    excavator_closure_rt_record(c, best, best_vc, false, track);
    if (converged) {
        status = EXCAVATOR_CLOSURE_RT_OK;
    } else {
        status = EXCAVATOR_CLOSURE_RT_ERR_NOT_CONVERGED;
    }
    report->status = status;
    report->iterations = iterations;
    report->restarts = restarts;
    report->position_error = best_residuals[0];
    report->orientation_error = best_residuals[1];
    report->active_limits = 0UL;
    for (i = 0; (i < c->nq) && (i < 32); ++i) {
        if ((q_out[i] <= c->q_lower[i]) || (q_out[i] >= c->q_upper[i])) {
            report->active_limits |= 1UL << (unsigned int)i;
        }
    }
    return status;
}
