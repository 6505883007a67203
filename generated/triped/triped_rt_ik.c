/* Part of the C runtime of tripgen 0.1.0, copied for triped.h with its prefix. Do not edit. */
/* triped_rt_ik.c: forward kinematics, Jacobians and the damped Newton IK of one chain.
 *
 * The step (weighted Levenberg-Marquardt with error-dependent damping, after Sugihara 2011),
 * with e = W err and J~ = W J, the columns of coordinates at a limit that J~^T e pushes further
 * out set to zero, and lambda = e^T e / 2 + damping:
 *     dq = J~^T (J~ J~^T + lambda I)^-1 e     (m x m, m = rows of non-zero weight), or
 *     dq = (J~^T J~ + lambda I)^-1 J~^T e     (n x n) where fewer coordinates than rows,
 * the same step either way; its cost grows linearly with the coordinates. q_next is
 * q + dq clamped into the limits. tripgen.solvers.dls runs the same step in Python. */
#include <math.h>

#include "triped_rt.h"

#define TRIPED_RT_PI TRIPED_RT_R(3.14159265358979323846)

/* ---- the chain's coordinates and closures ------------------------------------------------- */

static void triped_rt_gather(const triped_rt_chain_t *c, const triped_rt_real_t *q, triped_rt_real_t *local)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        local[i] = q[c->index[i]];
    }
}

/* the chain's closure solve and record, where it has closures */
static int triped_rt_closures(const triped_rt_chain_t *c, const triped_rt_real_t *q, const triped_rt_real_t *vc_warm,
                         const triped_rt_real_t *q_previous, const triped_rt_track_t *track,
                         triped_rt_real_t *vc)
{
    return (c->solve_closures == NULL) ? TRIPED_RT_OK
                                  : c->solve_closures(c, q, vc_warm, q_previous, track, vc);
}

static void triped_rt_record(const triped_rt_chain_t *c, const triped_rt_real_t *q, const triped_rt_real_t *vc,
                        bool with_slopes, triped_rt_track_t *track)
{
    if (c->record != NULL) {
        c->record(c, q, vc, with_slopes, track);
    }
}

/* The status of a non-finite result at the robot's q: outside a mapping's domain, or an
 * overflow of the real type. */
static int triped_rt_nonfinite(const triped_rt_chain_t *c, const triped_rt_real_t *q)
{
    if ((c->mappings_defined != NULL) && !c->mappings_defined(q)) {
        return TRIPED_RT_ERR_NO_CLOSURE;
    }
    return TRIPED_RT_ERR_NONFINITE;
}

static void triped_rt_kernel(const triped_rt_eval_t kernel, const triped_rt_chain_t *c, const triped_rt_real_t *q,
                        const triped_rt_real_t *vc, const triped_rt_real_t *target, triped_rt_real_t *out0,
                        triped_rt_real_t *out1)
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

/* pose = pose tool; the Jacobian's linear rows, velocities of the kernels' origin o, become
 * those of the end effector's origin p = o + R t: v + w x (R t). */
