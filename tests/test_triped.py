"""The TriPed leg and TriPed against the values TriP 1.0.4 produces (trip-notes.md)."""
import numpy as np
import pytest

from tripgen import ClosureError, forward_kinematics
from tripgen.robots import triped, triped_leg
from tripgen.robots.triped import rod_residuals

NAMES = ["swing_left", "swing_right", "extend_joint_ry"]
# actuated -> (gimbal rx, ry, rz), foot position; measured by running TriP 1.0.4
TRIP_TABLE = [
    ((0, 0, 0), (0, -0.449805, 0), (0.443146, 0, -0.028251)),
    ((-0.3, 0.5, -0.2), (0.098644, -0.036579, 0.050122), (0.467200, 0.049177, -0.387519)),
    ((0, 0, 0.5), (0, -0.449805, 0), (0.257963, 0, 0.690489)),
]
FOOT_ROTATION_AT_ZERO = [[0.876543, 0, -0.481324], [0, 1, 0], [0.481324, 0, 0.876543]]


def check_row(robot, actuated, gimbal, foot):
    robot.set_actuated_state(dict(zip(NAMES, actuated)))
    g = robot.get_virtual_state()["gimbal_joint"]
    np.testing.assert_allclose([g["rx"], g["ry"], g["rz"]], gimbal, atol=1e-6)
    np.testing.assert_allclose(forward_kinematics(robot, "A_LL_Joint_FCS")[:3, 3], foot, atol=1e-6)


@pytest.mark.parametrize("row", [0, 2])
def test_cardan_leg_reproduces_trip_where_trip_is_determined(row):
    check_row(triped_leg(), *TRIP_TABLE[row])


def test_cardan_leg_foot_rotation_at_zero():
    robot = triped_leg()
    np.testing.assert_allclose(forward_kinematics(robot, "A_LL_Joint_FCS")[:3, :3],
                               FOOT_ROTATION_AT_ZERO, atol=1e-6)


@pytest.mark.parametrize("row", [0, 1, 2])
def test_trip_rule_reproduces_every_row(row):
    check_row(triped_leg(closure_rule="trip"), *TRIP_TABLE[row])


def test_cardan_leg_closes_the_rods_and_keeps_rz_zero(rng):
    robot = triped_leg()
    for _ in range(50):
        a = rng.uniform(-0.5, 0.5, 3)
        robot.set_actuated_state(dict(zip(NAMES, a)))
        g = robot.get_virtual_state()["gimbal_joint"]
        np.testing.assert_allclose(rod_residuals(g["rx"], g["ry"], g["rz"], a[0], a[1]), 0, atol=1e-12)
        assert abs(g["rz"]) < 1e-12


@pytest.mark.parametrize("swings", [(0.3, 0.34), (-0.35, -0.2), (0.29, -0.29), (-0.1, 0.33),
                                    (0.0, 0.35), (-1.0, 0.5), (-0.6, 1.05)])
def test_round_trip_same_and_opposite_sign_swings(swings):
    # TriP's reverse mapping forces swing_left * swing_right <= 0; same-sign states must work here
    robot = triped_leg()
    robot.set_actuated_state(dict(zip(NAMES, [*swings, 0.3])))
    virtual = robot.get_virtual_state()
    other = triped_leg()
    other.set_virtual_state(virtual)
    np.testing.assert_allclose([other.get_actuated_state()[n] for n in NAMES], [*swings, 0.3],
                               atol=1e-10)


def test_a_gimbal_state_whose_swings_are_beyond_the_limits_is_a_closure_error():
    # the gimbal state of swings (0.4, -0.3) closes the chain, but only with a swing beyond the
    # limits (swing_left <= 0.3): a closure solve accepts only solutions inside the limits
    robot = triped_leg()
    robot.set_actuated_state(dict(zip(NAMES, [0.4, -0.3, 0.3])))
    virtual = robot.get_virtual_state()
    with pytest.raises(ClosureError, match="inside the limits"):
        triped_leg().set_virtual_state(virtual)


def test_unreachable_virtual_gimbal_is_a_closure_error():
    robot = triped_leg()
    with pytest.raises(ClosureError, match="closed_chain"):
        robot.set_virtual_state({"gimbal_joint": {"rx": 0.0, "ry": 0.3, "rz": 0.2}})


def test_full_triped_has_three_independent_legs(rng):
    robot = triped()
    assert len(robot.actuated_names) == 9
    assert robot.leaf_frames == [f"leg_{i}_A_LL_Joint_FCS" for i in range(3)]
    leg = triped_leg()
    a = rng.uniform(-0.4, 0.4, 3)
    leg.set_actuated_state(dict(zip(NAMES, a)))
    robot.set_actuated_state({f"leg_1_{n}": v for n, v in zip(NAMES, a)})
    turn = np.array([[np.cos(-2 * np.pi / 3), -np.sin(-2 * np.pi / 3), 0],
                     [np.sin(-2 * np.pi / 3), np.cos(-2 * np.pi / 3), 0], [0, 0, 1]])
    np.testing.assert_allclose(forward_kinematics(robot, "leg_1_A_LL_Joint_FCS")[:3, 3],
                               turn @ forward_kinematics(leg, "A_LL_Joint_FCS")[:3, 3], atol=1e-12)
    # the other legs stay where they were
    np.testing.assert_allclose(forward_kinematics(robot, "leg_0_A_LL_Joint_FCS")[:3, 3],
                               TRIP_TABLE[0][2], atol=1e-6)


def test_leg_actuated_jacobian_against_finite_differences(rng):
    robot = triped_leg()
    h = 1e-6
    for _ in range(10):
        a = rng.uniform(-0.5, 0.5, 3)
        robot.set_actuated_state(dict(zip(NAMES, a)))
        jac = robot.jacobian("A_LL_Joint_FCS")
        assert jac.shape == (6, 3)
        for k in range(3):
            poses = []
            for sign in (1, -1):
                robot.set_actuated_state(dict(zip(NAMES, a + sign * h * np.eye(3)[k])))
                poses.append(forward_kinematics(robot, "A_LL_Joint_FCS"))
            robot.set_actuated_state(dict(zip(NAMES, a)))
            d_pose = (poses[0] - poses[1]) / (2 * h)
            rotation = forward_kinematics(robot, "A_LL_Joint_FCS")[:3, :3]
            omega = d_pose[:3, :3] @ rotation.T
            np.testing.assert_allclose(jac[:3, k], d_pose[:3, 3], atol=1e-7)
            np.testing.assert_allclose(jac[3:, k], [omega[2, 1], omega[0, 2], omega[1, 0]], atol=1e-7)
