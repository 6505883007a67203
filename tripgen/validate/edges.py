"""States and targets at the edges of an arm's closed-form IK, to check it where it is hardest:
singular wrists and shoulders (axes aligned: a joint free), the stretched and folded elbow (two
branches meeting), the joint limits, the reach boundary and a hair beyond it.

The states are built from the arm's closed-form :class:`~tripgen.closed_form.families.Geometry` (its axes and
points at the zero state, turned by the product of exponentials), which says where the edges
are; the targets are the FK of those states, made by the caller's FK, and the answers are
checked by the caller (the model's FK, the limits) -- nothing here shares the solver's
algorithm. ``EdgeStates(robot, endeffector).classes(lower, upper)`` lists them by name.

A state at a singularity with a free joint (axes aligned) has a self-motion: a whole curve of
states reaches its target. :meth:`EdgeStates.free_joints` names the coordinates that move along
it (those a closed form may choose), so a check can ask for the state up to that motion.
"""
import math
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from ..constants import CLOSED_FORM
from ..closed_form.families import hold
from ..frames import axis_rotation
from ..closed_form import ClosedFormSolver

# offsets from a singular or stretched value: the near-singular states (rad)
TINY = (1e-9, -1e-9, 1e-7, 1e-5)
# a state this close (rad; m per m of the arm) to a singular set counts as on it (free_joints):
# the closed form's tolerance, within which a target cannot tell the two apart
ON_SINGULAR = CLOSED_FORM["tolerance"]
# check_targets: a solution is the state a target came from when every angle is within OWN (rad,
# up to whole turns) plus what the target's rounding (EPS, m and rad) moves a solution by there --
# EPS / s to first order and sqrt(EPS / s) where the FK turns second-order (a stretched elbow),
# for s the smallest singular value of the Jacobian of the solved joints -- at most CAP; where the
# state is on a singular set, on the joints its self-motion leaves fixed; or, farther, where the
# straight path from the state to it reaches the target all along (joined)
OWN = {"double": 1e-6, "float": 1e-2}
EPS = {"double": 1e-15, "float": 1e-6}
CAP = {"double": 1e-3, "float": 3e-2}
# joined: the path from a state to a solution, halved until its pieces are JOIN_FINE rad short
# (at most JOIN_DEPTH times: a tangent's spread grows as the square root of the distance along
# a self-motion, so a projected midpoint may pull a piece far from the straight line), each
# midpoint projected onto the target by at most JOIN_STEPS Gauss-Newton steps
JOIN_FINE = 1e-3
JOIN_STEPS = 4
JOIN_DEPTH = 14


@dataclass
class EdgeClass:
    """``name``; ``states(rng, n)`` -> (n, NQ) states in the robot's actuated order; ``shift``:
    for targets beyond the reach boundary, a function (state, target) -> the target moved out
    (None: the target is the state's FK); ``reachable``: whether the state's own target is
    expected to be reached."""
    name: str
    states: Callable
    shift: Optional[Callable] = None
    reachable: bool = True


