"""MuJoCo (MJCF) models: FK equal to the mujoco package's on models with awkward frames, and
every error naming the file, line and element."""
import math
import subprocess
import sys

import mujoco   # the test extra installs it: a missing reference fails, never skips
import numpy as np
import pytest

from tripgen import Robot, forward_kinematics, from_mjcf
from tripgen.errors import MJCFError

# every way MJCF poses a frame, in degrees with a z-y-x (intrinsic) Euler sequence, nested
# defaults and childclass, a joint's pos and ref, two joints in one body, a slide along a skew
# axis, a <frame>, a site
AWKWARD = """<mujoco model="awkward">
  <compiler angle="degree" eulerseq="zyx"/>
  <default>
    <geom size="0.01"/>
    <joint axis="0 1 0" range="-90 90"/>
    <default class="wrist"><joint axis="1 0 0" limited="false"/></default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.1" euler="30 0 0">
      <geom/><joint name="yaw" axis="0 0 1" pos="0.05 0 0" ref="10"/>
      <body name="upper" pos="0 0 0.3" quat="0.9 0.1 0.3 0">
        <geom/><joint name="shoulder"/>
        <joint name="twist" type="hinge" axis="0.3 0.4 0.5" pos="0 0.02 0"/>
        <body name="fore" pos="0.4 0 0" axisangle="0 0 1 45" childclass="wrist">
          <geom/><joint name="slide" type="slide" axis="1 1 0" range="0 0.2" limited="true"/>
          <frame pos="0 0 0.1" xyaxes="0 1 0 -1 0.2 0">
            <body name="hand" zaxis="0.2 0.3 1">
              <geom/><joint name="roll"/>
              <site name="tcp" pos="0 0 0.12" euler="10 20 30"/>
            </body>
          </frame>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""

# radians, an extrinsic sequence, an <include>, a joint class, an unnamed body, -z and a body
# named like a joint (separate namespaces in MuJoCo)
MAIN = """<mujoco model="legs">
  <compiler angle="radian" eulerseq="XYZ"/>
  <include file="defaults.xml"/>
  <worldbody>
    <body name="hip" euler="0.1 0.2 0.3">
      <geom size="0.02"/><joint name="hip" class="leg" axis="0 0 -1"/>
      <body pos="0.1 0 0">
        <geom size="0.02"/><joint name="knee" class="leg"/>
        <body name="foot" pos="0.2 0 0" euler="0.5 -0.4 1.2">
          <geom size="0.02"/>
          <site name="toe" pos="0.05 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
DEFAULTS = """<mujoco>
  <default><default class="leg"><joint axis="0 1 0" range="-1 1.5"/></default></default>
</mujoco>
"""


