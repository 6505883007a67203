"""Inverse kinematics: analytic solutions, cold starts on random reachable targets, honesty."""
import copy
import math

import numpy as np
import pytest

from tripgen import (CCDSolver, ClosureError, ModelError, NewtonSolver, Robot,
                     SimpleInvKinSolver, Transformation, forward_kinematics)
from tripgen.robots import closure_excavator, geometric_excavator, panda, triped_leg, ur5
from tripgen.robots.excavator import L_1, L_2, L_3, L_4, L_5
from tripgen.utility import Rotation

from conftest import rot_y, rot_z


def planar(lengths, limits=None):
    objects, parent = [], None
    for i, length in enumerate(lengths):
        joint = Transformation(f"j{i}", {"rz": 0}, ["rz"], parent=parent,
                               limits={"rz": limits} if limits else None)
        link = Transformation(f"l{i}", {"tx": length}, parent=joint)
        objects += [joint, link]
        parent = link
    return Robot(objects)


def two_link_ik(x, y, l1, l2, elbow):
    """Closed-form planar 2R IK; elbow = +1 or -1 picks the branch."""
    c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    q2 = elbow * math.acos(max(-1.0, min(1.0, c2)))
    q1 = math.atan2(y, x) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2))
    return q1, q2


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def random_state(robot, rng, box=math.pi):
    """A random state inside the limits that the mechanism can take (a closed chain's limits are a
    box, and near its corners the rods may not reach: such states are drawn again)."""
    while True:
        state = {n: rng.uniform(max(lo, -box), min(hi, box))
                 for n, (lo, hi) in robot.actuated_limits.items()}
        try:
            copy.deepcopy(robot).set_actuated_state(state)
        except ClosureError:
            continue
        return state


def fk_at(build, state, ee):
    robot = build()
    robot.set_actuated_state(state)
    return forward_kinematics(robot, ee)


def independent_errors(build, result, ee, target):
    pose = fk_at(build, result.actuated_state, ee)
    position = np.linalg.norm(pose[:3, 3] - target[:3, 3])
    orientation = np.linalg.norm(Rotation.from_matrix(target[:3, :3] @ pose[:3, :3].T).as_rotvec())
    return position, orientation


def assert_within_limits(robot, result):
    for name, value in result.actuated_state.items():
        lower, upper = robot.actuated_limits[name]
        assert lower <= value <= upper, (name, value)


# --- analytic solutions ------------------------------------------------------------------------
@pytest.mark.parametrize("elbow", [1, -1])
def test_planar_2r_both_elbow_branches(elbow, rng):
    l1, l2 = 1.0, 0.7
    robot = planar([l1, l2])
    solver = NewtonSolver(robot, "l1")
    for _ in range(50):
        x, y = rng.uniform(0.4, 1.6) * np.array([math.cos(a := rng.uniform(-3, 3)), math.sin(a)])
        q1, q2 = two_link_ik(x, y, l1, l2, elbow)
        seed = [q1 + rng.uniform(-0.2, 0.2), q2 + rng.uniform(-0.2, 0.2)]
        result = solver.solve([x, y, 0.0], seed)
        assert result.converged and result.position_error < 1e-9
        np.testing.assert_allclose([wrap(result.q["j0_rz"] - q1), wrap(result.q["j1_rz"] - q2)], 0,
                                   atol=1e-8)


def test_planar_3r_position_and_heading_analytic(rng):
    lengths = [0.5, 0.4, 0.3]
    robot = planar(lengths)
    solver = NewtonSolver(robot, "l2", weights=(1, 1, 0, 0, 0, 1))
    for _ in range(50):
        x, y, phi = rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-3, 3)
        wx, wy = x - lengths[2] * math.cos(phi), y - lengths[2] * math.sin(phi)
        if not 0.15 < math.hypot(wx, wy) < 0.85:
            continue
        for elbow in (1, -1):
            q1, q2 = two_link_ik(wx, wy, lengths[0], lengths[1], elbow)
            q3 = wrap(phi - q1 - q2)
            target = np.eye(4)
            target[:3, :3] = rot_z(phi)
            target[:3, 3] = [x, y, 0]
            result = solver.solve(target, [q1 + 0.1, q2 - 0.1, q3 + 0.1])
            assert result.converged
            np.testing.assert_allclose([wrap(result.q["j0_rz"] - q1), wrap(result.q["j1_rz"] - q2),
                                        wrap(result.q["j2_rz"] - q3)], 0, atol=1e-8)


