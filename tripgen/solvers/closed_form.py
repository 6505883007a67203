"""Every inverse-kinematics solution of a 6R arm (a 7R arm with one joint given, a planar or SCARA
chain), in closed form, from the geometric subproblems (``tripgen.solvers.subproblems``): the Python reference of
tgrt_closed.c, for the decoupled cases most arms have.

* three parallel axes 2, 3, 4 with the offset from joint 5 to joint 6 along axis 5 (UR-type):
  θ1 and θ5 by subproblem 4 (the components along the parallel axes), θ6 by 1, the planar
  θ2, θ3, θ4 by 3 and 1 -- up to 8 solutions;
* a spherical wrist (axes 4, 5, 6 meet in one point) after parallel axes 2 and 3: the wrist
  centre's position gives θ1 (subproblem 4), θ3 (3), θ2 (1); its orientation θ5 (4), θ4 and θ6
  (1) -- up to 8;
* a spherical wrist after axes 1 and 2 that meet: θ3 (3), then θ2 and θ1 (2, as 4 and 1), then
  the orientation -- up to 8;
* planar 2R/3R chains and SCARA (every axis parallel; a prismatic joint along them): the slide
  from the target's height, the elbow by 3, the shoulder by 1, the last turn by 1 -- 2 (a 2R
  chain reaches the position alone).

Each case also from the arm's tip (a spherical shoulder is the wrist of the arm seen from its
tool: the pose's inverse is the product of exponentials of the joints in reverse order, axes
negated, same angles). A 7R arm's given joint turns the joints after it rigidly
(``tripgen.families.hold``). Joint axes and offsets are the model's at the zero state. Each
solution is wrapped into the joint limits (by whole turns) or dropped where no turn fits; the
order is fixed (the branches' signs, nested). Other geometries raise a ModelError saying which.
"""
import math

import numpy as np

from ..errors import ModelError
from ..families import classify, closed_form_geometry, hold
from ..frames import rigid_inverse
from .subproblems import EXACT, rotation, sp1, sp3, sp4


class ClosedFormSolver:
    """All solutions of ``endeffector``'s IK: ``solve_all(target)`` -> list of q vectors in
    ``names`` order (the chain's joints, base to tip). A 7R arm takes one joint as given
    (``given_name``; ``solve_all(target, given=angle)``), ``given`` names it at construction."""

    def __init__(self, robot, endeffector, given=None):
        self.robot = robot
        self.family = classify(robot, endeffector)
        try:
            g = closed_form_geometry(robot, endeffector, given)
        except ModelError as error:
            raise ModelError(f"ClosedFormSolver: {error}") from None
        self.geometry = g
        self.names = list(reversed(g.names)) if g.reversed else list(g.names)
        self.given_name = g.names[g.given] if g.given >= 0 else None

    def solve_all(self, target, given=None):
        """Every solution for the 4x4 ``target`` within the limits (q vectors, ``names``
        order); [] where the target is out of reach. ``given``: the given joint's angle (7R)."""
        six, r06, position = self._problem(target, given)
        solutions = []
        for q in _METHODS[six.method](six, r06, position):
            wrapped = _wrap(six, q)
            if wrapped is not None and _reaches(six, wrapped, r06, position):
                solution = self._in_names_order(six, wrapped, given)
                # two branches that meet (a tangent, a singular wrist) give one solution
                if not any(np.all(np.abs(solution - s) <= EXACT) for s in solutions):
                    solutions.append(solution)
        return solutions

    def branches(self, target, given=None):
        """Every solution the subproblems' branches give, before the limits and the check
        (``names`` order)."""
        six, r06, position = self._problem(target, given)
        return [self._in_names_order(six, q, given)
                for q in _METHODS[six.method](six, r06, position)]

    def _problem(self, target, given):
        """The 6R geometry, R(h1, q1) ... R(h6, q6) and the position to solve for."""
        g = self.geometry
        if g.given >= 0:
            if given is None or not math.isfinite(given):
                raise ValueError(f"solve_all: {self.given_name!r} is given: pass its angle as "
                                 f"given=")
            if not g.lower[g.given] <= given <= g.upper[g.given]:
                raise ValueError(f"solve_all: given {self.given_name!r} = {given} is outside "
                                 f"its limits [{g.lower[g.given]}, {g.upper[g.given]}]")
            six = hold(g, given)
        elif given is not None:
            raise ValueError("solve_all: this arm has no given joint")
        else:
            six = g
        target = np.asarray(target, dtype=float)
        if g.reversed:
            target = rigid_inverse(target)
        return six, target[:3, :3] @ six.tool_rotation.T, target[:3, 3]

    def _in_names_order(self, six, q, given):
        value = dict(zip(six.names, q))
        if self.given_name is not None:
            value[self.given_name] = given
        return np.array([value[n] for n in self.names])


