"""KinematicGroup and Robot semantics, and every validation error the manual lists."""
import copy
import math

import casadi
import numpy as np
import pytest

from tripgen import (KinematicGroup, ModelError, ModelWarning, OpenKinematicGroup, Robot,
                     Transformation, forward_kinematics)


def double_mapping_group(parent=None, name="g"):
    joint = Transformation(f"{name}_joint", {"rz": 0}, ["rz"])
    tip = Transformation(f"{name}_tip", {"tx": 1}, parent=joint)
    return KinematicGroup(name, [joint, tip], {f"{name}_a": 0.0},
                          lambda s, tips=None: {f"{name}_joint": {"rz": 2 * s[f"{name}_a"]}},
                          lambda s, tips=None: {f"{name}_a": s[f"{name}_joint"]["rz"] / 2},
                          parent=parent)


def test_group_mappings_update_both_states():
    g = double_mapping_group()
    g.set_actuated_state({"g_a": 0.25})
    assert g.get_virtual_state() == {"g_joint": {"rz": 0.5}}
    g.set_virtual_state({"g_joint": {"rz": 1.0}})
    assert g.get_actuated_state() == {"g_a": 0.5}
    np.testing.assert_allclose(g.get_transformation_matrix()[:2, 3], [math.cos(1), math.sin(1)])


def test_group_mapping_errors_as_documented():
    j = Transformation("j", {"rz": 0}, ["rz"])
    f = lambda s, tips=None: s  # noqa: E731
    with pytest.raises(ValueError, match="Error: Actuated state is missing"):
        KinematicGroup("g", [j], None, f, f)
    with pytest.raises(ValueError, match="Error: Only one mapping provided"):
        KinematicGroup("g", [j], {"a": 0}, f, None)
    with pytest.raises(ValueError, match="Error: Mappings missing"):
        KinematicGroup("g", [j], {"a": 0})
    with pytest.raises(RuntimeError, match="actuated_to_virtual does not fit virtual state"):
        KinematicGroup("g", [j], {"a": 0}, lambda s, t=None: {"j": {"rx": 0}},
                       lambda s, t=None: {"a": 0})
    with pytest.raises(RuntimeError, match="virtual_to_actuated does not fit actuated state"):
        KinematicGroup("g", [j], {"a": 0}, lambda s, t=None: {"j": {"rz": 0}},
                       lambda s, t=None: {"b": 0})
    static = KinematicGroup("s", [Transformation("k", {"tx": 1})], {"a": 0},
                            lambda s, t=None: {}, lambda s, t=None: {"a": 0})
    with pytest.raises(RuntimeError, match="all Transformation objects .* are static"):
        static.set_actuated_state({"a": 1})
    g = double_mapping_group()
    with pytest.raises(ValueError, match="'nope' is not an actuated coordinate"):
        g.set_actuated_state({"nope": 1})
    with pytest.raises(ValueError, match="'other' is not a stateful transformation"):
        g.set_virtual_state({"other": {"rz": 1}})


def test_virtual_chain_must_be_one_unbranched_chain():
    a = Transformation("a", {"rz": 0}, ["rz"])
    b = Transformation("b", {"tx": 1}, parent=a)
    c = Transformation("c", {"tx": 1}, parent=a)
    with pytest.raises(ModelError, match="branches after 'a'"):
        OpenKinematicGroup("g", [a, b, c])
    with pytest.raises(ModelError, match="one serial chain"):
        OpenKinematicGroup("g", [b, Transformation("d", {})])
    # the chain may be given in any order
    assert [t.get_name() for t in OpenKinematicGroup("g", [b, a]).get_virtual_chain()] == ["a", "b"]


