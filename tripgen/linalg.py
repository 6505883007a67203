"""Small dense linear algebra on Python lists, written operation for operation as the C runtime
does it (``tgrt_util.c``: the Cholesky solve; ``tgrt_closure.c``: the closure step, with the norm
of ``tgrt_closure_internal.h``), so the Python reference and the generated C (in double) agree to
the last bit."""
import math


def cholesky_solve(a, b, k):
    """Solve ``a x = b`` in place (lists; ``a`` row-major k×k, overwritten by its factor);
    False if ``a`` is not numerically positive definite."""
    for j in range(k):
        d = a[j * k + j]
        for l in range(j):
            d -= a[j * k + l] * a[j * k + l]
        if not d > 0.0 or not math.isfinite(d):
            return False
        d = math.sqrt(d)
        a[j * k + j] = d
        for i in range(j + 1, k):
            s = a[i * k + j]
            for l in range(j):
                s -= a[i * k + l] * a[j * k + l]
            a[i * k + j] = s / d
    for i in range(k):
        s = b[i]
        for l in range(i):
            s -= a[i * k + l] * b[l]
        b[i] = s / a[i * k + i]
    for i in range(k - 1, -1, -1):
        s = b[i]
        for l in range(i + 1, k):
            s -= a[l * k + i] * b[l]
        b[i] = s / a[i * k + i]
    return True


def damped_gauss_newton_candidate(x, g, jac, damping):
    """``x − (JᵀJ + damping·s·I)⁻¹ Jᵀ g`` with ``s = max(1, max diag JᵀJ)`` (the damping is
    relative to the problem's scale): a list, or None where the damped system is not numerically
    positive definite.  ``jac`` is ``∂g/∂x`` column-major (``jac[i·len(g) + r] = ∂g_r/∂x_i``)."""
    nx, ng = len(x), len(g)
    a = [0.0] * (nx * nx)
    b = [0.0] * nx
    scale = 1.0
    for i in range(nx):
        for j in range(i + 1):   # the lower triangle: all that the Cholesky factor reads
            s = 0.0
            for r in range(ng):
                s += jac[i * ng + r] * jac[j * ng + r]
            a[i * nx + j] = s
        if a[i * nx + i] > scale:
            scale = a[i * nx + i]
    for i in range(nx):
        a[i * nx + i] += damping * scale
        s = 0.0
        for r in range(ng):
            s += jac[i * ng + r] * g[r]
        b[i] = s
    if not cholesky_solve(a, b, nx):
        return None
    return [x[i] - b[i] for i in range(nx)]


def norm_2(values):
    """The 2-norm, summed in order."""
    s = 0.0
    for v in values:
        s += v * v
    return math.sqrt(s)
