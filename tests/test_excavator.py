"""The excavator: triangle mappings that are true inverses, and the closure-equation variant."""
import math

import numpy as np
import pytest

from tripgen import ClosureError, ModelError, forward_kinematics
from tripgen.robots import closure_excavator, geometric_excavator
from tripgen.robots.excavator import A_1_LIMITS, A_2_LIMITS, L_1, L_2, L_3, L_4, L_5


def random_cylinders(rng, n):
    return np.column_stack([rng.uniform(*A_1_LIMITS, n), rng.uniform(*A_2_LIMITS, n)])


@pytest.mark.parametrize("build", [geometric_excavator, closure_excavator])
def test_actuated_virtual_round_trip(build, rng):
    robot = build()
    assert robot.actuated_names == ["a_1", "a_2"]
    for a_1, a_2 in random_cylinders(rng, 200):
        robot.set_actuated_state({"a_1": a_1, "a_2": a_2})
        virtual = robot.get_virtual_state()
        q_1, q_2 = virtual["q_1"]["ry"], virtual["q_2"]["ry"]
        # the triangles, by the law of cosines
        assert a_1 ** 2 == pytest.approx(L_1 ** 2 + L_2 ** 2 - 2 * L_1 * L_2 * math.sin(q_1), abs=1e-12)
        assert a_2 ** 2 == pytest.approx(L_3 ** 2 + L_4 ** 2 - 2 * L_3 * L_4 * math.cos(q_2), abs=1e-12)
        robot.set_virtual_state(virtual)
        back = robot.get_actuated_state()
        assert back["a_1"] == pytest.approx(a_1, abs=1e-12)
        assert back["a_2"] == pytest.approx(a_2, abs=1e-12)


def test_both_variants_agree_and_fk_matches_closed_form(rng):
    geometric, closure = geometric_excavator(), closure_excavator()
    for a_1, a_2 in random_cylinders(rng, 50):
        state = {"a_1": a_1, "a_2": a_2}
        geometric.set_actuated_state(state)
        closure.set_actuated_state(state)
        pose = forward_kinematics(geometric, "link_2")
        np.testing.assert_allclose(forward_kinematics(closure, "link_2"), pose, atol=1e-12)
        q_1 = geometric.get_virtual_state()["q_1"]["ry"]
        q_2 = geometric.get_virtual_state()["q_2"]["ry"]
        # planar arm in the x-z plane: rotation about y turns x towards -z
        boom = L_1 + L_3 + 0.4
        x = boom * math.cos(q_1) + L_5 * math.cos(q_1 + q_2)
        z = -boom * math.sin(q_1) - L_5 * math.sin(q_1 + q_2)
        np.testing.assert_allclose(pose[:3, 3], [x, 0, z], atol=1e-12)


def test_cylinder_outside_triangle_inequality_is_an_error():
    closure = closure_excavator()
    with pytest.raises(ClosureError, match="closure group 1.*cannot take this state"):
        closure.set_actuated_state({"a_1": L_1 + L_2 + 0.1})
    assert closure.get_actuated_state()["a_1"] == pytest.approx(math.hypot(L_1, L_2))
    geometric = geometric_excavator()
    with pytest.raises(ModelError, match="non-finite"), np.errstate(invalid="ignore"):
        geometric.set_actuated_state({"a_1": L_1 + L_2 + 0.1})


@pytest.mark.parametrize("build", [geometric_excavator, closure_excavator])
def test_actuated_jacobian_against_finite_differences(build, rng):
    robot = build()
    h = 1e-6
    for a in random_cylinders(rng, 10):
        robot.set_actuated_state(dict(zip(robot.actuated_names, a)))
        jac = robot.jacobian("link_2", kind="position")
        for k in range(2):
            poses = []
            for sign in (1, -1):
                robot.set_actuated_state(dict(zip(robot.actuated_names, a + sign * h * np.eye(2)[k])))
                poses.append(forward_kinematics(robot, "link_2")[:3, 3])
            np.testing.assert_allclose(jac[:, k], (poses[0] - poses[1]) / (2 * h), atol=1e-7)
        robot.set_actuated_state(dict(zip(robot.actuated_names, a)))
