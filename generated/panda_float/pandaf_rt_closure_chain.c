/* Part of the C runtime of tripgen 0.1.0, copied for pandaf.h with its prefix. Do not edit. */
/* pandaf_rt_closure_chain.c: the closures of a closed chain -- each closure group solved at the
 * chain's coordinates (pandaf_rt_closure.c) from the caller's warm state or the generation state, or
 * continued from the tracking state where the tracked solve can tell (pandaf_rt_track_solve); the
 * tracked FK's shortcut (pandaf_rt_chain_predicted_fk); and the record of the solved state in the
 * tracking state. C only: a tracked answer is the untracked one, which they are checked against. */
#include <math.h>

#include "pandaf_rt_closure_internal.h"

#define PANDAF_RT_CHAIN_G (PANDAF_RT_MAX_CHAIN_EQUATIONS > 0 ? PANDAF_RT_MAX_CHAIN_EQUATIONS : 1)

/* true if x, where the residual is g and the signature 'signature', closes the equation as it is:
 * |g| within the tolerance, the signature's signs those of mode, inside the limits -- where
 * Gauss-Newton from x would stop without a step, a clamp or a new sign. */
static bool pandaf_rt_accepts(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *x, const pandaf_rt_real_t *g,
                         const pandaf_rt_real_t *signature, const pandaf_rt_real_t *mode)
{
    int i;
    if (!(pandaf_rt_norm(c, g) <= c->tolerance)) {
        return false;
    }
    for (i = 0; i < c->nm; ++i) {
        if (pandaf_rt_sign(signature[i]) != mode[i]) {
            return false;
        }
    }
    for (i = 0; i < c->nx; ++i) {
        if (!((isfinite(x[i]) != 0) && (x[i] >= c->lower[i]) && (x[i] <= c->upper[i]))) {
            return false;
        }
    }
    return true;
}

/* The first-order prediction at fixed of the solution warm at previous whose slope d x / d fixed
 * (nx nf, column-major) is 'slope'. */
static void pandaf_rt_predict(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *warm,
                         const pandaf_rt_real_t *slope, const pandaf_rt_real_t *fixed,
                         const pandaf_rt_real_t *previous, pandaf_rt_real_t *x)
{
    int i, k;
    pandaf_rt_copy(warm, x, c->nx);
    for (k = 0; k < c->nf; ++k) {
        pandaf_rt_real_t change = fixed[k] - previous[k];
        for (i = 0; i < c->nx; ++i) {
            x[i] += slope[k * c->nx + i] * change;
        }
    }
}

/* The tracked solve: true and in out, signs and slope the solution at fixed on the branch of
 * the anchor, a solution at anchor_fixed with the signs anchor_signs and the slope anchor_slope
 * (NULL: not known, found there first); or false: then only the untracked solve knows the
 * answer.
 *
 * The assembly-mode signs do not tell the mechanism's branches apart: other solutions with the
 * same signs exist (the TriPed's gimbal tipped over), and Gauss-Newton from a start far from
 * the branch may land on one. So the answer is taken only where it follows from the anchor as a
 * continuation does: Gauss-Newton from the first-order prediction anchor + slope (fixed -
 * anchor_fixed), at most PANDAF_RT_CLOSURE_TRACK_STEPS iterations, no polishing, and where it took
 * steps, the prediction right to PANDAF_RT_CLOSURE_TRACK_ACCURACY of the move it predicted (no
 * iterate farther), and the answer's own slope pointing back to the anchor as closely (a smooth
 * branch between the two does both; a solution of another branch met by chance does not). A
 * control loop's step passes with one evaluation (the prediction closes as it is) or a Newton
 * step or two; a large jump does not -- mostly after its first step -- and costs the untracked
 * solve. *at_prediction: true where the prediction closed as it is (its slope is then kept in
 * slope). */
