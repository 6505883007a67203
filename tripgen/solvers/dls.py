"""The damped Newton step of the IK: the step the C runtime (``tgrt_dls.c``) takes, operation for
operation in the same order, so the Python reference and the generated C (in double) take the
same iterates to the last bit.

Weighted Levenberg–Marquardt with error-dependent damping (after Sugihara 2011):

    e = W · err(pose(q), target)            err = (p_target − p, rotvec(R_target · Rᵀ))
    J̃ = W · J(q) over the m rows of non-zero weight (3 for position only), the columns of
        coordinates at a limit that the descent direction J̃ᵀe pushes further out set to zero
        (they stay where they are this step)
    λ = s · ½ eᵀe + λ_min      (s: the loop's damping scale, solvers/newton.py)
    Δq = J̃ᵀ (J̃ J̃ᵀ + λ I)⁻¹ e  (an m×m system), or the same step as (J̃ᵀJ̃ + λ I)⁻¹ J̃ᵀ e where
         fewer coordinates than rows: a k×k Cholesky solve, k = min(m, n), so a step costs what
         the Jacobian costs, linear in the coordinates
    q_next = clamp(q + Δq, lower, upper)

A system that is not numerically positive definite (λ_min = 0 at an exact singularity) gives no
step.  With no weight on orientation the orientation error is not needed and counts as 0.
"""
import math

import numpy as np

from ..linalg import cholesky_solve
from ..constants import LOG_FLOOR


def residuals(error, weights):
    """(position error, orientation error) over the axes of non-zero weight, and ``|W·err|``."""
    p = o = e = 0.0
    for i in range(3):
        if weights[i] > 0:
            p += error[i] * error[i]
        if weights[3 + i] > 0:
            o += error[3 + i] * error[3 + i]
    for i in range(6):
        e += (weights[i] * error[i]) * (weights[i] * error[i])
    return math.sqrt(p), math.sqrt(o), math.sqrt(e)


def damped_step(q, error, jac, weights, lower, upper, scale, damping_min):
    """``(q_next, remaining)`` of one step from the 6-vector ``error`` and the 6×n ``jac``, the
    damping ``scale · ½eᵀe + damping_min``: q_next (numpy), and ``|e − J̃·Δq|² / |e|²``, the
    share of ``eᵀe`` the linear model leaves after the step before it is clamped into the limits
    (1 where e = 0)."""
    q = [float(v) for v in q]
    n = len(q)
    lower, upper = [float(v) for v in lower], [float(v) for v in upper]
    e, jw = [], []
    for r in range(6):
        if weights[r] > 0:
            e.append(float(weights[r]) * float(error[r]))
            jw.append([float(weights[r]) * float(jac[r, i]) for i in range(n)])
    m = len(e)
    for i in range(n):
        if q[i] <= lower[i] or q[i] >= upper[i]:
            descent = 0.0
            for r in range(m):
                descent += jw[r][i] * e[r]
            if (q[i] <= lower[i] and descent < 0.0) or (q[i] >= upper[i] and descent > 0.0):
                for r in range(m):
                    jw[r][i] = 0.0
    damping = 0.0
    for r in range(m):
        damping += e[r] * e[r]
    energy = rest = damping   # (no step: all of it stays)
    damping = (0.5 * float(scale)) * damping + float(damping_min)
    step = [0.0] * n
    if n >= m:
        k, a, b = m, [0.0] * (m * m), list(e)
        for i in range(m):
            for j in range(i + 1):
                s = 0.0
                for r in range(n):
                    s += jw[i][r] * jw[j][r]
                if i == j:
                    s += damping
                a[i * k + j] = a[j * k + i] = s
        if cholesky_solve(a, b, k):
            for i in range(n):
                s = 0.0
                for r in range(m):
                    s += jw[r][i] * b[r]
                step[i] = s
            # e − J̃·Δq = e − J̃J̃ᵀ·y = λ·y
            rest = 0.0
            for r in range(m):
                rest += (damping * b[r]) * (damping * b[r])
    else:
        k, a, b = n, [0.0] * (n * n), [0.0] * n
        for i in range(n):
            for j in range(i + 1):
                s = 0.0
                for r in range(m):
                    s += jw[r][i] * jw[r][j]
                if i == j:
                    s += damping
                a[i * k + j] = a[j * k + i] = s
            for r in range(m):
                b[i] += jw[r][i] * e[r]
        if cholesky_solve(a, b, k):
            step = b
            rest = 0.0
            for r in range(m):
                d = e[r]
                for i in range(n):
                    d -= jw[r][i] * step[i]
                rest += d * d
    out = []
    for i in range(n):
        x = q[i] + step[i]
        out.append(lower[i] if x < lower[i] else (upper[i] if x > upper[i] else x))
    return np.array(out), (rest / energy if energy > 0.0 else 1.0)


