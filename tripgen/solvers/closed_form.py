"""Every inverse-kinematics solution of a 6R arm, in closed form, from the geometric subproblems
(``tripgen.solvers.subproblems``): the Python reference of the closed-form family of
``tripgen.families``, for the two decoupled cases most arms have.

* three parallel axes 2, 3, 4 with the offset from joint 5 to joint 6 along axis 5 (UR-type):
  θ1 and θ5 by subproblem 4 (the components along the parallel axes), θ6 by 1, the planar
  θ2, θ3, θ4 by 3 and 1 -- up to 8 solutions;
* a spherical wrist (axes 4, 5, 6 meet in one point) after parallel axes 2 and 3: the wrist
  centre's position gives θ1 (subproblem 4), θ3 (3), θ2 (1); its orientation θ5 (4), θ4 and θ6
  (1) -- up to 8.

Joint axes and offsets are the model's at the zero state (product of exponentials: the pose at q
is R(h1, q1)...R(h6, q6) applied to the zero-state chain). Each solution is wrapped into the joint
limits (by whole turns) or dropped where no turn fits; the order is fixed (the branches' signs,
nested). Other geometries (no family, or a family whose subproblems couple, which needs the
quartic subproblems 5 and 6) raise a ModelError saying which.
"""
import math

import numpy as np

from ..errors import ModelError
from ..families import (DISTANCE_TOLERANCE, chain_joints, chain_scale, classify, common_point,
                        parallel)
from ..model import forward_kinematics
from .subproblems import rotation, sp1, sp3, sp4


