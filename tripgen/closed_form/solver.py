"""Every inverse-kinematics solution of a 6R arm (a 7R arm with one joint given, a planar or SCARA
chain), in closed form, from the geometric subproblems (``tripgen.closed_form.subproblems``):
the Python reference of the C runtime's closed-form IK (tgrt_closed.c, its families in
tgrt_closed_parallel.c and tgrt_closed_wrist.c), for the decoupled cases most arms have.

* three parallel axes 2, 3, 4 with the offset from joint 5 to joint 6 along axis 5 (UR-type):
  θ1 and θ6 by subproblem 4 (the components along the parallel axes, and along axis 5), θ5 by 1,
  the planar θ2, θ3, θ4 by 3 and 1 -- up to 8 solutions;
* a spherical wrist (axes 4, 5, 6 meet in one point) after parallel axes 2 and 3: the wrist
  centre's position gives θ1 (subproblem 4), θ3 (3), θ2 (1); its orientation θ4 (4), θ5 and θ6
  (1) -- up to 8;
* a spherical wrist after axes 1 and 2 that meet: θ3 (3), then θ1 and θ2 (2, as 4 and 1), then
  the orientation -- up to 8;
* planar 2R/3R chains and SCARA (every axis parallel; a prismatic joint along them): the slide
  from the target's height, the elbow by 3, the shoulder by 1, the last turn by 1 -- 2 (a 2R
  chain reaches the position alone).

Each case also from the arm's tip (a spherical shoulder is the wrist of the arm seen from its
tool: the pose's inverse is the product of exponentials of the joints in reverse order, axes
negated, same angles). A 7R arm's given joint turns the joints after it rigidly
(``tripgen.closed_form.families.hold``). Joint axes and offsets are the model's at the zero
state. Each solution is wrapped into the joint limits (by whole turns) or dropped where no turn
fits; the order is fixed (the branches' signs, nested: θ1, θ6, θ3; θ1, θ3, θ4; θ3, θ1, θ4). Other
geometries raise a ModelError saying which.

The joint each subproblem 4 solves for is the one before the axis whose alignment makes the branch
singular (θ6 before θ5, θ4 before θ5, θ1 before θ2): near the singularity it stays well
conditioned, and at it that joint is free (``sp4_branches``'s ``free``): its representative is 0
within its limits, moved where the joints after it reach and fit theirs (a straight wrist's two
aligned joints both; three parallel axes' elbow; a singular shoulder's q5). A state at a joint's
limit, computed with rounding, is within its limits widened by CLOSED_FORM's limit slack and then
clamped onto them. Each solution is checked to CLOSED_FORM's tolerance and, where it misses,
polished by at most its "polish" Gauss-Newton steps or dropped. (The C carries each angle with
the sine and cosine its check used, from which its angle is taken; tgrt_closed.c polishes the
branches that miss by rounding further, its "rescue": a float answer at a singular shoulder or
under a nearly straight wrist, with no counterpart here in double.)
"""
import math
from dataclasses import replace

import numpy as np

from ..constants import CLOSED_FORM
from ..errors import ModelError
from .families import classify, closed_form_geometry, hold
from ..frames import rigid_inverse
from .subproblems import EXACT, FREE, harmonic, rotation, sp1, sp3, sp4_branches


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
            landed = None if wrapped is None else _land(six, wrapped, r06, position)
            if landed is not None:
                solution = self._in_names_order(six, landed, given)
                # two branches that meet (a tangent, a singular wrist) give one solution
                if not any(np.all(np.abs(solution - s) <= EXACT) for s in solutions):
                    solutions.append(solution)
        return solutions

    def branches(self, target, given=None):
        """Every solution the subproblems' branches give, before the limits and the check
        (``names`` order)."""
        six, r06, position = self._problem(target, given)
        # (the solvers leave a branch as soon as an angle has no turn within its limits: here
        # there are none)
        unbounded = replace(six, lower=np.full(six.n, -np.inf), upper=np.full(six.n, np.inf))
        return [self._in_names_order(six, q, given)
                for q in _METHODS[six.method](unbounded, r06, position)]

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


