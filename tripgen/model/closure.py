"""Closure equations: mappings derived from ``g(virtual, actuated) = 0``.

A :class:`ClosureEquation` holds a casadi-traceable residual function.  tripgen derives both
mappings of a KinematicGroup from it by a bounded damped Gauss–Newton iteration on the unknown side,
started from a warm start.

Branch rule: a mechanism keeps its assembly mode.  A solve starts from the warm start (a group
passes its current state; the first solve starts from the values the virtual chain and
``actuated_state`` were built with) and accepts a solution only in the warm start's assembly mode:
the same sign of ``det(∂g/∂unknowns)`` where that Jacobian is square, or, with more equations than
unknowns, the same signs of each unknown's dominant entry of it (see ``_assembly_mode``).
Switching modes means passing through a singularity, which a real mechanism cannot do without
disassembly.  If the direct solve fails or lands in another mode and the other side's previous
state is known, the change is followed in 2, 4, then 8 equal sub-steps (continuation).  A solution
outside the group's limits (beyond a slack of ``LIMIT_SLACK``, within which it is clamped) is no
solution: a warm start only chooses among solutions inside the limits.  Where the warm start finds
none, the solve starts again from the state the group was built in and follows the change from
there (the same fallback as a solve without a warm start).  No solution within the iteration bound
raises :class:`tripgen.errors.ClosureError`: the state is one the mechanism cannot take.
"""
import copy
import math

import numpy as np

from ..constants import CLOSURE_SOLVE, LIMIT_SLACK
from ..errors import ClosureError, ModelError
from ..linalg import damped_gauss_newton_candidate
from . import backend


def gauss_newton(evaluate, x0, tolerance, max_iterations):
    """Damped Gauss–Newton (Levenberg–Marquardt) on ``g(x) = 0`` from ``x0``.

    ``evaluate(x)`` is ``(|g|, g, ∂g/∂x column-major, signature)`` at ``x``: one kernel call per
    iterate gives the residual, the step (:func:`tripgen.linalg.damped_gauss_newton_candidate`)
    and the assembly-mode signature.  Returns ``(x, evaluation at x, iterations)``.  The damping
    grows when a step does not reduce the residual and shrinks when it does, so the iteration is
    bounded and never divides by zero.  Once the residual is within ``tolerance`` up to
    ``CLOSURE_SOLVE["polish"]`` more steps polish it (Newton converges quadratically there), so
    the solution is accurate to rounding, not just to the tolerance.  The C runtime
    (``tgrt_closure.c``) runs the same loop operation for operation.
    """
    x = [float(v) for v in x0]
    at = evaluate(x)
    damping = CLOSURE_SOLVE["damping_start"]
    polish = CLOSURE_SOLVE["polish"]
    for iteration in range(1, max_iterations + 1):
        if at[0] <= tolerance:
            if polish == 0 or at[0] == 0.0:
                return x, at, iteration - 1
            polish -= 1
        candidate = damped_gauss_newton_candidate(x, at[1], at[2], damping)
        new = None if candidate is None else evaluate(candidate)
        if new is not None and math.isfinite(new[0]) and new[0] < at[0]:
            x, at = candidate, new
            damping = max(damping * CLOSURE_SOLVE["damping_down"], CLOSURE_SOLVE["damping_min"])
        elif at[0] <= tolerance:
            return x, at, iteration
        else:
            damping = min(damping * CLOSURE_SOLVE["damping_up"], CLOSURE_SOLVE["damping_max"])
    return x, at, max_iterations


