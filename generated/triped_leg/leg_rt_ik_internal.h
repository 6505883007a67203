/* Part of the C runtime of tripgen 0.1.0, copied for leg.h with its prefix. Do not edit. */
/* leg_rt_ik_internal.h: internal to the FK and IK of one chain (leg_rt_fk.c, leg_rt_dls.c, leg_rt_ik.c;
 * not part of the API) -- the helpers on a chain's coordinates, closures and kernels that both
 * the FK and the IK call (static inline: gcc inlines them in each file as in one), and the one
 * declaration of each function of the damped step (leg_rt_dls.c) that the IK calls. */
#ifndef LEG_RT_IK_INTERNAL_H
#define LEG_RT_IK_INTERNAL_H

#include "leg_rt.h"

/* ---- the chain's coordinates and closures --------------------------------------------------- */

static inline void leg_rt_gather(const leg_rt_chain_t *c, const leg_rt_real_t *q, leg_rt_real_t *local)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        local[i] = q[c->index[i]];
    }
}

/* the chain's closure solve and record, where it has closures */
static inline int leg_rt_closures(const leg_rt_chain_t *c, const leg_rt_real_t *q,
                                const leg_rt_real_t *vc_warm, const leg_rt_real_t *q_previous,
                                const leg_rt_track_t *track, leg_rt_real_t *vc)
{
    return (c->solve_closures == NULL) ? LEG_RT_OK
                                  : c->solve_closures(c, q, vc_warm, q_previous, track, vc);
}

static inline void leg_rt_record(const leg_rt_chain_t *c, const leg_rt_real_t *q, const leg_rt_real_t *vc,
                               bool with_slopes, leg_rt_track_t *track)
{
    if (c->record != NULL) {
        c->record(c, q, vc, with_slopes, track);
    }
}

/* The status of a non-finite result at the robot's q: outside a mapping's domain, or an
 * overflow of the real type. */
static inline int leg_rt_nonfinite(const leg_rt_chain_t *c, const leg_rt_real_t *q)
{
    if ((c->mappings_defined != NULL) && !c->mappings_defined(q)) {
        return LEG_RT_ERR_NO_CLOSURE;
    }
    return LEG_RT_ERR_NONFINITE;
}

static inline void leg_rt_kernel(const leg_rt_eval_t kernel, const leg_rt_chain_t *c,
                               const leg_rt_real_t *q, const leg_rt_real_t *vc,
                               const leg_rt_real_t *target, leg_rt_real_t *out0, leg_rt_real_t *out1)
{
    const leg_rt_real_t *arg[3];
    leg_rt_real_t *res[2];
    int k = 0;
    arg[k++] = q;
    if (c->nvc > 0) {
        arg[k++] = vc;
    }
    arg[k] = target;
    res[0] = out0;
    res[1] = out1;
    leg_rt_call(kernel, arg, res);
}

/* the chain's tool, where it has one (images without tools do not link leg_rt_tool) */
static inline void leg_rt_apply_tool(const leg_rt_chain_t *c, leg_rt_real_t pose[16], leg_rt_real_t *jac)
{
    if (c->apply_tool != NULL) {
        c->apply_tool(c, pose, jac);
    }
}

/* ---- leg_rt_dls.c ----------------------------------------------------------------------------- */

void leg_rt_residuals(const leg_rt_real_t err[6], const leg_rt_real_t w[6], leg_rt_real_t res[3]);
leg_rt_real_t leg_rt_dls_step(int n, const leg_rt_real_t *q, const leg_rt_real_t err[6],
                          const leg_rt_real_t *jac, const leg_rt_real_t w[6],
                          const leg_rt_real_t *lower, const leg_rt_real_t *upper, leg_rt_real_t scale,
                          leg_rt_real_t damping_min, leg_rt_real_t *q_next);
void leg_rt_pose_error(const leg_rt_real_t pose[16], const leg_rt_real_t target[16], leg_rt_real_t err[6]);

#endif /* LEG_RT_IK_INTERNAL_H */
