"""Never a false OK: half turns, targets that are not rigid, overflow, closure warm starts and
aliased buffers, in the Python reference and in the generated C alike."""
import math
import os

import numpy as np
import pytest

from tripgen import NewtonSolver, forward_kinematics
from tripgen.codegen.api import build_spec
from tripgen.constants import RIGID_TOLERANCE, Status
from tripgen.errors import ClosureError, ModelError
from tripgen.robots import triped_leg, ur5
from tripgen.solvers.dls import pose_error
from tripgen.utility import Rotation

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OK, NONFINITE, OPTIONS, NOT_RIGID = (Status.OK, Status.ERR_NONFINITE, Status.ERR_OPTIONS,
                                     Status.ERR_NOT_RIGID)
NO_CLOSURE = Status.ERR_NO_CLOSURE
HALF_TURN_Z = np.diag([-1.0, -1.0, 1.0, 1.0])


def load(folder, build, name, real):
    from tripgen.validate.compare import Generated
    spec, _ = build_spec(build(), name, None, real)
    # (built into the content-keyed cache: every test of a folder shares one build)
    return Generated(os.path.join(ROOT, "generated", folder), spec)


@pytest.fixture(scope="module")
def arms():
    return {real: load(folder, ur5, name, real)
            for folder, name, real in (("ur5", "ur5", "double"), ("ur5_float", "ur5f", "float"))}


@pytest.fixture(scope="module")
def legs():
    return {real: load(folder, triped_leg, name, real)
            for folder, name, real in (("triped_leg", "leg", "double"),
                                       ("triped_leg_float", "legf", "float"))}


def arm_pose(q):
    robot = ur5()
    robot.set_actuated_state(dict(zip(robot.actuated_names, q)))
    return forward_kinematics(robot, "tool0")


def true_orientation_error(target, pose):
    return np.linalg.norm(Rotation.from_matrix(target[:3, :3] @ pose[:3, :3].T).as_rotvec())


# --- 1. half turns ------------------------------------------------------------------------------
def rotation_vector(matrix):
    """The IK's orientation error of the identity pose from a target with rotation ``matrix``."""
    target = np.eye(4)
    target[:3, :3] = matrix
    return np.array(pose_error(list(np.eye(4).ravel(order="F")), list(target.ravel(order="F")))[3:])


def test_rotation_vector_is_exact_up_to_a_half_turn():
    rng = np.random.default_rng(3)
    for angle in [math.pi, math.pi - 1e-12, math.pi - 1e-7, 3.0, math.pi / 2, 1.0, 1e-9, 0.0]:
        for _ in range(20):
            axis = rng.normal(size=3)
            axis /= np.linalg.norm(axis)
            rv = rotation_vector(Rotation.from_rotvec(angle * axis).as_matrix())
            assert abs(np.linalg.norm(rv) - angle) < 1e-9
            np.testing.assert_allclose(Rotation.from_rotvec(rv).as_matrix(),
                                       Rotation.from_rotvec(angle * axis).as_matrix(), atol=1e-9)
    for flip in (np.diag([-1.0, -1, 1]), np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1])):
        assert abs(np.linalg.norm(rotation_vector(flip)) - math.pi) < 1e-12


def test_pose_error_is_the_position_difference_and_the_rotation_vector():
    rng = np.random.default_rng(4)
    for _ in range(50):
        pose, target = np.eye(4), np.eye(4)
        pose[:3, :3] = Rotation.from_rotvec(rng.normal(size=3)).as_matrix()
        target[:3, :3] = Rotation.from_rotvec(rng.normal(size=3)).as_matrix()
        pose[:3, 3], target[:3, 3] = rng.normal(size=3), rng.normal(size=3)
        error = pose_error(list(pose.ravel(order="F")), list(target.ravel(order="F")))
        np.testing.assert_allclose(error[:3], target[:3, 3] - pose[:3, 3], atol=1e-15)
        np.testing.assert_allclose(
            error[3:], Rotation.from_matrix(target[:3, :3] @ pose[:3, :3].T).as_rotvec(), atol=1e-9)


