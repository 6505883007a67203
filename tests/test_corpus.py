"""The corpus: robot descriptions shaped like published ones (tests/corpus/) — joints named
after their links, a mimic of a mimic with multipliers and offsets, continuous joints, skewed and
negative axes, a deep column of fixed links with a wide fan of sensors, many leaves, xacro macros
in an included file, MJCF default classes and an include.  Every one imports, generates and
validates; the MuJoCo one also matches the mujoco package."""
import os
import subprocess
import sys

import mujoco
import numpy as np
import pytest

from tripgen import forward_kinematics
from tripgen.loading import load_robot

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
    assert not any(n.endswith(("_origin", "_motion")) and n not in ("index_proximal_origin",)
                   for n in robot.named_endeffectors)
    result = subprocess.run([sys.executable, "-m", "tripgen", "generate", path, *args, "--name",
                             "robot", "--out", str(tmp_path / "gen"), "--endeffector",
                             *endeffectors, "--validate"], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "0 failed" in result.stdout and "FAIL" not in result.stdout


def test_the_hands_mimic_of_a_mimic_composes():
    robot = load_robot(os.path.join(CORPUS, "hand.urdf"))
    robot.set_actuated_state({"index_proximal": 0.4})
    # middle = 1.1 * 0.4 + 0.05, distal = 0.7 * middle: the tip turns by their sum about -y
    middle, distal = 1.1 * 0.4 + 0.05, 0.7 * (1.1 * 0.4 + 0.05)
    relative = np.linalg.solve(forward_kinematics(robot, "index_proximal"),
                               forward_kinematics(robot, "index_distal"))
    angle = np.arctan2(-relative[0, 2], relative[0, 0])
    assert angle == pytest.approx(middle + distal)     # R about -y by θ has R[0, 2] = -sin θ


def test_the_mujoco_corpus_model_matches_mujoco():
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
        site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "tcp")
        pose = forward_kinematics(robot, "tcp")
        np.testing.assert_allclose(pose[:3, 3], data.site_xpos[site], atol=1e-12)
        np.testing.assert_allclose(pose[:3, :3], data.site_xmat[site].reshape(3, 3), atol=1e-12)