static bool pandaf_rt_track_solve(const pandaf_rt_closure_t *c, const pandaf_rt_real_t *fixed,
                             const pandaf_rt_real_t *anchor, const pandaf_rt_real_t *anchor_fixed,
                             const pandaf_rt_real_t *anchor_signs, const pandaf_rt_real_t *anchor_slope,
                             pandaf_rt_real_t *out, pandaf_rt_real_t *signs, pandaf_rt_real_t *slope,
                             bool *at_prediction)
{
    /* few locals: the caller's frame holds them also where it solves untracked; out, signs and
     * slope hold intermediate values (an untracked solve overwrites them after a false) */
    pandaf_rt_real_t predicted[PANDAF_RT_CX], allowed2 = PANDAF_RT_R(0.0);
    const pandaf_rt_real_t *s = anchor_slope;
    int ok = PANDAF_RT_GN_AT_WARM;
    *at_prediction = false;
    if (s == NULL) {
        /* the slope at the anchor (no iteration: the anchor is a solution, else none) */
        ok = pandaf_rt_gauss_newton(c, anchor_fixed, anchor, anchor_signs, 0, 0, PANDAF_RT_HUGE, out,
                               signs, slope, NULL);
        s = slope;
    }
    if (ok != PANDAF_RT_GN_FAILED) {
        pandaf_rt_predict(c, anchor, s, fixed, anchor_fixed, predicted);
        allowed2 = PANDAF_RT_CLOSURE_TRACK_ACCURACY * PANDAF_RT_CLOSURE_TRACK_ACCURACY *
                   pandaf_rt_distance2(predicted, anchor, c->nx);
        ok = pandaf_rt_gauss_newton(c, fixed, predicted, anchor_signs, 0, PANDAF_RT_CLOSURE_TRACK_STEPS,
                               allowed2, out, signs, slope, s);
        *at_prediction = (ok == PANDAF_RT_GN_AT_WARM);
        if ((ok == PANDAF_RT_GN_STEPPED) && !(pandaf_rt_distance2(out, predicted, c->nx) <= allowed2)) {
            ok = PANDAF_RT_GN_FAILED;
        }
    }
    if (ok == PANDAF_RT_GN_STEPPED) {
        pandaf_rt_predict(c, out, slope, anchor_fixed, fixed, predicted);   /* back to the anchor */
        if (!(pandaf_rt_distance2(predicted, anchor, c->nx) <= allowed2)) {
            ok = PANDAF_RT_GN_FAILED;
        }
    }
    return ok != PANDAF_RT_GN_FAILED;
}

/* ---- the closures of a chain ---------------------------------------------------------------- */

/* A chain's closure state (see pandaf_rt_chain_t): vc, then the signs, the slopes and a flag per
 * closure group; where closure use u keeps its signs, its slope and its flag. */
static int pandaf_rt_signs_at(const pandaf_rt_chain_t *c, const pandaf_rt_closure_use_t *use)
{
    return c->nvc + use->mode_start;
}

static int pandaf_rt_slope_at(const pandaf_rt_chain_t *c, const pandaf_rt_closure_use_t *use)
{
    return c->nvc + c->nmode + use->slope_start;
}

static int pandaf_rt_flag_at(const pandaf_rt_chain_t *c, int u)
{
    return c->nvc + c->nmode + c->nslope + u;
}

/* The chain's closure state (vc, then the signs) at its coordinates q: from the closure state
 * vc_warm, the solution at q_previous (chain-local vectors); each group instead from the
 * tracking state where that has it (pandaf_rt_track_solve) and else, or where the tracked solve
 * cannot tell, as without either: from the generation state -- so a tracked answer is the
 * untracked one. */
