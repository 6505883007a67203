"""The TriPed against the reference motion of TriP 1.0.4's kinematics tests (19 states of the
three-legged TriPed and its feet; tests/data/triped_reference): what those tests check -- forward
kinematics onto the reference feet, and SimpleInvKinSolver and CCDSolver back onto the reference
joint values -- with tripgen's own, tighter figures, and the limits' dead-point analysis."""
import os

import numpy as np
import pytest

from tripgen import CCDSolver, ClosureError, NewtonSolver, SimpleInvKinSolver, forward_kinematics
from tripgen.robots import triped, triped_leg

DATA = os.path.join(os.path.dirname(__file__), "data", "triped_reference")
JOINTS = np.loadtxt(os.path.join(DATA, "joint_values.csv"), delimiter=",")
FEET = np.loadtxt(os.path.join(DATA, "endeffector_coordinates.csv"), delimiter=",")
COLUMNS = ["swing_left", "extend_joint_ry", "swing_right"]   # per leg, in the files' order
SOLVERS = [NewtonSolver, SimpleInvKinSolver, CCDSolver]


def leg_state(row, leg, prefix=True):
    names = [f"leg_{leg}_{c}" if prefix else c for c in COLUMNS]
    return dict(zip(names, row[3 * leg:3 * leg + 3]))


def test_the_reference_motion_has_19_states_and_lies_inside_the_limits():
    assert JOINTS.shape == FEET.shape == (19, 9)
    limits = triped().actuated_limits
    for row in JOINTS:
        for leg in range(3):
            for name, value in leg_state(row, leg).items():
                assert limits[name][0] <= value <= limits[name][1], (name, value)


def test_forward_kinematics_puts_every_foot_on_the_reference():
    # TriP's test accepts 0.1 m per coordinate; the Cardan rule's feet lie within 14.9 mm of the
    # reference (TriP 1.0.4's own rule: 107 mm)
    robot = triped()
    worst = 0.0
    for row, feet in zip(JOINTS, FEET):
        robot.set_actuated_state({k: v for leg in range(3) for k, v in leg_state(row, leg).items()})
        for leg in range(3):
            foot = forward_kinematics(robot, f"leg_{leg}_A_LL_Joint_FCS")[:3, 3]
            worst = max(worst, float(np.linalg.norm(foot - feet[3 * leg:3 * leg + 3])))
    assert worst < 0.015


@pytest.mark.parametrize("solver_class", SOLVERS)
def test_inverse_kinematics_lands_on_every_reference_foot(solver_class):
    # as TriP's test calls it: one solver per leg, update_robot=False, TriP's mapping argument;
    # TriP's test accepts joint values within 0.03 rad of the reference (tripgen: 0.028, the feet
    # being up to 15 mm off the model's); every solve must land on its target
    robot = triped()
    solvers = [solver_class(robot, f"leg_{leg}_A_LL_Joint_FCS", update_robot=False)
               for leg in range(3)]
    check = triped()
    for row, feet in zip(JOINTS, FEET):
        for leg in range(3):
            tip = {"swing_left": 0, "swing_right": 0, "ry": 0, **leg_state(row, leg)}
            foot = feet[3 * leg:3 * leg + 3]
            result = solvers[leg].solve_actuated(
                target=list(foot), mapping_argument={f"leg_{leg}_closed_chain": [tip]})
            assert result.converged, (leg, result.result.message)
            check.set_actuated_state({n: result[n] for n in leg_state(row, leg)})
            landed = forward_kinematics(check, f"leg_{leg}_A_LL_Joint_FCS")[:3, 3]
            assert np.linalg.norm(landed - foot) < 1e-9
            found = [result[n] for n in leg_state(row, leg)]
            assert np.max(np.abs(np.array(found) - row[3 * leg:3 * leg + 3])) < 0.03


@pytest.mark.parametrize("solver_class", SOLVERS)
def test_trips_own_rule_is_solved_numerically_back_to_the_reference_joints(solver_class):
    # closure_rule="trip" runs IPOPT inside its mappings: no casadi trace, so the solvers take
    # the numeric path; its own feet at the reference joints lead back to those joints
    robot = triped_leg(closure_rule="trip")
    solver = solver_class(robot, "A_LL_Joint_FCS")
    reference = triped_leg(closure_rule="trip")
    for row in JOINTS[::3]:
        state = leg_state(row, 0, prefix=False)
        reference.set_actuated_state(state)
        foot = forward_kinematics(reference, "A_LL_Joint_FCS")[:3, 3]
        result = solver.solve_actuated(foot)
        assert result.converged and result.position_error < 1e-9
        np.testing.assert_allclose([result[n] for n in state], list(state.values()), atol=1e-6)


def test_no_lever_reaches_its_dead_point_inside_the_limits():
    # a dead point: lever and rod in line, d rod / d swing = 0, two swings for one gimbal; each
    # lever keeps the sign of its derivative at the zero state wherever the rods reach
    robot = triped_leg()
    closure = robot.get_groups()["closed_chain"].closure
    (left_lo, left_hi), (right_lo, right_hi) = (robot.actuated_limits[n]
                                                for n in ("swing_left", "swing_right"))

    def derivatives(swings):
        v = closure.solve_virtual(swings, closure.initial["virtual"], closure.initial["actuated"])
        g_a = closure.system.derivatives(v, swings)[1]
        return g_a[0, 1], g_a[1, 0]   # rod 1 moves with swing_right, rod 2 with swing_left

    at_zero = np.sign(derivatives([0.0, 0.0]))
    reached = 0
    for left in np.linspace(left_lo, left_hi, 15):
        for right in np.linspace(right_lo, right_hi, 15):
            try:
                signs = np.sign(derivatives([left, right]))
            except ClosureError:   # beyond the rods' reach (the box's far corner)
                continue
            reached += 1
            assert np.array_equal(signs, at_zero), (left, right)
    assert reached > 0.9 * 15 * 15
    # beyond the corner nearest the dead points both levers have passed theirs
    assert np.all(np.sign(derivatives([0.42, -0.42])) == -at_zero)
