"""Which end effectors have a closed-form inverse: the kinematic family of a serial chain, from its
joint axes at the zero state.

The families are the ones the subproblem-decomposition solvers (Paden-Kahan, IK-Geo, EAIK) solve
in closed form: a 6R arm whose last three axes meet in one point (a spherical wrist) or whose
first three do (a spherical shoulder: the wrist of the arm seen from its tip), a 6R arm with
three consecutive parallel axes (UR-type), and planar chains (2R, 3R; SCARA: parallel
revolute axes and a prismatic joint along them). A 7R arm is reported per joint that, held
fixed, leaves a 6R arm of one of those families (its closed form takes that joint as given).
Numbers only: the model's matrices at the zero state, compared within stated tolerances.
"""
from dataclasses import dataclass, field, replace
from typing import List, Tuple

import numpy as np

from ..errors import ModelError
from ..frames import euler_axis, rigid_inverse
from ..symbolic.group_kinds import kind_of

ANGLE_TOLERANCE = 1e-9      # rad: axes this close to parallel are parallel
DISTANCE_TOLERANCE = 1e-9   # m (times the chain's size, at least 1 m): lines this close meet
NO_JOINT = "no joint moves it"   # a frame fixed to the base: the generated C has FK only, no IK
# an axis component this small is rounding (cos(pi/2) of an rpy): the descriptor writes it as
# 0, so that coordinate axes are exact and the C turns about them cheaply (the axis moves by
# at most 1.5e-15 rad)
AXIS_ROUNDING = 1e-15


@dataclass(frozen=True)
class Joint:
    name: str          # the actuated coordinate
    kind: str          # "revolute" or "prismatic"
    point: np.ndarray  # a point of its axis at the zero state (base frame)
    axis: np.ndarray   # unit direction


