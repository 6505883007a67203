"""What tripgen.load's IK calls return: one solve's :class:`CompiledIKResult`, many solves'
:class:`BatchIKResult`."""
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..constants import Status
from ..errors import GeneratedCError
from ..solvers.result import IKResult, active_limits

OUTCOMES = {Status.OK: "converged", Status.ERR_NOT_CONVERGED: "not_converged",
            Status.ERR_NO_CLOSURE: "unreachable_seed"}


@dataclass
class BatchIKResult:
    """IK of many targets: row i is target i. ``q``: (N, NQ) in the order of
    ``actuated_names``; ``status``: each call's :class:`Status` code; ``converged``: status OK."""
    q: np.ndarray
    status: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    restarts: np.ndarray
    position_error: np.ndarray
    orientation_error: np.ndarray


class CompiledIKResult(IKResult):
    """The :class:`IKResult` of ``CompiledRobot.ik``: the C's answer (``vector``, its status and
    counts) is held as the C wrote it, and every other field is made when first read (the
    state dicts, the pose at the answer and the virtual state by the same C). Pickled or
    copied, it carries every field (and no longer the robot)."""

    LAZY = ("converged", "status", "position_error", "orientation_error", "iterations",
            "restarts", "solver", "q", "actuated_state", "virtual_state", "pose",
            "active_limits", "message")
    coordinates = "actuated"
    quaternions_normalised = False

    @classmethod
    def from_c(cls, robot, endeffector, code, vector, info, function):
        """``code``: the C's status; ``info``: its iterations, restarts, position and orientation
        errors; ``function``: its name."""
        result = cls.__new__(cls)   # (the fields are made when read)
        result.vector, result._source = vector, (robot, endeffector, code, info, function)
        return result

    @cached_property
    def converged(self):
        return self._source[2] == Status.OK

    @cached_property
    def status(self):
        return OUTCOMES[self._source[2]]

    @cached_property
    def position_error(self):
        return float(self._source[3][2])

    @cached_property
    def orientation_error(self):
        return float(self._source[3][3])

    @cached_property
    def iterations(self):
        return int(self._source[3][0])

    @cached_property
    def restarts(self):
        return int(self._source[3][1])

    @cached_property
    def solver(self):
        return f"C {self._source[4]}"

    @cached_property
    def q(self):
        robot = self._source[0]
        return dict(zip(robot.actuated_names, (float(v) for v in self.vector)))

    @cached_property
    def actuated_state(self):
        return dict(self.q)

    @cached_property
    def pose(self):
        robot, endeffector, status = self._source[:3]
        if status == Status.ERR_NO_CLOSURE:
            return np.full((4, 4), np.nan)
        return robot.fk(endeffector, self.vector)

    @cached_property
    def active_limits(self):
        robot = self._source[0]
        return active_limits(robot.actuated_names, self.vector, robot.lower, robot.upper)

    @cached_property
    def virtual_state(self):
        """The virtual state at the answer, as the Python solvers report it."""
        robot, _, status = self._source[:3]
        try:
            v = robot.actuated_to_virtual(self.vector) if status != Status.ERR_NO_CLOSURE \
                else ()
        except GeneratedCError:
            v = ()
        virtual = {}
        for name, value in zip(robot.virtual_names, v):
            transformation, key = name.rsplit(".", 1)
            virtual.setdefault(transformation, {})[key] = float(value)
        return virtual

    @cached_property
    def message(self):
        return {"converged": "reached the target within the tolerances",
                "not_converged": f"did not reach the target: closest pose found is "
                                 f"{self.position_error:.3g} m / "
                                 f"{self.orientation_error:.3g} rad away",
                "unreachable_seed": "no seed the mechanism can take was found"}[self.status]

    def __getstate__(self):
        for name in self.LAZY:
            getattr(self, name)
        return {k: v for k, v in self.__dict__.items() if k != "_source"}
