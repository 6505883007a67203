"""Denavit–Hartenberg tables against closed-form FK, in both conventions, and as CLI models."""
import json
import math
import subprocess
import sys

import numpy as np
import pytest

from tripgen import Robot, forward_kinematics, from_dh
from tripgen.errors import DHError

from conftest import hom, rot_x, rot_z


def rx(a):
    return hom(rot_x(a))


def rz(a):
    return hom(rot_z(a))


def tx(a):
    return hom(translation=(a, 0, 0))


def tz(d):
    return hom(translation=(0, 0, d))


def closed_form(rows, q, convention, scale=1.0):
    """The product of the DH matrices, written from the convention's definition."""
    pose = np.eye(4)
    for row, value in zip(rows, q):
        revolute = row.get("type", "revolute") == "revolute"
        theta = row.get("theta", 0.0) * scale + (row.get("offset", 0.0) * scale + value
                                                 if revolute else 0.0)
        d = row.get("d", 0.0) + (0.0 if revolute else row.get("offset", 0.0) + value)
        alpha = row["alpha"] * scale
        if convention == "standard":
            pose = pose @ rz(theta) @ tz(d) @ tx(row["a"]) @ rx(alpha)
        else:
            pose = pose @ rx(alpha) @ tx(row["a"]) @ rz(theta) @ tz(d)
    return pose


# the UR5's published standard DH parameters (Universal Robots), with a made-up offset
UR5 = [{"name": "shoulder_pan", "a": 0.0, "alpha": math.pi / 2, "d": 0.089159},
       {"name": "shoulder_lift", "a": -0.425, "alpha": 0.0, "d": 0.0, "offset": -0.1},
       {"name": "elbow", "a": -0.39225, "alpha": 0.0, "d": 0.0},
       {"name": "wrist_1", "a": 0.0, "alpha": math.pi / 2, "d": 0.10915},
       {"name": "wrist_2", "a": 0.0, "alpha": -math.pi / 2, "d": 0.09465},
       {"name": "wrist_3", "a": 0.0, "alpha": 0.0, "d": 0.0823,
        "lower": -6.28, "upper": 6.28}]

# a SCARA-like arm in Craig's (modified) convention, degrees, with a prismatic row
SCARA = [{"a": 0.0, "alpha": 0.0, "d": 0.4, "lower": -150, "upper": 150},
         {"a": 0.35, "alpha": 0.0, "d": 0.0, "theta": 10.0, "offset": 5.0},
         {"a": 0.3, "alpha": 180.0, "d": 0.0, "theta": 30.0, "type": "prismatic",
          "offset": 0.05, "lower": 0.0, "upper": 0.3},
         {"a": 0.0, "alpha": 0.0, "d": 0.1, "type": "revolute"}]


@pytest.mark.parametrize("rows,convention,unit", [(UR5, "standard", "rad"),
                                                  (UR5, "modified", "rad"),
                                                  (SCARA, "modified", "deg"),
                                                  (SCARA, "standard", "deg")])
def test_fk_equals_the_closed_form(rows, convention, unit):
    robot = Robot(from_dh({"convention": convention, "angle_unit": unit, "joints": rows}))
    scale = math.pi / 180 if unit == "deg" else 1.0
    rng = np.random.default_rng(2)
    last = robot.leaf_frames[0]
    assert last == f"link{len(rows)}"
    for _ in range(20):
        q = rng.uniform(-2, 2, len(rows))
        robot.set_actuated_state(dict(zip(robot.actuated_names, q)))
        np.testing.assert_allclose(forward_kinematics(robot, last),
                                   closed_form(rows, q, convention, scale), atol=1e-12)


def test_names_limits_units_and_frames():
    robot = Robot(from_dh({"convention": "modified", "angle_unit": "deg", "joints": SCARA,
                           "tool": {"xyz": [0, 0, 0.05], "rpy": [0, 0, 90]}}))   # degrees
    assert robot.actuated_names == ["joint1", "joint2", "joint3", "joint4"]
    assert robot.named_endeffectors == ["base", "link1", "link2", "link3", "link4", "tool"]
    lower, upper = robot.actuated_limits["joint1"]
    assert (lower, upper) == pytest.approx((-150 * math.pi / 180, 150 * math.pi / 180))
    assert robot.actuated_limits["joint3"] == (0.0, 0.3)          # prismatic: metres
    assert robot.actuated_limits["joint2"] == (-math.inf, math.inf)
    np.testing.assert_allclose(np.linalg.solve(forward_kinematics(robot, "link4"),
                                               forward_kinematics(robot, "tool")),
                               tz(0.05) @ rz(math.pi / 2), atol=1e-12)


@pytest.mark.parametrize("table,message", [
    ([{"a": 0, "alpha": 0}], r"joints\[0\]: has no 'd'"),
    ([{"a": 0, "alpha": 0, "d": 0, "twist": 1}], r"joints\[0\]: unknown keys \['twist'\]"),
    ([{"a": 0, "alpha": 0, "d": 0, "type": "ball"}], r"joints\[0\]: type='ball'"),
    ([{"a": "x", "alpha": 0, "d": 0}], r"joints\[0\]: a='x' must be a finite number"),
    ([{"a": 0, "alpha": 0, "d": 0}, {"a": 0, "alpha": 0, "d": 0, "name": "joint1"}],
     r"joints\[1\]: name='joint1' is already the name"),
    ([{"a": 0, "alpha": 0, "d": 0, "lower": 2, "upper": 1}], r"joints\[0\]: lower=2"),
    ({"convention": "craig", "joints": [{"a": 0, "alpha": 0, "d": 0}]}, "convention 'craig'"),
    ({"joints": []}, "non-empty list"),
])
def test_errors_name_the_row_and_key(table, message):
    with pytest.raises(DHError, match=message):
        from_dh(table)