def _walk(g, q):
    """The geometry's joints at q, by the product of exponentials (a prismatic joint slides
    along its axis): (rotation without the tool's, tool position, each joint's axis and a point
    on it, in the base frame)."""
    rotations, point = np.eye(3), g.p01.copy()
    axes, origins = [], []
    for i in range(g.n):
        axes.append(rotations @ g.h[i])
        origins.append(point)
        if i == g.prismatic:
            point = point + rotations @ (q[i] * g.h[i])
        else:
            rotations = rotations @ rotation(g.h[i], q[i])
        point = point + rotations @ (g.p[i] if i < g.n - 1 else g.p6t)
    return rotations, point, axes, origins


def _errors(g, rotations, point, r06, position):
    """The pose error of (rotations, point): (position error, rotation error as a small-angle
    vector; zero for a planar 2R chain, which reaches the position alone)."""
    e = r06 @ rotations.T
    w = np.zeros(3) if g.position_only else \
        0.5 * np.array([e[2, 1] - e[1, 2], e[0, 2] - e[2, 0], e[1, 0] - e[0, 1]])
    return position - point, w


def _jacobian(g, point, axes, origins):
    """6 x n: each joint's motion of the tool point (rows 0-2) and its rotation (3-5)."""
    columns = [np.concatenate([axis, np.zeros(3)]) if i == g.prismatic else
               np.concatenate([np.cross(axis, point - origin), axis])
               for i, (axis, origin) in enumerate(zip(axes, origins))]
    return np.array(columns).T


def _land(g, q, r06, position):
    """q where it reaches the target to CLOSED_FORM's tolerance (m, rad), after at most
    CLOSED_FORM's polish Gauss-Newton steps within the limits (a branch through a tangent or a
    rounding edge can miss; tgrt_cf_settle's rule); None where it does not."""
    q = np.array(q, dtype=float)
    rows = slice(0, 3) if g.position_only else slice(0, 6)
    for step in range(POLISH + 1):
        rotations, point, axes, origins = _walk(g, q)
        dp, w = _errors(g, rotations, point, r06, position)
        if np.linalg.norm(dp) <= TOLERANCE and np.linalg.norm(w) <= TOLERANCE:
            return q
        if step == POLISH:
            return None
        step_q = np.linalg.lstsq(_jacobian(g, point, axes, origins)[rows],
                                 np.concatenate([dp, w])[rows], rcond=None)[0]
        q = np.clip(q + step_q, g.lower, g.upper)
    return None


# --- limits (the rules of tgrt_closed_internal.h and tgrt_closed.c) -------------------------
TURN = 2 * math.pi
SLACK = CLOSED_FORM["limit_slack"]["double"]
TOLERANCE = CLOSED_FORM["tolerance"]["double"]
POLISH = CLOSED_FORM["polish"]


def _principal(x):
    """x in [-π, π) by whole turns."""
    return x - TURN * math.floor((x + math.pi) / TURN) if not -math.pi <= x < math.pi else x


def _widen(lower, upper):
    """The limits widened by CLOSED_FORM's limit slack (relative to 1 + |limit|): an angle
    computed at a limit lies within them by rounding, and is then clamped onto it."""
    return lower - SLACK * (1.0 + abs(lower)), upper + SLACK * (1.0 + abs(upper))


def _into(x, lower, upper):
    """x in [-π, π) if that lies within [lower, upper], else moved by whole turns to the nearest
    value within them; None if no turn of it lies there (tgrt_cf_wrap)."""
    x = _principal(x)
    if x < lower:
        x += TURN * math.ceil((lower - x) / TURN)
    elif x > upper:
        x -= TURN * math.ceil((x - upper) / TURN)
    return x if lower <= x <= upper else None


def _within(x, lower, upper):
    """Whether some turn of x lies within the limits widened by the slack."""
    return _into(x, *_widen(lower, upper)) is not None