class EdgeStates:
    """The edge states of ``endeffector``'s closed-form IK on ``robot`` (its geometry from
    :class:`~tripgen.closed_form.ClosedFormSolver`)."""

    def __init__(self, robot, endeffector):
        self.robot = robot
        solver = ClosedFormSolver(robot, endeffector)
        self.g = g = solver.geometry
        self.names = list(robot.actuated_names)
        # the descriptor's joints (its order) in the robot's q
        self.joint = [self.names.index(n) for n in g.names]
        self.given = self.joint[g.given] if g.given >= 0 else None
        # the 6R (or planar) joints the subproblems solve, by their positions in the descriptor
        self.solved = [i for i in range(g.n) if i != g.given]

    # ---- the geometry at a state ----------------------------------------------------------------
    def six(self, q):
        """(the solved geometry, its angles in its order) at the robot state q."""
        g = self.g
        six = hold(g, q[self.joint[g.given]]) if g.given >= 0 else g
        return six, np.array([q[self.joint[i]] for i in self.solved])

    @staticmethod
    def points(six, angles):
        """The joints' points and rotations after each joint at ``angles`` (descriptor frame):
        (points n x 3, rotations n x 3 x 3, where rotations[i] is R1 ... R_{i+1})."""
        r, point = np.eye(3), six.p01.copy()
        points, rotations = [], []
        for i in range(six.n):
            points.append(point.copy())
            if i == six.prismatic:
                point = point + r @ (angles[i] * six.h[i])
            else:
                r = r @ axis_rotation(six.h[i], angles[i])
            rotations.append(r.copy())
            point = point + r @ (six.p[i] if i < six.n - 1 else six.p6t)
        return np.array(points), np.array(rotations)

    def reach_point(self, six, angles):
        """(the point the shoulder's subproblem places, the point on axis 1 it is measured
        from): joint 6's point (three parallel axes) or the wrist centre (from joint 1's point or
        from the point where axes 1 and 2 meet)."""
        points, rotations = self.points(six, angles)
        if six.method == "three_parallel":
            return points[5], six.p01
        centre = points[3] + rotations[2] @ (six.centre - six.points[3])
        return centre, (six.meet if six.method == "spherical_wrist_meet" else six.p01)

    def wrist_alignment(self, six, angles):
        """|sin| of the angle between the axes a singular wrist aligns: axis 6 and axis 2
        (three parallel axes), axes 4 and 6 (a spherical wrist); 1 for a planar chain."""
        if six.method == "planar":
            return 1.0
        _, rotations = self.points(six, angles)
        first = 1 if six.method == "three_parallel" else 3
        a = rotations[first - 1] @ six.h[first] if first > 0 else six.h[first]
        b = rotations[5] @ six.h[5]
        return float(np.linalg.norm(np.cross(a, b)))

    def shoulder_offset(self, six, angles):
        """The reach point's distance from axis 1 (the shoulder's singularity at 0)."""
        if six.method == "planar":
            return 1.0
        point, origin = self.reach_point(six, angles)
        d = point - origin
        return float(np.linalg.norm(d - np.dot(d, six.h[0]) * six.h[0]))

    def free_joints(self, q, real="double"):
        """The robot coordinates that a singularity at q leaves free (their self-motion reaches
        the same target): a wrist with axes aligned, a reach point on axis 1; empty elsewhere."""
        six, angles = self.six(q)
        near = ON_SINGULAR[real]
        free = set()
        if self.wrist_alignment(six, angles) <= near:
            free |= {1, 2, 3, 5} if six.method == "three_parallel" else {3, 5}
        if self.shoulder_offset(six, angles) <= near * max(1.0, float(np.abs(six.p).sum())):
            free |= {0, 3, 4, 5} if six.method != "three_parallel" else {0, 1, 2, 3, 4, 5}
        return {self.joint[self.solved[i]] for i in free}

    # ---- the values that make the edges --------------------------------------------------------
    def wrist_joint(self):
        """The robot position of the joint whose angle aligns the wrist's axes (q5 of the 6R),
        and its aligned values (rad) at the zero state's geometry; None for a planar chain."""
        g = self.g
        six = hold(g, 0.0) if g.given >= 0 else g
        if six.method == "planar":
            return None, []
        first = 1 if six.method == "three_parallel" else 3
        values = []
        for x in (0.0, math.pi, -math.pi):
            turned = axis_rotation(six.h[4], x) @ six.h[5]
            if np.linalg.norm(np.cross(turned, six.h[first])) <= 1e-9:
                values.append(x)
        return self.joint[self.solved[4]], values

    def elbow(self):
        """(the robot position of the elbow joint, its stretched and folded angles)."""
        six = hold(self.g, 0.0) if self.g.given >= 0 else self.g
        h, p, points = six.h, six.p, six.points
        if six.method == "three_parallel":
            k, p1, p2 = 2, p[2], -p[1]
        elif six.method == "spherical_wrist":
            k, p1, p2 = 2, six.centre - points[2], -p[1]
        elif six.method == "spherical_wrist_meet":
            k, p1, p2 = 2, six.centre - points[2], six.meet - points[2]
        else:
            revolute = [i for i in range(six.n) if i != six.prismatic]
            a, k = revolute[0], revolute[1]
            reach = points[revolute[2]] if len(revolute) == 3 else points[-1] + six.p6t
            p1, p2 = reach - points[k], points[a] - points[k]
        # |R p1 - p2| is least where the parts across the axis point the same way
        a1, a2 = (v - np.dot(v, h[k]) * h[k] for v in (p1, p2))
        folded = math.atan2(float(h[k] @ np.cross(a1, a2)), float(a1 @ a2))
        stretched = folded + math.pi
        wrap = lambda x: x - 2 * math.pi * math.floor((x + math.pi) / (2 * math.pi))  # noqa: E731
        return self.joint[self.solved[k]], wrap(stretched), wrap(folded)

    # ---- the classes ----------------------------------------------------------------------------
    @staticmethod
    def uniform(rng, n, lower, upper):
        """n states uniform within the limits (capped at a half turn each way)."""
        return rng.uniform(np.maximum(lower, -math.pi), np.minimum(upper, math.pi),
                           size=(n, len(lower)))

    def classes(self, lower, upper, real="double", tolerance=1e-12):
        """Every edge class of this arm for limits ``lower``/``upper`` (the robot's q)."""
        lower, upper = np.asarray(lower, float), np.asarray(upper, float)
        out = []

        def at(joint, value):
            def states(rng, n):
                q = self.uniform(rng, n, lower, upper)
                q[:, joint] = value
                return q
            return states

        def inside(joint, value):
            return lower[joint] <= value <= upper[joint]

        joint, values = self.wrist_joint()
        for x in values:
            for offset in (0.0,) + TINY:
                if inside(joint, x + offset):
                    out.append(EdgeClass(f"wrist q{joint + 1} = {_value(x, offset)}",
                                         at(joint, x + offset)))
        joint, stretched, folded = self.elbow()
        for label, x in (("stretched", stretched), ("folded", folded)):
            for offset in (0.0,) + TINY:
                if inside(joint, x + offset):
                    out.append(EdgeClass(f"elbow q{joint + 1} {label} {_value(x, offset)}",
                                         at(joint, x + offset)))
        if inside(joint, stretched):
            for hair in (10.0 * tolerance, 1000.0 * tolerance):
                out.append(EdgeClass(f"{hair:.0e} beyond the reach", at(joint, stretched),
                                     shift=self._beyond(hair), reachable=False))
        if self.g.method != "planar":
            out.append(EdgeClass("shoulder singular", self._shoulder(lower, upper)))
        for j in range(len(lower)):
            if j not in self.joint:
                continue
            for label, value in (("lower", lower[j]), ("upper", upper[j])):
                if math.isfinite(value):
                    out.append(EdgeClass(f"q{j + 1} at its {label} limit", at(j, value)))
        out.append(EdgeClass("mixed", self._mixed(lower, upper)))
        return out

    def _mixed(self, lower, upper):
        """Each joint at random at zero, at a limit, at a half turn or anywhere: the edges
        combined (a straight wrist with a stretched elbow, a joint at its limit ...)."""
        def states(rng, n):
            q = self.uniform(rng, n, lower, upper)
            choice = rng.integers(0, 4, size=q.shape)
            for j in range(q.shape[1]):
                for i in range(n):
                    if choice[i, j] == 0 and lower[j] <= 0.0 <= upper[j]:
                        q[i, j] = 0.0
                    elif choice[i, j] == 1:
                        q[i, j] = lower[j] if rng.random() < 0.5 else upper[j]
                    elif choice[i, j] == 2 and lower[j] <= math.pi <= upper[j]:
                        q[i, j] = math.pi if rng.random() < 0.5 or -math.pi < lower[j] \
                            else -math.pi
            return q
        return states

    def _shoulder(self, lower, upper):
        """States whose reach point lies in the plane of axis 1 and its second axis: the
        shoulder's subproblem at its tangent (on axis 1 where the arm has no side offset: the
        first joint free), found by bisection on the second joint."""
        second = self.joint[self.solved[1]]

        def crossing(q):
            six, angles = self.six(q)
            point, origin = self.reach_point(six, angles)
            r1 = axis_rotation(six.h[0], angles[0])
            return float(np.cross(six.h[0], six.h[1]) @ (r1.T @ (point - origin)))

        def states(rng, n):
            out = []
            lo, hi = max(lower[second], -math.pi), min(upper[second], math.pi)
            while len(out) < n:
                q = self.uniform(rng, 1, lower, upper)[0]
                grid = np.linspace(lo, hi, 33)
                values = []
                for x in grid:
                    q[second] = x
                    values.append(crossing(q))
                signs = np.nonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)[0]
                if not len(signs):
                    continue
                a, b = grid[signs[0]], grid[signs[0] + 1]
                fa = values[signs[0]]
                for _ in range(80):
                    m = 0.5 * (a + b)
                    q[second] = m
                    fm = crossing(q)
                    if (fm < 0) == (fa < 0):
                        a, fa = m, fm
                    else:
                        b = m
                q[second] = 0.5 * (a + b)
                out.append(q.copy())
            return np.array(out)
        return states

    def _beyond(self, hair):
        """The target moved ``hair`` metres outwards from the stretched elbow's reach (the
        point the elbow places, away from where it is measured from, across the axes that keep
        the shoulder's angle), in the frame the closed form solves in."""
        def shift(q, target):
            six, angles = self.six(q)
            points, rotations = self.points(six, angles)
            if six.method == "three_parallel":
                near, far, axis = points[1], points[3], rotations[0] @ six.h[1]
            elif six.method == "spherical_wrist":
                far, _ = self.reach_point(six, angles)
                near, axis = points[1], rotations[0] @ six.h[1]
            elif six.method == "spherical_wrist_meet":
                far, near = self.reach_point(six, angles)
                axis = None
            else:
                revolute = [i for i in range(six.n) if i != six.prismatic]
                near = points[revolute[0]]
                far = points[revolute[2]] if len(revolute) == 3 else points[-1] + \
                    rotations[-1] @ six.p6t
                axis = six.h[revolute[0]]
            d = far - near
            if axis is not None:
                d = d - np.dot(d, axis) * axis
            d = hair * d / np.linalg.norm(d)
            out = np.array(target, float)
            if six.reversed:
                out[:3, 3] = out[:3, 3] - out[:3, :3] @ d     # the inverse's position moved by d
            else:
                out[:3, 3] = out[:3, 3] + d
            return out
        return shift


