/* Part of the C runtime of tripgen 0.1.0, copied for ur5f.h with its prefix. Do not edit. */
/* ur5f_rt_ik_internal.h: internal to the FK and IK of one chain (ur5f_rt_fk.c, ur5f_rt_dls.c, ur5f_rt_ik.c;
 * not part of the API) -- the helpers on a chain's coordinates, closures and kernels that both
 * the FK and the IK call (static inline: gcc inlines them in each file as in one), and the one
 * declaration of each function of the damped step (ur5f_rt_dls.c) that the IK calls. */
#ifndef UR5F_RT_IK_INTERNAL_H
#define UR5F_RT_IK_INTERNAL_H

#include "ur5f_rt.h"

/* ---- the chain's coordinates and closures --------------------------------------------------- */

static inline void ur5f_rt_gather(const ur5f_rt_chain_t *c, const ur5f_rt_real_t *q, ur5f_rt_real_t *local)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        local[i] = q[c->index[i]];
    }
}

/* the chain's closure solve and record, where it has closures */
static inline int ur5f_rt_closures(const ur5f_rt_chain_t *c, const ur5f_rt_real_t *q,
                                const ur5f_rt_real_t *vc_warm, const ur5f_rt_real_t *q_previous,
                                const ur5f_rt_track_t *track, ur5f_rt_real_t *vc)
{
    return (c->solve_closures == NULL) ? UR5F_RT_OK
                                  : c->solve_closures(c, q, vc_warm, q_previous, track, vc);
}

static inline void ur5f_rt_record(const ur5f_rt_chain_t *c, const ur5f_rt_real_t *q, const ur5f_rt_real_t *vc,
                               bool with_slopes, ur5f_rt_track_t *track)
{
    if (c->record != NULL) {
        c->record(c, q, vc, with_slopes, track);
    }
}

/* The status of a non-finite result at the robot's q: outside a mapping's domain, or an
 * overflow of the real type. */
static inline int ur5f_rt_nonfinite(const ur5f_rt_chain_t *c, const ur5f_rt_real_t *q)
{
    if ((c->mappings_defined != NULL) && !c->mappings_defined(q)) {
        return UR5F_RT_ERR_NO_CLOSURE;
    }
    return UR5F_RT_ERR_NONFINITE;
}

static inline void ur5f_rt_kernel(const ur5f_rt_eval_t kernel, const ur5f_rt_chain_t *c,
                               const ur5f_rt_real_t *q, const ur5f_rt_real_t *vc,
                               const ur5f_rt_real_t *target, ur5f_rt_real_t *out0, ur5f_rt_real_t *out1)
{
    const ur5f_rt_real_t *arg[3];
    ur5f_rt_real_t *res[2];
    int k = 0;
    arg[k++] = q;
    if (c->nvc > 0) {
        arg[k++] = vc;
    }
    arg[k] = target;
    res[0] = out0;
    res[1] = out1;
    ur5f_rt_call(kernel, arg, res);
}

/* the chain's tool, where it has one (images without tools do not link ur5f_rt_tool) */
static inline void ur5f_rt_apply_tool(const ur5f_rt_chain_t *c, ur5f_rt_real_t pose[16], ur5f_rt_real_t *jac)
{
    if (c->apply_tool != NULL) {
        c->apply_tool(c, pose, jac);
    }
}

/* ---- ur5f_rt_dls.c ----------------------------------------------------------------------------- */

void ur5f_rt_residuals(const ur5f_rt_real_t err[6], const ur5f_rt_real_t w[6], ur5f_rt_real_t res[3]);
ur5f_rt_real_t ur5f_rt_dls_step(int n, const ur5f_rt_real_t *q, const ur5f_rt_real_t err[6],
                          const ur5f_rt_real_t *jac, const ur5f_rt_real_t w[6],
                          const ur5f_rt_real_t *lower, const ur5f_rt_real_t *upper, ur5f_rt_real_t scale,
                          ur5f_rt_real_t damping_min, ur5f_rt_real_t *q_next);
void ur5f_rt_pose_error(const ur5f_rt_real_t pose[16], const ur5f_rt_real_t target[16], ur5f_rt_real_t err[6]);

#endif /* UR5F_RT_IK_INTERNAL_H */