int pandaf_rt_chain_closures(const pandaf_rt_chain_t *c, const pandaf_rt_real_t *q,
                        const pandaf_rt_real_t *vc_warm, const pandaf_rt_real_t *q_previous,
                        const pandaf_rt_track_t *track, pandaf_rt_real_t *vc)
{
    int u, i;
    for (u = 0; u < c->n_closures; ++u) {
        const pandaf_rt_closure_use_t *use = &c->closures[u];
        const pandaf_rt_closure_t *side = use->virtual_side;
        pandaf_rt_real_t a[PANDAF_RT_VC + PANDAF_RT_N], previous[PANDAF_RT_VC + PANDAF_RT_N];
        const pandaf_rt_real_t *warm, *warm_signs = NULL;
        bool solved = false, at_prediction = false;
        int state = PANDAF_RT_TRACK_UNSOLVED;
        for (i = 0; i < side->nf; ++i) {
            a[i] = q[use->a_index[i]];
        }
        if (track != NULL) {
            state = track->solved[side->group];
        }
        if ((vc_warm == NULL) && (state != PANDAF_RT_TRACK_UNSOLVED)) {
            /* stops at the tolerance: no polishing steps (a control loop pays one evaluation,
             * or a Newton step or two); the slopes go into the closure state, for the next */
            for (i = 0; i < side->nf; ++i) {
                previous[i] = track->anchor_q[c->index[use->a_index[i]]];
            }
            solved = pandaf_rt_track_solve(side, a, &track->anchor_vc[use->robot_vc_start], previous,
                                      track->mode + use->robot_mode_start,
                                      (state >= PANDAF_RT_TRACK_SLOPED)
                                          ? (track->slope + use->robot_slope_start) : NULL,
                                      vc + use->vc_start, vc + pandaf_rt_signs_at(c, use),
                                      vc + pandaf_rt_slope_at(c, use), &at_prediction);
            /* whether predictions close: a solve at the anchor itself does not tell */
            if (solved && pandaf_rt_same(a, previous, side->nf)) {
                at_prediction = (state == PANDAF_RT_TRACK_PREDICTED);
            }
        }
        if (vc_warm != NULL) {
            warm = vc_warm + use->vc_start;
            warm_signs = vc_warm + pandaf_rt_signs_at(c, use);
            for (i = 0; i < side->nf; ++i) {
                previous[i] = q_previous[use->a_index[i]];
            }
        } else {
            warm = c->initial_vc + use->vc_start;
            for (i = 0; i < side->nf; ++i) {
                previous[i] = c->initial_q[use->a_index[i]];
            }
        }
        /* with a track the slopes go into the closure state, for the next tracked solve */
        if (!solved && (pandaf_rt_solve(side, a, warm, warm_signs, previous, PANDAF_RT_CLOSURE_POLISH,
                                   vc + use->vc_start, vc + pandaf_rt_signs_at(c, use),
                                   (track != NULL) ? (vc + pandaf_rt_slope_at(c, use)) : NULL) !=
                        PANDAF_RT_OK)) {
            return PANDAF_RT_ERR_NO_CLOSURE;
        }
        if (track != NULL) {
            vc[pandaf_rt_flag_at(c, u)] = at_prediction ? PANDAF_RT_R(1.0) : PANDAF_RT_R(0.0);
        }
    }
    return PANDAF_RT_OK;
}

/* The tracked FK's shortcut. A closed chain's fk_closing kernel returns, after the pose, each
 * closure group's residual and signature at (q, vc). Where the track holds every group with its
 * slope, and its last solve closed at its prediction (so this one likely does too; where
 * predictions need a Newton step, as at double's tolerance, the shortcut is not tried):
 * the closure state predicted from its anchors (what pandaf_rt_chain_closures would start from), the
 * pose there, and true if every group closes at its prediction as it is (pandaf_rt_accepts: what
 * pandaf_rt_chain_closures would then return, without a step); else false, and the caller solves. One
 * kernel call, sharing the trigonometry of the pose and the closures. */
