"""URDF import against hand-computed poses, and every error naming file, element and name."""
import math

import numpy as np
import pytest

from tripgen import Robot, URDFError, forward_kinematics, from_urdf

from conftest import hom, rot_x, rot_y, rot_z


def write(tmp_path, body, name="robot.urdf"):
    path = tmp_path / name
    path.write_text(f'<?xml version="1.0"?>\n<robot name="test">\n{body}\n</robot>\n')
    return path


def links(*names):
    return "\n".join(f'<link name="{n}"/>' for n in names)


def joint(name, kind, parent, child, extra=""):
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/>'
            f'<child link="{child}"/>{extra}</joint>')


def rodrigues(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def test_fixed_joint_rpy_hand_computed(tmp_path):
    # rpy (pi/2, 0, pi/2): Rz(pi/2) Rx(pi/2) maps x->y, y->z, z->x
    path = write(tmp_path, links("base", "a") + joint(
        "j", "fixed", "base", "a", '<origin xyz="1 2 3" rpy="1.5707963267948966 0 1.5707963267948966"/>'))
    robot = Robot(from_urdf(path))
    assert robot.actuated_names == []
    np.testing.assert_allclose(forward_kinematics(robot, "a"),
                               [[0, 0, 1, 1], [1, 0, 0, 2], [0, 1, 0, 3], [0, 0, 0, 1]], atol=1e-15)
    np.testing.assert_array_equal(forward_kinematics(robot, "base"), np.eye(4))


def test_minus_z_axis_turns_the_other_way(tmp_path):
    path = write(tmp_path, links("base", "a") + joint(
        "j", "revolute", "base", "a", '<axis xyz="0 0 -1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>'))
    robot = Robot(from_urdf(path))
    robot.set_actuated_state({"j": math.pi / 2})
    np.testing.assert_allclose(forward_kinematics(robot, "a")[:3, :3],
                               [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], atol=1e-15)


def test_chain_with_rpy_minus_z_prismatic_oblique_axis_and_mimic(tmp_path, rng):
    body = links("base", "l1", "l2", "l3", "l4", "l5", "tip") + "".join([
        joint("j1", "revolute", "base", "l1",
              '<origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.4 0.5"/><axis xyz="0 0 1"/>'
              '<limit lower="-2" upper="2.5" effort="1" velocity="1"/>'),
        joint("j2", "continuous", "l1", "l2", '<origin xyz="0.5 0 0" rpy="-0.7 0.2 1.1"/><axis xyz="0 0 -1"/>'),
        joint("j3", "prismatic", "l2", "l3", '<origin xyz="0 0.2 0" rpy="0 0.6 0"/><axis xyz="0 1 0"/>'
              '<limit lower="0" upper="0.4" effort="1" velocity="1"/>'),
        joint("j4", "revolute", "l3", "l4", '<origin xyz="0 0 0.25" rpy="0.9 0 -0.3"/><axis xyz="1 1 0.5"/>'
              '<limit lower="-1" upper="1" effort="1" velocity="1"/>'),
        joint("j5", "revolute", "l4", "l5", '<origin xyz="0.1 0 0"/><axis xyz="1 0 0"/>'
              '<mimic joint="j1" multiplier="-2" offset="0.1"/>'
              '<limit lower="-5" upper="5" effort="1" velocity="1"/>'),
        joint("tip_joint", "fixed", "l5", "tip", '<origin xyz="0 0 0.05" rpy="0.1 0.2 0.3"/>'),
    ])
    robot = Robot(from_urdf(write(tmp_path, body)))
    assert robot.actuated_names == ["j1", "j2", "j3", "j4"]
    limits = robot.actuated_limits
    assert limits["j1"] == (-2, 2.5) and limits["j3"] == (0, 0.4)
    assert limits["j2"] == (-math.inf, math.inf)
    assert "tip" in robot.get_endeffectors() and robot.leaf_frames == ["tip"]

    def origin(xyz, rpy):
        return hom(rot_z(rpy[2]) @ rot_y(rpy[1]) @ rot_x(rpy[0]), xyz)

    for _ in range(20):
        q = [rng.uniform(-2, 2.5), rng.uniform(-6, 6), rng.uniform(0, 0.4), rng.uniform(-1, 1)]
        robot.set_actuated_state(dict(zip(robot.actuated_names, q)))
        expected = (origin([0.1, -0.2, 0.3], [0.3, -0.4, 0.5]) @ hom(rot_z(q[0]))
                    @ origin([0.5, 0, 0], [-0.7, 0.2, 1.1]) @ hom(rot_z(-q[1]))
                    @ origin([0, 0.2, 0], [0, 0.6, 0]) @ hom(translation=[0, q[2], 0])
                    @ origin([0, 0, 0.25], [0.9, 0, -0.3]) @ hom(rodrigues([1, 1, 0.5], q[3]))
                    @ origin([0.1, 0, 0], [0, 0, 0]) @ hom(rot_x(-2 * q[0] + 0.1))
                    @ origin([0, 0, 0.05], [0.1, 0.2, 0.3]))
        np.testing.assert_allclose(forward_kinematics(robot, "tip"), expected, atol=1e-13)
    assert robot.get_virtual_state()["l5"]["rx"] == pytest.approx(-2 * q[0] + 0.1)


def test_joint_and_link_order_follow_the_tree(tmp_path):
    body = links("c2", "base", "c1", "c11") + "".join([
        joint("to_c1", "revolute", "base", "c1", '<limit lower="-1" upper="1" effort="1" velocity="1"/>'),
        joint("to_c2", "revolute", "base", "c2", '<limit lower="-1" upper="1" effort="1" velocity="1"/>'),
        joint("to_c11", "continuous", "c1", "c11")])
    robot = Robot(from_urdf(write(tmp_path, body)))
    assert robot.actuated_names == ["to_c1", "to_c11", "to_c2"]
    assert robot.leaf_frames == ["c11", "c2"]


def test_default_axis_is_x_and_missing_limit_bounds_are_unbounded(tmp_path):
    body = links("b", "a") + joint("j", "revolute", "b", "a", '<limit upper="1" effort="1" velocity="1"/>')
    robot = Robot(from_urdf(write(tmp_path, body)))
    assert robot.actuated_limits["j"] == (-math.inf, 1.0)
    robot.set_actuated_state({"j": 0.5})
    np.testing.assert_allclose(forward_kinematics(robot, "a")[:3, :3], rot_x(0.5), atol=1e-15)


LIMIT = '<limit lower="-1" upper="1" effort="1" velocity="1"/>'
ERRORS = [
    ('<robot name="x"><link name="a"></robot>', "robot.urdf:1: XML: malformed XML"),
    (links("a", "b") + joint("j", "revolute", "a", "nowhere", LIMIT),
     "<joint name='j'>: child link 'nowhere' does not exist"),
    (links("a", "b") + joint("j", "revolute", "ghost", "b", LIMIT),
     "<joint name='j'>: parent link 'ghost' does not exist"),
    (links("a", "b") + joint("j", "fixed", "a", "b") + joint("k", "fixed", "b", "a"),
     "the joints <joint name='k'>, <joint name='j'> form a cycle"),
    (links("a", "b", "c") + joint("j", "fixed", "a", "b") + joint("k", "fixed", "b", "a"),
     "<joint name='k'>: the joints <joint name='k'>, <joint name='j'> form a cycle not connected "
     "to the root link 'c'"),
    (links("a", "b", "c") + joint("j", "fixed", "a", "b") + joint("k", "fixed", "c", "b"),
     "<joint name='k'>: link 'b' is already the child of joint 'j'"),
    (links("a", "b", "c", "d") + joint("j", "fixed", "a", "b") + joint("k", "fixed", "c", "d"),
     "several root links \\['a', 'c'\\]"),
    (links("a", "a"), "<link name='a'>: duplicate link name"),
    (links("a", "b", "c") + joint("j", "fixed", "a", "b") + joint("j", "fixed", "b", "c"),
     "<joint name='j'>: duplicate joint name"),
    (links("a", "b") + joint("j", "floating", "a", "b"), "<joint name='j'>: type 'floating' is not supported"),
    (links("a", "b") + joint("j", "planar", "a", "b"), "<joint name='j'>: type 'planar' is not supported"),
    (links("a", "b") + joint("j", "spring", "a", "b"), "unknown joint type 'spring'"),
    (links("a", "b") + joint("j", "fixed", "a", "b", '<origin xyz="1 2"/>'),
     "<joint name='j'> <origin>: xyz='1 2' must be three numbers"),
    (links("a", "b") + joint("j", "fixed", "a", "b", '<origin rpy="0 x 0"/>'),
     "<joint name='j'> <origin>: rpy='0 x 0' is not numeric"),
    (links("a", "b") + joint("j", "revolute", "a", "b", '<axis xyz="0 0 0"/>' + LIMIT),
     "<joint name='j'> <axis>: xyz='0 0 0' has zero length"),
    (links("a", "b") + joint("j", "revolute", "a", "b", '<limit lower="1" upper="-1" effort="1" velocity="1"/>'),
     "<joint name='j'> <limit>: lower=1.0 is greater than upper=-1.0"),
    (links("a", "b") + joint("j", "revolute", "a", "b", '<limit lower="low" upper="1"/>'),
     "<joint name='j'> <limit>: lower='low' is not a number"),
    (links("a", "b") + joint("j", "revolute", "a", "b", LIMIT + '<mimic joint="nope"/>'),
     "<mimic>: joint='nope' is not a joint of this file"),
    (links("a", "b") + '<joint name="j" type="fixed"><child link="b"/></joint>', "has no <parent link=...>"),
    ('<link/>', "<link>: has no name attribute"),
]


@pytest.mark.parametrize("body,message", ERRORS)
def test_errors_name_file_element_and_name(tmp_path, body, message):
    text = body if body.startswith("<robot") else None
    path = tmp_path / "robot.urdf"
    if text:
        path.write_text(text)
    else:
        path = write(tmp_path, body)
    with pytest.raises(URDFError, match=message) as info:
        from_urdf(path)
    assert str(path) in str(info.value)
    assert isinstance(info.value, ValueError)


def test_error_reports_the_line(tmp_path):
    path = write(tmp_path, links("a", "b") + "\n\n" + joint("j", "planar", "a", "b"))
    with pytest.raises(URDFError, match=r"robot\.urdf:6: <joint name='j'>"):
        from_urdf(path)


def test_root_must_be_robot_and_file_must_exist(tmp_path):
    path = tmp_path / "x.urdf"
    path.write_text("<model/>")
    with pytest.raises(URDFError, match="root element of a URDF file must be <robot>"):
        from_urdf(path)
    with pytest.raises(URDFError, match="missing.urdf: file: cannot be read"):
        from_urdf(tmp_path / "missing.urdf")