@dataclass
class Counts:
    """check_targets' figures: targets, solutions, false ones (missing the target or outside the
    limits), targets with at least one (ok), own states missed (within OWN on every joint:
    strict_missed; up to the rounding's effect and a singularity's self-motion: missed), ik_nearest
    from the state itself not returning it, or returning OK with a false answer, and the largest
    FK errors of the answers."""
    targets: int = 0
    solutions: int = 0
    false: int = 0
    ok: int = 0
    strict_missed: int = 0
    missed: int = 0
    nearest_missed: int = 0
    nearest_false: int = 0
    worst_position: float = 0.0
    worst_rotation: float = 0.0

    def add(self, other):
        for name in vars(self):
            mine, theirs = getattr(self, name), getattr(other, name)
            setattr(self, name, max(mine, theirs) if name.startswith("worst") else mine + theirs)


def check_targets(arm, reference, ee, edges, cls, states, real):
    """:class:`Counts` of ``arm``'s ik_all and ik_nearest (a loaded generated folder,
    :class:`~tripgen.validate.compiled.CompiledRobot`) on the targets of ``states`` (of edge class
    ``cls``), each answer checked by ``reference``'s FK (a double build of the same model) to
    CLOSED_FORM's tolerance for ``real`` -- a float arm's against the target as it received it,
    rounded; an arm solved from its tool (its header says) to the position tolerance plus the
    orientation's times the target's distance -- and within ``arm``'s limits."""
    counts = Counts()
    tolerance = CLOSED_FORM["tolerance"][real]
    held = arm.closed_form_given(ee)
    solved = [edges.joint[i] for i in edges.solved]
    for q, target in zip(states, reference.fk_batch(ee, states)):
        if cls.shift is not None:
            target = cls.shift(q, target)
        solutions = arm.ik_all(ee, target, given=None if held is None else q[held])
        counts.targets += 1
        counts.solutions += len(solutions)
        counts.ok += len(solutions) > 0
        received = target.astype(np.float32).astype(float) if real == "float" else target
        reach = tolerance * (1.0 + (np.linalg.norm(received[:3, 3]) if edges.g.reversed else 0.0))

        def valid(s):
            position, rotation = pose_errors(reference.fk(ee, s), received)
            counts.worst_position = max(counts.worst_position, position)
            counts.worst_rotation = max(counts.worst_rotation, rotation)
            return (position <= reach and rotation <= tolerance and
                    bool(np.all(s >= arm.lower)) and bool(np.all(s <= arm.upper)))
        counts.false += sum(not valid(s) for s in solutions)
        nearest, reached = arm.ik_nearest(ee, target, q)
        if reached and not valid(nearest):
            counts.nearest_false += 1
        if not cls.reachable:
            continue
        smallest = np.linalg.svd(reference.jacobian(ee, q)[:, solved], compute_uv=False)[-1]
        spread = EPS[real] / max(smallest, 1e-300)
        bound = min(OWN[real] + spread + math.sqrt(spread), CAP[real])
        if not len(solutions) or wrapped(solutions, q).min() > OWN[real]:
            counts.strict_missed += 1
        fixed = [j for j in range(arm.nq) if j not in edges.free_joints(q, real)]

        def one_is_q(candidates):
            # the bound first (cheap), then the path from the nearest on
            if not len(candidates):
                return False
            distances = wrapped(candidates[:, fixed], q[fixed])
            return bool(distances.min() <= bound) or any(
                joined(reference, ee, q, candidates[k], received, reach, tolerance, solved)
                for k in np.argsort(wrapped(candidates, q)))
        if not one_is_q(solutions):
            counts.missed += 1
        if not reached or not one_is_q(nearest[None, :]):
            counts.nearest_missed += 1
    return counts