bool pandaf_rt_chain_predicted_fk(const pandaf_rt_chain_t *c, pandaf_rt_eval_t fk_closing,
                             const pandaf_rt_real_t *q, const pandaf_rt_track_t *track, pandaf_rt_real_t *vc,
                             pandaf_rt_real_t pose[16])
{
    pandaf_rt_real_t g[PANDAF_RT_CHAIN_G], signature[PANDAF_RT_VC];
    const pandaf_rt_real_t *arg[2];
    pandaf_rt_real_t *res[3];
    int u, i, g_start;
    for (u = 0; u < c->n_closures; ++u) {
        const pandaf_rt_closure_use_t *use = &c->closures[u];
        const pandaf_rt_closure_t *side = use->virtual_side;
        pandaf_rt_real_t a[PANDAF_RT_CX], previous[PANDAF_RT_CX];
        if (track->solved[side->group] != PANDAF_RT_TRACK_PREDICTED) {
            return false;
        }
        for (i = 0; i < side->nf; ++i) {
            a[i] = q[use->a_index[i]];
            previous[i] = track->anchor_q[c->index[use->a_index[i]]];
        }
        pandaf_rt_predict(side, &track->anchor_vc[use->robot_vc_start],
                     track->slope + use->robot_slope_start, a, previous, vc + use->vc_start);
        pandaf_rt_copy(track->mode + use->robot_mode_start, vc + pandaf_rt_signs_at(c, use), side->nm);
        pandaf_rt_copy(track->slope + use->robot_slope_start, vc + pandaf_rt_slope_at(c, use),
                  side->nx * side->nf);
        vc[pandaf_rt_flag_at(c, u)] = PANDAF_RT_R(1.0);
    }
    arg[0] = q;
    arg[1] = vc;
    res[0] = pose;
    res[1] = g;
    res[2] = signature;
    pandaf_rt_call(fk_closing, arg, res);
    for (u = 0, g_start = 0; u < c->n_closures; ++u) {
        const pandaf_rt_closure_use_t *use = &c->closures[u];
        const pandaf_rt_closure_t *side = use->virtual_side;
        if (!pandaf_rt_accepts(side, vc + use->vc_start, g + g_start, signature + use->mode_start,
                          vc + pandaf_rt_signs_at(c, use))) {
            return false;
        }
        g_start += side->ng;
    }
    return true;
}

/* Record the chain's solved closure state in the tracking state: q, vc and the signs, and where
 * they were solved (not predicted: flag 0, or no slopes), the anchor of the next predictions. */
void pandaf_rt_chain_record(const pandaf_rt_chain_t *c, const pandaf_rt_real_t *q, const pandaf_rt_real_t *vc,
                       bool with_slopes, pandaf_rt_track_t *track)
{
    int u, i;
    if (track == NULL) {
        return;
    }
    for (u = 0; u < c->n_closures; ++u) {
        const pandaf_rt_closure_use_t *use = &c->closures[u];
        const pandaf_rt_closure_t *side = use->virtual_side;
        bool anchored = !with_slopes || (vc[pandaf_rt_flag_at(c, u)] == PANDAF_RT_R(0.0));
        for (i = 0; i < side->nf; ++i) {
            int k = c->index[use->a_index[i]];
            track->q[k] = q[use->a_index[i]];
            if (anchored) {
                track->anchor_q[k] = q[use->a_index[i]];
            }
        }
        pandaf_rt_copy(vc + use->vc_start, track->vc + use->robot_vc_start, side->nx);
        if (anchored) {
            pandaf_rt_copy(vc + use->vc_start, &track->anchor_vc[use->robot_vc_start], side->nx);
        }
        pandaf_rt_copy(vc + pandaf_rt_signs_at(c, use), track->mode + use->robot_mode_start, side->nm);
        if (with_slopes) {
            pandaf_rt_copy(vc + pandaf_rt_slope_at(c, use), track->slope + use->robot_slope_start,
                      side->nx * side->nf);
        }
        if (!with_slopes) {
            track->solved[side->group] = PANDAF_RT_TRACK_SOLVED;
        } else if (!anchored) {
            track->solved[side->group] = PANDAF_RT_TRACK_PREDICTED;
        } else {
            track->solved[side->group] = PANDAF_RT_TRACK_SLOPED;
        }
    }
}
