"""The corpus: robot descriptions shaped like published ones (tests/corpus/) — joints named
after their links, a mimic of a mimic with multipliers and offsets, continuous joints, skewed and
negative axes, a deep column of fixed links with a wide fan of sensors, many leaves, xacro macros
in an included file, MJCF default classes and an include.  Every one imports, generates and
validates; the MuJoCo one also matches the mujoco package."""
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

import mujoco
import numpy as np
import pytest

from tripgen import forward_kinematics
from tripgen.readers.loading import load_robot
from tripgen.validate.compare import validate_directory

from conftest import rot_x, rot_y, rot_z

CORPUS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")

# file, its arguments, the end effectors to generate, what the model must have
CASES = {
    "quadruped.urdf": ([], ["FL_foot", "RR_foot"], 12, 6),
    "hand.urdf": ([], ["index_distal", "thumb_tip"], 3, 3),
    "deep_tree.urdf": ([], ["tool"], 5, 10),
    "dual_arm.urdf.xacro": (["torso_height:=0.9"], ["left_tool", "right_tool"], 9, 2),
    "gripper_arm.xml": ([], ["tcp", "left_finger"], 6, 3),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_corpus_model_imports_generates_and_validates(name, tmp_path):
    args, endeffectors, coordinates, leaves = CASES[name]
    path = os.path.join(CORPUS, name)
    robot = load_robot(path, args)
    assert len(robot.actuated_names) == coordinates and len(robot.leaf_frames) == leaves
    result = subprocess.run([sys.executable, "-m", "tripgen", "generate", path, *args, "--name",
                             "robot", "--out", str(tmp_path / "gen"), "--endeffector",
                             ",".join(endeffectors), "--validate"], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "0 failed" in result.stdout and "FAIL" not in result.stdout


@pytest.mark.parametrize("real", ["double", "float"])
def test_leaves_fixed_to_one_link_share_its_kernels(real, tmp_path):
    # tool0, tcp and camera hang off wrist_3 by fixed joints: one set of kernels, the fixed
    # transforms applied by the runtime; validated like any end effector against Python
    path = os.path.join(CORPUS, "cell_arm.urdf")
    out = tmp_path / "gen"
    result = subprocess.run([sys.executable, "-m", "tripgen", "generate", path, "--name", "cell",
                             "--out", str(out), "--real", real], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    report = validate_directory(str(out), robot=load_robot(path), samples=40, ik_samples=20)
    assert report.passed, report.table()
    checked = {check.function for check in report.checks}
    for leaf in ("tool0", "tcp", "camera", "finger_tip", "base_imu"):
        assert {f"cell_fk_{leaf}", f"cell_jacobian_{leaf}"} <= checked
    # base_imu hangs off the base: no coordinate moves it, so it has no IK
    assert {f"cell_ik_{leaf}" for leaf in ("tool0", "tcp", "camera", "finger_tip")} <= checked
    assert "cell_ik_base_imu" not in checked
    kernels = (out / "cell_kernels.c").read_text()
    assert sorted(set(re.findall(r"^/\* cell_k_fk_(\w+):", kernels, re.M))) == \
        ["base_imu", "finger_tip", "tool0"]
    source = (out / "cell.c").read_text()
    assert "static const cell_real_t cell_tool_tcp[16]" in source
    assert "static const cell_real_t cell_tool_camera[16]" in source


def test_the_hands_mimic_of_a_mimic_composes():
    robot = load_robot(os.path.join(CORPUS, "hand.urdf"))
    robot.set_actuated_state({"index_proximal": 0.4})
    # middle = 1.1 * 0.4 + 0.05, distal = 0.7 * middle: the tip turns by their sum about -y
    middle, distal = 1.1 * 0.4 + 0.05, 0.7 * (1.1 * 0.4 + 0.05)
    relative = np.linalg.solve(forward_kinematics(robot, "index_proximal"),
                               forward_kinematics(robot, "index_distal"))
    angle = np.arctan2(-relative[0, 2], relative[0, 0])
    assert angle == pytest.approx(middle + distal)     # R about -y by θ has R[0, 2] = -sin θ


def test_the_mujoco_corpus_model_matches_mujoco_at_every_body_and_site():
    path = os.path.join(CORPUS, "gripper_arm.xml")
    robot = load_robot(path)
    model = mujoco.MjModel.from_xml_path(path)
    data = mujoco.MjData(model)
    rng = np.random.default_rng(9)
    for _ in range(20):
        q = {n: rng.uniform(*np.clip(robot.actuated_limits[n], -2, 2))
             for n in robot.actuated_names}
        robot.set_actuated_state(q)
        for n, value in q.items():
            data.qpos[model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT,
                                                          n)]] = value
        mujoco.mj_kinematics(model, data)
        for kind, count, positions, matrices in (
                (mujoco.mjtObj.mjOBJ_BODY, model.nbody, data.xpos, data.xmat),
                (mujoco.mjtObj.mjOBJ_SITE, model.nsite, data.site_xpos, data.site_xmat)):
            for i in range(1 if kind == mujoco.mjtObj.mjOBJ_BODY else 0, count):
                pose = forward_kinematics(robot, mujoco.mj_id2name(model, kind, i))
                np.testing.assert_allclose(pose[:3, 3], positions[i], atol=1e-12)
                np.testing.assert_allclose(pose[:3, :3], matrices[i].reshape(3, 3), atol=1e-12)


def rpy_matrix(roll, pitch, yaw):
    return rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)