def pose_error(pose, target):
    """The IK's error of ``pose`` from ``target`` (both 4×4 column-major, as 16-sequences): 6
    floats, ``p_target − p`` then the rotation vector of ``R_target·Rᵀ``, exact for every angle
    in [0, π].

    Up to π/2 the axis comes from the skew part ``sin θ · n``.  Beyond, that part vanishes again
    towards π (where ``sin θ ≈ 0`` would read as ``θ ≈ 0``: a half turn would look like no error),
    so the axis comes from the symmetric part ``(R + Rᵀ)/2 − cos θ·I = (1 − cos θ)·n nᵀ``, pivoting
    on its largest diagonal entry; the skew part only picks the sign (either is right at π).
    The C runtime (``tgrt_dls.c``) computes it operation for operation the same way.
    """
    error = [0.0] * 6
    m = [0.0] * 9   # R_target · Rᵀ, row-major
    for i in range(3):
        error[i] = target[12 + i] - pose[12 + i]
        for j in range(3):
            s = 0.0
            for k in range(3):
                s += target[4 * k + i] * pose[4 * k + j]
            m[3 * i + j] = s
    v = [0.5 * (m[7] - m[5]), 0.5 * (m[2] - m[6]), 0.5 * (m[3] - m[1])]
    s = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    c = 0.5 * (m[0] + m[4] + m[8] - 1.0)
    angle = math.atan2(s, c)
    if c > 0.0:
        # near 0 the factor angle / sin(angle) tends to 1
        scale = angle / s if s > LOG_FLOOR else 1.0
        for i in range(3):
            error[3 + i] = scale * v[i]
        return error
    # B = (R + Rᵀ)/2 − c·I = (1 − c)·n nᵀ: its column k is (1 − c)·n_k·n, and B_kk = (1 − c)·n_k²,
    # so n = B[:, k] / sqrt((1 − c)·B_kk) for the pivot k of largest B_kk (≥ (1 − c)/3)
    diagonal = [m[0] - c, m[4] - c, m[8] - c]
    k = 0 if diagonal[0] >= diagonal[1] and diagonal[0] >= diagonal[2] else \
        (1 if diagonal[1] >= diagonal[2] else 2)
    column = [diagonal[i] if i == k else 0.5 * (m[3 * i + k] + m[3 * k + i]) for i in range(3)]
    d = (1.0 - c) * diagonal[k]
    d = math.sqrt(d if d > LOG_FLOOR else LOG_FLOOR)
    axis = [column[i] / d for i in range(3)]
    if v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2] < 0.0:
        axis = [-a for a in axis]
    for i in range(3):
        error[3 + i] = angle * axis[i]
    return error


def _error(functions, q, vc, target, weights):
    """The pose error the step sees (from the pose, as the C runtime computes it), orientation
    rows 0 when no orientation weight is set; and the Jacobian."""
    jac, pose = (np.array(v, dtype=float) for v in functions.kinematics(q, vc))
    target = np.asarray(target, dtype=float)
    if weights[3] > 0 or weights[4] > 0 or weights[5] > 0:
        error = np.array(pose_error([float(v) for v in pose.ravel(order="F")],
                                    [float(v) for v in target.ravel(order="F")]))
    else:
        error = np.concatenate([target[:3, 3] - pose[:3, 3], np.zeros(3)])
    return error, jac


def terms(functions, q, vc, target, weights):
    """``(error, jac, residuals)`` at ``q``: what a step from q needs, and how far q is."""
    error, jac = _error(functions, q, vc, target, weights)
    with np.errstate(all="ignore"):   # an overflow shows as a non-finite residual
        return error, jac, residuals(error, weights)


def residual(functions, q, vc, target, weights):
    """(position error, orientation error, weighted error norm) at ``q``."""
    return residuals(_error(functions, q, vc, target, weights)[0], weights)
