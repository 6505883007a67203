"""Closed-form IK in Python (issue 16's reference): the subproblems against constructed answers,
and every solution of three arm shapes against FK and a dense numeric search."""
import math

import numpy as np
import pytest

from test_families import iiwa_arm, spherical_wrist_arm, wall_arm
from tripgen import NewtonSolver, forward_kinematics
from tripgen.errors import ModelError
from tripgen.closed_form.families import classify
from tripgen.robots import EXAMPLES
from tripgen.closed_form import ClosedFormSolver
from tripgen.closed_form.subproblems import rotation, sp1, sp2, sp3, sp4


def unit(v):
    return v / np.linalg.norm(v)


def close_angle(a, b):
    return abs(math.atan2(math.sin(a - b), math.cos(a - b))) < 1e-9


def test_subproblems_recover_constructed_angles():
    rng = np.random.default_rng(8)
    for _ in range(50):
        k, k2 = unit(rng.normal(size=3)), unit(rng.normal(size=3))
        p, h = rng.normal(size=3), unit(rng.normal(size=3))
        theta, theta2 = rng.uniform(-math.pi, math.pi, 2)
        found, exact = sp1(p, rotation(k, theta) @ p, k)
        assert exact and close_angle(found, theta)
        angles, exact = sp4(h, p, k, float(h @ rotation(k, theta) @ p))
        assert exact and any(close_angle(a, theta) for a in angles)
        assert all(abs(h @ rotation(k, a) @ p - h @ rotation(k, theta) @ p) < 1e-9 for a in angles)
        q = rng.normal(size=3)
        d = float(np.linalg.norm(rotation(k, theta) @ p - q))
        angles, exact = sp3(p, q, k, d)
        assert exact and any(close_angle(a, theta) for a in angles)
        x = rotation(k, theta) @ p
        pairs, exact = sp2(p, rotation(k2, -theta2) @ x, k, k2)
        assert exact and any(close_angle(a, theta) and close_angle(b, theta2) for a, b in pairs)
    # out of reach: the least-squares angle, marked inexact
    angles, exact = sp4(np.array([0.0, 0, 1]), np.array([1.0, 0, 0]), np.array([0.0, 0, 1]), 2.0)
    assert not exact and len(angles) == 1
    assert not sp1(np.array([1.0, 0, 0]), np.array([2.0, 0, 0]), np.array([0.0, 0, 1]))[1]


ARMS = {"ur5": lambda tmp: (EXAMPLES["ur5"](), "tool0"),
        "spherical wrist": lambda tmp: (spherical_wrist_arm(tmp), "flange"),
        "wall, an axis reversed": lambda tmp: (wall_arm(tmp, third_axis="0 -1 0"), "tcp")}


def wrapped_distance(a, b):
    return float(np.max(np.abs(np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b)))))))


@pytest.mark.parametrize("arm", sorted(ARMS))
def test_every_solution_lands_and_none_is_missed(arm, tmp_path):
    robot, ee = ARMS[arm](tmp_path)
    solver = ClosedFormSolver(robot, ee)
    newton = NewtonSolver(robot, ee, orientation=True, options={"max_restarts": 0})
    lower = np.array([robot.actuated_limits[n][0] for n in solver.names])
    upper = np.array([robot.actuated_limits[n][1] for n in solver.names])
    rng = np.random.default_rng(21)
    for _ in range(4):
        q = rng.uniform(np.maximum(lower, -2.5), np.minimum(upper, 2.5))
        target = forward_kinematics(robot, ee, q)
        solutions = solver.solve_all(target)
        assert any(wrapped_distance(s, q) < 1e-8 for s in solutions)
        for s in solutions:
            assert np.all(s >= lower) and np.all(s <= upper)
            pose = forward_kinematics(robot, ee, s)
            assert np.abs(pose[:3, 3] - target[:3, 3]).max() < 1e-10
            assert np.abs(pose[:3, :3] - target[:3, :3]).max() < 1e-10
        assert all(wrapped_distance(a, b) > 1e-6 for i, a in enumerate(solutions)
                   for b in solutions[i + 1:])                       # distinct
        # a dense numeric search from random seeds finds no solution the closed form lacks
        for _ in range(25):
            found = newton.solve(target, rng.uniform(lower, upper))
            if found.converged:
                assert any(wrapped_distance(found.vector, s) < 1e-6 for s in solutions)


