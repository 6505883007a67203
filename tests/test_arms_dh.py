"""Check tripgen's URDF import of the bundled UR5 and Panda arms against an
independent closed-form Denavit-Hartenberg forward kinematics.

The reference kinematics below are written from the published DH tables only;
they do not read the URDF files.  Only the public tripgen API is used:
``from_urdf``, ``Robot``, ``forward_kinematics``, ``Robot.get_actuated_state``,
``Robot.set_actuated_state`` and ``Robot.actuated_limits``.
"""

from importlib.resources import as_file, files

import numpy as np
import pytest

from tripgen import Robot, forward_kinematics, from_urdf

TOL = 1e-12
N_RANDOM = 50


# --------------------------------------------------------------------------
# elementary homogeneous transforms
# --------------------------------------------------------------------------

def rot_x(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0, 0.0],
                     [0.0, c, -s, 0.0],
                     [0.0, s, c, 0.0],
                     [0.0, 0.0, 0.0, 1.0]])


def rot_z(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0, 0.0],
                     [s, c, 0.0, 0.0],
                     [0.0, 0.0, 1.0, 0.0],
                     [0.0, 0.0, 0.0, 1.0]])


def trans_x(a):
    t = np.eye(4)
    t[0, 3] = a
    return t


def trans_z(d):
    t = np.eye(4)
    t[2, 3] = d
    return t


# --------------------------------------------------------------------------
# UR5: standard (distal) DH, A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
# --------------------------------------------------------------------------

UR5_JOINTS = [
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
]
UR5_D = [0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823]
UR5_A = [0.0, -0.425, -0.39225, 0.0, 0.0, 0.0]
UR5_ALPHA = [np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0]
UR5_LIMITS = {name: (-2 * np.pi, 2 * np.pi) for name in UR5_JOINTS}


def ur5_dh_fk(q):
    t = np.eye(4)
    for qi, d, a, alpha in zip(q, UR5_D, UR5_A, UR5_ALPHA):
        t = t @ rot_z(qi) @ trans_z(d) @ trans_x(a) @ rot_x(alpha)
    return t


# --------------------------------------------------------------------------
# Panda: modified (Craig) DH,
#   T_i = T_{i-1} Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)
# --------------------------------------------------------------------------

PANDA_JOINTS = [f"panda_joint{i}" for i in range(1, 8)]
PANDA_A = [0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088]
PANDA_D = [0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0]
PANDA_ALPHA = [0.0, -np.pi / 2, np.pi / 2, np.pi / 2, -np.pi / 2, np.pi / 2,
               np.pi / 2]
PANDA_FLANGE_D = 0.107
PANDA_TCP_D = 0.1034
PANDA_TCP_YAW = -np.pi / 4
PANDA_LOWER = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
PANDA_UPPER = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
PANDA_LIMITS = {name: (lo, hi)
                for name, lo, hi in zip(PANDA_JOINTS, PANDA_LOWER, PANDA_UPPER)}


def panda_dh_fk(q, tcp=False):
    t = np.eye(4)
    for qi, a, d, alpha in zip(q, PANDA_A, PANDA_D, PANDA_ALPHA):
        t = t @ rot_x(alpha) @ trans_x(a) @ rot_z(qi) @ trans_z(d)
    t = t @ trans_z(PANDA_FLANGE_D)                      # panda_link8
    if tcp:
        t = t @ trans_z(PANDA_TCP_D) @ rot_z(PANDA_TCP_YAW)  # panda_hand_tcp
    return t


# --------------------------------------------------------------------------
# hand-written zero poses (verified numerically against the DH formulas)
# --------------------------------------------------------------------------

# UR5, q = 0: tool0 at (a2 + a3, -(d4 + d6), d1 - d5); x_tool = x_base,
# y_tool = z_base, z_tool = -y_base.
UR5_TOOL0_ZERO = np.array([
    [1.0, 0.0, 0.0, -0.81725],
    [0.0, 0.0, -1.0, -0.19145],
    [0.0, 1.0, 0.0, -0.005491],
    [0.0, 0.0, 0.0, 1.0],
])

# Panda, q = 0: flange at (a7, 0, d1 + d3 + d5 - d_flange) = (0.088, 0, 0.926),
# pointing down (R = diag(1, -1, -1)).
PANDA_LINK8_ZERO = np.array([
    [1.0, 0.0, 0.0, 0.088],
    [0.0, -1.0, 0.0, 0.0],
    [0.0, 0.0, -1.0, 0.926],
    [0.0, 0.0, 0.0, 1.0],
])

# ... and the TCP 0.1034 m further down, turned -pi/4 about the flange z.
_H = np.sqrt(0.5)
PANDA_TCP_ZERO = np.array([
    [_H, _H, 0.0, 0.088],
    [_H, -_H, 0.0, 0.0],
    [0.0, 0.0, -1.0, 0.8226],
    [0.0, 0.0, 0.0, 1.0],
])

# Panda "ready" pose q = (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4), which (unlike
# q = 0) lies inside all joint limits.  Numbers computed with the DH formulas
# above and written out by hand.
PANDA_READY_Q = np.array([0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0,
                          np.pi / 2, np.pi / 4])
PANDA_LINK8_READY = np.array([
    [_H, -_H, 0.0, 0.30689056659294117],
    [-_H, -_H, 0.0, 0.0],
    [0.0, 0.0, -1.0, 0.5902820523028393],
    [0.0, 0.0, 0.0, 1.0],
])
PANDA_TCP_READY = np.array([
    [1.0, 0.0, 0.0, 0.30689056659294117],
    [0.0, -1.0, 0.0, 0.0],
    [0.0, 0.0, -1.0, 0.48688205230283926],
    [0.0, 0.0, 0.0, 1.0],
])