void triped_rt_tool(const triped_rt_chain_t *c, triped_rt_real_t pose[16], triped_rt_real_t *jac)
{
    const triped_rt_real_t *t = c->tool;
    triped_rt_real_t rotated[12], lever[3];
    int i, j, k;
    for (j = 0; j < 4; ++j) {   /* R times the columns of tool's upper 3 x 4 */
        for (i = 0; i < 3; ++i) {
            triped_rt_real_t s = TRIPED_RT_R(0.0);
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
        triped_rt_real_t *v = jac + 6 * k, *w = v + 3;
        v[0] += w[1] * lever[2] - w[2] * lever[1];
        v[1] += w[2] * lever[0] - w[0] * lever[2];
        v[2] += w[0] * lever[1] - w[1] * lever[0];
    }
}

/* the chain's tool, where it has one (images without tools do not link triped_rt_tool) */
static void triped_rt_apply_tool(const triped_rt_chain_t *c, triped_rt_real_t pose[16], triped_rt_real_t *jac)
{
    if (c->apply_tool != NULL) {
        c->apply_tool(c, pose, jac);
    }
}

/* ---- forward kinematics and Jacobians ----------------------------------------------------- */

/* triped_rt_chain_predicted_fk, or NULL */
typedef bool (*triped_rt_shortcut_t)(const triped_rt_chain_t *c, triped_rt_eval_t fk, const triped_rt_real_t *q,
                               const triped_rt_track_t *track, triped_rt_real_t *vc, triped_rt_real_t pose[16]);

/* triped_rt_fk, first by the shortcut with its kernel where one is given (a reference to it links
 * it: the plain FK does not) */
static int triped_rt_fk_by(const triped_rt_chain_t *c, triped_rt_eval_t fk, triped_rt_shortcut_t shortcut,
                      triped_rt_eval_t shortcut_kernel, const triped_rt_real_t *q, triped_rt_track_t *track,
                      triped_rt_real_t pose[16])
{
    /* where NaN may be anywhere (check_all), the status is decided on q before pose (maybe q)
     * is written; else the kernel writes pose itself (after an error status it holds no
     * result: a shortcut that missed, a translation that overflowed) */
    triped_rt_real_t local[TRIPED_RT_N], vc[TRIPED_RT_VC], out[16];
    triped_rt_real_t *result = c->check_all ? out : pose;
    if ((q == NULL) || (pose == NULL)) {
        return TRIPED_RT_ERR_NULL;
    }
    if (!triped_rt_all_finite(q, c->nq)) {
        return TRIPED_RT_ERR_NONFINITE;
    }
    triped_rt_gather(c, q, local);   /* the kernel reads local only: pose may alias q */
    if ((shortcut == NULL) || !shortcut(c, shortcut_kernel, local, track, vc, result)) {
        if (triped_rt_closures(c, local, NULL, NULL, track, vc) != TRIPED_RT_OK) {
            return TRIPED_RT_ERR_NO_CLOSURE;
        }
        triped_rt_kernel(fk, c, local, vc, NULL, result, NULL);
    }
    triped_rt_apply_tool(c, result, NULL);
    if (!c->check_all) {
        /* a product of rotations about axes is finite: only the translation can overflow */
        if (!triped_rt_all_finite(result + 12, 3)) {
            return TRIPED_RT_ERR_NONFINITE;
        }
    } else if (!triped_rt_all_finite(out, 16)) {
        return triped_rt_nonfinite(c, q);
    } else {
        /* every entry finite */
    }
    if (result == out) {
        triped_rt_copy(out, pose, 16);
    }
    triped_rt_record(c, local, vc, true, track);
    return TRIPED_RT_OK;
}

int triped_rt_fk(const triped_rt_chain_t *c, triped_rt_eval_t fk, const triped_rt_real_t *q, triped_rt_track_t *track,
            triped_rt_real_t pose[16])
{
    return triped_rt_fk_by(c, fk, NULL, NULL, q, track, pose);
}

int triped_rt_track_fk(const triped_rt_chain_t *c, triped_rt_eval_t fk, triped_rt_eval_t fk_closing,
                  const triped_rt_real_t *q, triped_rt_track_t *track, triped_rt_real_t pose[16])
{
    if (track == NULL) {
        return TRIPED_RT_ERR_NULL;
    }
    return triped_rt_fk_by(c, fk, triped_rt_chain_predicted_fk, fk_closing, q, track, pose);
}

/* The Jacobian of a chain: 6 x nq (zero columns for coordinates that do not move it), or with
 * compact 6 x n, the chain's own columns in the order of its index. */
static int triped_rt_jacobian_of(const triped_rt_chain_t *c, triped_rt_eval_t jacobian, const triped_rt_real_t *q,
                            triped_rt_track_t *track, bool compact, triped_rt_real_t *jac)
{
    triped_rt_real_t local[TRIPED_RT_N], vc[TRIPED_RT_VC], scattered[6 * TRIPED_RT_N], pose[16];
    /* straight into jac where the columns are all of q and a failure cannot need q after */
    triped_rt_real_t *out = (c->contiguous && !c->check_all && !compact) ? jac : scattered;
    int i, r;
    bool finite = true;
    if ((q == NULL) || (jac == NULL)) {
        return TRIPED_RT_ERR_NULL;
    }
    if (!triped_rt_all_finite(q, c->nq)) {
        return TRIPED_RT_ERR_NONFINITE;
    }
    triped_rt_gather(c, q, local);   /* the kernel reads local only: jac may alias q */
    if (triped_rt_closures(c, local, NULL, NULL, track, vc) != TRIPED_RT_OK) {
        return TRIPED_RT_ERR_NO_CLOSURE;
    }
    triped_rt_kernel(jacobian, c, local, vc, NULL, out, (c->apply_tool != NULL) ? pose : NULL);
    triped_rt_apply_tool(c, pose, out);
    /* on an open chain without check_all the angular rows are unit axes and only the linear
     * rows can overflow; a closure's rows hold d vc / d q, which may not be finite */
    for (i = 0; (i < c->n) && finite; ++i) {
        finite = triped_rt_all_finite(out + 6 * i, (c->check_all || (c->nvc > 0)) ? 6 : 3);
    }
    if (!finite) {
        return triped_rt_nonfinite(c, q);
    }
    triped_rt_record(c, local, vc, true, track);
    if (out == jac) {
        return TRIPED_RT_OK;
    }
    if (c->contiguous || compact) {
        triped_rt_copy(out, jac, 6 * c->n);
    } else {
        for (i = 0; i < 6 * c->nq; ++i) {
            jac[i] = TRIPED_RT_R(0.0);
        }
        for (i = 0; i < c->n; ++i) {
            for (r = 0; r < 6; ++r) {
                jac[6 * c->index[i] + r] = scattered[6 * i + r];
            }
        }
    }
    return TRIPED_RT_OK;
}

int triped_rt_jacobian(const triped_rt_chain_t *c, triped_rt_eval_t jacobian, const triped_rt_real_t *q,
                  triped_rt_track_t *track, triped_rt_real_t *jac)
{
    return triped_rt_jacobian_of(c, jacobian, q, track, false, jac);
}

int triped_rt_jacobian_compact(const triped_rt_chain_t *c, triped_rt_eval_t jacobian, const triped_rt_real_t *q,
                          triped_rt_real_t *jac)
{
    return triped_rt_jacobian_of(c, jacobian, q, NULL, true, jac);
}

/* ---- the step -------------------------------------------------------------------------------- */

/* (position error, orientation error) over the axes of non-zero weight, and |W err|. */
static void triped_rt_residuals(const triped_rt_real_t err[6], const triped_rt_real_t w[6], triped_rt_real_t res[3])
{
    triped_rt_real_t p = TRIPED_RT_R(0.0), o = TRIPED_RT_R(0.0), e = TRIPED_RT_R(0.0);
    int i;
    for (i = 0; i < 3; ++i) {
        if (w[i] > TRIPED_RT_R(0.0)) {
            p += err[i] * err[i];
        }
        if (w[3 + i] > TRIPED_RT_R(0.0)) {
            o += err[3 + i] * err[3 + i];
        }
    }
    for (i = 0; i < 6; ++i) {
        e += (w[i] * err[i]) * (w[i] * err[i]);
    }
    res[0] = TRIPED_RT_SQRT(p);
    res[1] = TRIPED_RT_SQRT(o);
    res[2] = TRIPED_RT_SQRT(e);
}

/* The damped step of n coordinates q from the pose error err and the 6 x n Jacobian jac
 * (column-major); see the top of this file. Only the rows of non-zero weight take part. */
static void triped_rt_dls_step(int n, const triped_rt_real_t *q, const triped_rt_real_t err[6],
                          const triped_rt_real_t *jac, const triped_rt_real_t w[6],
                          const triped_rt_real_t *lower, const triped_rt_real_t *upper,
                          triped_rt_real_t damping_min, triped_rt_real_t *q_next)
{
    triped_rt_real_t e[6], jw[6 * TRIPED_RT_N], step[TRIPED_RT_N], lambda = TRIPED_RT_R(0.0);
    triped_rt_real_t a[(6 > TRIPED_RT_N ? 6 : TRIPED_RT_N) * (6 > TRIPED_RT_N ? 6 : TRIPED_RT_N)];
    triped_rt_real_t b[6 > TRIPED_RT_N ? 6 : TRIPED_RT_N];
    int m = 0, i, j, r, k;
    /* the weighted active rows: e (m) and J~ (m x n, row-major) */
    for (r = 0; r < 6; ++r) {
        if (w[r] > TRIPED_RT_R(0.0)) {
            e[m] = w[r] * err[r];
            for (i = 0; i < n; ++i) {
                jw[m * n + i] = w[r] * jac[6 * i + r];
            }
            ++m;
        }
    }
    /* a coordinate at a limit that the descent direction J~^T e pushes further out stays */
    for (i = 0; i < n; ++i) {
        step[i] = TRIPED_RT_R(0.0);
        if (q[i] <= lower[i] || q[i] >= upper[i]) {
            triped_rt_real_t descent = TRIPED_RT_R(0.0);
            for (r = 0; r < m; ++r) {
                descent += jw[r * n + i] * e[r];
            }
            if ((q[i] <= lower[i] && descent < TRIPED_RT_R(0.0)) ||
                (q[i] >= upper[i] && descent > TRIPED_RT_R(0.0))) {
                for (r = 0; r < m; ++r) {
                    jw[r * n + i] = TRIPED_RT_R(0.0);
                }
            }
        }
    }
    for (r = 0; r < m; ++r) {
        lambda += e[r] * e[r];
    }
    lambda = TRIPED_RT_R(0.5) * lambda + damping_min;
    if (n >= m) {
        /* (J~ J~^T + lambda I) y = e, dq = J~^T y */
        k = m;
        for (i = 0; i < m; ++i) {
            for (j = 0; j <= i; ++j) {
                triped_rt_real_t s = TRIPED_RT_R(0.0);
                for (r = 0; r < n; ++r) {
                    s += jw[i * n + r] * jw[j * n + r];
                }
                if (i == j) {
                    s += lambda;
                }
                a[i * k + j] = s;
                a[j * k + i] = s;
            }
            b[i] = e[i];
        }
        if (triped_rt_cholesky_solve(a, b, k)) {
            /* step[i] = sum over r of jw[r][i] b[r], r ascending, a row at a time */
            for (r = 0; r < m; ++r) {
                const triped_rt_real_t *row = jw + r * n, br = b[r];
                for (i = 0; i < n; ++i) {
                    step[i] += row[i] * br;
                }
            }
        }
    } else {
        /* (J~^T J~ + lambda I) dq = J~^T e */
        k = n;
        for (i = 0; i < n; ++i) {
            for (j = 0; j <= i; ++j) {
                triped_rt_real_t s = TRIPED_RT_R(0.0);
                for (r = 0; r < m; ++r) {
                    s += jw[r * n + i] * jw[r * n + j];
                }
                if (i == j) {
                    s += lambda;
                }
                a[i * k + j] = s;
                a[j * k + i] = s;
            }
            b[i] = TRIPED_RT_R(0.0);
            for (r = 0; r < m; ++r) {
                b[i] += jw[r * n + i] * e[r];
            }
        }
        if (triped_rt_cholesky_solve(a, b, k)) {
            for (i = 0; i < n; ++i) {
                step[i] = b[i];
            }
        }
    }
    for (i = 0; i < n; ++i) {
        triped_rt_real_t x = q[i] + step[i];
        q_next[i] = x < lower[i] ? lower[i] : (x > upper[i] ? upper[i] : x);
    }
}

static void triped_rt_project(const triped_rt_chain_t *c, const triped_rt_ik_kernels_t *kernels, triped_rt_real_t *q)
{
    triped_rt_real_t projected[TRIPED_RT_N];
    const triped_rt_real_t *arg[1];
    triped_rt_real_t *res[1];
    if (kernels->project == NULL) {
        return;
    }
    arg[0] = q;
    res[0] = projected;
    triped_rt_call(kernels->project, arg, res);
    triped_rt_copy(projected, q, c->n);
}

/* The chain's limits (local). */
static void triped_rt_limits(const triped_rt_chain_t *c, triped_rt_real_t *lower, triped_rt_real_t *upper)
{
    int i;
    for (i = 0; i < c->n; ++i) {
        lower[i] = c->q_lower[c->index[i]];
        upper[i] = c->q_upper[c->index[i]];
    }
}

/* The IK's error of pose from target (both 4x4 column-major): p_target - p, then the rotation
 * vector of R_target R^T, exact for every angle in [0, pi]. Up to pi/2 its axis comes from the
 * skew part sin(angle) n. Beyond, that part vanishes again towards pi (a half turn would read as
 * no error), so the axis comes from the symmetric part (R + R^T)/2 - cos(angle) I =
 * (1 - cos(angle)) n n^T, pivoting on its largest diagonal entry; the skew part only picks the
 * sign. tripgen.solvers.dls.pose_error computes it operation for operation the same way. */
static void triped_rt_pose_error(const triped_rt_real_t pose[16], const triped_rt_real_t target[16],
                            triped_rt_real_t err[6])
{
    triped_rt_real_t m[9], v[3], diagonal[3], axis[3], s, c, angle, d;
    int i, j, k;
    for (i = 0; i < 3; ++i) {   /* m = R_target R^T, row-major */
        err[i] = target[12 + i] - pose[12 + i];
        for (j = 0; j < 3; ++j) {
            s = TRIPED_RT_R(0.0);
            for (k = 0; k < 3; ++k) {
                s += target[4 * k + i] * pose[4 * k + j];
            }
            m[3 * i + j] = s;
        }
    }
    v[0] = TRIPED_RT_R(0.5) * (m[7] - m[5]);
    v[1] = TRIPED_RT_R(0.5) * (m[2] - m[6]);
    v[2] = TRIPED_RT_R(0.5) * (m[3] - m[1]);
    s = TRIPED_RT_SQRT(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    c = TRIPED_RT_R(0.5) * (m[0] + m[4] + m[8] - TRIPED_RT_R(1.0));
    angle = TRIPED_RT_ATAN2(s, c);
    if (c > TRIPED_RT_R(0.0)) {
        /* near 0 the factor angle / sin(angle) tends to 1 */
        d = s > TRIPED_RT_LOG_FLOOR ? angle / s : TRIPED_RT_R(1.0);
        for (i = 0; i < 3; ++i) {
            err[3 + i] = d * v[i];
        }
        return;
    }
    /* the column k of B = (1 - c) n n^T is (1 - c) n_k n and B_kk = (1 - c) n_k^2, so
     * n = B[:, k] / sqrt((1 - c) B_kk) for the pivot k of largest B_kk (>= (1 - c) / 3) */
    for (i = 0; i < 3; ++i) {
        diagonal[i] = m[4 * i] - c;
    }
    if ((diagonal[0] >= diagonal[1]) && (diagonal[0] >= diagonal[2])) {
        k = 0;
    } else if (diagonal[1] >= diagonal[2]) {
        k = 1;
    } else {
        k = 2;
    }
    d = (TRIPED_RT_R(1.0) - c) * diagonal[k];
    d = TRIPED_RT_SQRT(d > TRIPED_RT_LOG_FLOOR ? d : TRIPED_RT_LOG_FLOOR);
    for (i = 0; i < 3; ++i) {
        axis[i] = (i == k ? diagonal[i] : TRIPED_RT_R(0.5) * (m[3 * i + k] + m[3 * k + i])) / d;
    }
    if (v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2] < TRIPED_RT_R(0.0)) {
        for (i = 0; i < 3; ++i) {
            axis[i] = -axis[i];
        }
    }
    for (i = 0; i < 3; ++i) {
        err[3 + i] = angle * axis[i];
    }
}

/* The pose error err (6) and the Jacobian (6 x n) at the chain-local q with solved closures vc,
 * and the residuals there. With no weight on orientation only the position error is needed,
 * and the orientation error (not computed) counts as 0. */
static void triped_rt_terms(const triped_rt_chain_t *c, const triped_rt_ik_kernels_t *kernels, const triped_rt_real_t *q,
                       const triped_rt_real_t *vc, const triped_rt_real_t target[16], const triped_rt_real_t w[6],
                       triped_rt_real_t err[6], triped_rt_real_t *jac, triped_rt_real_t residuals[3])
{
    triped_rt_real_t pose[16];
    triped_rt_kernel(kernels->jacobian, c, q, vc, NULL, jac, pose);
    triped_rt_apply_tool(c, pose, jac);
    if (w[3] > TRIPED_RT_R(0.0) || w[4] > TRIPED_RT_R(0.0) || w[5] > TRIPED_RT_R(0.0)) {
        triped_rt_pose_error(pose, target, err);
    } else {
        int r;
        for (r = 0; r < 3; ++r) {
            err[r] = target[12 + r] - pose[12 + r];
            err[3 + r] = TRIPED_RT_R(0.0);
        }
    }
    triped_rt_residuals(err, w, residuals);
}

static int triped_rt_ik_inputs(const triped_rt_real_t *target, const triped_rt_real_t *q, int nq,
                          triped_rt_ik_settings_t *s)
{
    int status;
    if (!triped_rt_all_finite(target, 16) || !triped_rt_all_finite(q, nq)) {
        return TRIPED_RT_ERR_NONFINITE;
    }
    status = triped_rt_ik_check(s);
    if (status != TRIPED_RT_OK) {
        return status;
    }
    return triped_rt_is_rigid(target) ? TRIPED_RT_OK : TRIPED_RT_ERR_NOT_RIGID;
}

int triped_rt_ik_step(const triped_rt_chain_t *c, const triped_rt_ik_kernels_t *kernels, const triped_rt_real_t *q,
                 const triped_rt_real_t target[16],
                 const triped_rt_ik_settings_t *settings, triped_rt_real_t *q_next,
                 triped_rt_real_t residuals[3])
{
    triped_rt_ik_settings_t s;
    triped_rt_real_t local[TRIPED_RT_N], next[TRIPED_RT_N], lower[TRIPED_RT_N], upper[TRIPED_RT_N], vc[TRIPED_RT_VC];
    triped_rt_real_t t[16], res[3];
    int i, status;
    if ((q == NULL) || (target == NULL) || (q_next == NULL) || (residuals == NULL)) {
        return TRIPED_RT_ERR_NULL;
    }
    s = *settings;
    status = triped_rt_ik_inputs(target, q, c->nq, &s);
    if (status != TRIPED_RT_OK) {
        return status;
    }
    triped_rt_copy(target, t, 16);   /* the outputs may alias the inputs */
    triped_rt_gather(c, q, local);
    triped_rt_limits(c, lower, upper);
    if (triped_rt_closures(c, local, NULL, NULL, NULL, vc) != TRIPED_RT_OK) {
        return TRIPED_RT_ERR_NO_CLOSURE;
    }
    {
        triped_rt_real_t err[6], jac[6 * TRIPED_RT_N];
        triped_rt_terms(c, kernels, local, vc, t, s.weights, err, jac, res);
        triped_rt_dls_step(c->n, local, err, jac, s.weights, lower, upper, s.damping, next);
    }
    triped_rt_project(c, kernels, next);
    if (!triped_rt_all_finite(res, 3) || !triped_rt_all_finite(next, c->n)) {
        return triped_rt_nonfinite(c, q);   /* outside a mapping's domain, or an overflow */
    }
    for (i = 0; i < c->nq; ++i) {
        q_next[i] = q[i];
    }
    for (i = 0; i < c->n; ++i) {
        q_next[c->index[i]] = next[i];
    }
    triped_rt_copy(res, residuals, 3);
    return TRIPED_RT_OK;
}

/* (position error, orientation error) of pose from target over the axes of weight */
static void triped_rt_pose_residuals(const triped_rt_real_t pose[16], const triped_rt_real_t target[16],
                                const triped_rt_real_t w[6], triped_rt_real_t res[3])
{
    triped_rt_real_t err[6];
    triped_rt_pose_error(pose, target, err);
    triped_rt_residuals(err, w, res);
}

bool triped_rt_polish(const triped_rt_chain_t *c, const triped_rt_ik_kernels_t *kernels, triped_rt_eval_t fk,
                 const triped_rt_real_t target[16], const triped_rt_ik_settings_t *settings, int max_steps,
                 int held, triped_rt_real_t *q, triped_rt_real_t residuals[2])
{
    triped_rt_real_t local[TRIPED_RT_N], next[TRIPED_RT_N], lower[TRIPED_RT_N], upper[TRIPED_RT_N], vc[TRIPED_RT_VC];
    triped_rt_real_t err[6], jac[6 * TRIPED_RT_N], res[3], pose[16];
    int i, step;
    bool reached;
    triped_rt_gather(c, q, local);
    vc[0] = TRIPED_RT_R(0.0);
    /* first the check alone (the FK kernel): a closed-form solution mostly needs no step */
    triped_rt_kernel(fk, c, local, vc, NULL, pose, NULL);
    triped_rt_apply_tool(c, pose, NULL);
    triped_rt_pose_residuals(pose, target, settings->weights, res);
    reached = triped_rt_all_finite(res, 2) && (res[0] <= settings->tolerance_position) &&
              (res[1] <= settings->tolerance_orientation);
    triped_rt_limits(c, lower, upper);
    for (step = 0; !reached && (step < max_steps); ++step) {
        triped_rt_terms(c, kernels, local, vc, target, settings->weights, err, jac, res);
        for (i = 0; i < c->n; ++i) {
            if (c->index[i] == held) {
                int r;
                for (r = 0; r < 6; ++r) {
                    jac[(6 * i) + r] = TRIPED_RT_R(0.0);   /* its column: it takes no step */
                }
            }
        }
        triped_rt_dls_step(c->n, local, err, jac, settings->weights, lower, upper, settings->damping,
                      next);
        triped_rt_project(c, kernels, next);
        triped_rt_copy(next, local, c->n);
        triped_rt_kernel(fk, c, local, vc, NULL, pose, NULL);
        triped_rt_apply_tool(c, pose, NULL);
        triped_rt_pose_residuals(pose, target, settings->weights, res);
        reached = triped_rt_all_finite(res, 2) && (res[0] <= settings->tolerance_position) &&
                  (res[1] <= settings->tolerance_orientation);
    }
    for (i = 0; i < c->n; ++i) {
        if (c->index[i] != held) {   /* (the held one as given, bit for bit: -0 stays -0) */
            q[c->index[i]] = local[i];
        }
    }
    residuals[0] = res[0];
    residuals[1] = res[1];
    return reached;
}

/* ---- the IK loop ----------------------------------------------------------------------------- */

static void triped_rt_report_error(triped_rt_ik_report_t *report, int status)
{
    report->status = status;
    report->iterations = 0;
    report->restarts = 0;
    report->position_error = TRIPED_RT_HUGE;
    report->orientation_error = TRIPED_RT_HUGE;
    report->active_limits = 0UL;
}

/* Restart seed 'attempt' (>= 1): the Halton point of the limits box, [-pi, pi] where a bound is
 * missing or beyond TRIPED_RT_SAMPLING_BOUND (as tripgen.solvers.targets.sampling_box). */
static void triped_rt_restart_seed(int n, int attempt, const triped_rt_real_t *lower,
                              const triped_rt_real_t *upper, triped_rt_real_t *q)
{
    int i;
    for (i = 0; i < n; ++i) {
        triped_rt_real_t lo = triped_rt_abs(lower[i]) <= TRIPED_RT_SAMPLING_BOUND ? lower[i] : -TRIPED_RT_PI;
        triped_rt_real_t hi = triped_rt_abs(upper[i]) <= TRIPED_RT_SAMPLING_BOUND ? upper[i] : TRIPED_RT_PI;
        lo = lo > lower[i] ? lo : lower[i];
        lo = lo < upper[i] ? lo : upper[i];
        hi = hi < upper[i] ? hi : upper[i];
        hi = hi > lo ? hi : lo;
        q[i] = lo + triped_rt_halton(attempt, i) * (hi - lo);
    }
}

int triped_rt_ik(const triped_rt_chain_t *c, const triped_rt_ik_kernels_t *kernels, const triped_rt_real_t target[16],
            const triped_rt_real_t *q_seed,
            const triped_rt_ik_settings_t *settings, triped_rt_track_t *track, triped_rt_real_t *q_out,
            triped_rt_ik_report_t *report)
{
    triped_rt_ik_settings_t o;
    triped_rt_real_t state[3][TRIPED_RT_N], lower[TRIPED_RT_N], upper[TRIPED_RT_N];
    /* the current, next and best states rotate through three buffers instead of being copied */
    triped_rt_real_t *q = state[0], *next = state[1], *best = state[2], *spare;
    triped_rt_real_t residuals[3], best_residuals[3], stall_best, t[16];
    triped_rt_real_t vc[TRIPED_RT_VC], vc_next[TRIPED_RT_VC], best_vc[TRIPED_RT_VC], err[6], jac[6 * TRIPED_RT_N];
    int i, attempt, iteration, status, stall_count, iterations = 0, restarts = 0, halving;
    bool have_best = false, best_is_q = false, converged = false, overflow = false, closed;
    if ((target == NULL) || (q_seed == NULL) || (q_out == NULL)) {
        triped_rt_report_error(report, TRIPED_RT_ERR_NULL);
        return TRIPED_RT_ERR_NULL;
    }
    o = *settings;
    status = triped_rt_ik_inputs(target, q_seed, c->nq, &o);
    if (status != TRIPED_RT_OK) {
        triped_rt_report_error(report, status);
        return status;
    }
    triped_rt_copy(target, t, 16);   /* q_out may alias target */
    for (i = 0; i < c->nq; ++i) {
        triped_rt_real_t x = q_seed[i], lo = c->q_lower[i], hi = c->q_upper[i];
        q_out[i] = x < lo ? lo : (x > hi ? hi : x);
    }
    triped_rt_gather(c, q_out, q);
    triped_rt_limits(c, lower, upper);
    best_residuals[0] = best_residuals[1] = best_residuals[2] = TRIPED_RT_HUGE;
    residuals[0] = residuals[1] = residuals[2] = TRIPED_RT_HUGE;
    for (attempt = 0; (attempt <= o.max_restarts) && !converged; ++attempt) {
        if (attempt > 0) {
            ++restarts;
            if (best_is_q) {   /* keep the best state: the seed goes into another buffer */
                spare = best;
                best = q;
                q = spare;
                best_is_q = false;
            }
            triped_rt_restart_seed(c->n, attempt, lower, upper, q);
        }
        triped_rt_project(c, kernels, q);
        /* the first attempt starts from the tracking state where there is one */
        if (triped_rt_closures(c, q, NULL, NULL, (attempt == 0) ? track : NULL, vc) != TRIPED_RT_OK) {
            continue;
        }
        stall_best = TRIPED_RT_HUGE;
        stall_count = 0;
        for (iteration = 0; iteration <= o.max_iterations; ++iteration) {
            triped_rt_terms(c, kernels, q, vc, t, o.weights, err, jac, residuals);
            if (isfinite(residuals[2]) == 0) {
                /* an overflow if the mechanism takes q, else outside a mapping's domain */
                if ((iteration == 0) && !overflow) {
                    triped_rt_real_t full[TRIPED_RT_NQ];
                    triped_rt_copy(q_out, full, c->nq);
                    for (i = 0; i < c->n; ++i) {
                        full[c->index[i]] = q[i];
                    }
                    overflow = (triped_rt_nonfinite(c, full) == TRIPED_RT_ERR_NONFINITE);
                }
                break;
            }
            if (!have_best || (residuals[2] < best_residuals[2])) {
                have_best = true;
                best_is_q = true;
                triped_rt_copy(vc, best_vc, c->nvc + c->nmode);
                triped_rt_copy(residuals, best_residuals, 3);
            }
            if ((residuals[0] <= o.tolerance_position) &&
                (residuals[1] <= o.tolerance_orientation)) {
                converged = true;
                break;
            }
            if (residuals[2] < (TRIPED_RT_R(1.0) - o.stall_ratio) * stall_best) {
                stall_best = residuals[2];
                stall_count = 0;
            } else {
                ++stall_count;
                if (stall_count >= o.stall_iterations) {
                    break;
                }
            }
            if (iteration == o.max_iterations) {
                break;
            }
            ++iterations;
            /* (a step that overflows shows as a non-finite residual at the next iteration) */
            triped_rt_dls_step(c->n, q, err, jac, o.weights, lower, upper, o.damping, next);
            triped_rt_project(c, kernels, next);
            if (c->nvc > 0) {
                /* the mechanism must close at the new state: halve the step until it does */
                closed = false;
                for (halving = 0; halving <= o.max_halvings; ++halving) {
                    if (triped_rt_closures(c, next, vc, q, NULL, vc_next) == TRIPED_RT_OK) {
                        closed = true;
                        break;
                    }
                    for (i = 0; i < c->n; ++i) {
                        next[i] = TRIPED_RT_R(0.5) * (q[i] + next[i]);
                    }
                }
                if (!closed) {
                    break;
                }
                triped_rt_copy(vc_next, vc, c->nvc + c->nmode);
            }
            spare = best_is_q ? best : q;
            if (best_is_q) {
                best = q;
                best_is_q = false;
            }
            q = next;
            next = spare;
        }
    }
    if (!have_best) {
        /* the weighted error overflows, or no seed the mechanism can take: q_out holds the
         * clamped seed */
        if (overflow) {
            status = TRIPED_RT_ERR_NONFINITE;
        } else {
            status = TRIPED_RT_ERR_NO_CLOSURE;
        }
        triped_rt_report_error(report, status);
        return status;
    }
    if (converged) {
        best = q;
        triped_rt_copy(vc, best_vc, c->nvc + c->nmode);
        triped_rt_copy(residuals, best_residuals, 3);
    } else if (best_is_q) {
        best = q;
    } else {
        /* best is the best state already */
    }
    for (i = 0; i < c->n; ++i) {
        q_out[c->index[i]] = best[i];
    }
    /* an IK's closure state holds no slopes: the next tracked solve finds them */
    triped_rt_record(c, best, best_vc, false, track);
    if (converged) {
        status = TRIPED_RT_OK;
    } else {
        status = TRIPED_RT_ERR_NOT_CONVERGED;
    }
    report->status = status;
    report->iterations = iterations;
    report->restarts = restarts;
    report->position_error = best_residuals[0];
    report->orientation_error = best_residuals[1];
    report->active_limits = 0UL;
    for (i = 0; (i < c->nq) && (i < 32); ++i) {
        if ((q_out[i] <= c->q_lower[i]) || (q_out[i] >= c->q_upper[i])) {
            report->active_limits |= 1UL << (unsigned int)i;
        }
    }
    return status;
}