def test_out_of_reach_and_unsupported_arms(tmp_path):
    robot = EXAMPLES["ur5"]()
    far = np.eye(4)
    far[:3, 3] = [3.0, 0.0, 0.0]
    assert ClosedFormSolver(robot, "tool0").solve_all(far) == []
    with pytest.raises(ModelError, match="no closed-form IK: none: neither the last three"):
        ClosedFormSolver(spherical_wrist_arm(tmp_path, 1e-6), "flange")
    with pytest.raises(ModelError, match="'panda_joint3' is not a joint that, held, leaves"):
        ClosedFormSolver(EXAMPLES["panda"](), "panda_hand_tcp", given="panda_joint3")
    with pytest.raises(ModelError, match="closure group"):
        ClosedFormSolver(EXAMPLES["triped_leg"](), "A_LL_Joint_FCS")
    # a spherical wrist after axes 2 and 3 that are not parallel: its subproblems couple
    skew = spherical_wrist_arm(tmp_path, third_axis="0 0 1")
    assert classify(skew, "flange").name == "spherical wrist"
    with pytest.raises(ModelError, match="its subproblems couple"):
        ClosedFormSolver(skew, "flange")


SEVEN = {"panda": lambda tmp: (EXAMPLES["panda"](), "panda_hand_tcp", ["panda_joint7"]),
         "iiwa": lambda tmp: (iiwa_arm(tmp), "a7_link", ["a1", "a3", "a5", "a7"])}


@pytest.mark.parametrize("arm", sorted(SEVEN))
def test_a_7r_arm_with_each_joint_given_that_leaves_a_closed_form(arm, tmp_path):
    """Every joint that can be given (in the middle: the joints after it turn with it; at either
    end: the arm seen from its tool), on random targets: the state the target came from is among
    the solutions, each lands on the target with the given joint at its angle."""
    robot, ee, given = SEVEN[arm](tmp_path)
    rng = np.random.default_rng(4)
    for name in given:
        solver = ClosedFormSolver(robot, ee, given=name)
        assert solver.given_name == name and len(solver.names) == 7
        lower = np.array([robot.actuated_limits[n][0] for n in solver.names])
        upper = np.array([robot.actuated_limits[n][1] for n in solver.names])
        k = solver.names.index(name)
        for _ in range(5):
            q = rng.uniform(np.maximum(lower, -2.5), np.minimum(upper, 2.5))
            target = forward_kinematics(robot, ee, q)
            solutions = solver.solve_all(target, given=q[k])
            assert any(wrapped_distance(s, q) < 1e-8 for s in solutions), name
            for s in solutions:
                assert s[k] == q[k] and np.all(s >= lower) and np.all(s <= upper)
                assert np.abs(forward_kinematics(robot, ee, s) - target).max() < 1e-10
    with pytest.raises(ValueError, match="is given: pass its angle"):
        solver.solve_all(target)
    with pytest.raises(ValueError, match="outside its limits"):
        solver.solve_all(target, given=upper[k] + 0.1)


PLANAR = {
    # a SCARA (quill down, tool roll, fingertips off the quill's axis), a planar 3R arm in a
    # vertical plane with a reversed elbow axis, a planar 2R arm (position only)
    "scara": ([("j1", "0 0 0.3", "0 0 0", "0 0 1", "revolute"),
               ("j2", "0.25 0 0", "0 0 0", "0 0 1", "revolute"),
               ("j3", "0.2 0 0", "0 0 0", "0 0 -1", "prismatic"),
               ("j4", "0 0 0", "0 0 0", "0 0 1", "revolute"),
               ("tool", "0 0.02 -0.05", "0 0 0.3", "1 0 0", "fixed")], "tool"),
    "planar 3R": ([("j1", "0 0 0.1", "0 0 0", "0 1 0", "revolute"),
                   ("j2", "0.4 0 0", "0 0 0", "0 -1 0", "revolute"),
                   ("j3", "0.3 0 0", "0 0 0", "0 1 0", "revolute"),
                   ("tip", "0.1 0 0", "0 0 0", "1 0 0", "fixed")], "tip"),
    "planar 2R": ([("j1", "0 0 0", "0 0 0", "0 0 1", "revolute"),
                   ("j2", "0.5 0 0", "0 0 0", "0 0 1", "revolute"),
                   ("tip", "0.4 0 0", "0 0 0", "1 0 0", "fixed")], "tip")}


