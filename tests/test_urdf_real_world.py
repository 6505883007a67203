"""URDF files shaped like the ones people publish: joints named after their links, names that
look like tripgen's internal ones, mimic chains, continuous wheels, odd axes, many leaves — they
load, their errors speak URDF, and they generate and validate."""
import math
import subprocess
import sys

import numpy as np
import pytest

from tripgen import Robot, URDFError, forward_kinematics, from_urdf
from tripgen.errors import ModelError

LIMIT = '<limit lower="-2" upper="2" effort="1" velocity="1"/>'


def joint(name, kind, parent, child, xyz="0 0 0.1", rpy="0 0 0", axis=None, extra=""):
    axis_xml = f'<axis xyz="{axis}"/>' if axis else ""
    limit = LIMIT if kind in ("revolute", "prismatic") else ""
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}" rpy="{rpy}"/>{axis_xml}{limit}{extra}</joint>\n')


def robot_file(tmp_path, body, links, name="robot.urdf"):
    path = tmp_path / name
    path.write_text('<?xml version="1.0"?>\n<robot name="shared">\n'
                    + "".join(f'<link name="{n}"/>\n' for n in links) + body + "</robot>\n")
    return path


def shared_names_arm(tmp_path):
    """A hobby arm whose every joint is named like its child link (legal URDF: separate
    namespaces), with a -z axis, a skewed axis, a continuous wrist and mimic fingers."""
    links = ["base", "shoulder", "elbow", "wrist", "gripper", "finger_l", "finger_r", "tool"]
    body = (joint("shoulder", "revolute", "base", "shoulder", axis="0 0 -1")
            + joint("elbow", "revolute", "shoulder", "elbow", xyz="0.1 0 0.3", axis="0 1 0")
            + joint("wrist", "continuous", "elbow", "wrist", xyz="0.25 0 0", axis="0.6 0.8 0")
            + joint("gripper", "revolute", "wrist", "gripper", xyz="0.05 0 0", rpy="0.3 -0.2 1.0",
                    axis="1 0 0")
            + joint("finger_l", "prismatic", "gripper", "finger_l", axis="0 1 0")
            + joint("finger_r", "prismatic", "gripper", "finger_r", axis="0 -1 0",
                    extra='<mimic joint="finger_l" multiplier="-1" offset="0.01"/>')
            + joint("tool", "fixed", "gripper", "tool", xyz="0 0 0.12"))
    return robot_file(tmp_path, body, links)


def test_joints_named_like_their_links_load_with_the_joint_names_as_coordinates(tmp_path):
    robot = Robot(from_urdf(shared_names_arm(tmp_path)))
    assert robot.actuated_names == ["shoulder", "elbow", "wrist", "gripper", "finger_l"]
    assert robot.named_endeffectors == ["base", "shoulder", "elbow", "wrist", "gripper",
                                        "finger_l", "finger_r", "tool"]
    assert robot.leaf_frames == ["finger_l", "finger_r", "tool"]
    # the shoulder turns about -z: +0.5 moves the elbow (at x = 0.1) towards -y
    robot.set_actuated_state({"shoulder": 0.5})
    np.testing.assert_allclose(forward_kinematics(robot, "elbow")[:3, 3],
                               [0.1 * math.cos(0.5), -0.1 * math.sin(0.5), 0.4], atol=1e-15)
    robot.set_actuated_state({"finger_l": 0.02})
    left = forward_kinematics(robot, "finger_l")[:3, 3]
    right = forward_kinematics(robot, "finger_r")[:3, 3]
    gripper = forward_kinematics(robot, "gripper")
    # finger_r = -1 * 0.02 + 0.01 along -y of the gripper, i.e. +0.01 along its y
    np.testing.assert_allclose(np.linalg.solve(gripper, [*right, 1])[:3], [0, 0.01, 0.1],
                               atol=1e-12)
    np.testing.assert_allclose(np.linalg.solve(gripper, [*left, 1])[:3], [0, 0.02, 0.1],
                               atol=1e-12)