def write(tmp_path, text, name="model.xml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def mujoco_poses(path, q_of):
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    for name, value in q_of.items():
        joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        data.qpos[model.jnt_qposadr[joint]] = value
    mujoco.mj_kinematics(model, data)
    poses = {}
    for kind, positions, matrices in ((mujoco.mjtObj.mjOBJ_BODY, data.xpos, data.xmat),
                                      (mujoco.mjtObj.mjOBJ_SITE, data.site_xpos, data.site_xmat)):
        count = model.nbody if kind == mujoco.mjtObj.mjOBJ_BODY else model.nsite
        for i in range(count):
            name = mujoco.mj_id2name(model, kind, i)
            if name and name != "world":
                pose = np.eye(4)
                pose[:3, :3] = matrices[i].reshape(3, 3)
                pose[:3, 3] = positions[i]
                poses[name] = pose
    return poses


# a scene file and a robot in a sub-folder, as MuJoCo Menagerie lays them out: two <worldbody>
# and <compiler> elements, an include at an included file's root (found beside the includer),
# a slide with ref, a joint inside a <frame>, a site by fromto, a default orientation the element
# overrides, a mixed-case Euler sequence
SCENE = """<mujoco model="scene">
  <include file="robot/robot.xml"/>
  <compiler eulerseq="xYz"/>
  <worldbody><body name="table" pos="1 0 0" euler="10 20 30"><geom size="0.1"/></body></worldbody>
</mujoco>
"""
ROBOT = """<mujoco model="robot">
  <compiler angle="degree"/>
  <include file="robot_defaults.xml"/>
  <worldbody>
    <body name="carriage" pos="0 0 0.2" euler="5 10 15">
      <geom size="0.05"/><joint name="rail" type="slide" axis="1 0.5 0" ref="0.1" range="-1 1"/>
      <body name="head" pos="0.1 0 0">
        <geom size="0.05"/>
        <frame pos="0 0.1 0" euler="0 0 90"><joint name="pan" axis="0 1 0" pos="0.02 0 0"/></frame>
        <site name="beam" type="capsule" size="0.01" fromto="0 0 0 0.2 0.1 0.3"/>
        <site name="marker" class="marked" euler="30 0 0"/>
        <site name="default_marker" class="marked"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
ROBOT_DEFAULTS = """<mujoco><default><default class="marked"><site quat="0 1 0 0" pos="0 0 0.1"/>
</default></default></mujoco>
"""


@pytest.mark.parametrize("files", [{"model.xml": AWKWARD},
                                   {"model.xml": MAIN, "defaults.xml": DEFAULTS},
                                   {"model.xml": SCENE, "robot/robot.xml": ROBOT,
                                    "robot/robot_defaults.xml": ROBOT_DEFAULTS}])
def test_fk_equals_mujoco(tmp_path, files):
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        write(tmp_path, text, name)
    path = tmp_path / "model.xml"
    robot = Robot(from_mjcf(path))
    rng = np.random.default_rng(4)
    for _ in range(30):
        q = rng.uniform(-1.2, 1.2, len(robot.actuated_names))
        robot.set_actuated_state(dict(zip(robot.actuated_names, q)))
        expected = mujoco_poses(path, dict(zip(robot.actuated_names, q)))
        assert expected and set(expected) <= set(robot.named_endeffectors)
        for frame, pose in expected.items():
            np.testing.assert_allclose(forward_kinematics(robot, frame), pose, atol=1e-12,
                                       err_msg=frame)


def test_names_limits_and_classes(tmp_path):
    write(tmp_path, DEFAULTS, "defaults.xml")
    robot = Robot(from_mjcf(write(tmp_path, MAIN)))
    assert robot.actuated_names == ["hip", "knee"]
    assert robot.named_endeffectors == ["world", "hip", "foot", "toe"]
    assert robot.actuated_limits == {"hip": (-1.0, 1.5), "knee": (-1.0, 1.5)}
    robot = Robot(from_mjcf(write(tmp_path, AWKWARD)))
    limits = robot.actuated_limits
    assert limits["yaw"] == pytest.approx((-np.pi / 2, np.pi / 2))     # degrees, default class
    assert limits["slide"] == (0.0, 0.2) and limits["roll"] == (-np.inf, np.inf)


BODY = '<worldbody><body name="b">{}</body></worldbody>'


@pytest.mark.parametrize("inner,message", [
    ('<freejoint/>', "<freejoint>: a free joint floats the body"),
    ('<joint name="j" type="free"/>', "<joint name='j'>: a free joint"),
    ('<joint name="j" type="ball"/>', "<joint name='j'>: ball joints are not read yet"),
    ('<joint name="j" class="nope"/>', "<joint name='j'>: class='nope' is not a <default> class"),
    ('<joint name="j" range="1 x"/>', "<joint name='j'>: range='1 x' must be 2 numbers"),
    ('<joint name="j" range="2 1"/>', "the lower end is above the upper"),
    ('<joint name="j" axis="0 0 0"/>', "<joint name='j'>: axis has a zero-length direction"),
    ('<joint name="j"/><joint name="j"/>', "the joint name 'j' is used twice"),
    ('<joint/>', "<joint>: has no name"),
    ('<site name="s" quat="1 0 0 0" euler="0 0 1"/>', "has several orientations"),
    ('<body name="b"/>', "<body name='b'>: the name 'b' names another body"),
    ('<bdy name="c"/>', "<bdy name='c'>: <bdy> is not an element tripgen reads"),
    ('<composite type="grid" count="2 2 1"/>', "<composite> is not an element tripgen reads"),
    ('<site name=""/>', "<site name=''>: has an empty name"),
    ('<joint name=""/>', "<joint name=''>: has no name"),
    ('<frame><joint name="j" type="free"/></frame>', "<joint name='j'>: a free joint"),
])
def test_errors_name_the_file_line_and_element(tmp_path, inner, message):
    path = write(tmp_path, f"<mujoco>\n{BODY.format(inner)}\n</mujoco>")
    with pytest.raises(MJCFError, match=message) as info:
        Robot(from_mjcf(path))
    assert str(info.value).startswith(f"{path}:2: ")


def test_autolimits_false_needs_limited(tmp_path):
    path = write(tmp_path, '<mujoco>\n<compiler autolimits="false"/><worldbody><body name="b">'
                           '<joint name="j" range="0 1"/></body></worldbody></mujoco>')
    with pytest.raises(MJCFError, match="has a range but no limited attribute"):
        from_mjcf(path)


def test_deeply_nested_bodies_load(tmp_path):
    depth = 600
    bodies = "".join(f'<body name="b{i}" pos="0 0 0.01"><joint name="j{i}"/>' for i in range(depth))
    robot = Robot(from_mjcf(write(tmp_path, f"<mujoco><worldbody>{bodies}{'</body>' * depth}"
                                            f"</worldbody></mujoco>")))
    assert len(robot.actuated_names) == depth and robot.leaf_frames == [f"b{depth - 1}"]


def test_file_errors(tmp_path):
    with pytest.raises(MJCFError, match="has no <worldbody>"):
        from_mjcf(write(tmp_path, "<mujoco/>"))
    with pytest.raises(MJCFError, match="root element of an MJCF file must be <mujoco>"):
        from_mjcf(write(tmp_path, "<robot/>"))
    path = write(tmp_path, '<mujoco>\n<include file="missing.xml"/><worldbody/></mujoco>')
    with pytest.raises(MJCFError, match=r"model\.xml:2: <include file='missing.xml'>: no such"):
        from_mjcf(path)
    write(tmp_path, "<robot/>", "robot.urdf")
    with pytest.raises(MJCFError, match="is not an MJCF file"):
        from_mjcf(write(tmp_path, '<mujoco><include file="robot.urdf"/><worldbody/></mujoco>'))
    with pytest.raises(MJCFError, match="malformed XML"):
        from_mjcf(write(tmp_path, "<mujoco><worldbody></mujoco>"))


def test_an_mjcf_file_is_a_cli_model_that_generates_and_validates(tmp_path):
    path = write(tmp_path, AWKWARD)
    result = subprocess.run([sys.executable, "-m", "tripgen", "generate", str(path), "--name",
                             "arm", "--out", str(tmp_path / "gen"), "--endeffector", "tcp",
                             "--validate"], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "arm_ik_tcp" in result.stdout and "FAIL" not in result.stdout


# why tripgen reads MJCF itself rather than through MuJoCo's compiler (issue 28): kinematics
# needs neither masses nor meshes, and MuJoCo's compiler refuses a file without them
KINEMATIC_ONLY = """<mujoco><worldbody><body name="link"><joint name="j" axis="0 0 1"/>
<site name="tip" pos="1 0 0"/></body></worldbody></mujoco>"""
MESH_ELSEWHERE = """<mujoco><asset><mesh name="m" file="meshes/link.stl"/></asset><worldbody>
<body name="link"><joint name="j" axis="0 0 1"/><geom type="mesh" mesh="m"/>
<site name="tip" pos="1 0 0"/></body></worldbody></mujoco>"""


@pytest.mark.parametrize("text, refusal", [(KINEMATIC_ONLY, "mass and inertia"),
                                            (MESH_ELSEWHERE, "link.stl")])
def test_a_file_mujocos_compiler_refuses_for_want_of_masses_or_meshes_loads(tmp_path, text,
                                                                           refusal):
    path = write(tmp_path, text)
    with pytest.raises(ValueError, match=refusal):
        mujoco.MjModel.from_xml_path(str(path))
    robot = Robot(from_mjcf(path))
    robot.set_actuated_state({"j": math.pi / 2})
    assert np.allclose(forward_kinematics(robot, "tip")[:3, 3], [0.0, 1.0, 0.0])