def _pose(g, q):
    """(rotation without the tool's, tool position) of the geometry's joints at q: the product
    of exponentials (a prismatic joint slides along its axis)."""
    rotations, point = np.eye(3), g.p01.copy()
    for i in range(g.n):
        if i == g.prismatic:
            point = point + rotations @ (q[i] * g.h[i])
        else:
            rotations = rotations @ rotation(g.h[i], q[i])
        point = point + rotations @ (g.p[i] if i < g.n - 1 else g.p6t)
    return rotations, point


def _reaches(g, q, r06, position):
    """The solution's own pose check (a branch through a tangent or a rounding edge can miss);
    a planar 2R chain's of the position alone."""
    rotations, point = _pose(g, q)
    scale = max(1.0, float(np.linalg.norm(position)))
    return (g.position_only or np.abs(rotations - r06).max() <= 1e-8) and \
        np.linalg.norm(point - position) <= 1e-8 * scale


def _wrap(g, q):
    """q with each angle in [-π, π) where that lies within its limits, else moved by whole turns
    to the nearest value within them (a slide as it is); None where a joint's range holds no
    turn of it (tgrt_closed.c's rule)."""
    out = np.array(q, dtype=float)
    turn = 2 * math.pi
    for i, value in enumerate(out):
        lower, upper = g.lower[i], g.upper[i]
        if i == g.prismatic:
            if not lower <= value <= upper:
                return None
            continue
        if not -math.pi <= value < math.pi:
            value -= turn * math.floor((value + math.pi) / turn)
        if value < lower:
            value += turn * math.ceil((lower - value) / turn)
        elif value > upper:
            value -= turn * math.ceil((value - upper) / turn)
        if value < lower or value > upper:
            return None
        out[i] = value
    return out


# --- the decoupled cases --------------------------------------------------------------------
def _three_parallel(g, r06, position):
    h, p = g.h, g.p
    p16 = position - g.p01 - r06 @ g.p6t
    along = float(np.dot(h[1], p[0] + p[1] + p[2] + p[3] + p[4]))
    for minus_q1 in _exact(sp4(h[1], p16, h[0], along)):
        q1 = -minus_q1
        r1 = rotation(h[0], q1)
        for q5 in _exact(sp4(h[1], h[5], h[4], float(h[1] @ r1.T @ r06 @ h[5]))):
            r5 = rotation(h[4], q5)
            q6 = -sp1(r5.T @ h[1], r06.T @ r1 @ h[1], h[5])[0]
            r234 = r1.T @ r06 @ rotation(h[5], q6).T @ r5.T
            x = _across(h[1])
            q234 = sp1(x, r234 @ x, h[1])[0]
            v = r1.T @ p16 - p[0] - r234 @ (p[3] + r5 @ p[4])
            for q3 in _exact(sp3(p[2], -p[1], h[2], float(np.linalg.norm(v)))):
                q2 = sp1(p[1] + rotation(h[2], q3) @ p[2], v, h[1])[0]
                # axes 3 and 4 are parallel to axis 2, maybe opposite: R(h2, q234) =
                # R(h2, q2 + s3 q3 + s4 q4)
                s3, s4 = g.sign3, g.sign4
                yield [q1, q2, q3, _angle(s4 * (q234 - q2 - s3 * q3)), q5, q6]


def _wrist_centre(g, r06, position):
    """The wrist centre at the target (base frame)."""
    tool = g.p6t + g.points[-1] - g.centre
    return position - r06 @ tool


def _wrist_orientation(g, r13, r06):
    """q4, q5, q6 of a spherical wrist after the first three joints' rotation r13."""
    h = g.h
    r36 = r13.T @ r06    # R(h4, q4) R(h5, q5) R(h6, q6)
    for q5 in _exact(sp4(h[3], h[5], h[4], float(h[3] @ r36 @ h[5]))):
        r5 = rotation(h[4], q5)
        if np.linalg.norm(np.cross(r5 @ h[5], h[3])) <= EXACT:
            # axes 4 and 6 aligned (a singular wrist): q4 + q6 is all that counts; q4 = 0, q6
            # the whole turn R(h6, q6) = R5^T R36
            x = _across(h[5])
            yield 0.0, q5, sp1(x, r5.T @ r36 @ x, h[5])[0]
            continue
        q4 = sp1(r5 @ h[5], r36 @ h[5], h[3])[0]
        q6 = -sp1(r5.T @ h[3], r36.T @ h[3], h[5])[0]
        yield q4, q5, q6


