/* Part of the C runtime of tripgen 0.1.0, copied for excavator.h with its prefix. Do not edit. */
/* excavator_rt_ik_internal.h: internal to the FK and IK of one chain (excavator_rt_fk.c, excavator_rt_dls.c, excavator_rt_ik.c;
 * not part of the API) -- the helpers on a chain's coordinates, closures and kernels that both
 * the FK and the IK call (static inline: gcc inlines them in each file as in one), and the one
 * declaration of each function of the damped step (excavator_rt_dls.c) that the IK calls. */
#ifndef EXCAVATOR_RT_IK_INTERNAL_H
#define EXCAVATOR_RT_IK_INTERNAL_H

#include "excavator_rt.h"

/* ---- the chain's coordinates and closures --------------------------------------------------- */

static inline void excavator_rt_gather(const excavator_rt_chain_t *c, const excavator_rt_real_t *q, excavator_rt_real_t *local)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        local[i] = q[c->index[i]];
    }
}

/* the chain's closure solve and record, where it has closures */
static inline int excavator_rt_closures(const excavator_rt_chain_t *c, const excavator_rt_real_t *q,
                                const excavator_rt_real_t *vc_warm, const excavator_rt_real_t *q_previous,
                                const excavator_rt_track_t *track, excavator_rt_real_t *vc)
{
    return (c->solve_closures == NULL) ? EXCAVATOR_RT_OK
                                  : c->solve_closures(c, q, vc_warm, q_previous, track, vc);
}

static inline void excavator_rt_record(const excavator_rt_chain_t *c, const excavator_rt_real_t *q, const excavator_rt_real_t *vc,
                               bool with_slopes, excavator_rt_track_t *track)
{
    if (c->record != NULL) {
        c->record(c, q, vc, with_slopes, track);
    }
}

/* The status of a non-finite result at the robot's q: outside a mapping's domain, or an
 * overflow of the real type. */
static inline int excavator_rt_nonfinite(const excavator_rt_chain_t *c, const excavator_rt_real_t *q)
{
    if ((c->mappings_defined != NULL) && !c->mappings_defined(q)) {
        return EXCAVATOR_RT_ERR_NO_CLOSURE;
    }
    return EXCAVATOR_RT_ERR_NONFINITE;
}

static inline void excavator_rt_kernel(const excavator_rt_eval_t kernel, const excavator_rt_chain_t *c,
                               const excavator_rt_real_t *q, const excavator_rt_real_t *vc,
                               const excavator_rt_real_t *target, excavator_rt_real_t *out0, excavator_rt_real_t *out1)
{
    const excavator_rt_real_t *arg[3];
    excavator_rt_real_t *res[2];
    int k = 0;
    arg[k++] = q;
    if (c->nvc > 0) {
        arg[k++] = vc;
    }
    arg[k] = target;
    res[0] = out0;
    res[1] = out1;
    excavator_rt_call(kernel, arg, res);
}

/* the chain's tool, where it has one (images without tools do not link excavator_rt_tool) */
static inline void excavator_rt_apply_tool(const excavator_rt_chain_t *c, excavator_rt_real_t pose[16], excavator_rt_real_t *jac)
{
    if (c->apply_tool != NULL) {
        c->apply_tool(c, pose, jac);
    }
}

/* ---- excavator_rt_dls.c ----------------------------------------------------------------------------- */

void excavator_rt_residuals(const excavator_rt_real_t err[6], const excavator_rt_real_t w[6], excavator_rt_real_t res[3]);
excavator_rt_real_t excavator_rt_dls_step(int n, const excavator_rt_real_t *q, const excavator_rt_real_t err[6],
                          const excavator_rt_real_t *jac, const excavator_rt_real_t w[6],
                          const excavator_rt_real_t *lower, const excavator_rt_real_t *upper, excavator_rt_real_t scale,
                          excavator_rt_real_t damping_min, excavator_rt_real_t *q_next);
void excavator_rt_pose_error(const excavator_rt_real_t pose[16], const excavator_rt_real_t target[16], excavator_rt_real_t err[6]);

#endif /* EXCAVATOR_RT_IK_INTERNAL_H */
