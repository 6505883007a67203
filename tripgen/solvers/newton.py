"""The damped least-squares (Levenberg–Marquardt) IK solver: the algorithm the generated C runs.

Each step is ``tripgen.solvers.dls.step`` on the kernels of ``IKFunctions``; this module is the loop
around it, which the C runtime (``tgrt_ik.c``) runs the same:

1. Attempt 0 starts from the seed clamped into the limits; attempt ``k ≥ 1`` from point ``k`` of a
   Halton sequence over the limits box (``[-π, π]`` where unbounded) — deterministic restarts.
2. An attempt iterates at most ``max_iterations`` steps.  After each step unbounded revolute
   coordinates are wrapped into [−π, π), quaternion joints are normalised, and closure groups are
   re-solved from the previous state (a step the mechanism cannot take is halved, up to
   ``max_halvings`` times).
3. It ends when both residuals are within the tolerances (converged), or it stalls: the weighted
   error has not fallen below ``(1 − stall_ratio)`` of its best value in ``stall_iterations``
   steps.  A stalled attempt is followed by the next restart, up to ``max_restarts``.
4. The state with the smallest weighted error over all attempts is returned; its residuals are
   evaluated, not assumed.
"""
import math

import numpy as np

from ..constants import FULL_POSE_COORDINATES, IK_DEFAULTS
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
                # (q may be None here: the last attempt's step left where the chain closes)
                q = box_point(box_lo, box_hi, halton(attempt, len(lower)))
            q = self._project(functions, q)
            vc = functions.solve_closures(q, vc_start, q_start)
            if vc is None:
                continue
            stall_best, stall_count = math.inf, 0
            for iteration in range(max_iterations + 1):
                q_new, res = dls.step(functions, q, vc, target, weights, lower, upper,
                                      opts["damping"])
                position, orientation, weighted = res
                if not math.isfinite(weighted):
                    # an overflow, unless a mapping is outside its domain (its value is NaN)
                    overflow = overflow or (iteration == 0 and (
                        not functions.mapped or bool(np.all(np.isfinite(
                            np.array(functions.virtual_of(q, vc), dtype=float))))))
                    break
                if best is None or weighted < best[0]:
                    best = (weighted, q.copy(), vc.copy())
                if position <= tol_p and orientation <= tol_o:
                    return self.make_result(functions, q, vc, target, weights, iterations,
                                            restarts, "converged", bool(functions.quaternions))
                if weighted < (1.0 - opts["stall_ratio"]) * stall_best:
                    stall_best, stall_count = weighted, 0
                else:
                    stall_count += 1
                    if stall_count >= opts["stall_iterations"]:
                        break
                if iteration == max_iterations:
                    break
                iterations += 1
                # (a step that overflows shows as a non-finite residual at the next iteration)
                q_new = self._project(functions, np.array(q_new, dtype=float).ravel())
                q, vc = self._close(functions, q, q_new, vc)
                if q is None:
                    break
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