@pytest.mark.parametrize("build", [geometric_excavator, closure_excavator])
def test_excavator_against_its_triangles(build, rng):
    robot = build()
    solver = NewtonSolver(robot, "link_2")
    boom = L_1 + L_3 + 0.4
    for _ in range(30):
        a = {"a_1": rng.uniform(0.6, 1.5), "a_2": rng.uniform(0.95, 1.45)}
        target = fk_at(build, a, "link_2")[:3, 3]
        # analytic: planar 2-link in the x-z plane, q_2 < 0 on the cylinder's branch
        x, z = target[0], -target[2]
        q_1, q_2 = two_link_ik(x, z, boom, L_5, -1)
        a_1 = math.sqrt(L_1 ** 2 + L_2 ** 2 - 2 * L_1 * L_2 * math.sin(q_1))
        a_2 = math.sqrt(L_3 ** 2 + L_4 ** 2 - 2 * L_3 * L_4 * math.cos(q_2))
        result = solver.solve(target)
        assert result.converged
        assert result.q["a_1"] == pytest.approx(a_1, abs=1e-9)
        assert result.q["a_2"] == pytest.approx(a_2, abs=1e-9)


def spherical_wrist_arm():
    """6-DOF arm: base yaw, shoulder and elbow pitch, ZYZ spherical wrist."""
    base = Transformation("base_yaw", {"rz": 0}, ["rz"])
    shoulder = Transformation("shoulder", {"tz": 0.4, "ry": 0}, ["ry"], parent=base)
    elbow = Transformation("elbow", {"tx": 0.5, "ry": 0}, ["ry"], parent=shoulder)
    w1 = Transformation("wrist_1", {"tx": 0.45, "rz": 0}, ["rz"], parent=elbow)
    w2 = Transformation("wrist_2", {"ry": 0}, ["ry"], parent=w1)
    w3 = Transformation("wrist_3", {"rz": 0}, ["rz"], parent=w2)
    tool = Transformation("tool", {"tz": 0.1}, parent=w3)
    return Robot([base, shoulder, elbow, w1, w2, w3, tool])


def spherical_wrist_ik(target):
    """All closed-form solutions of spherical_wrist_arm (up to 8)."""
    solutions = []
    wrist = target[:3, 3] - 0.1 * target[:3, 2]
    for q1 in (math.atan2(wrist[1], wrist[0]), math.atan2(wrist[1], wrist[0]) + math.pi):
        r = math.cos(q1) * wrist[0] + math.sin(q1) * wrist[1]
        z = wrist[2] - 0.4
        # shoulder and elbow pitch about y: x' = r, vertical = -z in the rotated plane
        for elbow in (1, -1):
            c = (r * r + z * z - 0.5 ** 2 - 0.45 ** 2) / (2 * 0.5 * 0.45)
            if abs(c) > 1:
                continue
            q3 = elbow * math.acos(c)
            q2 = math.atan2(-z, r) - math.atan2(0.45 * math.sin(q3), 0.5 + 0.45 * math.cos(q3))
            r03 = rot_z(q1) @ rot_y(q2) @ rot_y(q3)
            r36 = r03.T @ target[:3, :3]
            for flip in (1, -1):
                q5 = math.atan2(flip * math.hypot(r36[0, 2], r36[1, 2]), r36[2, 2])
                if abs(math.sin(q5)) < 1e-9:
                    continue
                q4 = math.atan2(flip * r36[1, 2], flip * r36[0, 2])
                q6 = math.atan2(flip * r36[2, 1], -flip * r36[2, 0])
                solutions.append(np.array([q1, q2, q3, q4, q5, q6]))
    return solutions


def test_six_dof_spherical_wrist_closed_form(rng):
    robot = spherical_wrist_arm()
    names = robot.actuated_names
    solver = NewtonSolver(robot, "tool", orientation=True)
    for _ in range(20):
        state = dict(zip(names, rng.uniform(-2.5, 2.5, 6)))
        target = fk_at(spherical_wrist_arm, state, "tool")
        solutions = spherical_wrist_ik(target)
        assert solutions, "the closed form found no solution of a reachable target"
        for analytic in solutions:
            np.testing.assert_allclose(fk_at(spherical_wrist_arm, dict(zip(names, analytic)), "tool"),
                                       target, atol=1e-12)
        chosen = solutions[rng.integers(len(solutions))]
        result = solver.solve(target, chosen + rng.uniform(-0.05, 0.05, 6))
        assert result.converged
        np.testing.assert_allclose([wrap(result.q[n] - v) for n, v in zip(names, chosen)], 0, atol=1e-7)
        cold = solver.solve(target)
        assert cold.converged
        assert min(np.max(np.abs([wrap(cold.q[n] - v) for n, v in zip(names, s)]))
                   for s in solutions) < 1e-6


