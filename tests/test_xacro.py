"""xacro models: expanded with the xacro package, with name:=value arguments from the CLI."""
import json
import subprocess
import sys

import numpy as np
import pytest

from tripgen import Robot, URDFError, forward_kinematics, from_urdf


# a dual arm written the way ROS packages write them: a macro per arm, a prefix per side,
# joints named like their links, an argument that changes the geometry
DUAL_ARM = """<?xml version="1.0"?>
<robot name="dual" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="reach" default="0.3"/>
  <xacro:property name="reach" value="$(arg reach)"/>
  <xacro:macro name="arm" params="side y">
    <link name="${side}_shoulder"/>
    <joint name="${side}_shoulder" type="revolute">
      <parent link="torso"/><child link="${side}_shoulder"/>
      <origin xyz="0 ${y} 0.5" rpy="0 0 ${y * pi}"/><axis xyz="0 0 1"/>
      <limit lower="${-pi/2}" upper="${pi/2}" effort="1" velocity="1"/>
    </joint>
    <link name="${side}_hand"/>
    <joint name="${side}_elbow" type="revolute">
      <parent link="${side}_shoulder"/><child link="${side}_hand"/>
      <origin xyz="${reach} 0 0"/><axis xyz="0 1 0"/>
      <limit lower="-2" upper="2" effort="1" velocity="1"/>
    </joint>
  </xacro:macro>
  <link name="torso"/>
  <xacro:arm side="left" y="0.2"/>
  <xacro:arm side="right" y="-0.2"/>
</robot>
"""


def tripgen(*argv, cwd=None):
    return subprocess.run([sys.executable, "-m", "tripgen", *argv], capture_output=True,
                          text=True, cwd=cwd)


@pytest.fixture
def dual(tmp_path):
    path = tmp_path / "dual.urdf.xacro"
    path.write_text(DUAL_ARM)
    return path


def test_macros_and_arguments_expand(dual):
    for args, reach in ((None, 0.3), ({"reach": "0.45"}, 0.45)):
        robot = Robot(from_urdf(dual, args))
        assert robot.actuated_names == ["left_shoulder", "left_elbow", "right_shoulder",
                                        "right_elbow"]
        assert robot.leaf_frames == ["left_hand", "right_hand"]
        pose = forward_kinematics(robot, "left_hand")
        turn = 0.2 * np.pi
        np.testing.assert_allclose(pose[:3, 3], [reach * np.cos(turn), 0.2 + reach * np.sin(turn),
                                                 0.5], atol=1e-12)


def test_xacro_errors_are_one_line_naming_the_file(tmp_path):
    bad = tmp_path / "bad.urdf.xacro"
    bad.write_text('<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                   '<link name="${nope}"/></robot>')
    with pytest.raises(URDFError, match=r"bad\.urdf\.xacro: xacro: name 'nope' is not defined"):
        from_urdf(bad)
    # an error in the expanded URDF names the file and the element, not a line it never had
    wrong = tmp_path / "wrong.urdf.xacro"
    wrong.write_text('<robot name="w" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                     '<xacro:property name="n" value="j"/><link name="a"/><link name="b"/>'
                     '<joint name="${n}" type="revolute"><parent link="a"/><child link="b"/>'
                     '<axis xyz="0 0 0"/></joint></robot>')
    with pytest.raises(URDFError) as info:
        from_urdf(wrong)
    assert str(info.value) == (f"{wrong}: <joint name='j'> <axis>: xyz='0 0 0' has zero "
                               f"length")
    result = tripgen("info", str(bad))
    assert result.returncode == 3 and len(result.stderr.strip().splitlines()) == 1
    with pytest.raises(URDFError, match="are for .xacro files"):
        from_urdf(tmp_path / "plain.urdf", {"reach": "1"})


def test_a_missing_xacro_package_names_the_extra(dual, monkeypatch):
    monkeypatch.setitem(sys.modules, "xacro", None)      # import xacro now raises ImportError
    with pytest.raises(URDFError, match=r"pip install 'tripgen\[xacro\]'"):
        from_urdf(dual)


def test_cli_arguments_generate_validate_and_are_recorded(dual, tmp_path):
    (tmp_path / "pyproject.toml").write_text("")          # the folder's project
    out = tmp_path / "gen"
    result = tripgen("generate", str(dual), "reach:=0.45", "--name", "dual", "--out", str(out),
                     "--validate")
    assert result.returncode == 0, result.stdout + result.stderr
    manifest = json.loads((out / "tripgen.json").read_text())
    assert manifest["model_args"] == ["reach:=0.45"]
    assert tripgen("check", str(dual), "reach:=0.45", "--name", "dual",
                   "--out", str(out)).returncode == 0
    assert tripgen("check", str(dual), "--name", "dual", "--out", str(out)).returncode == 1
    result = tripgen("validate", str(out), "--samples", "3")      # the recorded arguments
    assert result.returncode == 0, result.stdout + result.stderr
    assert tripgen("check", str(dual), "--name", "dual", "--out", str(out),
                   "reach:=0.45").returncode == 0            # arguments after the options too
    for words in (["reach=0.45"], ["reach:=1:=2"]):
        result = tripgen("info", str(dual), *words)
        assert result.returncode == 2 and "is not name:=value" in result.stderr
    result = tripgen("info", str(tmp_path / "gen" / "tripgen.json"), "reach:=1")
    assert result.returncode == 2