@pytest.mark.parametrize("flip", [HALF_TURN_Z, np.diag([1.0, -1, -1, 1]), np.diag([-1.0, 1, -1, 1])])
def test_python_newton_sees_a_half_turn(flip):
    q = np.array([0.3, -1.2, 1.1, -0.4, 0.9, 0.2])
    target = arm_pose(q) @ flip
    solver = NewtonSolver(ur5(), "tool0", orientation=True)
    result = solver.solve(target, q)
    assert result.iterations > 0
    if result.converged:
        assert true_orientation_error(target, result.pose) < 1e-8
    else:
        assert result.orientation_error > 1e-3


def test_c_ik_sees_a_half_turn_in_double_and_float(arms):
    rng = np.random.default_rng(5)
    for _ in range(20):
        q = rng.uniform(-2.5, 2.5, 6)
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        flip = np.eye(4)
        flip[:3, :3] = Rotation.from_rotvec((math.pi - rng.choice([0.0, 1e-12])) * axis).as_matrix()
        target = arm_pose(q) @ flip
        for real, arm in arms.items():
            step = arm.ffi.new(f"{arm.ctype}[6]")
            residuals = arm.ffi.new(f"{arm.ctype}[3]")
            assert arm.call("ik_step", "tool0", arm.array(q), arm.array(target.ravel(order="F")),
                            arm.ffi.NULL, step, residuals) == OK
            assert abs(residuals[1] - math.pi) < 1e-4      # the error at the seed is a half turn
            status, out, result = arm.ik("tool0", target, q)
            assert result.iterations > 0
            if status == OK:
                _, pose = arm.fk("tool0", out)
                assert true_orientation_error(target, pose) < (1e-8 if real == "double" else 1e-4)


# --- 2. targets that are not rigid ----------------------------------------------------------------
def not_rigid(pose):
    scaled, reflected, zero, sheared, last_row = (pose.copy() for _ in range(5))
    scaled[:3, :3] *= 2
    reflected[:3, 2] *= -1
    zero[:3, :3] = 0
    sheared[0, 1] += 0.01
    last_row[3, 0] = 0.5
    return [scaled, reflected, zero, sheared, last_row]


def test_c_ik_rejects_targets_that_are_not_rigid(arms):
    q = np.array([0.3, -1.2, 1.1, -0.4, 0.9, 0.2])
    pose = arm_pose(q)
    for arm in arms.values():
        for target in not_rigid(pose):
            status, _, result = arm.ik("tool0", target, q)
            assert status == NOT_RIGID and result.status == NOT_RIGID
            next_q = arm.ffi.new(f"{arm.ctype}[6]")
            residuals = arm.ffi.new(f"{arm.ctype}[3]")
            assert arm.call("ik_step", "tool0", arm.array(q), arm.array(target.ravel(order="F")),
                            arm.ffi.NULL, next_q, residuals) == NOT_RIGID
        # any non-finite option is ERR_NONFINITE, whatever else is wrong
        options = arm.options()
        options.damping = math.nan
        assert arm.ik("tool0", not_rigid(pose)[0], q, options)[0] == NONFINITE
        # rounding far below the tolerance is still rigid
        nearly = pose.copy()
        nearly[:3, :3] *= 1 + 0.1 * RIGID_TOLERANCE[arm.real]
        assert arm.ik("tool0", nearly, q)[0] == OK


def test_python_rejects_targets_that_are_not_rigid():
    q = np.array([0.3, -1.2, 1.1, -0.4, 0.9, 0.2])
    solver = NewtonSolver(ur5(), "tool0", orientation=True)
    for target in not_rigid(arm_pose(q)):
        with pytest.raises(ModelError, match="not a rigid transform"):
            solver.solve(target, q)


# --- 3. overflow is not a closure failure -----------------------------------------------------------
def test_c_overflow_is_nonfinite_or_options(arms):
    q = np.array([0.3, -1.2, 1.1, -0.4, 0.9, 0.2])
    for real, arm in arms.items():
        options = arm.options()
        options.weights[0] = 1e155 if real == "double" else 1e19
        assert arm.ik("tool0", arm_pose(q), q, options)[0] == OPTIONS
        options = arm.options()
        options.damping = 1e7
        assert arm.ik("tool0", arm_pose(q), q, options)[0] == OPTIONS
        far = arm_pose(q)
        far[0, 3] = 1e155 if real == "double" else 1e20
        assert arm.ik("tool0", far, q)[0] == NONFINITE
        status, pose = arm.fk("tool0", [1e300 if real == "double" else 1e38] * 6)
        assert status == OK and np.all(np.isfinite(pose))   # any finite angle has a pose