# --- cold starts on random reachable targets ---------------------------------------------------
COLD_CASES = [
    # build, end effector, full pose, targets, required success rate
    (lambda: planar([0.5, 0.4, 0.3], (-math.pi, math.pi)), "l2", False, 200, 1.0),
    (ur5, "tool0", False, 200, 0.99),
    (ur5, "tool0", True, 200, 0.99),
    (panda, "panda_hand_tcp", False, 200, 0.99),
    (panda, "panda_hand_tcp", True, 200, 0.99),
    (triped_leg, "A_LL_Joint_FCS", False, 200, 0.99),
    (geometric_excavator, "link_2", False, 100, 1.0),
    (closure_excavator, "link_2", False, 100, 1.0),
]


@pytest.mark.slow
@pytest.mark.parametrize("build,ee,full,count,rate", COLD_CASES)
def test_newton_cold_starts(build, ee, full, count, rate):
    rng = np.random.default_rng(7)
    robot = build()
    solver = NewtonSolver(robot, ee, orientation=full)
    successes = 0
    for _ in range(count):
        target = fk_at(build, random_state(robot, rng), ee)
        result = solver.solve(target if full else target[:3, 3])
        position, orientation = independent_errors(build, result, ee, target)
        if result.converged:     # an OK is never a lie
            assert position < 1e-8 and (not full or orientation < 1e-8)
        assert_within_limits(robot, result)
        successes += result.converged
    assert successes / count >= rate


@pytest.mark.parametrize("solver_class,build,ee,full,rate", [
    (CCDSolver, ur5, "tool0", False, 0.9),
    (CCDSolver, lambda: planar([0.5, 0.4, 0.3], (-math.pi, math.pi)), "l2", False, 0.95),
    (CCDSolver, triped_leg, "A_LL_Joint_FCS", False, 0.95),
    (SimpleInvKinSolver, ur5, "tool0", True, 0.8),
    (SimpleInvKinSolver, triped_leg, "A_LL_Joint_FCS", False, 0.95),
    (SimpleInvKinSolver, closure_excavator, "link_2", False, 0.5),
])
def test_trip_solvers_cold_starts_are_honest(solver_class, build, ee, full, rate):
    rng = np.random.default_rng(11)
    robot = build()
    solver = solver_class(robot, ee, orientation=full)
    successes, count = 0, 30
    for _ in range(count):
        target = fk_at(build, random_state(robot, rng), ee)
        result = solver.solve(target if full else target[:3, 3])
        position, orientation = independent_errors(build, result, ee, target)
        assert result.position_error == pytest.approx(position, abs=1e-9)
        if result.converged:
            assert position < 1e-8 and (not full or orientation < 1e-8)
        else:
            assert position > 1e-9 or (full and orientation > 1e-9)
        assert_within_limits(robot, result)
        successes += result.converged
    assert successes / count >= rate


# --- honesty at the edges ----------------------------------------------------------------------
@pytest.mark.parametrize("solver_class", [NewtonSolver, CCDSolver, SimpleInvKinSolver])
def test_unreachable_target_reports_closest_pose(solver_class):
    robot = planar([1.0, 0.7])
    result = solver_class(robot, "l1").solve([3.0, 0.0, 0.0])
    assert not result.converged and result.status == "not_converged"
    assert result.position_error == pytest.approx(3.0 - 1.7, abs=1e-6)
    np.testing.assert_allclose(result.pose[:3, 3], [1.7, 0, 0], atol=1e-6)


def test_far_unreachable_full_pose_on_ur5():
    robot = ur5()
    target = np.eye(4)
    target[:3, 3] = [5.0, 0.0, 0.0]
    result = NewtonSolver(robot, "tool0", orientation=True).solve(target)
    assert not result.converged and math.isfinite(result.position_error)
    assert result.position_error > 3.9
    assert_within_limits(robot, result)