@pytest.mark.parametrize("names", [
    # a joint named like its parent link, like another link, links named like internal frames
    {"joint": "base", "link": "a"},
    {"joint": "b", "link": "a", "other": "b"},
    {"joint": "j", "link": "j_origin"},
    {"joint": "j", "link": "j_motion"},
    {"joint": "j", "link": "j", "other": "j_joint"},
])
def test_no_name_a_user_can_pick_clashes_with_an_internal_one(tmp_path, names):
    links = ["base", names["link"]] + ([names["other"]] if "other" in names else [])
    body = joint(names["joint"], "revolute", "base", names["link"], axis="0 0.6 0.8")
    if "other" in names:
        body += joint("fix", "fixed", names["link"], names["other"])
    robot = Robot(from_urdf(robot_file(tmp_path, body, links)))
    assert robot.actuated_names == [names["joint"]]
    assert robot.named_endeffectors == links
    robot.set_actuated_state({names["joint"]: 0.3})
    pose = forward_kinematics(robot, names["link"])
    axis = np.array([0, 0.6, 0.8])
    np.testing.assert_allclose(pose[:3, :3] @ axis, axis, atol=1e-12)   # a turn about the axis


def test_an_unknown_end_effector_lists_the_links_and_suggests_the_closest(tmp_path):
    robot = Robot(from_urdf(shared_names_arm(tmp_path)))
    with pytest.raises(ModelError) as info:
        robot.resolve_endeffector("gripers")
    message = str(info.value)
    assert "did you mean 'gripper'?" in message and "'finger_r'" in message
    assert "_origin" not in message and "_motion" not in message


def tripgen(*argv):
    return subprocess.run([sys.executable, "-m", "tripgen", *argv], capture_output=True, text=True)


@pytest.mark.slow
def test_a_urdf_whose_joints_share_their_links_names_generates_and_validates(tmp_path):
    model = shared_names_arm(tmp_path)
    result = tripgen("generate", str(model), "--name", "arm", "--out", str(tmp_path / "gen"),
                     "--endeffector", "tool,finger_r", "--validate")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "FAIL" not in result.stdout
    result = tripgen("generate", str(model), "--name", "arm", "--out", str(tmp_path / "gen"),
                     "--endeffector", "gripers")
    assert result.returncode == 3 and "did you mean 'gripper'?" in result.stderr
    assert "_origin" not in result.stderr


def test_many_leaves_by_default_are_announced_with_the_flag_that_picks_fewer(tmp_path):
    links = ["body"] + [f"rotor_{i}" for i in range(8)]
    body = "".join(joint(f"rotor_{i}", "continuous", "body", f"rotor_{i}",
                         xyz=f"{math.cos(i):.3f} {math.sin(i):.3f} 0", axis="0 0 1")
                   for i in range(8))
    model = robot_file(tmp_path, body, links)
    result = tripgen("check", str(model), "--name", "drone", "--out", str(tmp_path / "gen"))
    assert result.returncode == 1
    assert "generating all 8 leaf frames" in result.stderr and "rotor_7" in result.stderr
    assert "--endeffector" in result.stderr
    result = tripgen("check", str(model), "--name", "drone", "--out", str(tmp_path / "gen"),
                     "--endeffector", "rotor_0")
    assert "leaf frames" not in result.stderr


def test_errors_the_model_raises_later_name_the_urdf_element(tmp_path):
    body = joint("j1", "revolute", "base", "l1", xyz="1e39 0 0", axis="0 0 1")
    model = robot_file(tmp_path, body, ["base", "l1"])
    result = tripgen("generate", str(model), "--name", "arm", "--out", str(tmp_path / "gen"),
                     "--real", "float")
    assert result.returncode == 3
    assert f"{model}:5: <joint name='j1'> <origin>: value tx" in result.stderr
