"""Jacobians against finite differences; symbolic poses against the numeric model."""
import math

import casadi
import numpy as np
import pytest

from tripgen import (CCDSolver, KinematicGroup, NewtonSolver, NotTraceableError, Robot,
                     SimpleInvKinSolver, Transformation, forward_kinematics)
from tripgen.robots import EXAMPLES, panda, ur5
from tripgen.symbolic.kinematics import pose_of_actuated


def sample_state(robot, rng):
    state = {}
    for name, (lower, upper) in robot.actuated_limits.items():
        lower, upper = max(lower, -math.pi), min(upper, math.pi)
        state[name] = rng.uniform(lower, upper)
    return state


def finite_difference_jacobian(robot, ee, h=1e-7):
    """6×N from central differences of the numeric FK; angular part from dR·Rᵀ."""
    base = robot.get_actuated_state()
    rotation = forward_kinematics(robot, ee)[:3, :3]
    columns = []
    for name in robot.actuated_names:
        poses = []
        for sign in (1, -1):
            robot.set_actuated_state({**base, name: base[name] + sign * h})
            poses.append(forward_kinematics(robot, ee))
        d = (poses[0] - poses[1]) / (2 * h)
        w = d[:3, :3] @ rotation.T
        columns.append(np.concatenate([d[:3, 3], [w[2, 1], w[0, 2], w[1, 0]]]))
    robot.set_actuated_state(base)
    return np.column_stack(columns)


@pytest.mark.parametrize("build,ee", [(ur5, "tool0"), (panda, "panda_hand_tcp"), (panda, "panda_link4")])
def test_serial_arm_jacobians_against_finite_differences(build, ee, rng):
    robot = build()
    for _ in range(20):
        robot.set_actuated_state(sample_state(robot, rng))
        jac = robot.jacobian(ee)
        assert jac.shape == (6, len(robot.actuated_names))
        np.testing.assert_allclose(jac, finite_difference_jacobian(robot, ee), atol=1e-7)
        np.testing.assert_array_equal(robot.jacobian(ee, kind="position"), jac[:3])


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_symbolic_pose_equals_numeric_pose(name, rng):
    robot = EXAMPLES[name]()
    for ee in robot.leaf_frames:
        f = casadi.Function("f", [robot.virtual_symbols], [robot.get_symbolic_rep(ee)])
        for _ in range(5):
            robot.set_actuated_state(sample_state(robot, rng) if name != "triped" else
                                     {n: rng.uniform(-0.4, 0.4) for n in robot.actuated_names})
            np.testing.assert_allclose(np.array(f(robot.virtual_vector())),
                                       forward_kinematics(robot, ee), atol=1e-13)


@pytest.mark.parametrize("name", ["ur5", "panda", "excavator"])
def test_symbolic_pose_in_actuated_coordinates(name, rng):
    robot = EXAMPLES[name]()
    a = casadi.SX.sym("a", len(robot.actuated_names))
    ee = robot.leaf_frames[-1]
    f = casadi.Function("f", [a], [pose_of_actuated(robot, ee, a)])
    for _ in range(10):
        state = sample_state(robot, rng)
        robot.set_actuated_state(state)
        np.testing.assert_allclose(np.array(f(robot.actuated_vector())), forward_kinematics(robot, ee),
                                   atol=1e-12)


def test_quaternion_joint_jacobian(rng):
    ball = Transformation("ball", {"qw": 1, "qx": 0, "qy": 0, "qz": 0}, ["qw", "qx", "qy", "qz"])
    arm = Transformation("arm", {"tx": 0.5, "tz": 0.2}, parent=ball)
    robot = Robot([ball, arm])
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    robot.set_virtual_state({"ball": dict(zip(["qw", "qx", "qy", "qz"], q))})
    jac = robot.jacobian("arm", coordinates="virtual")
    # a tangent quaternion velocity dq = 0.5 * (0, w) ⊗ q rotates the arm at angular velocity w
    w = np.array([0.3, -0.2, 0.5])
    qw, qv = q[0], q[1:]
    dq = 0.5 * np.concatenate([[-w @ qv], qw * w + np.cross(w, qv)])
    twist = jac @ dq
    np.testing.assert_allclose(twist[3:], w, atol=1e-12)
    position = forward_kinematics(robot, "arm")[:3, 3]
    np.testing.assert_allclose(twist[:3], np.cross(w, position), atol=1e-12)


