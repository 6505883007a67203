/* tgrt_ik.c: the damped Newton IK of one chain -- one step (tgrt_ik_step), the polish of a given
 * state towards a target (tgrt_polish: the closed-form IK's check and polish) and the solve
 * (tgrt_ik): from the clamped seed, then from deterministic restart seeds (Halton points of the
 * limits box), iterations of the step of tgrt_dls.c until the tolerances are reached or the
 * weighted error stalls. A step is taken only where it lowers the weighted error, and the
 * damping's scale then falls, else it rises and the step is tried again from the same state
 * (Levenberg-Marquardt); an attempt also ends where by the step's linear model the error would
 * not fall (a stationary point). On a closed chain each step's closures are solved again, the
 * step halved until the mechanism closes; the best state over all attempts is returned.
 * tripgen.solvers.newton runs the same loop in Python. */
#include <math.h>

#include "tgrt_ik_internal.h"

#define TGRT_PI TGRT_R(3.14159265358979323846)

/* ---- the step ------------------------------------------------------------------------------- */

static void tgrt_project(const tgrt_chain_t *c, const tgrt_ik_kernels_t *kernels, tgrt_real_t *q)
{
    tgrt_real_t projected[TGRT_N];
    const tgrt_real_t *arg[1];
    tgrt_real_t *res[1];
    if (kernels->project == NULL) {
        return;
    }
    arg[0] = q;
    res[0] = projected;
    tgrt_call(kernels->project, arg, res);
    tgrt_copy(projected, q, c->n);
}

/* The damping scale's start and floor: on a chain with closures never below Sugihara's (1), where a
 * longer step costs its closures' solve more than it saves in steps. */
static tgrt_real_t tgrt_scale_floor(const tgrt_chain_t *c)
{
    return (c->nvc > 0) ? TGRT_DAMPING_SCALE_CLOSED : TGRT_DAMPING_SCALE_MIN;
}

static tgrt_real_t tgrt_scale_start(const tgrt_chain_t *c)
{
    return (c->nvc > 0) ? TGRT_DAMPING_SCALE_CLOSED : TGRT_DAMPING_SCALE_START;
}

/* The chain's limits (local). */
static void tgrt_limits(const tgrt_chain_t *c, tgrt_real_t *lower, tgrt_real_t *upper)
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
static void tgrt_terms(const tgrt_chain_t *c, const tgrt_ik_kernels_t *kernels, const tgrt_real_t *q,
                       const tgrt_real_t *vc, const tgrt_real_t target[16], const tgrt_real_t w[6],
                       tgrt_real_t err[6], tgrt_real_t *jac, tgrt_real_t residuals[3])
{
    tgrt_real_t pose[16];
    tgrt_kernel(kernels->jacobian, c, q, vc, NULL, jac, pose);
    tgrt_apply_tool(c, pose, jac);
    if (w[3] > TGRT_R(0.0) || w[4] > TGRT_R(0.0) || w[5] > TGRT_R(0.0)) {
        tgrt_pose_error(pose, target, err);
    } else {
        int r;
        for (r = 0; r < 3; ++r) {
            err[r] = target[12 + r] - pose[12 + r];
            err[3 + r] = TGRT_R(0.0);
        }
    }
    tgrt_residuals(err, w, residuals);
}

static int tgrt_ik_inputs(const tgrt_real_t *target, const tgrt_real_t *q, int nq,
                          tgrt_ik_settings_t *s)
{
    int status;
    if (!tgrt_all_finite(target, 16) || !tgrt_all_finite(q, nq)) {
        return TGRT_ERR_NONFINITE;
    }
    status = tgrt_ik_check(s);
    if (status != TGRT_OK) {
        return status;
    }
    return tgrt_is_rigid(target) ? TGRT_OK : TGRT_ERR_NOT_RIGID;
}

