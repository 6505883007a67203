"""Closure equations: mappings derived from ``g(virtual, actuated) = 0``.

A :class:`ClosureEquation` holds a casadi-traceable residual function.  tripgen derives both
mappings of a KinematicGroup from it by a bounded damped Gauss–Newton iteration on the unknown side,
started from a warm start.

Branch rule: a mechanism keeps its assembly mode.  A solve starts from the warm start (a group
passes its current state; the first solve starts from the values the virtual chain and
``actuated_state`` were built with) and accepts a solution only where the Jacobian of ``g`` with
respect to the unknowns has the same determinant sign as at the warm start (where it is square):
switching modes means passing through a singularity, which a real mechanism cannot do without
disassembly.  If the direct solve fails or lands in another mode and the other side's previous
state is known, the change is followed in 2, 4, then 8 equal sub-steps (continuation).  No solution
within the iteration bound raises :class:`tripgen.errors.ClosureError`: the state is one the
mechanism cannot take from where it is.
"""
import warnings

import casadi
import numpy as np

from ..errors import ClosureError, ModelError


def gauss_newton(residual_and_jacobian, x0, tolerance, max_iterations):
    """Damped Gauss–Newton (Levenberg–Marquardt) on ``r(x) = 0`` from ``x0``.

    Returns ``(x, residual_norm, iterations)``.  The damping grows when a step does not reduce the
    residual and shrinks when it does, so the iteration is bounded and never divides by zero.  Once
    the residual is within ``tolerance`` up to two more steps polish it (Newton converges
    quadratically there), so the solution is accurate to rounding, not just to the tolerance.
    """
    x = np.array(x0, dtype=float)
    r, jac = residual_and_jacobian(x)
    norm = float(np.linalg.norm(r))
    damping = 1e-9
    polish = 2
    for iteration in range(1, max_iterations + 1):
        if norm <= tolerance:
            if polish == 0 or norm == 0.0:
                return x, norm, iteration - 1
            polish -= 1
        jtj = jac.T @ jac
        scale = max(1.0, float(np.max(np.abs(np.diag(jtj)))) if jtj.size else 1.0)
        step = np.linalg.solve(jtj + damping * scale * np.eye(x.size), jac.T @ r)
        candidate = x - step
        r_new, jac_new = residual_and_jacobian(candidate)
        norm_new = float(np.linalg.norm(r_new))
        if np.isfinite(norm_new) and norm_new < norm:
            x, r, jac, norm = candidate, r_new, jac_new, norm_new
            damping = max(damping * 0.1, 1e-12)
        elif norm <= tolerance:
            return x, norm, iteration
        else:
            damping = min(damping * 100.0, 1e12)
    return x, norm, max_iterations