def tripgen(*argv):
    return subprocess.run([sys.executable, "-m", "tripgen", *argv], capture_output=True, text=True)


def test_a_dh_file_is_a_cli_model_that_generates_and_validates(tmp_path):
    model = tmp_path / "ur5.dh.json"
    model.write_text(json.dumps({"convention": "standard", "joints": UR5,
                                 "tool": {"xyz": [0, 0, 0.1], "rpy": [0, 0, 0]}}))
    result = tripgen("generate", str(model), "--name", "arm", "--out", str(tmp_path / "gen"),
                     "--validate")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "arm_ik_tool" in result.stdout and "FAIL" not in result.stdout
    assert "ur5.dh.json" in (tmp_path / "gen" / "arm.h").read_text()
    broken = tmp_path / "broken.dh.json"
    broken.write_text('{"joints": [{"a": 0, "alpha": 0, "d": 0, "twist": 1}]}')
    result = tripgen("info", str(broken))
    assert result.returncode == 3
    assert result.stderr.strip() == (f"tripgen: error: {broken}: joints[0]: unknown keys "
                                     f"['twist']; a row has ['a', 'alpha', 'd', 'link', "
                                     f"'lower', 'name', 'offset', 'theta', 'type', 'upper']")
    (tmp_path / "bad.dh.json").write_text("{not json")
    result = tripgen("info", str(tmp_path / "bad.dh.json"))
    assert result.returncode == 3 and "malformed JSON" in result.stderr


def test_a_yaml_table_reads_like_the_json_one(tmp_path):
    import yaml   # the test extra installs PyYAML
    model = tmp_path / "scara.dh.yaml"
    model.write_text(yaml.safe_dump({"convention": "modified", "angle_unit": "deg",
                                     "joints": SCARA}))
    from_yaml = Robot(from_dh(model))
    from_json = Robot(from_dh({"convention": "modified", "angle_unit": "deg", "joints": SCARA}))
    q = dict(zip(from_json.actuated_names, [0.3, -0.2, 0.1, 0.5]))
    from_yaml.set_actuated_state(q)
    from_json.set_actuated_state(q)
    np.testing.assert_array_equal(forward_kinematics(from_yaml, "link4"),
                                  forward_kinematics(from_json, "link4"))
    (tmp_path / "bad.dh.yaml").write_text("joints: [a: 1\n")
    with pytest.raises(DHError, match="malformed YAML"):
        from_dh(tmp_path / "bad.dh.yaml")


def test_the_ur5_zero_pose_is_its_published_flange_position():
    # Universal Robots' DH parameters put the UR5 flange at (-0.81725, -0.19145, -0.005491) m
    # at zero joint angles: an anchor that does not depend on how the test reads the table
    rows = [dict(row) for row in UR5]
    rows[1].pop("offset")
    robot = Robot(from_dh(rows))
    np.testing.assert_allclose(forward_kinematics(robot, "link6")[:3, 3],
                               [-0.81725, -0.19145, -0.005491], atol=1e-6)


def test_base_offset_fixed_rows_and_prismatic_rows_without_d():
    rows = [{"a": 0.1, "alpha": 0.5, "d": 0.2, "type": "fixed", "theta": 0.3},
            {"a": 0.0, "alpha": 0.0, "type": "prismatic", "lower": 0, "upper": 1}]
    base = {"xyz": [1, 2, 3], "rpy": [0, 0, 90]}
    robot = Robot(from_dh({"joints": rows, "base": base, "angle_unit": "deg"}))
    assert robot.actuated_names == ["joint2"]
    robot.set_actuated_state({"joint2": 0.4})
    scale = math.pi / 180
    place = np.eye(4)
    place[:3, 3] = [1, 2, 3]
    expected = place @ rz(90 * scale) @ closed_form(rows, [0.0, 0.4], "standard", scale)
    np.testing.assert_allclose(forward_kinematics(robot, "link2"), expected, atol=1e-12)


def test_user_names_never_clash_with_internal_ones():
    rows = [{"a": 0, "alpha": 0, "d": 0.1, "link": "joint1_offset"},
            {"a": 0.2, "alpha": 0, "d": 0, "name": "link2", "link": "base_offset_2"}]
    robot = Robot(from_dh({"joints": rows, "tool": {"xyz": [0, 0, 0.1]}}))
    assert robot.actuated_names == ["joint1", "link2"]
    assert robot.named_endeffectors == ["base", "joint1_offset", "base_offset_2", "tool"]
    with pytest.raises(DHError, match=r"joints\[0\]: link='tool' is already the name of another"):
        from_dh({"joints": [{"a": 0, "alpha": 0, "d": 0, "link": "tool"}], "tool": {}})