def _fits(g, i, theta):
    """Whether some turn of joint i's angle lies within its widened limits (tgrt_cf_fits)."""
    lower, upper = g.lower[i], g.upper[i]
    if i == g.prismatic:
        lo, hi = _widen(lower, upper)
        return lo <= theta <= hi
    return (lower <= -math.pi and upper >= math.pi) or _into(theta, lower, upper) is not None \
        or _into(theta, *_widen(lower, upper)) is not None


def _wrap(g, q):
    """q with each angle in [-π, π) where that lies within its limits, else moved by whole turns
    to the nearest value within them widened by the slack and then clamped onto them (a slide as
    it is, clamped); None where a joint's range holds no turn of it (tgrt_cf_place's rule)."""
    out = np.array(q, dtype=float)
    for i, value in enumerate(out):
        lower, upper = g.lower[i], g.upper[i]
        lo, hi = _widen(lower, upper)
        if i == g.prismatic:
            if not lo <= value <= hi:
                return None
        elif lower <= -math.pi and upper >= math.pi:
            value = _principal(value)
        else:
            inside = _into(value, lower, upper)
            value = _into(value, lo, hi) if inside is None else inside
            if value is None:
                return None
        out[i] = min(max(value, lower), upper)
    return out


# --- singular branches: a free joint's representative (tgrt_closed_branches.c's) ------------
def _preferred(g, i):
    """A free joint's representative: 0 by whole turns within its limits (else its lower
    limit). (The C's ik_nearest prefers q_near's value.)"""
    x = _into(0.0, g.lower[i], g.upper[i])
    return g.lower[i] if x is None else x


def _harmonic_at(abc, phi):
    return abc[0] * math.cos(phi) + abc[1] * math.sin(phi) + abc[2]


def _image(abc, lower, upper):
    """The range of a cos + b sin + c over the angles within [lower, upper] (tgrt_cf_image)."""
    r = math.hypot(abc[0], abc[1])
    top = math.atan2(abc[1], abc[0])
    low, high = abc[2] - r, abc[2] + r
    if upper - lower < TURN:
        ends = (_harmonic_at(abc, lower), _harmonic_at(abc, upper))
        if not _within(top, lower, upper):
            high = max(ends)
        if not _within(top + math.pi, lower, upper):
            low = min(ends)
    return low, high


def _pair(pref, lo_a, hi_a, b0, sigma, lo_b, hi_b):
    """(a, found): a straight wrist's free q4 (q6 = b0 - sigma q4) nearest pref, up to turns,
    within q4's limits with q6 within its own; pref, False where none is (tgrt_cf_pair)."""
    start, stop = (b0 - hi_b, b0 - lo_b) if sigma > 0 else (lo_b - b0, hi_b - b0)
    best, nearest = pref, math.inf
    for x in (pref, lo_a, hi_a, start, stop):
        if math.isfinite(x) and _within(x, lo_a, hi_a) and _within(x, start, stop):
            d = abs(_principal(x - pref))
            if d < nearest:
                best, nearest = x, d
    return best, nearest < math.inf


def _binding(g, i, pref, offset, sign, abc, lo, hi):
    """A free joint i's value θ = offset + sign φ nearest pref, up to turns, within its limits
    and with a cos φ + b sin φ + c within [lo, hi] (tgrt_cf_binding)."""
    r = math.hypot(abc[0], abc[1])
    base = math.atan2(abc[1], abc[0])
    margin = EXACT * max(1.0, r + abs(abc[2]))
    lower, upper = g.lower[i], g.upper[i]
    candidates = [pref, lower, upper]
    for bound in (lo, hi):
        x = bound - abc[2]
        if r > 0.0 and abs(x) <= r:
            spread = math.atan2(math.sqrt((r - x) * (r + x)), x)
            candidates += [offset + sign * (base + spread), offset + sign * (base - spread)]
    best, nearest = pref, math.inf
    for t in candidates:
        if math.isfinite(t) and _within(t, lower, upper):
            f = _harmonic_at(abc, sign * (t - offset))
            if lo - margin <= f <= hi + margin and abs(_principal(t - pref)) < nearest:
                best, nearest = t, abs(_principal(t - pref))
    return _principal(best)