def float_only_arm():
    """A planar 2R arm whose shoulder is driven through a mapping written with math (atan)."""
    shoulder = Transformation("shoulder", {"rz": 0}, ["rz"])
    upper = Transformation("upper", {"tx": 0.5}, parent=shoulder)
    group = KinematicGroup("float only", [shoulder], {"a": 0.0},
                           lambda s, t=None: {"shoulder": {"rz": math.atan(s["a"])}},
                           lambda s, t=None: {"a": math.tan(s["shoulder"]["rz"])})
    elbow = Transformation("elbow", {"rz": 0}, ["rz"], parent=upper)
    tip = Transformation("tip", {"tx": 0.4}, parent=elbow)
    return Robot([group, upper, elbow, tip])


def test_untraceable_mapping_has_a_numeric_jacobian():
    robot = float_only_arm()
    robot.set_actuated_state({"a": 0.5, "elbow_rz": 0.7})
    theta = math.atan(0.5)
    # d tip / d a = d tip / d theta * 1 / (1 + a²): wz row 1 / 1.25, the position by the chain rule
    jac = robot.jacobian("tip")
    np.testing.assert_allclose(jac[5], [1 / 1.25, 1.0], atol=1e-9)
    tip_x = 0.5 * math.cos(theta) + 0.4 * math.cos(theta + 0.7)
    tip_y = 0.5 * math.sin(theta) + 0.4 * math.sin(theta + 0.7)
    np.testing.assert_allclose(jac[:2, 0], [-tip_y / 1.25, tip_x / 1.25], atol=1e-9)
    np.testing.assert_allclose(robot.jacobian("tip", coordinates="virtual")[5], [1.0, 1.0])


@pytest.mark.parametrize("solver_class", [NewtonSolver, SimpleInvKinSolver, CCDSolver])
def test_untraceable_mapping_is_solved_numerically_in_python(solver_class):
    robot = float_only_arm()
    reference = float_only_arm()
    reference.set_actuated_state({"a": -0.8, "elbow_rz": 1.1})
    target = forward_kinematics(reference, "tip")[:3, 3]
    result = solver_class(robot, "tip").solve_actuated(target, {"a": 0.2, "elbow_rz": 0.9})
    assert result.converged and result.position_error < 1e-9
    check = float_only_arm()
    check.set_actuated_state(dict(result))
    np.testing.assert_allclose(forward_kinematics(check, "tip")[:3, 3], target, atol=1e-9)
    assert abs(result["elbow_rz"]) == pytest.approx(1.1, abs=1e-7)   # either elbow branch
    # out of reach: an honest miss, not an error
    far = solver_class(robot, "tip").solve_actuated([2.0, 0.0, 0.0])
    assert not far.converged and far.position_error == pytest.approx(1.1, abs=1e-6)


def test_c_generation_of_an_untraceable_mapping_says_only_c_needs_it():
    from tripgen.codegen.api import build_spec
    with pytest.raises(NotTraceableError,
                       match="'float only'.*Only C generation needs a trace") as error:
        build_spec(float_only_arm(), "arm", ["tip"], "double", "test")
    assert "\n" not in str(error.value)


def test_closure_written_with_math_is_rejected():
    from tripgen import ClosureEquation, ModelError
    joint = Transformation("j", {"rz": 0}, ["rz"])
    with pytest.raises(ModelError, match="'bad'.*NaN on casadi symbols"):
        KinematicGroup("bad", [joint], {"a": 0.0},
                       closure=ClosureEquation(lambda v, a: [math.sin(v["j"]["rz"]) - a["a"]]))