def test_singular_start_and_singular_target_give_no_nan():
    robot = planar([1.0, 0.7])
    solver = NewtonSolver(robot, "l1")
    # fully stretched: the start (zeros) is singular and so is the target
    result = solver.solve([1.7, 0.0, 0.0], [0.0, 0.0])
    assert result.converged and all(math.isfinite(v) for v in result.q.values())
    result = solver.solve([0.0, 1.7, 0.0], [0.0, 0.0])
    assert result.converged
    robot = ur5()
    target = fk_at(ur5, {n: 0.0 for n in robot.actuated_names}, "tool0")
    result = NewtonSolver(robot, "tool0", orientation=True).solve(target, np.zeros(6))
    assert result.converged and result.iterations == 0


def test_limits_are_respected_inside_the_iteration(rng):
    robot = planar([1.0, 0.7], (-0.5, 0.5))
    solver = NewtonSolver(robot, "l1")
    for _ in range(50):
        target = [rng.uniform(-2, 2), rng.uniform(-2, 2), 0.0]
        result = solver.solve(target, rng.uniform(-3, 3, 2))
        assert_within_limits(robot, result)
        if result.active_limits:
            assert set(result.active_limits) <= {"j0_rz", "j1_rz"}
    # a target only reachable beyond the limit: the best pose keeps the joint at its bound
    result = solver.solve([math.cos(1.2) * 1.7, math.sin(1.2) * 1.7, 0.0])
    assert not result.converged and result.active_limits == {"j0_rz": "upper"} \
        or result.active_limits.get("j0_rz") == "upper"


def test_continuous_joint_angles_stay_wrapped(rng):
    robot = planar([1.0, 0.7])
    solver = NewtonSolver(robot, "l1")
    for _ in range(30):
        a = rng.uniform(-math.pi, math.pi)
        result = solver.solve([1.2 * math.cos(a), 1.2 * math.sin(a), 0.0], rng.uniform(-20, 20, 2))
        assert result.converged
        assert all(-math.pi <= v < math.pi for v in result.q.values())


def test_triped_leg_lands_on_target_for_same_sign_swings(rng):
    robot = triped_leg()
    solver = NewtonSolver(robot, "A_LL_Joint_FCS")
    for swings in [(0.3, 0.33), (-0.3, -0.25), (0.28, 0.1), (-0.1, -0.29), (-0.9, 0.8)]:
        state = {"swing_left": swings[0], "swing_right": swings[1], "extend_joint_ry": 0.4}
        target = fk_at(triped_leg, state, "A_LL_Joint_FCS")[:3, 3]
        result = solver.solve_actuated(target)
        assert result.converged and result.position_error < 1e-9
        np.testing.assert_allclose([result[n] for n in state], list(state.values()), atol=1e-6)
        # the virtual chain the solver reports is the mechanism's
        check = triped_leg()
        check.set_actuated_state(dict(result))
        assert check.get_virtual_state()["gimbal_joint"]["rx"] == pytest.approx(
            result.virtual_state["gimbal_joint"]["rx"], abs=1e-9)


def test_a_step_that_cannot_close_ends_its_attempt_and_the_next_restarts(monkeypatch):
    # where no halving of a step closes the chain, the attempt ends; the restart that follows
    # draws its seed for the solver's coordinates (it once read the size of that failed state)
    robot = triped_leg()
    state = {"swing_left": 0.3, "swing_right": 0.2, "extend_joint_ry": 0.4}
    target = fk_at(triped_leg, state, "A_LL_Joint_FCS")[:3, 3]
    close, failed = NewtonSolver._close, []

    def fails_once(self, functions, q, q_new, vc):
        if not failed:
            failed.append(True)
            return None, None
        return close(self, functions, q, q_new, vc)

    monkeypatch.setattr(NewtonSolver, "_close", fails_once)
    result = NewtonSolver(robot, "A_LL_Joint_FCS").solve_actuated(target)
    assert failed and result.restarts >= 1
    assert result.converged and result.position_error < 1e-9


