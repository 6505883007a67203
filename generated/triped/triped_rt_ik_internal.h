/* Part of the C runtime of tripgen 0.1.0, copied for triped.h with its prefix. Do not edit. */
/* triped_rt_ik_internal.h: internal to the FK and IK of one chain (triped_rt_fk.c, triped_rt_dls.c, triped_rt_ik.c;
 * not part of the API) -- the helpers on a chain's coordinates, closures and kernels that both
 * the FK and the IK call (static inline: gcc inlines them in each file as in one), and the one
 * declaration of each function of the damped step (triped_rt_dls.c) that the IK calls. */
#ifndef TRIPED_RT_IK_INTERNAL_H
#define TRIPED_RT_IK_INTERNAL_H

#include "triped_rt.h"

/* ---- the chain's coordinates and closures --------------------------------------------------- */

static inline void triped_rt_gather(const triped_rt_chain_t *c, const triped_rt_real_t *q, triped_rt_real_t *local)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        local[i] = q[c->index[i]];
    }
}

/* the chain's closure solve and record, where it has closures */
static inline int triped_rt_closures(const triped_rt_chain_t *c, const triped_rt_real_t *q,
                                const triped_rt_real_t *vc_warm, const triped_rt_real_t *q_previous,
                                const triped_rt_track_t *track, triped_rt_real_t *vc)
{
    return (c->solve_closures == NULL) ? TRIPED_RT_OK
                                  : c->solve_closures(c, q, vc_warm, q_previous, track, vc);
}

static inline void triped_rt_record(const triped_rt_chain_t *c, const triped_rt_real_t *q, const triped_rt_real_t *vc,
                               bool with_slopes, triped_rt_track_t *track)
{
    if (c->record != NULL) {
        c->record(c, q, vc, with_slopes, track);
    }
}

/* The status of a non-finite result at the robot's q: outside a mapping's domain, or an
 * overflow of the real type. */
static inline int triped_rt_nonfinite(const triped_rt_chain_t *c, const triped_rt_real_t *q)
{
    if ((c->mappings_defined != NULL) && !c->mappings_defined(q)) {
        return TRIPED_RT_ERR_NO_CLOSURE;
    }
    return TRIPED_RT_ERR_NONFINITE;
}

static inline void triped_rt_kernel(const triped_rt_eval_t kernel, const triped_rt_chain_t *c,
                               const triped_rt_real_t *q, const triped_rt_real_t *vc,
                               const triped_rt_real_t *target, triped_rt_real_t *out0, triped_rt_real_t *out1)
{
    const triped_rt_real_t *arg[3];
    triped_rt_real_t *res[2];
    int k = 0;
    arg[k++] = q;
    if (c->nvc > 0) {
        arg[k++] = vc;
    }
    arg[k] = target;
    res[0] = out0;
    res[1] = out1;
    triped_rt_call(kernel, arg, res);
}

/* the chain's tool, where it has one (images without tools do not link triped_rt_tool) */
static inline void triped_rt_apply_tool(const triped_rt_chain_t *c, triped_rt_real_t pose[16], triped_rt_real_t *jac)
{
    if (c->apply_tool != NULL) {
        c->apply_tool(c, pose, jac);
    }
}

/* ---- triped_rt_dls.c ----------------------------------------------------------------------------- */

void triped_rt_residuals(const triped_rt_real_t err[6], const triped_rt_real_t w[6], triped_rt_real_t res[3]);
triped_rt_real_t triped_rt_dls_step(int n, const triped_rt_real_t *q, const triped_rt_real_t err[6],
                          const triped_rt_real_t *jac, const triped_rt_real_t w[6],
                          const triped_rt_real_t *lower, const triped_rt_real_t *upper, triped_rt_real_t scale,
                          triped_rt_real_t damping_min, triped_rt_real_t *q_next);
void triped_rt_pose_error(const triped_rt_real_t pose[16], const triped_rt_real_t target[16], triped_rt_real_t err[6]);

#endif /* TRIPED_RT_IK_INTERNAL_H */
