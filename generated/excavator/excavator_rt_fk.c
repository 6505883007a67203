/* Part of the C runtime of tripgen 0.1.0, copied for excavator.h with its prefix. Do not edit. */
/* excavator_rt_fk.c: forward kinematics and Jacobians of one chain at the robot's q -- the kernels on
 * its own coordinates (and, on a closed chain, its closure coordinates, solved first), the result
 * checked for overflow and scattered into the robot's q (a Jacobian 6 x nq, or compact 6 x n);
 * the tracked FK, which first tries the closures predicted from the track (excavator_rt_track_fk); and
 * the tool of an end effector that shares another one's kernels (excavator_rt_tool). */
#include <math.h>

#include "excavator_rt_ik_internal.h"

/* pose = pose tool; the Jacobian's linear rows, velocities of the kernels' origin o, become
 * those of the end effector's origin p = o + R t: v + w x (R t). */
void excavator_rt_tool(const excavator_rt_chain_t *c, excavator_rt_real_t pose[16], excavator_rt_real_t *jac)
{
    const excavator_rt_real_t *t = c->tool;
    excavator_rt_real_t rotated[12], lever[3];
    int i, j, k;
    for (j = 0; j < 4; ++j) {   /* R times the columns of tool's upper 3 x 4 */
        for (i = 0; i < 3; ++i) {
            excavator_rt_real_t s = EXCAVATOR_RT_R(0.0);
            for (k = 0; k < 3; ++k) {
                s += pose[4 * k + i] * t[4 * j + k];
            }
            rotated[3 * j + i] = s;
        }
    }
    for (i = 0; i < 3; ++i) {
        lever[i] = rotated[9 + i];
        for (j = 0; j < 3; ++j) {
            pose[4 * j + i] = rotated[3 * j + i];
        }
        pose[12 + i] += lever[i];
    }
    if (jac == NULL) {
        return;
    }
    for (k = 0; k < c->n; ++k) {
        excavator_rt_real_t *v = jac + 6 * k, *w = v + 3;
        v[0] += w[1] * lever[2] - w[2] * lever[1];
        v[1] += w[2] * lever[0] - w[0] * lever[2];
        v[2] += w[0] * lever[1] - w[1] * lever[0];
    }
}

/* excavator_rt_chain_predicted_fk, or NULL */
typedef bool (*excavator_rt_shortcut_t)(const excavator_rt_chain_t *c, excavator_rt_eval_t fk, const excavator_rt_real_t *q,
                               const excavator_rt_track_t *track, excavator_rt_real_t *vc, excavator_rt_real_t pose[16]);

/* excavator_rt_fk, first by the shortcut with its kernel where one is given (a reference to it links
 * it: the plain FK does not) */
static int excavator_rt_fk_by(const excavator_rt_chain_t *c, excavator_rt_eval_t fk, excavator_rt_shortcut_t shortcut,
                      excavator_rt_eval_t shortcut_kernel, const excavator_rt_real_t *q, excavator_rt_track_t *track,
                      excavator_rt_real_t pose[16])
{
    /* where NaN may be anywhere (check_all), the status is decided on q before pose (maybe q)
     * is written; else the kernel writes pose itself (after an error status it holds no
     * result: a shortcut that missed, a translation that overflowed) */
    excavator_rt_real_t local[EXCAVATOR_RT_N], vc[EXCAVATOR_RT_VC], out[16];
    excavator_rt_real_t *result = c->check_all ? out : pose;
    if ((q == NULL) || (pose == NULL)) {
        return EXCAVATOR_RT_ERR_NULL;
    }
    if (!excavator_rt_all_finite(q, c->nq)) {
        return EXCAVATOR_RT_ERR_NONFINITE;
    }
    excavator_rt_gather(c, q, local);   /* the kernel reads local only: pose may alias q */
    if ((shortcut == NULL) || !shortcut(c, shortcut_kernel, local, track, vc, result)) {
        if (excavator_rt_closures(c, local, NULL, NULL, track, vc) != EXCAVATOR_RT_OK) {
            return EXCAVATOR_RT_ERR_NO_CLOSURE;
        }
        excavator_rt_kernel(fk, c, local, vc, NULL, result, NULL);
    }
    excavator_rt_apply_tool(c, result, NULL);
    if (!c->check_all) {
        /* a product of rotations about axes is finite: only the translation can overflow */
        if (!excavator_rt_all_finite(result + 12, 3)) {
            return EXCAVATOR_RT_ERR_NONFINITE;
        }
    } else if (!excavator_rt_all_finite(out, 16)) {
        return excavator_rt_nonfinite(c, q);
    } else {
        /* every entry finite */
    }
    if (result == out) {
        excavator_rt_copy(out, pose, 16);
    }
    excavator_rt_record(c, local, vc, true, track);
    return EXCAVATOR_RT_OK;
}