def test_quaternion_joint_stays_unit():
    ball = Transformation("ball", {"qw": 1, "qx": 0, "qy": 0, "qz": 0}, ["qw", "qx", "qy", "qz"])
    arm = Transformation("arm", {"tx": 0.5}, parent=ball)
    robot = Robot([ball, arm])
    goal = Rotation.from_rotvec([0.3, -0.8, 0.5]).as_matrix()
    target = np.eye(4)
    target[:3, :3] = goal
    target[:3, 3] = goal @ [0.5, 0, 0]
    for solver_class in (NewtonSolver, CCDSolver, SimpleInvKinSolver):
        result = solver_class(robot, "arm", orientation=True).solve(target)
        quaternion = np.array([result.q[f"ball_{k}"] for k in ("qw", "qx", "qy", "qz")])
        assert result.converged, solver_class
        assert np.linalg.norm(quaternion) == pytest.approx(1.0, abs=1e-12)
        assert result.quaternions_normalised
        solution = solver_class(robot, "arm", orientation=True).solve_virtual(target)
        assert solution.converged and set(solution["ball"]) == {"qw", "qx", "qy", "qz"}


# --- TriP's API ------------------------------------------------------------------------------
def test_trip_api_solve_actuated_and_virtual():
    robot = triped_leg()
    target = fk_at(triped_leg, {"swing_left": 0.1, "swing_right": -0.2, "extend_joint_ry": 0.3},
                   "A_LL_Joint_FCS")[:3, 3]
    solver = SimpleInvKinSolver(robot, "A_LL_Joint_FCS", update_robot=True)
    solution = solver.solve_actuated(target)
    assert set(solution) == {"swing_left", "swing_right", "extend_joint_ry"} and solution.converged
    np.testing.assert_allclose(forward_kinematics(robot, "A_LL_Joint_FCS")[:3, 3], target, atol=1e-8)
    virtual = CCDSolver(triped_leg(), "A_LL_Joint_FCS").solve_virtual(target)
    assert set(virtual) == {"gimbal_joint", "extend_joint"} and virtual.converged
    with pytest.raises(ModelError, match="orientation=True needs a 4x4 target"):
        NewtonSolver(robot, "A_LL_Joint_FCS", orientation=True).solve_actuated(target)
    with pytest.raises(ModelError, match="3-vector or a 4x4"):
        NewtonSolver(robot, "A_LL_Joint_FCS").solve_actuated([1, 2])
    with pytest.raises(ModelError, match="NaN or infinity"):
        NewtonSolver(robot, "A_LL_Joint_FCS").solve_actuated([1, np.nan, 2])
    with pytest.raises(ModelError, match="not a rigid transform"):
        NewtonSolver(robot, "A_LL_Joint_FCS", orientation=True).solve_actuated(np.ones((4, 4)))
    with pytest.raises(ModelError, match="unknown option 'step'"):
        NewtonSolver(robot, "A_LL_Joint_FCS", options={"step": 1})
    with pytest.raises(ModelError, match="'ankle' is not an end effector"):
        CCDSolver(robot, "ankle")


# --- the damped step's acceptance and its stationary stop (issue 29) -------------------------
# A UR5 state whose target, from the zero seed (the arm stretched: the elbow singular), the plain
# error-damped step overshot across the elbow's singularity and back for 20 steps until it
# stalled; a step that does not lower the weighted error is now refused and damped more.
ACROSS_THE_ELBOW = [0.2352, 1.2465, 0.6167, -2.2665, 1.1925, 0.7532]


def test_a_step_that_would_raise_the_error_is_refused_so_no_step_oscillates():
    names = ur5().actuated_names
    target = fk_at(ur5, dict(zip(names, ACROSS_THE_ELBOW)), "tool0")
    solver = NewtonSolver(ur5(), "tool0", orientation=True, options={"max_restarts": 0})
    result = solver.solve(target, np.zeros(6))
    assert result.converged and result.restarts == 0 and result.iterations <= 12, \
        (result.converged, result.iterations)


def test_an_attempt_ends_at_a_stationary_point_without_waiting_for_the_stall():
    # beyond the reach of a 2R arm: the first step stretches it, and then no step can lower the
    # error (the linear model leaves all of it), so the attempt ends there, not
    # stall_iterations steps later
    robot = planar([1.0, 0.7])
    result = NewtonSolver(robot, "l1", options={"max_restarts": 0}).solve([3.0, 0.0, 0.0])
    assert not result.converged and result.position_error == pytest.approx(1.3, abs=1e-6)
    assert result.iterations < NewtonSolver.default_options["stall_iterations"], \
        result.iterations