int tgrt_ik_step(const tgrt_chain_t *c, const tgrt_ik_kernels_t *kernels, const tgrt_real_t *q,
                 const tgrt_real_t target[16],
                 const tgrt_ik_settings_t *settings, tgrt_real_t *q_next,
                 tgrt_real_t residuals[3])
{
    tgrt_ik_settings_t s;
    tgrt_real_t local[TGRT_N], next[TGRT_N], lower[TGRT_N], upper[TGRT_N], vc[TGRT_VC];
    tgrt_real_t t[16], res[3];
    int i, status;
    if ((q == NULL) || (target == NULL) || (q_next == NULL) || (residuals == NULL)) {
        return TGRT_ERR_NULL;
    }
    s = *settings;
    status = tgrt_ik_inputs(target, q, c->nq, &s);
    if (status != TGRT_OK) {
        return status;
    }
    tgrt_copy(target, t, 16);   /* the outputs may alias the inputs */
    tgrt_gather(c, q, local);
    tgrt_limits(c, lower, upper);
    if (tgrt_closures(c, local, NULL, NULL, NULL, vc) != TGRT_OK) {
        return TGRT_ERR_NO_CLOSURE;
    }
    {
        tgrt_real_t err[6], jac[6 * TGRT_N];
        tgrt_terms(c, kernels, local, vc, t, s.weights, err, jac, res);
        (void)tgrt_dls_step(c->n, local, err, jac, s.weights, lower, upper, tgrt_scale_start(c),
                            s.damping, next);
    }
    tgrt_project(c, kernels, next);
    if (!tgrt_all_finite(res, 3) || !tgrt_all_finite(next, c->n)) {
        return tgrt_nonfinite(c, q);   /* outside a mapping's domain, or an overflow */
    }
    for (i = 0; i < c->nq; ++i) {
        q_next[i] = q[i];
    }
    for (i = 0; i < c->n; ++i) {
        q_next[c->index[i]] = next[i];
    }
    tgrt_copy(res, residuals, 3);
    return TGRT_OK;
}

/* (position error, orientation error) of pose from target over the axes of weight */
static void tgrt_pose_residuals(const tgrt_real_t pose[16], const tgrt_real_t target[16],
                                const tgrt_real_t w[6], tgrt_real_t res[3])
{
    tgrt_real_t err[6];
    tgrt_pose_error(pose, target, err);
    tgrt_residuals(err, w, res);
}