def joined(reference, ee, q, s, target, reach, tolerance, columns):
    """Whether state q and solution s (its angles moved by whole turns to q's) are joined by a
    path of states that each reach ``target`` within ``reach`` (m) and ``tolerance`` (rad), as a
    solution must: the segment between them halved until its pieces are JOIN_FINE rad short,
    each midpoint that misses projected onto the target by ``reference``'s FK and Jacobian
    (Gauss-Newton on the joints ``columns``, at most JOIN_STEPS steps) -- by no more than half
    its piece (a path, not a jump to another branch), at most JOIN_DEPTH halvings deep. Such an
    s is q as far as the target can tell (a near-singular state's self-motion, a tangent's
    spread, their mix) where its angles lie farther from q's than the Jacobian's first- and
    second-order bound says."""
    def misses(state):
        pose = reference.fk(ee, state)
        position, rotation = pose_errors(pose, target)
        return pose, position > reach or rotation > tolerance

    def project(state):
        for _ in range(JOIN_STEPS):
            pose, missed = misses(state)
            if not missed:
                return state
            turn = target[:3, :3] @ pose[:3, :3].T
            error = np.concatenate([target[:3, 3] - pose[:3, 3],
                                    0.5 * np.array([turn[2, 1] - turn[1, 2], turn[0, 2] - turn[2, 0],
                                                    turn[1, 0] - turn[0, 1]])])
            # (directions a millionth as strong as the strongest are left alone: near a
            # singularity their minimum-norm step would leave the piece)
            step = np.linalg.lstsq(reference.jacobian(ee, state)[:, columns], error, rcond=1e-6)[0]
            state = state.copy()
            state[columns] += step
        return None if misses(state)[1] else state

    def piece(a, b, depth):
        half = 0.5 * (b - a)
        if float(np.abs(half).max()) <= 0.5 * JOIN_FINE:
            return True
        if depth >= JOIN_DEPTH:
            return False
        middle = a + half
        landed = project(middle)
        if landed is None or float(np.abs(landed - middle).max()) > float(np.abs(half).max()):
            return False
        return piece(a, landed, depth + 1) and piece(landed, b, depth + 1)

    d = np.asarray(s, float) - q
    return piece(np.asarray(q, float), q + np.arctan2(np.sin(d), np.cos(d)), 0)


