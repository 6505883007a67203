"""Planar 2R and 3R arms against their closed-form forward kinematics and Jacobians."""
import numpy as np

from tripgen import Robot, Transformation, forward_kinematics


def planar_arm(lengths):
    objects, parent = [], None
    for i, length in enumerate(lengths):
        joint = Transformation(f"joint_{i}", {"rz": 0}, ["rz"], parent=parent)
        link = Transformation(f"link_{i}", {"tx": length}, parent=joint)
        objects += [joint, link]
        parent = link
    return Robot(objects)


def closed_form(lengths, q):
    angles = np.cumsum(q)
    x = sum(l * np.cos(a) for l, a in zip(lengths, angles))
    y = sum(l * np.sin(a) for l, a in zip(lengths, angles))
    return x, y, angles[-1]


def test_2r_and_3r_forward_kinematics(rng):
    for lengths in ([1.0, 0.7], [0.5, 0.4, 0.3]):
        robot = planar_arm(lengths)
        names = [f"joint_{i}_rz" for i in range(len(lengths))]
        assert robot.actuated_names == names
        for _ in range(100):
            q = rng.uniform(-np.pi, np.pi, len(lengths))
            robot.set_actuated_state(dict(zip(names, q)))
            pose = forward_kinematics(robot, f"link_{len(lengths) - 1}")
            x, y, phi = closed_form(lengths, q)
            expected = np.array([[np.cos(phi), -np.sin(phi), 0, x], [np.sin(phi), np.cos(phi), 0, y],
                                 [0, 0, 1, 0], [0, 0, 0, 1]])
            np.testing.assert_allclose(pose, expected, atol=1e-14)


def test_2r_jacobian_closed_form(rng):
    l1, l2 = 1.0, 0.7
    robot = planar_arm([l1, l2])
    for _ in range(50):
        q1, q2 = rng.uniform(-np.pi, np.pi, 2)
        robot.set_actuated_state({"joint_0_rz": q1, "joint_1_rz": q2})
        s1, c1, s12, c12 = np.sin(q1), np.cos(q1), np.sin(q1 + q2), np.cos(q1 + q2)
        expected = np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12],
                             [0, 0], [0, 0], [0, 0], [1, 1]])
        np.testing.assert_allclose(robot.jacobian("link_1"), expected, atol=1e-14)
        np.testing.assert_allclose(robot.jacobian("link_1", kind="position"), expected[:3],
                                   atol=1e-14)
        np.testing.assert_allclose(robot.jacobian("link_1", coordinates="virtual"), expected,
                                   atol=1e-14)