def test_mapping_arguments_are_passed_not_ignored():
    seen = []
    j = Transformation("j", {"rz": 0}, ["rz"])
    g = KinematicGroup("g", [j], {"a": 0},
                       lambda s, tips=None: seen.append(tips) or {"j": {"rz": s["a"]}},
                       lambda s, tips=None: {"a": s["j"]["rz"]}, act_to_virt_args="hint")
    g.set_actuated_state({"a": 1})
    assert seen == ["hint", "hint"]
    g.pass_arg_a_to_v("other")
    g.set_actuated_state({"a": 2})
    assert seen[-1] == "other"
    # a list is unpacked as TriP unpacks it: [tip] arrives as tip
    tip = {"a": 0.5}
    g.pass_arg_a_to_v([tip])
    g.set_actuated_state({"a": 3})
    assert seen[-1] is tip


def test_non_finite_mapping_result_is_an_error_after_construction():
    with pytest.warns(ModelWarning, match="non-finite"):
        g = KinematicGroup("g", [Transformation("j", {"ry": 0}, ["ry"])], {"a": 0},
                           lambda s, t=None: {"j": {"ry": math.nan if s["a"] > -1 else 0.0}},
                           lambda s, t=None: {"a": 0.0})
    with pytest.raises(RuntimeError, match="non-finite values for \\['j.ry'\\]|non-finite"):
        g.set_actuated_state({"a": 1.0})


def test_name_key_actuated_naming_and_end_effectors():
    base = Transformation("base", {"tz": 0.1})
    hip = Transformation("hip", {"rx": 0, "ry": 0}, ["rx", "ry"], parent=base)
    knee = Transformation("knee", {"ry": 0, "tx": 0.3}, ["ry"], parent=hip)
    foot = Transformation("foot", {"tx": 0.3}, parent=knee)
    robot = Robot([base, hip, knee, foot])
    assert robot.actuated_names == ["hip_rx", "hip_ry", "knee_ry"]
    assert robot.get_virtual_state() == {"hip": {"rx": 0, "ry": 0}, "knee": {"ry": 0}}
    assert robot.get_endeffectors() == ["base", "hip", "knee", "foot"]
    assert robot.leaf_frames == ["foot"]
    robot.set_actuated_state({"knee_ry": -math.pi / 2})
    np.testing.assert_allclose(forward_kinematics(robot, "foot")[:3, 3], [0.3, 0, 0.4], atol=1e-15)
    np.testing.assert_allclose(forward_kinematics(robot, "knee")[:3, 3], [0.3, 0, 0.1], atol=1e-15)
    robot.set_virtual_state({"hip": {"rx": 0.5}})
    assert robot.get_actuated_state()["hip_rx"] == 0.5
    with pytest.raises(KeyError, match="'ankle' is not an end effector"):
        forward_kinematics(robot, "ankle")
    with pytest.raises(KeyError, match="'hip_rz' is not an actuated coordinate"):
        robot.set_actuated_state({"hip_rz": 1})


def test_groups_and_transformations_mix_with_group_as_end_effector():
    g1 = double_mapping_group(name="g1")
    g2 = double_mapping_group(parent=g1, name="g2")
    tool = Transformation("tool", {"tx": 0.1}, parent=g2)
    robot = Robot([tool, g2, g1])       # any order: model order follows the tree
    assert robot.actuated_names == ["g1_a", "g2_a"]
    assert "g2" in robot.get_endeffectors()
    robot.set_actuated_state({"g1_a": math.pi / 4, "g2_a": -math.pi / 4})
    np.testing.assert_allclose(forward_kinematics(robot, "tool")[:3, 3], [1.1, 1, 0], atol=1e-14)
    np.testing.assert_array_equal(forward_kinematics(robot, "g1"), forward_kinematics(robot, "g1_tip"))
    sym = robot.get_symbolic_rep("tool")
    assert isinstance(sym, casadi.SX) and sym.shape == (4, 4)
    f = casadi.Function("f", [robot.virtual_symbols], [sym])
    np.testing.assert_allclose(np.array(f(robot.virtual_vector())), forward_kinematics(robot, "tool"),
                               atol=1e-14)