def _value(x, offset):
    base = {0.0: "0", math.pi: "pi", -math.pi: "-pi"}.get(x, f"{x:.4f}")
    return base if offset == 0.0 else f"{base} {'+' if offset > 0 else '-'} {abs(offset):.0e}"


def wrapped(a, b):
    """The largest difference of angles a - b up to whole turns (rows of a against b)."""
    d = np.asarray(a, float) - np.asarray(b, float)
    return np.max(np.abs(np.arctan2(np.sin(d), np.cos(d))), axis=-1)


def pose_errors(pose, target):
    """(position error m, rotation error rad) of a 4x4 pose from a 4x4 target."""
    position = float(np.linalg.norm(pose[:3, 3] - target[:3, 3]))
    # |R - R_t|_F = 2 sqrt(2) sin(angle / 2): well conditioned at small angles
    s = min(1.0, float(np.linalg.norm(pose[:3, :3] - target[:3, :3])) / (2.0 * math.sqrt(2.0)))
    return position, 2.0 * math.asin(s)


__all__ = ["EdgeClass", "EdgeStates", "Counts", "check_targets", "joined", "pose_errors", "wrapped",
           "TINY", "ON_SINGULAR", "OWN", "EPS", "CAP", "JOIN_FINE", "JOIN_STEPS", "JOIN_DEPTH"]
