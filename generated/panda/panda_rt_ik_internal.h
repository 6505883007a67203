/* Part of the C runtime of tripgen 0.1.0, copied for panda.h with its prefix. Do not edit. */
/* panda_rt_ik_internal.h: internal to the FK and IK of one chain (panda_rt_fk.c, panda_rt_dls.c, panda_rt_ik.c;
 * not part of the API) -- the helpers on a chain's coordinates, closures and kernels that both
 * the FK and the IK call (static inline: gcc inlines them in each file as in one), and the one
 * declaration of each function of the damped step (panda_rt_dls.c) that the IK calls. */
#ifndef PANDA_RT_IK_INTERNAL_H
#define PANDA_RT_IK_INTERNAL_H

#include "panda_rt.h"

/* ---- the chain's coordinates and closures --------------------------------------------------- */

static inline void panda_rt_gather(const panda_rt_chain_t *c, const panda_rt_real_t *q, panda_rt_real_t *local)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        local[i] = q[c->index[i]];
    }
}

/* the chain's closure solve and record, where it has closures */
static inline int panda_rt_closures(const panda_rt_chain_t *c, const panda_rt_real_t *q,
                                const panda_rt_real_t *vc_warm, const panda_rt_real_t *q_previous,
                                const panda_rt_track_t *track, panda_rt_real_t *vc)
{
    return (c->solve_closures == NULL) ? PANDA_RT_OK
                                  : c->solve_closures(c, q, vc_warm, q_previous, track, vc);
}

static inline void panda_rt_record(const panda_rt_chain_t *c, const panda_rt_real_t *q, const panda_rt_real_t *vc,
                               bool with_slopes, panda_rt_track_t *track)
{
    if (c->record != NULL) {
        c->record(c, q, vc, with_slopes, track);
    }
}

/* The status of a non-finite result at the robot's q: outside a mapping's domain, or an
 * overflow of the real type. */
static inline int panda_rt_nonfinite(const panda_rt_chain_t *c, const panda_rt_real_t *q)
{
    if ((c->mappings_defined != NULL) && !c->mappings_defined(q)) {
        return PANDA_RT_ERR_NO_CLOSURE;
    }
    return PANDA_RT_ERR_NONFINITE;
}

static inline void panda_rt_kernel(const panda_rt_eval_t kernel, const panda_rt_chain_t *c,
                               const panda_rt_real_t *q, const panda_rt_real_t *vc,
                               const panda_rt_real_t *target, panda_rt_real_t *out0, panda_rt_real_t *out1)
{
    const panda_rt_real_t *arg[3];
    panda_rt_real_t *res[2];
    int k = 0;
    arg[k++] = q;
    if (c->nvc > 0) {
        arg[k++] = vc;
    }
    arg[k] = target;
    res[0] = out0;
    res[1] = out1;
    panda_rt_call(kernel, arg, res);
}

/* the chain's tool, where it has one (images without tools do not link panda_rt_tool) */
static inline void panda_rt_apply_tool(const panda_rt_chain_t *c, panda_rt_real_t pose[16], panda_rt_real_t *jac)
{
    if (c->apply_tool != NULL) {
        c->apply_tool(c, pose, jac);
    }
}

/* ---- panda_rt_dls.c ----------------------------------------------------------------------------- */

void panda_rt_residuals(const panda_rt_real_t err[6], const panda_rt_real_t w[6], panda_rt_real_t res[3]);
panda_rt_real_t panda_rt_dls_step(int n, const panda_rt_real_t *q, const panda_rt_real_t err[6],
                          const panda_rt_real_t *jac, const panda_rt_real_t w[6],
                          const panda_rt_real_t *lower, const panda_rt_real_t *upper, panda_rt_real_t scale,
                          panda_rt_real_t damping_min, panda_rt_real_t *q_next);
void panda_rt_pose_error(const panda_rt_real_t pose[16], const panda_rt_real_t target[16], panda_rt_real_t err[6]);

#endif /* PANDA_RT_IK_INTERNAL_H */