# --------------------------------------------------------------------------
# fixtures / helpers
# --------------------------------------------------------------------------

def _load(filename):
    resource = files("tripgen.robots") / filename
    with as_file(resource) as path:
        return Robot(from_urdf(str(path)))


@pytest.fixture(scope="module")
def ur5():
    return _load("ur5.urdf")


@pytest.fixture(scope="module")
def panda():
    return _load("panda.urdf")


def _fk(robot, names, q, link):
    robot.set_actuated_state({n: float(v) for n, v in zip(names, q)})
    t = np.asarray(forward_kinematics(robot, link))
    assert t.shape == (4, 4)
    assert t.dtype == np.float64
    return t


def _random_states(limits, names, seed):
    rng = np.random.default_rng(seed)
    lower = np.array([limits[n][0] for n in names])
    upper = np.array([limits[n][1] for n in names])
    return rng.uniform(lower, upper, size=(N_RANDOM, len(names)))


def _assert_pose(actual, expected, what):
    err = np.max(np.abs(actual - expected))
    assert err <= TOL, (
        f"{what}: max abs error {err:.3e} > {TOL:.0e}\n"
        f"actual=\n{actual}\nexpected=\n{expected}")


# --------------------------------------------------------------------------
# sanity of the reference implementations themselves
# --------------------------------------------------------------------------

def test_reference_zero_poses():
    _assert_pose(ur5_dh_fk(np.zeros(6)), UR5_TOOL0_ZERO, "DH UR5 zero")
    _assert_pose(panda_dh_fk(np.zeros(7)), PANDA_LINK8_ZERO, "DH Panda zero")
    _assert_pose(panda_dh_fk(np.zeros(7), tcp=True), PANDA_TCP_ZERO,
                 "DH Panda TCP zero")
    _assert_pose(panda_dh_fk(PANDA_READY_Q), PANDA_LINK8_READY,
                 "DH Panda ready")
    _assert_pose(panda_dh_fk(PANDA_READY_Q, tcp=True), PANDA_TCP_READY,
                 "DH Panda TCP ready")


# --------------------------------------------------------------------------
# (a) actuated joint names, in tree order
# --------------------------------------------------------------------------

def test_ur5_actuated_names(ur5):
    assert list(ur5.get_actuated_state()) == UR5_JOINTS


def test_panda_actuated_names(panda):
    assert list(panda.get_actuated_state()) == PANDA_JOINTS


# --------------------------------------------------------------------------
# (b) joint limits as written in the URDF files
# --------------------------------------------------------------------------

@pytest.mark.parametrize("robot_fixture, expected", [
    ("ur5", UR5_LIMITS),
    ("panda", PANDA_LIMITS),
])
def test_limits(request, robot_fixture, expected):
    robot = request.getfixturevalue(robot_fixture)
    limits = robot.actuated_limits
    assert set(limits) == set(expected)
    for name, (lo, hi) in expected.items():
        got_lo, got_hi = limits[name]
        assert got_lo == pytest.approx(lo, rel=0, abs=TOL), name
        assert got_hi == pytest.approx(hi, rel=0, abs=TOL), name


# --------------------------------------------------------------------------
# (c) random states vs closed-form DH
# --------------------------------------------------------------------------

def test_ur5_random_states_vs_dh(ur5):
    for k, q in enumerate(_random_states(UR5_LIMITS, UR5_JOINTS, seed=5)):
        _assert_pose(_fk(ur5, UR5_JOINTS, q, "tool0"), ur5_dh_fk(q),
                     f"UR5 tool0, sample {k}, q={q.tolist()}")


@pytest.mark.parametrize("link, tcp", [
    ("panda_link8", False),
    ("panda_hand_tcp", True),
])
def test_panda_random_states_vs_dh(panda, link, tcp):
    for k, q in enumerate(_random_states(PANDA_LIMITS, PANDA_JOINTS, seed=7)):
        _assert_pose(_fk(panda, PANDA_JOINTS, q, link), panda_dh_fk(q, tcp),
                     f"Panda {link}, sample {k}, q={q.tolist()}")


# --------------------------------------------------------------------------
# (d) zero pose against literal matrices
# --------------------------------------------------------------------------

def test_ur5_zero_pose(ur5):
    _assert_pose(_fk(ur5, UR5_JOINTS, np.zeros(6), "tool0"), UR5_TOOL0_ZERO,
                 "UR5 tool0 at q=0")


@pytest.mark.parametrize("link, expected", [
    ("panda_link8", PANDA_LINK8_ZERO),
    ("panda_hand_tcp", PANDA_TCP_ZERO),
])
def test_panda_zero_pose(panda, link, expected):
    # q = 0 lies outside joint 4's limits [-3.0718, -0.0698]; the pose is
    # still well defined and is what the DH table gives.
    _assert_pose(_fk(panda, PANDA_JOINTS, np.zeros(7), link), expected,
                 f"Panda {link} at q=0")


@pytest.mark.parametrize("link, expected", [
    ("panda_link8", PANDA_LINK8_READY),
    ("panda_hand_tcp", PANDA_TCP_READY),
])
def test_panda_ready_pose(panda, link, expected):
    _assert_pose(_fk(panda, PANDA_JOINTS, PANDA_READY_Q, link), expected,
                 f"Panda {link} at the ready pose")