def _spherical_wrist(g, r06, position):
    h, p = g.h, g.p
    p3w = g.centre - (g.p01 + p[0] + p[1])     # from joint 3 to the centre
    w = _wrist_centre(g, r06, position) - g.p01
    along = float(np.dot(h[1], p[0] + p[1] + p3w))
    for minus_q1 in _exact(sp4(h[1], w, h[0], along)):
        q1 = -minus_q1
        r1 = rotation(h[0], q1)
        v = r1.T @ w - p[0]
        for q3 in _exact(sp3(p3w, -p[1], h[2], float(np.linalg.norm(v)))):
            r3 = rotation(h[2], q3)
            q2 = sp1(p[1] + r3 @ p3w, v, h[1])[0]
            for q4, q5, q6 in _wrist_orientation(g, r1 @ rotation(h[1], q2) @ r3, r06):
                yield [q1, q2, q3, q4, q5, q6]


def _spherical_wrist_meet(g, r06, position):
    """Axes 1 and 2 meet in a point o: |centre - o| gives q3 (subproblem 3), the direction to
    the centre q2 (4) and q1 (1) -- subproblem 2 -- then the wrist's orientation."""
    h = g.h
    joint3 = g.points[2]
    u = _wrist_centre(g, r06, position) - g.meet    # R1 R2 (joint3 - o + R3 (centre - joint3))
    for q3 in _exact(sp3(g.centre - joint3, g.meet - joint3, h[2], float(np.linalg.norm(u)))):
        r3 = rotation(h[2], q3)
        v = joint3 - g.meet + r3 @ (g.centre - joint3)
        for q2 in _exact(sp4(h[0], v, h[1], float(h[0] @ u))):
            r2 = rotation(h[1], q2)
            q1 = sp1(r2 @ v, u, h[0])[0]
            for q4, q5, q6 in _wrist_orientation(g, rotation(h[0], q1) @ r2 @ r3, r06):
                yield [q1, q2, q3, q4, q5, q6]


def _planar(g, r06, position):
    """Planar 2R/3R and SCARA: all axes parallel to h. A prismatic joint moves the tool along h
    (its translation commutes with the rotations): its value is the target's height over the
    zero state's. The revolute joints a, b (, c): |u| = |(P_b - P_a) + R_b (P_c - P_b)| gives
    q_b (subproblem 3), u's direction q_a (1), the remaining turn q_c (1); a 2R chain reaches
    the position alone. Order: q_b's branches."""
    revolute = [i for i in range(g.n) if i != g.prismatic]
    points = g.points
    tool = points[-1] + g.p6t
    d = 0.0
    if g.prismatic >= 0:
        d = float(g.h[g.prismatic] @ (position - tool))
        position = position - d * g.h[g.prismatic]
    a, b = revolute[0], revolute[1]
    last = revolute[2] if len(revolute) == 3 else None
    reach = points[last] if last is not None else tool
    u = position - points[a] - (r06 @ (tool - reach) if last is not None else 0.0)
    v_ab, v_b = points[b] - points[a], reach - points[b]
    for qb in _exact(sp3(v_b, -v_ab, g.h[b], float(np.linalg.norm(u)))):
        rb = rotation(g.h[b], qb)
        qa = sp1(v_ab + rb @ v_b, u, g.h[a])[0]
        q = np.zeros(g.n)
        q[a], q[b] = qa, qb
        if g.prismatic >= 0:
            q[g.prismatic] = d
        if last is not None:
            x = _across(g.h[last])
            q[last] = sp1(x, (rotation(g.h[a], qa) @ rb).T @ r06 @ x, g.h[last])[0]
        yield q


_METHODS = {"three_parallel": _three_parallel, "spherical_wrist": _spherical_wrist,
            "spherical_wrist_meet": _spherical_wrist_meet, "planar": _planar}


def _exact(solution):
    """The angles of a subproblem that solves it exactly (none where only a least-squares
    answer exists: that branch does not reach the target)."""
    angles, exact = solution
    return angles if exact else []


def _across(axis):
    """A unit vector across the unit axis (tgrt_cf_across's)."""
    trial = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = trial - np.dot(trial, axis) * axis
    return x / np.linalg.norm(x)


def _angle(value):
    # [-π, π) by whole turns, as tgrt_closed.c wraps it
    return value - 2 * math.pi * math.floor((value + math.pi) / (2 * math.pi))