bool tgrt_polish(const tgrt_chain_t *c, const tgrt_ik_kernels_t *kernels, tgrt_eval_t fk,
                 const tgrt_real_t target[16], const tgrt_ik_settings_t *settings, int max_steps,
                 int held, tgrt_real_t *q, tgrt_real_t residuals[2])
{
    tgrt_real_t local[TGRT_N], next[TGRT_N], lower[TGRT_N], upper[TGRT_N], vc[TGRT_VC];
    tgrt_real_t err[6], jac[6 * TGRT_N], res[3], pose[16];
    int i, step;
    bool reached;
    tgrt_gather(c, q, local);
    vc[0] = TGRT_R(0.0);
    /* first the check alone (the FK kernel): a closed-form solution mostly needs no step */
    tgrt_kernel(fk, c, local, vc, NULL, pose, NULL);
    tgrt_apply_tool(c, pose, NULL);
    tgrt_pose_residuals(pose, target, settings->weights, res);
    reached = tgrt_all_finite(res, 2) && (res[0] <= settings->tolerance_position) &&
              (res[1] <= settings->tolerance_orientation);
    tgrt_limits(c, lower, upper);
    for (step = 0; !reached && (step < max_steps); ++step) {
        tgrt_terms(c, kernels, local, vc, target, settings->weights, err, jac, res);
        for (i = 0; i < c->n; ++i) {
            if (c->index[i] == held) {
                int r;
                for (r = 0; r < 6; ++r) {
                    jac[(6 * i) + r] = TGRT_R(0.0);   /* its column: it takes no step */
                }
            }
        }
        (void)tgrt_dls_step(c->n, local, err, jac, settings->weights, lower, upper, TGRT_R(1.0),
                            settings->damping, next);
        tgrt_project(c, kernels, next);
        tgrt_copy(next, local, c->n);
        tgrt_kernel(fk, c, local, vc, NULL, pose, NULL);
        tgrt_apply_tool(c, pose, NULL);
        tgrt_pose_residuals(pose, target, settings->weights, res);
        reached = tgrt_all_finite(res, 2) && (res[0] <= settings->tolerance_position) &&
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

static void tgrt_report_error(tgrt_ik_report_t *report, int status)
{
    report->status = status;
    report->iterations = 0;
    report->restarts = 0;
    report->position_error = TGRT_HUGE;
    report->orientation_error = TGRT_HUGE;
    report->active_limits = 0UL;
}

/* Restart seed 'attempt' (>= 1): the Halton point of the limits box, [-pi, pi] where a bound is
 * missing or beyond TGRT_SAMPLING_BOUND (as tripgen.solvers.targets.sampling_box). */
static void tgrt_restart_seed(int n, int attempt, const tgrt_real_t *lower,
                              const tgrt_real_t *upper, tgrt_real_t *q)
{
    int i;
    for (i = 0; i < n; ++i) {
        tgrt_real_t lo = tgrt_abs(lower[i]) <= TGRT_SAMPLING_BOUND ? lower[i] : -TGRT_PI;
        tgrt_real_t hi = tgrt_abs(upper[i]) <= TGRT_SAMPLING_BOUND ? upper[i] : TGRT_PI;
        lo = lo > lower[i] ? lo : lower[i];
        lo = lo < upper[i] ? lo : upper[i];
        hi = hi < upper[i] ? hi : upper[i];
        hi = hi > lo ? hi : lo;
        q[i] = lo + tgrt_halton(attempt, i) * (hi - lo);
    }
}

int tgrt_ik(const tgrt_chain_t *c, const tgrt_ik_kernels_t *kernels, const tgrt_real_t target[16],
            const tgrt_real_t *q_seed,
            const tgrt_ik_settings_t *settings, tgrt_track_t *track, tgrt_real_t *q_out,
            tgrt_ik_report_t *report)
{
    tgrt_ik_settings_t o;
    tgrt_real_t state[3][TGRT_N], lower[TGRT_N], upper[TGRT_N];
    /* the current, next and best states rotate through three buffers instead of being copied */
    tgrt_real_t *q = state[0], *next = state[1], *best = state[2], *spare;
    /* the pose error and Jacobian at q and at the trial state: two buffers, swapped */
    tgrt_real_t err_of[2][6], jac_of[2][6 * TGRT_N];
    tgrt_real_t *err = err_of[0], *jac = jac_of[0], *trial_err = err_of[1];
    tgrt_real_t *trial_jac = jac_of[1], *swap;
    tgrt_real_t residuals[3], trial[3], best_residuals[3], stall_best, t[16], scale, remaining;
    const tgrt_real_t scale_floor = tgrt_scale_floor(c);
    tgrt_real_t vc[TGRT_VC], vc_next[TGRT_VC], best_vc[TGRT_VC];
    int i, attempt, iteration, status, stall_count, iterations = 0, restarts = 0, halving;
    bool have_best = false, best_is_q = false, converged = false, overflow = false, closed;
    if ((target == NULL) || (q_seed == NULL) || (q_out == NULL)) {
        tgrt_report_error(report, TGRT_ERR_NULL);
        return TGRT_ERR_NULL;
    }
    o = *settings;
    status = tgrt_ik_inputs(target, q_seed, c->nq, &o);
    if (status != TGRT_OK) {
        tgrt_report_error(report, status);
        return status;
    }
    tgrt_copy(target, t, 16);   /* q_out may alias target */
    for (i = 0; i < c->nq; ++i) {
        tgrt_real_t x = q_seed[i], lo = c->q_lower[i], hi = c->q_upper[i];
        q_out[i] = x < lo ? lo : (x > hi ? hi : x);
    }
    tgrt_gather(c, q_out, q);
    tgrt_limits(c, lower, upper);
    best_residuals[0] = best_residuals[1] = best_residuals[2] = TGRT_HUGE;
    residuals[0] = residuals[1] = residuals[2] = TGRT_HUGE;
    for (attempt = 0; (attempt <= o.max_restarts) && !converged; ++attempt) {
        if (attempt > 0) {
            ++restarts;
            if (best_is_q) {   /* keep the best state: the seed goes into another buffer */
                spare = best;
                best = q;
                q = spare;
                best_is_q = false;
            }
            tgrt_restart_seed(c->n, attempt, lower, upper, q);
        }
        tgrt_project(c, kernels, q);
        /* the first attempt starts from the tracking state where there is one */
        if (tgrt_closures(c, q, NULL, NULL, (attempt == 0) ? track : NULL, vc) != TGRT_OK) {
            continue;
        }
        tgrt_terms(c, kernels, q, vc, t, o.weights, err, jac, residuals);
        if (isfinite(residuals[2]) == 0) {
            /* an overflow if the mechanism takes q, else outside a mapping's domain */
            if (!overflow) {
                tgrt_real_t full[TGRT_NQ];
                tgrt_copy(q_out, full, c->nq);
                for (i = 0; i < c->n; ++i) {
                    full[c->index[i]] = q[i];
                }
                overflow = (tgrt_nonfinite(c, full) == TGRT_ERR_NONFINITE);
            }
            continue;
        }
        scale = tgrt_scale_start(c);
        stall_best = residuals[2];
        stall_count = 0;
        for (iteration = 0; iteration <= o.max_iterations; ++iteration) {
            /* q is the attempt's best state so far: the best of all where it is better */
            if (!have_best || (residuals[2] < best_residuals[2])) {
                have_best = true;
                best_is_q = true;
                tgrt_copy(vc, best_vc, c->nvc + c->nmode);
                tgrt_copy(residuals, best_residuals, 3);
            }
            if ((residuals[0] <= o.tolerance_position) &&
                (residuals[1] <= o.tolerance_orientation)) {
                converged = true;
                break;
            }
            /* the attempt stalls where the weighted error has not fallen by the stall ratio in
             * stall_iterations steps, taken or not */
            if (iteration > 0) {
                if (residuals[2] < (TGRT_R(1.0) - o.stall_ratio) * stall_best) {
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
            remaining = tgrt_dls_step(c->n, q, err, jac, o.weights, lower, upper, scale, o.damping,
                                      next);
            if ((iteration > 0) &&
                (remaining > (TGRT_R(1.0) - o.stall_ratio) * (TGRT_R(1.0) - o.stall_ratio))) {
                break;
            }
            ++iterations;
            tgrt_project(c, kernels, next);
            closed = true;
            if (c->nvc > 0) {
                /* the mechanism must close at the new state: halve the step until it does */
                closed = false;
                for (halving = 0; halving <= o.max_halvings; ++halving) {
                    if (tgrt_closures(c, next, vc, q, NULL, vc_next) == TGRT_OK) {
                        closed = true;
                        break;
                    }
                    for (i = 0; i < c->n; ++i) {
                        next[i] = TGRT_R(0.5) * (q[i] + next[i]);
                    }
                }
                if (!closed) {
                    break;
                }
            }
            tgrt_terms(c, kernels, next, (c->nvc > 0) ? vc_next : vc, t, o.weights, trial_err,
                       trial_jac, trial);
            if (isfinite(trial[2]) && (trial[2] < residuals[2])) {
                tgrt_copy(trial, residuals, 3);
                if (c->nvc > 0) {
                    tgrt_copy(vc_next, vc, c->nvc + c->nmode);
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
                scale = scale * TGRT_DAMPING_SCALE_DOWN;
                scale = (scale > scale_floor) ? scale : scale_floor;
            } else {
                scale = scale * TGRT_DAMPING_SCALE_UP;
                scale = (scale < TGRT_DAMPING_SCALE_MAX) ? scale : TGRT_DAMPING_SCALE_MAX;
            }
        }
    }
    if (!have_best) {
        /* the weighted error overflows, or no seed the mechanism can take: q_out holds the
         * clamped seed */
        if (overflow) {
            status = TGRT_ERR_NONFINITE;
        } else {
            status = TGRT_ERR_NO_CLOSURE;
        }
        tgrt_report_error(report, status);
        return status;
    }
    if (converged) {
        best = q;
        tgrt_copy(vc, best_vc, c->nvc + c->nmode);
        tgrt_copy(residuals, best_residuals, 3);
    } else if (best_is_q) {
        best = q;
    } else {
        /* best is the best state already */
    }
    for (i = 0; i < c->n; ++i) {
        q_out[c->index[i]] = best[i];
    }
    /* an IK's closure state holds no slopes: the next tracked solve finds them */
    tgrt_record(c, best, best_vc, false, track);
    if (converged) {
        status = TGRT_OK;
    } else {
        status = TGRT_ERR_NOT_CONVERGED;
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