def test_python_overflow_is_an_error_naming_it():
    q = np.zeros(6)
    far = arm_pose(q)
    far[0, 3] = 1e155
    with pytest.raises(ModelError, match="overflows"):
        NewtonSolver(ur5(), "tool0", orientation=True).solve(far, q)
    with pytest.raises(ModelError, match="at most 1e"):
        NewtonSolver(ur5(), "tool0", weights=[1e155, 1, 1, 0, 0, 0])
    with pytest.raises(ModelError, match="damping"):
        NewtonSolver(ur5(), "tool0", options={"damping": 1e9})


# --- 4. the closed chain's reverse mapping with a warm start ----------------------------------------
ISSUE_STATE, ISSUE_WARM = (-0.3164, -0.0275), (0.3010, 0.3379)


def group_maps(leg):
    a2v = getattr(leg.lib, f"{leg.p}_closed_chain_actuated_to_virtual")
    v2a = getattr(leg.lib, f"{leg.p}_closed_chain_virtual_to_actuated")
    return a2v, v2a


def test_c_warm_start_chooses_only_among_solutions_inside_the_limits(legs):
    for real, leg in legs.items():
        a2v, v2a = group_maps(leg)
        tolerance = 1e-9 if real == "double" else 2e-4
        v = leg.ffi.new(f"{leg.ctype}[3]")
        assert a2v(leg.array(ISSUE_STATE), leg.ffi.NULL, v) == OK
        out = leg.ffi.new(f"{leg.ctype}[2]")
        assert v2a(v, leg.array(ISSUE_WARM), out) == OK
        np.testing.assert_allclose(list(out), ISSUE_STATE, atol=tolerance)
        # warm start and output in one buffer
        shared = leg.array(ISSUE_WARM)
        assert v2a(v, shared, shared) == OK
        assert list(shared) == list(out)
        # many states and warm starts inside the limits: always the state, never outside
        rng = np.random.default_rng(11)
        lower = np.array(list(getattr(leg.lib, f"{leg.p}_actuated_lower")))[:2]
        upper = np.array(list(getattr(leg.lib, f"{leg.p}_actuated_upper")))[:2]
        closed = skipped = 0
        while closed < 300:
            a = rng.uniform(lower, upper)
            warm = rng.uniform(lower, upper)
            status = a2v(leg.array(a), leg.ffi.NULL, v)
            if status == NO_CLOSURE:
                skipped += 1   # near the box's far corner the rods cannot reach: 3 % of it
                continue
            assert status == OK
            closed += 1
            assert v2a(v, leg.array(warm), out) == OK
            np.testing.assert_allclose(list(out), a, atol=tolerance)
        assert skipped < 0.08 * (closed + skipped)


def test_python_warm_start_chooses_only_among_solutions_inside_the_limits():
    robot = triped_leg()
    closure = robot.get_groups()["closed_chain"].closure
    v = closure.solve_virtual(ISSUE_STATE, closure.initial["virtual"])
    np.testing.assert_allclose(closure.solve_actuated(v, ISSUE_WARM), ISSUE_STATE, atol=1e-9)
    # the gimbal state of swings (0.4, -0.3) closes only with a swing beyond the limits
    with pytest.raises(ClosureError, match="inside the limits"):
        closure.solve_actuated(closure.solve_virtual((0.4, -0.3), closure.initial["virtual"]),
                               (0.3, -0.3))


def test_c_outputs_may_alias_inputs(arms, legs):
    arm = arms["double"]
    q = [0.3, -1.2, 1.1, -0.4, 0.9, 0.2]
    buffer = arm.array(q + [0.0] * 30)
    assert arm.call("fk", "tool0", buffer, buffer) == OK
    np.testing.assert_array_equal(np.array(list(buffer))[:16], arm.fk("tool0", q)[1].ravel(order="F"))
    buffer = arm.array(q + [0.0] * 30)
    assert arm.call("jacobian", "tool0", buffer, buffer) == OK
    np.testing.assert_array_equal(np.array(list(buffer)), arm.jacobian("tool0", q)[1].ravel(order="F"))
    target = arm_pose(np.array(q) + 0.05)
    expected = arm.ik("tool0", target, q)
    shared = arm.array(list(target.ravel(order="F")))
    result = arm.ffi.new(f"{arm.p}_ik_result_t *")
    assert arm.call("ik", "tool0", shared, arm.array(q), arm.ffi.NULL, shared, result) == expected[0]
    np.testing.assert_array_equal(list(shared)[:6], expected[1])
    leg = legs["double"]
    state = leg.array([0.2, -0.1, 0.3, 0.0, 0.0, 0.0])
    status, v = leg.actuated_to_virtual([0.2, -0.1, 0.3])
    assert getattr(leg.lib, f"{leg.p}_actuated_to_virtual")(state, leg.ffi.NULL, state) == status
    np.testing.assert_array_equal(list(state)[:leg.spec.nv], v)
    status, q_back = leg.virtual_to_actuated(v)
    shared = leg.array(list(v))
    assert getattr(leg.lib, f"{leg.p}_virtual_to_actuated")(shared, leg.ffi.NULL, shared) == status
    np.testing.assert_array_equal(list(shared)[:3], q_back)


