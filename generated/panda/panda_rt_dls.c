/* Part of the C runtime of tripgen 0.1.0, copied for panda.h with its prefix. Do not edit. */
/* panda_rt_dls.c: the damped Newton step of the IK and the pose error it steps on.
 *
 * The step (weighted Levenberg-Marquardt with error-dependent damping, after Sugihara 2011),
 * with e = W err and J~ = W J, the columns of coordinates at a limit that J~^T e pushes further
 * out set to zero, and lambda = e^T e / 2 + damping:
 *     dq = J~^T (J~ J~^T + lambda I)^-1 e     (m x m, m = rows of non-zero weight), or
 *     dq = (J~^T J~ + lambda I)^-1 J~^T e     (n x n) where fewer coordinates than rows,
 * the same step either way; its cost grows linearly with the coordinates. q_next is
 * q + dq clamped into the limits. The IK loop scales the damping's error term (scale) by whether
 * its steps lower the error, and ends an attempt whose step, by the linear model, leaves almost
 * all of the error: the share it leaves is returned. The pose error (panda_rt_pose_error) is p_target - p and the
 * rotation vector of R_target R^T. tripgen.solvers.dls runs both in Python, operation for
 * operation. */
#include <math.h>

#include "panda_rt_ik_internal.h"

/* (position error, orientation error) over the axes of non-zero weight, and |W err|. */
void panda_rt_residuals(const panda_rt_real_t err[6], const panda_rt_real_t w[6], panda_rt_real_t res[3])
{
    panda_rt_real_t p = PANDA_RT_R(0.0), o = PANDA_RT_R(0.0), e = PANDA_RT_R(0.0);
    int i;
    for (i = 0; i < 3; ++i) {
        if (w[i] > PANDA_RT_R(0.0)) {
            p += err[i] * err[i];
        }
        if (w[3 + i] > PANDA_RT_R(0.0)) {
            o += err[3 + i] * err[3 + i];
        }
    }
    for (i = 0; i < 6; ++i) {
        e += (w[i] * err[i]) * (w[i] * err[i]);
    }
    res[0] = PANDA_RT_SQRT(p);
    res[1] = PANDA_RT_SQRT(o);
    res[2] = PANDA_RT_SQRT(e);
}

/* The damped step of n coordinates q from the pose error err and the 6 x n Jacobian jac
 * (column-major); see the top of this file. Only the rows of non-zero weight take part. Returns
 * |e - J~ dq|^2 / |e|^2, the share of e^T e the linear model leaves after the step before it is
 * clamped into the limits (1 where e = 0): clamped, a step that a limit stops for now would read
 * as no progress. */