class ClosedFormSolver:
    """All solutions of ``endeffector``'s IK: ``solve_all(target)`` -> list of q vectors in
    ``names`` order (the six joints, base to tip)."""

    def __init__(self, robot, endeffector):
        self.robot = robot
        self.family = classify(robot, endeffector)
        joints, why = chain_joints(robot, endeffector)
        if not self.family.closed_form or len(joints) != 6:
            raise ModelError(f"ClosedFormSolver({endeffector!r}): no closed form: "
                             f"{self.family.describe()}")
        self.names = [j.name for j in joints]
        self.h = [j.axis / np.linalg.norm(j.axis) for j in joints]
        points = [j.point for j in joints]
        zero = {name: 0.0 for name in robot.actuated_names}
        tool = forward_kinematics(robot, endeffector, zero)
        self.tool_rotation, tool_point = tool[:3, :3], tool[:3, 3]
        self.p01 = points[0]
        self.p = [points[i + 1] - points[i] for i in range(5)]   # p12 ... p56
        self.p6t = tool_point - points[5]
        self.wrist_centre = None
        limits = robot.actuated_limits
        self.lower = np.array([limits[n][0] for n in self.names])
        self.upper = np.array([limits[n][1] for n in self.names])
        scale = chain_scale(joints)
        if self.family.name == "three parallel axes" and \
                self.family.joints == tuple(self.names[1:4]) and self._along(4, 4, scale):
            self.method = self._three_parallel
        elif self.family.name == "spherical wrist" and parallel(joints[1], joints[2]):
            self.method = self._spherical_wrist
            self.wrist_centre = common_point(joints[3:])[0]
        else:
            raise ModelError(f"ClosedFormSolver({endeffector!r}): {self.family.describe()}, but "
                             f"its subproblems couple (this solver decouples three parallel "
                             f"axes 2-4 with joint 6 on axis 5, and a spherical wrist after "
                             f"parallel axes 2 and 3)")

    def _along(self, i, offset, scale):
        """Whether the offset p[offset] (p[4]: joint 5 to joint 6) lies along axis i."""
        v = self.p[offset]
        return np.linalg.norm(v - np.dot(v, self.h[i]) * self.h[i]) <= DISTANCE_TOLERANCE * scale

    def solve_all(self, target):
        """Every solution for the 4x4 ``target`` within the limits (q vectors, ``names``
        order); [] where the target is out of reach."""
        target = np.asarray(target, dtype=float)
        r06 = target[:3, :3] @ self.tool_rotation.T    # R(h1, q1) ... R(h6, q6)
        solutions = []
        for q in self.method(r06, target[:3, 3]):
            wrapped = self._wrap(q)
            if wrapped is not None and self._reaches(wrapped, r06, target[:3, 3]):
                solutions.append(wrapped)
        return solutions

    def _reaches(self, q, r06, position):
        """The solution's own pose check (a branch through a tangent or a rounding edge can
        miss): the product of the joint rotations and the position it gives."""
        rotations, point, reached = np.eye(3), self.p01.copy(), None
        for i in range(6):
            rotations = rotations @ rotation(self.h[i], q[i])
            if i < 5:
                point = point + rotations @ self.p[i]
        reached = point + rotations @ self.p6t
        scale = max(1.0, float(np.linalg.norm(position)))
        return np.abs(rotations - r06).max() <= 1e-8 and \
            np.linalg.norm(reached - position) <= 1e-8 * scale

    def _wrap(self, q):
        """q with each angle moved by whole turns into its limits (the lowest such value), or
        None where a joint's range holds no turn of it."""
        out = np.array(q, dtype=float)
        turn = 2 * math.pi
        for i, value in enumerate(out):
            lower, upper = self.lower[i], self.upper[i]
            if math.isfinite(lower):
                value += turn * math.ceil((lower - value) / turn - 1e-12)
            elif math.isfinite(upper):
                value -= turn * math.ceil((value - upper) / turn - 1e-12)
            if value > upper + 1e-12 or value < lower - 1e-12:
                return None
            out[i] = value
        return out

    # --- the two decoupled cases ------------------------------------------------------------
    def _three_parallel(self, r06, position):
        h, p = self.h, self.p
        p16 = position - self.p01 - r06 @ self.p6t
        along = float(np.dot(h[1], p[0] + p[1] + p[2] + p[3] + p[4]))
        for minus_q1 in _exact(sp4(h[1], p16, h[0], along)):
            q1 = -minus_q1
            r1 = rotation(h[0], q1)
            for q5 in _exact(sp4(h[1], h[5], h[4], float(h[1] @ r1.T @ r06 @ h[5]))):
                r5 = rotation(h[4], q5)
                q6 = -sp1(r5.T @ h[1], r06.T @ r1 @ h[1], h[5])[0]
                r234 = r1.T @ r06 @ rotation(h[5], q6).T @ r5.T
                x = _perpendicular(h[1])
                q234 = sp1(x, r234 @ x, h[1])[0]
                v = r1.T @ p16 - p[0] - r234 @ (p[3] + r5 @ p[4])
                for q3 in _exact(sp3(p[2], -p[1], h[2], float(np.linalg.norm(v)))):
                    q2 = sp1(p[1] + rotation(h[2], q3) @ p[2], v, h[1])[0]
                    # axes 3 and 4 are parallel to axis 2, maybe opposite: R(h2, q234) =
                    # R(h2, q2 + s3 q3 + s4 q4)
                    s3, s4 = (math.copysign(1.0, float(np.dot(h[1], h[i]))) for i in (2, 3))
                    yield [q1, q2, q3, _angle(s4 * (q234 - q2 - s3 * q3)), q5, q6]

    def _spherical_wrist(self, r06, position):
        h, p = self.h, self.p
        p3w = self.wrist_centre - (self.p01 + p[0] + p[1])     # from joint 3 to the centre
        tool = self.p6t + (self.p01 + p[0] + p[1] + p[2] + p[3] + p[4]) - self.wrist_centre
        w = position - self.p01 - r06 @ tool                    # the centre, at the target
        along = float(np.dot(h[1], p[0] + p[1] + p3w))
        for minus_q1 in _exact(sp4(h[1], w, h[0], along)):
            q1 = -minus_q1
            r1 = rotation(h[0], q1)
            v = r1.T @ w - p[0]
            for q3 in _exact(sp3(p3w, -p[1], h[2], float(np.linalg.norm(v)))):
                r3 = rotation(h[2], q3)
                q2 = sp1(p[1] + r3 @ p3w, v, h[1])[0]
                r36 = (r1 @ rotation(h[1], q2) @ r3).T @ r06    # R(h4, q4) R(h5, q5) R(h6, q6)
                for q5 in _exact(sp4(h[3], h[5], h[4], float(h[3] @ r36 @ h[5]))):
                    r5 = rotation(h[4], q5)
                    q4 = sp1(r5 @ h[5], r36 @ h[5], h[3])[0]
                    q6 = -sp1(r5.T @ h[3], r36.T @ h[3], h[5])[0]
                    yield [q1, q2, q3, q4, q5, q6]


def _exact(solution):
    """The angles of a subproblem that solves it exactly (none where only a least-squares
    answer exists: that branch does not reach the target)."""
    angles, exact = solution
    return angles if exact else []


def _perpendicular(axis):
    trial = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    return trial - np.dot(trial, axis) * axis


def _angle(value):
    return math.atan2(math.sin(value), math.cos(value))
