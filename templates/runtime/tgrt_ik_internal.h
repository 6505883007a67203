/* tgrt_ik_internal.h: internal to the FK and IK of one chain (tgrt_fk.c, tgrt_dls.c, tgrt_ik.c;
 * not part of the API) -- the helpers on a chain's coordinates, closures and kernels that both
 * the FK and the IK call (static inline: gcc inlines them in each file as in one), and the one
 * declaration of each function of the damped step (tgrt_dls.c) that the IK calls. */
#ifndef TGRT_IK_INTERNAL_H
#define TGRT_IK_INTERNAL_H

#include "tgrt.h"

/* ---- the chain's coordinates and closures --------------------------------------------------- */

static inline void tgrt_gather(const tgrt_chain_t *c, const tgrt_real_t *q, tgrt_real_t *local)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        local[i] = q[c->index[i]];
    }
}

/* the chain's closure solve and record, where it has closures */
static inline int tgrt_closures(const tgrt_chain_t *c, const tgrt_real_t *q,
                                const tgrt_real_t *vc_warm, const tgrt_real_t *q_previous,
                                const tgrt_track_t *track, tgrt_real_t *vc)
{
    return (c->solve_closures == NULL) ? TGRT_OK
                                  : c->solve_closures(c, q, vc_warm, q_previous, track, vc);
}

static inline void tgrt_record(const tgrt_chain_t *c, const tgrt_real_t *q, const tgrt_real_t *vc,
                               bool with_slopes, tgrt_track_t *track)
{
    if (c->record != NULL) {
        c->record(c, q, vc, with_slopes, track);
    }
}

/* The status of a non-finite result at the robot's q: outside a mapping's domain, or an
 * overflow of the real type. */
static inline int tgrt_nonfinite(const tgrt_chain_t *c, const tgrt_real_t *q)
{
    if ((c->mappings_defined != NULL) && !c->mappings_defined(q)) {
        return TGRT_ERR_NO_CLOSURE;
    }
    return TGRT_ERR_NONFINITE;
}

static inline void tgrt_kernel(const tgrt_eval_t kernel, const tgrt_chain_t *c,
                               const tgrt_real_t *q, const tgrt_real_t *vc,
                               const tgrt_real_t *target, tgrt_real_t *out0, tgrt_real_t *out1)
{
    const tgrt_real_t *arg[3];
    tgrt_real_t *res[2];
    int k = 0;
    arg[k++] = q;
    if (c->nvc > 0) {
        arg[k++] = vc;
    }
    arg[k] = target;
    res[0] = out0;
    res[1] = out1;
    tgrt_call(kernel, arg, res);
}

/* the chain's tool, where it has one (images without tools do not link tgrt_tool) */
static inline void tgrt_apply_tool(const tgrt_chain_t *c, tgrt_real_t pose[16], tgrt_real_t *jac)
{
    if (c->apply_tool != NULL) {
        c->apply_tool(c, pose, jac);
    }
}

/* ---- tgrt_dls.c ----------------------------------------------------------------------------- */

void tgrt_residuals(const tgrt_real_t err[6], const tgrt_real_t w[6], tgrt_real_t res[3]);
tgrt_real_t tgrt_dls_step(int n, const tgrt_real_t *q, const tgrt_real_t err[6],
                          const tgrt_real_t *jac, const tgrt_real_t w[6],
                          const tgrt_real_t *lower, const tgrt_real_t *upper, tgrt_real_t scale,
                          tgrt_real_t damping_min, tgrt_real_t *q_next);
void tgrt_pose_error(const tgrt_real_t pose[16], const tgrt_real_t target[16], tgrt_real_t err[6]);

#endif /* TGRT_IK_INTERNAL_H */