def mixed_arm(numeric_first):
    """A planar arm with a closure-equation joint and a joint driven by a float-only mapping, in
    either order along the chain (their virtual coordinates interleave in the solvers' vc)."""
    from tripgen import ClosureEquation
    first = Transformation("first", {"rz": 0}, ["rz"])
    link = Transformation("link", {"tx": 0.5}, parent=first)
    second = Transformation("second", {"rz": 0}, ["rz"], parent=link)
    tip = Transformation("tip", {"tx": 0.4}, parent=second)

    def numeric(joint):
        return KinematicGroup("numeric", [joint], {"a": 0.0},
                              lambda s, t=None: {joint.get_name(): {"rz": math.atan(s["a"])}},
                              lambda s, t=None: {"a": math.tan(s[joint.get_name()]["rz"])})

    def closed(joint):
        name = joint.get_name()
        return KinematicGroup("closed", [joint], {"c": 0.0}, closure=ClosureEquation(
            lambda v, a: [v[name]["rz"] - 0.5 * a["c"] - 0.1 * a["c"] ** 3]))
    groups = [numeric(first), closed(second)] if numeric_first else [closed(first),
                                                                     numeric(second)]
    return Robot([groups[0], link, groups[1], tip])


@pytest.mark.parametrize("numeric_first", [True, False])
def test_closure_and_numeric_groups_on_one_chain(numeric_first):
    robot = mixed_arm(numeric_first)
    state = {"a": 0.4, "c": -0.7}
    robot.set_actuated_state(state)
    jac = robot.jacobian("tip", kind="position")
    for j, name in enumerate(robot.actuated_names):
        shifted = []
        for sign in (1, -1):
            other = mixed_arm(numeric_first)
            other.set_actuated_state({**state, name: state[name] + sign * 1e-6})
            shifted.append(forward_kinematics(other, "tip")[:3, 3])
        np.testing.assert_allclose(jac[:, j], (shifted[0] - shifted[1]) / 2e-6, atol=1e-7)
    reference = mixed_arm(numeric_first)
    reference.set_actuated_state({"a": -0.6, "c": 0.5})
    target = forward_kinematics(reference, "tip")[:3, 3]
    for solver_class in (NewtonSolver, SimpleInvKinSolver, CCDSolver):
        result = solver_class(mixed_arm(numeric_first), "tip").solve_actuated(target)
        assert result.converged, (solver_class.__name__, result.result.message)


def test_a_float_mapping_outside_its_domain_is_no_traceback_for_any_solver():
    joint = Transformation("j", {"rz": 0}, ["rz"])
    arm = Transformation("arm", {"tx": 1.0}, parent=joint)
    group = KinematicGroup("domain", [joint], {"a": 1.0},
                           lambda s, t=None: {"j": {"rz": math.acos(s["a"] - 1.0)}},
                           lambda s, t=None: {"a": math.cos(s["j"]["rz"]) + 1.0})
    robot = Robot([group, arm])
    target = [math.cos(0.8), math.sin(0.8), 0.0]
    for solver_class in (NewtonSolver, SimpleInvKinSolver, CCDSolver):
        result = solver_class(robot, "arm").solve_actuated(target, {"a": 3.0})   # acos(2)
        assert result.converged and result["a"] == pytest.approx(math.cos(0.8) + 1.0, abs=1e-8)


def test_a_solver_uses_its_tolerances_as_they_are_now():
    robot = float_only_arm()
    solver = CCDSolver(robot, "tip")
    assert "within 1e-09 m" in solver.solve_actuated([0.6, 0.3, 0.0]).result.message
    solver.options["tolerance_position"] = 1e-3
    result = solver.solve_actuated([0.6, 0.3, 0.0])
    assert result.converged and "within 0.001 m" in result.result.message
