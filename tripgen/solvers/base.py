"""What every solver shares: TriP's constructor and solve methods, targets, seeds, results."""
import copy
import math

import numpy as np

from ..constants import FINISH_ITERATIONS, MAX_WEIGHT
from ..errors import ModelError
from ..model import Robot
from ..symbolic.ik import IKFunctions
from . import dls
from .result import IKResult, IKSolution, active_limits
from .targets import box_point, halton, parse_seed, parse_target, parse_weights, sampling_box


class Solver:
    """Base of the IK solvers: ``solve_virtual`` / ``solve_actuated`` as in TriP's manual.

    Args:
        robot: the Robot.
        endeffector: the name of the end effector (any frame or group name).
        orientation: targets specify orientation too (a 4×4 target); default position only.
        update_robot: set the robot to the solution after each solve.
        options: solver-specific settings (see each solver).
        weights: six per-axis weights (vx vy vz wx wy wz); overrides ``orientation``'s default.
    """

    name = "solver"
    # solvers whose _solve is one attempt: solve restarts them from the Newton solver's seeds
    # and finishes each attempt with Newton steps (the Newton solver restarts by itself)
    restarts = False

    def __init__(self, robot, endeffector, orientation=False, update_robot=False, options=None,
                 weights=None):
        if not isinstance(robot, Robot):
            raise ModelError(f"{type(self).__name__}: expected a Robot, got {robot!r}")
        self.robot = robot
        self.endeffector = robot.resolve_endeffector(endeffector)
        self.orientation = bool(orientation)
        self.update_robot = bool(update_robot)
        self.options = self._check_options(options)
        self.owner = f"{type(self).__name__}({self.endeffector!r})"
        self.weights = parse_weights(weights, self.orientation, self.owner)
        self._functions = {}
        self.last_result = None

    def _check_options(self, options):
        defaults = dict(self.default_options)
        for key, value in (options or {}).items():
            if key not in defaults:
                raise ModelError(f"{type(self).__name__}: unknown option {key!r}; options are "
                                 f"{sorted(defaults)}")
            if isinstance(value, bool) or not isinstance(value, (int, float)) or \
                    not math.isfinite(value) or value < 0:
                raise ModelError(f"{type(self).__name__}: option {key!r} must be a non-negative "
                                 f"finite number, got {value!r}")
            if key == "damping" and value > MAX_WEIGHT:
                raise ModelError(f"{type(self).__name__}: option 'damping' must be at most "
                                 f"{MAX_WEIGHT:g}, got {value!r}")
            defaults[key] = type(defaults[key])(value)
        return defaults

    default_options = {}

    def functions(self, coordinates):
        if coordinates not in self._functions:
            self._functions[coordinates] = IKFunctions(self.robot, self.endeffector, coordinates)
        return self._functions[coordinates]

    # --- TriP's API -----------------------------------------------------------------------------
    def solve_actuated(self, target, initial_tip=None, mapping_argument=None):
        """The actuated state that puts the end effector on ``target``.

        Returns an :class:`IKSolution`: the ``{name: value}`` dict TriP returns (the solved
        coordinates), with ``.converged``, ``.position_error`` ... of its :class:`IKResult`.
        ``initial_tip`` is a seed: an actuated ``{name: value}`` or a virtual state
        ``{transformation: {key: value}}``; None starts from zeros (clamped into the limits).
        """
        if mapping_argument is not None:
            self.robot.pass_group_arg_v_to_a(mapping_argument)
        result = self.solve(target, self._seed(initial_tip, "actuated"), "actuated")
        return IKSolution(result.q, result)

    def solve_virtual(self, target, initial_tip=None):
        """The virtual state ``{transformation: {key: value}}`` that reaches ``target``."""
        result = self.solve(target, self._seed(initial_tip, "virtual"), "virtual")
        state = {}
        for name, value in result.q.items():
            trafo, key = name.rsplit(".", 1)
            state.setdefault(trafo, {})[key] = value
        return IKSolution(state, result)

    # --- shared machinery ---------------------------------------------------------------------
    def _seed(self, initial_tip, coordinates):
        names = self.functions(coordinates).names
        if initial_tip is None:
            return np.zeros(len(names))
        if isinstance(initial_tip, dict) and initial_tip and \
                all(isinstance(v, dict) for v in initial_tip.values()):
            flat = {f"{t}.{k}": v for t, ks in initial_tip.items() for k, v in ks.items()}
            if coordinates == "virtual":
                return parse_seed({k: v for k, v in flat.items() if k in names}, names,
                                  self.owner)
            return self._actuated_seed_from_virtual(initial_tip, names)
        return parse_seed(initial_tip, names, self.owner)

    def _actuated_seed_from_virtual(self, virtual, names):
        robot = copy.deepcopy(self.robot)   # mapping the seed must not move the user's robot
        robot.set_virtual_state(virtual)
        state = robot.get_actuated_state()
        return np.array([state[n] for n in names])

    def solve(self, target, seed=None, coordinates="actuated"):
        """Solve for ``target`` from ``seed`` (vector or dict over the solved coordinates);
        returns an :class:`IKResult`."""
        functions = self.functions(coordinates)
        pose, has_orientation = parse_target(target, self.orientation, self.owner)
        weights = self.weights.copy()
        if not has_orientation:
            weights[3:] = 0.0
        seed = parse_seed(seed, functions.names, self.owner)
        if self.restarts:
            result = self._restarting_solve(functions, pose, weights, seed)
        else:
            result = self._solve(functions, pose, weights, seed)
        self.last_result = result
        if self.update_robot and result.status != "unreachable_seed":
            self._apply(result)
        return result

    def _solve_through_virtual(self, target, seed):
        """TriP's sequential solve, made to land: this solver on the virtual chain, the groups'
        own mappings from that virtual state to actuated coordinates (TriP's mapping arguments
        included), then Newton steps in actuated coordinates from there, so the result lands on
        the target rather than near it.  ``solver`` reads ``"<name>+newton"``."""
        actuated, virtual = self.functions("actuated"), self.functions("virtual")
        pose, has_orientation = parse_target(target, self.orientation, self.owner)
        weights = self.weights.copy()
        if not has_orientation:
            weights[3:] = 0.0
        seed = np.clip(parse_seed(seed, actuated.names, self.owner), actuated.lower,
                       actuated.upper)
        robot = copy.deepcopy(self.robot)   # mapping states must not move the user's robot
        start = seed
        try:
            robot.set_actuated_state(dict(zip(actuated.names, seed)))
            state = robot.get_virtual_state()
            virtual_seed = np.array([state[t][k] for t, k in (n.rsplit(".", 1)
                                                              for n in virtual.names)])
        except (ArithmeticError, ValueError):   # not a state of the mechanism (a ModelError,
            # or a mapping written with math outside its domain)
            virtual_seed = np.clip(np.zeros(len(virtual.names)), virtual.lower, virtual.upper)
        q_virtual, iterations = self._virtual_solve(virtual, pose, weights, virtual_seed)
        try:
            robot.set_virtual_state(_nested(virtual.names, q_virtual))
            start = np.array([robot.get_actuated_state()[n] for n in actuated.names])
        except (ArithmeticError, ValueError):   # the virtual solution is not a state of it
            pass
        result = self._polisher().solve(target, start, "actuated")
        result.iterations += iterations
        result.solver = f"{self.name}+newton"
        self.last_result = result
        if self.update_robot and result.status != "unreachable_seed":
            self._apply(result)
        return result

    def _restarting_solve(self, functions, target, weights, seed):
        """Attempts from ``seed``, then from the Newton solver's restart seeds (Halton points of
        the limits box), up to the ``max_restarts`` option; each attempt that ends outside the
        tolerances is finished by Newton steps from where it ended (closures re-solved from the
        mechanism's state, so in its own assembly mode). The first converged attempt, else the
        closest one, with the iterations of all."""
        box_lo, box_hi = sampling_box(functions.lower, functions.upper)
        best, iterations, finisher = None, 0, None
        for attempt in range(int(self.options.get("max_restarts", 0)) + 1):
            start = seed if attempt == 0 else box_point(box_lo, box_hi,
                                                        halton(attempt, len(functions.lower)))
            result = self._solve(functions, target, weights, start)
            iterations += result.iterations
            if not result.converged and result.status != "unreachable_seed":
                finisher = finisher or self._finisher()
                finished = finisher._solve(functions, target, weights, result.vector)
                iterations += finished.iterations
                if finished.converged or _closer(finished, result):
                    finished.solver = f"{self.name}+newton"
                    result = finished
            if best is None or result.converged or _closer(result, best):
                best = result
            if result.converged:
                break
        best.iterations, best.restarts = iterations, attempt
        return best

    def _finisher(self):
        """Newton steps that finish an attempt: no restarts, FINISH_ITERATIONS at most."""
        return self._polisher({"max_restarts": 0, "max_iterations": FINISH_ITERATIONS})

    def _virtual_solve(self, functions, target, weights, seed):
        """This solver on the virtual chain: ``(q, iterations)``."""
        result = self._solve(functions, target, weights, seed)
        return np.array([result.q[n] for n in functions.names]), result.iterations

    def _polisher(self, options=None):
        """The Newton solver that finishes ``_solve_through_virtual``, with this solver's current
        tolerances and weights (and ``options``); it shares this solver's casadi Functions (what
        a solve costs to set up)."""
        from .newton import NewtonSolver   # (newton imports this module)
        tol_p, tol_o = self.tolerances()
        polish = NewtonSolver(self.robot, self.endeffector, self.orientation, weights=self.weights,
                              options={"tolerance_position": tol_p,
                                       "tolerance_orientation": tol_o, **(options or {})})
        polish._functions = self._functions
        return polish

    def _apply(self, result):
        if result.coordinates == "actuated":
            self.robot.set_actuated_state(result.actuated_state)
        else:
            self.robot.set_virtual_state(result.virtual_state)

    def make_result(self, functions, q, vc, target, weights, iterations, restarts, status,
                    quaternions=False):
        """Evaluate the state honestly and package it."""
        q = np.asarray(q, dtype=float)
        position_error, orientation_error, _ = (
            float(v) for v in dls.residual(functions, q, vc, target, weights))
        tol_p, tol_o = self.tolerances()
        converged = status != "unreachable_seed" and position_error <= tol_p and \
            orientation_error <= tol_o
        if status != "unreachable_seed":
            status = "converged" if converged else "not_converged"
        actuated, virtual = self._full_state(functions, q, vc)
        pose = np.array(functions.fk(q, vc), dtype=float)
        message = {
            "converged": f"reached the target within {tol_p:g} m / {tol_o:g} rad",
            "not_converged": f"did not reach the target: closest pose found is "
                             f"{position_error:.3g} m / {orientation_error:.3g} rad away",
            "unreachable_seed": "no seed the mechanism can take was found",
        }[status]
        return IKResult(converged=converged, status=status, coordinates=functions.coordinates,
                        q=dict(zip(functions.names, (float(v) for v in q))),
                        actuated_state=actuated, virtual_state=virtual, pose=pose,
                        position_error=position_error, orientation_error=orientation_error,
                        iterations=int(iterations), restarts=int(restarts),
                        active_limits=active_limits(functions.names, q, functions.lower,
                                                    functions.upper),
                        quaternions_normalised=quaternions, message=message, solver=self.name,
                        vector=np.array(q, dtype=float))

    def tolerances(self):
        return self.options.get("tolerance_position", 1e-9), \
            self.options.get("tolerance_orientation", 1e-9)

    def _full_state(self, functions, q, vc):
        """Actuated and virtual state of the whole robot at the solution (robot unchanged)."""
        robot = self.robot
        virtual = robot.get_virtual_state()
        actuated = robot.get_actuated_state()
        if functions.coordinates == "virtual":
            for name, value in zip(functions.names, q):
                trafo, key = name.rsplit(".", 1)
                virtual[trafo][key] = float(value)
            return actuated, virtual
        for name, value in zip(functions.names, q):
            actuated[name] = float(value)
        full_v = np.array(functions.virtual_of(q, vc), dtype=float).ravel()
        for (trafo, key), value in zip(robot.virtual_keys, full_v):
            if robot.group_of(trafo) in functions.groups:
                virtual[trafo][key] = float(value)
        return actuated, virtual


def _closer(result, other):
    """Whether ``result`` is nearer its target than ``other`` (position plus orientation error)."""
    if other.status == "unreachable_seed":
        return result.status != "unreachable_seed"
    return result.status != "unreachable_seed" and \
        result.position_error + result.orientation_error < \
        other.position_error + other.orientation_error


def _nested(names, values):
    """``{transformation: {key: value}}`` from ``transformation.key`` names."""
    state = {}
    for name, value in zip(names, values):
        trafo, key = name.rsplit(".", 1)
        state.setdefault(trafo, {})[key] = float(value)
    return state