panda_rt_real_t panda_rt_dls_step(int n, const panda_rt_real_t *q, const panda_rt_real_t err[6],
                          const panda_rt_real_t *jac, const panda_rt_real_t w[6],
                          const panda_rt_real_t *lower, const panda_rt_real_t *upper, panda_rt_real_t scale,
                          panda_rt_real_t damping_min, panda_rt_real_t *q_next)
{
    panda_rt_real_t e[6], jw[6 * PANDA_RT_N], step[PANDA_RT_N], lambda = PANDA_RT_R(0.0), energy, rest;
    panda_rt_real_t a[(6 > PANDA_RT_N ? 6 : PANDA_RT_N) * (6 > PANDA_RT_N ? 6 : PANDA_RT_N)];
    panda_rt_real_t b[6 > PANDA_RT_N ? 6 : PANDA_RT_N];
    int m = 0, i, j, r, k;
    /* the weighted active rows: e (m) and J~ (m x n, row-major) */
    for (r = 0; r < 6; ++r) {
        if (w[r] > PANDA_RT_R(0.0)) {
            e[m] = w[r] * err[r];
            for (i = 0; i < n; ++i) {
                jw[m * n + i] = w[r] * jac[6 * i + r];
            }
            ++m;
        }
    }
    /* a coordinate at a limit that the descent direction J~^T e pushes further out stays */
    for (i = 0; i < n; ++i) {
        step[i] = PANDA_RT_R(0.0);
        if (q[i] <= lower[i] || q[i] >= upper[i]) {
            panda_rt_real_t descent = PANDA_RT_R(0.0);
            for (r = 0; r < m; ++r) {
                descent += jw[r * n + i] * e[r];
            }
            if ((q[i] <= lower[i] && descent < PANDA_RT_R(0.0)) ||
                (q[i] >= upper[i] && descent > PANDA_RT_R(0.0))) {
                for (r = 0; r < m; ++r) {
                    jw[r * n + i] = PANDA_RT_R(0.0);
                }
            }
        }
    }
    for (r = 0; r < m; ++r) {
        lambda += e[r] * e[r];
    }
    energy = lambda;
    rest = energy;   /* (no step: all of it stays) */
    lambda = (PANDA_RT_R(0.5) * scale) * lambda + damping_min;
    if (n >= m) {
        /* (J~ J~^T + lambda I) y = e, dq = J~^T y */
        k = m;
        for (i = 0; i < m; ++i) {
            for (j = 0; j <= i; ++j) {
                panda_rt_real_t s = PANDA_RT_R(0.0);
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
        if (panda_rt_cholesky_solve(a, b, k)) {
            /* step[i] = sum over r of jw[r][i] b[r], r ascending, a row at a time */
            for (r = 0; r < m; ++r) {
                const panda_rt_real_t *row = jw + r * n, br = b[r];
                for (i = 0; i < n; ++i) {
                    step[i] += row[i] * br;
                }
            }
            /* e - J~ dq = e - J~ J~^T y = lambda y */
            rest = PANDA_RT_R(0.0);
            for (r = 0; r < m; ++r) {
                rest += (lambda * b[r]) * (lambda * b[r]);
            }
        }
    } else {
        /* (J~^T J~ + lambda I) dq = J~^T e */
        k = n;
        for (i = 0; i < n; ++i) {
            for (j = 0; j <= i; ++j) {
                panda_rt_real_t s = PANDA_RT_R(0.0);
                for (r = 0; r < m; ++r) {
                    s += jw[r * n + i] * jw[r * n + j];
                }
                if (i == j) {
                    s += lambda;
                }
                a[i * k + j] = s;
                a[j * k + i] = s;
            }
            b[i] = PANDA_RT_R(0.0);
            for (r = 0; r < m; ++r) {
                b[i] += jw[r * n + i] * e[r];
            }
        }
        if (panda_rt_cholesky_solve(a, b, k)) {
            for (i = 0; i < n; ++i) {
                step[i] = b[i];
            }
            rest = PANDA_RT_R(0.0);
            for (r = 0; r < m; ++r) {
                panda_rt_real_t d = e[r];
                for (i = 0; i < n; ++i) {
                    d -= jw[r * n + i] * step[i];
                }
                rest += d * d;
            }
        }
    }
    for (i = 0; i < n; ++i) {
        panda_rt_real_t x = q[i] + step[i];
        q_next[i] = x < lower[i] ? lower[i] : (x > upper[i] ? upper[i] : x);
    }
    return (energy > PANDA_RT_R(0.0)) ? rest / energy : PANDA_RT_R(1.0);
}

/* The IK's error of pose from target (both 4x4 column-major): p_target - p, then the rotation
 * vector of R_target R^T, exact for every angle in [0, pi]. Up to pi/2 its axis comes from the
 * skew part sin(angle) n. Beyond, that part vanishes again towards pi (a half turn would read as
 * no error), so the axis comes from the symmetric part (R + R^T)/2 - cos(angle) I =
 * (1 - cos(angle)) n n^T, pivoting on its largest diagonal entry; the skew part only picks the
 * sign. tripgen.solvers.dls.pose_error computes it operation for operation the same way. */
void panda_rt_pose_error(const panda_rt_real_t pose[16], const panda_rt_real_t target[16], panda_rt_real_t err[6])
{
    panda_rt_real_t m[9], v[3], diagonal[3], axis[3], s, c, angle, d;
    int i, j, k;
    for (i = 0; i < 3; ++i) {   /* m = R_target R^T, row-major */
        err[i] = target[12 + i] - pose[12 + i];
        for (j = 0; j < 3; ++j) {
            s = PANDA_RT_R(0.0);
            for (k = 0; k < 3; ++k) {
                s += target[4 * k + i] * pose[4 * k + j];
            }
            m[3 * i + j] = s;
        }
    }
    v[0] = PANDA_RT_R(0.5) * (m[7] - m[5]);
    v[1] = PANDA_RT_R(0.5) * (m[2] - m[6]);
    v[2] = PANDA_RT_R(0.5) * (m[3] - m[1]);
    s = PANDA_RT_SQRT(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    c = PANDA_RT_R(0.5) * (m[0] + m[4] + m[8] - PANDA_RT_R(1.0));
    angle = PANDA_RT_ATAN2(s, c);
    if (c > PANDA_RT_R(0.0)) {
        /* near 0 the factor angle / sin(angle) tends to 1 */
        d = s > PANDA_RT_LOG_FLOOR ? angle / s : PANDA_RT_R(1.0);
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
    d = (PANDA_RT_R(1.0) - c) * diagonal[k];
    d = PANDA_RT_SQRT(d > PANDA_RT_LOG_FLOOR ? d : PANDA_RT_LOG_FLOOR);
    for (i = 0; i < 3; ++i) {
        axis[i] = (i == k ? diagonal[i] : PANDA_RT_R(0.5) * (m[3 * i + k] + m[3 * k + i])) / d;
    }
    if (v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2] < PANDA_RT_R(0.0)) {
        for (i = 0; i < 3; ++i) {
            axis[i] = -axis[i];
        }
    }
    for (i = 0; i < 3; ++i) {
        err[3 + i] = angle * axis[i];
    }
}