def test_robot_errors():
    a = Transformation("a", {"rz": 0}, ["rz"])
    with pytest.raises(KeyError, match="More than one robot actuator has the same name"):
        Robot([double_mapping_group(name="g"),
               KinematicGroup("h", [Transformation("hj", {"rz": 0}, ["rz"])], {"g_a": 0},
                              lambda s, t=None: {"hj": {"rz": s["g_a"]}},
                              lambda s, t=None: {"g_a": s["hj"]["rz"]})])
    with pytest.raises(KeyError, match="several transformations named 'a'"):
        Robot([a, Transformation("a", {"tx": 1})])
    orphan = Transformation("x", {"tx": 1}, parent=Transformation("missing", {}))
    with pytest.raises(ModelError, match="parent 'missing' of 'x' is not part of the robot"):
        Robot([orphan])
    p = Transformation("p", {})
    q = Transformation("q", {}, parent=p)
    p.parent = q
    with pytest.raises(ModelError, match="form a cycle"):
        Robot([p, q])
    with pytest.raises(ModelError, match="neither a Transformation nor a KinematicGroup"):
        Robot([a, "b"])


def test_two_robots_never_share_state_and_inputs_are_not_modified():
    joint = Transformation("j", {"rz": 0}, ["rz"])
    tip = Transformation("tip", {"tx": 1}, parent=joint)
    before = copy.deepcopy(joint.__dict__)
    r1, r2 = Robot([joint, tip]), Robot([joint, tip])
    r1.set_actuated_state({"j_rz": 1.0})
    assert r2.get_actuated_state() == {"j_rz": 0.0}
    # its children are its child's doing (as in TriP), not the robots'
    assert joint.get_state() == {"rz": 0.0} and joint.children == ["tip"]
    assert joint.__dict__.keys() == before.keys()
    g = double_mapping_group()
    r3, r4 = Robot([g]), Robot([g])
    r3.set_actuated_state({"g_a": 0.3})
    assert r4.get_actuated_state() == {"g_a": 0.0} and g.get_actuated_state() == {"g_a": 0.0}


def test_limits_of_robot():
    j = Transformation("j", {"rz": 0}, ["rz"], limits={"rz": (-1, 1)})
    g = double_mapping_group()
    robot = Robot([j, KinematicGroup("h", [Transformation("hj", {"ry": 0}, ["ry"])], {"h_a": 0},
                                     lambda s, t=None: {"hj": {"ry": s["h_a"]}},
                                     lambda s, t=None: {"h_a": s["hj"]["ry"]},
                                     actuated_limits={"h_a": (0, None)}), g])
    assert robot.actuated_limits == {"j_rz": (-1, 1), "h_a": (0, math.inf),
                                     "g_a": (-math.inf, math.inf)}
    assert robot.virtual_limits[("j", "rz")] == (-1, 1)


@pytest.mark.parametrize("call,message", [
    (lambda r: r.set_actuated_state({"j_rz": "x"}), "must be a real number"),
    (lambda r: r.set_actuated_state({"j_rz": None}), "must be a real number"),
    (lambda r: r.set_actuated_state({"j_rz": float("nan")}), "must be finite"),
    (lambda r: r.set_actuated_state([1.0]), "must be a dict"),
    (lambda r: r.set_virtual_state({"j": {"rz": np.inf}}), "must be finite"),
    (lambda r: r.set_virtual_state({"j": 1.0}), "not a stateful transformation"),
    (lambda r: r.jacobian("nope"), "'nope' is not an end effector"),
    (lambda r: r.jacobian("tip", coordinates="joint"), "coordinates must be"),
    (lambda r: r.jacobian("tip", kind="analytic"), "kind must be"),
    (lambda r: forward_kinematics(r, None), "None is not an end effector"),
    (lambda r: forward_kinematics("robot", "tip"), "expected a Robot"),
    (lambda r: Robot([]), "non-empty list"),
    (lambda r: KinematicGroup("g", "chain"), "non-empty list of Transformations"),
])
def test_bad_input_is_a_tripgen_error_not_a_traceback(call, message):
    from tripgen import TripgenError
    joint = Transformation("j", {"rz": 0}, ["rz"])
    robot = Robot([joint, Transformation("tip", {"tx": 1}, parent=joint)])
    with pytest.raises(TripgenError, match=message):
        call(robot)
    assert robot.get_actuated_state() == {"j_rz": 0.0}
