"""Which end effectors have a closed-form inverse: the kinematic family of a serial chain, from its
joint axes at the zero state.

The families are the ones the subproblem-decomposition solvers (Paden-Kahan, IK-Geo, EAIK) solve
in closed form: a 6R arm whose last three axes meet in one point (a spherical wrist), a 6R arm
with three consecutive parallel axes (UR-type), and planar chains (2R, 3R; SCARA: parallel
revolute axes and a prismatic joint along them). A 7R arm is reported per joint that, held
fixed, leaves a 6R arm of one of those families (its closed form takes that joint as given).
Numbers only: the model's matrices at the zero state, compared within stated tolerances.
"""
from dataclasses import dataclass, field
from typing import List, Tuple

import numpy as np

from .frames import euler_axis

ANGLE_TOLERANCE = 1e-9      # rad: axes this close to parallel are parallel
DISTANCE_TOLERANCE = 1e-9   # m (times the chain's size, at least 1 m): lines this close meet


@dataclass(frozen=True)
class Joint:
    name: str          # the actuated coordinate
    kind: str          # "revolute" or "prismatic"
    point: np.ndarray  # a point of its axis at the zero state (base frame)
    axis: np.ndarray   # unit direction


@dataclass
class Family:
    """An end effector's family: ``name`` ("spherical wrist", "three parallel axes", "planar",
    "SCARA", or "none"), the joints it rests on, and why (always: for "none", what fails)."""
    endeffector: str
    name: str
    joints: Tuple[str, ...] = ()
    reason: str = ""
    given: List[str] = field(default_factory=list)   # 7R: the joints that, held, leave a family

    @property
    def closed_form(self):
        return self.name != "none"

    def describe(self):
        if self.closed_form:
            text = f"{self.name} ({', '.join(self.joints)})"
        else:
            text = f"none: {self.reason}"
        if self.given:
            text += f"; with one of {', '.join(self.given)} given: a closed form"
        return text


def chain_joints(robot, endeffector):
    """The joints moving ``endeffector`` at the zero state, base to tip; None (with why) where the
    chain is not a plain serial chain of revolute and prismatic joints."""
    frame = robot.resolve_endeffector(endeffector)
    pose = np.eye(4)
    joints = []
    for trafo in robot.chain_to(frame):
        group = robot.group_of(trafo.get_name())
        if trafo.state_variables and group.kind != "open":
            return None, (f"{trafo.get_name()!r} is in a {group.kind} group: the closed forms "
                          f"here are of serial chains")
        zero = {k: (1.0 if k == "qw" else 0.0) for k in trafo.state_variables}
        values = {**trafo.constants, **zero}
        coordinates = group.actuated_of_virtual_key if trafo.state_variables else {}
        for key in trafo.state_variables:
            if key in ("qw", "qx", "qy", "qz"):
                return None, f"{trafo.get_name()!r} is a ball joint"
            origin = pose[:3, :3] @ np.array([values.get(k, 0.0) for k in ("tx", "ty", "tz")]) \
                + pose[:3, 3]
            name = coordinates.get((trafo.get_name(), key), f"{trafo.get_name()}.{key}")
            if key in ("rx", "ry", "rz"):
                joints.append(Joint(name, "revolute", origin,
                                    euler_axis(values, key, pose[:3, :3])))
            else:
                joints.append(Joint(name, "prismatic", origin,
                                    pose[:3, :3][:, "xyz".index(key[1])].copy()))
        pose = pose @ trafo.matrix_with(zero)
    return joints, ""


def parallel(a, b):
    """Whether two joints' axes are parallel (within ANGLE_TOLERANCE)."""
    return np.linalg.norm(np.cross(a.axis, b.axis)) <= ANGLE_TOLERANCE


def chain_scale(joints):
    """The size of a chain (its joints' extent, at least 1 m): DISTANCE_TOLERANCE is per metre."""
    points = np.array([j.point for j in joints] or [np.zeros(3)])
    return max(1.0, float(np.max(np.ptp(points, axis=0))))


def common_point(joints):
    """The point nearest to every joint's axis (least squares), and its largest distance from
    one of them."""
    matrix = np.stack([np.eye(3) - np.outer(j.axis, j.axis) for j in joints])
    rhs = np.concatenate([m @ j.point for m, j in zip(matrix, joints)])
    point = np.linalg.lstsq(matrix.reshape(-1, 3), rhs, rcond=None)[0]
    miss = max(float(np.linalg.norm(m @ (point - j.point))) for m, j in zip(matrix, joints))
    return point, miss


def _meet(joints, scale):
    """Whether the axes pass through one point (within the tolerance), and the largest miss."""
    _, miss = common_point(joints)
    # (two collinear axes meet the third where it crosses them, as a wrist's roll axes do at
    # the zero state; three parallel axes are no wrist)
    all_parallel = all(parallel(joints[0], j) for j in joints[1:])
    return miss <= DISTANCE_TOLERANCE * scale and not all_parallel, miss


def _six(joints, scale):
    """(family, joints, why not) of a 6-joint chain."""
    names = [j.name for j in joints]
    if any(j.kind != "revolute" for j in joints):
        return "none", (), "the closed forms for six joints here are of 6R arms"
    wrist, miss = _meet(joints[3:], scale)
    if wrist:
        return "spherical wrist", tuple(names[3:]), ""
    for start in range(4):
        trio = joints[start:start + 3]
        if parallel(trio[0], trio[1]) and parallel(trio[1], trio[2]):
            return "three parallel axes", tuple(names[start:start + 3]), ""
    return "none", (), (f"the last three axes do not meet in one point (closest {miss:.3g} m "
                        f"apart) and no three consecutive axes are parallel")


def classify(robot, endeffector):
    """The :class:`Family` of ``endeffector``'s chain (tolerances: ANGLE_TOLERANCE rad,
    DISTANCE_TOLERANCE m times the chain's size)."""
    joints, why = chain_joints(robot, endeffector)
    if joints is None:
        return Family(endeffector, "none", reason=why)
    scale = chain_scale(joints)
    n, names = len(joints), [j.name for j in joints]
    revolute = [j for j in joints if j.kind == "revolute"]
    all_parallel = all(parallel(joints[0], j) for j in joints[1:])
    if n in (2, 3) and len(revolute) == n and all_parallel:
        return Family(endeffector, "planar", tuple(names))
    if n == 4 and len(revolute) == 3 and all_parallel:
        return Family(endeffector, "SCARA", tuple(names))
    if n == 6:
        name, used, why = _six(joints, scale)
        return Family(endeffector, name, used, why)
    if n == 7 and len(revolute) == 7:
        # a joint held at any value leaves a family only where the joints the family rests on
        # all lie on one side of it (they then move rigidly together)
        given = []
        for i in range(7):
            rest = joints[:i] + joints[i + 1:]
            family, used, _ = _six(rest, scale)
            sides = {names.index(u) < i for u in used}
            if family != "none" and len(sides) == 1:
                given.append(joints[i].name)
        return Family(endeffector, "none", reason="a 7R arm is redundant: no closed form of "
                      "all its joints", given=given)
    if n == 0:
        return Family(endeffector, "none", reason="no joint moves it")
    if n in (2, 3, 4) and not all_parallel:
        return Family(endeffector, "none", reason=f"{n} joints whose axes are not all parallel "
                      f"(a planar or SCARA chain has them parallel)")
    return Family(endeffector, "none",
                  reason=f"{n} joint{'s' if n != 1 else ''} ({len(revolute)} revolute) match no "
                         f"closed-form family (planar 2R/3R, SCARA, 6R with a spherical wrist or "
                         f"three parallel axes)")
