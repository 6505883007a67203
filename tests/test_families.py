"""Closed-form families (issue 16, item 1): which end effectors have a closed-form inverse, from
the joint axes at the zero state, on arms shaped like published ones."""
import os
import re

import numpy as np
import pytest

from tripgen import Robot, Transformation, from_urdf
from tripgen.cli import main
from tripgen.closed_form.families import DISTANCE_TOLERANCE, axis_code, classify, closed_form_geometry
from tripgen.robots import EXAMPLES, urdf_path


def urdf(tmp_path, joints, name="arm"):
    """A serial URDF: joints (name, origin xyz, rpy, axis, type), each moving joint's child link
    named <joint>_link and, as published arms often do, a fixed tool joint sharing its name with
    its child link."""
    parts = [f'<robot name="{name}">', '<link name="base"/>']
    parent = "base"
    for joint, xyz, rpy, axis, kind in joints:
        child = joint if kind == "fixed" else f"{joint}_link"
        parts.append(f'<link name="{child}"/>')
        limit = '<limit lower="-3" upper="3" effort="1" velocity="1"/>' if kind != "fixed" else ""
        parts.append(f'<joint name="{joint}" type="{kind}"><parent link="{parent}"/>'
                     f'<child link="{child}"/><origin xyz="{xyz}" rpy="{rpy}"/>'
                     f'<axis xyz="{axis}"/>{limit}</joint>')
        parent = child
    parts.append("</robot>")
    path = tmp_path / f"{name}.urdf"
    path.write_text("\n".join(parts))
    return Robot(from_urdf(str(path)))


def spherical_wrist_arm(tmp_path, wrist_offset=0.0, third_axis="0 1 0"):
    """KUKA-KR-like: shoulder offset, elbow offset, a wrist whose roll axes are collinear at the
    zero state (and an odd tilted base); ``third_axis`` other than the second's: axes 2 and 3
    not parallel."""
    return urdf(tmp_path, [
        ("a1", "0 0 0.4", "0 0 0", "0 0 1", "revolute"),
        ("a2", "0.025 0 0", "0 0 0", "0 1 0", "revolute"),
        ("a3", "0 0 0.455", "0 0 0", third_axis, "revolute"),
        ("a4", "0.1 0 0.035", "0 0 0", "1 0 0", "revolute"),
        ("a5", f"0.42 0 {wrist_offset}", "0 0 0", "0 1 0", "revolute"),
        ("a6", "0.08 0 0", "0 0 0", "1 0 0", "revolute"),
        ("flange", "0.02 0 0", "0 1.5708 0", "1 0 0", "fixed"),
    ], "kr")


def tilted(path, out_dir):
    """A copy of the URDF at path on a base mounted at an odd angle (its first joint's origin
    turned): in the base frame no axis is a coordinate axis."""
    text = open(path).read()
    start = text.index("<joint ")
    origin = text.index("<origin ", start)
    end = text.index("/>", origin)
    turned = re.sub(r'rpy="[^"]*"', 'rpy="0.31 -0.27 0.53"', text[origin:end])
    assert turned != text[origin:end]
    out = out_dir / ("tilted_" + os.path.basename(path))
    out.write_text(text[:origin] + turned + text[end:])
    return str(out)


def test_coordinate_axes_are_exact_in_the_descriptor_and_coded(tmp_path):
    # the UR5's URDF turns its axes by rpy pi/2 (cos = 6e-17): written as exact axes, coded for
    # the C's cheap turns; on a tilted base none is a coordinate axis
    g = closed_form_geometry(EXAMPLES["ur5"](), "tool0")
    assert [axis_code(h) for h in g.h] == [3, -2, -2, -2, -3, -2]
    assert set(np.abs(g.h).ravel()) == {0.0, 1.0}
    g = closed_form_geometry(Robot(from_urdf(tilted(urdf_path("ur5"), tmp_path))), "tool0")
    assert [axis_code(h) for h in g.h] == [0] * 6
    assert np.allclose(np.linalg.norm(g.h, axis=1), 1.0, atol=1e-15)
    assert axis_code(np.array([0.0, -1.0, 1e-17])) == 0   # (only exact ones)