def _straight_ur(g, r1_r06, z, p16_1, x, pref):
    """Three parallel axes with a straight wrist (axis 6 along axis 2): the free q6 nearest pref
    (0; a nearly straight wrist's: its subproblem's) at which joint 4's point lies within the
    elbow's reach over its limits (tgrt_cf_straight_ur)."""
    h, p = g.h, g.p
    q5 = sp1(z, h[1], h[4])[0]
    r5 = rotation(h[4], q5)
    theta = sp1(x, r1_r06 @ (r5.T @ x), h[1])[0]
    b, c = p[3] + r5 @ p[4], p16_1 - p[0]
    sigma = 1.0 if float(h[1] @ (r5 @ h[5])) >= 0.0 else -1.0
    low, high = _image(harmonic(-p[1], p[2], h[2]), g.lower[2], g.upper[2])
    both = float(c @ c + b @ b) - float(p[2] @ p[2] + p[1] @ p[1])
    return _binding(g, 5, pref, sigma * theta, -sigma, harmonic(c, b, h[1]), 0.5 * both + low,
                    0.5 * both + high)


def _free_shoulder(g, r2, r3, r06):
    """A singular shoulder's free q1 at which the wrist's q5 fits its limits -- where axis 4 lies
    along axis 1, at which q4 of a wrist branch fits (tgrt_cf_free_shoulder)."""
    h = g.h
    r23 = r2 @ r3
    h4_1 = r23 @ h[3]
    if np.linalg.norm(np.cross(h4_1, h[0])) <= FREE:
        sigma = 1.0 if float(h4_1 @ h[0]) >= 0.0 else -1.0
        w = (r23.T @ r06) @ h[5]
        angles, _, free = sp4_branches(h[4], w, h[3], float(h[4] @ h[5]))
        for minus_q4 in [] if free else angles:
            q1, found = _pair(_preferred(g, 0), g.lower[0], g.upper[0], -minus_q4, sigma,
                              g.lower[3], g.upper[3])
            if found:
                return q1
        return _preferred(g, 0)
    low, high = _image(harmonic(h[3], h[5], h[4]), g.lower[4], g.upper[4])
    return _binding(g, 0, _preferred(g, 0), 0.0, -1.0, harmonic(h4_1, r06 @ h[5], h[0]), low,
                    high)


# --- the decoupled cases --------------------------------------------------------------------
def _three_parallel(g, r06, position):
    h, p = g.h, g.p
    p16 = position - g.p01 - r06 @ g.p6t
    along = float(np.dot(h[1], p[0] + p[1] + p[2] + p[3] + p[4]))
    x = _across(h[1])
    angles, exact, free = sp4_branches(h[1], p16, h[0], along)
    for minus_q1 in angles if exact else []:
        q1 = _preferred(g, 0) if free else -minus_q1
        if not _fits(g, 0, q1):
            continue
        r1 = rotation(h[0], q1)
        r1_r06 = r1.T @ r06
        # z = R6ᵀ R5ᵀ h2: h5ᵀ R(h6, q6) z = h5ᵀ R5ᵀ h2 = h5.h2 (free: a straight wrist)
        z, p16_1 = r1_r06.T @ h[1], r1.T @ p16
        angles6, exact6, free6 = sp4_branches(h[4], z, h[5], float(h[4] @ h[1]))
        for q6 in angles6 if exact6 else []:
            if free6:
                q6 = _straight_ur(g, r1_r06, z, p16_1, x, _preferred(g, 5))
            wrist = _ur_wrist(g, r1_r06, z, p16_1, q6)
            if wrist is None:
                continue
            q3s, exact3 = sp3(p[2], -p[1], h[2], float(wrist[2] @ wrist[2]), squared=True)
            # a nearly straight wrist's q6 is ill-conditioned, and so is joint 4's point it
            # swings: where the elbow, nearly stretched too, then misses it, q6 moved the least
            # that brings it within reach, if the wrist then turns by little
            if not exact3 and not free6:
                start, q6 = q6, _straight_ur(g, r1_r06, z, p16_1, x, q6)
                wrist = _ur_wrist(g, r1_r06, z, p16_1, q6)
                if wrist is None or not _moved(h[4], z, h[5], start, q6):
                    continue
                q3s, exact3 = sp3(p[2], -p[1], h[2], float(wrist[2] @ wrist[2]), squared=True)
            q5, q234, v = wrist
            for q3 in q3s if exact3 else []:
                if not _fits(g, 2, q3):
                    continue
                q2 = sp1(p[1] + rotation(h[2], q3) @ p[2], v, h[1])[0]
                # axes 3 and 4 are parallel to axis 2, maybe opposite: R(h2, q234) =
                # R(h2, q2 + s3 q3 + s4 q4)
                s3, s4 = g.sign3, g.sign4
                yield [q1, q2, q3, _angle(s4 * (q234 - q2 - s3 * q3)), q5, q6]


