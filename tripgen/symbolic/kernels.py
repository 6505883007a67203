"""Kernels: every casadi expression and Function built from one robot, built once.

A robot's kernels are a pure function of its structure (never of its state), so each robot keeps
its own for its lifetime (``Robot.kernels``, built through ``tripgen.model.backend``); a copy of a
robot builds its own.
"""
from . import evaluate, kinematics


class Kernels:
    """The symbolic view of one robot: its virtual symbols, poses and Jacobians as casadi
    expressions and Functions, and the quick numeric paths built from them."""

    def __init__(self, robot):
        self.robot = robot
        self._built = {}

    def __deepcopy__(self, memo):
        return None   # a copied robot builds its own (buffers and locks are not copied)

    def cached(self, key, build):
        """``build()`` once per key."""
        if key not in self._built:
            self._built[key] = build()
        return self._built[key]
    @property
    def virtual_symbols(self):
        """casadi SX column of the virtual coordinates, named ``transformation.key``."""
        return self.cached("virtual_symbols", lambda: kinematics.symbols(
            [f"{t}.{k}" for t, k in self.robot.virtual_keys]))

    def pose_of_virtual(self, endeffector):
        return kinematics.pose_of_virtual(self.robot, endeffector, self.virtual_symbols)

    def jacobian(self, endeffector, coordinates, kind):
        """The Jacobian at the robot's current state (numpy)."""
        return kinematics.numeric_jacobian(self.robot, endeffector, coordinates, kind)

    def pose_at(self, endeffector, q):
        return evaluate.pose_at(self.robot, endeffector, q)

    def jacobian_at(self, endeffector, q):
        return evaluate.jacobian_at(self.robot, endeffector, q)
