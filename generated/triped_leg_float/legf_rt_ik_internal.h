/* Part of the C runtime of tripgen 0.1.0, copied for legf.h with its prefix. Do not edit. */
/* legf_rt_ik_internal.h: internal to the FK and IK of one chain (legf_rt_fk.c, legf_rt_dls.c, legf_rt_ik.c;
 * not part of the API) -- the helpers on a chain's coordinates, closures and kernels that both
 * the FK and the IK call (static inline: gcc inlines them in each file as in one), and the one
 * declaration of each function of the damped step (legf_rt_dls.c) that the IK calls. */
#ifndef LEGF_RT_IK_INTERNAL_H
#define LEGF_RT_IK_INTERNAL_H

#include "legf_rt.h"

/* ---- the chain's coordinates and closures --------------------------------------------------- */

static inline void legf_rt_gather(const legf_rt_chain_t *c, const legf_rt_real_t *q, legf_rt_real_t *local)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        local[i] = q[c->index[i]];
    }
}

/* the chain's closure solve and record, where it has closures */
static inline int legf_rt_closures(const legf_rt_chain_t *c, const legf_rt_real_t *q,
                                const legf_rt_real_t *vc_warm, const legf_rt_real_t *q_previous,
                                const legf_rt_track_t *track, legf_rt_real_t *vc)
{
    return (c->solve_closures == NULL) ? LEGF_RT_OK
                                  : c->solve_closures(c, q, vc_warm, q_previous, track, vc);
}

static inline void legf_rt_record(const legf_rt_chain_t *c, const legf_rt_real_t *q, const legf_rt_real_t *vc,
                               bool with_slopes, legf_rt_track_t *track)
{
    if (c->record != NULL) {
        c->record(c, q, vc, with_slopes, track);
    }
}

/* The status of a non-finite result at the robot's q: outside a mapping's domain, or an
 * overflow of the real type. */
static inline int legf_rt_nonfinite(const legf_rt_chain_t *c, const legf_rt_real_t *q)
{
    if ((c->mappings_defined != NULL) && !c->mappings_defined(q)) {
        return LEGF_RT_ERR_NO_CLOSURE;
    }
    return LEGF_RT_ERR_NONFINITE;
}

static inline void legf_rt_kernel(const legf_rt_eval_t kernel, const legf_rt_chain_t *c,
                               const legf_rt_real_t *q, const legf_rt_real_t *vc,
                               const legf_rt_real_t *target, legf_rt_real_t *out0, legf_rt_real_t *out1)
{
    const legf_rt_real_t *arg[3];
    legf_rt_real_t *res[2];
    int k = 0;
    arg[k++] = q;
    if (c->nvc > 0) {
        arg[k++] = vc;
    }
    arg[k] = target;
    res[0] = out0;
    res[1] = out1;
    legf_rt_call(kernel, arg, res);
}

/* the chain's tool, where it has one (images without tools do not link legf_rt_tool) */
static inline void legf_rt_apply_tool(const legf_rt_chain_t *c, legf_rt_real_t pose[16], legf_rt_real_t *jac)
{
    if (c->apply_tool != NULL) {
        c->apply_tool(c, pose, jac);
    }
}

/* ---- legf_rt_dls.c ----------------------------------------------------------------------------- */

void legf_rt_residuals(const legf_rt_real_t err[6], const legf_rt_real_t w[6], legf_rt_real_t res[3]);
legf_rt_real_t legf_rt_dls_step(int n, const legf_rt_real_t *q, const legf_rt_real_t err[6],
                          const legf_rt_real_t *jac, const legf_rt_real_t w[6],
                          const legf_rt_real_t *lower, const legf_rt_real_t *upper, legf_rt_real_t scale,
                          legf_rt_real_t damping_min, legf_rt_real_t *q_next);
void legf_rt_pose_error(const legf_rt_real_t pose[16], const legf_rt_real_t target[16], legf_rt_real_t err[6]);

#endif /* LEGF_RT_IK_INTERNAL_H */