@dataclass
class Family:
    """An end effector's family: ``name`` ("spherical wrist", "spherical shoulder", "three
    parallel axes", "planar", "SCARA", or "none"), the joints it rests on, and why (always: for
    "none", what fails)."""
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
        kind = kind_of(group)
        if trafo.state_variables and not kind.identity:
            return None, (f"{trafo.get_name()!r} is in a {kind.label} group: the closed forms "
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
    shoulder, first_miss = _meet(joints[:3], scale)
    if shoulder:
        return "spherical shoulder", tuple(names[:3]), ""
    return "none", (), (f"neither the last three axes nor the first three meet in one point "
                        f"(closest {miss:.3g} m and {first_miss:.3g} m apart) and no three "
                        f"consecutive axes are parallel")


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
        # a joint whose holding leaves a decoupled closed form, from either end (the relations
        # between axes do not depend on the end the chain is seen from)
        given = [joints[i].name for i in range(7)
                 if _held_method(joints, i, scale) or _held_method(joints[::-1], 6 - i, scale)]
        return Family(endeffector, "none", reason="a 7R arm is redundant: no closed form of "
                      "all its joints", given=given)
    if n == 0:
        return Family(endeffector, "none", reason=NO_JOINT)
    if n in (2, 3, 4) and not all_parallel:
        return Family(endeffector, "none", reason=f"{n} joints whose axes are not all parallel "
                      f"(a planar or SCARA chain has them parallel)")
    return Family(endeffector, "none",
                  reason=f"{n} joint{'s' if n != 1 else ''} ({len(revolute)} revolute) match no "
                         f"closed-form family (planar 2R/3R, SCARA, 6R with a spherical wrist or "
                         f"three parallel axes)")


@dataclass(frozen=True)
class Geometry:
    """An arm's geometry for its closed-form IK at the zero state, as tgrt_closed_form_t holds it:
    ``method`` ("three_parallel", "spherical_wrist" or "spherical_wrist_meet"), the joints'
    ``names`` in the descriptor's order (base to tip; tip to base where ``reversed``: the arm's
    inverse is solved for the target's inverse), unit axes ``h`` (n x 3), the offsets ``p01``
    (base to joint 1's point), ``p`` (n - 1 x 3: joint i's point to joint i + 1's) and ``p6t``
    (the last joint's point to the tool), the tool's rotation, the wrist ``centre`` and the point
    where axes 1 and 2 ``meet`` (where the method uses them; else zeros), the signs of h3.h2 and
    h4.h2, and the limits. A 7R arm (n = 7) has ``given``, the position in ``names`` of the joint
    the caller gives; ``centre_moves``/``meet_moves``: that joint lies before those points' joints
    (they turn with it)."""
    method: str
    family: str
    names: Tuple[str, ...]
    h: np.ndarray
    p01: np.ndarray
    p: np.ndarray
    p6t: np.ndarray
    tool_rotation: np.ndarray
    centre: np.ndarray
    sign3: float
    sign4: float
    lower: np.ndarray
    upper: np.ndarray
    reversed: bool = False
    given: int = -1
    meet: np.ndarray = field(default_factory=lambda: np.zeros(3))
    centre_moves: bool = False
    meet_moves: bool = False
    prismatic: int = -1            # planar/SCARA: the position in names of the prismatic joint
    position_only: bool = False    # planar 2R: the position is all it reaches

    @property
    def n(self):
        """The joints the closed form solves (6; 7 with one given; 2-4 planar)."""
        return len(self.names)

    @property
    def points(self):
        """The joints' points (base frame of the descriptor), n x 3."""
        return self.p01 + np.concatenate([np.zeros((1, 3)), np.cumsum(self.p, axis=0)])


class NoClosedForm(ModelError):
    """An end effector without a closed-form IK; ``why`` says why in a phrase."""

    def __init__(self, endeffector, why):
        super().__init__(f"{endeffector!r}: no closed-form IK: {why}")
        self.why = why


DECOUPLED = ("the closed forms here decouple three parallel axes 2-4 with joint 6's point on "
             "axis 5, and a spherical wrist after parallel axes 2 and 3 or after axes 1 and 2 "
             "that meet, from either end of the arm")


def _lines_meet(a, b, scale):
    """Whether two joints' axes cross in one point (not parallel)."""
    return not parallel(a, b) and common_point([a, b])[1] <= DISTANCE_TOLERANCE * scale


def _methods(joints, scale):
    """The decoupled closed forms of a 6R list of joints (descriptor order), each with the groups
    of joints (positions in the list) whose relations it rests on."""
    p45 = joints[5].point - joints[4].point
    h5 = joints[4].axis
    found = []
    if (parallel(joints[1], joints[2]) and parallel(joints[2], joints[3])
            and np.linalg.norm(p45 - np.dot(p45, h5) * h5) <= DISTANCE_TOLERANCE * scale):
        found.append(("three_parallel", ((1, 2, 3), (4, 5))))
    if _meet(joints[3:], scale)[0]:
        centre = common_point(joints[3:])[0]
        # (q3 must move the centre: else its distance from the shoulder fixes nothing, and the
        # arm has a self-motion, as a 7R arm with its elbow held does)
        moves = _off_axis(centre, joints[2], scale)
        if parallel(joints[1], joints[2]) and moves:
            found.append(("spherical_wrist", ((3, 4, 5), (1, 2))))
        if _lines_meet(joints[0], joints[1], scale) and moves and \
                _off_axis(common_point(joints[:2])[0], joints[2], scale):
            found.append(("spherical_wrist_meet", ((3, 4, 5), (0, 1))))
    return found


def _off_axis(point, joint, scale):
    """Whether a point lies off a joint's axis (farther than the tolerance)."""
    d = point - joint.point
    return np.linalg.norm(d - np.dot(d, joint.axis) * joint.axis) > DISTANCE_TOLERANCE * scale


def _held_method(chain, k, scale):
    """The decoupled closed form of ``chain`` (6R, k = -1; or 7R with joint k held), or None."""
    keep = [i for i in range(len(chain)) if i != k]
    if len(keep) != 6 or any(chain[i].kind != "revolute" for i in keep):
        return None
    for method, groups in _methods([chain[i] for i in keep], scale):
        # a held joint at any angle keeps a relation only among joints on one side of it
        if all(len({keep[i] < k for i in group}) == 1 for group in groups):
            return method
    return None


def _reversed(joints, tool):
    """The arm from tip to base: its joints in the tool's frame at the zero state, axes negated
    (pose(q)^-1 is their product of exponentials, with the same angles), and the base's pose."""
    r, t = tool[:3, :3], tool[:3, 3]
    return ([Joint(j.name, j.kind, r.T @ (j.point - t), -(r.T @ j.axis)) for j in reversed(joints)],
            rigid_inverse(tool))


def closed_form_geometry(robot, endeffector, given=None):
    """The :class:`Geometry` of ``endeffector``'s closed-form IK; :class:`NoClosedForm` saying why
    where it has none: no family, or a family whose subproblems couple. A 7R arm takes as given
    ``given`` (a joint name), else the joint of its family's ``given`` list nearest the arm's
    middle."""
    from ..model import forward_kinematics   # the model's FK: numbers at the zero state
    family = classify(robot, endeffector)
    joints, _ = chain_joints(robot, endeffector)
    if joints is None or not (family.closed_form or family.given):
        raise NoClosedForm(endeffector, family.describe())
    if given is not None and len(joints) != 7:
        raise NoClosedForm(endeffector, f"given {given!r}: only a 7R arm takes a given joint "
                           f"(this chain has {len(joints)})")
    if given is not None and given not in family.given:
        raise NoClosedForm(endeffector, f"{given!r} is not a joint that, held, leaves a closed "
                           f"form ({family.describe()})")
    tool = forward_kinematics(robot, endeffector, {n: 0.0 for n in robot.actuated_names})
    if family.name in ("planar", "SCARA"):
        return _planar_geometry(robot, family, joints, tool)
    if len(joints) not in (6, 7):
        raise NoClosedForm(endeffector, f"{family.describe()}, but the closed forms generated here "
                           f"are of 6R arms and 7R arms with a joint given")
    scale = chain_scale(joints)
    # a 7R arm: the joint nearest the middle of the arm first (the fewest joints turn with it on
    # the shorter side; the iiwa's A3, as its 6R reduction is usually done), the nearer the base
    # on a tie
    position = {j.name: i for i, j in enumerate(joints)}
    held = [None] if len(joints) == 6 else sorted(
        (n for n in family.given if given is None or n == given),
        key=lambda n: (abs(position[n] - 3), position[n]))
    for name in held:
        for reverse in (False, True):
            chain, pose = _reversed(joints, tool) if reverse else (joints, tool)
            k = -1 if name is None else [j.name for j in chain].index(name)
            method = _held_method(chain, k, scale)
            if method is not None:
                six = [j for i, j in enumerate(chain) if i != k]
                return _geometry(robot, family, method, chain, pose, k, reverse, six)
    raise NoClosedForm(endeffector, f"{family.describe()}, but its subproblems couple "
                       f"({DECOUPLED})")


def unit_axes(joints):
    """The joints' unit axes (rows), their components under AXIS_ROUNDING written as 0."""
    h = np.array([j.axis / np.linalg.norm(j.axis) for j in joints])
    h[np.abs(h) < AXIS_ROUNDING] = 0.0
    return h / np.linalg.norm(h, axis=1, keepdims=True)


def axis_code(h):
    """The C descriptor's code of the axis h: +-(i + 1) where h is exactly +-e_i, else 0."""
    for i in range(3):
        if h[(i + 1) % 3] == 0.0 and h[(i + 2) % 3] == 0.0 and abs(h[i]) == 1.0:
            return i + 1 if h[i] > 0 else -(i + 1)
    return 0


def _geometry(robot, family, method, chain, pose, k, reverse, six):
    h = unit_axes(chain)
    points = np.array([j.point for j in chain])
    centre = common_point(six[3:])[0] if method != "three_parallel" else np.zeros(3)
    meet = common_point(six[:2])[0] if method == "spherical_wrist_meet" else np.zeros(3)
    names = tuple(j.name for j in chain)
    # the joints the points rest on, by their positions in chain
    position = {j.name: i for i, j in enumerate(chain)}
    limits = robot.actuated_limits
    return Geometry(
        method=method, family=family.name if family.closed_form else
        f"{_method_family(method, reverse)} with {chain[k].name} given",
        names=names, h=h, p01=points[0].copy(), p=np.diff(points, axis=0),
        p6t=pose[:3, 3] - points[-1], tool_rotation=pose[:3, :3].copy(), centre=centre,
        sign3=float(np.copysign(1.0, six[1].axis @ six[2].axis)),
        sign4=float(np.copysign(1.0, six[1].axis @ six[3].axis)),
        lower=np.array([limits[n][0] for n in names], float),
        upper=np.array([limits[n][1] for n in names], float),
        reversed=reverse, given=k, meet=meet,
        centre_moves=k >= 0 and k < position[six[3].name],
        meet_moves=k >= 0 and k < position[six[0].name])


def _planar_geometry(robot, family, joints, tool):
    """A planar 2R/3R or SCARA chain's Geometry: all axes parallel; the 2R reaches positions."""
    h = unit_axes(joints)
    points = np.array([j.point for j in joints])
    names = tuple(j.name for j in joints)
    kinds = [j.kind for j in joints]
    limits = robot.actuated_limits
    return Geometry(
        method="planar", family=family.name, names=names, h=h, p01=points[0].copy(),
        p=np.diff(points, axis=0), p6t=tool[:3, 3] - points[-1],
        tool_rotation=tool[:3, :3].copy(), centre=np.zeros(3), sign3=1.0, sign4=1.0,
        lower=np.array([limits[n][0] for n in names], float),
        upper=np.array([limits[n][1] for n in names], float),
        prismatic=kinds.index("prismatic") if "prismatic" in kinds else -1,
        position_only=len(joints) == 2)


def _method_family(method, reverse):
    if method == "three_parallel":
        return "three parallel axes"
    return "spherical shoulder" if reverse else "spherical wrist"


def hold(g, theta):
    """The 6R :class:`Geometry` of a 7R one with its given joint at ``theta``: the joints after it
    (and the points resting on them, and the tool) turned about its axis."""
    from .subproblems import rotation
    k = g.given
    turn = rotation(g.h[k], theta)
    points = g.points
    tool = points[-1] + g.p6t
    moved = lambda x: points[k] + turn @ (x - points[k])   # noqa: E731
    keep = [i for i in range(len(g.names)) if i != k]
    new_points = np.array([points[i] if i < k else moved(points[i]) for i in keep])
    h = np.array([g.h[i] if i < k else turn @ g.h[i] for i in keep])
    tool_point = moved(tool)
    return replace(
        g, names=tuple(g.names[i] for i in keep), h=h, p01=new_points[0].copy(),
        p=np.diff(new_points, axis=0), p6t=tool_point - new_points[-1],
        tool_rotation=turn @ g.tool_rotation,
        centre=moved(g.centre) if g.centre_moves else g.centre,
        meet=moved(g.meet) if g.meet_moves else g.meet,
        lower=g.lower[keep], upper=g.upper[keep], given=-1,
        centre_moves=False, meet_moves=False)