def _moved(h, p, k, start, end):
    """Whether moving a nearly straight wrist's angle from start to end turns it by little:
    r within √EXACT and r |end - start| within EXACT, r the motion of hᵀ R(k, θ) p (unit h, p) as θ turns, which
    leaves the angle ill-conditioned though not free (tgrt_cf_motion, tgrt_cf_moved)."""
    r = math.hypot(*harmonic(h, p, k)[:2])
    return r * r <= EXACT and r * abs(_principal(end - start)) <= EXACT


def _ur_wrist(g, r1_r06, z, p16_1, q6):
    """Three parallel axes' (q5, q234, v) from q6: R5 (R6 z) = h2, R(h2, q234) = R1ᵀ R06 R6ᵀ
    R5ᵀ, v = R1ᵀ p16 - p12 - R234 (p45 + R5 p56) the point the elbow reaches; None where q6 or
    q5 has no turn within its limits (tgrt_cf_ur_wrist)."""
    h, p = g.h, g.p
    if not _fits(g, 5, q6):
        return None
    r6 = rotation(h[5], q6)
    q5 = sp1(r6 @ z, h[1], h[4])[0]
    if not _fits(g, 4, q5):
        return None
    r5 = rotation(h[4], q5)
    r234 = r1_r06 @ r6.T @ r5.T
    q234 = sp1(_across(h[1]), r234 @ _across(h[1]), h[1])[0]
    return q5, q234, p16_1 - p[0] - r234 @ (p[3] + r5 @ p[4])


def _wrist_centre(g, r06, position):
    """The wrist centre at the target (base frame)."""
    tool = g.p6t + g.points[-1] - g.centre
    return position - r06 @ tool


def _wrist_rest(g, q4, w, x, m):
    """q5 and q6 from q4: R5 h6 = R4ᵀ w, then R6 x = R5ᵀ R4ᵀ m (tgrt_cf_wrist_rest)."""
    h = g.h
    back4 = rotation(h[3], -q4)
    q5 = sp1(h[5], back4 @ w, h[4])[0]
    return q5, sp1(x, rotation(h[4], -q5) @ (back4 @ m), h[5])[0]


def _wrist_orientation(g, r13, r06):
    """q4, q5, q6 of a spherical wrist after the first three joints' rotation r13: R36 =
    R4 R5 R6 carries axis 6 to w = R36 h6, so h5ᵀ R4ᵀ w = h5.h6 gives q4 (subproblem 4; free
    where the wrist is straight), then q5 and q6 by 1 (tgrt_cf_wrist)."""
    h = g.h
    r36 = r13.T @ r06
    w, x = r36 @ h[5], _across(h[5])
    m = r36 @ x
    angles, exact, free = sp4_branches(h[4], w, h[3], float(h[4] @ h[5]))
    def straight(pref):
        # only q4 + sigma q6 counts: q4 where both fit their limits
        b0 = _wrist_rest(g, 0.0, w, x, m)[1]
        sigma = 1.0 if float(h[3] @ w) >= 0.0 else -1.0
        return _pair(pref, g.lower[3], g.upper[3], b0, sigma, g.lower[5], g.upper[5])[0]

    for minus_q4 in angles if exact else []:
        q4 = straight(_preferred(g, 3)) if free else -minus_q4
        q5 = q6 = None
        fit = _fits(g, 3, q4)
        if fit:
            q5, q6 = _wrist_rest(g, q4, w, x, m)
            fit = _fits(g, 4, q5) and _fits(g, 5, q6)
        # a nearly straight wrist's q4 is ill-conditioned, and so is q6, which follows it: where
        # either then leaves its limits, q4 moved the least that keeps both within, if the
        # wrist then turns by little
        if not fit and not free:
            q4 = straight(-minus_q4)
            fit = _moved(h[4], w, h[3], -minus_q4, q4) and _fits(g, 3, q4)
            if fit:
                q5, q6 = _wrist_rest(g, q4, w, x, m)
                fit = _fits(g, 4, q5)
        if fit:
            yield q4, q5, q6


