"""The honest outcome of an inverse-kinematics solve."""
from dataclasses import dataclass, field
from typing import Dict, Optional

import numpy as np


@dataclass
class IKResult:
    """What a solver found.

    Attributes:
        converged: True only if both residuals are within the tolerances.
        status: ``"converged"``, ``"not_converged"`` (the best state found is returned) or
            ``"unreachable_seed"`` (no seed the mechanism can take was found).
        coordinates: ``"actuated"`` or ``"virtual"``: what ``q`` holds.
        q: ``{name: value}`` of the solved coordinates.
        actuated_state: the robot's full actuated state at the solution (model order).
        virtual_state: the robot's full virtual state at the solution.
        pose: 4×4 pose of the end effector at the solution (numpy).
        position_error: metres, over the position axes with non-zero weight.
        orientation_error: radians, over the orientation axes with non-zero weight.
        iterations: total over all attempts; restarts: attempts after the first.
        active_limits: ``{name: "lower" | "upper"}`` of coordinates at a limit.
        quaternions_normalised: True if quaternion joints were kept unit during the solve.
        message: a sentence saying what happened.
        vector: the values of ``q`` as a numpy array, in its order (``tripgen.load``: the
            robot's whole q, in the order of ``<p>_actuated_names``).
    """

    converged: bool
    status: str
    coordinates: str
    q: Dict[str, float]
    actuated_state: Dict[str, float]
    virtual_state: Dict[str, Dict[str, float]]
    pose: np.ndarray
    position_error: float
    orientation_error: float
    iterations: int
    restarts: int
    active_limits: Dict[str, str] = field(default_factory=dict)
    quaternions_normalised: bool = False
    message: str = ""
    solver: str = ""
    vector: Optional[np.ndarray] = None

    def __bool__(self):
        return self.converged


class IKSolution(dict):
    """The state dict TriP's ``solve_*`` methods return, carrying the :class:`IKResult`.

    ``solution.converged``, ``solution.position_error`` and the other result fields read through
    to ``solution.result``.
    """

    def __init__(self, state, result):
        super().__init__(state)
        self.result = result

    def __getattr__(self, name):
        if name == "result":
            raise AttributeError(name)
        return getattr(self.result, name)


def active_limits(names, q, lower, upper, tolerance=1e-12):
    """``{name: 'lower'|'upper'}`` of the coordinates within ``tolerance`` of a bound."""
    active = {}
    for name, value, lo, hi in zip(names, q, lower, upper):
        if value <= lo + tolerance:
            active[name] = "lower"
        elif value >= hi - tolerance:
            active[name] = "upper"
    return active
