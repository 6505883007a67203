"""The damped Newton step of the IK, in numpy: the step the C runtime (``tgrt_ik.c``) takes.

Weighted Levenberg–Marquardt with error-dependent damping (after Sugihara 2011):

    e = W · err(pose(q), target)            err = (p_target − p, rotvec(R_target · Rᵀ))
    J̃ = W · J(q), the columns of coordinates at a limit that the descent direction J̃ᵀe pushes
        further out set to zero (they stay where they are this step)
    λ = ½ eᵀe + λ_min
    Δq = J̃ᵀ (J̃ J̃ᵀ + λ I)⁻¹ e   over the m rows of non-zero weight (3 for position only), or the
         same step as (J̃ᵀJ̃ + λ I)⁻¹ J̃ᵀ e where fewer coordinates than rows: a k×k system,
         k = min(m, n), so a step costs what the Jacobian costs, linear in the coordinates
    q_next = clamp(q + Δq, lower, upper)

A system that is not numerically positive definite (λ_min = 0 at an exact singularity) gives no
step.
"""
import numpy as np


def residuals(error, weights):
    """(position error, orientation error) over the axes of non-zero weight, and ``|W·err|``."""
    active = weights > 0
    return np.array([np.sqrt(np.sum(np.where(active[:3], error[:3] ** 2, 0.0))),
                     np.sqrt(np.sum(np.where(active[3:], error[3:] ** 2, 0.0))),
                     np.sqrt(np.sum((weights * error) ** 2))])


def cholesky_solve(a, b):
    """``x`` with ``a x = b`` for symmetric ``a``, or None if ``a`` is not positive definite."""
    try:
        factor = np.linalg.cholesky(a)
    except np.linalg.LinAlgError:
        return None
    if not np.all(np.isfinite(factor)):
        return None
    y = np.linalg.solve(factor, b)
    return np.linalg.solve(factor.T, y)


def damped_step(q, error, jac, weights, lower, upper, damping_min):
    """``q_next`` of one step from the 6-vector ``error`` and the 6×n ``jac`` (see above)."""
    e = weights * error
    j = weights[:, None] * jac
    descent = j.T @ e
    stuck = ((q <= lower) & (descent < 0)) | ((q >= upper) & (descent > 0))
    j = j * np.where(stuck, 0.0, 1.0)[None, :]
    rows = weights > 0
    j_a, e_a = j[rows], e[rows]
    damping = 0.5 * float(e @ e) + damping_min
    m, n = j_a.shape
    step = np.zeros(n)
    if n >= m:
        y = cholesky_solve(j_a @ j_a.T + damping * np.eye(m), e_a)
        if y is not None:
            step = j_a.T @ y
    else:
        y = cholesky_solve(j_a.T @ j_a + damping * np.eye(n), j_a.T @ e_a)
        if y is not None:
            step = y
    return np.minimum(np.maximum(q + step, lower), upper)


def step(functions, q, vc, target, weights, lower, upper, damping_min):
    """One step of ``functions`` (an IKFunctions): ``(q_next, residuals at q)``."""
    error, jac = (np.array(v, dtype=float) for v in functions.terms(q, vc, target))
    error = error.ravel()
    with np.errstate(all="ignore"):   # an overflow shows as a non-finite residual
        return damped_step(np.asarray(q, dtype=float), error, jac, weights, lower, upper,
                           damping_min), residuals(error, weights)


def residual(functions, q, vc, target, weights):
    """(position error, orientation error, weighted error norm) at ``q``."""
    error = np.array(functions.error(q, vc, target), dtype=float).ravel()
    with np.errstate(all="ignore"):
        return residuals(error, np.asarray(weights, dtype=float))