def test_the_shipped_arm_has_three_parallel_axes():
    family = classify(EXAMPLES["ur5"](), "tool0")
    assert family.name == "three parallel axes"
    assert family.joints == ("shoulder_lift_joint", "elbow_joint", "wrist_1_joint")


def test_a_spherical_wrist_is_found_and_a_near_miss_is_not(tmp_path):
    family = classify(spherical_wrist_arm(tmp_path), "flange")
    assert family.name == "spherical wrist" and family.joints == ("a4", "a5", "a6")
    offset = 1e-6   # a millionth of a metre off: no closed form, and the reason says how far
    near = classify(spherical_wrist_arm(tmp_path, offset), "flange")
    miss = re.search(r"meet in one point \(closest ([\d.e+-]+) m and [\d.e+-]+ m apart\)",
                     near.reason)
    assert near.name == "none" and miss and 1e-7 < float(miss.group(1)) <= offset
    assert offset > 100 * DISTANCE_TOLERANCE


def wall_arm(tmp_path, third_axis="0 1 0"):
    """Parallel axes 2-4 tilted off the vertical (a wall-mounted arm), with wrist offsets and a
    tilted tool; ``third_axis`` "0 -1 0": the third axis parallel but reversed."""
    return urdf(tmp_path, [
        ("j1", "0 0 0.2", "0.3 0 0", "0 0 1", "revolute"),
        ("j2", "0 0.13 0", "0 0 0", "0 1 0", "revolute"),
        ("j3", "0.6 0 0", "0 0 0", third_axis, "revolute"),
        ("j4", "0.57 -0.11 0", "0 0 0", "0 1 0", "revolute"),
        ("j5", "0 0.11 0.1", "0 0 0", "0 0 1", "revolute"),
        ("j6", "0 0 0.09", "0 0 0", "0 1 0", "revolute"),
        ("tcp", "0 0.08 0.05", "0.2 0 0", "1 0 0", "fixed"),
    ], "wall")


def test_another_three_parallel_axes_arm(tmp_path):
    family = classify(wall_arm(tmp_path), "tcp")
    assert family.name == "three parallel axes" and family.joints == ("j2", "j3", "j4")


def test_planar_scara_and_none():
    j1 = Transformation("j1", {"rz": 0.0}, ["rz"])
    l1 = Transformation("l1", {"tx": 0.5}, parent=j1)
    j2 = Transformation("j2", {"rz": 0.0}, ["rz"], parent=l1)
    l2 = Transformation("l2", {"tx": 0.4, "rx": 0.0}, parent=j2)
    tip = Transformation("tip", {"tx": 0.1}, parent=l2)
    assert classify(Robot([j1, l1, j2, l2, tip]), "tip").name == "planar"
    s1 = Transformation("s1", {"rz": 0.0}, ["rz"])
    s2 = Transformation("s2", {"tx": 0.4, "rz": 0.0}, ["rz"], parent=s1)
    s3 = Transformation("s3", {"tx": 0.3, "tz": 0.0}, ["tz"], parent=s2)
    s4 = Transformation("s4", {"rz": 0.0}, ["rz"], parent=s3)
    assert classify(Robot([s1, s2, s3, s4]), "s4").name == "SCARA"
    k1 = Transformation("k1", {"rz": 0.0}, ["rz"])
    k2 = Transformation("k2", {"tx": 0.4, "ry": 0.0}, ["ry"], parent=k1)
    bent = classify(Robot([k1, k2]), "k2")
    assert bent.name == "none" and "not all parallel" in bent.reason


def test_closed_chains_and_redundant_arms_say_why():
    leg = classify(EXAMPLES["triped_leg"](), "A_LL_Joint_FCS")
    assert leg.name == "none" and "closure group" in leg.reason
    panda = classify(EXAMPLES["panda"](), "panda_hand_tcp")
    # held, the Panda's last joint leaves a spherical shoulder and two meeting wrist axes
    assert panda.name == "none" and "redundant" in panda.reason and panda.given == ["panda_joint7"]