class ClosureEquation:
    """A closure equation ``g(virtual, actuated) = 0`` of one KinematicGroup.

    Args:
        residual: ``residual(virtual, actuated)`` with ``virtual = {transformation: {key: value}}``
            and ``actuated = {name: value}``; returns a sequence (or casadi column) of residuals.  It
            must run on casadi SX symbols (use casadi or ``tripgen.utility`` maths, not ``math``).
        tolerance: a solve has converged when the residual's 2-norm is at most this.
        max_iterations: bound of the Gauss–Newton iteration of one solve.

    The equation holds numbers only.  Bound to a group, it gets its ``system`` from the symbolic
    layer (the residual traced, and the kernels each solve evaluates:
    :class:`tripgen.symbolic.closure_system.ClosureSystem`).
    """

    def __init__(self, residual, tolerance=1e-12, max_iterations=60):
        if not callable(residual):
            raise ModelError(f"ClosureEquation: residual must be callable, got {residual!r}")
        self.residual = residual
        self.tolerance = float(tolerance)
        self.max_iterations = int(max_iterations)
        self.system = None
        self.owner = "closure equation"
        self.initial = None
        self.bounds = {}

    def __deepcopy__(self, memo):
        """A copy with its own limits; the residual and the traced system (immutable) are
        shared, so robots built from one group do not trace it again."""
        twin = copy.copy(self)
        twin.initial = copy.deepcopy(self.initial, memo)
        twin.bounds = copy.deepcopy(self.bounds, memo)
        return twin

    def bind(self, owner, virtual_keys, actuated_names, initial):
        """A copy bound to one group, with its system traced on symbols of the group's
        coordinates; called by KinematicGroup with ``initial = (virtual vector, actuated vector)``
        of the group's initial state."""
        bound = ClosureEquation(self.residual, self.tolerance, self.max_iterations)
        bound.owner = owner
        bound.virtual_keys, bound.actuated_names = list(virtual_keys), list(actuated_names)
        bound.initial = {"virtual": np.array(initial[0], dtype=float),
                         "actuated": np.array(initial[1], dtype=float)}
        bound.bounds = {side: (np.full(len(initial[i]), -math.inf),
                               np.full(len(initial[i]), math.inf))
                        for i, side in enumerate(("virtual", "actuated"))}
        bound.system = backend.layer().closure_system(bound, self.residual)
        return bound

    def set_bounds(self, virtual_bounds, actuated_bounds):
        """The group's limits, ``(lower, upper)`` vectors for each side: solutions outside them
        are not solutions."""
        self.bounds = {"virtual": tuple(np.array(b, dtype=float) for b in virtual_bounds),
                       "actuated": tuple(np.array(b, dtype=float) for b in actuated_bounds)}

    def signature_size(self, unknown):
        """Entries of the assembly-mode signature when solving for ``unknown`` (0: none)."""
        return self.system.signature_size(unknown)

    def _evaluate(self, unknown, x, fixed):
        return self.system.evaluate(unknown, x, fixed)

    def _within_bounds(self, unknown, x, fixed):
        """``x`` clamped into the limits if it is inside them up to the slack and still closes
        the chain there, else None."""
        x = np.array(x, dtype=float)
        lower, upper = self.bounds[unknown]
        slack = LIMIT_SLACK["double"]
        if np.any(x < lower - slack * (1.0 + np.abs(lower))) or \
                np.any(x > upper + slack * (1.0 + np.abs(upper))):
            return None
        if np.all((x >= lower) & (x <= upper)):
            return x
        x = np.clip(x, lower, upper)
        return x if self._evaluate(unknown, x, fixed)[0] <= self.tolerance else None

    def _mode(self, unknown, x, fixed):
        """The assembly-mode signs at ``(x, fixed)`` (None where the mode is not defined)."""
        if self.signature_size(unknown) == 0:
            return None
        return np.sign(self._evaluate(unknown, x, fixed)[3])

    def _newton(self, unknown, warm, fixed, mode):
        x, at, _ = gauss_newton(lambda x: self._evaluate(unknown, x, fixed), warm,
                                self.tolerance, self.max_iterations)
        ok = at[0] <= self.tolerance and np.all(np.isfinite(x)) and \
            (mode is None or _same_mode(mode, np.sign(at[3])))
        return (self._within_bounds(unknown, x, fixed) if ok else None), at[0]

    def _follow(self, unknown, warm, fixed, previous_fixed):
        """Solve from ``warm``, then by continuation from ``previous_fixed`` (if given)."""
        start = fixed if previous_fixed is None else previous_fixed
        mode = self._mode(unknown, warm, start)
        x, norm = self._newton(unknown, warm, fixed, mode)
        if x is None and previous_fixed is not None:
            pieces = 2
            while pieces <= CLOSURE_SOLVE["max_pieces"]:
                x = warm
                for k in range(1, pieces + 1):
                    x, norm = self._newton(unknown, x, start + (fixed - start) * k / pieces, mode)
                    if x is None:
                        break
                if x is not None:
                    break
                pieces *= 2
        return x, norm

    def _solve(self, unknown, warm, fixed, previous_fixed, what):
        warm, fixed = np.asarray(warm, dtype=float), np.asarray(fixed, dtype=float)
        previous_fixed = None if previous_fixed is None else \
            np.asarray(previous_fixed, dtype=float)
        x, norm = self._follow(unknown, warm, fixed, previous_fixed)
        initial_x = self.initial[unknown]
        initial_fixed = self.initial["actuated" if unknown == "virtual" else "virtual"]
        if x is None and not (np.array_equal(warm, initial_x) and previous_fixed is not None
                              and np.array_equal(previous_fixed, initial_fixed)):
            x, norm = self._follow(unknown, initial_x, fixed, initial_fixed)
        if x is None:
            raise ClosureError(f"{self.owner}: the closure equation has no solution inside the "
                               f"limits in the mechanism's assembly mode for {what} "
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
        g_v, g_a = self.system.derivatives(virtual_vector, actuated_vector)
        return -np.linalg.lstsq(g_v, g_a, rcond=None)[0]


def _same_mode(expected, found):
    """True unless an entry whose expected sign is known has changed sign."""
    return bool(np.all((expected == 0) | (found == expected)))
