"""The damped least-squares (Levenberg–Marquardt) IK solver: the algorithm the generated C runs.

Each step is ``tripgen.solvers.dls.damped_step`` on the kernels of ``IKFunctions``; this module
is the loop around it, which the C runtime (``tgrt_ik.c``) runs the same:

1. Attempt 0 starts from the seed clamped into the limits; attempt ``k ≥ 1`` from point ``k`` of a
   Halton sequence over the limits box (``[-π, π]`` where unbounded) — deterministic restarts.
2. An attempt iterates at most ``max_iterations`` steps, Levenberg–Marquardt fashion: a trial
   step from q (damping ``scale · ½eᵀe + λ_min``, ``scale`` from ``DAMPING_SCALE["start"]``, on
   a chain with closures from and never below ``DAMPING_SCALE["closed"]``) is
   taken where it lowers the weighted error, and the scale then falls (``"down"``); else q stays
   and the scale rises (``"up"``), so the error never grows and no step oscillates across a
   singularity.  After each step unbounded revolute coordinates are wrapped into [−π, π),
   quaternion joints are normalised, and closure groups are re-solved from the previous state (a
   step the mechanism cannot take is halved, up to ``max_halvings`` times).
3. It ends when both residuals are within the tolerances (converged), or it stalls: the weighted
   error has not fallen below ``(1 − stall_ratio)`` of its best value in ``stall_iterations``
   steps, or a step (after the first) would not lower it by ``stall_ratio`` by the linear model
   -- q is then a stationary point of the error, a local minimum or held by a limit.  A stalled
   attempt is followed by the next restart, up to ``max_restarts``.
4. The state with the smallest weighted error over all attempts is returned; its residuals are
   evaluated, not assumed.
"""
import math

import numpy as np

from ..constants import DAMPING_SCALE, FULL_POSE_COORDINATES, IK_DEFAULTS
from ..errors import ModelError
from ..model import Robot
from ..symbolic.ik import actuated_coordinates, groups_on_chain
from . import dls
from .base import Solver
from .targets import box_point, halton, sampling_box


class NewtonSolver(Solver):
    """Damped least-squares IK with limits, per-axis weights and deterministic restarts.

    Options (``options={...}``): ``max_iterations`` (per attempt, 100), ``max_restarts`` (20),
    ``tolerance_position`` (1e-9 m), ``tolerance_orientation`` (1e-9 rad), ``damping`` (the
    damping floor λ_min, 1e-9), ``stall_iterations`` (10), ``stall_ratio`` (0.01),
    ``max_halvings`` (8).
    """

    name = "newton"
    default_options = dict(IK_DEFAULTS["double"])   # the generated C's defaults, in double

    def __init__(self, robot, endeffector, orientation=None, update_robot=False, options=None,
                 weights=None):
        """``orientation`` None (the default): as the generated C with ``options`` NULL -- the
        full pose where six or more coordinates move the end effector, else position only."""
        if orientation is None and isinstance(robot, Robot):
            orientation = len(actuated_coordinates(robot, groups_on_chain(
                robot, endeffector))) >= FULL_POSE_COORDINATES
        super().__init__(robot, endeffector, bool(orientation), update_robot, options, weights)

    def _solve(self, functions, target, weights, seed):
        opts = self.options
        lower, upper = functions.lower, functions.upper
        box_lo, box_hi = sampling_box(lower, upper)
        tol_p, tol_o = self.tolerances()
        vc_start, q_start = functions.initial_vc(), functions.initial_q()
        max_iterations = int(opts["max_iterations"])
        best = None          # (weighted error, q, vc)
        overflow = False     # the weighted error of a state the mechanism takes was not finite
        iterations = restarts = 0
        for attempt in range(int(opts["max_restarts"]) + 1):
            if attempt == 0:
                q = np.clip(seed, lower, upper)
            else:
                restarts += 1
                q = box_point(box_lo, box_hi, halton(attempt, len(lower)))
            q = self._project(functions, q)
            vc = functions.solve_closures(q, vc_start, q_start)
            if vc is None:
                continue
            error, jac, res = dls.terms(functions, q, vc, target, weights)
            if not math.isfinite(res[2]):
                # an overflow, unless a mapping is outside its domain (its value is NaN)
                overflow = overflow or not functions.mapped or bool(np.all(np.isfinite(
                    np.array(functions.virtual_of(q, vc), dtype=float))))
                continue
            scale = DAMPING_SCALE["closed" if functions.vc_groups else "start"]
            scale_floor = DAMPING_SCALE["closed" if functions.vc_groups else "min"]
            stall_best, stall_count = res[2], 0
            for iteration in range(max_iterations + 1):
                position, orientation, weighted = res
                if best is None or weighted < best[0]:
                    best = (weighted, q.copy(), vc.copy())
                if position <= tol_p and orientation <= tol_o:
                    return self.make_result(functions, q, vc, target, weights, iterations,
                                            restarts, "converged", bool(functions.quaternions))
                if iteration > 0:
                    if weighted < (1.0 - opts["stall_ratio"]) * stall_best:
                        stall_best, stall_count = weighted, 0
                    else:
                        stall_count += 1
                        if stall_count >= opts["stall_iterations"]:
                            break
                if iteration == max_iterations:
                    break
                # a trial step, taken where it lowers the weighted error (the damping then
                # falls), else q stays and the damping rises (a step that overflows, too); where
                # by the linear model it would not lower the error by the stall ratio, q is a
                # stationary point of the error (a local minimum, or a limit holds it): it stalls
                with np.errstate(all="ignore"):
                    q_new, remaining = dls.damped_step(q, error, jac, weights, lower, upper,
                                                       scale, opts["damping"])
                if iteration > 0 and remaining > (1.0 - opts["stall_ratio"]) * (
                        1.0 - opts["stall_ratio"]):
                    break
                iterations += 1
                q_new = self._project(functions, np.array(q_new, dtype=float).ravel())
                q_new, vc_new = self._close(functions, q, q_new, vc)
                if q_new is None:
                    break
                error_new, jac_new, res_new = dls.terms(functions, q_new, vc_new, target,
                                                        weights)
                if math.isfinite(res_new[2]) and res_new[2] < weighted:
                    q, vc, error, jac, res = q_new, vc_new, error_new, jac_new, res_new
                    scale = max(scale * DAMPING_SCALE["down"], scale_floor)
                else:
                    scale = min(scale * DAMPING_SCALE["up"], DAMPING_SCALE["max"])
        if best is None and overflow:
            raise ModelError(f"{self.owner}: the weighted error overflows (target or weights too "
                             f"large for floating point)")
        if best is None:
            return self.make_result(functions, np.clip(seed, lower, upper), vc_start, target,
                                    weights, iterations, restarts, "unreachable_seed",
                                    bool(functions.quaternions))
        return self.make_result(functions, best[1], best[2], target, weights, iterations,
                                restarts, "not_converged", bool(functions.quaternions))

    @staticmethod
    def _project(functions, q):
        """Wrap unbounded angles into [−π, π) and normalise quaternion joints."""
        if not functions.wrapped and not functions.quaternions:
            return np.array(q, dtype=float)
        return np.array(functions.project(q), dtype=float).ravel()

    def _close(self, functions, q, q_new, vc):
        """Re-solve the closure groups at ``q_new``, halving the step while they cannot close."""
        if not functions.vc_groups:
            return q_new, vc
        for _ in range(int(self.options["max_halvings"]) + 1):
            vc_new = functions.solve_closures(q_new, vc, q)
            if vc_new is not None:
                return q_new, vc_new
            q_new = 0.5 * (q + q_new)
        return None, None
