/* Part of the C runtime of tripgen 0.1.0, copied for pandaf.h with its prefix. Do not edit. */
/* pandaf_rt_ik_internal.h: internal to the FK and IK of one chain (pandaf_rt_fk.c, pandaf_rt_dls.c, pandaf_rt_ik.c;
 * not part of the API) -- the helpers on a chain's coordinates, closures and kernels that both
 * the FK and the IK call (static inline: gcc inlines them in each file as in one), and the one
 * declaration of each function of the damped step (pandaf_rt_dls.c) that the IK calls. */
#ifndef PANDAF_RT_IK_INTERNAL_H
#define PANDAF_RT_IK_INTERNAL_H

#include "pandaf_rt.h"

/* ---- the chain's coordinates and closures --------------------------------------------------- */

static inline void pandaf_rt_gather(const pandaf_rt_chain_t *c, const pandaf_rt_real_t *q, pandaf_rt_real_t *local)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        local[i] = q[c->index[i]];
    }
}

/* the chain's closure solve and record, where it has closures */
static inline int pandaf_rt_closures(const pandaf_rt_chain_t *c, const pandaf_rt_real_t *q,
                                const pandaf_rt_real_t *vc_warm, const pandaf_rt_real_t *q_previous,
                                const pandaf_rt_track_t *track, pandaf_rt_real_t *vc)
{
    return (c->solve_closures == NULL) ? PANDAF_RT_OK
                                  : c->solve_closures(c, q, vc_warm, q_previous, track, vc);
}

static inline void pandaf_rt_record(const pandaf_rt_chain_t *c, const pandaf_rt_real_t *q, const pandaf_rt_real_t *vc,
                               bool with_slopes, pandaf_rt_track_t *track)
{
    if (c->record != NULL) {
        c->record(c, q, vc, with_slopes, track);
    }
}

/* The status of a non-finite result at the robot's q: outside a mapping's domain, or an
 * overflow of the real type. */
static inline int pandaf_rt_nonfinite(const pandaf_rt_chain_t *c, const pandaf_rt_real_t *q)
{
    if ((c->mappings_defined != NULL) && !c->mappings_defined(q)) {
        return PANDAF_RT_ERR_NO_CLOSURE;
    }
    return PANDAF_RT_ERR_NONFINITE;
}

static inline void pandaf_rt_kernel(const pandaf_rt_eval_t kernel, const pandaf_rt_chain_t *c,
                               const pandaf_rt_real_t *q, const pandaf_rt_real_t *vc,
                               const pandaf_rt_real_t *target, pandaf_rt_real_t *out0, pandaf_rt_real_t *out1)
{
    const pandaf_rt_real_t *arg[3];
    pandaf_rt_real_t *res[2];
    int k = 0;
    arg[k++] = q;
    if (c->nvc > 0) {
        arg[k++] = vc;
    }
    arg[k] = target;
    res[0] = out0;
    res[1] = out1;
    pandaf_rt_call(kernel, arg, res);
}

/* the chain's tool, where it has one (images without tools do not link pandaf_rt_tool) */
static inline void pandaf_rt_apply_tool(const pandaf_rt_chain_t *c, pandaf_rt_real_t pose[16], pandaf_rt_real_t *jac)
{
    if (c->apply_tool != NULL) {
        c->apply_tool(c, pose, jac);
    }
}

/* ---- pandaf_rt_dls.c ----------------------------------------------------------------------------- */

void pandaf_rt_residuals(const pandaf_rt_real_t err[6], const pandaf_rt_real_t w[6], pandaf_rt_real_t res[3]);
pandaf_rt_real_t pandaf_rt_dls_step(int n, const pandaf_rt_real_t *q, const pandaf_rt_real_t err[6],
                          const pandaf_rt_real_t *jac, const pandaf_rt_real_t w[6],
                          const pandaf_rt_real_t *lower, const pandaf_rt_real_t *upper, pandaf_rt_real_t scale,
                          pandaf_rt_real_t damping_min, pandaf_rt_real_t *q_next);
void pandaf_rt_pose_error(const pandaf_rt_real_t pose[16], const pandaf_rt_real_t target[16], pandaf_rt_real_t err[6]);

#endif /* PANDAF_RT_IK_INTERNAL_H */