def test_a_quaternion_joint_at_a_non_rotation_is_nonfinite_in_c(tmp_path):
    # a ball joint's rotation is NaN at q = 0 (and for huge q): FK and Jacobian say so, on an
    # otherwise open chain, instead of an OK with NaN in the rotation
    from tripgen import Robot, Transformation
    from tripgen.codegen.api import build_spec, generate
    from tripgen.codegen.write import write_files
    from tripgen.validate.compare import Generated
    ball = Transformation("ball", {"qw": 1, "qx": 0, "qy": 0, "qz": 0},
                          state_variables=["qw", "qx", "qy", "qz"])
    tool = Transformation("tool", {"tx": 0.2}, parent=ball)
    robot = Robot([ball, tool])
    write_files(generate(robot, "ball", ["ball"]), str(tmp_path / "ball"))
    spec, _ = build_spec(robot, "ball", ["ball"])
    generated = Generated(str(tmp_path / "ball"), spec, str(tmp_path / "build"))
    for q in ([0.0, 0.0, 0.0, 0.0], [1e200, 1e200, 0.0, 0.0]):
        assert generated.fk("ball", q)[0] == 2
        assert generated.jacobian("ball", q)[0] == 2
    status, pose = generated.fk("ball", [1.0, 0.0, 0.0, 0.0])
    assert status == 0 and np.allclose(pose, np.eye(4))


# --- 5. tracking across a jump -------------------------------------------------------------------
# issue 25, defect 4: tracked at the first state, the tracked FK at the second was OK with the foot
# at z = -0.423 (the gimbal tipped over to ry = 1.707, a solution with the same assembly-mode
# sign), where the FK gives z = 0.800; and the next small step stayed there
ISSUE_TRACKED, ISSUE_JUMPED = (-1.02, 0.76, 1.16), (0.10, -0.25, 0.58)


def tracked_call(leg, track, kind, q):
    """(status, result) of track_fk / track_jacobian at q: 4x4 pose or 6 x NQ Jacobian."""
    n = 16 if kind == "fk" else 6 * leg.spec.nq
    out = leg.ffi.new(f"{leg.ctype}[{n}]")
    status = leg.call(f"track_{kind}", "a_ll_joint_fcs", track, leg.array(q), out)
    return status, np.array(list(out)).reshape(-1 if kind == "jacobian" else 4, 4 if kind == "fk"
                                               else leg.spec.nq, order="F")


def test_c_tracking_after_a_jump_keeps_the_branch_of_the_untracked_functions(fresh_legs):
    for real, leg in fresh_legs.items():
        tolerance = 1e-9 if real == "double" else 2e-4
        for kind in ("fk", "jacobian"):
            track = leg.ffi.new(f"{leg.p}_track_t *")
            assert getattr(leg.lib, f"{leg.p}_track_init")(track, leg.array(ISSUE_TRACKED)) == OK
            q = np.array(ISSUE_JUMPED)
            for _ in range(3):   # the jump, then small steps from there
                status, tracked = tracked_call(leg, track, kind, q)
                plain_status, plain = getattr(leg, kind)("a_ll_joint_fcs", q)
                assert plain_status == OK
                assert status == OK, (real, kind, q)   # the jump is solved as untracked
                scale = 1.0 if kind == "fk" else max(1.0, np.abs(plain).max())
                np.testing.assert_allclose(tracked, plain, atol=tolerance * scale)
                q = q + [1e-3, -2e-3, 1e-3]
            if kind == "fk":
                assert abs(plain[2, 3] - 0.80) < 0.01   # the foot up, the gimbal at ry -0.54