def iiwa_arm(tmp_path):
    """KUKA-iiwa-shaped: a spherical shoulder (a1-a3) and wrist (a5-a7), the elbow a4 between."""
    return urdf(tmp_path, [
        ("a1", "0 0 0.34", "0 0 0", "0 0 1", "revolute"),
        ("a2", "0 0 0", "0 0 0", "0 1 0", "revolute"),
        ("a3", "0 0 0.4", "0 0 0", "0 0 1", "revolute"),
        ("a4", "0 0 0", "0 0 0", "0 -1 0", "revolute"),
        ("a5", "0 0 0.4", "0 0 0", "0 0 1", "revolute"),
        ("a6", "0 0 0", "0 0 0", "0 1 0", "revolute"),
        ("a7", "0 0 0.126", "0 0 0", "0 0 1", "revolute"),
    ], "iiwa")


def test_a_7r_arm_with_a_wrist_has_a_closed_form_with_one_joint_given(tmp_path):
    """iiwa-like: a spherical shoulder and wrist. Held, a1 or a3 leaves a spherical wrist after
    two meeting axes; a5 and a7 the same seen from the tool. a2 and a6 would split the relations
    the closed forms rest on (a1 and a3 collinear only at a2 = 0); a4 held leaves a shoulder and a
    wrist at a fixed distance, which turn together about the line between them (no closed form:
    a continuum)."""
    family = classify(iiwa_arm(tmp_path), "a7_link")   # (no tool: the last link is the end effector)
    assert family.name == "none" and family.given == ["a1", "a3", "a5", "a7"]


def test_info_says_a_scara_chain_has_every_solution_in_closed_form(capsys, tmp_path):
    """A SCARA-shaped arm (two parallel revolute joints, a quill down, a tool roll)."""
    urdf(tmp_path, [
        ("j1", "0 0 0.3", "0 0 0", "0 0 1", "revolute"),
        ("j2", "0.25 0 0", "0 0 0", "0 0 1", "revolute"),
        ("j3", "0.2 0 0", "0 0 0", "0 0 -1", "prismatic"),
        ("j4", "0 0 0", "0 0 0", "0 0 1", "revolute"),
    ], "scara")
    assert main(["info", str(tmp_path / "scara.urdf")]) == 0
    assert ("j4_link: SCARA (j1, j2, j3, j4); every solution in closed form: <p>_ik_all_<ee> in "
            "the generated C") in capsys.readouterr().out


def test_info_reports_the_family(capsys, tmp_path):
    assert main(["info", str(urdf_path("ur5"))]) == 0
    out = capsys.readouterr().out
    assert "closed-form IK (axes parallel within 1e-09 rad" in out
    assert ("tool0: three parallel axes (shoulder_lift_joint, elbow_joint, wrist_1_joint); every "
            "solution in closed form: <p>_ik_all_<ee> in the generated C") in out
    assert main(["info", str(urdf_path("panda"))]) == 0
    assert ("with one of panda_joint7 given: a closed form; every solution with panda_joint7 "
            "given in closed form") in capsys.readouterr().out
    near = tmp_path / "near"
    near.mkdir()
    spherical_wrist_arm(near, 1e-6)
    assert main(["info", str(near / "kr.urdf")]) == 0
    assert "(the generated C solves it numerically)" in capsys.readouterr().out
    skew = tmp_path / "skew"
    skew.mkdir()
    spherical_wrist_arm(skew, third_axis="0 0 1")
    assert main(["info", str(skew / "kr.urdf")]) == 0
    assert "but its subproblems couple (the closed forms here decouple" in \
        capsys.readouterr().out


@pytest.mark.parametrize("q", [np.zeros(6), np.full(6, 0.7)])
def test_the_family_does_not_depend_on_the_state(tmp_path, q):
    arm = spherical_wrist_arm(tmp_path)
    arm.set_actuated_state(dict(zip(arm.actuated_names, q)))
    assert classify(arm, "flange").name == "spherical wrist"
