"""The Python model's pose and Jacobian at a given actuated state, without setting it.

``forward_kinematics(robot, ee, q)`` and ``robot.jacobian(ee, q=q)`` evaluate the casadi
Functions the solvers use (one call of compiled SX per result) on the coordinates that move the
end effector, after validating ``q`` once per call: the robot's state is left as it is. Closure
groups are solved numerically, warm-started from the model's state when the end effector was
first evaluated this way (as the generated C starts from the generation state).
"""
import math
import threading

import casadi
import numpy as np

from ..errors import ClosureError, ModelError, ModelKeyError, ModelRuntimeError
from ..model.limits import check_number
from . import kinematics
from .ik import IKFunctions


def _all_finite(array):
    # a sum is NaN or infinite where an entry is (or, rarely, where finite entries overflow it:
    # then the entries decide); Python's sum of a small array's list is the cheapest pass
    return math.isfinite(sum(array.ravel().tolist())) or bool(np.all(np.isfinite(array)))


class _Buffered:
    """A casadi Function of (q, vc) with dense outputs, evaluated through its buffer: numpy
    arrays bound once, so a call costs the evaluation, not casadi's Python argument handling."""

    def __init__(self, functions, outputs):
        function = casadi.Function("evaluate", [functions.q, functions.vc],
                                   [casadi.densify(e) for e in outputs])
        self._buffer, self._evaluate = function.buffer()
        self._q = np.zeros(functions.q.numel())
        self._vc = np.zeros(functions.vc.numel())
        self._out = [np.zeros(e.numel()) for e in outputs]
        self._shapes = [e.shape for e in outputs]
        self._buffer.set_arg(0, memoryview(self._q))
        self._buffer.set_arg(1, memoryview(self._vc))
        for i, out in enumerate(self._out):
            self._buffer.set_res(i, memoryview(out))
        self._lock = threading.Lock()   # the bound arrays are shared by the calls

    def __call__(self, q, vc):
        with self._lock:
            self._q[:] = q
            if self._vc.size:
                self._vc[:] = vc
            self._evaluate()
            return [out.copy().reshape(shape, order="F")
                    for out, shape in zip(self._out, self._shapes)]


class _Evaluator:
    def __init__(self, robot, endeffector):
        functions = self.functions = IKFunctions(robot, endeffector, "actuated")
        self.columns = np.array([robot.actuated_names.index(n) for n in functions.names],
                                dtype=np.intp)
        self.vc_start, self.q_start = functions.initial_vc(), functions.initial_q()
        self.solves = bool(functions.vc_groups)
        self.nq = len(robot.actuated_names)
        self.all_columns = self.columns.tolist() == list(range(self.nq))
        self.name = functions.endeffector
        self._pose = _Buffered(functions, [functions.pose_expression])
        # a mapping that runs only on numbers has no symbolic Jacobian: the solvers' numeric one
        self._jacobian = None if functions.numeric_groups else \
            _Buffered(functions, [functions.jacobian_expression])

    def _closures(self, robot, local):
        if not self.solves:
            return self.vc_start
        vc = self.functions.solve_closures(local, self.vc_start, self.q_start)
        if vc is None:
            raise ClosureError(f"Robot: the mechanism cannot take the state "
                               f"{self._state(robot, local)}: a closure group on the chain to "
                               f"{self.name!r} does not close there")
        return vc

    def _finite(self, robot, value, what, local):
        if not _all_finite(value):
            raise ModelRuntimeError(f"Robot: the {what} of {self.name!r} is not finite at "
                                    f"{self._state(robot, local)} (a mapping outside its domain, "
                                    f"or an overflow)")
        return value

    def _state(self, robot, local):
        """The chain's coordinates ``local`` by name, for a message."""
        names = [robot.actuated_names[i] for i in self.columns]
        return dict(zip(names, (float(v) for v in local)))

    def pose(self, robot, q):
        local = q if self.all_columns else q[self.columns]
        vc = self._closures(robot, local)
        return self._finite(robot, self._pose(local, vc)[0], "pose", local)

    def jacobian(self, robot, q):
        local = q if self.all_columns else q[self.columns]
        vc = self._closures(robot, local)
        local_jac = self._jacobian(local, vc)[0] if self._jacobian is not None else \
            np.array(self.functions.jacobian(local, vc), dtype=float)
        self._finite(robot, local_jac, "Jacobian", local)
        if self.all_columns:
            return local_jac
        jac = np.zeros((6, self.nq))
        jac[:, self.columns] = local_jac
        return jac


def _evaluator(robot, endeffector):
    frame = robot.resolve_endeffector(endeffector)
    return kinematics.cached(robot, ("evaluate", frame), lambda: _Evaluator(robot, frame))


def actuated_vector(robot, q):
    """``q`` (a vector in ``robot.actuated_names`` order, or a dict of some coordinates, the
    others at their current values) as a float vector, validated as ``set_actuated_state``
    validates: the same errors for the same bad input."""
    names = robot.actuated_names
    if type(q) is np.ndarray and q.dtype == np.float64 and q.shape == (len(names),) and \
            math.isfinite(sum(q.tolist())):
        return q   # the common case in a loop: checked in one pass
    if isinstance(q, dict):
        state = robot.get_actuated_state()
        for name, value in q.items():
            if name not in state:
                raise ModelKeyError(f"Robot: {name!r} is not an actuated coordinate; the "
                                    f"actuated coordinates are {names}")
            state[name] = value
        q = [state[n] for n in names]
    if isinstance(q, np.ndarray) and q.dtype.kind in "fiu":
        vector = np.asarray(q, dtype=float)
        if vector.shape == (len(names),) and np.all(np.isfinite(vector)):
            return vector
    if np.ndim(q) != 1 or len(q) != len(names):
        raise ModelError(f"Robot: q must hold {len(names)} values in the order of "
                         f"actuated_names ({', '.join(names)}), got {q!r}")
    owner = robot.actuated_owner()
    # each value as set_state checks it (a bool, a string or NaN named as it names them)
    vector = np.array([check_number(value, f"KinematicGroup {owner[name]!r}: actuated {name!r}")
                       for name, value in zip(names, q)])
    return vector


def pose_at(robot, endeffector, q):
    """4×4 pose (numpy float64) of ``endeffector`` at the actuated state ``q``."""
    return _evaluator(robot, endeffector).pose(robot, actuated_vector(robot, q))


def jacobian_at(robot, endeffector, q):
    """6×N geometric Jacobian in actuated coordinates at ``q`` (rows vx vy vz wx wy wz)."""
    return _evaluator(robot, endeffector).jacobian(robot, actuated_vector(robot, q))