def urdf_link_poses(path, q):
    """Every link's pose by URDF's own definition (origin, then the joint's motion about or
    along its axis; mimics followed), written apart from tripgen's importer."""
    root = ElementTree.parse(path).getroot()
    joints = {j.get("name"): j for j in root.iter("joint")}

    def value(name):
        mimic = joints[name].find("mimic")
        if mimic is None:
            return q.get(name, 0.0)
        return float(mimic.get("multiplier", 1)) * value(mimic.get("joint")) + \
            float(mimic.get("offset", 0))

    child_joint = {j.find("child").get("link"): j for j in joints.values()}
    poses = {}

    def pose(link):
        if link not in poses:
            joint = child_joint.get(link)
            if joint is None:
                poses[link] = np.eye(4)
            else:
                origin = joint.find("origin")
                local = np.eye(4)
                if origin is not None:
                    local[:3, :3] = rpy_matrix(*map(float, origin.get("rpy", "0 0 0").split()))
                    local[:3, 3] = list(map(float, origin.get("xyz", "0 0 0").split()))
                motion = np.eye(4)
                kind = joint.get("type")
                if kind != "fixed":
                    axis_element = joint.find("axis")
                    axis = np.array(list(map(float, (axis_element.get("xyz") if axis_element
                                                     is not None else "1 0 0").split())))
                    axis /= np.linalg.norm(axis)
                    amount = value(joint.get("name"))
                    if kind == "prismatic":
                        motion[:3, 3] = axis * amount
                    else:
                        k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]],
                                      [-axis[1], axis[0], 0]])
                        motion[:3, :3] = np.eye(3) + math.sin(amount) * k + \
                            (1 - math.cos(amount)) * k @ k
                poses[link] = pose(joint.find("parent").get("link")) @ local @ motion
        return poses[link]

    return {link.get("name"): pose(link.get("name")) for link in root.iter("link")}


@pytest.mark.parametrize("name", ["quadruped.urdf", "hand.urdf", "deep_tree.urdf"])
def test_corpus_urdf_links_match_urdfs_own_definition(name):
    path = os.path.join(CORPUS, name)
    robot = load_robot(path)
    links = [link.get("name") for link in ElementTree.parse(path).getroot().iter("link")]
    assert sorted(robot.named_endeffectors) == sorted(links)   # links only: nothing internal
    rng = np.random.default_rng(5)
    for _ in range(10):
        q = {n: rng.uniform(*np.clip(robot.actuated_limits[n], -2, 2))
             for n in robot.actuated_names}
        robot.set_actuated_state(q)
        for link, pose in urdf_link_poses(path, q).items():
            np.testing.assert_allclose(forward_kinematics(robot, link), pose, atol=1e-12,
                                       err_msg=link)