def _below_the_elbow(g, q1, q2, q3, r3, r06, free):
    """A spherical wrist's solutions once q1 to q3 are placed: a free q1 (the centre on axis 1)
    takes its representative, then the wrist's orientation gives q4 to q6."""
    r2 = rotation(g.h[1], q2)
    if free:
        q1 = _free_shoulder(g, r2, r3, r06)
    for q4, q5, q6 in _wrist_orientation(g, rotation(g.h[0], q1) @ r2 @ r3, r06):
        yield [q1, q2, q3, q4, q5, q6]


def _spherical_wrist(g, r06, position):
    h, p = g.h, g.p
    p3w = g.centre - (g.p01 + p[0] + p[1])     # from joint 3 to the centre
    w = _wrist_centre(g, r06, position) - g.p01
    along = float(np.dot(h[1], p[0] + p[1] + p3w))
    angles, exact, free = sp4_branches(h[1], w, h[0], along)
    for minus_q1 in angles if exact else []:
        q1 = _preferred(g, 0) if free else -minus_q1    # (free: the centre on axis 1)
        if not _fits(g, 0, q1):
            continue
        v = rotation(h[0], q1).T @ w - p[0]
        for q3 in _exact(sp3(p3w, -p[1], h[2], float(v @ v), squared=True)):
            if not _fits(g, 2, q3):
                continue
            r3 = rotation(h[2], q3)
            q2 = sp1(p[1] + r3 @ p3w, v, h[1])[0]
            if _fits(g, 1, q2):
                yield from _below_the_elbow(g, q1, q2, q3, r3, r06, free)


def _spherical_wrist_meet(g, r06, position):
    """Axes 1 and 2 meet in a point o: |centre - o| gives q3 (subproblem 3), the direction to
    the centre q1 (4; free where it lies on axis 1) and q2 (1) -- subproblem 2 -- then the
    wrist's orientation."""
    h = g.h
    joint3 = g.points[2]
    u = _wrist_centre(g, r06, position) - g.meet    # R1 R2 (joint3 - o + R3 (centre - joint3))
    for q3 in _exact(sp3(g.centre - joint3, g.meet - joint3, h[2], float(u @ u),
                         squared=True)):
        if not _fits(g, 2, q3):
            continue
        r3 = rotation(h[2], q3)
        v = r3 @ (g.centre - joint3) - (g.meet - joint3)
        # R1 R2 v = u: h2ᵀ R1ᵀ u = h2ᵀ v, then R2 v = R1ᵀ u
        angles, exact, free = sp4_branches(h[1], u, h[0], float(h[1] @ v))
        for minus_q1 in angles if exact else []:
            q1 = _preferred(g, 0) if free else -minus_q1
            if not _fits(g, 0, q1):
                continue
            q2 = sp1(v, rotation(h[0], q1).T @ u, h[1])[0]
            if _fits(g, 1, q2):
                yield from _below_the_elbow(g, q1, q2, q3, r3, r06, free)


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
    # [-π, π) by whole turns, as tgrt_closed_internal.h wraps it
    return value - 2 * math.pi * math.floor((value + math.pi) / (2 * math.pi))