int excavator_rt_fk(const excavator_rt_chain_t *c, excavator_rt_eval_t fk, const excavator_rt_real_t *q, excavator_rt_track_t *track,
            excavator_rt_real_t pose[16])
{
    return excavator_rt_fk_by(c, fk, NULL, NULL, q, track, pose);
}

int excavator_rt_track_fk(const excavator_rt_chain_t *c, excavator_rt_eval_t fk, excavator_rt_eval_t fk_closing,
                  const excavator_rt_real_t *q, excavator_rt_track_t *track, excavator_rt_real_t pose[16])
{
    if (track == NULL) {
        return EXCAVATOR_RT_ERR_NULL;
    }
    return excavator_rt_fk_by(c, fk, excavator_rt_chain_predicted_fk, fk_closing, q, track, pose);
}

/* The Jacobian of a chain: 6 x nq (zero columns for coordinates that do not move it), or with
 * compact 6 x n, the chain's own columns in the order of its index. */
static int excavator_rt_jacobian_of(const excavator_rt_chain_t *c, excavator_rt_eval_t jacobian, const excavator_rt_real_t *q,
                            excavator_rt_track_t *track, bool compact, excavator_rt_real_t *jac)
{
    excavator_rt_real_t local[EXCAVATOR_RT_N], vc[EXCAVATOR_RT_VC], scattered[6 * EXCAVATOR_RT_N], pose[16];
    /* straight into jac where the columns are all of q and a failure cannot need q after */
    excavator_rt_real_t *out = (c->contiguous && !c->check_all && !compact) ? jac : scattered;
    int i, r;
    bool finite = true;
    if ((q == NULL) || (jac == NULL)) {
        return EXCAVATOR_RT_ERR_NULL;
    }
    if (!excavator_rt_all_finite(q, c->nq)) {
        return EXCAVATOR_RT_ERR_NONFINITE;
    }
    excavator_rt_gather(c, q, local);   /* the kernel reads local only: jac may alias q */
    if (excavator_rt_closures(c, local, NULL, NULL, track, vc) != EXCAVATOR_RT_OK) {
        return EXCAVATOR_RT_ERR_NO_CLOSURE;
    }
    excavator_rt_kernel(jacobian, c, local, vc, NULL, out, (c->apply_tool != NULL) ? pose : NULL);
    excavator_rt_apply_tool(c, pose, out);
    /* on an open chain without check_all the angular rows are unit axes and only the linear
     * rows can overflow; a closure's rows hold d vc / d q, which may not be finite */
    for (i = 0; (i < c->n) && finite; ++i) {
        finite = excavator_rt_all_finite(out + 6 * i, (c->check_all || (c->nvc > 0)) ? 6 : 3);
    }
    if (!finite) {
        return excavator_rt_nonfinite(c, q);
    }
    excavator_rt_record(c, local, vc, true, track);
    if (out == jac) {
        return EXCAVATOR_RT_OK;
    }
    if (c->contiguous || compact) {
        excavator_rt_copy(out, jac, 6 * c->n);
    } else {
        for (i = 0; i < 6 * c->nq; ++i) {
            jac[i] = EXCAVATOR_RT_R(0.0);
        }
        for (i = 0; i < c->n; ++i) {
            for (r = 0; r < 6; ++r) {
                jac[6 * c->index[i] + r] = scattered[6 * i + r];
            }
        }
    }
    return EXCAVATOR_RT_OK;
}

int excavator_rt_jacobian(const excavator_rt_chain_t *c, excavator_rt_eval_t jacobian, const excavator_rt_real_t *q,
                  excavator_rt_track_t *track, excavator_rt_real_t *jac)
{
    return excavator_rt_jacobian_of(c, jacobian, q, track, false, jac);
}

int excavator_rt_jacobian_compact(const excavator_rt_chain_t *c, excavator_rt_eval_t jacobian, const excavator_rt_real_t *q,
                          excavator_rt_real_t *jac)
{
    return excavator_rt_jacobian_of(c, jacobian, q, NULL, true, jac);
}