@pytest.mark.parametrize("arm", sorted(PLANAR))
def test_planar_and_scara_chains_have_every_solution(arm, tmp_path):
    """Both elbows; the state the target came from among them, each landing on it (a 2R chain:
    its position); a dense numeric search finds nothing else."""
    from test_families import urdf
    joints, ee = PLANAR[arm]
    robot = urdf(tmp_path, joints, arm.replace(" ", "_"))
    solver = ClosedFormSolver(robot, ee)
    position_only = solver.geometry.position_only
    assert solver.geometry.method == "planar" and position_only == (arm == "planar 2R")
    newton = NewtonSolver(robot, ee, orientation=not position_only,
                          options={"max_restarts": 0})
    lower = np.array([robot.actuated_limits[n][0] for n in solver.names])
    upper = np.array([robot.actuated_limits[n][1] for n in solver.names])
    rng = np.random.default_rng(9)
    for _ in range(6):
        q = rng.uniform(np.maximum(lower, -2.5), np.minimum(upper, 2.5))
        target = forward_kinematics(robot, ee, q)
        solutions = solver.solve_all(target)
        assert len(solutions) == 2 and any(wrapped_distance(s, q) < 1e-8 for s in solutions)
        for s in solutions:
            pose = forward_kinematics(robot, ee, s)
            assert np.abs(pose[:3, 3] - target[:3, 3]).max() < 1e-10
            if not position_only:
                assert np.abs(pose[:3, :3] - target[:3, :3]).max() < 1e-10
        for _ in range(15):
            found = newton.solve(target, rng.uniform(np.maximum(lower, -3), np.minimum(upper, 3)))
            if found.converged:
                assert any(wrapped_distance(found.vector, s) < 1e-6 for s in solutions)


def test_subproblem_4_says_where_its_angle_is_free_and_where_two_meet():
    from tripgen.closed_form.subproblems import sp4_branches
    z, x = np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0])
    # p along the axis: h^T R p does not move, any angle solves it (a singular branch)
    angles, exact, free = sp4_branches(x, z, z, 0.0)
    assert free and exact and angles == [0.0]
    # nearly along: still two angles, well apart (no rounding decides them)
    tilted = unit(np.array([1e-9, 0.0, 1.0]))
    angles, exact, free = sp4_branches(np.array([0.0, 1.0, 0.0]), tilted, z, 0.0)
    assert not free and exact and len(angles) == 2
    assert abs(abs(angles[0] - angles[1]) - math.pi) < 1e-12
    # the tangent, and two angles closer than rounding decides: one
    for d in (1.0, 1.0 - 2e-16):
        angles, exact, free = sp4_branches(x, x, z, d)
        assert exact and not free and len(angles) == 1 and close_angle(angles[0], 0.0)
    # the zone is relative to the terms, not to a 1 m arm: on a 1 mm vector two angles 5e-7 rad
    # apart miss their middle by 1.25e-16 (below TANGENT of 1) but by 1e3 times their rounding
    size, spread = 1e-3, 5e-7
    angles, exact, free = sp4_branches(x, size * x, z, size * math.cos(spread))
    assert exact and not free and len(angles) == 2
    assert sorted(angles) == pytest.approx([-spread, spread], abs=1e-9)


EDGE_ARMS = {"ur5": lambda tmp: (EXAMPLES["ur5"](), "tool0"),
             "spherical wrist": lambda tmp: (spherical_wrist_arm(tmp), "flange"),
             "panda": lambda tmp: (EXAMPLES["panda"](), "panda_hand_tcp")}


@pytest.mark.parametrize("arm", sorted(EDGE_ARMS))
def test_the_reference_keeps_the_state_at_straight_wrists_elbows_shoulders_and_limits(arm,
                                                                                     tmp_path):
    """The Python reference on a few states of each edge class (tripgen.validate.edges): every
    solution reaches the target (the model's FK) within the limits, and the state is among them
    (up to the self-motion of a singularity it lies on)."""
    from tripgen.validate.edges import EdgeStates
    robot, ee = EDGE_ARMS[arm](tmp_path)
    solver = ClosedFormSolver(robot, ee)
    edges = EdgeStates(robot, ee)
    order = [robot.actuated_names.index(n) for n in solver.names]
    lower = np.array([robot.actuated_limits[n][0] for n in robot.actuated_names])
    upper = np.array([robot.actuated_limits[n][1] for n in robot.actuated_names])
    given = None if solver.given_name is None else robot.actuated_names.index(solver.given_name)
    rng = np.random.default_rng(6)
    for cls in edges.classes(lower, upper):
        if not cls.reachable or cls.name == "mixed":
            continue
        for q in cls.states(rng, 4):
            target = forward_kinematics(robot, ee, q[order])
            solutions = solver.solve_all(target, given=None if given is None else q[given])
            assert solutions, cls.name
            fixed = [j for j in range(len(q)) if j not in edges.free_joints(q)]
            found = np.array(solutions)[:, np.argsort(order)]
            assert min(wrapped_distance(s[fixed], q[fixed]) for s in found) < 1e-4, cls.name
            for s in solutions:
                assert np.all(s >= lower[order]) and np.all(s <= upper[order])
                pose = forward_kinematics(robot, ee, s)
                assert np.abs(pose - target).max() < 1e-9, cls.name