class ClosureEquation:
    """A closure equation ``g(virtual, actuated) = 0`` of one KinematicGroup.

    Args:
        residual: ``residual(virtual, actuated)`` with ``virtual = {transformation: {key: value}}``
            and ``actuated = {name: value}``; returns a sequence (or casadi column) of residuals.  It
            must run on casadi SX symbols (use casadi or ``tripgen.utility`` maths, not ``math``).
        tolerance: a solve has converged when the residual's 2-norm is at most this.
        max_iterations: bound of the Gauss–Newton iteration of one solve.
    """

    def __init__(self, residual, tolerance=1e-12, max_iterations=60):
        if not callable(residual):
            raise ModelError(f"ClosureEquation: residual must be callable, got {residual!r}")
        self.residual = residual
        self.tolerance = float(tolerance)
        self.max_iterations = int(max_iterations)
        self._functions = None
        self._owner = "closure equation"

    def __deepcopy__(self, memo):  # immutable once bound: robots built from one group share it
        return self

    def bind(self, owner, virtual_keys, actuated_names, initial):
        """A copy bound to one group: the residual traced on symbols of its coordinates; called by KinematicGroup
        with ``initial = (virtual vector, actuated vector)`` of the group's initial state."""
        bound = ClosureEquation(self.residual, self.tolerance, self.max_iterations)
        bound._owner = owner
        v = casadi.SX.sym("v", len(virtual_keys))
        a = casadi.SX.sym("a", len(actuated_names))
        virtual = {}
        for i, (trafo, key) in enumerate(virtual_keys):
            virtual.setdefault(trafo, {})[key] = v[i]
        actuated = {name: a[i] for i, name in enumerate(actuated_names)}
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", FutureWarning)
                g = casadi.vertcat(*[casadi.SX(e) for e in _as_list(self.residual(virtual, actuated))])
        except Exception as exc:  # user code: report what failed, not where inside casadi
            raise ModelError(f"{owner}: the closure residual cannot be evaluated on casadi "
                             f"symbols ({type(exc).__name__}: {exc}); write it with casadi or "
                             f"tripgen.utility functions") from exc
        if g.numel() == 0:
            raise ModelError(f"{owner}: the closure residual returned no equations")
        # math.sin and friends silently turn casadi symbols into NaN
        at_start = np.array(casadi.Function("g0", [v, a], [g])(initial[0], initial[1]), dtype=float)
        if not np.all(np.isfinite(at_start)):
            raise ModelError(f"{owner}: the closure residual is NaN on casadi symbols at the "
                             f"initial state; write it with casadi or tripgen.utility functions "
                             f"(math functions turn casadi symbols into NaN)")
        bound.virtual_keys, bound.actuated_names = list(virtual_keys), list(actuated_names)
        bound.symbols = (v, a)
        bound.expression = g
        bound._functions = {
            "virtual": casadi.Function("closure_v", [v, a], [g, casadi.jacobian(g, v)]),
            "actuated": casadi.Function("closure_a", [a, v], [g, casadi.jacobian(g, a)]),
            "derivatives": casadi.Function("closure_d", [v, a],
                                           [casadi.jacobian(g, v), casadi.jacobian(g, a)]),
        }
        return bound

    def _mode(self, unknown, x, fixed):
        """Sign of det(∂g/∂unknown) (None where ∂g/∂unknown is not square)."""
        _, jac = self._functions[unknown](x, fixed)
        jac = np.array(jac, dtype=float)
        if jac.shape[0] != jac.shape[1]:
            return None
        return np.sign(np.linalg.det(jac))

    def _newton(self, unknown, warm, fixed, mode):
        func = self._functions[unknown]

        def residual_and_jacobian(x):
            r, j = func(x, fixed)
            return np.array(r, dtype=float).ravel(), np.array(j, dtype=float)

        x, norm, _ = gauss_newton(residual_and_jacobian, warm, self.tolerance, self.max_iterations)
        ok = norm <= self.tolerance and np.all(np.isfinite(x)) and \
            (mode is None or mode == 0 or self._mode(unknown, x, fixed) == mode)
        return (x if ok else None), norm

    def _solve(self, unknown, warm, fixed, previous_fixed, what):
        warm, fixed = np.asarray(warm, dtype=float), np.asarray(fixed, dtype=float)
        start = fixed if previous_fixed is None else np.asarray(previous_fixed, dtype=float)
        mode = self._mode(unknown, warm, start)
        x, norm = self._newton(unknown, warm, fixed, mode)
        if x is None and previous_fixed is not None:
            for pieces in (2, 4, 8):
                x = warm
                for k in range(1, pieces + 1):
                    x, norm = self._newton(unknown, x, start + (fixed - start) * k / pieces, mode)
                    if x is None:
                        break
                if x is not None:
                    break
        if x is None:
            raise ClosureError(f"{self._owner}: the closure equation has no solution in the "
                               f"mechanism's assembly mode near the warm start for {what} "
                               f"(residual {norm:.3g}): the mechanism cannot take this state")
        return x

    def solve_virtual(self, actuated_vector, warm_virtual_vector, previous_actuated=None):
        """Virtual coordinates (vector in ``virtual_keys`` order) for the given actuated ones,
        from the warm start (the virtual state at ``previous_actuated``, if known)."""
        return self._solve("virtual", warm_virtual_vector, actuated_vector, previous_actuated,
                           f"actuated state {dict(zip(self.actuated_names, actuated_vector))}")

    def solve_actuated(self, virtual_vector, warm_actuated_vector, previous_virtual=None):
        """Actuated coordinates for the given virtual ones (see :meth:`solve_virtual`)."""
        return self._solve("actuated", warm_actuated_vector, virtual_vector, previous_virtual,
                           f"virtual state {dict(zip(self.virtual_keys, virtual_vector))}")

    def virtual_derivative(self, virtual_vector, actuated_vector):
        """``d virtual / d actuated`` at a solution, by the implicit function theorem."""
        g_v, g_a = self._functions["derivatives"](virtual_vector, actuated_vector)
        g_v, g_a = np.array(g_v, dtype=float), np.array(g_a, dtype=float)
        return -np.linalg.lstsq(g_v, g_a, rcond=None)[0]


def _as_list(value):
    if isinstance(value, (casadi.SX, casadi.MX, casadi.DM)):
        return [value[i] for i in range(value.numel())]
    if isinstance(value, np.ndarray):
        return list(value.ravel())
    return list(value)
